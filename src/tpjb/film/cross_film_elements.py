"""Element matrices of the cross-film energy equation (:mod:`tpjb.film.energy3d`;
docs/theory/energy.md §11) as products of coefficient fields with fixed reference tensors.

The 3-D element of a layer has the trial/test functions N_a(ξ̂, η̂) ℓ_i(ξ) (index a + 8 i). With the
operator L = ρc_p h (a·∇ + ω ∂_ξ) and the SUPG weight S = τ w_q/(ρc_p h) its matrix is

    K_(ia)(jb) = Σ_points (w_q N_a ℓ_i + S L(N_a ℓ_i)) L(N_b ℓ_j) + (k/h) w_q ∂_ξ(N_a ℓ_i) ∂_ξ(N_b ℓ_j)
                 [− S L(N_a ℓ_i) (k/h) N_b ℓ_j''  for order ≥ 2].

Written with the contravariant velocity components v_D = a·∇ξ̂_D (so ρc_p h a·∇N_b =
Σ_D A_D ∂N_b/∂ξ̂_D, A_D = ρc_p h v_D) and B = ρc_p hω, each entry is a sum of point coefficients
(A_D w_q, S A_D A_E, w_q B, S B A_D, S B² + (k/h) w_q, …) times products of the reference functions
N_a, ∂N_a/∂ξ̂_D that are the same in every element, layer and outer iteration (the 8 × 8 tensors of
:func:`reference_tensors`), weighted by ℓ_i ℓ_j, ℓ_i ℓ_j', ℓ_i' ℓ_j, ℓ_i' ℓ_j' at the cross-film point.
So the assembly is a few dense matrix products of (elements · layers · cross-film points) ×
(terms · in-plane points) coefficients with (terms · in-plane points) × 64 tensors, instead of
products of (points × 16) arrays built per element and layer (on the paper bearing's 25 × 8
energy mesh with 8 layers: 8.4 against 21.9 ms CPU per pad and outer iteration; the same matrices
to 1e-15).
"""

from __future__ import annotations

import numpy as np

from tpjb.film.energy.geometry import point_products


def reference_tensors(N: np.ndarray, dNr: np.ndarray) -> dict[str, np.ndarray]:
    """Products (nq, 8, 8) of the Q8 functions N (nq, 8) and their reference derivatives
    dNr (nq, 8, 2) at the in-plane points: ``NN`` N_a N_b, ``ND0``/``ND1`` N_a ∂_D N_b, ``DN0``/``DN1``
    ∂_D N_a N_b, ``DD00``/``DD11`` ∂_D N_a ∂_D N_b and ``DD01`` the symmetric ∂_0 N_a ∂_1 N_b +
    ∂_1 N_a ∂_0 N_b."""
    d0, d1 = dNr[..., 0], dNr[..., 1]
    outer = point_products
    return {"NN": outer(N, N), "ND0": outer(N, d0), "ND1": outer(N, d1), "DN0": outer(d0, N),
            "DN1": outer(d1, N), "DD00": outer(d0, d0), "DD11": outer(d1, d1),
            "DD01": outer(d0, d1) + outer(d1, d0)}


def _block(terms: list[tuple[np.ndarray, np.ndarray]], width: int) -> np.ndarray:
    """Σ_m Σ_q c_m[..., q] T_m[q, ...] for coefficients c_m (ns, L, ne, nq) and tensors T_m
    (nq, width): (ns, L · ne · width), one matrix product."""
    ns, L, ne, nq = terms[0][0].shape
    C = np.stack([c for c, _ in terms], axis=-2).reshape(ns * L * ne, -1)
    R = np.concatenate([t.reshape(nq, width) for _, t in terms], axis=0)
    return (C @ R).reshape(ns, L * ne * width)


def layer_system(N: np.ndarray, dNr: np.ndarray, L_s: np.ndarray, dL_s: np.ndarray,
                 d2L_s: np.ndarray | None, *, wq: np.ndarray, A: tuple[np.ndarray, np.ndarray],
                 B: np.ndarray, S: np.ndarray, kh: np.ndarray,
                 phi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Element matrices (ne, L, nd, nd) and loads (ne, L, nd), nd = 8 (q + 1), of one element group.

    The point fields are laid out (ns, L, ne, nq): cross-film point s of layer l, in-plane point q
    of element e (the in-plane points innermost, so their arithmetic runs over long rows).

    Parameters
    ----------
    N, dNr : (nq, 8) Q8 functions and (nq, 8, 2) their reference derivatives at the in-plane points.
    L_s, dL_s, d2L_s : (ns, q + 1) the cross-film functions ℓ_i, ℓ_i' and ℓ_i'' at the cross-film
        points of a layer (the same in every layer); ``d2L_s`` None for linear layers.
    wq : (ns, L, ne, nq) point weights [m²] (in-plane area × cross-film weight).
    A : (A_0, A_1), each (ns, L, ne, nq) [W/(m² K)]: ρc_p h v_D with v_D = a·∇ξ̂_D.
    B : (ns, L, ne, nq) ρc_p hω [W/(m² K)].
    S : (ns, L, ne, nq) SUPG weight τ w_q/(ρc_p h) [m⁴ K/W].
    kh : k/h [W/(m² K)], broadcastable to (ns, L, ne, nq).
    phi : (ns, L, ne, nq) dissipation h Φ per unit area and ξ [W/m²].
    """
    T = reference_tensors(N, dNr)
    A0, A1 = A
    SA0, SA1, SB = S * A0, S * A1, S * B
    ns, L, ne = wq.shape[:3]
    nl = L_s.shape[1]
    # Σ_q S B A_D ∂_D N_a N_b enters as ℓ_i ℓ_j' and, transposed, as ℓ_i' ℓ_j: made once
    sb = _block([(SB * A0, T["DN0"]), (SB * A1, T["DN1"])], 64)
    sb_t = sb.reshape(ns, L * ne, 8, 8).transpose(0, 1, 3, 2).reshape(ns, -1)
    blocks = [   # (Σ_m Σ_q c_m T_m, cross-film weights W[s, i, j])
        (_block([(wq * A0, T["ND0"]), (wq * A1, T["ND1"]), (SA0 * A0, T["DD00"]),
                 (SA1 * A1, T["DD11"]), (SA0 * A1, T["DD01"])], 64), L_s[:, :, None] * L_s[:, None, :]),
        (_block([(wq * B, T["NN"])], 64) + sb, L_s[:, :, None] * dL_s[:, None, :]),
        (sb_t, dL_s[:, :, None] * L_s[:, None, :]),
        (_block([(SB * B + kh * wq, T["NN"])], 64), dL_s[:, :, None] * dL_s[:, None, :]),
    ]
    if d2L_s is not None:    # the SUPG residual's cross-film conduction −(k/h) ∂²T/∂ξ²
        Sk = S * kh
        blocks += [(_block([(-Sk * A0, T["DN0"]), (-Sk * A1, T["DN1"])], 64),
                    L_s[:, :, None] * d2L_s[:, None, :]),
                   (_block([(-Sk * B, T["NN"])], 64), dL_s[:, :, None] * d2L_s[:, None, :])]
    P = np.concatenate([b for b, _ in blocks], axis=0)                          # (nb ns, L ne 64)
    W = np.concatenate([w for _, w in blocks], axis=0).reshape(-1, nl * nl)    # (nb ns, nl²)
    Ke = (W.T @ P).reshape(nl, nl, L, ne, 8, 8).transpose(3, 2, 0, 4, 1, 5)
    # loads: Σ (w_q N_a ℓ_i + S L(N_a ℓ_i)) h Φ
    Sp = S * phi
    F = np.concatenate([_block([(wq * phi, N), (Sp * A0, dNr[..., 0]), (Sp * A1, dNr[..., 1])], 8),
                        _block([(Sp * B, N)], 8)], axis=0)                      # (2 ns, L ne 8)
    fe = (np.concatenate([L_s, dL_s], axis=0).T @ F).reshape(nl, L, ne, 8).transpose(2, 1, 0, 3)
    return Ke.reshape(ne, L, 8 * nl, 8 * nl), fe.reshape(ne, L, 8 * nl)
