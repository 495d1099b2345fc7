"""Verification ladder step 5 (docs/verification.md §5, docs/theory/coefficients.md): dynamic coefficients.

References: central finite differences of the equilibrium forces (displacements) and of the
squeeze-film forces (velocities); Lund's result that with zero pad inertia and frictionless pivots
the frequency-reduced K(ω), C(ω) are symmetric; mirror symmetry of a centrally pivoted pad set
about the load line; frame invariance K' = R K Rᵀ under a rotation of pivots and load.
"""

from dataclasses import replace

import numpy as np
import pytest

from tpjb.bearing.solve import bearing_model, solve_point
from tpjb.coefficients import BearingCoefficients
from tpjb.config import load_bearing

PAPER = "config/bearings/cerda-varela-santos-2012.yaml"


@pytest.fixture(scope="module")
def coarse_paper():
    return load_bearing(PAPER, mesh={"circumferential": 24, "axial": 8})


@pytest.mark.parametrize("p_inj_bar", [0.0, 40.0])
def test_perturbation_matches_finite_differences(coarse_paper, p_inj_bar, film_stiffness_fd):
    b = coarse_paper
    r = solve_point(b, speed_rpm=9000, load_n=1918, p_inj_bar=p_inj_bar, viscosity_pa_s=0.014)
    assert r.converged
    m = bearing_model(b)
    X, cond, st, Kfd = film_stiffness_fd(m, b, r, p_inj_bar, 0.014, 9000)
    inj = cond.injection
    K, C = m.film_coefficients(st)
    s = m.coordinate_scales()
    Cfd = np.zeros_like(C)
    for j in range(m.n_coords):
        v = 1e-5 * s[j] * cond.surface_speed / b.journal_radius     # a small squeeze velocity
        g = m.sensitivities
        col = j if j < 2 else 2 + (j - 2) % m.modes.count
        dhdt = v * (g[col] if j < 2 else g[col] * (np.arange(m.n_pads) == (j - 2) // m.modes.count)[:, None])
        sp_ = m.reynolds.solve(st.h, 0.014, cond.surface_speed, inj, "gumbel", dhdt=dhdt)
        sm_ = m.reynolds.solve(st.h, 0.014, cond.surface_speed, inj, "gumbel", dhdt=-dhdt)
        Cfd[:, j] = -(m.forces(sp_) - m.forces(sm_)) / (2 * v)
    # 4 digits, relative to each row's largest entry
    assert np.max(np.abs(K - Kfd) / np.abs(K).max(axis=1, keepdims=True)) < 1e-4
    assert np.max(np.abs(C - Cfd) / np.abs(C).max(axis=1, keepdims=True)) < 1e-4
    # C is symmetric when nothing changes the active (pressurised) set
    assert np.max(np.abs(C - C.T)) < 1e-4 * np.abs(C).max()


def test_reduced_coefficients_symmetric_without_pad_inertia(coarse_paper):
    r = solve_point(coarse_paper, speed_rpm=9000, load_n=1918, viscosity_pa_s=0.014)
    c = r.coefficients
    massless = BearingCoefficients(c.dofs, c.K, c.C, np.zeros_like(c.M))
    for omega in (0.0, 300.0, 942.5, 3000.0):
        K, C = massless.reduced(omega)
        assert abs(K[0, 1] - K[1, 0]) < 1e-6 * abs(K).max()
        assert abs(C[0, 1] - C[1, 0]) < 1e-6 * abs(C).max()
    # with inertia a (small) asymmetry appears, as it should
    K, _ = c.reduced(942.5)
    assert abs(K[0, 1] - K[1, 0]) > 1e-6 * abs(K).max()


@pytest.mark.parametrize("pivots", [[45, 135, 225, 315], [54, 126, 198, 270, 342]])
def test_mirror_symmetric_bearing_has_no_cross_coupling(coarse_paper, pivots):
    """Offset 0.5 and pads symmetric about the −y load line (LBP and LOP)."""
    pads = replace(coarse_paper.pads, count=len(pivots), offset=0.5,
                   pivot_angles=tuple(np.radians(pivots)))
    b = replace(coarse_paper, pads=pads, injection=None)
    r = solve_point(b, speed_rpm=6000, load_n=1500, viscosity_pa_s=0.02)
    assert r.converged
    assert abs(r.journal_position[0]) < 1e-9 * b.assembled_clearance
    # each centrally pivoted, massless pad only pushes along its pivot line (Lund), and the pivot
    # lines are symmetric about the load: no cross-coupling at any frequency
    c = r.coefficients
    massless = BearingCoefficients(c.dofs, c.K, c.C, np.zeros_like(c.M))
    for omega in (0.0, 6000 * np.pi / 30):
        K, C = massless.reduced(omega)
        assert abs(K[0, 1]) < 1e-7 * K[1, 1] and abs(K[1, 0]) < 1e-7 * K[1, 1]
        assert abs(C[0, 1]) < 1e-7 * C[1, 1] and abs(C[1, 0]) < 1e-7 * C[1, 1]


def test_rotating_pivots_and_load_rotates_coefficients(coarse_paper):
    psi = np.radians(17.0)
    r0 = solve_point(coarse_paper, speed_rpm=9000, load_n=1918, viscosity_pa_s=0.014)
    pads = replace(coarse_paper.pads, pivot_angles=tuple(a + psi for a in coarse_paper.pads.pivot_angles))
    r1 = solve_point(replace(coarse_paper, pads=pads), speed_rpm=9000, load_n=1918,
                     load_angle_deg=270 + 17.0, viscosity_pa_s=0.014)
    Rm = np.array([[np.cos(psi), -np.sin(psi)], [np.sin(psi), np.cos(psi)]])
    for A0, A1 in zip(r0.reduced(), r1.reduced(), strict=True):
        assert np.allclose(A1, Rm @ A0 @ Rm.T, rtol=0, atol=1e-6 * np.abs(A0).max())
    assert np.allclose(r1.journal_position, Rm @ r0.journal_position, atol=1e-6 * 102e-6)


def test_clockwise_bearing_is_the_mirror_image(coarse_paper):
    mirrored_pivots = tuple(np.pi - a for a in coarse_paper.pads.pivot_angles)
    cw = replace(coarse_paper, rotation="cw", pads=replace(coarse_paper.pads, pivot_angles=mirrored_pivots))
    r_ccw = solve_point(coarse_paper, speed_rpm=9000, load_n=1918, viscosity_pa_s=0.014)
    r_cw = solve_point(cw, speed_rpm=9000, load_n=1918, viscosity_pa_s=0.014)
    # mirror about the y axis: x → −x
    assert np.allclose(r_cw.journal_position, [-r_ccw.journal_position[0], r_ccw.journal_position[1]],
                       atol=1e-6 * 102e-6)
    S = np.diag([-1.0, 1.0])
    for A0, A1 in zip(r_ccw.reduced(), r_cw.reduced(), strict=True):
        assert np.allclose(A1, S @ A0 @ S, atol=1e-6 * np.abs(A0).max())
    assert np.isclose(r_cw.attitude_angle_deg, r_ccw.attitude_angle_deg, atol=1e-6)
