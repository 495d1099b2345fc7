"""THD outer loop (docs/theory/energy.md) on the paper bearing with a coarse film mesh.

Checks: the loop converges (0.05 K, 1e-5 C_b); the viscosity it ends with is the law at the final
temperature; the whole bearing's enthalpy balance closes (dissipation = heat carried away above T_s
by the side leakage and the groove drains, adiabatic pads: 3 % on the 12 × 4 test mesh, where
the edge flows evaluated from the pressure gradient miss the film's inflow by ~1 %, which enters
as (mass defect) × (T − T_s) — measured 2.0 %; on a 30 × 8 mesh (slow test) measured 0.3 %, bound
0.5 %); heating thins the oil, so the journal runs more eccentric
than in the isothermal solve at μ(T_s); 40 bar injection lowers the mean film temperature
(paper Fig. 8C) on this model too.
"""

import warnings

import numpy as np
import pytest

from tpjb.bearing.equilibrium import FilmConditions, solve_equilibrium
from tpjb.bearing.model import BearingModel, film_mesh_for
from tpjb.bearing.thermal import thermal_equilibrium
from tpjb.config import load_bearing
from tpjb.film.mixing import StarvationWarning
from tpjb.film.reynolds import InjectionState
from tpjb.film.viscosity import viscosity_law

BEARING = "config/bearings/cerda-varela-santos-2012.yaml"


@pytest.fixture(scope="module")
def model():
    import pathlib

    root = pathlib.Path(__file__).resolve().parents[2]
    b = load_bearing(root / BEARING)
    return BearingModel(b, mesh=film_mesh_for(b, circumferential=12, axial=4, min_hole_elements=4))


def _thd(model, rpm, p_inj=0.0):
    U = rpm * np.pi / 30 * model.bearing.journal_radius
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", StarvationWarning)
        return thermal_equilibrium(model, surface_speed=U, load=1918.0, load_angle=1.5 * np.pi,
                                   injection_pressure=p_inj)


@pytest.fixture(scope="module")
def thd9000(model):
    return _thd(model, 9000)


def test_converges_and_is_consistent(model, thd9000):
    th = thd9000
    assert th.converged, th.message
    assert th.history[-1]["dT_k"] < 0.05
    Ts = model.bearing.oil.supply_temperature_c
    assert th.T_mean_c > Ts + 2.0 and th.T_max_c > th.T_mean_c
    assert np.all(th.T_mix > Ts) and np.all(th.T_mix < th.T_max_c)
    law = viscosity_law(model.bearing.oil.viscosity_points)
    np.testing.assert_allclose(th.mu_g, law(model.reynolds.at_gauss(th.T)), rtol=2e-3)
    s = th.summary()
    assert len(s["T_trailing_edge_c"]) == model.n_pads and s["converged"]


def test_reported_equilibrium_is_in_force_balance(model, thd9000):
    """The loop's inner equilibria stop at a scaled residual of 1e-6 (one Newton step per outer
    iteration); the state it reports is polished to the solver's 1e-9. Independent check: the film
    forces recomputed from the reported pressure balance the load on the journal to 1e-9 W."""
    from tpjb.bearing.equilibrium import load_vector

    eq = thd9000.equilibrium
    assert eq.converged and eq.residual < 1e-9
    R = model.forces(eq.state) + load_vector(model, 1918.0, 1.5 * np.pi)
    assert np.max(np.abs(R[:2])) < 1e-9 * 1918.0


def _bearing_balance(model, th):
    rc = model.bearing.oil.density * model.bearing.oil.specific_heat
    Ts = model.bearing.oil.supply_temperature_c
    side = sum(e.side.heat_out(rc, Ts) for e in th.energies)
    drains = sum(rc * g.Q_drain * (g.T_drain_c - Ts) for g in th.mixing.grooves if g.Q_drain > 0)
    holes = sum(e.heat_to_holes
                + (rc * e.drained_flow * (e.T_drain_c - Ts) if e.drained_flow > 0 else 0.0)
                - rc * e.injected_flow * (e.T_inj_c - Ts) for e in th.energies)
    diss = sum(e.dissipation for e in th.energies)
    return (side + drains + holes - diss) / diss


def test_bearing_enthalpy_balance(model, thd9000):
    assert abs(_bearing_balance(model, thd9000)) < 0.03


@pytest.mark.slow
def test_bearing_enthalpy_balance_finer_mesh(model):
    b = model.bearing
    fine = BearingModel(b, mesh=film_mesh_for(b, circumferential=30, axial=8, min_hole_elements=4))
    th = _thd(fine, 9000)
    assert th.converged
    assert abs(_bearing_balance(fine, th)) < 0.005


def test_hotter_oil_runs_more_eccentric(model, thd9000):
    b = model.bearing
    law = viscosity_law(b.oil.viscosity_points)
    U = 9000 * np.pi / 30 * b.journal_radius
    inj = InjectionState(0.0, float(law(b.oil.supply_temperature_c)), b.injection.length)
    cond = FilmConditions(U, float(law(b.oil.supply_temperature_c)), inj)
    iso = solve_equilibrium(model, cond, load=1918.0, load_angle=1.5 * np.pi)
    assert iso.converged
    e_iso = np.hypot(*iso.X[:2])
    e_thd = np.hypot(*thd9000.equilibrium.X[:2])
    assert e_thd > e_iso


def test_injection_lowers_mean_temperature(model, thd9000):
    th40 = _thd(model, 9000, 40e5)
    assert th40.converged, th40.message
    assert th40.T_mean_c < thd9000.T_mean_c


def test_anderson_mixing_finds_the_relaxed_fixed_point(model):
    """Anderson mixing (default, depth 5) and plain relaxation (``anderson=0``) must settle on the
    same fixed point at 9000 rpm / 40 bar: both stop at an RMS temperature update below 0.05 K,
    so their fields may differ by about that (bound 0.1 K RMS, 1 K at a node, the loop's
    ``tol_temperature_max``) and their coordinates by the position tolerance (bound 1e-3 of
    the natural scale, ten times ``tol_position``)."""
    U = 9000 * np.pi / 30 * model.bearing.journal_radius
    runs = {}
    for m in (0, 5):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", StarvationWarning)
            runs[m] = thermal_equilibrium(model, surface_speed=U, load=1918.0, load_angle=1.5 * np.pi,
                                          injection_pressure=40e5, anderson=m)
        assert runs[m].converged, (m, runs[m].message)
    a, r = runs[5], runs[0]
    dT = a.T - r.T
    assert np.sqrt(np.mean(dT**2)) < 0.1 and np.max(np.abs(dT)) < 1.0
    scale = model.coordinate_scales()
    assert np.max(np.abs(a.equilibrium.X - r.equilibrium.X) / scale) < 1e-3
    np.testing.assert_allclose(a.T_mix, r.T_mix, atol=0.1)


def test_largest_change_names_the_node_where_it_is():
    """The loop's convergence message points at the node of the largest temperature change (a
    planted change on pad 3 at a known node; the RMS over all nodes by hand)."""
    from types import SimpleNamespace

    from tpjb.bearing.thermal import _largest_change

    nodes = np.array([[0.0, 0.0], [1e-3, 2e-3], [4e-3, 5e-3]])
    T = np.full((4, 3), 50.0)
    T_new = T.copy()
    T_new[2, 1] += 0.7
    T_new[0, 2] -= 0.3
    dT, rms, place = _largest_change(SimpleNamespace(nodes=nodes), T_new, T)
    assert dT == pytest.approx(0.7)
    assert rms == pytest.approx(np.sqrt((0.7**2 + 0.3**2) / 12))
    assert place == "pad 3, y = 1.00 mm, z = 2.00 mm"
