"""The sparse linear system of the cross-film energy equation coupled to the pad's conduction
(:mod:`tpjb.film.energy3d`; docs/theory/energy.md §11): its fixed sparsity and its solution for
the unit loads, reusing an earlier outer iteration's factorisation.

* :class:`CrossFilmPattern` — what does not change from one outer iteration (or operating point) to
  the next for an energy mesh, a rule across the film and a pad: the numbering of film levels and
  pad nodes, the Dirichlet sets, the elimination order of the free unknowns (the pad grid's nested
  dissection, each film column after its pad-face node), the CSR pattern of the whole matrix with
  the map from the element matrices' entries into it, the free–free block's CSC pattern in the
  elimination order, and the pad's conduction entries. An outer iteration then only computes the
  element values and scatters them (:meth:`CrossFilmPattern.assemble`, then
  :meth:`~CrossFilmPattern.matrix` for each block it needs). Cached on the identity of the mesh's
  quadrature data, the rule and the pad (:func:`cross_film_pattern`).
* :func:`unit_responses` — K_ff X = B for the 3–4 unit loads at once: GMRES in lockstep
  (:func:`tpjb.pad.linalg.block_gmres`) preconditioned by the previous outer iteration's LU and
  started from the least-residual combination of that pad's earlier solutions, where that costs
  less than a fresh factorisation; else a fresh sparse LU and one block back-substitution.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp

from tpjb.mesh.pad import nested_dissection
from tpjb.pad.linalg import SparseFactor, block_gmres, columns_product

_PATTERNS: dict[tuple, CrossFilmPattern] = {}
_CACHE_SIZE = 4


def _pairs(dofs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Row and column indices of the element matrices (…, nd, nd) on ``dofs`` (…, nd), C order."""
    nd = dofs.shape[-1]
    rows = np.repeat(dofs[..., :, None], nd, axis=-1)
    cols = np.repeat(dofs[..., None, :], nd, axis=-2)
    return rows.ravel(), cols.ravel()


def _compressed(where: np.ndarray, major: np.ndarray, minor: np.ndarray, n_major: int):
    """The entries ``where`` of a matrix sorted into a compressed (CSR/CSC) layout by their
    ``major`` index then their ``minor`` index (both indexed by entry): (order, indices, indptr)."""
    o = where[np.lexsort((minor[where], major[where]))]
    indptr = np.concatenate([[0], np.cumsum(np.bincount(major[o], minlength=n_major))])
    return o, minor[o].astype(np.int32), indptr.astype(np.int32)


class CrossFilmPattern:
    """Fixed sparsity and numbering of one pad's cross-film system (module docstring).

    Parameters
    ----------
    n_nodes, n_levels : film nodes of the energy mesh and levels across the film; film unknown
        ``node + n_nodes · level`` (level 0 at the journal, ``n_levels − 1`` the pad face).
    blocks : the dofs (…, nd) of each group of element matrices (…, nd, nd) that
        :meth:`assemble` receives, in that order.
    pad : :class:`tpjb.pad.conduction.PadConduction` in perfect contact at the pad face, or None.
    """

    def __init__(self, n_nodes: int, n_levels: int, blocks: list[np.ndarray], pad=None) -> None:
        n, M = int(n_nodes), int(n_levels) - 1
        self.n_dof = n * (M + 1)
        fixed_sets = {"journal": np.arange(n)}
        pairs = [_pairs(d) for d in blocks]
        rows, cols = [r for r, _ in pairs], [c for _, c in pairs]
        n_film_entries = sum(r.size for r in rows)
        n_tot = self.n_dof
        self.gmap = None
        if pad is not None:
            pm = pad.mesh
            face = pm.film_to_pad
            gmap = -np.ones(pm.n_nodes, dtype=np.int64)
            gmap[face] = M * n + np.arange(n)
            rest = np.setdiff1d(np.arange(pm.n_nodes), face)
            gmap[rest] = self.n_dof + np.arange(rest.size)
            n_tot = self.n_dof + rest.size
            Kp = sp.coo_matrix(pad.K)                 # conduction + Robin faces, if any
            rows.append(gmap[Kp.row])
            cols.append(gmap[Kp.col])
            taken = face
            for name in pad.dirichlet:                # priority order of the pad model
                if name == "film":
                    raise ValueError("the coupled pad must not have a Dirichlet film face")
                nodes = np.setdiff1d(pm.node_sets[name], taken)
                taken = np.union1d(taken, nodes)
                fixed_sets[name] = gmap[nodes]
            self.gmap = gmap
            self.robin_K = sp.csr_matrix(pad.K - pad.K_conduction)
            self.robin_load = sum(pad.robin_load.values(), np.zeros(pm.n_nodes))
        self.n_tot = n_tot
        # the whole matrix's CSR pattern and where each entry of the element matrices goes
        key = np.concatenate(rows) * n_tot + np.concatenate(cols)
        ukey, slot = np.unique(key, return_inverse=True)
        self._slot = slot[:n_film_entries]
        self._pad_data = np.zeros(ukey.size)
        if pad is not None:
            np.add.at(self._pad_data, slot[n_film_entries:], Kp.data)
        r, c = ukey // n_tot, ukey % n_tot
        self._indices = c.astype(np.int32)
        self._indptr = np.concatenate([[0], np.cumsum(np.bincount(r, minlength=n_tot))]).astype(np.int32)
        # free unknowns in the elimination order; fixed ones as the Dirichlet sets list them
        self.fixed_sets = fixed_sets
        self.fixed = np.concatenate(list(fixed_sets.values()))
        is_fixed = np.zeros(n_tot, dtype=bool)
        is_fixed[self.fixed] = True
        self.free = self._elimination_order(pad, n, M, is_fixed)
        pos = -np.ones(n_tot, dtype=np.int64)
        pos[self.free] = np.arange(self.free.size)
        fpos = -np.ones(n_tot, dtype=np.int64)
        fpos[self.fixed] = np.arange(self.fixed.size)
        nf, nx = self.free.size, self.fixed.size
        ff = np.flatnonzero((pos[r] >= 0) & (pos[c] >= 0))
        fd = np.flatnonzero((pos[r] >= 0) & (fpos[c] >= 0))
        # (positions in the whole matrix's data, indices, indptr) of the blocks: the free–free
        # block as CSC (for SuperLU) and as CSR (for products), the free–fixed block as CSR
        self._blocks = {"ff_csc": _compressed(ff, pos[c], pos[r], nf),
                        "ff_csr": _compressed(ff, pos[r], pos[c], nf),
                        "fd_csr": _compressed(fd, pos[r], fpos[c], nf)}
        self._shapes = {"ff_csc": (nf, nf), "ff_csr": (nf, nf), "fd_csr": (nf, nx)}

    def _elimination_order(self, pad, n: int, M: int, is_fixed: np.ndarray) -> np.ndarray:
        """Free unknowns in elimination order. With a coupled pad: each pad node in the pad grid's
        nested-dissection order; a film-face node brings its film column (levels 1 … M, level M being
        the face itself), any other node its own unknown (13× less time than SuperLU's COLAMD on the
        paper mesh). Without: ascending (SuperLU's minimum degree orders them)."""
        if pad is None:
            return np.flatnonzero(~is_fixed)
        pm = pad.mesh
        face_index = -np.ones(pm.n_nodes, dtype=np.int64)
        face_index[pm.film_to_pad] = np.arange(n)
        order = nested_dissection(pm.grid_index)
        a = face_index[order]
        rep = np.where(a >= 0, M, 1)
        which = np.repeat(np.arange(order.size), rep)
        level = np.arange(which.size) - np.repeat(np.cumsum(rep) - rep, rep) + 1
        seq = np.where(a[which] >= 0, a[which] + n * level, self.gmap[order][which])
        return seq[~is_fixed[seq]]

    def unit(self, *names: str) -> np.ndarray:
        """Indicator on the fixed unknowns (``fixed`` order) of the named Dirichlet sets."""
        v = np.zeros(self.n_tot)
        for nm in names:
            if nm in self.fixed_sets:
                v[self.fixed_sets[nm]] = 1.0
        return v[self.fixed]

    def assemble(self, values: np.ndarray) -> np.ndarray:
        """The whole matrix's CSR data from the element matrices' entries ``values`` (the blocks'
        matrices raveled and concatenated in order), the pad's conduction added."""
        if values.size != self._slot.size:
            raise ValueError(f"{values.size} element-matrix entries for a pattern of {self._slot.size}")
        return np.bincount(self._slot, weights=values, minlength=self._pad_data.size) + self._pad_data

    def matrix(self, data: np.ndarray, block: str = "K") -> sp.spmatrix:
        """A matrix of the data of :meth:`assemble`: ``K`` the whole matrix (CSR), ``ff_csc`` and
        ``ff_csr`` its free–free block (free unknowns in elimination order), ``fd_csr`` its
        free–fixed block."""
        if block == "K":
            A = sp.csr_matrix((data, self._indices, self._indptr), shape=(self.n_tot, self.n_tot))
        else:
            where, indices, indptr = self._blocks[block]
            fmt = sp.csc_matrix if block.endswith("csc") else sp.csr_matrix
            A = fmt((data[where], indices, indptr), shape=self._shapes[block])
        A.has_sorted_indices = True
        A.has_canonical_format = True
        return A


def cross_film_pattern(geometry: dict, rule_key: tuple, pad, build) -> CrossFilmPattern:
    """The pattern for the mesh quadrature data ``geometry`` (the cached dict of
    :func:`tpjb.film.energy.geometry.mesh_geometry`), the cross-film rule ``rule_key`` and ``pad``,
    made by ``build()`` on a miss (the last 4 kept; the entries hold the geometry and the pad, so
    their identities stay valid)."""
    key = (id(geometry), rule_key, id(pad))
    hit = _PATTERNS.get(key)
    if hit is not None and hit.geometry is geometry and hit.pad is pad:
        return hit
    pattern = build()
    pattern.geometry, pattern.pad = geometry, pad
    if len(_PATTERNS) >= _CACHE_SIZE:
        _PATTERNS.pop(next(iter(_PATTERNS)))
    _PATTERNS[key] = pattern
    return pattern


@dataclass
class UnitResponses:
    """Solutions X (free unknowns × loads) of K_ff X = B for named unit loads and what the same pad's
    next outer iteration reuses: the factorisation ``lu`` (fresh or inherited), the ``history`` of
    this pad's solution blocks (newest last) and the GMRES iterations made (0: factorised)."""

    keys: tuple[str, ...]
    X: np.ndarray
    lu: SparseFactor
    pattern: CrossFilmPattern
    history: list[np.ndarray] = field(default_factory=list)
    krylov_iterations: int = 0

    def __getitem__(self, key: str) -> np.ndarray:
        return self.X[:, self.keys.index(key)]

    def __contains__(self, key: str) -> bool:
        return key in self.keys


def recycled_guess(A, B: np.ndarray, history: list[np.ndarray]) -> np.ndarray:
    """The combination of the earlier solutions ``history`` (blocks (n, k)) with the least residual
    ‖B − A X‖ for each column of B (a Galerkin-free least-squares fit: m matrix–vector products and an
    (n, m) least-squares problem, m the vectors kept)."""
    S = np.hstack(history)
    coef = np.linalg.lstsq(columns_product(A, S), B, rcond=1e-12)[0]
    return S @ coef


#: CPU time of a factorisation over that of one block back-substitution (3 loads), per unit of the
#: factor's mean fill per row nnz(L + U)/n (a banded factor of half-bandwidth b costs ~n b² to make and
#: ~n b to apply): measured 14–20 at fill 359 (the paper mesh's film–pad systems, 61–77 ms against
#: 3.8–5.4 ms) and 12–14 at fill 230 (a 12 × 4 × 2 mesh), so ~1/20 of the fill.
FACTOR_TO_SOLVE_PER_FILL = 1.0 / 20.0
#: the same for single-precision factors (:class:`tpjb.pad.linalg.SparseFactor` ``single``), with the
#: 2–3 GMRES iterations that correct their rounding: measured 41 ms to factorise against 4.0 ms per
#: block back-substitution at fill 359 (energy mesh 25 × 8, 8 layers), ~12.5 with the corrections,
#: so ~1/30 of the fill
SINGLE_FACTOR_TO_SOLVE_PER_FILL = 1.0 / 30.0


def factor_to_solve_cost(lu: SparseFactor) -> float:
    """Estimated cost of factorising again over one block back-substitution with ``lu``, from its
    structure and precision (deterministic: a solve does not depend on the machine's load or on what
    ran before)."""
    per_fill = SINGLE_FACTOR_TO_SOLVE_PER_FILL if lu.single else FACTOR_TO_SOLVE_PER_FILL
    return per_fill * lu.nnz / max(lu.n, 1)


def unit_responses(Kff: sp.spmatrix, rhs: dict[str, np.ndarray], pattern: CrossFilmPattern,
                   factorise, previous: UnitResponses | None, *, rtol: float, maxiter: int,
                   share: float, keep: int, forcing: float = 0.0) -> UnitResponses:
    """K_ff X = B for the loads ``rhs`` (name → (n_free,) vector); ``Kff`` for the products (CSR).

    With ``previous`` (the same pad's earlier problem on the same ``pattern`` with the same loads):
    GMRES on all loads in lockstep, preconditioned by its LU and started from the least-residual
    combination of its ``history``, with a budget of ``share`` × (factorisation time / block
    back-substitution cost, :func:`factor_to_solve_cost`) iterations (at most ``maxiter``; at least
    4 or not tried); accepted at
    the relative residual ``rtol`` of each load, or at ``forcing`` times its initial residual where
    that is larger (:func:`tpjb.pad.linalg.block_gmres`). Otherwise, or when GMRES does not converge (or
    will not, by its rate) within the budget, ``factorise()`` (a :class:`SparseFactor` of K_ff)
    and one block back-substitution. ``keep`` solution blocks
    are carried on.
    """
    keys = tuple(rhs)
    B = np.column_stack([rhs[k] for k in keys])
    usable = (previous is not None and previous.pattern is pattern and previous.keys == keys)
    if usable:
        lu = previous.lu
        budget = min(int(maxiter), int(share * factor_to_solve_cost(lu)))
        if budget >= 4:
            X0 = recycled_guess(Kff, B, previous.history)
            X, its, ok = block_gmres(Kff, B, X0, lu.precondition, rtol, budget, forcing=forcing)
            if ok:
                return UnitResponses(keys, X, lu, pattern, (previous.history + [X])[-keep:], its)
    lu = factorise()
    ok = False
    if lu.single:       # single-precision factors: GMRES corrects their rounding (2–3 iterations)
        X, _, ok = block_gmres(Kff, B, np.zeros_like(B), lu.precondition,
                               min(rtol, SparseFactor.REFINE_RTOL), 8)   # as its refined solve
    if not ok:
        X = np.asarray(lu.solve(B)).reshape(B.shape)
    history = previous.history if usable else []
    return UnitResponses(keys, X, lu, pattern, (history + [X])[-keep:], 0)
