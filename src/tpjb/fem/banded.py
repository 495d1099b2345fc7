"""Symmetric banded assembly and Cholesky solves for structured meshes.

Structured film meshes numbered along their short direction have a half-bandwidth of about
1.5 × (node lines across), so the symmetric positive definite Reynolds operator is factorised
fastest as a band (LAPACK ``pbtrf``): O(n kd²) work. Storage is LAPACK's upper form,
``ab[kd + i − j, j] = A[i, j]`` for i ≤ j, held in column-major (Fortran) order, so that the
columns of a block are one contiguous piece of memory that LAPACK factorises in place. Several
independent blocks (the pads of a bearing) are one banded matrix with empty coupling.
"""

from __future__ import annotations

from functools import cached_property

import numpy as np
import scipy.sparse as sp
from scipy.linalg import blas, lapack

from tpjb.fem.assembly import scatter_vector


class BandedAssembler:
    """Scatter element matrices into upper band storage with a fixed slot map.

    Parameters
    ----------
    conn : (n_el, n_en) element connectivity in the *system* numbering; −1 marks a dropped
        unknown (homogeneous Dirichlet), whose rows and columns are discarded.
    n_dofs : number of system unknowns.
    """

    def __init__(self, conn: np.ndarray, n_dofs: int) -> None:
        conn = np.asarray(conn, dtype=np.int64)
        self._conn = conn
        self.n = int(n_dofs)
        kept = conn >= 0
        hi = np.where(kept, conn, -1).max(axis=1)
        lo = np.where(kept, conn, self.n).min(axis=1)
        spans = (hi - lo)[kept.any(axis=1)]                # widest coupling of each element
        self.kd = int(spans.max()) if spans.size else 0
        self._size = (self.kd + 1) * self.n
        vec_keep = conn.ravel() >= 0
        self._vec_keep = vec_keep
        self._vec_index = conn.ravel()[vec_keep]

    @cached_property
    def _slots(self) -> tuple[np.ndarray, np.ndarray]:
        """The kept entries of stacked element matrices (mask) and their band slots (first
        :meth:`matrix` only: a caller that assembles its band otherwise never builds them)."""
        n_en = self._conn.shape[1]
        rows = np.repeat(self._conn, n_en, axis=1).ravel()
        cols = np.tile(self._conn, (1, n_en)).ravel()
        keep = (rows >= 0) & (cols >= 0) & (rows <= cols)
        return keep, band_slot(rows[keep], cols[keep], self.kd)

    @cached_property
    def row_index(self) -> np.ndarray:
        """(kd+1, n) row i of each band slot."""
        j = np.arange(self.n)[None, :]
        r = np.arange(self.kd + 1)[:, None]
        return j - (self.kd - r)

    def matrix(self, Ke: np.ndarray) -> np.ndarray:
        """Band (kd+1, n) of the symmetric matrix assembled from ``Ke`` (n_el, n_en, n_en)."""
        keep, slot = self._slots
        w = np.asarray(Ke).ravel()[keep]
        return band_from_flat(np.bincount(slot, weights=w, minlength=self._size), self.kd, self.n)

    def vector(self, fe: np.ndarray) -> np.ndarray:
        """Assembled vector(s) from element vectors (n_el, n_en[, k]) → (n[, k])."""
        return scatter_vector(fe, self._vec_index, self._vec_keep, self.n)

    def band_of(self, A: sp.spmatrix) -> np.ndarray:
        """Upper band of a sparse symmetric matrix on the same unknowns (entries must fit the band)."""
        A = sp.triu(sp.coo_matrix(A))
        off = A.col - A.row
        if off.size and off.max() > self.kd:
            raise ValueError("matrix does not fit the band of the mesh")
        ab = np.zeros((self.kd + 1, self.n), order="F")
        np.add.at(ab, (self.kd - off, A.col), A.data)
        return ab

    def constrain(self, ab: np.ndarray, fixed: np.ndarray) -> np.ndarray:
        """Copy of ``ab`` with the unknowns where ``fixed`` is True decoupled (unit diagonal)."""
        out = ab.copy(order="F")
        ri = np.clip(self.row_index, 0, self.n - 1)
        mask = fixed[ri] | fixed[None, :]
        out[mask] = 0.0
        out[self.kd, fixed] = 1.0
        return out


def band_slot(rows: np.ndarray, cols: np.ndarray, kd: int) -> np.ndarray:
    """Flat index of entry (row, col), row ≤ col, in column-major band storage (kd+1, n)."""
    return cols * (kd + 1) + kd + rows - cols


def band_from_flat(flat: np.ndarray, kd: int, n: int) -> np.ndarray:
    """The (kd+1, n) column-major band whose entries are ``flat[band_slot(...)]``."""
    return flat[:(kd + 1) * n].reshape(n, kd + 1).T


def band_matvec(ab: np.ndarray, x: np.ndarray) -> np.ndarray:
    """y = A x for symmetric A in upper band storage (BLAS ``sbmv``); x (n,) or (n, k)."""
    kd = ab.shape[0] - 1
    ab = np.asfortranarray(ab, dtype=float)
    with single_thread_blas():
        if x.ndim == 1:
            return blas.dsbmv(kd, 1.0, ab, x)
        return np.column_stack([blas.dsbmv(kd, 1.0, ab, x[:, j]) for j in range(x.shape[1])])


_CONTROLLER = None


def single_thread_blas():
    """Context that runs BLAS/LAPACK on one thread: band factorisations of this size never gain from
    threads, and on a shared machine threaded ``pbtrf`` was observed 10–40× slower."""
    global _CONTROLLER
    if _CONTROLLER is None:
        from threadpoolctl import ThreadpoolController

        _CONTROLLER = ThreadpoolController()
    return _CONTROLLER.limit(limits=1, user_api="blas")


class BandedCholesky:
    """Cholesky factor of a symmetric positive definite band matrix, reusable for many solves.

    With ``blocks`` > 1 the matrix is block diagonal with that many equal blocks (the pads) and
    each block is factorised on its own. ``overwrite=True`` lets the factor take the place of a
    column-major ``ab`` that the caller does not need any more (no copy of the band).
    """

    def __init__(self, ab: np.ndarray, blocks: int = 1, overwrite: bool = False) -> None:
        n = ab.shape[1]
        if n % blocks:
            raise ValueError(f"{n} unknowns do not split into {blocks} equal blocks")
        self._m = n // blocks
        self._c = []
        ab = np.asfortranarray(ab, dtype=float)
        with single_thread_blas():
            for k in range(blocks):
                c, info = lapack.dpbtrf(ab[:, k * self._m:(k + 1) * self._m], overwrite_ab=int(overwrite))
                if info != 0:
                    raise FloatingPointError(f"operator is not positive definite (block {k}, pivot {info})")
                self._c.append(c)

    def solve(self, b: np.ndarray) -> np.ndarray:
        """Solve A x = b for b (n,) or (n, k)."""
        out = np.empty_like(b, dtype=float)
        m = self._m
        with single_thread_blas():
            for k, c in enumerate(self._c):
                x, info = lapack.dpbtrs(c, b[k * m:(k + 1) * m])
                if info != 0:
                    raise FloatingPointError(f"band solve failed (info {info})")
                out[k * m:(k + 1) * m] = x
        return out
