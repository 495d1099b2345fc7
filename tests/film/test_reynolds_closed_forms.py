"""Verification ladder step 2 (docs/verification.md): Reynolds closed forms.

References
----------
- Infinitely wide inclined slider, h = h0(1 + K(1 − x/B)): W'h0²/(μUB²) = 6[ln(1+K) − 2K/(2+K)]/K²
  (= 0.16024 at K = 1.2), and its pressure p(x) in closed form.
- Infinitely long journal bearing, full Sommerfeld: W = 12πμΩR³Lε/(C²(2+ε²)√(1−ε²)), radial force 0.
- Short (Ocvirk) bearing, half-Sommerfeld: W* = WC²/(μΩRL³) and the coefficient table of
  docs/verification.md (our frame: load −y, ccw rotation).
- Centred full-film journal, any L/D: K_xx = K_yy = 0, K_xy = −K_yx = ΩC_xx/2, C_xy = 0 (§8.1 d).
- Observed mesh-convergence rate of the Q8 discretisation.
"""

from dataclasses import replace

import numpy as np
import pytest

from tpjb.bearing.equilibrium import FilmConditions, film_state
from tpjb.bearing.model import BearingModel
from tpjb.film.reynolds import ReynoldsSystem
from tpjb.mesh.film import build_film_mesh
from tpjb.validation import plain_bearing


def _slider(n: int, B=0.05, h0=20e-6, K=1.2, mu=0.01, U=10.0):
    """1-D slider: the side edges are left natural (∂p/∂z = 0), so the problem is exactly 1-D."""
    m = build_film_mesh(radius=1.0, arc=B, width=0.01, offset=0.5, n_circumferential=n, n_axial=2,
                        half=True, pivot_line=False)
    m = replace(m, side=np.zeros(0, dtype=np.int64))
    rs = ReynoldsSystem(m, 1)
    y = m.nodes[:, 0]
    h = (h0 * (1 + K * (1 - y / B)))[None]
    st = rs.solve(h, mu, U, cavitation="none")
    width = m.z_lines[-1]
    W = rs.integrate(st.p, np.ones_like(st.p))[0] / width
    return W, st, m


def test_inclined_slider_load_and_pressure():
    B, h0, K, mu, U = 0.05, 20e-6, 1.2, 0.01, 10.0
    W, st, m = _slider(24)
    assert abs(W * h0**2 / (mu * U * B**2) - 0.16024) < 2e-5
    # closed-form pressure: p = 6μUB/(h0² K(2+K)) · (x/B)(1 − x/B)... in terms of H = h/h0
    x = m.nodes[:, 0] / B
    H = 1 + K * (1 - x)
    p_exact = 6 * mu * U * B / (h0**2 * K) * (-1 / H + (1 + K) / ((2 + K) * H**2) + 1 / (2 + K))
    p_exact = -p_exact  # h decreases with x: positive pressure
    assert np.max(np.abs(st.p[0] - p_exact)) < 2e-4 * np.max(p_exact)


def test_slider_mesh_convergence_rate():
    """Load error against the closed form falls at the rate of quadratic elements (≥ 3.5)."""
    B, h0, K, mu, U = 0.05, 20e-6, 1.2, 0.01, 10.0
    exact = 6 * mu * U * B**2 / (h0**2 * K**2) * (np.log(1 + K) - 2 * K / (2 + K))
    ns = [4, 8, 16]
    errs = [abs(_slider(n)[0] - exact) for n in ns]
    rates = np.diff(np.log(errs)) / np.diff(np.log(1.0 / np.array(ns)))
    assert np.all(rates > 3.5), rates


def test_long_bearing_full_sommerfeld():
    R, C, mu, Om, eps = 0.05, 1e-4, 0.01, 300.0, 0.5
    b = plain_bearing(radius=R, clearance=C, length=0.02, pad_arc_deg=360, centres_deg=(0.0,),
                      circumferential=96, axial=2)
    m = BearingModel(b)
    # a 1-D variant: natural (∂p/∂z = 0) side edges
    mesh1d = replace(m.mesh, side=np.zeros(0, dtype=np.int64))
    m = BearingModel(b, mesh=mesh1d)
    # groove (pad edges, p = 0) at θ = 180°: journal displaced towards θ = 0, so the ambient line
    # sits at the thickest film, where the full Sommerfeld pressure vanishes
    X = np.array([eps * C, 0.0])
    st = film_state(m, X, FilmConditions(Om * R, mu, None, "none"))
    Q = m.forces(st)
    L = 2 * mesh1d.z_lines[-1]
    W = 12 * np.pi * mu * Om * R**3 * L * eps / (C**2 * (2 + eps**2) * np.sqrt(1 - eps**2))
    assert abs(Q[1] / W - 1) < 1e-4          # force perpendicular to the line of centres
    assert abs(Q[0]) < 1e-4 * W               # no radial force


OCVIRK = {  # ε: (W*, (x, y) of e/C, [Kxx, Kxy, Kyx, Kyy, Cxx, Cxy, Cyy])  docs/verification.md
    0.1: (0.08038, (+0.0992, -0.0127), [2.531, 9.757, -10.381, 1.329, 19.790, -2.532, 20.487]),
    0.3: (0.29238, (+0.2785, -0.1115), [2.413, 2.624, -4.483, 1.795, 6.061, -2.427, 8.153]),
    0.5: (0.75038, (+0.4029, -0.2961), [2.210, 0.858, -3.977, 2.923, 3.055, -2.245, 6.615]),
    0.7: (2.41405, (+0.4377, -0.5463), [1.970, -0.173, -4.535, 5.659, 1.625, -2.027, 7.100]),
}


def _short(eps: float, LD: float):
    R, C, mu, Om = 0.05, 1e-4, 0.01, 300.0
    Ws, (ex, ey), ref = OCVIRK[eps]
    # one 360° pad whose edges (the groove) sit at the thickest film, where Ocvirk's p changes sign
    th = np.degrees(np.arctan2(ey, ex))
    b = plain_bearing(radius=R, clearance=C, length=LD * 2 * R, pad_arc_deg=360, centres_deg=(th,),
                      circumferential=96, axial=8)
    m = BearingModel(b)
    st = film_state(m, np.array([ex * C, ey * C]), FilmConditions(Om * R, mu, None, "gumbel"))
    Q = m.forces(st)
    K, Cm = m.film_coefficients(st)
    W = np.hypot(*Q)
    L = LD * 2 * R
    return W * C**2 / (mu * Om * R * L**3) / Ws, Q, K * C / W, Cm * C * Om / W, ref


@pytest.mark.parametrize("eps", [0.1, 0.3, 0.5, 0.7])
def test_short_bearing_ocvirk_load_and_coefficients(eps):
    ratio, Q, k, c, ref = _short(eps, 0.05)
    # finite-length correction of the short-bearing theory is O((L/D)²), growing with ε:
    # < 0.5 % at L/D = 0.05 up to ε = 0.5, < 1 % at ε = 0.7
    assert abs(ratio - 1) < (5e-3 if eps <= 0.5 else 1e-2)
    assert abs(np.degrees(np.arctan2(Q[1], Q[0])) - 90.0) < 0.2   # film force opposes the −y load
    mine_k = [k[0, 0], k[0, 1], k[1, 0], k[1, 1]]
    mine_c = [c[0, 0], c[0, 1], c[1, 1]]
    # 3 % of the row's largest term: the ambient line of the FE model is fixed while Ocvirk's zero
    # line moves with the journal — a boundary-layer effect of that size in the perturbations
    kmax, cmax = max(map(abs, ref[:4])), max(map(abs, ref[4:]))
    assert np.max(np.abs(np.array(mine_k) - ref[:4])) < 0.03 * kmax
    assert np.max(np.abs(np.array(mine_c) - ref[4:])) < 0.03 * cmax


def test_short_bearing_load_converges_as_LD_squared():
    e1 = abs(_short(0.5, 0.1)[0] - 1)
    e2 = abs(_short(0.5, 0.05)[0] - 1)
    assert 3.0 < e1 / e2 < 5.0


def test_centred_full_film_identities():
    """Centred journal, uniform film: integrating the Couette perturbation by parts gives, with any
    ambient edges, p_x = −(Ω/2) p_ẏ and p_y = (Ω/2) p_ẋ, hence K_xy = ΩC_xx/2, K_yy = ΩC_yx/2,
    K_xx = −ΩC_xy/2, K_yx = −ΩC_yy/2 (the docs/verification.md identities when the bearing is
    axisymmetric). Discretely they hold to the interpolation error of cos θ (≈ 1e-3 here)."""
    R, C, mu, Om = 0.05, 1e-4, 0.01, 300.0
    b = plain_bearing(radius=R, clearance=C, length=0.04, pad_arc_deg=360, centres_deg=(0.0,),
                      circumferential=64, axial=8)
    m = BearingModel(b)
    st = film_state(m, np.zeros(2), FilmConditions(Om * R, mu, None, "none"))
    K, Cm = m.film_coefficients(st)
    scale = np.max(np.abs(K))
    expected = 0.5 * Om * np.array([[-Cm[0, 1], Cm[0, 0]], [-Cm[1, 1], Cm[1, 0]]])
    assert np.max(np.abs(K - expected)) < 2e-3 * scale
    # a two-pad arrangement symmetric about both axes: C diagonal-dominant, K skew
    b2 = plain_bearing(radius=R, clearance=C, length=0.04, pad_arc_deg=170, centres_deg=(0.0, 180.0),
                       circumferential=48, axial=8)
    m2 = BearingModel(b2)
    st2 = film_state(m2, np.zeros(2), FilmConditions(Om * R, mu, None, "none"))
    K2, C2 = m2.film_coefficients(st2)
    s2 = np.max(np.abs(K2))
    assert abs(K2[0, 1] - 0.5 * Om * C2[0, 0]) < 2e-3 * s2
    assert abs(C2[0, 1]) < 1e-10 * np.max(np.abs(C2))


def test_swift_stieber_on_a_load_between_pads_bearing():
    """The tilt scan of a load-between-pads bearing reaches positions where every pad diverges and
    the film has no pressure anywhere; the Swift–Stieber solver must return p = 0 there (it raised).
    Reference: with so little cavitation at equilibrium Swift–Stieber and Gumbel agree — h_min and
    e/C_b within 0.1 % (measured 6e-5) on the Fillon bearing at 4000 rpm, 10 kN."""
    from tpjb.bearing.solve import solve_point
    from tpjb.config import load_bearing

    b = load_bearing("config/bearings/fillon-1992.yaml",
                     mesh={"circumferential": 12, "axial": 4, "radial": 1})
    r = solve_point(b, speed_rpm=4000.0, load_n=10_000.0, cavitation="reynolds")
    g = solve_point(b, speed_rpm=4000.0, load_n=10_000.0, cavitation="gumbel")
    assert r.converged, r.message
    assert r.h_min == pytest.approx(g.h_min, rel=1e-3)
    assert r.eccentricity_ratio == pytest.approx(g.eccentricity_ratio, rel=1e-3)
