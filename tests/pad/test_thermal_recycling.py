"""Recycled solves of the thermal distortion (``tpjb.pad.linalg.RecyclingSolver``).

References: exact direct solves (numpy's dense solver on a small SPD matrix; the sparse factor on
a pad) and the energy-norm optimality of the Galerkin projection.
"""

import numpy as np
import pytest

from tpjb.mesh.film import build_film_mesh
from tpjb.mesh.pad import build_pad_mesh
from tpjb.pad.linalg import RecyclingSolver
from tpjb.pad.thermal import PadThermalModel


class _Dense:
    def __init__(self, A):
        self.A = A

    def solve(self, b):
        return np.linalg.solve(self.A, b)


def _spd(n=30, seed=0):
    rng = np.random.default_rng(seed)
    Q = rng.standard_normal((n, n))
    return Q @ Q.T + n * np.eye(n), rng


def test_right_hand_side_in_the_span_is_projected_exactly():
    A, rng = _spd()
    s = RecyclingSolver(_Dense(A), rtol=1e-10)
    b1, b2 = rng.standard_normal((2, 30))
    s.solve(np.column_stack([b1, b2]))
    x = s.solve(0.3 * b1 - 0.7 * b2)
    assert s.stats == {"direct": 2, "projected": 1}
    assert np.allclose(x, np.linalg.solve(A, 0.3 * b1 - 0.7 * b2), rtol=0, atol=1e-10)


def test_projection_is_the_energy_norm_best_approximation_and_respects_rtol():
    A, rng = _spd()
    s = RecyclingSolver(_Dense(A), rtol=0.5)
    B = rng.standard_normal((30, 4))
    s.solve(B)
    b = B @ np.array([1.0, -0.5, 0.2, 0.1]) + 0.05 * rng.standard_normal(30)
    xr = s.solve(b)
    assert s.stats["projected"] == 1
    # best approximation of x = A⁻¹ b from span(A⁻¹ B) in the A-norm: (Vᵀ A V) c = Vᵀ b
    V = np.linalg.solve(A, B)
    c = np.linalg.solve(V.T @ A @ V, V.T @ b)
    assert np.allclose(xr, V @ c, rtol=0, atol=1e-12 * np.abs(xr).max())
    assert np.linalg.norm(b - A @ xr) <= 0.5 * np.linalg.norm(b)


def test_columns_failing_the_residual_test_are_solved_directly():
    A, rng = _spd()
    s = RecyclingSolver(_Dense(A), rtol=1e-8, max_basis=3)
    B = rng.standard_normal((30, 3))
    s.solve(B)
    new = rng.standard_normal(30)
    X = s.solve(np.column_stack([B[:, 0] + B[:, 1], new]))
    assert s.stats == {"direct": 4, "projected": 1}
    assert np.allclose(X, np.linalg.solve(A, np.column_stack([B[:, 0] + B[:, 1], new])), atol=1e-10)
    assert s.basis_size == 3                                   # the oldest vector was dropped
    s.forget()
    s.solve(new)
    assert s.stats["direct"] == 5


def test_bad_arguments_are_refused():
    A, _ = _spd(4)
    with pytest.raises(ValueError, match="rtol"):
        RecyclingSolver(_Dense(A), rtol=-1)
    with pytest.raises(ValueError, match="max_basis"):
        RecyclingSolver(_Dense(A), max_basis=0)


def test_recycled_pad_distortion_matches_direct_solves_along_a_converging_sequence():
    """A converging sequence of pad temperature fields, as the ETHD loop produces: the projected
    film-face distortions agree with the direct ones to 2e-3 of their size for an accepted
    residual of 1e-3, and most solves after the first few are projections. (A residual bounds the
    energy-norm error, not the largest nodal one: for this nodal white noise the ratio is 1.6, on
    the paper bearing's ETHD loop, whose temperature fields are smooth, 0.3–0.5.)"""
    film = build_film_mesh(radius=0.0508, arc=np.radians(60), width=0.04445, offset=0.6,
                           n_circumferential=8, n_axial=3, half=True)
    mesh = build_pad_mesh(film, pad_clearance=121e-6, assembled_clearance=102e-6, thickness=0.010312,
                          n_radial=2)
    recycled = PadThermalModel(mesh, 200e9, 0.3, 1.2e-5, 50.0, recycle_rtol=1e-3)
    direct = PadThermalModel(mesh, 200e9, 0.3, 1.2e-5, 50.0, recycle_rtol=0.0)
    rng = np.random.default_rng(7)
    x = mesh.coords
    base = 50 + 20 * (x[:, 1] - x[:, 1].min()) / np.ptp(x[:, 1])       # warming along the pad
    modes = [np.cos(np.pi * k * (x[:, 1] - x[:, 1].min()) / np.ptp(x[:, 1])) for k in range(1, 4)]
    amp = rng.standard_normal((2, 3))
    errors = []
    for it in range(12):
        decay = 0.5 ** it          # plus fresh noise outside any span, shrinking like the update
        T = np.stack([base + 5 * decay * sum(a * m for a, m in zip(amp[k], modes, strict=True))
                      + 0.5 * decay * rng.standard_normal(mesh.n_nodes) for k in range(2)])
        u_r = recycled.radial_film_many(T)
        u_d = direct.radial_film_many(T)
        errors.append(np.abs(u_r - u_d).max() / np.abs(u_d).max())
    assert max(errors) <= 2e-3
    assert recycled.recycler.stats["projected"] >= 8
    assert direct.recycler.stats == {"direct": 24, "projected": 0}
