"""kinematics() against `ridesim kinematics`' CSVs, and designs in Python."""

from __future__ import annotations

import numpy as np
import pytest

import ridesim
from conftest import DESIGNS, assert_tables_equal, cli, cli_error, read_csv


@pytest.mark.parametrize("name", ["paper-original", "paper-optimized"])
def test_kinematics_equals_the_cli_csvs(name: str, tmp_path) -> None:
    path = DESIGNS / f"{name}.toml"
    cli("kinematics", path, "--bump=-30:30:1", "--steer=-30:30:2.5", "--out", tmp_path / "k")
    r = ridesim.kinematics(ridesim.load_design(path), bump=(-30, 30, 1), steer=(-30, 30, 2.5))
    assert_tables_equal(r.bump, read_csv(tmp_path / "k/bump.csv"))
    assert r.steer is not None
    assert_tables_equal(r.steer, read_csv(tmp_path / "k/steer.csv"))
    # The suspension summary and the roll sweep, as the binary writes them.
    assert_tables_equal(r.summary, read_csv(tmp_path / "k/summary.csv"))
    assert_tables_equal(r.roll, read_csv(tmp_path / "k/roll.csv"))
    assert "camber_gain_deg_per_mm" in list(r.summary["metric"])
    # 61 points from -30 to +30 mm.
    assert len(r.bump["travel_mm"]) == 61
    assert r.bump["travel_mm"][0] == -30.0 and r.bump["travel_mm"][-1] == 30.0


VEHICLE = """
[vehicle]
wheelbase_mm = 2500.0
cg_height_mm = 500.0
brake_front_fraction = 0.6
drive_front_fraction = 0.4
brakes = "outboard"
drive = "inboard"
rack_mm_per_rev = 50.0
rack_lock_mm = 40.0
"""


def test_the_vehicle_inputs_columns_equal_the_cli_csvs(tmp_path) -> None:
    """With a [vehicle] table, bump.csv gains the anti-percentages and
    steer.csv the steering geometry; the call's tables carry them to the
    digit, and the anti statics are the summary's values (CONVENTIONS §11).
    CHECK-VALUES gives anti-dive -4.0674 % for paper-original."""
    text = (DESIGNS / "paper-original.toml").read_text() + VEHICLE
    path = tmp_path / "with-vehicle.toml"
    path.write_text(text)
    cli("kinematics", path, "--bump=-30:30:1", "--steer=-30:30:2.5", "--out", tmp_path / "k")
    r = ridesim.kinematics(ridesim.Design.from_toml(text), steer=(-30, 30, 2.5))
    file = read_csv(tmp_path / "k/bump.csv")
    assert {"anti_dive_pct", "anti_lift_drive_pct"} <= set(file)
    assert_tables_equal(r.bump, file)
    assert r.steer is not None
    steer = read_csv(tmp_path / "k/steer.csv")
    assert "steering_ratio" in steer
    assert_tables_equal(r.steer, steer)
    assert_tables_equal(r.summary, read_csv(tmp_path / "k/summary.csv"))
    values = dict(zip(r.summary["metric"], r.summary["value"]))
    for name in ("anti_dive_pct", "anti_lift_drive_pct"):
        assert r.static[name] == values[name], name
    assert abs(r.static["anti_dive_pct"] - -4.0674) < 5e-4


def test_a_summary_the_cli_cannot_compute_raises_its_message_on_first_use(tmp_path) -> None:
    """paper-original's tie rod reaches dead centre at 58.9 mm of rack
    (CHECK-VALUES), so a 70 mm lock fails `ridesim kinematics` on the
    summary. The call returns its sweeps; `.summary` (and `.roll`) raise
    InputError with the command's line, each time they are asked for."""
    path = tmp_path / "lock.toml"
    path.write_text((DESIGNS / "paper-original.toml").read_text()
                    + "\n[vehicle]\nrack_lock_mm = 70.0\nrack_mm_per_rev = 50.0\nwheelbase_mm = 2500.0\n")
    expected = cli_error("kinematics", path, "--out", tmp_path / "k")
    assert "suspension summary: rack_lock_mm = 70" in expected
    assert not (tmp_path / "k").exists()
    r = ridesim.kinematics(ridesim.load_design(path))
    assert len(r.bump["travel_mm"]) == 61
    for _ in range(2):
        with pytest.raises(ridesim.InputError) as e:
            r.summary
        assert str(e.value) == expected
    with pytest.raises(ridesim.InputError):
        r.roll


def test_static_values_are_the_design_position_row() -> None:
    """The static value of a quantity is its value at zero travel (the
    design position, CONVENTIONS §1): the bump table's row at 0 mm."""
    r = ridesim.kinematics(ridesim.load_design(DESIGNS / "paper-original.toml"))
    at0 = int(np.flatnonzero(r.bump["travel_mm"] == 0.0)[0])
    assert set(r.static) == set(r.bump) - {"travel_mm"}
    for k, v in r.static.items():
        col = r.bump[k]
        if np.isnan(col[at0]):
            assert np.isnan(v), k
        else:
            # The design position is solved on its own, the sweep's 0 mm row
            # by walking to it: the same but for round-off (1e-10 at most).
            # Both are as their CSV fields read back (|v| < 1e-10 is 0).
            assert v == 0.0 or abs(v) >= 1e-10, (k, v)
            assert abs(v - col[at0]) <= 1e-10, (k, v, col[at0])
    # Static camber of paper-original is defined and small (degrees).
    assert abs(r.static["camber_deg"]) < 5.0


def test_steer_is_none_without_a_steer_range() -> None:
    r = ridesim.kinematics(ridesim.load_design(DESIGNS / "paper-original.toml"), bump=(-10, 10, 5))
    assert r.steer is None
    assert list(r.bump["travel_mm"]) == [-10.0, -5.0, 0.0, 5.0, 10.0]


def test_hardpoints_and_with_hardpoints() -> None:
    d = ridesim.load_design(DESIGNS / "paper-original.toml")
    hp = d.hardpoints
    lbj = hp["lower_ball_joint"]
    assert lbj.shape == (3,) and lbj.dtype == np.float64
    moved = d.with_hardpoints({"lower_ball_joint": lbj + np.array([0.0, 0.0, 5.0])})
    # A new design: the original is unchanged, the point moved by 5 mm in z.
    assert np.array_equal(d.hardpoints["lower_ball_joint"], lbj)
    assert np.array_equal(moved.hardpoints["lower_ball_joint"], lbj + [0.0, 0.0, 5.0])
    assert moved.origin is None and d.origin == str(DESIGNS / "paper-original.toml")
    for k in hp:
        if k != "lower_ball_joint":
            assert np.array_equal(moved.hardpoints[k], hp[k])
    # Its TOML loads back identical; its kinematics differ from the original's.
    assert ridesim.Design.from_toml(moved.to_toml()) == moved
    a = ridesim.kinematics(d).bump["camber_deg"]
    b = ridesim.kinematics(moved).bump["camber_deg"]
    assert not np.array_equal(a, b)


def test_design_round_trips_through_toml() -> None:
    d = ridesim.load_design(DESIGNS / "paper-optimized.toml")
    again = ridesim.Design.from_toml(d.to_toml())
    assert again == d and again.name == "paper-optimized" and again.axle == "front"
