"""The cross-film system's fixed sparsity and its unit-load solver (:mod:`tpjb.film.cross_film_system`,
:func:`tpjb.pad.linalg.block_gmres`; docs/theory/energy.md §11).

References and tolerances:

* Direct sparse solve of the same system: on the injected test pad (40 bar) coupled to its Hex20 pad,
  the element matrices are summed here by SciPy's COO → CSR conversion (the pad's conduction mapped
  onto the film face and the pad's other nodes), the Dirichlet values (journal, leading face, back)
  eliminated and the rest solved by ``spsolve``; the problem's temperatures (fixed pattern, nested-
  dissection elimination order, superposed unit responses) equal that to round-off (asserted 1e-9 K
  on a ~60 K field), and so do its journal and pad heats (their reactions recomputed from the COO
  matrix, 1e-9 relative).
* The pattern is built once: a second outer iteration of the same pad (another viscosity) and
  another pad on the same meshes get the same object; a different pad model gets its own.
* GMRES in lockstep against ``spsolve`` on a sparse non-symmetric matrix, preconditioned by the exact
  LU of a 10 % perturbation of it: every column within its relative-residual tolerance (1e-10), a
  zero right-hand side gives zero; with a forcing term each column stops at that fraction of its
  start's residual and no later than without; a hopeless budget is abandoned early by the rate
  prediction; a single-precision LU as preconditioner still reaches 1e-10 (flexible GMRES keeps the
  preconditioned directions, so the preconditioner's rounding does not stall it).
* The recycled start: a right-hand side whose solution lies in the span of the kept solutions is
  solved exactly by the least-residual combination (1e-10), and no other combination has a smaller
  residual than it (the newest solution alone, checked).
"""

import numpy as np
import pytest
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from test_energy_pad import D0, L0, MU, MU_INJ, OIL, U, _pad, _reynolds

from tpjb.film.cross_film_system import recycled_guess
from tpjb.film.energy import Injection
from tpjb.film.energy.geometry import mesh_geometry
from tpjb.film.energy3d import CrossFilmEnergy
from tpjb.mesh.pad import build_pad_mesh
from tpjb.pad import PadConduction
from tpjb.pad.linalg import SparseFactor, block_gmres


def coupled_case():
    """The loaded, injected test pad (40 bar) and its Hex20 pad with the paper's leading and back
    faces: mesh, h, p, injection, pad conduction and the problem's keywords."""
    m, holes, h = _pad(20, 6, True, True)
    p, p_raw = _reynolds(m, h, holes, 40e5)
    inj = Injection(holes, D0, L0, 40e5, MU_INJ, 50.0)
    pm = build_pad_mesh(m, pad_clearance=121e-6, assembled_clearance=102e-6, thickness=10.312e-3,
                        n_radial=2)
    cond = PadConduction(pm, 45.0, dirichlet=("leading", "back"))
    kw = dict(p_injection=p_raw, layers=8, T_journal_c=60.0, pad=cond, T_back_c=50.0)
    return m, h, p, inj, cond, kw


def _coo_matrix(e: CrossFilmEnergy, inj) -> sp.csr_matrix:
    """The problem's matrix summed from its element matrices by SciPy's COO → CSR."""
    blocks = [(e._layer_dofs(g["conn"]), e._group_system(g, pr)[0]) for g, pr in e._groups]
    blocks += e._hole_inflow()
    blocks += e._edge_inflow(mesh_geometry(e.mesh, inj, 4))[0]
    rows, cols, vals = [], [], []
    for dofs, Ke in blocks:
        nd = dofs.shape[-1]
        rows.append(np.broadcast_to(dofs[..., :, None], (*dofs.shape, nd)).ravel())
        cols.append(np.broadcast_to(dofs[..., None, :], (*dofs.shape, nd)).ravel())
        vals.append(Ke.ravel())
    Kp = sp.coo_matrix(e.pad.K)
    rows.append(e._gmap[Kp.row])
    cols.append(e._gmap[Kp.col])
    vals.append(Kp.data)
    return sp.coo_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
                         shape=(e.n_tot, e.n_tot)).tocsr()


def test_coupled_problem_equals_the_direct_sparse_solve_of_its_coo_assembly():
    m, h, p, inj, cond, kw = coupled_case()
    e = CrossFilmEnergy(m, h, p, MU, U, OIL, inj, **kw)
    K = _coo_matrix(e, inj)
    T_in = 55.0
    s = e.solve(T_in)
    fs = e._fixed_sets
    T_fixed = np.zeros(e.n_tot)
    T_fixed[fs["journal"]] = 60.0
    T_fixed[fs["leading"]] = T_in
    T_fixed[fs["back"]] = 50.0
    fixed = np.zeros(e.n_tot, dtype=bool)
    fixed[np.concatenate(list(fs.values()))] = True
    free = np.flatnonzero(~fixed)
    load = e.f + e._b["hole"] + T_in * (e._b["leading"] + e._b["other"])
    T = T_fixed.copy()
    T[free] = spla.spsolve(K[free][:, free].tocsc(), load[free] - K[free] @ T_fixed)
    levels = T[:e.n_dof].reshape(e.M + 1, m.n_nodes).T
    assert np.max(np.abs(levels)) > 50.0
    np.testing.assert_allclose(s.T_levels, levels, rtol=0.0, atol=1e-9)
    np.testing.assert_allclose(s.T_pad_c, T[e._gmap], rtol=0.0, atol=1e-9)
    r = K @ T - load
    q_j = -r[fs["journal"]].sum() * m.area_factor
    q_p = -(r[fs["leading"]].sum() + r[fs["back"]].sum()) * m.area_factor
    assert s.heat_to_journal == pytest.approx(q_j, rel=1e-9)
    assert s.heat_to_pad == pytest.approx(q_p, rel=1e-9)


def test_pattern_is_built_once_per_mesh_rule_and_pad():
    m, h, p, inj, cond, kw = coupled_case()
    a = CrossFilmEnergy(m, h, p, MU, U, OIL, inj, **kw)
    b = CrossFilmEnergy(m, h, p, 1.1 * MU, U, OIL, inj, **kw, reuse=a)
    c = CrossFilmEnergy(m, 1.05 * h, p, MU, U, OIL, inj, **kw)          # another pad's film
    assert b._x.pattern is a._x.pattern and c._x.pattern is a._x.pattern
    other = PadConduction(cond.mesh, 45.0, dirichlet=("back",))
    d = CrossFilmEnergy(m, h, p, MU, U, OIL, inj, **{**kw, "pad": other})
    assert d._x.pattern is not a._x.pattern
    assert d._x.pattern.fixed.size < a._x.pattern.fixed.size


def _system(n=400, seed=4):
    rng = np.random.default_rng(seed)
    A = (sp.random(n, n, 0.02, random_state=rng) + sp.diags(np.full(n, 3.0))).tocsr()
    A0 = (A + 0.1 * sp.random(n, n, 0.02, random_state=rng)).tocsr()       # last iteration's matrix
    B = rng.standard_normal((n, 3))
    B[:, 1] = 0.0
    return A, A0, B


def test_block_gmres_reaches_the_direct_solution_of_each_column():
    A, A0, B = _system()
    lu = SparseFactor(A0)
    X, its, ok = block_gmres(A, B, np.ones_like(B), lu.solve, 1e-10, 40)
    exact = spla.spsolve(A.tocsc(), B)
    assert ok and 3 <= its < 40
    res = np.linalg.norm(B - A @ X, axis=0)
    assert np.all(res <= 1e-10 * np.linalg.norm(B, axis=0))
    assert np.all(X[:, 1] == 0.0)
    np.testing.assert_allclose(X, exact, rtol=0.0, atol=1e-8 * np.abs(exact).max())


def test_block_gmres_forcing_stops_at_its_share_of_the_start_residual():
    A, A0, B = _system()
    lu = SparseFactor(A0)
    X0 = np.zeros_like(B)
    r0 = np.linalg.norm(B - A @ X0, axis=0)
    X, its, ok = block_gmres(A, B, X0, lu.solve, 1e-10, 40, forcing=1e-4)
    _, its_exact, _ = block_gmres(A, B, X0, lu.solve, 1e-10, 40)
    assert ok and its < its_exact
    assert np.all(np.linalg.norm(B - A @ X, axis=0) <= 1e-4 * r0 * (1 + 1e-6))


def test_block_gmres_gives_up_early_on_a_hopeless_budget():
    A, _, B = _system()
    weak = sp.diags(1.0 / A.diagonal())
    X, its, ok = block_gmres(A, B, np.zeros_like(B), lambda v: weak @ v, 1e-10, 12)
    assert not ok and its < 12


def test_block_gmres_with_single_precision_factors_does_not_stall():
    A, A0, B = _system()
    lu32 = SparseFactor(A, np.arange(A.shape[0]), pivot=0.1, single=True)
    X, its, ok = block_gmres(A, B, np.zeros_like(B), lambda v: lu32._lu.solve(v.astype(np.float32)),
                             1e-12, 20)
    assert ok and its <= 6
    np.testing.assert_allclose(X, spla.spsolve(A.tocsc(), B), rtol=0.0, atol=1e-10)


def test_recycled_guess_is_exact_in_the_span_and_least_residual():
    A, _, B = _system()
    rng = np.random.default_rng(7)
    history = [rng.standard_normal((A.shape[0], 3)) for _ in range(3)]
    S = np.hstack(history)
    target = S @ rng.standard_normal((9, 2))
    X = recycled_guess(A, A @ target, history)
    np.testing.assert_allclose(X, target, rtol=0.0, atol=1e-10 * np.abs(target).max())
    Bn = B + 0.1 * (A @ history[-1])
    X = recycled_guess(A, Bn, history)
    assert np.all(np.linalg.norm(Bn - A @ X, axis=0) <= np.linalg.norm(Bn - A @ history[-1], axis=0))
