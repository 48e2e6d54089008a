"""Designs, scenarios and results pickle, and a scenario travels with the
files it names (unpickled where those paths do not exist)."""

from __future__ import annotations

import pickle
import subprocess
import sys

import numpy as np

import ridesim
from conftest import DESIGNS, SCENARIOS, assert_tables_equal


def test_design_pickles_as_its_toml() -> None:
    d = ridesim.load_design(DESIGNS / "paper-original.toml")
    again = pickle.loads(pickle.dumps(d))
    assert again == d and again.origin == d.origin and again.to_toml() == d.to_toml()
    moved = d.with_hardpoints({"lower_ball_joint": [1.0, 700.0, -200.0]})
    assert pickle.loads(pickle.dumps(moved)) == moved


def test_scenario_and_results_pickle() -> None:
    s = ridesim.load_scenario(SCENARIOS / "paper-coil.toml").replace(duration_s=20.0)
    again = pickle.loads(pickle.dumps(s))
    assert again == s and again.files == s.files
    assert s.files == [str(SCENARIOS / "designs/paper-original.toml")]
    r = ridesim.run(s)
    r2 = pickle.loads(pickle.dumps(r))
    assert_tables_equal(r2.summary, r.summary)
    assert_tables_equal(r2.time_history(40), r.time_history(40))
    assert_tables_equal(ridesim.run(again).summary, r.summary)
    k = ridesim.kinematics(ridesim.load_design(DESIGNS / "paper-original.toml"))
    k2 = pickle.loads(pickle.dumps(k))
    assert_tables_equal(k2.bump, k.bump) and k2.static == k.static
    # The summary, computed on first use, by the copy from its own design.
    assert_tables_equal(k2.summary, k.summary)
    assert_tables_equal(k2.roll, k.roll)
    k3 = pickle.loads(pickle.dumps(k))
    assert_tables_equal(k3.roll, k.roll)
    # What it unpickles from: its tables and its design, by their names.
    k4 = ridesim.KinematicsResult(bump=k.bump, steer=None, static=k.static, design=ridesim.load_design(DESIGNS / "paper-original.toml"))
    assert k4.bump is k.bump and k4.static is k.static and k4.steer is None
    assert_tables_equal(k4.summary, k.summary)


def test_a_scenario_runs_where_its_files_do_not_exist(tmp_path) -> None:
    """Unpickled in another process whose working folder has no scenarios/
    (as on another machine), the scenario reads its design and road files
    from the pickle and runs identically."""
    for name, changes in (("paper-coil.toml", {"duration_s": 20.0}), ("cobblestone.toml", {})):
        rel = f"scenarios/{name}"  # a relative path, meaningless elsewhere
        s = ridesim.load_scenario(rel).replace(**changes)
        local = ridesim.run(s, time_history=False).summary
        blob = tmp_path / "task.pickle"
        blob.write_bytes(pickle.dumps(s))
        code = (
            "import pickle, sys, ridesim\n"
            "s = pickle.loads(open(sys.argv[1], 'rb').read())\n"
            "r = ridesim.run(s, time_history=False)\n"
            "sys.stdout.buffer.write(pickle.dumps(r.summary))\n"
        )
        p = subprocess.run([sys.executable, "-c", code, str(blob)], cwd=tmp_path, capture_output=True)
        assert p.returncode == 0, p.stderr.decode()
        remote = pickle.loads(p.stdout)
        assert_tables_equal(remote, local)
