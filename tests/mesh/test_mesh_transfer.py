"""Interpolation between film and pad meshes of one pad (:mod:`tpjb.mesh.transfer`).

References: Q8 and Hex20 elements reproduce every quadratic polynomial exactly, so a quadratic in
the grid coordinates (ȳ, z̄[, t]) transferred between two meshes of different grading must come out
exact to round-off (1e-12 of its range); a smooth non-polynomial field converges at the
interpolation order O(Δ³) when the source mesh is refined (observed rate above 2.5).
"""

import numpy as np
import pytest

from tpjb.mesh.film import build_film_mesh
from tpjb.mesh.pad import build_pad_mesh
from tpjb.mesh.transfer import _pad_grid_coordinates, film_interpolation, film_transfer, pad_transfer

R, ARC, L = 0.0508, np.deg2rad(60.0), 0.04445
HOLE = [(0.25 * R * ARC, 0.0)]


def _film(nc, na, half=True):
    return build_film_mesh(radius=R, arc=ARC, width=L, offset=0.6, n_circumferential=nc, n_axial=na,
                           half=half, holes=HOLE, hole_diameter=5e-3)


def _pad(fm, n_radial):
    return build_pad_mesh(fm, pad_clearance=121e-6, assembled_clearance=102e-6, thickness=10.312e-3,
                          n_radial=n_radial)


def _quadratic(y, z, t=0.0):
    y, z = y / (R * ARC), z / L
    return 1.0 + 2.0 * y - z + 3.0 * y**2 - 1.5 * y * z + 0.7 * z**2 + t - 2.0 * t**2 + 0.4 * y * t


@pytest.mark.parametrize("half", [True, False])
def test_film_transfer_reproduces_quadratics_both_ways(half):
    coarse, fine = _film(12, 4, half), _film(30, 9, half)
    for src, dst in ((coarse, fine), (fine, coarse)):
        A = film_transfer(src, dst)
        f = _quadratic(*src.nodes.T)
        exact = _quadratic(*dst.nodes.T)
        assert np.max(np.abs(A @ f - exact)) < 1e-12 * np.ptp(exact)
        assert np.allclose(np.asarray(A.sum(axis=1)).ravel(), 1.0, atol=1e-13)


def test_pad_transfer_reproduces_quadratics():
    cf, ff = _film(12, 4), _film(30, 9)
    cp, fp = _pad(cf, 1), _pad(ff, 3)
    for (sm, sf), (dm, df) in (((cp, cf), (fp, ff)), ((fp, ff), (cp, cf))):
        A = pad_transfer(sm, sf, dm, df)
        xs, xd = _pad_grid_coordinates(sm, sf), _pad_grid_coordinates(dm, df)
        exact = _quadratic(*xd.T)
        assert np.max(np.abs(A @ _quadratic(*xs.T) - exact)) < 1e-12 * np.ptp(exact)


def test_film_transfer_converges_at_third_order():
    target = _film(60, 20)
    y, z = target.nodes.T

    def field(y, z):
        return np.sin(4.0 * y / (R * ARC)) * np.cos(3.0 * z / L)

    errs = []
    for nc, na in ((10, 4), (20, 8), (40, 16)):
        src = _film(nc, na)
        errs.append(np.max(np.abs(film_transfer(src, target) @ field(*src.nodes.T) - field(y, z))))
    rates = np.log2(np.array(errs[:-1]) / np.array(errs[1:]))
    assert np.all(rates > 2.5), rates


def test_pad_film_face_transfer_matches_the_film_transfer():
    cf, ff = _film(12, 4), _film(30, 9)
    cp, fp = _pad(cf, 1), _pad(ff, 2)
    A = pad_transfer(cp, cf, fp, ff)
    B = film_transfer(cf, ff)
    f = np.random.default_rng(1).normal(size=cp.n_nodes)
    face = A @ f
    assert np.allclose(face[fp.film_to_pad], B @ f[cp.film_to_pad], rtol=0, atol=1e-12)


def test_film_gradients_are_exact_for_quadratics():
    src, dst = _film(12, 4), _film(30, 9)
    A, Ay, Az = film_interpolation(src, dst.nodes, gradients=True)
    y, z = dst.nodes.T
    f = _quadratic(*src.nodes.T)
    Ly, Lz = R * ARC, L
    dfy = (2.0 + 6.0 * y / Ly - 1.5 * z / Lz) / Ly
    dfz = (-1.0 - 1.5 * y / Ly + 1.4 * z / Lz) / Lz
    assert np.max(np.abs(Ay @ f - dfy)) < 1e-10 * np.max(np.abs(dfy))
    assert np.max(np.abs(Az @ f - dfz)) < 1e-10 * np.max(np.abs(dfz))
