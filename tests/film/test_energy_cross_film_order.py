"""Higher-order elements across the film (:class:`tpjb.film.energy3d.CrossFilmRule`) and the reuse
of an earlier factorisation (docs/theory/energy.md §11).

References and tolerances:
1. Closed form, adiabatic pad face: the fully developed Couette profile
   T = T_j + (μU²/k_c)(ξ − ξ²/2) is quadratic in ξ, so one element of order ≥ 2 holds it exactly;
   what is left at the outlet is the in-plane development (decays over ρc_p U h²/k_c ≈ 6 mm of a
   53 mm film) and round-off: asserted below 1e-6 of the rise, against 2e-3 for 16 linear layers.
2. Closed form, isothermal walls: with a pad of very high conductivity (10⁶ W/m/K, back at T_b) the
   pad face is isothermal at T_b to ~1e-5 K and the developed profile is
   T = T_j + (T_b − T_j) ξ + (μU²/2k_c) ξ(1 − ξ) — again quadratic: one quadratic element exact to the
   pad's residual conduction resistance (asserted 1e-4 of the rise); the energy balance then holds
   to the round-off of the stiff pad's reactions (measured 3e-6, asserted 1e-5).
3. Thickness average: the rule's weights integrate polynomials of the element order exactly.
4. Reuse: GMRES preconditioned by another viscosity's factorisation reaches the fresh
   factorisation's unit responses to its tolerance (relative residual 1e-10 of each load, about
   1e-8 of the solution's size here: measured 4e-7 K, asserted 1.5e-6 K, ~2.5e-8 of the 60 K
   field); with the forcing term (a start 1.5 K off, an early outer iteration's update) it stops at
   1e-4 of its start's residual, whose error is of that order of the update (measured 0.8e-4 of it,
   asserted 5e-4); with the default forcing term, 3 % of its start's residual, the error is 6.5 % of
   the update (asserted 15 %: the residual bounds the error only up to the operator's
   non-normality, so the bar is five times the forcing term, as for 1e-4).
"""

import numpy as np
import pytest
from test_energy_cross_film import ARC, L, R, _couette_mesh
from test_energy_pad import D0, L0, MU, MU_INJ, OIL, U, _pad, _reynolds

from tpjb.film.energy import Injection
from tpjb.film.energy3d import CrossFilmEnergy, CrossFilmRule
from tpjb.mesh.film import build_film_mesh
from tpjb.mesh.pad import build_pad_mesh
from tpjb.pad import PadConduction


@pytest.mark.parametrize("layers,order", [(1, 2), (1, 3), (2, 2), (1, 4)])
def test_rule_weights_integrate_the_element_polynomials(layers, order):
    rule = CrossFilmRule(layers, order)
    assert rule.n_levels == layers * order + 1
    assert rule.xi[0] == 0.0 and rule.xi[-1] == 1.0 and np.all(np.diff(rule.xi) > 0)
    for deg in range(order + 1):
        assert rule.weights @ rule.xi**deg == pytest.approx(1.0 / (deg + 1), rel=1e-12)


def test_rule_rejects_a_single_linear_level():
    with pytest.raises(ValueError, match="layers"):
        CrossFilmRule(1, 1)


@pytest.mark.parametrize("layers,order", [(1, 2), (1, 3), (2, 2)])
def test_couette_profile_exact_with_quadratic_elements(layers, order):
    m = _couette_mesh()
    h0, mu, Us, Tj = 1e-4, 1.0, 0.05, 50.0
    te = np.nonzero(np.isclose(m.nodes[:, 0], m.nodes[:, 0].max()))[0][0]
    fe = CrossFilmEnergy(m, np.full(m.n_nodes, h0), np.zeros(m.n_nodes), mu, Us, OIL, layers=layers,
                         order=order, T_journal_c=Tj)
    s = fe.solve(Tj)
    xi = fe.rule.xi
    exact = Tj + mu * Us**2 / OIL.conductivity * (xi - xi**2 / 2)
    rise = exact[-1] - Tj
    assert np.max(np.abs(s.T_levels[te] - exact)) < 1e-6 * rise
    assert abs(s.energy_residual()) < 1e-9


def test_couette_between_isothermal_walls():
    fm = build_film_mesh(radius=R, arc=ARC, width=L, offset=0.6, n_circumferential=30, n_axial=2,
                         half=True)
    pm = build_pad_mesh(fm, pad_clearance=121e-6, assembled_clearance=102e-6, thickness=10.312e-3,
                        n_radial=2)
    cond = PadConduction(pm, 1e6, dirichlet=("back",))
    h0, mu, Us, Tj, Tb = 1e-4, 1.0, 0.05, 50.0, 60.0
    te = np.nonzero(np.isclose(fm.nodes[:, 0], fm.nodes[:, 0].max()))[0][0]
    fe = CrossFilmEnergy(fm, np.full(fm.n_nodes, h0), np.zeros(fm.n_nodes), mu, Us, OIL, layers=1,
                         order=2, T_journal_c=Tj, pad=cond, T_back_c=Tb)
    s = fe.solve(55.0)
    xi = fe.rule.xi
    exact = Tj + (Tb - Tj) * xi + mu * Us**2 / (2 * OIL.conductivity) * xi * (1 - xi)
    scale = max(abs(Tb - Tj), mu * Us**2 / (8 * OIL.conductivity))
    assert np.max(np.abs(s.T_levels[te] - exact)) < 1e-4 * scale
    # the balance's pad reactions are differences of 1e6-conductance terms: round-off ~1e-6
    assert abs(s.energy_residual()) < 1e-5


class _Exact(CrossFilmEnergy):
    KRYLOV_FORCING = 0.0        # every solve to KRYLOV_RTOL
    KRYLOV_RTOL = 1e-10


class _Forced(CrossFilmEnergy):
    KRYLOV_FORCING = 1e-4       # the forcing term alone sets the stop (above 1e-10 of the load)
    KRYLOV_RTOL = 1e-10


def test_reused_factorisation_gives_the_fresh_solution(monkeypatch):
    # as on the paper mesh, where a factorisation costs ~18 block back-substitutions: GMRES pays
    # (this small mesh's own fill would make the factorisation the cheaper choice)
    monkeypatch.setattr("tpjb.film.cross_film_system.factor_to_solve_cost", lambda lu: 1e3)
    m, holes, h = _pad(30, 8, True, True)
    p, p_raw = _reynolds(m, h, holes, 40e5)
    inj = Injection(holes, D0, L0, 40e5, MU_INJ, 50.0)
    old = CrossFilmEnergy(m, h, p, MU, U, OIL, inj, p_injection=p_raw, layers=2, order=2,
                          T_journal_c=60.0)
    new_mu = MU * np.exp(-0.01 * np.linspace(0.0, 5.0, m.n_nodes))     # a warmer film (5 %)
    fresh = CrossFilmEnergy(m, h, p, new_mu, U, OIL, inj, p_injection=p_raw, layers=2, order=2,
                            T_journal_c=60.0)
    reused = _Exact(m, h, p, new_mu, U, OIL, inj, p_injection=p_raw, layers=2, order=2,
                    T_journal_c=60.0, reuse=old)
    forced = _Forced(m, h, p, new_mu, U, OIL, inj, p_injection=p_raw, layers=2, order=2,
                     T_journal_c=60.0, reuse=old)
    default = CrossFilmEnergy(m, h, p, new_mu, U, OIL, inj, p_injection=p_raw, layers=2, order=2,
                              T_journal_c=60.0, reuse=old)
    assert fresh.krylov_iterations == 0 and reused.krylov_iterations > forced.krylov_iterations > 0
    a, b, c = fresh.solve(55.0), reused.solve(55.0), forced.solve(55.0)
    np.testing.assert_allclose(b.T_levels, a.T_levels, atol=1.5e-6)
    assert b.heat_to_journal == pytest.approx(a.heat_to_journal, rel=1e-8)
    update = np.max(np.abs(a.T_levels - old.solve(55.0).T_levels))
    assert update > 1.0
    assert np.max(np.abs(c.T_levels - a.T_levels)) < 5.0 * _Forced.KRYLOV_FORCING * update
    assert c.heat_to_journal == pytest.approx(a.heat_to_journal, rel=1e-6)
    # the default forcing term: an error of a few per cent of the update (measured 6.5 %), which
    # the outer iteration removes
    d = default.solve(55.0)
    assert default.krylov_iterations <= forced.krylov_iterations
    assert np.max(np.abs(d.T_levels - a.T_levels)) < 5.0 * CrossFilmEnergy.KRYLOV_FORCING * update
