"""Mesh-only quadrature data of the film energy equations (Q8 film mesh; docs/theory/energy.md §5).

Per element group (plain 3 × 3 Gauss elements and composite-rule hole elements): shape functions,
gradients, the affine-element Laplacian, inverse Jacobians, quadrature points, the hole function
ΣF and indicator χ; and, per boundary part (leading, trailing, side), a 5-point Gauss rule on its
edges. They depend on the mesh and the hole layout only and are cached on their content.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from tpjb.digest import content_digest
from tpjb.fem import q8
from tpjb.fem.assembly import Assembler, element_gradients
from tpjb.fem.quadrature import composite_square, gauss_line, gauss_square
from tpjb.film.injection import hole_elements, hole_function
from tpjb.mesh.film import FilmMesh
from tpjb.mesh.transfer import film_interpolation

_CACHE_SIZE = 16
_GEOMETRY: dict[tuple, dict] = {}
_SAMPLERS: dict[tuple, tuple] = {}
_FINGERPRINTS: dict[int, tuple[FilmMesh, str]] = {}


def q8_second_derivatives(points: np.ndarray) -> np.ndarray:
    """Reference second derivatives (nq, 8, 3) of the Q8 functions: [∂ξξ, ∂ηη, ∂ξη]."""
    xi = np.asarray(points, dtype=float)[:, 0:1]
    eta = np.asarray(points, dtype=float)[:, 1:2]
    xn, en = q8.NODES[:, 0], q8.NODES[:, 1]
    c_xx = 0.5 * (1 + eta * en) * xn**2
    c_yy = 0.5 * (1 + xi * xn) * en**2
    c_xy = 0.25 * xn * en * (2 * xi * xn + 2 * eta * en + 1)
    m0_xx, m0_yy, m0_xy = -(1 + eta * en), 0.0 * xi + 0.0 * en, -xi * en
    e0_xx, e0_yy, e0_xy = 0.0 * xi + 0.0 * xn, -(1 + xi * xn), -eta * xn
    sel0, sel1 = xn == 0, en == 0
    dxx = np.where(sel0, m0_xx, np.where(sel1, e0_xx, c_xx))
    dyy = np.where(sel0, m0_yy, np.where(sel1, e0_yy, c_yy))
    dxy = np.where(sel0, m0_xy, np.where(sel1, e0_xy, c_xy))
    return np.stack([dxx, dyy, dxy], axis=-1)


def mesh_fingerprint(mesh: FilmMesh) -> str:
    """Digest of everything of the film mesh that the quadrature data depend on; memoised per mesh
    object when its arrays are read-only (as :func:`tpjb.mesh.film.build_film_mesh` leaves them),
    which saves hashing the mesh at every outer iteration."""
    arrays = (mesh.nodes, mesh.conn, mesh.y_lines, mesh.z_lines)
    frozen = not any(np.asarray(a).flags.writeable for a in arrays)
    hit = _FINGERPRINTS.get(id(mesh)) if frozen else None
    if hit is not None and hit[0] is mesh:
        return hit[1]
    digest = content_digest(*arrays, bool(mesh.half))
    if frozen:
        if len(_FINGERPRINTS) >= 4 * _CACHE_SIZE:
            _FINGERPRINTS.pop(next(iter(_FINGERPRINTS)))
        _FINGERPRINTS[id(mesh)] = (mesh, digest)      # the entry keeps the mesh (and its id) alive
    return digest


def mesh_geometry(mesh: FilmMesh, injection: Any | None, hole_subcells: int) -> dict:
    """Mesh-only quadrature data of ``mesh`` with the holes of ``injection`` (anything with
    ``centres`` [m] and ``diameter`` [m], or None), ``hole_subcells``² cells in hole elements.

    Returns a dict: ``groups`` (list of per-group dicts: ``elems, conn, N, dN, dNr`` (the
    reference derivatives, (nq, 8, 2)), ``dNt`` (:func:`stacked_gradients` of ``dN``), ``dNx, dNz``
    (contiguous copies of the two components), ``wdet, lap, Jinv, xq, F, chi``), ``asm`` (the
    mesh's assembler), ``node_dN``, ``node_dNt``, ``node_count`` and ``edges``
    (:func:`edge_geometry`). Cached on the mesh's content and the hole layout (the last 16
    layouts); treat it as read-only.
    """
    holes = () if injection is None else tuple(map(tuple, np.atleast_2d(injection.centres)))
    d0 = 0.0 if injection is None else float(injection.diameter)
    key = (mesh_fingerprint(mesh), holes, d0, int(hole_subcells))
    hit = _GEOMETRY.get(key)
    if hit is not None:
        return hit
    if holes:
        in_hole = hole_elements(mesh, np.array(holes), d0)
    else:
        in_hole = np.zeros(mesh.n_elements, dtype=bool)
    rules = [(np.nonzero(~in_hole)[0], gauss_square(3)),
             (np.nonzero(in_hole)[0], composite_square(3, hole_subcells))]
    groups = []
    for elems, (pts, wts) in rules:
        if elems.size == 0:
            continue
        conn = mesh.conn[elems]
        N = q8.shape(pts)
        dNr = q8.shape_derivatives(pts)
        dN, detJ = element_gradients(mesh.nodes, conn, dNr)
        xe = mesh.nodes[conn]
        J = np.einsum("ead,qaD->eqdD", xe, dNr)
        Jinv = np.linalg.inv(J)                                 # [D, d] = ∂ξ_D/∂x_d
        H = q8_second_derivatives(pts)                          # (nq, 8, 3): ξξ, ηη, ξη
        # affine-element Laplacian: Σ_d (Σ_DE H_DE Jinv_Dd Jinv_Ed)
        a = (Jinv[..., 0, :] ** 2).sum(-1)                      # (e, q)
        b = (Jinv[..., 1, :] ** 2).sum(-1)
        c = (Jinv[..., 0, :] * Jinv[..., 1, :]).sum(-1)
        lap = (H[None, :, :, 0] * a[..., None] + H[None, :, :, 1] * b[..., None]
               + 2.0 * H[None, :, :, 2] * c[..., None])
        xq = np.einsum("qa,ead->eqd", N, xe)
        if holes:
            F = hole_function(xq[..., 0], xq[..., 1], np.array(holes), d0)
        else:
            F = np.zeros(detJ.shape)
        groups.append(dict(elems=elems, conn=conn, N=N, dN=dN, dNr=dNr, dNt=stacked_gradients(dN),
                           dNx=np.ascontiguousarray(dN[..., 0]), dNz=np.ascontiguousarray(dN[..., 1]),
                           wdet=detJ * wts, lap=lap, Jinv=Jinv, xq=xq, F=F, chi=(F > 0.0).astype(float),
                           affine=affine_products(Jinv, N, dNr, H)))
    dNn, _ = element_gradients(mesh.nodes, mesh.conn, q8.shape_derivatives(q8.NODES))
    geo = {"groups": groups, "asm": Assembler(mesh.conn, mesh.n_nodes),
           "node_dN": dNn, "node_dNt": stacked_gradients(dNn),
           "node_count": np.bincount(mesh.conn.ravel(), minlength=mesh.n_nodes),
           "edges": edge_geometry(mesh)}
    if len(_GEOMETRY) >= _CACHE_SIZE:
        _GEOMETRY.pop(next(iter(_GEOMETRY)))
    _GEOMETRY[key] = geo
    return geo


def affine_products(Jinv: np.ndarray, N: np.ndarray, dNr: np.ndarray, H: np.ndarray) -> dict | None:
    """For axis-aligned rectangular elements (∂ξ/∂ȳ = i_y, ∂η/∂z̄ = i_z constant per element,
    no cross terms): ``iy, iz`` (e,) and the reference products the element integrals are built
    from, ``products`` (15 nq, 64) — N_a ∂_ξN_b, N_a ∂_ηN_b, N_a N_b, ∂_ξN_a ∂_ξN_b, ∂_ηN_a ∂_ηN_b,
    then ∂_ξN_a and ∂_ηN_a times each of ∂_ξN_b, ∂_ηN_b, N_ξξ,b, N_ηη,b, N_b (SUPG) — and
    ``loads`` (3 nq, 8): N, ∂_ξN, ∂_ηN. None for any other element shape."""
    iy, iz = Jinv[..., 0, 0], Jinv[..., 1, 1]
    scale = np.abs(Jinv).max()
    if (np.abs(Jinv[..., 0, 1]).max() > 1e-12 * scale or np.abs(Jinv[..., 1, 0]).max() > 1e-12 * scale
            or np.abs(iy - iy[:, :1]).max() > 1e-12 * scale or np.abs(iz - iz[:, :1]).max() > 1e-12 * scale):
        return None
    dxi, deta = dNr[..., 0], dNr[..., 1]

    def outer(A, B):                                   # (nq, 8) × (nq, 8) → (nq, 64)
        return point_products(A, B).reshape(A.shape[0], -1)

    trial = [dxi, deta, H[..., 0], H[..., 1], N]
    products = [outer(N, dxi), outer(N, deta), outer(N, N), outer(dxi, dxi), outer(deta, deta)]
    products += [outer(test, t) for test in (dxi, deta) for t in trial]
    return dict(iy=np.ascontiguousarray(iy[:, 0]), iz=np.ascontiguousarray(iz[:, 0]),
                products=np.concatenate(products), loads=np.concatenate([N, dxi, deta]))


def point_products(A: np.ndarray, B: np.ndarray) -> np.ndarray:
    """Products A_a B_b (nq, n, n) of two sets of element functions A, B (nq, n) at each point."""
    return A[:, :, None] * B[:, None, :]


def stacked_gradients(dN: np.ndarray) -> np.ndarray:
    """Element gradients (e, nq, 8, 2) re-stacked as (e, 2 nq, 8), row 2q + d = ∂N/∂x_d at point q,
    so the gradients of element values ve (e, 8, k) at all points are one batched product,
    ``(dNt @ ve).reshape(e, nq, 2, k)`` (an ``einsum`` over the same indices is ~5 × slower)."""
    e, nq, n_en, d = dN.shape
    return np.ascontiguousarray(dN.transpose(0, 1, 3, 2)).reshape(e, nq * d, n_en)


def field_samplers(source: FilmMesh, points: np.ndarray) -> tuple:
    """The matrices (value, ∂/∂ȳ, ∂/∂z̄) that evaluate nodal fields of ``source`` at ``points``
    (m, 2) [m] (:func:`tpjb.mesh.transfer.film_interpolation`): another mesh's quadrature points,
    the same in every outer iteration and operating point. Cached on the content of both (the last
    64 point sets); treat them as read-only."""
    pts = np.ascontiguousarray(points, dtype=float)
    key = (mesh_fingerprint(source), content_digest(pts))
    hit = _SAMPLERS.get(key)
    if hit is None:
        hit = film_interpolation(source, pts, gradients=True)
        if len(_SAMPLERS) >= 4 * _CACHE_SIZE:
            _SAMPLERS.pop(next(iter(_SAMPLERS)))
        _SAMPLERS[key] = hit
    return hit


def edge_geometry(mesh: FilmMesh) -> dict[str, list[dict[str, np.ndarray]]]:
    """Boundary edges of the rectangular film mesh with a 5-point Gauss rule on each: per part a
    list of dicts ``elems, conn, N, dN, dl, ax, sign``, ``dNa`` (the gradient along axis ``ax``,
    (e, nq, 8)) and ``NN`` (nq, 64), the products N_a N_b of the edge mass matrix."""
    xe = mesh.nodes[mesh.conn]
    y0, y1 = mesh.y_lines[0], mesh.y_lines[-1]
    z0, z1 = mesh.z_lines[0], mesh.z_lines[-1]
    tol = 1e-9 * max(y1 - y0, z1 - z0)
    # (element mask, fixed reference coordinate index, its value = outward normal sign)
    parts = {
        "leading": [(np.abs(xe[:, 0, 0] - y0) < tol, 0, -1.0)],
        "trailing": [(np.abs(xe[:, 1, 0] - y1) < tol, 0, 1.0)],
        "side": [(np.abs(xe[:, 2, 1] - z1) < tol, 1, 1.0)],
    }
    if not mesh.half:
        parts["side"].append((np.abs(xe[:, 0, 1] - z0) < tol, 1, -1.0))
    xg, wg = gauss_line(5)
    out: dict[str, list[dict[str, np.ndarray]]] = {}
    for name, lst in parts.items():
        out[name] = []
        for mask, ax, val in lst:
            elems = np.nonzero(mask)[0]
            if elems.size == 0:
                continue
            pts = np.zeros((len(xg), 2))
            pts[:, ax] = val
            pts[:, 1 - ax] = xg
            dNr = q8.shape_derivatives(pts)
            conn = mesh.conn[elems]
            dN, _ = element_gradients(mesh.nodes, conn, dNr)
            J = np.einsum("ead,qaD->eqdD", mesh.nodes[conn], dNr)
            dl = np.linalg.norm(J[..., 1 - ax], axis=-1) * wg     # edge length weights
            N = q8.shape(pts)
            out[name].append(dict(elems=elems, conn=conn, N=N, dN=dN, dl=dl, ax=ax, sign=val,
                                  dNa=np.ascontiguousarray(dN[..., ax]),
                                  NN=point_products(N, N).reshape(len(xg), -1)))
    return out

