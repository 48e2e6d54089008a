"""examples/tolerance_study.py as a user runs it: a small N on a
LocalCluster of 2 workers, its tables checked against the serial API and
against the statistics of its own rows."""

from __future__ import annotations

import importlib.util
import subprocess
import sys

import numpy as np
import pytest

pytest.importorskip("distributed")
pytest.importorskip("matplotlib")

import ridesim
from conftest import DESIGNS, ROOT, SCENARIOS, read_csv

EXAMPLE = ROOT / "examples/tolerance_study.py"
N = 3
DURATION_S = 20.0  # one FRF segment (paper-coil-nonlinear: frf.segment_s = 20)


def _example_module():
    spec = importlib.util.spec_from_file_location("tolerance_study", EXAMPLE)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def study(tmp_path_factory):
    out = tmp_path_factory.mktemp("tolerance-study")
    p = subprocess.run(
        [sys.executable, str(EXAMPLE), str(N), "--workers", "2", "--duration-s", str(DURATION_S), "--out", str(out)],
        cwd=ROOT, capture_output=True, text=True, timeout=600,
    )
    assert p.returncode == 0, p.stderr
    return out, p.stdout


def test_the_perturbations_are_seeded_and_within_the_tolerance() -> None:
    module = _example_module()
    original = ridesim.load_design(DESIGNS / "paper-original.toml")
    a = module.perturbed_designs(original, 4, 0.5, seed=1)
    b = module.perturbed_designs(original, 4, 0.5, seed=1)
    c = module.perturbed_designs(original, 4, 0.5, seed=2)
    names = sorted(original.hardpoints)
    for d, e, f in zip(a, b, c):
        moved = np.array([d.hardpoints[k] - original.hardpoints[k] for k in names])
        # Every coordinate moved, by at most the tolerance (uniform draws:
        # a zero offset has probability 0).
        assert np.all(np.abs(moved) <= 0.5) and np.all(moved != 0.0)
        assert all(np.array_equal(d.hardpoints[k], e.hardpoints[k]) for k in names)
        assert not all(np.array_equal(d.hardpoints[k], f.hardpoints[k]) for k in names)


def test_the_study_table_holds_every_design_and_speed(study) -> None:
    out, stdout = study
    table = read_csv(out / "tolerance_study.csv")
    # The original, the GA design and N perturbed designs, at 40 and 80 km/h.
    assert len(table["task"]) == (N + 2) * 2
    assert list(table["design"][::2]) == ["original", "ga"] + [f"perturbed-{i}" for i in range(N)]
    assert list(table["speed_kmh"]) == [40.0, 80.0] * (N + 2)
    assert (out / "tolerance_study.png").stat().st_size > 10_000
    assert "on 2 Dask workers" in stdout


def test_the_original_rows_equal_the_serial_run(study) -> None:
    out, _ = study
    table = read_csv(out / "tolerance_study.csv")
    scenario = (
        ridesim.load_scenario(SCENARIOS / "paper-coil-nonlinear.toml")
        .replace(speeds_kmh=[40.0, 80.0])
        .replace(duration_s=DURATION_S)
    )
    original = ridesim.load_design(DESIGNS / "paper-original.toml")
    serial = ridesim.run(scenario, front_design=original, time_history=False).summary
    at = table["design"] == "original"
    for q in ("rms_toe_change_front_deg", "rms_camber_change_front_deg", "wk_rms_body_accel_m_s2"):
        # Written with repr(float): the same double, to the digit.
        assert np.array_equal(table[q][at], serial[q]), q


def test_the_summary_is_the_statistics_of_the_rows(study) -> None:
    out, _ = study
    table = read_csv(out / "tolerance_study.csv")
    summary = read_csv(out / "tolerance_summary.csv")
    assert len(summary["quantity"]) == 2 * 3
    for i in range(len(summary["quantity"])):
        q, v = str(summary["quantity"][i]), summary["speed_kmh"][i]
        at = table["speed_kmh"] == v
        pert = at & np.char.startswith(table["design"].astype(str), "perturbed-")
        values = table[q][pert]
        assert summary["designs"][i] == N
        assert summary["mean"][i] == pytest.approx(values.mean(), rel=1e-12)
        assert summary["std"][i] == pytest.approx(values.std(ddof=1), rel=1e-12)
        assert summary["p50"][i] == pytest.approx(np.median(values), rel=1e-12)
        assert summary["p5"][i] <= summary["p50"][i] <= summary["p95"][i]
        assert summary["original"][i] == table[q][at & (table["design"] == "original")][0]
        assert summary["ga"][i] == table[q][at & (table["design"] == "ga")][0]
