"""road_roughness() against `ridesim road`'s roughness.csv."""

from __future__ import annotations

import numpy as np
import pytest

import ridesim
from conftest import SCENARIOS, assert_tables_equal, cli, cli_error, read_csv


def test_crg_equals_the_cli(tmp_path) -> None:
    crg = SCENARIOS / "roads/cobblestone.crg"
    cli("road", crg, "--out", tmp_path / "all")
    assert_tables_equal(ridesim.road_roughness(crg), read_csv(tmp_path / "all/roughness.csv"))
    cli("road", crg, "--lateral-offset", "0.5", "--out", tmp_path / "one")
    one = ridesim.road_roughness(crg, lateral_offset_m=0.5)
    assert_tables_equal(one, read_csv(tmp_path / "one/roughness.csv"))
    assert list(one["track"]) == ["v=0.5m"]


def test_scenario_road_equals_the_cli(tmp_path) -> None:
    cli("road", SCENARIOS / "paper.toml", "--out", tmp_path / "p")
    t = ridesim.road_roughness(SCENARIOS / "paper.toml")
    assert_tables_equal(t, read_csv(tmp_path / "p/roughness.csv"))
    # paper.toml's road is ISO 8608 class C.
    assert list(t["iso8608_class"]) == ["C"]


def test_profile_arrays_equal_the_profile_file(tmp_path) -> None:
    # A sine of 10 mm amplitude and 5 m wavelength over 200 m at 5 cm.
    x = np.arange(0.0, 200.0, 0.05)
    z = 0.01 * np.sin(2 * np.pi * x / 5.0)
    f = tmp_path / "sine.csv"
    f.write_text("distance_m,elevation_m\n" + "".join(f"{float(a)!r},{float(b)!r}\n" for a, b in zip(x, z)))
    cli("road", f, "--out", tmp_path / "s")
    from_file = ridesim.road_roughness(f)
    assert_tables_equal(from_file, read_csv(tmp_path / "s/roughness.csv"))
    from_arrays = ridesim.road_roughness(distance_m=x, elevation_m=z)
    assert_tables_equal(from_arrays, from_file)
    # rms of a sine of amplitude A is A / sqrt(2): 7.071 mm.
    assert from_arrays["rms_elevation_mm"][0] == pytest.approx(10.0 / np.sqrt(2), rel=2e-3)


def test_lateral_offset_on_a_profile_has_the_cli_message(tmp_path) -> None:
    expected = cli_error("road", SCENARIOS / "paper.toml", "--lateral-offset", "1", "--out", tmp_path / "x")
    with pytest.raises(ridesim.InputError) as e:
        ridesim.road_roughness(SCENARIOS / "paper.toml", lateral_offset_m=1.0)
    assert str(e.value) == expected
