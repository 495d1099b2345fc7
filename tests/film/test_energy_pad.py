"""Film energy equation on a realistic loaded pad: global energy balance, injection, wiggles.

The pad is the paper's (Table 1; docs/conventions.md) at 9000 rpm, μ = 0.014 Pa s, with a rigid-pad film
h = C_p − (e_rad + C_p − C_b) cos φ − t sin φ (docs/conventions.md; e_rad = 50 µm, t = 49.7 µm gives
h_le/h_te ≈ 2.5) and one hole (d0 = l0 = 5 mm) on the centre line at 25 % of the arc. The pressure
comes from a small FE solve of the modified Reynolds equation written here (docs/theory/reynolds.md, Gumbel
clipping, the hole's reaction term from :func:`tpjb.film.injection.hole_integrals`), independent of
the library's solver.

Checks (references and tolerances):
* energy balance — ∫Φ dA (+ pressure work) = heat carried out by all flows + heat into the orifice
  oil (+ heat into the pad): within 1 % (brief; measured < 0.1 % with SUPG). Enthalpy is taken
  relative to the inlet temperature, so the Reynolds solution's own small mass defect (measured
  0.3–0.9 % of the inflow, checked separately below 1.5 %) does not enter;
* dissipation identity: ∫Φ = P_shaft + ∫ p w dA, within 0.2 % (exact for p = 0 on the edges; the
  measured gap is 0.01–0.02 %);
* the half model equals the full pad (×2 area factor) to 0.1 %;
* maximum principle at 40 bar: T ≥ min(T_inlet, T_inj). Plain Galerkin breaks it by ~30 K and
  loses the energy balance; SUPG stays within a few kelvin (a residual rim undershoot, reported in
  docs/theory/energy.md) and keeps the balance.
"""

import numpy as np
import pytest
import scipy.sparse.linalg as spla

from tpjb.fem import q8
from tpjb.fem.assembly import Assembler, element_gradients
from tpjb.fem.quadrature import gauss_square
from tpjb.film.energy import FilmEnergy, Injection, OilThermal
from tpjb.film.injection import hole_integrals
from tpjb.mesh.film import build_film_mesh

R, ARC, L = 0.0508, np.deg2rad(60.0), 0.04445
B = R * ARC
CP, CB = 121e-6, 102e-6
OIL = OilThermal(863.5, 1900.0, 0.13)
U = 9000 * 2 * np.pi / 60 * R
MU, MU_INJ = 0.014, 0.0198
D0 = L0 = 5e-3


def _pad(nc=30, na=8, half=True, hole=True):
    holes = np.array([[0.25 * B, 0.0]]) if hole else np.zeros((0, 2))
    m = build_film_mesh(radius=R, arc=ARC, width=L, offset=0.6, n_circumferential=nc, n_axial=na,
                        half=half, holes=[tuple(c) for c in holes], hole_diameter=D0)
    phi = m.nodes[:, 0] / R - 0.6 * ARC
    h = CP - (50e-6 + CP - CB) * np.cos(phi) - 49.7e-6 * np.sin(phi)
    return m, holes, h


def _reynolds(m, h, holes, P_inj):
    """Modified Reynolds equation, Q8 Galerkin, p = 0 on the edges, Gumbel clipping."""
    pts, wts = gauss_square(3)
    N = q8.shape(pts)
    dN, detJ = element_gradients(m.nodes, m.conn, q8.shape_derivatives(pts))
    hq = h[m.conn] @ N.T
    wd = detJ * wts
    asm = Assembler(m.conn, m.n_nodes)
    K = asm.matrix(np.einsum("eq,eqad,eqbd->eab", hq**3 / MU * wd, dN, dN))
    f = asm.vector(np.einsum("eq,eqa->ea", 6 * U * hq * wd, dN[..., 0]))
    if len(holes):
        hi = hole_integrals(m, holes, D0)
        K = K + 3 / (MU_INJ * L0) * hi.F_mass
        f = f + 3 * P_inj / (MU_INJ * L0) * hi.F_load
    p = np.zeros(m.n_nodes)
    free = np.setdiff1d(np.arange(m.n_nodes), m.dirichlet)
    p[free] = spla.spsolve(K[free][:, free].tocsc(), f[free])
    return np.maximum(p, 0.0), p


def _solve(P_inj, hole=True, half=True, nc=30, na=8, T_in=55.0, **kw):
    m, holes, h = _pad(nc, na if half else 2 * na, half, hole)
    p, p_raw = _reynolds(m, h, holes, P_inj)
    inj = Injection(holes, D0, L0, P_inj, MU_INJ, 50.0) if hole else None
    # the orifice law takes the unclipped pressure (FilmEnergy docstring, ``p_injection``)
    fe = FilmEnergy.from_keywords(m, h, p, MU, U, OIL, inj, p_injection=p_raw, **kw)
    return m, p, fe, fe.solve(T_in)


CASES = [(0.0, False), (0.0, True), (20e5, True), (40e5, True)]


@pytest.mark.parametrize("P_inj, hole", CASES)
def test_energy_balance(P_inj, hole):
    m, p, fe, s = _solve(P_inj, hole)
    assert p.max() > 30e5                        # a loaded pad (measured 36–45 bar)
    assert abs(s.energy_residual()) < 0.01       # measured ≤ 7e-4
    assert abs(s.mass_residual()) < 0.015 * s.leading.inflow
    assert s.dissipation > 1000.0                # W, measured 1.43–1.55 kW
    # dissipation identity: ∫Φ = P_shaft + ∫ p w dA
    assert s.dissipation == pytest.approx(s.shaft_power + s.flow_work, rel=2e-3)
    # outlet hotter than the inlet, flux-weighted
    assert s.trailing.T_out_c > s.T_inlet_c + 5.0
    assert s.side.outflow > 0.0
    if hole and P_inj > 0:
        assert s.injected_flow > 1e-5            # m³/s, measured 2.0e-5 (20 bar), 5.6e-5 (40 bar)
    if hole and P_inj == 0:
        # an open hole at 0 bar gauge is not passive: the film drains into its upstream part and
        # sucks supply oil from its downstream part (tiny suction, large orifice conductance)
        assert s.drained_flow > 0.0 and s.T_drain_c > 50.0


def test_injection_cools_the_stream_and_raises_inflow_balance():
    _, _, _, s0 = _solve(0.0, hole=False)
    _, _, _, s4 = _solve(40e5)
    assert s4.injected_flow > 0.0
    assert s4.T_mean_c < s0.T_mean_c            # the paper's Fig. 8C trend on a frozen film


def test_half_model_equals_full_pad():
    _, _, _, sh = _solve(40e5, half=True)
    _, _, _, sf = _solve(40e5, half=False)
    for attr in ("dissipation", "shaft_power", "injected_flow", "T_mean_c"):
        assert getattr(sh, attr) == pytest.approx(getattr(sf, attr), rel=1e-3), attr
    assert sh.trailing.outflow == pytest.approx(sf.trailing.outflow, rel=1e-3)
    assert sh.trailing.T_out_c == pytest.approx(sf.trailing.T_out_c, abs=0.05)
    assert sh.side.outflow == pytest.approx(sf.side.outflow, rel=1e-3)


def test_heat_into_pad_enters_the_balance():
    m, p, fe, s = _solve(20e5, wall_htc=2000.0, T_wall_c=55.0)
    assert s.heat_to_pad > 10.0                  # W
    assert abs(s.energy_residual()) < 0.01
    _, _, _, s_ad = _solve(20e5)
    assert s.T_mean_c < s_ad.T_mean_c


def test_pressure_work_switch():
    _, _, _, s = _solve(40e5, pressure_work=1.0)
    assert s.pressure_work == pytest.approx(s.flow_work, rel=1e-12)
    assert s.pressure_work > 30.0               # W: the double-counted P_inj·Q_inj scale
    assert abs(s.energy_residual()) < 0.01


def test_galerkin_breaks_maximum_principle_supg_does_not():
    T_low = 50.0                                 # min(T_inlet = 55, T_inj = 50)
    _, _, _, g = _solve(40e5, stabilisation="none")
    _, _, _, s = _solve(40e5)
    assert g.T_c.min() < T_low - 10.0            # measured 35.4 °C (14.6 K undershoot)
    # with the weak inflow condition Galerkin is conservative too (0.17 %): it wiggles, it does not
    # leak; with strong (Dirichlet) inflow its reactions break the balance by 6.4 %
    _, _, _, gs = _solve(40e5, stabilisation="none", inflow="strong")
    assert abs(gs.energy_residual()) > 0.02
    assert s.T_c.min() > T_low - 8.0             # measured 42.8 °C, at the hole's lateral rim
    assert abs(s.energy_residual()) < 0.01
    _, _, _, d = _solve(40e5, discontinuity_capturing=0.7)
    assert d.T_c.min() > s.T_c.min() + 2.0       # measured 47.0 °C
