"""ETHD with the pad's precomputed thermal influence map (what the pipeline does) against ETHD with the
factorised pad (what ``tpjb solve`` does), and the map's NetCDF round trip."""

import warnings
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from tpjb import database
from tpjb.bearing.ethd import thermal_growth_model, thermal_influence_for
from tpjb.bearing.solve import solve_point
from tpjb.config import load_bearing
from tpjb.config.errors import ConfigError
from tpjb.film.mixing import StarvationWarning

BEARING = Path(__file__).resolve().parents[2] / "config/bearings/cerda-varela-santos-2012.yaml"
MESH = {"circumferential": 20, "axial": 6, "radial": 2}


@pytest.fixture(scope="module")
def bearing():
    b = load_bearing(BEARING, mesh=MESH)       # the influence map serves the paper's adiabatic film
    return replace(b, thermal=replace(b.thermal, film_walls="adiabatic"))


@pytest.fixture(scope="module")
def influence_file(bearing, tmp_path_factory):
    path = tmp_path_factory.mktemp("thermal") / "bearing2.nc"
    database.write(database.thermal_influence_dataset(bearing), path)
    return path


def _solve(bearing, **kw):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", StarvationWarning)
        return solve_point(bearing, speed_rpm=4500, load_n=1918, p_inj_bar=40, physics="ethd",
                           modes_per_pad=2, **kw)


def test_file_round_trip_is_exact(bearing, influence_file):
    """The file holds the map, ``film`` rounded to single precision (and read back in double)."""
    a = thermal_influence_for(bearing)
    b = database.thermal_influence(influence_file)
    assert b.film.dtype == np.float64
    np.testing.assert_array_equal(b.film, a.film.astype(np.float32).astype(np.float64))
    for name in ("leading", "back", "ambient", "uniform"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name))
    assert (b.fingerprint, b.reference_temperature) == (a.fingerprint, a.reference_temperature)


def test_ethd_with_the_map_equals_ethd_with_the_factorised_pad(bearing, influence_file):
    """Both paths solve the same equations; they differ by the recycled distortion solves of the
    factorised path (relative residual 1e-3: < 1 nm of film face) and round-off, so the converged
    points agree within the loop's own tolerances (positions 1e-4 C_b, temperatures 0.05 K RMS)."""
    ref = _solve(bearing)
    thermal_growth_model(bearing).pads.use_influence(None)
    mapped = _solve(bearing, thermal_influence=database.thermal_influence(influence_file))
    assert ref.converged and mapped.converged
    assert mapped.h_min == pytest.approx(ref.h_min, abs=1e-4 * bearing.assembled_clearance)
    assert mapped.T_mean_c == pytest.approx(ref.T_mean_c, abs=0.05)
    np.testing.assert_allclose(mapped.fields["thermal_distortion"], ref.fields["thermal_distortion"],
                               rtol=0, atol=1e-3 * np.abs(ref.fields["thermal_distortion"]).max())
    # the mapped loop skips the pad conduction and solves it once for these outputs at the end
    np.testing.assert_allclose(mapped.thermal["pad_solid_max_temperature_c"],
                               ref.thermal["pad_solid_max_temperature_c"], rtol=0, atol=0.05)
    np.testing.assert_allclose(mapped.thermal["heat_into_pads_w"], ref.thermal["heat_into_pads_w"],
                               rtol=0.01, atol=1e-3)
    (K1, C1), (K0, C0) = mapped.reduced(), ref.reduced()
    np.testing.assert_allclose(K1, K0, rtol=0, atol=2e-3 * np.abs(K0).max())
    np.testing.assert_allclose(C1, C0, rtol=0, atol=2e-3 * np.abs(C0).max())
    thermal_growth_model(bearing).pads.use_influence(None)


def test_the_map_is_refused_where_it_does_not_apply(bearing, influence_file):
    inf = database.thermal_influence(influence_file)
    with pytest.raises(ConfigError, match="thermal_influence"):
        solve_point(bearing, speed_rpm=4500, load_n=1918, physics="isothermal", thermal_influence=inf)
    other = load_bearing(BEARING, mesh={"circumferential": 16, "axial": 4, "radial": 1})
    other = replace(other, thermal=replace(other.thermal, film_walls="adiabatic"))
    with pytest.raises(ValueError, match="built for another pad model"):
        _solve(other, thermal_influence=inf)
