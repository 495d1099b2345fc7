"""Sparse direct factorisation reused across solves (docs/pads.md).

SuperLU (``scipy.sparse.linalg.splu``) on a matrix pre-permuted with the pad grid's nested
dissection ordering (:func:`tpjb.mesh.pad.nested_dissection`), natural column order and diagonal
pivoting (the systems here are symmetric positive definite), which is about five times faster than
SuperLU's own orderings on the paper mesh.
"""

from __future__ import annotations

import logging

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as sla

log = logging.getLogger(__name__)


def dof_permutation(node_order: np.ndarray, dofs: np.ndarray, n_comp: int) -> np.ndarray:
    """Positions within ``dofs`` (sorted unknown indices) in the order given by ``node_order``.

    Unknown ``n_comp·node + c``; unknowns not in ``dofs`` are skipped.
    """
    d = (n_comp * np.asarray(node_order)[:, None] + np.arange(n_comp)).ravel()
    pos = np.searchsorted(dofs, d)
    pos = np.clip(pos, 0, len(dofs) - 1)
    keep = dofs[pos] == d
    return pos[keep]


class SparseFactor:
    """LU factors of a sparse SPD matrix ``A`` in a given elimination order.

    Parameters
    ----------
    A : (n, n) sparse matrix.
    perm : (n,) elimination order (a permutation of ``range(n)``), or None for SuperLU's MMD.
    pivot : SuperLU's diagonal pivot threshold (0: always the diagonal, for SPD matrices; a small
        value such as 0.1 keeps the order for a non-symmetric, diagonally strong matrix).

    ordered : ``A`` is already in its elimination order (SuperLU's natural order; ``perm`` is
        then ignored): no permuted copy is made.
    single : (with ``perm`` or ``ordered``) factorise in single precision and solve by iterative refinement in
        double precision (x ← x + LU₃₂⁻¹(b − A x) until ‖b − A x‖ ≤ ``REFINE_RTOL`` ‖b‖, at most
        ``REFINE_STEPS`` steps): the double-precision solution at about 0.6× the factorisation time where
        cond(A) ≪ 1/ε₃₂ ≈ 10⁷ (the cross-film film–pad systems: 3–4 steps). Where the refinement
        does not reach its tolerance a double-precision factorisation is made and used from then
        on (logged; ``fallbacks`` counts them).
    """

    #: relative residual of the refined single-precision solves
    REFINE_RTOL = 1e-12
    #: refinement steps before the double-precision factorisation is made instead
    REFINE_STEPS = 8

    def __init__(self, A: sp.spmatrix, perm: np.ndarray | None = None, pivot: float = 0.0,
                 single: bool = False, ordered: bool = False) -> None:
        A = A if sp.isspmatrix_csc(A) else sp.csc_matrix(A)
        self.n = A.shape[0]
        self.fallbacks = 0
        self._pivot, self._A, self._perm = pivot, None, None
        if single and perm is None and not ordered:
            raise ValueError("a single-precision factorisation needs an elimination order (perm)")
        if perm is None and not ordered:
            self._lu = sla.splu(A, permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=pivot,
                                options=dict(SymmetricMode=True))
        else:
            if ordered:
                Ap = A
            else:
                perm = np.asarray(perm)
                if perm.shape != (self.n,):
                    raise ValueError(f"perm has shape {perm.shape}, expected ({self.n},)")
                self._perm = perm
                Ap = A[perm][:, perm].tocsc()
            if single:
                self._A = Ap.tocsr()                  # for the residuals, in the LU's order
            self._lu = sla.splu(Ap.astype(np.float32) if single else Ap, permc_spec="NATURAL",
                                diag_pivot_thresh=pivot, options=dict(SymmetricMode=True))

    @property
    def nnz(self) -> int:
        """Entries SuperLU stores for L and U (its supernodal count, a little above nnz(L) + nnz(U);
        read without building copies of the factors)."""
        return int(self._lu.nnz)

    def solve(self, b: np.ndarray) -> np.ndarray:
        """Solve A x = b for one (n,) or several (n, k) right-hand sides."""
        b = np.asarray(b, dtype=float)
        if self._perm is None:
            return self._lu.solve(b) if self._A is None else self._refine(b)
        x = np.empty_like(b)
        bp = np.ascontiguousarray(b[self._perm])
        x[self._perm] = self._lu.solve(bp) if self._A is None else self._refine(bp)
        return x

    @property
    def single(self) -> bool:
        """Whether the factors are in single precision (not replaced by a double-precision LU)."""
        return self._A is not None

    def precondition(self, b: np.ndarray) -> np.ndarray:
        """The factors' own back-substitution in their precision, without refinement: for a
        (flexible) Krylov method that corrects its error; :meth:`solve` for double-precision factors."""
        if self._A is None:
            return self.solve(b)
        b = np.asarray(b, dtype=float)
        bp = b if self._perm is None else b[self._perm]
        y = self._lu.solve(np.asarray(bp, dtype=np.float32)).astype(float)
        if self._perm is None:
            return y
        x = np.empty_like(y)
        x[self._perm] = y
        return x

    def _refine(self, b: np.ndarray) -> np.ndarray:
        """Iterative refinement of the single-precision solution in double precision (permuted
        order); the double-precision factorisation replaces the single one where it stalls."""
        A, lu = self._A, self._lu
        x = lu.solve(b.astype(np.float32)).astype(float)
        tol = self.REFINE_RTOL * np.linalg.norm(b, axis=0)
        r = b - A @ x
        for _ in range(self.REFINE_STEPS):
            if np.all(np.linalg.norm(r, axis=0) <= tol):
                return x
            x += lu.solve(r.astype(np.float32))
            r = b - A @ x
        if np.all(np.linalg.norm(r, axis=0) <= tol):
            return x
        rel = float(np.max(np.linalg.norm(r, axis=0) / np.maximum(tol / self.REFINE_RTOL, 1e-300)))
        log.warning("single-precision LU: refinement reached a relative residual of %.1e after %d "
                    "steps (tolerance %.0e); factorising in double precision", rel,
                    self.REFINE_STEPS, self.REFINE_RTOL)
        self.fallbacks += 1
        self._lu = sla.splu(A.tocsc(), permc_spec="NATURAL", diag_pivot_thresh=self._pivot,
                            options=dict(SymmetricMode=True))
        self._A = None
        return self._lu.solve(b)

    def operator(self) -> sla.LinearOperator:
        """The inverse as a :class:`scipy.sparse.linalg.LinearOperator` (for ``eigsh``'s OPinv)."""
        return sla.LinearOperator((self.n, self.n), matvec=self.solve, dtype=float)


class RecyclingSolver:
    """Solves A x = b for a sequence of slowly changing right-hand sides, reusing earlier solutions.

    The solutions of earlier direct solves span a basis V, kept A-orthonormal (Vᵀ A V = I) with
    W = A V stored alongside (W is the matching right-hand sides, so A itself is not needed). For a
    new b the Galerkin approximation x_r = V Vᵀ b — the best approximation of x in the energy norm
    from that span — is accepted when its relative residual ‖b − W Vᵀ b‖/‖b‖ is at most ``rtol``;
    otherwise ``factor`` solves directly and the solution joins the basis (two Gram–Schmidt passes;
    the oldest vector is dropped beyond ``max_basis``). Columns of an (n, k) right-hand side are
    tested one by one; the ones that fail are solved directly together.

    The outer ETHD loop feeds it the pads' thermal loads, which change less and less from one
    iteration to the next, so after the first few iterations most solves are projections
    (``stats``).

    Parameters
    ----------
    factor : factorisation of the SPD matrix A (anything with ``solve(b)`` for (n,) or (n, k)).
    rtol : accepted relative residual of a projected solution; 0 disables the projection.
    max_basis : largest number of basis vectors kept.
    """

    def __init__(self, factor, rtol: float = 1e-3, max_basis: int = 40) -> None:
        if rtol < 0:
            raise ValueError(f"rtol must be >= 0, got {rtol}")
        if max_basis < 1:
            raise ValueError(f"max_basis must be >= 1, got {max_basis}")
        self.factor = factor
        self.rtol = float(rtol)
        self.max_basis = int(max_basis)
        self.stats = {"direct": 0, "projected": 0}
        self.forget()

    def forget(self) -> None:
        """Drop the basis (the next solve is direct)."""
        self._V: np.ndarray | None = None
        self._W: np.ndarray | None = None

    @property
    def basis_size(self) -> int:
        return 0 if self._V is None else self._V.shape[1]

    def solve(self, b: np.ndarray) -> np.ndarray:
        """x with A x ≈ b for (n,) or (n, k) ``b`` (class docstring for the accuracy)."""
        b = np.asarray(b, dtype=float)
        B = b.reshape(b.shape[0], -1)
        X = np.empty_like(B)
        direct = np.ones(B.shape[1], dtype=bool)
        if self._V is not None and self.rtol > 0:
            a = self._V.T @ B
            res = np.linalg.norm(B - self._W @ a, axis=0)
            direct = res > self.rtol * np.linalg.norm(B, axis=0)
            X[:, ~direct] = self._V @ a[:, ~direct]
            self.stats["projected"] += int(np.count_nonzero(~direct))
        if direct.any():
            X[:, direct] = np.asarray(self.factor.solve(B[:, direct])).reshape(B.shape[0], -1)
            self.stats["direct"] += int(np.count_nonzero(direct))
            if self.rtol > 0:
                for j in np.flatnonzero(direct):
                    self._add(X[:, j], B[:, j])
        return X.reshape(b.shape)

    def _add(self, x: np.ndarray, b: np.ndarray) -> None:
        x, b = x.copy(), b.copy()
        energy = float(x @ b)
        if not energy > 0.0:
            return
        if self._V is not None:
            for _ in range(2):
                c = self._W.T @ x
                x -= self._V @ c
                b -= self._W @ c
        e = float(x @ b)
        if e <= 1e-20 * energy:               # already in the span
            return
        x /= np.sqrt(e)
        b /= np.sqrt(e)
        if self._V is None:
            self._V, self._W = x[:, None], b[:, None]
        else:
            self._V = np.column_stack([self._V[:, -(self.max_basis - 1):] if self.max_basis > 1
                                       else self._V[:, :0], x])
            self._W = np.column_stack([self._W[:, -(self.max_basis - 1):] if self.max_basis > 1
                                       else self._W[:, :0], b])


def columns_product(A, X: np.ndarray) -> np.ndarray:
    """A X for an (n, k) block, one sparse product per column (SciPy's CSR product of a block is
    slower than k products of contiguous vectors)."""
    X = np.asarray(X, dtype=float)
    return np.stack([A @ np.ascontiguousarray(x) for x in X.T], axis=1)


def block_gmres(A, B: np.ndarray, X0: np.ndarray, precondition, rtol: float, maxiter: int,
                predict_from: int = 3, forcing: float = 0.0) -> tuple[np.ndarray, int, bool]:
    """GMRES for several right-hand sides in lockstep, right-preconditioned, without restart.

    Each column of ``B`` (n, k) has its own Krylov space and least-squares problem (Givens
    rotations), but every iteration applies ``precondition`` (a callable on (n, k) blocks, e.g.
    :meth:`SparseFactor.solve`) to the k new directions at once: a sparse LU's back-substitution of
    a block costs about half of k single ones. The preconditioned directions are kept (flexible
    GMRES), so an inexact preconditioner (a single-precision LU) is allowed. Right preconditioning
    makes the monitored residual the true one, ‖b − A x‖; a column counts as solved at
    ‖b − A x‖ ≤ max(``rtol`` ‖b‖, ``forcing`` ‖b − A x₀‖), and the result's residuals are recomputed
    before they are accepted.

    Parameters
    ----------
    A : (n, n) sparse matrix (anything with ``@`` on (n, k) arrays).
    B, X0 : (n, k) right-hand sides and initial guesses.
    precondition : x ↦ M⁻¹ x for (n, k) arrays, M ≈ A.
    rtol : relative residual of each column.
    maxiter : largest number of iterations.
    predict_from : from this iteration on, stop early (not converged) when the residual's
        geometric decrease over the last two iterations would need more than ``maxiter``
        iterations (the caller then solves another way); 0 never.
    forcing : the reduction of the initial residual that suffices where it is above ``rtol`` ‖b‖
        (an inexact-Newton forcing term for an outer iteration whose update is still large; 0:
        always ``rtol``).

    Returns
    -------
    X : (n, k) solutions (the best iterate where not converged).
    iterations : iterations made (preconditioner applications).
    converged : whether every column reached ``rtol``.
    """
    B = np.asarray(B, dtype=float)
    n, k = B.shape
    X = np.array(X0, dtype=float, copy=True)
    bnorm = np.linalg.norm(B, axis=0)
    X[:, bnorm == 0.0] = 0.0
    R = B - columns_product(A, X)
    beta = np.linalg.norm(R, axis=0)
    target = np.maximum(rtol * bnorm, forcing * beta)
    active = beta > target
    if not active.any():
        return X, 0, True
    # the Krylov vectors as (k, n) rows: one contiguous vector per right-hand side for the products
    # (k sparse products of a vector are faster than one of an (n, k) block), and V[j].T in the
    # column-major layout of the LU's block solve
    V = np.zeros((maxiter + 1, k, n))
    Z = np.zeros((maxiter, k, n))
    H = np.zeros((maxiter + 1, maxiter, k))          # rotated to upper triangular as it grows
    cs, sn = np.zeros((maxiter, k)), np.zeros((maxiter, k))
    g = np.zeros((maxiter + 1, k))                   # rotated β e₁
    g[0] = beta
    V[0] = (R / np.where(beta > 0.0, beta, 1.0)).T
    steps = np.zeros(k, dtype=np.int64)              # the iteration at which a column stopped
    history = [beta]
    j = 0
    for j in range(1, maxiter + 1):
        c = j - 1                                    # the new column of H
        Z[c] = np.asarray(precondition(V[c].T)).reshape(n, k).T
        W = np.stack([A @ z for z in Z[c]])
        for _ in range(2):                           # classical Gram–Schmidt, twice
            h = np.einsum("jkn,kn->jk", V[:j], W)
            W -= np.einsum("jkn,jk->kn", V[:j], h)
            H[:j, c] += h
        hn = np.linalg.norm(W, axis=1)
        H[j, c] = hn
        keep = active & (hn > 0.0)
        V[j] = np.where(keep[:, None], W / np.where(hn > 0.0, hn, 1.0)[:, None], 0.0)
        for i in range(c):                           # earlier rotations on the new column
            a, b = H[i, c].copy(), H[i + 1, c].copy()
            H[i, c], H[i + 1, c] = cs[i] * a + sn[i] * b, -sn[i] * a + cs[i] * b
        rho = np.hypot(H[c, c], H[j, c])
        safe = np.where(rho > 0.0, rho, 1.0)
        cs[c], sn[c] = np.where(rho > 0.0, H[c, c] / safe, 1.0), np.where(rho > 0.0, H[j, c] / safe, 0.0)
        H[c, c], H[j, c] = rho, 0.0
        g[j], g[c] = -sn[c] * g[c], cs[c] * g[c]
        res = np.where(active, np.abs(g[j]), history[-1])
        history.append(res)
        steps[active] = j
        active &= (res > target) & (hn > 0.0)
        if not active.any():
            break
        if predict_from and j >= max(predict_from, 2):
            rate = (np.log(res[active]) - np.log(history[-3][active])) / 2.0
            need = np.where(rate < 0.0, np.log(target[active] / res[active]) / np.minimum(rate, -1e-300),
                            np.inf)
            if np.any(j + need > maxiter + 0.5):
                break
    for col in np.flatnonzero(steps):
        m = steps[col]
        y = np.linalg.solve(np.triu(H[:m, :m, col]), g[:m, col])
        X[:, col] += y @ Z[:m, col]
    converged = bool(np.all(np.linalg.norm(B - columns_product(A, X), axis=0) <= target * (1.0 + 1e-6)))
    return X, j, converged
