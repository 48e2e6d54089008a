"""optimize() against `ridesim optimize`'s files."""

from __future__ import annotations

import ridesim
from conftest import DESIGNS, SCENARIOS, assert_tables_equal, cli, read_csv


def test_ga_equals_the_cli(tmp_path) -> None:
    d = DESIGNS / "paper-original.toml"
    config = SCENARIOS / "optimize-paper.toml"
    cli("optimize", d, "--config", config, "--seed", "3", "--population", "20",
        "--generations", "8", "--out", tmp_path / "ga", "--quiet")
    r = ridesim.optimize(ridesim.load_design(d), config, method="ga", seed=3, population=20, generations=8)
    assert r.front is None
    assert_tables_equal(r.history, read_csv(tmp_path / "ga/convergence.csv"))
    assert r.design.to_toml() == (tmp_path / "ga/optimized.toml").read_text()
    # Generations 1..8, best-so-far never increasing (elitism).
    assert list(r.history["generation"]) == list(range(1, 9))
    best = r.history[[c for c in r.history if c.startswith("best_so_far")][0]]
    assert all(b2 <= b1 for b1, b2 in zip(best, best[1:]))


def test_nsga2_front_equals_the_cli(tmp_path) -> None:
    d = DESIGNS / "paper-original.toml"
    cli("optimize", d, "--method", "nsga2", "--seed", "2", "--population", "16",
        "--generations", "5", "--out", tmp_path / "n", "--quiet")
    r = ridesim.optimize(ridesim.load_design(d), method="nsga2", seed=2, population=16, generations=5)
    assert r.front is not None
    assert_tables_equal(r.front, read_csv(tmp_path / "n/pareto.csv"))
    assert_tables_equal(r.history, read_csv(tmp_path / "n/convergence.csv"))
    assert r.design.to_toml() == (tmp_path / "n/optimized.toml").read_text()
