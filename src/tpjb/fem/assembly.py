"""Vectorised geometry and sparse assembly for all elements at once (every element at once).

``element_gradients`` maps reference derivatives to global ones for every element and Gauss point in
two batched matrix products; ``Assembler`` precomputes, once per connectivity, where each entry of
the stacked element matrices lands in the CSR data array, so re-assembly with new coefficients is
one ``np.bincount``.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp


def element_gradients(coords: np.ndarray, conn: np.ndarray,
                      dN_ref: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Global shape-function gradients and Jacobian determinants.

    Parameters
    ----------
    coords : (n_nodes, d) nodal coordinates [m].
    conn : (n_el, n_en) element connectivity.
    dN_ref : (nq, n_en, d) reference derivatives at the quadrature points.

    Returns
    -------
    dN : (n_el, nq, n_en, d) derivatives with respect to the global coordinates [1/m].
    detJ : (n_el, nq) Jacobian determinants [m^d]; raises if any is not positive.
    """
    xe = coords[conn]                                   # (ne, nen, d)
    J = np.matmul(xe.transpose(0, 2, 1)[:, None], dN_ref[None])   # J[e, q, d, D] = ∂x_d/∂ξ_D
    detJ = np.linalg.det(J)
    if np.any(detJ <= 0.0):
        bad = int(np.argmin(detJ.min(axis=1)))
        raise ValueError(f"element {bad} has a non-positive Jacobian (inverted or degenerate mesh)")
    Jinv = np.linalg.inv(J)                              # Jinv[D, d] = ∂ξ_D/∂x_d
    dN = np.matmul(dN_ref[None], Jinv)                  # (ne, nq, nen, d)
    return dN, detJ


class Assembler:
    """Scatter stacked element matrices (n_el, n_en, n_en) into a fixed CSR pattern.

    Parameters
    ----------
    conn : (n_el, n_en) connectivity of the (scalar) unknowns.
    n_dofs : total number of unknowns.
    dof_map : optional (n_dofs,) map to the unknowns kept in the system (their new index, or −1
        for a dropped unknown, e.g. a homogeneous Dirichlet node). Entries in dropped rows or
        columns are discarded; the assembled system has ``dof_map.max() + 1`` unknowns.
    """

    def __init__(self, conn: np.ndarray, n_dofs: int, dof_map: np.ndarray | None = None) -> None:
        conn = np.asarray(conn, dtype=np.int64)
        if dof_map is not None:
            conn = np.asarray(dof_map, dtype=np.int64)[conn]
            n_dofs = int(np.max(dof_map)) + 1
        self.conn = conn
        self.n_dofs = int(n_dofs)
        n_en = conn.shape[1]
        rows = np.repeat(conn, n_en, axis=1).ravel()
        cols = np.tile(conn, (1, n_en)).ravel()
        self._mat_keep = (rows >= 0) & (cols >= 0)
        self._vec_keep = conn.ravel() >= 0
        self._all_kept = bool(self._mat_keep.all())
        key = rows[self._mat_keep] * self.n_dofs + cols[self._mat_keep]
        unique, self._slot = np.unique(key, return_inverse=True)
        self._indptr = np.searchsorted(unique // self.n_dofs, np.arange(self.n_dofs + 1))
        self._indices = (unique % self.n_dofs).astype(np.int32)
        self._nnz = unique.size
        self._vec_index = conn.ravel()[self._vec_keep]

    def matrix(self, Ke: np.ndarray) -> sp.csr_matrix:
        """CSR matrix from element matrices ``Ke`` (n_el, n_en, n_en)."""
        w = np.asarray(Ke).ravel()
        if not self._all_kept:
            w = w[self._mat_keep]
        data = np.bincount(self._slot, weights=w, minlength=self._nnz)
        return sp.csr_matrix((data, self._indices, self._indptr), shape=(self.n_dofs, self.n_dofs))

    def vector(self, fe: np.ndarray) -> np.ndarray:
        """Assembled vector(s) from element vectors ``fe`` (n_el, n_en[, k]) → (n_dofs[, k])."""
        return scatter_vector(fe, self._vec_index, self._vec_keep, self.n_dofs)


def scatter_vector(fe: np.ndarray, index: np.ndarray, keep: np.ndarray, n: int) -> np.ndarray:
    """Sum element vectors ``fe`` (n_el, n_en[, k]) into (n[, k]) at the kept entries' ``index``."""
    fe = np.asarray(fe)
    if fe.ndim == 2:
        return np.bincount(index, weights=fe.ravel()[keep], minlength=n)
    k = fe.shape[2]
    flat = fe.reshape(-1, k)[keep]
    out = np.empty((n, k))
    for j in range(k):  # a few right-hand sides; the elements are vectorised
        out[:, j] = np.bincount(index, weights=flat[:, j], minlength=n)
    return out
