"""Interpolation between two structured meshes of the same pad (film Q8, pad Hex20).

The film and pad meshes of :mod:`tpjb.mesh.film` and :mod:`tpjb.mesh.pad` are tensor grids of node
lines: the film's in arc length ȳ and axial z̄ (element edges plus their midpoints), the pad's
also in the radial fraction t ∈ [0, 1] from the film face (uniform). An element is therefore an
axis-aligned box in (ȳ, z̄, t) whose reference coordinates are affine in them, and a field of one
mesh is evaluated at another mesh's nodes by locating each node's element with a binary search on
the element edges and taking the element's Q8 or Hex20 shape functions there.

Both interpolants reproduce every quadratic polynomial in (ȳ, z̄) (and t) exactly, so the
transfer error of a smooth field is O(Δ³) of the source mesh's element size. The maps are sparse
matrices (target nodes × source nodes) with rows summing to one.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from tpjb.fem import hex20, q8
from tpjb.mesh.film import FilmMesh
from tpjb.mesh.pad import PadMesh


def _locate(edges: np.ndarray, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Element of each coordinate among ``edges`` (ascending) and the reference coordinate in
    [−1, 1]; points outside by round-off are clamped to the end elements."""
    e = np.clip(np.searchsorted(edges, x, side="right") - 1, 0, edges.size - 2)
    a, b = edges[e], edges[e + 1]
    return e, np.clip(2.0 * (x - a) / (b - a) - 1.0, -1.0, 1.0)


def _matrix(nodes: np.ndarray, weights: np.ndarray, n_source: int) -> sp.csr_matrix:
    m, k = nodes.shape
    rows = np.repeat(np.arange(m), k)
    return sp.csr_matrix((weights.ravel(), (rows, nodes.ravel())), shape=(m, n_source))


def film_interpolation(source: FilmMesh, points: np.ndarray, gradients: bool = False):
    """(len(points), source.n_nodes) matrix evaluating a nodal field of ``source`` at ``points``
    (m, 2) = (ȳ, z̄) [m] by the Q8 shape functions of the element containing each point; with
    ``gradients`` also the matrices of ∂/∂ȳ and ∂/∂z̄ there (the elements are affine boxes)."""
    pts = np.asarray(points, dtype=float)
    ye, ze = source.y_lines[0::2], source.z_lines[0::2]
    ey, xi = _locate(ye, pts[:, 0])
    ez, eta = _locate(ze, pts[:, 1])
    off = (q8.NODES + 1).astype(int)                                    # (8, 2): 0, 1, 2
    nodes = source.grid_index[2 * ey[:, None] + off[:, 0], 2 * ez[:, None] + off[:, 1]]
    ref = np.column_stack([xi, eta])
    A = _matrix(nodes, q8.shape(ref), source.n_nodes)
    if not gradients:
        return A
    dN = q8.shape_derivatives(ref)                                      # (m, 8, 2)
    Ay = _matrix(nodes, dN[..., 0] * (2.0 / (ye[ey + 1] - ye[ey]))[:, None], source.n_nodes)
    Az = _matrix(nodes, dN[..., 1] * (2.0 / (ze[ez + 1] - ze[ez]))[:, None], source.n_nodes)
    return A, Ay, Az


def film_transfer(source: FilmMesh, target: FilmMesh) -> sp.csr_matrix:
    """(target.n_nodes, source.n_nodes) interpolation of film fields from ``source`` to ``target``."""
    return film_interpolation(source, target.nodes)


def _pad_grid_coordinates(pad: PadMesh, film: FilmMesh) -> np.ndarray:
    """(n_nodes, 3) grid coordinates (ȳ, z̄, t) of the pad's nodes: film lines and radial fraction."""
    ii, jj, kk = np.nonzero(pad.grid_index >= 0)
    out = np.empty((pad.n_nodes, 3))
    idx = pad.grid_index[ii, jj, kk]
    out[idx, 0] = film.y_lines[ii]
    out[idx, 1] = film.z_lines[jj]
    out[idx, 2] = kk / (pad.grid_index.shape[2] - 1)
    return out


def pad_transfer(source: PadMesh, source_film: FilmMesh, target: PadMesh,
                 target_film: FilmMesh) -> sp.csr_matrix:
    """(target.n_nodes, source.n_nodes) Hex20 interpolation of nodal pad fields between two pad
    meshes of the same pad (``*_film``: the film meshes they were built on)."""
    if source.grid_index.shape[:2] != (source_film.y_lines.size, source_film.z_lines.size):
        raise ValueError("source pad mesh was not built on source_film")
    if target.grid_index.shape[:2] != (target_film.y_lines.size, target_film.z_lines.size):
        raise ValueError("target pad mesh was not built on target_film")
    x = _pad_grid_coordinates(target, target_film)
    n_r = source.grid_index.shape[2]
    ey, xi = _locate(source_film.y_lines[0::2], x[:, 0])
    ez, eta = _locate(source_film.z_lines[0::2], x[:, 1])
    er, zeta = _locate(np.linspace(0.0, 1.0, (n_r - 1) // 2 + 1), x[:, 2])
    off = (hex20.NODES + 1).astype(int)                                 # (20, 3)
    nodes = source.grid_index[2 * ey[:, None] + off[:, 0], 2 * ez[:, None] + off[:, 1],
                              2 * er[:, None] + off[:, 2]]
    return _matrix(nodes, hex20.shape(np.column_stack([xi, eta, zeta])), source.n_nodes)
