"""Sparse direct factorisation reused across solves (PHYSICS.md §3.6, §4.3).

SuperLU (``scipy.sparse.linalg.splu``) on a matrix pre-permuted with the pad grid's nested
dissection ordering (:func:`tpjb.mesh.pad.nested_dissection`), natural column order and diagonal
pivoting (the systems here are symmetric positive definite), which is about five times faster than
SuperLU's own orderings on the paper mesh.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as sla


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
    """

    def __init__(self, A: sp.spmatrix, perm: np.ndarray | None = None) -> None:
        A = sp.csc_matrix(A)
        self.n = A.shape[0]
        if perm is None:
            self._perm = None
            self._lu = sla.splu(A, permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0,
                                options=dict(SymmetricMode=True))
        else:
            perm = np.asarray(perm)
            if perm.shape != (self.n,):
                raise ValueError(f"perm has shape {perm.shape}, expected ({self.n},)")
            self._perm = perm
            self._lu = sla.splu(A[perm][:, perm].tocsc(), permc_spec="NATURAL",
                                diag_pivot_thresh=0.0, options=dict(SymmetricMode=True))

    @property
    def nnz(self) -> int:
        """Entries in L + U."""
        return int(self._lu.L.nnz + self._lu.U.nnz)

    def solve(self, b: np.ndarray) -> np.ndarray:
        """Solve A x = b for one (n,) or several (n, k) right-hand sides."""
        b = np.asarray(b, dtype=float)
        if self._perm is None:
            return self._lu.solve(b)
        x = np.empty_like(b)
        x[self._perm] = self._lu.solve(np.ascontiguousarray(b[self._perm]))
        return x

    def operator(self) -> sla.LinearOperator:
        """The inverse as a :class:`scipy.sparse.linalg.LinearOperator` (for ``eigsh``'s OPinv)."""
        return sla.LinearOperator((self.n, self.n), matvec=self.solve, dtype=float)
