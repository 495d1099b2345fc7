"""Control coefficients: ∂Q/∂P_inj per pad against central finite differences of the
film forces (rigid and flexible pads, Gumbel masks), and the equilibrium sensitivity K⁻¹B against
finite differences of full equilibrium solves.

References: the film forces of Reynolds solves at perturbed injection pressures (per pad: pads are
separate blocks of the film problem), :func:`tpjb.bearing.equilibrium.solve_equilibrium` at perturbed
uniform pressure, and a Newton solve with per-pad pressures.
"""

import numpy as np
import pytest
from pad_pressure_fd import pad_pressure_fd

from tpjb.bearing.control import (
    control_coefficients,
    film_state_pad_pressures,
    injection_sensitivity,
)
from tpjb.bearing.equilibrium import FilmConditions, film_state, load_vector, solve_equilibrium
from tpjb.bearing.flexible import pad_basis_for, pad_modes_from_basis
from tpjb.bearing.solve import bearing_model, solve_point
from tpjb.config import load_bearing
from tpjb.film.reynolds import InjectionState

PAPER = "config/bearings/cerda-varela-santos-2012.yaml"
MU = 0.014
# (speed rpm, load N, injection Pa): the paper's point, and a heavily loaded slow one whose loaded pad
# cavitates inside the film (the Gumbel mask matters there)
PAPER_POINT = (9000.0, 1918.0, 20e5)
CAVITATING = (2000.0, 20000.0, 5e5)


@pytest.fixture(scope="module")
def coarse():
    return load_bearing(PAPER, mesh={"circumferential": 16, "axial": 6, "radial": 2})


def _setup(b, modes_per_pad, cavitation="gumbel", point=CAVITATING):
    rpm, load, p0 = point
    r = solve_point(b, speed_rpm=rpm, load_n=load, p_inj_bar=p0 / 1e5, viscosity_pa_s=MU,
                    modes_per_pad=modes_per_pad, cavitation=cavitation)
    assert r.converged and b.rotation == "ccw"
    modes = None
    if modes_per_pad > 1:
        modes = pad_modes_from_basis(b, pad_basis_for(b, modes_per_pad), modes_per_pad)
    m = bearing_model(b, "fine", modes)
    inj = InjectionState(p0, float(b.oil.viscosity(b.injection.temperature_c or b.oil.supply_temperature_c)),
                         b.injection.length)
    cond = FilmConditions(rpm * np.pi / 30 * b.journal_radius, MU, inj, cavitation)
    X = np.concatenate([r.journal_position, r.pad_coordinates.ravel()])
    return r, m, cond, X, load


@pytest.mark.parametrize("modes_per_pad,cavitation,point", [
    (1, "gumbel", CAVITATING), (2, "gumbel", CAVITATING),
    (1, "none", PAPER_POINT), (2, "gumbel", PAPER_POINT)])
def test_control_coefficients_match_finite_differences(coarse, modes_per_pad, cavitation, point):
    r, m, cond, X, _ = _setup(coarse, modes_per_pad, cavitation, point)
    st = film_state(m, X, cond)
    if point is CAVITATING:
        assert np.any(st.p_raw < 0.0)                        # the Gumbel mask cuts into the film
    cc = injection_sensitivity(m, st)
    assert cc.B.shape == (m.n_coords, m.n_pads) and cc.dofs == m.dofs
    P0 = cond.injection.pressure
    FD = pad_pressure_fd(lambda P: m.forces(film_state_pad_pressures(m, X, cond, P)), P0, m.n_pads,
                         1e-3 * P0)
    for k in range(m.n_pads):
        fd = FD[:, k]
        col = cc.B[:, k]
        assert np.max(np.abs(col - fd)) <= 1e-4 * np.max(np.abs(col))
        # the pad's pressure only moves the journal and that pad's own coordinates
        mm = m.modes.count
        others = np.ones(m.n_coords, dtype=bool)
        others[:2] = False
        others[2 + k * mm: 2 + (k + 1) * mm] = False
        assert np.all(col[others] == 0.0)
    # the convenience on a solve_point result rebuilds the same state
    if modes_per_pad == 1:
        cr = control_coefficients(r, viscosity_pa_s=MU)
        np.testing.assert_allclose(cr.B, cc.B, rtol=0, atol=1e-9 * np.abs(cc.B).max())
        js = cr.to_json_dict()
        assert js["B_inj_dofs"] == list(m.dofs) and len(js["B_inj_full"][0]) == m.n_pads


def _newton_pad_pressures(m, cond, X0, pressures, load, tol=1e-13):
    """Reference: Newton on R = Q + F_ext − K_s X with per-pad pressures, from X0."""
    F = load_vector(m, load, np.radians(270.0))
    Ks = np.diag(m.structural_stiffness)
    X = X0.copy()
    scale = m.coordinate_scales()
    for _ in range(30):
        st = film_state_pad_pressures(m, X, cond, pressures)
        R = m.forces(st) + F - Ks @ X
        dX = np.linalg.solve(m.film_stiffness(st) + Ks, R)
        X = X + dX
        if np.max(np.abs(dX / scale)) < tol:
            return X
    raise AssertionError("reference Newton did not converge")


@pytest.mark.parametrize("modes_per_pad", [1, 2])
def test_equilibrium_sensitivity_matches_equilibrium_solves(coarse, modes_per_pad):
    r, m, cond, X, load = _setup(coarse, modes_per_pad)
    cc = injection_sensitivity(m, film_state(m, X, cond))
    dXdP = cc.equilibrium_sensitivity()
    P0 = cond.injection.pressure
    d = 1e-3 * P0
    # uniform pressure: the sum of the columns against the project's equilibrium solver
    eqs = []
    for p in (P0 + d, P0 - d):
        c = FilmConditions(cond.surface_speed, MU, InjectionState(p, cond.injection.viscosity,
                                                                  cond.injection.length))
        eq = solve_equilibrium(m, c, load=load, load_angle=np.radians(270.0), X0=X, scan_tilts=False,
                               tol=1e-13, coefficients=False)
        eqs.append(eq.X)
    fd = (eqs[0] - eqs[1]) / (2 * d)
    tot = dXdP.sum(axis=1)
    s = m.coordinate_scales()
    assert np.max(np.abs((tot - fd) / s)) <= 1e-4 * np.max(np.abs(tot / s))
    # one pad at a time: a Newton solve with per-pad pressures
    X_base = _newton_pad_pressures(m, cond, X, np.full(m.n_pads, P0), load)
    for k in range(m.n_pads):
        P = np.full(m.n_pads, P0)
        P[k] += d
        Xp = _newton_pad_pressures(m, cond, X_base, P, load)
        P[k] -= 2 * d
        Xm = _newton_pad_pressures(m, cond, X_base, P, load)
        fd = (Xp - Xm) / (2 * d)
        col = dXdP[:, k] / s
        assert np.max(np.abs(col - fd / s)) <= 1e-4 * np.max(np.abs(col))


def test_bearing_without_holes_has_no_control(coarse):
    from dataclasses import replace

    b = replace(coarse, injection=None)
    rpm, load, _ = PAPER_POINT
    r = solve_point(b, speed_rpm=rpm, load_n=load, viscosity_pa_s=MU)
    m = bearing_model(b)
    cond = FilmConditions(rpm * np.pi / 30 * b.journal_radius, MU, None)
    X = np.concatenate([r.journal_position, r.pad_coordinates.ravel()])
    cc = injection_sensitivity(m, film_state(m, X, cond))
    assert np.all(cc.B == 0.0)
    with pytest.raises(ValueError, match="no injection"):
        control_coefficients(r)
