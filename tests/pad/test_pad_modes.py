"""Pad eigenmodes and the pseudo-modal basis (docs/pads.md, docs/verification.md).

Checks and tolerances:
- The line pivot leaves exactly one zero-energy mode: λ₁/λ₂ < 1e-8 (measured ~1e-13; round-off of
  the shift-invert with σ = −(2π·1 kHz)²), and the first eigenvector is the rigid rotation about
  the pivot line to 1e-8 in the M-norm.
- Its film-face radial component is −R_piv sin φ_X *exactly* (φ_X the node's angle about the bearing
  centre), and −R_piv sin φ with the film angle φ = y/R − γα0 up to the geometric O(d/R) difference
  of the two parametrisations: sin φ_X / sin φ = R_s/|X| ≈ 1 + (d/R_s) cos φ, d = C_p − C_b, so
  |φ_r + R_piv sin φ| ≤ 1.01 (d/R_s) R_piv |sin φ| (d/R_s = 3.7e-4 for the paper pad).
- Modal mass of the 1-rad tilt = moment of inertia about the pivot line: full-pad value within 1e-6
  of the annular-sector closed form (geometric O(Δψ⁴) error, see test_pad_mesh).
- Half and full models give the same symmetric modes: frequencies to 1e-8, film shapes to 1e-6; the
  full pad's antisymmetric (twisting) modes, lower than the first symmetric bending mode, are
  skipped by the default ``axial_modes="symmetric"``.
- Modal force: Vᵀ f (consistent pad-face load of the film pressure) equals ∫ p φ_r dA on the film
  mesh to 0.5 %: the film integrates on radius R, the pad face is at R_s (C_p/R = 0.24 %), and
  φ_r is taken along the radius from the bearing centre, the pad normal along the radius from O_p,
  an angle ~(d/R) sin φ apart, which matters for the tangential part of bending modes (measured
  0.23–0.37 %). With the pad normal and the factor R_s/R the two agree to 3e-4 (isoparametric
  arcs on this coarse mesh).
- Reproducible: the eigensolver starts from a fixed vector, so the same matrices give the same modes
  to the last bit (ARPACK's own random start moves them by ~1e-14 from run to run, enough to change
  which iteration a cycling thermal point of the averaged film stops at).
"""

import numpy as np
import pytest
from pad_cases import CB, CP, GEOM, R, film, pad, sector_mass_inertia

from tpjb.fem import q8
from tpjb.fem.assembly import element_gradients
from tpjb.fem.quadrature import gauss_square
from tpjb.pad import PadBasis, build_pad_basis, pseudo_modal_basis
from tpjb.pad.elasticity import elasticity_matrices, film_pressure_load


@pytest.fixture(scope="module")
def half_modes():
    fm, pm = pad(n_c=10, n_a=2, n_r=2, half=True)
    K, M = elasticity_matrices(pm, GEOM["youngs_modulus"], GEOM["poisson_ratio"], GEOM["density"])
    return fm, pm, K, M, pseudo_modal_basis(pm, K, M, 4)


def test_eigenmodes_are_the_same_to_the_last_bit_on_every_call(half_modes):
    from tpjb.pad.modes import eigenmodes

    _, pm, K, M, _ = half_modes
    w1, v1 = eigenmodes(pm, K, M, 3)
    w2, v2 = eigenmodes(pm, K, M, 3)     # ARPACK's own random start differs from call to call
    np.testing.assert_array_equal(w1, w2)
    np.testing.assert_array_equal(v1, v2)


def test_tilt_is_the_only_zero_mode(half_modes):
    *_, md = half_modes
    assert abs(md.eigenvalues[0]) < 1e-8 * md.eigenvalues[1]
    assert md.eigenvalues[1] > 0
    assert md.tilt_shape_error < 1e-8
    assert md.offdiagonal < 1e-10
    assert abs(md.modal_stiffness[0]) < 1e-10 * md.modal_stiffness[1] * 1e-4   # N m/rad² vs N/m·m²


def test_tilt_radial_shape(half_modes):
    fm, pm, *_, md = half_modes
    x = pm.coords[pm.film_to_pad]
    phi_x = np.arctan2(x[:, 1], x[:, 0])
    assert np.allclose(md.phi_r[0], -pm.r_pivot * np.sin(phi_x), rtol=0, atol=1e-13 * pm.r_pivot)
    phi = fm.nodes[:, 0] / R - pm.offset * pm.arc
    d_over_rs = (CP - CB) / (R + CP)
    dev = np.abs(md.phi_r[0] + pm.r_pivot * np.sin(phi))
    assert np.all(dev <= 1.01 * d_over_rs * pm.r_pivot * np.abs(np.sin(phi)) + 1e-15)
    assert dev.max() > 0.5 * d_over_rs * pm.r_pivot * np.abs(np.sin(phi)).max()  # the bound is tight
    # positive tilt closes the trailing part of the film (converging film in the rotation sense)
    assert np.all(md.phi_r[0][phi > 0.01] < 0)


def test_tilt_modal_mass_is_pivot_inertia(half_modes):
    *_, md = half_modes
    _, inertia = sector_mass_inertia()
    assert 2 * md.modal_mass[0] == pytest.approx(inertia, rel=1e-6)


def test_bending_normalisation(half_modes):
    *_, md = half_modes
    assert np.allclose(np.abs(md.phi_r[1:]).max(axis=1), 1.0)
    assert np.allclose(md.phi_r[1:][np.arange(3), np.abs(md.phi_r[1:]).argmax(axis=1)], 1.0)
    assert np.all(np.diff(md.frequencies_hz) > 0)


def test_half_and_full_models_agree():
    fh, ph = pad(n_c=10, n_a=2, n_r=2, half=True)
    ff, pf = pad(n_c=10, n_a=4, n_r=2, half=False)
    args = (GEOM["youngs_modulus"], GEOM["poisson_ratio"], GEOM["density"])
    mh = pseudo_modal_basis(ph, *elasticity_matrices(ph, *args), 3)
    mf = pseudo_modal_basis(pf, *elasticity_matrices(pf, *args), 7, axial_modes="all")
    # the full pad has antisymmetric (twisting) modes below the first symmetric bending mode ...
    assert mf.frequencies_hz[1] < 0.95 * mh.frequencies_hz[1]
    # ... which the default "symmetric" selection skips: then the full pad gives the half basis
    ms = pseudo_modal_basis(pf, *elasticity_matrices(pf, *args), 3)
    assert np.allclose(ms.frequencies_hz[1:], mh.frequencies_hz[1:], rtol=1e-8)
    assert np.allclose(ms.modal_mass, 2 * mh.modal_mass, rtol=1e-6)
    assert mf.modal_mass[0] == pytest.approx(2 * mh.modal_mass[0], rel=1e-12)
    # film node of the full mesh at the same (y, z) as each half-mesh node
    key_f = {(round(y, 12), round(z, 12)): n for n, (y, z) in enumerate(ff.nodes)}
    idx = np.array([key_f[(round(y, 12), round(z, 12))] for y, z in fh.nodes])
    for k in range(1, 3):
        j = int(np.argmin(np.abs(mf.frequencies_hz - mh.frequencies_hz[k])))
        assert mf.frequencies_hz[j] == pytest.approx(mh.frequencies_hz[k], rel=1e-8)
        assert np.allclose(mf.phi_r[j][idx], mh.phi_r[k], atol=1e-6)
        assert mf.modal_mass[j] == pytest.approx(2 * mh.modal_mass[k], rel=1e-6)
    key_f2 = {(round(y, 12), round(z, 12)): n for n, (y, z) in enumerate(ff.nodes)}
    idx2 = np.array([key_f2[(round(y, 12), round(z, 12))] for y, z in fh.nodes])
    assert np.allclose(ms.phi_r[:, idx2], mh.phi_r, atol=1e-6)


def _film_integral(fm, p, phi):
    """∫ p φ_k dA on the film mesh, p and φ_k each interpolated from their nodal values."""
    pts, wts = gauss_square(3)
    _, detJ = element_gradients(fm.nodes, fm.conn, q8.shape_derivatives(pts))
    N = q8.shape(pts)
    pq = np.einsum("qa,ea->eq", N, p[fm.conn])
    fq = np.einsum("qa,eak->eqk", N, phi[fm.conn])
    return np.einsum("eq,eq,eqk->k", detJ * wts, pq, fq)


def test_modal_force_matches_film_integral(half_modes):
    fm, pm, K, M, md = half_modes
    y, z = fm.nodes.T
    p = 2e6 * np.sin(np.pi * y / fm.arc_length) * np.cos(np.pi * z / (2 * z.max()))
    generalized = md.shapes.T @ film_pressure_load(pm, p)
    film_side = _film_integral(fm, p, md.phi_r.T)
    assert np.allclose(generalized, film_side, rtol=5e-3)
    assert not np.allclose(generalized, film_side, rtol=1e-4)   # the O(C/R) difference is real
    # the same integral with the pad's own normal (about O_p) and area (radius R_s) is exact up to
    # the isoparametric approximation of the arcs and normals (Δψ = 6° here; measured 1e-4)
    psi = fm.nodes[:, 0] / R - pm.offset * pm.arc
    u = md.shapes.reshape(pm.n_nodes, 3, -1)[pm.film_to_pad]
    phi_n = np.cos(psi)[:, None] * u[:, 0] + np.sin(psi)[:, None] * u[:, 1]
    exact = (R + CP) / R * _film_integral(fm, p, phi_n)
    assert np.allclose(generalized, exact, rtol=3e-4)


def test_basis_netcdf_round_trip(tmp_path):
    fm = film(n_c=10, n_a=2)
    basis = build_pad_basis(**GEOM, film_mesh=fm, n_radial=1, n_modes=3)
    assert basis.mode_names == ("tilt", "bending1", "bending2")
    assert basis.matches(fm)
    assert basis.pivot_inertia == pytest.approx(sector_mass_inertia()[1], rel=1e-5)
    assert basis.pad_mass == pytest.approx(sector_mass_inertia()[0], rel=1e-5)
    path = tmp_path / "basis.nc"
    basis.to_netcdf(path)
    back = PadBasis.from_netcdf(path)
    assert back.equals(basis)
    ds = basis.to_dataset()
    assert all("units" in ds[v].attrs and "long_name" in ds[v].attrs for v in ds.data_vars)


def test_build_pad_basis_rejects_mismatched_geometry():
    fm = film(n_c=10, n_a=2)
    with pytest.raises(ValueError, match="offset"):
        build_pad_basis(**{**GEOM, "offset": 0.5}, film_mesh=fm, n_radial=1, n_modes=1)
    with pytest.raises(ValueError, match="width"):
        build_pad_basis(**{**GEOM, "width": 0.05}, film_mesh=fm, n_radial=1, n_modes=1)


def test_bearing_angle_placement_gives_exact_tilt_shape():
    fm = film(n_c=10, n_a=2)
    basis, pm = build_pad_basis(**GEOM, film_mesh=fm, n_radial=1, n_modes=2, angles="bearing",
                                return_mesh=True)
    phi = fm.nodes[:, 0] / R - GEOM["offset"] * GEOM["arc"]
    assert np.allclose(basis.phi_r[0], -basis.r_pivot * np.sin(phi), rtol=0,
                       atol=1e-13 * basis.r_pivot)
    # the pad's own angular extent about O_p differs from the film's by O(d/R)
    psi = pm.film_angles()
    assert not np.isclose(psi.max() - psi.min(), GEOM["arc"], rtol=1e-5)
    inertia = sector_mass_inertia(psi.min(), psi.max())[1]
    assert basis.pivot_inertia == pytest.approx(inertia, rel=1e-5)
    assert basis.angles == "bearing"


def test_rigid_basis_needs_no_eigensolve(tmp_path):
    fm = film(n_c=10, n_a=2)
    rigid = build_pad_basis(**GEOM, film_mesh=fm, n_radial=1, n_modes=1)
    flex = build_pad_basis(**GEOM, film_mesh=fm, n_radial=1, n_modes=2)
    assert rigid.mode_names == ("tilt",)
    assert np.array_equal(rigid.phi_r[0], flex.phi_r[0])
    assert rigid.modal_mass[0] == pytest.approx(flex.modal_mass[0], rel=1e-14)
    assert np.isnan(rigid.tilt_shape_error)
    rigid.to_netcdf(tmp_path / "rigid.nc")
    assert PadBasis.from_netcdf(tmp_path / "rigid.nc").equals(rigid)


def test_asymmetric_full_mesh_keeps_all_modes_with_a_warning():
    fm = film(n_c=10, n_a=15, half=False, holes=[(0.25 * R * GEOM["arc"], 0.0)])
    assert not np.allclose(fm.z_lines, -fm.z_lines[::-1])
    with pytest.warns(UserWarning, match="not symmetric"):
        b = build_pad_basis(**GEOM, film_mesh=fm, n_radial=1, n_modes=2)
    assert b.n_modes == 2
