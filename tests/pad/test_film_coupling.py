"""Film-coupled pad conduction (conductive-wall model, :mod:`tpjb.pad.coupling`,
docs/theory/energy.md §7).

References:

1. Closed form. Radial conduction through the cylindrical shell a = R_s ≤ r ≤ b = R_s + Δs, back at
   T_b, leading face adiabatic, film face coupled to a film of uniform thickness h, mean temperature
   T̄ and journal temperature T_j through the quadratic cross-film profile, q_p = α(T̄ − T_j/3) −
   (2/3)α T_p, α = 6 k_c/h. Series resistances: Q = (T_eff − T_b) / (1/((2/3) α A_film) +
   ln(b/a)/(k_p α0 L)), T_eff = (3/2)(T̄ − T_j/3). The only discretisation error is the logarithmic
   profile's (7e-5 K of 30 K with 2 radial elements, test_pad_conduction.py): bound 1e-4 relative.
2. The conjugate-gradient solution equals a direct sparse solve of the same assembled system to
   the solver tolerance (1e-9 relative residual → 1e-6 K).
3. Energy: the heat the film face takes in leaves through the back and leading faces (1e-6).
"""

import numpy as np
import pytest
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from pad_cases import pad

from tpjb.film.energy import FilmEnergy, OilThermal
from tpjb.pad.coupling import PAD_SHARE, FilmCoupledConduction

K_P = 45.0
OIL = OilThermal(863.5, 1900.0, 0.13)


def _coupling(fm, h):
    fe = FilmEnergy.from_keywords(fm, h, np.zeros(fm.n_nodes), 0.02, 10.0, OIL, pad_nusselt=6.0,
                                  journal_nusselt=6.0)
    return fe.pad_coupling_matrix()


def test_shell_closed_form_series_resistance():
    fm, pm = pad(n_c=24, n_a=1, n_r=2)
    h = 60e-6
    M = _coupling(fm, np.full(fm.n_nodes, h))
    alpha = 6.0 * OIL.conductivity / h
    cond = FilmCoupledConduction(pm, K_P, 0.5 * alpha, dirichlet=("back",))
    T_bar, T_j, T_b = 80.0, 65.0, 50.0
    res = cond.solve([M], np.full((1, fm.n_nodes), T_bar), T_j, 0.0, T_b)
    a = pm.pad_radius
    b = a + pm.thickness
    width = pm.coords[:, 2].max()
    A_film = fm.arc_length * width
    T_eff = 1.5 * (T_bar - T_j / 3.0)
    Q = (T_eff - T_b) / (1.0 / (PAD_SHARE * alpha * A_film) + np.log(b / a) / (K_P * pm.arc * width))
    assert res.heat_from_film[0] == pytest.approx(2.0 * Q, rel=1e-4)        # full pad (half model)
    T_face = T_eff - Q / (PAD_SHARE * alpha * A_film)
    np.testing.assert_allclose(res.face_temperature[0], T_face, atol=1e-4 * (T_eff - T_b))
    assert res.heat_out_back[0] == pytest.approx(res.heat_from_film[0], rel=1e-6)


def test_cg_matches_direct_solve_and_balances():
    fm, pm = pad(n_c=10, n_a=4, n_r=2)
    y = fm.nodes[:, 0] / fm.arc_length
    hs = [80e-6 * (1.0 - 0.6 * y), 50e-6 * (1.0 + 0.3 * y)]                # two pads, other films
    Ms = [_coupling(fm, h) for h in hs]
    T_film = np.stack([60.0 + 30.0 * y, 55.0 + 10.0 * y**2])
    T_lead = np.array([52.0, 54.0])
    cond = FilmCoupledConduction(pm, K_P, 4.0 * OIL.conductivity / 102e-6)
    res = cond.solve(Ms, T_film, 58.0, T_lead, 50.0, rtol=1e-12)
    F = pm.film_to_pad
    E = sp.csr_matrix((np.ones(len(F)), (F, np.arange(len(F)))), shape=(pm.n_nodes, len(F)))
    for k in range(2):
        A = (cond.K + E @ (PAD_SHARE * Ms[k]) @ E.T).tocsr()
        b = E @ (Ms[k] @ (T_film[k] - 58.0 / 3.0))
        T = np.zeros(pm.n_nodes)
        T[cond._back] = 50.0
        T[cond._leading] = T_lead[k]
        free = cond.free
        T[free] = spla.spsolve(A[free][:, free].tocsc(), b[free] - A[free][:, cond.fixed] @ T[cond.fixed])
        np.testing.assert_allclose(res.temperature[k], T, atol=1e-6)
        out = res.heat_out_back[k] + res.heat_out_leading[k]
        assert out == pytest.approx(res.heat_from_film[k], rel=1e-6)
    assert res.heat_from_film[0] > 0


def test_uniform_state_carries_no_heat():
    fm, pm = pad(n_c=8, n_a=2, n_r=1)
    M = _coupling(fm, np.full(fm.n_nodes, 70e-6))
    cond = FilmCoupledConduction(pm, K_P, 5000.0)
    res = cond.solve([M], np.full((1, fm.n_nodes), 50.0), 50.0, 50.0, 50.0)
    np.testing.assert_allclose(res.temperature, 50.0, atol=1e-9)
    assert abs(res.heat_from_film[0]) < 1e-9
