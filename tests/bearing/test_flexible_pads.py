"""Flexible pads in the bearing: rigid limit, perturbation with bending coordinates,
convergence in the number of modes.

References: the rigid-pad model (analytic tilt field −R_piv sin φ) as the E → ∞ limit; central
finite differences of the equilibrium forces; the modal series' convergence.
"""

from dataclasses import replace

import numpy as np
import pytest

from tpjb.bearing.flexible import pad_basis_for
from tpjb.bearing.solve import bearing_model, solve_point
from tpjb.config import load_bearing

PAPER = "config/bearings/cerda-varela-santos-2012.yaml"


@pytest.fixture(scope="module")
def coarse():
    return load_bearing(PAPER, mesh={"circumferential": 16, "axial": 6, "radial": 2})


def test_stiff_pads_reproduce_the_rigid_model(coarse):
    stiff = replace(coarse, pad_material=replace(coarse.pad_material,
                                                 youngs_modulus=coarse.pad_material.youngs_modulus * 1e4))
    kw = dict(speed_rpm=9000, load_n=1918, viscosity_pa_s=0.014)
    rigid = solve_point(stiff, **kw)
    flex = solve_point(stiff, modes_per_pad=2, **kw)
    assert flex.converged and rigid.converged
    # the FE tilt mode is the exact rigid rotation of the meshed pad, whose surface differs from
    # the film's parametrisation by O(d/R_piv) = 3e-4 (docs/conventions.md): 1e-3 relative
    assert abs(flex.h_min / rigid.h_min - 1) < 1e-3
    for A, B in zip(flex.reduced(), rigid.reduced(), strict=True):
        assert np.max(np.abs(A - B)) < 1e-3 * np.abs(B).max()
    np.testing.assert_allclose(flex.pad_tilts, rigid.pad_tilts, rtol=2e-3, atol=1e-7)


def test_perturbation_with_bending_coordinates_matches_finite_differences(coarse, film_stiffness_fd):
    r = solve_point(coarse, speed_rpm=9000, load_n=1918, p_inj_bar=20, viscosity_pa_s=0.014,
                    modes_per_pad=2)
    assert r.converged
    assert r.coefficients.dofs[2:4] == ("pad1_tilt", "pad1_mode1")
    basis = pad_basis_for(coarse, 2)
    from tpjb.bearing.flexible import pad_modes_from_basis

    m = bearing_model(coarse, "fine", pad_modes_from_basis(coarse, basis, 2))
    _, _, st, Kfd = film_stiffness_fd(m, coarse, r, 20.0, 0.014, 9000)
    K, _ = m.film_coefficients(st)
    assert np.max(np.abs(K - Kfd) / np.abs(K).max(axis=1, keepdims=True)) < 1e-4


def test_results_converge_with_the_number_of_modes(coarse):
    kw = dict(speed_rpm=9000, load_n=1918, viscosity_pa_s=0.014)
    res = [solve_point(coarse, modes_per_pad=n, **kw) for n in (1, 2, 3, 4)]
    assert all(r.converged for r in res)
    h = np.array([r.h_min for r in res])
    kyy = np.array([r.reduced()[0][1, 1] for r in res])
    # the first bending mode carries most of the change; further modes change much less
    assert abs(h[2] - h[1]) < 0.3 * abs(h[1] - h[0])
    assert abs(kyy[3] - kyy[2]) < 0.3 * abs(kyy[1] - kyy[0])
    # the full M holds the pads' modal masses: tilt inertia and bending masses
    M = res[1].coefficients.M
    assert np.isclose(M[2, 2], pad_basis_for(coarse, 2).pivot_inertia)


def test_softer_pads_trends(coarse):
    """Pad flexibility (E from ∞ to 50 GPa): the pressure bends the pad's arms outward about the
    pivot, opening the film at both edges — the minimum film (at the trailing edge) grows and the
    pad tilts further — and the direct damping falls (the classical finding of Lund & Pedersen
    1987, "The influence of pad flexibility on the dynamic coefficients of a tilting pad journal
    bearing", J. Tribol. 109). Each trend must be monotone in E."""
    h, tilt, cxx, cyy = [], [], [], []
    for E in (2e13, 400e9, 200e9, 100e9, 50e9):
        b = replace(coarse, pad_material=replace(coarse.pad_material, youngs_modulus=E))
        r = solve_point(b, speed_rpm=9000, load_n=1918, viscosity_pa_s=0.014, modes_per_pad=2)
        assert r.converged
        K, C = r.reduced()
        h.append(r.h_min)
        tilt.append(r.pad_tilts[3])
        cxx.append(C[0, 0])
        cyy.append(C[1, 1])
    assert np.all(np.diff(h) > 0) and np.all(np.diff(tilt) > 0)
    assert np.all(np.diff(cxx) < 0) and np.all(np.diff(cyy) < 0)
