"""run() against `ridesim run`'s CSVs and files."""

from __future__ import annotations

import filecmp
import os

import numpy as np
import pytest

import ridesim
from conftest import DESIGNS, SCENARIOS, assert_tables_equal, cli, read_csv


def _short(path, tmp_path, **changes):
    """The shipped scenario with keys changed, as a file beside it (so that
    relative design paths resolve) and as the API's scenario."""
    s = ridesim.load_scenario(path).replace(**changes)
    f = path.parent / f".pytest-{os.getpid()}-{path.stem}.toml"
    f.write_text(s.to_toml())
    return s, f


def _compare_run(path, tmp_path, **changes) -> ridesim.RunResult:
    s, f = _short(path, tmp_path, **changes)
    try:
        cli("run", f, "--out", tmp_path / "cli", "--quiet")
        r = ridesim.run(ridesim.load_scenario(f))
    finally:
        f.unlink()
    out = tmp_path / "cli"
    assert_tables_equal(r.summary, read_csv(out / "summary.csv"), skip=())
    for v in r.speeds_kmh:
        folder = out / f"{v:g}kmh"
        assert_tables_equal(r.frf(v), read_csv(folder / "frf.csv"))
        assert_tables_equal(r.time_history(v), read_csv(folder / "time_history.csv"))
    return r


def test_run_paper_equals_the_cli(tmp_path) -> None:
    # paper.toml as shipped: two speeds, 120 s at 1 ms.
    r = _compare_run(SCENARIOS / "paper.toml", tmp_path)
    assert r.speeds_kmh == [40.0, 80.0]
    # tau = (a + b) / v = 2.5 m / (40 / 3.6 m/s) = 0.225 s (README, CHECK-VALUES).
    assert r.summary["tau_s"][0] == pytest.approx(0.225, rel=1e-12)
    assert r.summary["tau_s"][1] == pytest.approx(0.1125, rel=1e-12)
    # 120 s at output_step 5 ms: 24001 rows.
    assert len(r.time_history(40)["t_s"]) == 24001


def test_run_nonlinear_equals_the_cli(tmp_path) -> None:
    # The nonlinear coil-over run, shortened to 30 s (the same code path).
    r = _compare_run(SCENARIOS / "paper-coil-nonlinear.toml", tmp_path, duration_s=30.0)
    assert "rms_toe_change_front_deg" in r.summary
    assert "toe_front_gain_deg_per_m" in r.frf(40.0)


def test_run_with_out_writes_exactly_the_cli_files(tmp_path) -> None:
    s, f = _short(SCENARIOS / "paper.toml", tmp_path, duration_s=30.0, speeds_kmh=[40.0, 80.0])
    try:
        cli("run", f, "--out", tmp_path / "cli", "--quiet")
        r = ridesim.run(ridesim.load_scenario(f), out=tmp_path / "api")
    finally:
        f.unlink()
    cmp = filecmp.dircmp(tmp_path / "cli", tmp_path / "api")

    def same(c) -> None:
        assert not c.left_only and not c.right_only, (c.left_only, c.right_only)
        _, mismatch, errors = filecmp.cmpfiles(c.left, c.right, c.common_files, shallow=False)
        assert not mismatch and not errors, (mismatch, errors)
        for sub in c.subdirs.values():
            same(sub)

    same(cmp)
    assert_tables_equal(r.summary, read_csv(tmp_path / "api/summary.csv"))
    assert_tables_equal(r.time_history(80), read_csv(tmp_path / "api/80kmh/time_history.csv"))


def test_replace_equals_the_same_file(tmp_path) -> None:
    base = ridesim.load_scenario(SCENARIOS / "paper.toml")
    s = base.replace(speeds_kmh=[50.0], seed=7, duration_s=20.0)
    assert s.speeds_kmh == [50.0] and s.seed == 7 and s.duration_s == 20.0
    assert base.speeds_kmh == [40.0, 80.0]  # a new scenario; the old one unchanged
    text = (SCENARIOS / "paper.toml").read_text()
    text = text.replace("speeds_kmh = [40.0, 80.0]", "speeds_kmh = [50.0]")
    text = text.replace("seed = 1", "seed = 7").replace("duration_s = 120.0", "duration_s = 20.0")
    f = tmp_path / "paper.toml"
    f.write_text(text)
    assert_tables_equal(ridesim.run(s).summary, ridesim.run(ridesim.load_scenario(f)).summary)
    cli("run", f, "--out", tmp_path / "cli", "--quiet")
    assert_tables_equal(ridesim.run(s).summary, read_csv(tmp_path / "cli/summary.csv"))


def test_dotted_replace_changes_the_coil_spring() -> None:
    s = ridesim.load_scenario(SCENARIOS / "paper-coil.toml").replace(duration_s=20.0)
    stiffer = s.replace(**{"vehicle.front.coil_spring_rate_n_per_m": 40000.0})
    a = ridesim.run(s, time_history=False).summary
    b = ridesim.run(stiffer, time_history=False).summary
    # k_w = k_coil MR0^2 + F_s0 dMR/ds (CONVENTIONS §7): with MR0 =
    # 0.7451011958993807 and F_s0 dMR/ds = 145.475 N/m (paper-coil.toml's
    # comment), 28557.67 N/m gives 16000 N/m and 40000 N/m gives 22352.5.
    assert a["front_wheel_rate_n_per_m"][0] == pytest.approx(16000.0, rel=1e-6)
    mr0 = 0.7451011958993807
    assert b["front_wheel_rate_n_per_m"][0] == pytest.approx(40000.0 * mr0**2 + 145.475, rel=1e-5)


def test_a_design_changed_in_python_runs_as_its_toml_file(tmp_path) -> None:
    d = ridesim.load_design(DESIGNS / "paper-original.toml")
    moved = d.with_hardpoints({"tie_rod_outer": d.hardpoints["tie_rod_outer"] + [0.0, 0.0, 3.0]})
    f = tmp_path / "moved.toml"
    f.write_text(moved.to_toml())
    s = ridesim.load_scenario(SCENARIOS / "paper-coil-nonlinear.toml").replace(duration_s=20.0)
    scen = SCENARIOS / f".pytest-{os.getpid()}-coil.toml"
    scen.write_text(s.to_toml())
    try:
        cli("run", scen, "--front-design", f, "--out", tmp_path / "cli", "--quiet")
        r = ridesim.run(ridesim.load_scenario(scen), front_design=moved)
        from_file = ridesim.run(ridesim.load_scenario(scen), front_design=ridesim.load_design(f))
    finally:
        scen.unlink()
    cli_summary = read_csv(tmp_path / "cli/summary.csv")
    # The design column names where the design came from: the file for the
    # CLI, "<in memory: name>" for a design made in Python; all else equal.
    assert_tables_equal(r.summary, cli_summary, skip=("front_design",))
    assert list(r.summary["front_design"]) == ["<in memory: paper-original>"] * 2
    assert_tables_equal(from_file.summary, cli_summary)
    # The toe change in ride differs from the original design's.
    orig = ridesim.run(s.replace(speeds_kmh=[40.0]), time_history=False).summary
    assert orig["rms_toe_change_front_deg"][0] != r.summary["rms_toe_change_front_deg"][0]


def test_results_do_not_depend_on_the_thread_count() -> None:
    s = ridesim.load_scenario(SCENARIOS / "paper.toml").replace(duration_s=20.0)
    a = ridesim.run(s, threads=1)
    b = ridesim.run(s, threads=2)
    assert_tables_equal(a.summary, b.summary)
    assert_tables_equal(a.time_history(80), b.time_history(80))


def test_unknown_speed_is_a_key_error() -> None:
    r = ridesim.run(ridesim.load_scenario(SCENARIOS / "paper.toml").replace(duration_s=20.0, speeds_kmh=[40.0]))
    with pytest.raises(KeyError):
        r.frf(55.0)
