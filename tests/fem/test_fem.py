"""Verification ladder step 1 (docs/verification.md): FE basics of the Q8 kernel.

References: partition of unity and the Kronecker property of nodal bases; Gauss–Legendre exactness
(an n-point rule integrates degree 2n − 1 exactly); the patch test (a quadratic field is reproduced
exactly by Q8 on a distorted mesh, so the discrete Laplace solution equals it to round-off).
"""

import numpy as np
import pytest

from tpjb.fem import q8
from tpjb.fem.assembly import Assembler, element_gradients
from tpjb.fem.banded import BandedAssembler, BandedCholesky, band_matvec
from tpjb.fem.quadrature import composite_square, gauss_line, gauss_square
from tpjb.mesh.film import build_film_mesh

RNG = np.random.default_rng(7)


def test_q8_partition_of_unity_and_kronecker():
    pts = RNG.uniform(-1, 1, size=(50, 2))
    assert np.allclose(q8.shape(pts).sum(axis=1), 1.0, atol=1e-14)
    assert np.allclose(q8.shape_derivatives(pts).sum(axis=1), 0.0, atol=1e-13)
    assert np.allclose(q8.shape(q8.NODES), np.eye(8), atol=1e-15)


def test_q8_derivatives_match_finite_differences():
    pts = RNG.uniform(-0.9, 0.9, size=(20, 2))
    d = q8.shape_derivatives(pts)
    e = 1e-6
    for k in range(2):
        dp = np.zeros(2)
        dp[k] = e
        fd = (q8.shape(pts + dp) - q8.shape(pts - dp)) / (2 * e)
        assert np.allclose(fd, d[..., k], atol=1e-9)


@pytest.mark.parametrize("n", [1, 2, 3, 4, 5])
def test_gauss_exactness(n):
    x, w = gauss_line(n)
    for deg in range(2 * n):
        exact = 0.0 if deg % 2 else 2.0 / (deg + 1)
        assert abs(np.sum(w * x**deg) - exact) < 1e-14
    # one degree more is not exact (even degree 2n)
    assert abs(np.sum(w * x ** (2 * n)) - 2.0 / (2 * n + 1)) > 1e-6
    pts, wts = gauss_square(n)
    f = pts[:, 0] ** (2 * n - 1) + pts[:, 0] ** (2 * n - 2) * pts[:, 1] ** (2 * n - 2)
    assert abs(np.sum(wts * f) - (2.0 / (2 * n - 1)) ** 2) < 1e-13


def test_composite_rule_converges_on_a_kinked_function():
    """∫∫ max(0, 1/2 − x² − y²) over [−1, 1]² = π r⁴/2 with r² = 1/2, i.e. π/8 (a hole's weight).

    The kink limits a single Gauss rule; the composite rule converges at about second order.
    """
    f = lambda p: np.maximum(0.5 - p[:, 0] ** 2 - p[:, 1] ** 2, 0.0)  # noqa: E731
    errs = []
    for sub in (4, 8, 16, 32):
        pc, wc = composite_square(3, sub)
        errs.append(abs(np.sum(wc * f(pc)) - np.pi / 8))
    rates = np.log2(np.array(errs[:-1]) / np.array(errs[1:]))
    assert np.mean(rates) > 1.8, rates
    assert errs[-1] < 2e-5


def _distorted_mesh():
    m = build_film_mesh(radius=1.0, arc=1.0, width=1.0, offset=0.5, n_circumferential=4,
                        n_axial=4, half=False, pivot_line=False)
    x = m.nodes.copy()
    inner = (np.abs(x[:, 0] - 0.0) > 1e-12) & (np.abs(x[:, 0] - 1.0) > 1e-12) & \
            (np.abs(np.abs(x[:, 1]) - 0.5) > 1e-12)
    # move interior corner/midside nodes, keeping element edges straight is not needed for Q8
    x[inner] += 0.04 * np.column_stack([np.sin(7 * x[inner, 1]), np.cos(5 * x[inner, 0])])
    return m, x


def _solve_dirichlet(m, x, exact, source):
    pts, wts = gauss_square(3)
    dN, detJ = element_gradients(x, m.conn, q8.shape_derivatives(pts))
    wd = detJ * wts
    Ke = np.einsum("eq,eqad,eqbd->eab", wd, dN, dN)
    fe = np.einsum("eq,qa->ea", source * wd, q8.shape(pts))
    bnd = np.unique(np.concatenate([m.leading, m.trailing, m.side]))
    free = np.setdiff1d(np.arange(m.n_nodes), bnd)
    K = Assembler(m.conn, m.n_nodes).matrix(Ke).toarray()
    f = Assembler(m.conn, m.n_nodes).vector(fe)
    u = np.zeros(m.n_nodes)
    u[bnd] = exact[bnd]
    u[free] = np.linalg.solve(K[np.ix_(free, free)], f[free] - K[np.ix_(free, bnd)] @ u[bnd])
    return u


def test_q8_patch_test_linear_field_on_distorted_mesh():
    """Laplace with u = 1 + 2x − 3y on a distorted (curved) Q8 patch: exact to round-off."""
    m, x = _distorted_mesh()
    exact = 1 + 2 * x[:, 0] - 3 * x[:, 1]
    u = _solve_dirichlet(m, x, exact, 0.0)
    assert np.max(np.abs(u - exact)) < 1e-12


def test_q8_reproduces_quadratics_on_rectangles():
    """−∇²u = −4 with u = x² + y² on a graded rectangular mesh: exact (complete quadratic space)."""
    m, _ = _distorted_mesh()
    x = m.nodes
    exact = x[:, 0] ** 2 + x[:, 1] ** 2
    u = _solve_dirichlet(m, x, exact, -4.0)
    assert np.max(np.abs(u - exact)) < 1e-12


def test_banded_assembly_equals_sparse_assembly():
    m, x = _distorted_mesh()
    pts, wts = gauss_square(3)
    dN, detJ = element_gradients(x, m.conn, q8.shape_derivatives(pts))
    Ke = np.einsum("eq,eqad,eqbd->eab", detJ * wts, dN, dN)
    Ke += np.einsum("eq,qa,qb->eab", detJ * wts, q8.shape(pts), q8.shape(pts))  # SPD
    K = Assembler(m.conn, m.n_nodes).matrix(Ke).toarray()
    band = BandedAssembler(m.conn, m.n_nodes)
    ab = band.matrix(Ke)
    v = RNG.normal(size=m.n_nodes)
    assert np.allclose(band_matvec(ab, v), K @ v, rtol=1e-12, atol=1e-12)
    assert np.allclose(BandedCholesky(ab).solve(v), np.linalg.solve(K, v), rtol=1e-10)


def test_banded_factor_in_place_and_in_blocks_solves_the_dense_systems():
    """Column-major band storage: the factor may take the place of the band (``overwrite``) or leave
    it intact (default); a block-diagonal band of several meshes is factorised per block. Reference:
    dense solves of the sparse-assembled matrix."""
    m, x = _distorted_mesh()
    pts, wts = gauss_square(3)
    dN, detJ = element_gradients(x, m.conn, q8.shape_derivatives(pts))
    Ke = np.einsum("eq,eqad,eqbd->eab", detJ * wts, dN, dN)
    Ke += np.einsum("eq,qa,qb->eab", detJ * wts, q8.shape(pts), q8.shape(pts))
    K = Assembler(m.conn, m.n_nodes).matrix(Ke).toarray()
    n = m.n_nodes
    # three copies of the mesh, the second with its matrix doubled: one block-diagonal band
    conn3 = np.concatenate([m.conn + k * n for k in range(3)])
    Ke3 = np.concatenate([Ke, 2.0 * Ke, Ke])
    ab = BandedAssembler(conn3, 3 * n).matrix(Ke3)
    assert ab.flags.f_contiguous
    v = RNG.normal(size=(3 * n, 2))
    ref = np.concatenate([np.linalg.solve(s * K, v[k * n:(k + 1) * n]) for k, s in enumerate((1, 2, 1))])
    kept = ab.copy(order="F")
    dense = np.kron(np.diag([1.0, 2.0, 1.0]), K)
    Av = dense @ v
    np.testing.assert_allclose(band_matvec(ab, v), Av, rtol=1e-12, atol=1e-12 * np.abs(Av).max())
    np.testing.assert_allclose(BandedCholesky(ab, blocks=3).solve(v), ref, rtol=1e-10, atol=1e-12)
    np.testing.assert_array_equal(ab, kept)                        # the default leaves the band
    np.testing.assert_allclose(BandedCholesky(ab, blocks=3, overwrite=True).solve(v[:, 0]), ref[:, 0],
                               rtol=1e-10, atol=1e-12)
    assert not np.array_equal(ab, kept)                            # the factor took its place
    with pytest.raises(ValueError, match="equal blocks"):
        BandedCholesky(kept, blocks=4)
