"""Unit conversions (:mod:`tpjb.units`): the factors against their definitions, and the pipeline's
point keys round-trip (integer rpm and kPa; 1 bar = 100 kPa)."""

import math

import pytest

from tpjb import units


def test_factors_are_their_definitions():
    assert units.RPM * 60.0 == pytest.approx(2.0 * math.pi, rel=1e-15)     # one revolution a minute
    assert units.BAR == 100.0 * units.KPA == 1e5
    assert units.MM * 1000.0 == 1.0 and units.UM * 1e6 == pytest.approx(1.0, rel=1e-15)
    assert units.GPA == 1e3 * units.MPA == 1e9


@pytest.mark.parametrize(("rpm", "bar", "key"), [(9000.0, 20.0, "rpm~9000/pinj~2000"),
                                                 (10831.4, 29.6, "rpm~10831/pinj~2960"),
                                                 (4500.0, 0.0, "rpm~4500/pinj~0"),
                                                 (11111.6, 37.5, "rpm~11112/pinj~3750")])
def test_point_keys(rpm, bar, key):
    assert units.point_key(rpm, bar) == key
    assert units.bar_of_kpa_key(key.split("~")[-1]) == pytest.approx(bar, abs=0.005)
    assert units.kpa_key(units.bar_of_kpa_key(units.kpa_key(bar))) == units.kpa_key(bar)
