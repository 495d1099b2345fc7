"""The cross-film element matrices as coefficient × reference-tensor products
(:func:`tpjb.film.cross_film_elements.layer_system`) against their definition, summed point by point:

    K_(ia)(jb) = Σ_points (w N_a ℓ_i + S L_(ia)) L_(jb) + (k/h) w ∂_ξ(N_a ℓ_i) ∂_ξ(N_b ℓ_j)
                 − S L_(ia) (k/h) N_b ℓ_j''  (order ≥ 2),
    L_(jb) = ρc_p h (u ∂N_b/∂ȳ + w_z ∂N_b/∂z̄) ℓ_j + ρc_p hω N_b ℓ_j',
    f_(ia) = Σ_points (w N_a ℓ_i + S L_(ia)) h Φ,

with the physical gradients ∂N_b/∂x_d = Σ_D ∂N_b/∂ξ̂_D (J⁻¹)_Dd on random fields and Jacobians.
"""

import numpy as np
import pytest

from tpjb.fem import q8
from tpjb.fem.quadrature import gauss_square
from tpjb.film.cross_film_elements import layer_system
from tpjb.film.energy3d import CrossFilmRule


def _reference(N, dNr, rule, Jinv, wq, u, wz, B, S, kh, phi, rch):
    """Element matrices and loads by the definition, one point at a time (ns, L, ne, nq layout)."""
    ns, L, ne, nq = wq.shape
    Ls, dLs, d2Ls = rule.points[0][2], rule.points[0][3], rule.second
    nl = Ls.shape[1]
    nd = 8 * nl
    K = np.zeros((ne, L, nd, nd))
    f = np.zeros((ne, L, nd))
    for s in range(ns):
        for lay in range(L):
            for e in range(ne):
                for q in range(nq):
                    dN = dNr[q] @ Jinv[e, q]                                   # (8, d)
                    adv = rch[e, q] * (u[s, lay, e, q] * dN[:, 0] + wz[s, lay, e, q] * dN[:, 1])
                    Lop = np.concatenate([Ls[s, i] * adv + dLs[s, i] * B[s, lay, e, q] * N[q]
                                          for i in range(nl)])
                    val = np.concatenate([Ls[s, i] * N[q] for i in range(nl)])
                    dxi = np.concatenate([dLs[s, i] * N[q] for i in range(nl)])
                    test = wq[s, lay, e, q] * val + S[s, lay, e, q] * Lop
                    K[e, lay] += np.outer(test, Lop) + kh[e, q] * wq[s, lay, e, q] * np.outer(dxi, dxi)
                    if rule.order > 1:
                        d2 = np.concatenate([d2Ls[s, i] * N[q] for i in range(nl)])
                        K[e, lay] -= S[s, lay, e, q] * kh[e, q] * np.outer(Lop, d2)
                    f[e, lay] += test * phi[s, lay, e, q]
    return K, f


@pytest.mark.parametrize("layers, order", [(3, 1), (2, 2), (1, 3)])
def test_layer_system_equals_its_definition(layers, order):
    rng = np.random.default_rng(7)
    rule = CrossFilmRule(layers, order)
    pts, wts = gauss_square(3)
    N, dNr = q8.shape(pts), q8.shape_derivatives(pts)
    ne, nq, ns = 2, pts.shape[0], rule.points[0][0].size
    Jinv = np.eye(2) * 50.0 + rng.normal(scale=10.0, size=(ne, nq, 2, 2))
    full = (ns, layers, ne, nq)
    wq = rng.uniform(0.5, 1.0, full) * 1e-6
    u, wz = rng.normal(size=full) * 10.0, rng.normal(size=full) * 3.0
    B, S, phi = rng.normal(size=full) * 1e3, rng.uniform(0.0, 1.0, full) * 1e-3, rng.uniform(0, 1, full)
    rch, kh = rng.uniform(1.0, 2.0, (ne, nq)) * 100.0, rng.uniform(1.0, 2.0, (ne, nq)) * 1e3
    v = [u * Jinv[..., D, 0] + wz * Jinv[..., D, 1] for D in (0, 1)]          # a·∇ξ̂_D
    K, f = layer_system(N, dNr, rule.points[0][2], rule.points[0][3],
                        rule.second if order > 1 else None, wq=wq, A=(rch * v[0], rch * v[1]),
                        B=B, S=S, kh=kh, phi=phi)
    K_ref, f_ref = _reference(N, dNr, rule, Jinv, wq, u, wz, B, S, kh, phi, rch)
    assert K.shape == K_ref.shape and f.shape == f_ref.shape
    np.testing.assert_allclose(K, K_ref, rtol=0, atol=1e-12 * np.abs(K_ref).max())
    np.testing.assert_allclose(f, f_ref, rtol=0, atol=1e-12 * np.abs(f_ref).max())
