"""SUPG operator of the film energy equation (docs/theory/energy.md).

1. Manufactured solution. PDE (no holes, adiabatic):

       ρc_p q·∇T − ∇·(k_c h ∇T) = Φ + s,   q = (Uh/2 − h³/(12μ) p_ȳ, −h³/(12μ) p_z̄),
       Φ = μU²/h + h³/(12μ)|∇p|²,

   on the paper's half pad, with h = h_l − (h_l − h_t) ȳ/B (linear), μ constant and
   p = P0 ȳ(B − ȳ)/B² + P1 (ȳ/B)(z̄/L_h)² (both in the Q8 space, so the coefficients are exact), and

       T = T0 + A sin(πȳ/(2B)) cos(πz̄/L_h),

   which is T0 on the (inflow) leading edge and has zero normal derivative on the trailing edge, the
   side and the symmetry plane, so it satisfies the natural conditions. s is computed analytically.
   Expected L2 rates: k + ½ = 2.5 (convection dominated, SUPG theory) to k + 1 = 3 (diffusive).
   Measured at the film's Péclet number (cell Pe ~1e5): 2.69, 2.82, 2.69 → fitted ~2.75; with
   k_c × 1e6 (cell Pe ~0.1): 2.92, 2.98, 3.00.

2. Discontinuous inflow data at cell Pe ~1e5 (Brooks & Hughes' skew-advection benchmark in film
   form): uniform film, p = P0 (z̄/L_h)² (negative side gradient drives oil in across the side edge),
   oil at 50 °C enters across the leading edge and at 80 °C across the side edge, and s cancels Φ, so
   the exact solution takes only the values 50 and 80 (maximum principle). Plain Galerkin
   oscillates across the whole field; SUPG confines the over/undershoot to the elements at the
   layer; crosswind discontinuity capturing removes most of what remains.
"""

import numpy as np
import pytest

from tpjb.fem import q8
from tpjb.fem.assembly import element_gradients
from tpjb.fem.quadrature import gauss_square
from tpjb.film.energy import FilmEnergy, OilThermal
from tpjb.mesh.film import build_film_mesh

R, ARC, L = 0.0508, np.deg2rad(60.0), 0.04445
B, LH = R * ARC, L / 2
U = 9000 * 2 * np.pi / 60 * R
MU = 0.02


def _mesh(nc, na):
    return build_film_mesh(radius=R, arc=ARC, width=L, offset=0.6, n_circumferential=nc,
                           n_axial=na, half=True, pivot_line=False)


class _MMS:
    hl, ht, P0, P1, T0, A = 2e-4, 1e-4, 2e5, -1e5, 50.0, 10.0

    def __init__(self, oil):
        self.oil = oil

    def h(self, y):
        return self.hl - (self.hl - self.ht) * y / B

    def p(self, y, z):
        return self.P0 * y * (B - y) / B**2 + self.P1 * (y / B) * (z / LH) ** 2

    def T(self, y, z):
        return self.T0 + self.A * np.sin(np.pi * y / (2 * B)) * np.cos(np.pi * z / LH)

    def source(self, y, z):
        k, rc = self.oil.conductivity, self.oil.rho_cp
        h, hy = self.h(y), -(self.hl - self.ht) / B
        c = h**3 / (12 * MU)
        py = self.P0 * (B - 2 * y) / B**2 + self.P1 * z**2 / (B * LH**2)
        pz = 2 * self.P1 * y * z / (B * LH**2)
        qy, qz = U * h / 2 - c * py, -c * pz
        ky, kz = np.pi / (2 * B), np.pi / LH
        Ty = self.A * ky * np.cos(ky * y) * np.cos(kz * z)
        Tz = -self.A * kz * np.sin(ky * y) * np.sin(kz * z)
        lap = -(ky**2 + kz**2) * self.A * np.sin(ky * y) * np.cos(kz * z)
        div = k * (hy * Ty + h * lap)
        phi = MU * U**2 / h + c * (py**2 + pz**2)
        return rc * (qy * Ty + qz * Tz) - div - phi


def _l2_error(m, T_h, exact):
    pts, wts = gauss_square(4)
    N = q8.shape(pts)
    _, detJ = element_gradients(m.nodes, m.conn, q8.shape_derivatives(pts))
    xq = np.einsum("qa,ead->eqd", N, m.nodes[m.conn])
    err = T_h[m.conn] @ N.T - exact(xq[..., 0], xq[..., 1])
    return np.sqrt(np.sum(err**2 * detJ * wts) / np.sum(detJ * wts))


def _mms_rate(k_factor, inflow="weak"):
    oil = OilThermal(863.5, 1900.0, 0.13 * k_factor)
    case = _MMS(oil)
    ns, errs = [8, 16, 32], []
    for n in ns:
        m = _mesh(n, n // 2)
        y, z = m.nodes.T
        fe = FilmEnergy.from_keywords(m, case.h(y), case.p(y, z), MU, U, oil, source=case.source,
                                      inflow=inflow)
        if inflow == "strong":
            assert set(fe.dirichlet) == set(m.leading)      # inflow only on the leading edge
        errs.append(_l2_error(m, fe.solve(case.T0).T_c, case.T))
    return -np.polyfit(np.log(ns), np.log(errs), 1)[0], errs


@pytest.mark.parametrize("inflow", ["weak", "strong"])
def test_mms_rate_film_peclet(inflow):
    slope, errs = _mms_rate(1.0, inflow)
    assert errs[-1] < 5e-4                 # K, against a 10 K amplitude (measured 2.9e-4 both)
    assert slope > 2.5                     # SUPG theory: k + 1/2 = 2.5; measured ~2.75


def test_mms_rate_diffusive():
    # strong inflow only: with k_c × 1e6 the manufactured field carries a diffusive flux across the
    # leading edge, which the weak (upwind-flux, Danckwerts-type) condition rightly does not
    # reproduce; at the film's Péclet number (above) that flux is negligible and both agree
    slope, _ = _mms_rate(1e6, "strong")
    assert slope > 2.9                     # Galerkin-like regime: k + 1 = 3; measured ~2.97


def _skew(stabilisation, dc=0.0, kk=1.0, nc=40, na=12, inflow="weak"):
    oil = OilThermal(863.5, 1900.0, 0.13)
    h0, mu = 1e-4, 0.014
    c = h0**3 / (12 * mu)
    P0 = kk * (U * h0 / 2) * LH / (2 * c)   # side inflow angle ~ atan(kk) at the side edge
    m = _mesh(nc, na)
    z = m.nodes[:, 1]

    def cancel_phi(y, z):
        return -(mu * U**2 / h0 + c * (2 * P0 * z / LH**2) ** 2)

    fe = FilmEnergy.from_keywords(m, np.full(m.n_nodes, h0), P0 * (z / LH) ** 2, mu, U, oil,
                    stabilisation=stabilisation, source=cancel_phi, T_ambient_c=80.0,
                    discontinuity_capturing=dc, dc_iterations=80, inflow=inflow)
    return m, fe, fe.solve(50.0)


def test_side_inflow_gets_ambient_temperature():
    m, fe, s = _skew("supg", inflow="strong")
    assert set(fe.dirichlet_leading) == set(m.leading)
    side_in = np.setdiff1d(m.side, m.leading)
    assert set(fe.dirichlet_other) == set(side_in)
    np.testing.assert_allclose(s.T_c[side_in], 80.0)
    assert s.side.inflow > 0 and s.trailing.outflow > 0
    assert s.leading.T_in_c == pytest.approx(50.0)
    assert s.side.T_in_c == pytest.approx(80.0, abs=0.2)  # the shared corner node is at 50
    # weak inflow: the entering enthalpy is exactly ρc_p Q_in T_amb; the nodal field follows the
    # inflow data to within the layer the 50 → 80 °C jump at the corner leaves (measured 1.5 K)
    m, fe, s = _skew("supg")
    assert fe.dirichlet.size == 0
    assert s.side.T_in_c == pytest.approx(80.0, rel=1e-12)
    assert s.leading.T_in_c == pytest.approx(50.0, rel=1e-12)
    np.testing.assert_allclose(s.T_c[side_in], 80.0, atol=2.0)


def _oscillation(m, T, skip_cols=2):
    """Max violation of [50, 80] and mean |violation| away from the first element columns."""
    viol = np.maximum(50.0 - T, 0.0) + np.maximum(T - 80.0, 0.0)
    far = m.nodes[:, 0] > m.y_lines[2 * skip_cols]
    return viol.max(), viol[far].max(), viol[far].mean()


def test_galerkin_wiggles_supg_does_not():
    mg, _, g = _skew("none")
    ms, _, s = _skew("supg")
    md, fd, d = _skew("supg", dc=0.7)
    vg, s_max = _oscillation(mg, g.T_c), _oscillation(ms, s.T_c)
    vd = _oscillation(md, d.T_c)
    # Galerkin: the field is polluted far from the layer (measured max 11.0 K, mean 0.92 K)
    assert vg[1] > 8.0 and vg[2] > 0.5
    # SUPG: localised at the layer, clearly smaller (measured 6.3 K max, mean 0.26 K)
    assert s_max[1] < 0.8 * vg[1] and s_max[2] < 0.4 * vg[2]
    # with discontinuity capturing: overshoot above 80 °C down to 0.12 K, 0.67 K undershoot in the
    # corner element only (the inflow data jump inside one element), nothing elsewhere
    assert d.T_c.max() < 80.0 + 0.2
    assert vd[1] < 1.0 and vd[2] < 0.05
    assert fd.dc_info["last_change_k"] < 1e-3
