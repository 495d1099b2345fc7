"""The discrete bearing models are cached on content: equal pad coordinates built twice (two
objects) share one model; different coordinates, or a different bearing, get their own."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np

from tpjb.bearing.model import PadCoordinates, film_mesh_for, rigid_pad_modes
from tpjb.bearing.point import bearing_model
from tpjb.config import load_bearing

PAPER = Path(__file__).parents[2] / "config" / "bearings" / "cerda-varela-santos-2012.yaml"


def _copy(m: PadCoordinates, scale: float = 1.0) -> PadCoordinates:
    return PadCoordinates(tuple(m.names), m.fields.copy() * scale, m.stiffness.copy(), m.mass.copy())


def test_equal_content_shares_a_model_different_content_does_not():
    bearing = load_bearing(PAPER, mesh={"circumferential": 10, "axial": 3, "radial": 1})
    modes = rigid_pad_modes(bearing, film_mesh_for(bearing))
    a, b = _copy(modes), _copy(modes)
    assert a is not b
    assert bearing_model(bearing, "fine", a) is bearing_model(bearing, "fine", b)
    scaled = bearing_model(bearing, "fine", _copy(modes, 1.5))
    assert scaled is not bearing_model(bearing, "fine", a)
    np.testing.assert_array_equal(scaled.modes.fields, 1.5 * modes.fields)
    other = replace(bearing, assembled_clearance=bearing.assembled_clearance * 1.01)
    assert bearing_model(other, "fine", a) is not bearing_model(bearing, "fine", a)
