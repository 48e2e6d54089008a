"""Bad input raises ridesim.InputError (a ValueError) with the CLI's
one-line message; nothing crashes."""

from __future__ import annotations

import numpy as np
import pytest

import ridesim
from conftest import DESIGNS, SCENARIOS, cli_error


def test_input_error_is_a_value_error() -> None:
    assert issubclass(ridesim.InputError, ValueError)


def _scenario_file(tmp_path, old: str, new: str):
    text = (SCENARIOS / "paper.toml").read_text()
    assert old in text
    f = tmp_path / "bad.toml"
    f.write_text(text.replace(old, new, 1))
    return f


def test_unknown_key_has_the_cli_message(tmp_path) -> None:
    f = _scenario_file(tmp_path, "seed = 1", "seed = 1\nseeed = 2")
    expected = cli_error("run", f, "--out", tmp_path / "o")
    assert "seeed" in expected
    with pytest.raises(ridesim.InputError) as e:
        ridesim.load_scenario(f)
    assert str(e.value) == expected


def test_nan_has_the_cli_message(tmp_path) -> None:
    f = _scenario_file(tmp_path, "duration_s = 120.0", "duration_s = nan")
    expected = cli_error("run", f, "--out", tmp_path / "o")
    assert "duration_s" in expected
    with pytest.raises(ridesim.InputError) as e:
        ridesim.load_scenario(f)
    assert str(e.value) == expected
    # The same key set to NaN from Python is refused with the same rule.
    with pytest.raises(ridesim.InputError, match="duration_s"):
        ridesim.load_scenario(SCENARIOS / "paper.toml").replace(duration_s=float("nan"))


def test_nan_hardpoint_has_the_cli_message(tmp_path) -> None:
    text = (DESIGNS / "paper-original.toml").read_text()
    d = ridesim.load_design(DESIGNS / "paper-original.toml")
    x, y, z = d.hardpoints["upper_ball_joint"]
    f = tmp_path / "nan.toml"
    lines = [
        l if not l.startswith("upper_ball_joint") else "upper_ball_joint = [nan, 1.0, 2.0]"
        for l in text.splitlines()
    ]
    f.write_text("\n".join(lines) + "\n")
    expected = cli_error("kinematics", f, "--out", tmp_path / "o")
    with pytest.raises(ridesim.InputError) as e:
        ridesim.load_design(f)
    assert str(e.value) == expected
    with pytest.raises(ridesim.InputError, match="upper_ball_joint"):
        d.with_hardpoints({"upper_ball_joint": [np.nan, y, z]})
    with pytest.raises(ridesim.InputError, match="not_a_point"):
        d.with_hardpoints({"not_a_point": [x, y, z]})


def test_a_design_that_cannot_assemble_has_the_cli_message(tmp_path) -> None:
    d = ridesim.load_design(DESIGNS / "paper-original.toml")
    # The upper ball joint 400 mm outboard: the upright cannot close.
    broken = d.with_hardpoints({"upper_ball_joint": d.hardpoints["upper_ball_joint"] + [0.0, 400.0, 0.0]})
    f = tmp_path / "broken.toml"
    f.write_text(broken.to_toml())
    expected = cli_error("kinematics", f, "--out", tmp_path / "o")
    with pytest.raises(ridesim.InputError) as e:
        ridesim.kinematics(ridesim.load_design(f), steer=(-30, 30, 2.5))
    assert str(e.value) == expected


def test_missing_files_have_the_cli_message(tmp_path) -> None:
    missing = tmp_path / "missing.toml"
    expected = cli_error("kinematics", missing, "--out", tmp_path / "o")
    with pytest.raises(ridesim.InputError) as e:
        ridesim.load_design(missing)
    assert str(e.value) == expected
    expected = cli_error("run", missing, "--out", tmp_path / "o")
    with pytest.raises(ridesim.InputError) as e:
        ridesim.load_scenario(missing)
    assert str(e.value) == expected
    expected = cli_error("optimize", DESIGNS / "paper-original.toml", "--config", missing, "--out", tmp_path / "o")
    with pytest.raises(ridesim.InputError) as e:
        ridesim.optimize(ridesim.load_design(DESIGNS / "paper-original.toml"), missing)
    assert str(e.value) == expected


def test_bad_ranges_and_options() -> None:
    d = ridesim.load_design(DESIGNS / "paper-original.toml")
    with pytest.raises(ridesim.InputError, match="bump"):
        ridesim.kinematics(d, bump=(-30, 30, 0))
    # A range is any sequence of three numbers; anything else is refused
    # by its argument's name.
    assert len(ridesim.kinematics(d, bump=[-10, 10, 5]).bump["travel_mm"]) == 5
    for bad in ((-30, 30), "abc", (-30, "x", 1)):
        with pytest.raises(ridesim.InputError, match=r"^steer = .*: expected \(min, max, step\) in mm"):
            ridesim.kinematics(d, steer=bad)
    with pytest.raises(ridesim.InputError, match="--method x: expected ga or nsga2"):
        ridesim.optimize(d, method="x")
    with pytest.raises(ridesim.InputError, match="vehicle"):
        ridesim.load_scenario(SCENARIOS / "paper.toml").replace(**{"vehicle.no_such_key": 1.0})


def test_a_folder_is_refused_as_the_cli_refuses_it(tmp_path) -> None:
    expected = cli_error("kinematics", tmp_path, "--out", tmp_path / "o")
    with pytest.raises(ridesim.InputError) as e:
        ridesim.load_design(tmp_path)
    assert str(e.value) == expected
