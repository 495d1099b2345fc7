"""The stabilising solution of the continuous algebraic Riccati equation by the Schur method.

``AᵀP + PA − PBR⁻¹BᵀP + Q = 0`` (Laub 1979): P from the stable invariant subspace of the Hamiltonian
``H = [[A, −BR⁻¹Bᵀ], [−Q, −Aᵀ]]``, found by an ordered real Schur form. Used by the LQR design of
:mod:`tpjb.rotor.active`, where it is about ten times cheaper than :func:`scipy.linalg.solve_continuous_are`
(QZ of the extended pencil) on a rotor-sized model; that solver is the fallback.
"""

from __future__ import annotations

import numpy as np
import scipy.linalg as sla

#: Largest Riccati residual of :func:`riccati`, relative to its largest term, accepted from the Schur
#: method before falling back to SciPy's solver.
RICCATI_RTOL = 1e-9


def riccati(A: np.ndarray, B: np.ndarray, Q: np.ndarray, R: np.ndarray) -> np.ndarray:
    """Stabilising solution P of ``AᵀP + PA − PBR⁻¹BᵀP + Q = 0`` (R symmetric positive definite).

    Laub's method: the stable invariant subspace ``[U₁; U₂]`` of the Hamiltonian
    ``H = [[A, −BR⁻¹Bᵀ], [−Q, −Aᵀ]]`` from its ordered real Schur form (LAPACK ``gees``), ``P = U₂ U₁⁻¹``.
    H is first balanced by a symplectic diagonal similarity ``diag(d, 1/d)`` (powers of two, the
    geometric mean of LAPACK's balancing of the two halves), which keeps its eigenvalues in ± pairs.
    About ten times cheaper than :func:`scipy.linalg.solve_continuous_are` (QZ of the extended pencil)
    for a rotor-sized model; that solver is used when the Schur form does not split n : n or the
    relative residual exceeds :data:`RICCATI_RTOL`.
    """
    n = A.shape[0]
    G = B @ np.linalg.solve(R, B.T)
    H = np.block([[A, -G], [-Q, -A.T]])
    _, (s, _) = sla.matrix_balance(np.abs(H), permute=False, separate=True)
    e = np.log2(s)
    d = 2.0 ** np.round(0.5 * (e[:n] - e[n:]))
    dd = np.concatenate([d, 1.0 / d])
    _, Z, sdim = sla.schur(H * dd[None, :] / dd[:, None], sort="lhp")
    if sdim == n:
        U1, U2 = d[:, None] * Z[:n, :n], Z[n:, :n] / d[:, None]
        P = np.linalg.solve(U1.T, U2.T).T
        P = 0.5 * (P + P.T)
        res = A.T @ P + P @ A - P @ G @ P + Q
        scale = np.abs(A.T @ P).max() + np.abs(P @ G @ P).max() + np.abs(Q).max()
        if np.all(np.isfinite(P)) and np.abs(res).max() <= RICCATI_RTOL * scale:
            return P
    return sla.solve_continuous_are(A, B, Q, R)


__all__ = ["RICCATI_RTOL", "riccati"]
