"""The vectorised assembly of the averaged film energy equation against its definition
(docs/theory/energy.md §2, §4, §5).

Reference: a scalar loop over elements and quadrature points that evaluates every coefficient at the
point from the nodal fields (h, p, ln μ, wall data, previous step), the Galerkin + SUPG element
integrals (τ from the Brooks–Hughes formula, the Laplacian of the shape functions by exact central
differences: the Q8 functions are quadratic in each reference coordinate) and the weak-inflow edge
term ∫ ρc_p max(−q·n, 0) N_a N_b ds with a 5-point Gauss rule. The operator and loads of
:class:`FilmEnergy` must equal it to round-off (relative 1e-12 of the largest entry), and the
general element path must give the rectangular elements' fast path's element matrices.
"""

import numpy as np
import pytest

from tpjb.fem import q8
from tpjb.film.energy import FilmEnergy, OilThermal
from tpjb.film.energy.assembly import element_system
from tpjb.mesh.film import build_film_mesh

R, ARC, L = 0.0508, np.deg2rad(60.0), 0.04445
U = 9000 * 2 * np.pi / 60 * R
OIL = OilThermal(863.5, 1900.0, 0.13)
WALLS = dict(wall_htc=300.0, T_wall_c=55.0, pad_nusselt=1.5, T_pad_c=60.0, journal_nusselt=0.7,
             T_journal_c=52.0)
DT, T_PREV = 2e-3, 58.0


def _fields(mesh):
    """Smooth, non-uniform h [m], p [Pa] (a side gradient drives oil in across the side edge) and
    μ [Pa s] at the nodes."""
    y, z = mesh.nodes[:, 0], mesh.nodes[:, 1]
    B, Lz = mesh.y_lines[-1] - mesh.y_lines[0], mesh.z_lines[-1] - mesh.z_lines[0]
    s, t = (y - mesh.y_lines[0]) / B, (z - mesh.z_lines[0]) / Lz
    h = 1.2e-4 * (1.6 - 0.8 * s + 0.1 * np.sin(3 * t))
    p = 2e6 * s * (1 - s) * (1.2 - t**2) + 3e6 * s * t**2
    mu = 0.02 * np.exp(-0.4 * s + 0.1 * t)
    return h, p, mu


def _point(mesh, e, xi, eta):
    """Shape functions, global gradients, Laplacian, Jacobian and the element's nodal coordinates
    at reference point (ξ, η) of element ``e``."""
    conn = mesh.conn[e]
    xe = mesh.nodes[conn]
    pt = np.array([[xi, eta]])
    N = q8.shape(pt)[0]
    dNr = q8.shape_derivatives(pt)[0]                 # (8, 2)
    J = xe.T @ dNr                                    # J[d, D] = ∂x_d/∂ξ_D
    Jinv = np.linalg.inv(J)
    dN = dNr @ Jinv                                   # (8, 2)
    d = 0.1                                           # exact for quadratics in each direction
    Nxx = (q8.shape(np.array([[xi + d, eta]]))[0] - 2 * N + q8.shape(np.array([[xi - d, eta]]))[0]) / d**2
    Nyy = (q8.shape(np.array([[xi, eta + d]]))[0] - 2 * N + q8.shape(np.array([[xi, eta - d]]))[0]) / d**2
    # rectangular elements: ∇²N = N_ξξ (∂ξ/∂y)² + N_ηη (∂η/∂z)²
    lap = Nxx * Jinv[0, 0] ** 2 + Nyy * Jinv[1, 1] ** 2
    return conn, N, dN, lap, J, Jinv


def _coefficients(mesh, e, xi, eta, h, p, mu):
    """The Galerkin and SUPG integrands of element ``e`` at reference point (ξ, η): conn, w det J,
    N, ∇N, ρc_p q·∇N, k h, σ, the source, τ, a·∇N and the strong operator L N."""
    rc, k = OIL.rho_cp, OIL.conductivity
    conn, N, dN, lap, J, Jinv = _point(mesh, e, xi, eta)
    hq, muq = N @ h[conn], np.exp(N @ np.log(mu[conn]))
    gh, gp = dN.T @ h[conn], dN.T @ p[conn]
    c = hq**3 / (12 * muq)
    q = np.array([0.5 * U * hq - c * gp[0], -c * gp[1]])
    a_w, a_p, a_j = WALLS["wall_htc"], WALLS["pad_nusselt"] * k / hq, WALLS["journal_nusselt"] * k / hq
    a_t = rc * hq / DT
    sigma = a_w + a_p + a_j + a_t
    src = (muq * U**2 / hq + c * gp @ gp + a_w * WALLS["T_wall_c"] + a_p * WALLS["T_pad_c"]
           + a_j * WALLS["T_journal_c"] + a_t * T_PREV)
    conv = rc * dN @ q                                   # ρc_p q·∇N_b
    a = q / hq
    am = np.linalg.norm(a)
    s = a / am
    ht = 1.0 / max(abs(s @ Jinv[0]), abs(s @ Jinv[1]))   # half the element length along a
    pe = am * ht / (2 * k / rc)
    tau = ht / (2 * am) * (1 / np.tanh(pe) - 1 / pe)
    tau = tau / (1 + tau * sigma / (rc * hq))
    Lb = conv - k * hq * lap - k * dN @ gh + sigma * N
    return conn, np.linalg.det(J), N, dN, conv, k * hq, sigma, src, tau, dN @ a, Lb


def _reference(mesh, h, p, mu, supg):
    """K (with the weak inflow term), f, and the inflow loads (leading, other), by definition."""
    n, rc = mesh.n_nodes, OIL.rho_cp
    K, f = np.zeros((n, n)), np.zeros(n)
    gx, gw = np.polynomial.legendre.leggauss(3)
    for e in range(mesh.n_elements):
        for i, xi in enumerate(gx):
            for j, eta in enumerate(gx):
                conn, det, N, dN, conv, kh, sigma, src, tau, wa, Lb = _coefficients(
                    mesh, e, xi, eta, h, p, mu)
                Ke = np.outer(N, conv) + kh * dN @ dN.T + sigma * np.outer(N, N)
                fe = N * src
                if supg:
                    Ke = Ke + tau * np.outer(wa, Lb)
                    fe = fe + tau * wa * src
                K[np.ix_(conn, conn)] += gw[i] * gw[j] * det * Ke
                f[conn] += gw[i] * gw[j] * det * fe
    loads = {"leading": np.zeros(n), "other": np.zeros(n)}
    y0, y1, z1 = mesh.y_lines[0], mesh.y_lines[-1], mesh.z_lines[-1]
    tol = 1e-9 * (y1 - y0)
    xg, wg = np.polynomial.legendre.leggauss(5)
    for e in range(mesh.n_elements):
        xe = mesh.nodes[mesh.conn[e]]
        edges = []
        if abs(xe[:, 0].min() - y0) < tol:
            edges.append(("leading", 0, -1.0))
        if abs(xe[:, 0].max() - y1) < tol:
            edges.append(("trailing", 0, 1.0))
        if abs(xe[:, 1].max() - z1) < tol:
            edges.append(("side", 1, 1.0))
        for name, ax, sign in edges:
            for xq, wq in zip(xg, wg, strict=True):
                ref = (sign, xq) if ax == 0 else (xq, sign)
                conn, N, dN, _lap, J, _Jinv = _point(mesh, e, *ref)
                hq, muq = N @ h[conn], np.exp(N @ np.log(mu[conn]))
                c = hq**3 / (12 * muq)
                qa = (0.5 * U * hq if ax == 0 else 0.0) - c * dN[:, ax] @ p[conn]
                q_in = max(-sign * qa, 0.0) * np.linalg.norm(J[:, 1 - ax]) * wq
                K[np.ix_(conn, conn)] += rc * q_in * np.outer(N, N)
                loads["leading" if name == "leading" else "other"][conn] += rc * q_in * N
    return K, f, loads


@pytest.mark.parametrize("stabilisation", ["supg", "none"])
def test_vectorised_assembly_equals_the_definition(stabilisation):
    mesh = build_film_mesh(radius=R, arc=ARC, width=L, offset=0.6, n_circumferential=4, n_axial=3,
                           half=True, pivot_line=False)
    h, p, mu = _fields(mesh)
    K_ref, f_ref, loads_ref = _reference(mesh, h, p, mu, supg=stabilisation == "supg")
    fe = FilmEnergy.from_keywords(mesh, h, p, mu, U, OIL, stabilisation=stabilisation,
                                  inflow="weak", two_stream=False, time_step=DT,
                                  T_previous_c=T_PREV, **WALLS)
    scale = np.abs(K_ref).max()
    assert np.abs(fe.K.toarray() - K_ref).max() < 1e-12 * scale
    assert np.abs(fe.f - f_ref).max() < 1e-12 * np.abs(f_ref).max()
    for name in ("leading", "other"):
        ref = loads_ref[name]
        assert np.abs(fe._b_inflow[name] - ref).max() < 1e-12 * max(np.abs(ref).max(), 1e-300)
    assert np.abs(loads_ref["other"]).max() > 0.0        # the side inflow is exercised
    # the rectangular elements take the reference-product path; the general path (any element
    # shape, batched products of the global gradients) gives the same element matrices
    assert all(g["affine"] is not None for g in fe.groups)
    for g in fe.groups:
        Ke, f_e = element_system(g, OIL, 1.0, stabilisation)
        Kg, f_g = element_system({**g, "affine": None}, OIL, 1.0, stabilisation)
        assert np.abs(Ke - Kg).max() < 1e-12 * np.abs(Kg).max()
        assert np.abs(f_e - f_g).max() < 1e-12 * np.abs(f_g).max()
