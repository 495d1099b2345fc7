"""Control coefficients of THD and ETHD results (rigid and flexible pads) against finite differences of
the film forces with the temperature field frozen, and their JSON keys.

Reference: the film state the result's K and C come from (the last equilibrium of the thermal loop,
captured by wrapping :func:`tpjb.bearing.thermal.thermal_equilibrium` without changing it) is solved
again with new Reynolds assemblies at perturbed injection pressures of one pad, keeping its
viscosity at the Gauss points and its deformed film thickness (thermal growth, distortion) — the
frozen-temperature convention — and the generalised film forces are differenced centrally.

Step: at fixed coordinates, viscosity and cavitation mask the film pressure is affine in each pad's
P_inj, so the central difference has no truncation error; what is left is round-off, ~ε|Q|/(d|B|),
measured on this mesh as 1e-13 (d = 1e-2 P0) growing to 1e-8 (d = 1e-7 P0) — so a large step,
d = 1e-2 P0 (0.2 bar), bounded only by the Gumbel mask, which must not move within ±d (it would show
as an error of order one node's share of the force, far above the 1e-9 tolerance). With the pads
re-balanced at each pressure ("without pad DOFs": the statically condensed journal rows) the
dependence is no longer affine: truncation O(d²) against round-off of the 1e-13 Newton solves,
d = 1e-3 P0 (tolerance 1e-6).
"""

import json
import warnings
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from pad_pressure_fd import pad_pressure_fd

import tpjb.bearing.thermal as thermal
from tpjb.bearing.control import film_state_pad_pressures
from tpjb.bearing.equilibrium import FilmConditions
from tpjb.bearing.solve import solve_point
from tpjb.config import load_bearing
from tpjb.film.mixing import StarvationWarning
from tpjb.film.viscosity import viscosity_law

PAPER = Path(__file__).resolve().parents[2] / "config/bearings/cerda-varela-santos-2012.yaml"
MESH = {"circumferential": 12, "axial": 4, "radial": 2}
CASES = [("thd", 1, "adiabatic"), ("ethd", 1, "adiabatic"), ("ethd", 2, "adiabatic"), ("ethd", 2, None)]


@pytest.fixture(scope="module")
def bearing():
    return load_bearing(PAPER, mesh=MESH)


def _solve(b, physics, modes_per_pad, walls, monkeypatch):
    """The result and the thermal loop's last state (model, ThermalState)."""
    if walls is not None:
        b = replace(b, thermal=replace(b.thermal, film_walls=walls))
    seen = []
    original = thermal.thermal_equilibrium

    def spy(model, **kw):
        th = original(model, **kw)
        seen.append((model, th))
        return th

    monkeypatch.setattr(thermal, "thermal_equilibrium", spy)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", StarvationWarning)
        r = solve_point(b, speed_rpm=9000, load_n=1918, p_inj_bar=20, physics=physics,
                        modes_per_pad=modes_per_pad)
    assert r.converged, r.message
    return r, *seen[-1]


def _frozen(model, th):
    """Coordinates and film conditions of the loop's last equilibrium, temperatures frozen."""
    st, X = th.equilibrium.state, th.equilibrium.X
    extra = st.h - model.film_thickness(X)
    return X, FilmConditions(st.U, st.mu_g, st.injection, "gumbel", extra), extra


@pytest.mark.parametrize("physics,modes_per_pad,walls", CASES)
def test_thermal_control_coefficients_match_frozen_temperature_differences(
        bearing, physics, modes_per_pad, walls, monkeypatch):
    r, model, th = _solve(bearing, physics, modes_per_pad, walls, monkeypatch)
    X, cond, extra = _frozen(model, th)
    # the frozen state is the converged one: its viscosity is the law at the converged temperature
    # (to the loop's tolerance, 0.05 K RMS: β ΔT ~ 2e-3) and ETHD deforms the film
    law = viscosity_law(model.bearing.oil.viscosity_points)
    np.testing.assert_allclose(cond.viscosity, law(model.reynolds.at_gauss(r.fields["temperature"])),
                               rtol=2e-3)
    if physics == "ethd":
        assert np.abs(extra).max() > 1e-3 * model.bearing.assembled_clearance
    else:
        assert np.abs(extra).max() == 0.0
    B = r.control.B
    assert B.shape == (model.n_coords, model.n_pads) and r.control.dofs == model.dofs
    P0 = cond.injection.pressure
    FD = pad_pressure_fd(lambda P: model.forces(film_state_pad_pressures(model, X, cond, P)), P0,
                         model.n_pads, 1e-2 * P0)
    for k in range(model.n_pads):
        assert np.max(np.abs(B[:, k] - FD[:, k])) <= 1e-9 * np.max(np.abs(B[:, k]))


def _pads_balanced(model, X0, cond, pressures, rows):
    """Journal force with the pad coordinates ``rows`` in equilibrium at fixed journal position."""
    Ks = np.diag(model.structural_stiffness)
    X = X0.copy()
    scale = model.coordinate_scales()[rows]
    for _ in range(30):
        st = film_state_pad_pressures(model, X, cond, pressures)
        R = model.forces(st) - Ks @ X
        K = model.film_stiffness(st) + Ks
        step = np.linalg.solve(K[np.ix_(rows, rows)], R[rows])
        X[rows] += step
        if np.max(np.abs(step / scale)) < 1e-13:
            return model.forces(film_state_pad_pressures(model, X, cond, pressures))[:2]
    raise AssertionError("pad equilibrium did not converge")


@pytest.mark.parametrize("physics,modes_per_pad,walls", CASES[1:3])
def test_condensed_journal_rows_match_pads_rebalanced(bearing, physics, modes_per_pad, walls, monkeypatch):
    """Without pad DOFs: the condensed 2 × n_pads matrix against the journal force with the pads
    re-balanced at each perturbed pressure (frozen temperatures)."""
    r, model, th = _solve(bearing, physics, modes_per_pad, walls, monkeypatch)
    X, cond, _ = _frozen(model, th)
    _, B_red = r.control.condensed()
    rows = np.arange(2, model.n_coords)
    rows = rows[~np.all(r.control.K[rows] == 0.0, axis=1)]     # unloaded pads keep their tilt
    P0 = cond.injection.pressure
    FD = pad_pressure_fd(lambda P: _pads_balanced(model, X, cond, P, rows), P0, model.n_pads, 1e-3 * P0)
    for k in range(model.n_pads):
        assert np.max(np.abs(B_red[:, k] - FD[:, k])) <= 1e-6 * np.max(np.abs(B_red[:, k]))
    # the pads' response matters: the condensed rows differ from the fixed-pad ones
    assert np.max(np.abs(B_red - r.control.journal)) > 1e-3 * np.max(np.abs(B_red))


def test_json_holds_the_control_coefficients(bearing, monkeypatch):
    r, model, _ = _solve(bearing, "ethd", 2, "adiabatic", monkeypatch)
    js = json.loads(json.dumps(r.to_json_dict()))
    n, P = len(js["dofs"]), model.n_pads
    assert js["B_inj_dofs"] == js["dofs"] == list(model.dofs)
    assert js["B_inj_dofs"][:4] == ["x", "y", "pad1_tilt", "pad1_mode1"]
    assert js["B_inj_pads"] == [f"pad{k}" for k in range(1, P + 1)]
    B, dX = np.array(js["B_inj_full"]), np.array(js["dX_dp_inj_full"])
    assert B.shape == dX.shape == (n, P) and np.all(np.isfinite(B))
    # the equilibrium sensitivity is K_full⁻¹ B (every coordinate loaded here: no frozen tilt)
    np.testing.assert_allclose(np.array(js["K_full"]) @ dX, B, rtol=0, atol=1e-9 * np.abs(B).max())


def test_no_control_keys_without_holes(bearing):
    b = replace(bearing, injection=None)
    r = solve_point(b, speed_rpm=9000, load_n=1918, viscosity_pa_s=0.014)
    assert r.control is None and not any(k.startswith(("B_inj", "dX_dp")) for k in r.to_json_dict())


def test_database_point_of_a_thermal_result(bearing):
    """The database records a THD point with its control coefficients (from the JSON keys), rows in
    the order of ``K_full``, equal to the solver result's."""
    from tpjb import database

    kw = {"speed_rpm": 9000.0, "p_inj_bar": 20.0, "load_n": 1918.0}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", StarvationWarning)
        ds = database.solve_point_dataset(PAPER, physics="thd", mesh=MESH, **kw)
        r = solve_point(bearing, physics="thd", **kw)
    assert int(ds.attrs["converged"]) == 1 and np.isfinite(ds["K_full"].values).all()
    B = ds["B_inj_full"]
    assert B.dims == ("dof_row", "pad") and list(B["dof_row"].values) == list(ds["dof_row"].values)
    np.testing.assert_allclose(B.values, r.control.B, rtol=0, atol=1e-9 * np.abs(r.control.B).max())


def test_clockwise_bearing_carries_the_mirror_image(bearing):
    """The mirror image of a bearing (clockwise, pivots at −φ) under the mirrored load has the mirrored
    coefficients, B included: y → −y, tilt → −tilt (rows), the pads' columns unchanged."""
    from tpjb.bearing.point import mirrored

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", StarvationWarning)
        a = solve_point(bearing, speed_rpm=9000, load_n=1918, p_inj_bar=20, physics="thd", load_angle_deg=90)
        c = solve_point(mirrored(bearing), speed_rpm=9000, load_n=1918, p_inj_bar=20, physics="thd",
                        load_angle_deg=-90)
    S = np.array([1.0, -1.0] + [-1.0] * bearing.pads.count)
    np.testing.assert_allclose(c.control.B, S[:, None] * a.control.B, rtol=0,
                               atol=1e-12 * np.abs(a.control.B).max())
