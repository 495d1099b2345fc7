"""Structured Hex20 mesh of a tilting pad whose film face *is* the Q8 film mesh (docs/pads.md).

Geometry (own choice, documented in ``docs/pads.md``), in the **pad frame**: origin at the bearing
centre O, x' along the pivot direction e_p (from O to the pivot), y' = e_z × x' (90° ahead in the
rotation sense), z axial from the pad's mid-plane. One mesh serves every pad of a bearing, since the
pads are identical; pad k's frame is the global frame rotated by θ_p,k.

- The pad's inner (film) surface is the circle of radius R_s = R + C_p about O_p = (−d, 0),
  d = C_p − C_b (the pad's centre of curvature sits d from O *away from* the pivot), so the gap at
  the pivot is C_b (docs/conventions.md).
- The pad-local polar angle ψ about O_p is identified with the film angle φ = θ − θ_p: the film node
  at arc length y (on the journal radius R, from the leading edge) sits at ψ = y/R − γ α0
  (``angles="pad"``, default). Option ``angles="bearing"`` instead puts it on the bearing radius at φ,
  which removes the O(d/R) difference between the tilt's radial shape and −R_piv sin φ.
- Radial node lines r ∈ [R_s, R_s + Δs] about O_p, uniform, including the Hex20 mid-edge lines.
- The pivot line is on the back face at ψ = 0, i.e. at x' = R_s + Δs − d = R + C_b + Δs = R_piv,
  y' = 0, for all z. The film mesh must have a node line there (``build_film_mesh(pivot_line=True)``).
- Nodes lie exactly on the cylinders; between nodes the isoparametric quadratic edges approximate the
  arcs (relative error O(Δψ⁴), 10⁻⁹ for the paper mesh).

Node numbering: grid point (i, j, k) — i along the film y lines, j along the z lines, k radial from
the film face (k = 0) to the back (k = n_r − 1) — is a node unless two or more of i, j, k are odd.
Nodes are numbered k outer, j middle, i inner, so the film face's nodes come first in exactly the
film mesh's order: ``film_to_pad`` is ``arange(n_film_nodes)`` (kept as an explicit map anyway).
Element reference axes: ξ ↔ i (circumferential), η ↔ j (axial), ζ ↔ k (radial outwards).

Faces (``PadMesh.faces``) are Q8 connectivities whose right-hand-rule normal points *out of* the pad;
node sets (``PadMesh.node_sets``): ``film``, ``back``, ``leading``, ``trailing``, ``side``,
``symmetry`` (empty for a full pad), ``pivot`` (the pivot line) and ``pivot_strip`` (the back-face
nodes of the optional pivot contact strip; the pivot line for a line pivot).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tpjb.fem.hex20 import NODES as HEX_NODES
from tpjb.fem.q8 import NODES as Q8_NODES
from tpjb.mesh.film import FilmMesh


@dataclass(frozen=True)
class PadMesh:
    """Hex20 mesh of one pad in the pad frame (metres).

    Attributes
    ----------
    coords : (n_nodes, 3) node coordinates (x', y', z) [m], origin at the bearing centre.
    conn : (n_el, 20) connectivity in the :mod:`tpjb.fem.hex20` reference order.
    grid_index : (n_y, n_z, n_r) node number at grid point (i, j, k), −1 where there is no node.
    film_to_pad : (n_film_nodes,) pad node of every film node (film-node order).
    faces : name → (n_faces, 8) Q8 face connectivity with outward normal; names as ``node_sets``
        except ``pivot``.
    node_sets : name → sorted node indices.
    radius, pad_radius, shift, thickness : R, R_s = R + C_p, d = C_p − C_b, Δs [m].
    arc, offset : pad arc α0 [rad] and pivot offset γ [-].
    r_pivot : R_piv = R + C_b + Δs, distance of the pivot line from the bearing centre [m].
    half : True for the half model (symmetry plane z = 0).
    pivot_width : width of the rigid pivot strip on the back [m] (0: line pivot); its nodes are
        ``node_sets["pivot_strip"]``.
    """

    coords: np.ndarray
    conn: np.ndarray
    grid_index: np.ndarray
    film_to_pad: np.ndarray
    faces: dict
    node_sets: dict
    radius: float
    pad_radius: float
    shift: float
    thickness: float
    arc: float
    offset: float
    r_pivot: float
    half: bool
    pivot_width: float = 0.0

    @property
    def n_nodes(self) -> int:
        return int(self.coords.shape[0])

    @property
    def n_elements(self) -> int:
        return int(self.conn.shape[0])

    @property
    def volume_factor(self) -> float:
        """Factor from the modelled part to the full pad: 2 for the half model, else 1."""
        return 2.0 if self.half else 1.0

    @property
    def pivot_point(self) -> np.ndarray:
        """(x', y') of the pivot line [m]."""
        return np.array([self.r_pivot, 0.0])

    def film_radial_directions(self) -> np.ndarray:
        """Unit radial direction from the bearing centre at every film node, (n_film, 3).

        This is the direction across the film along which h is measured; the ``radial`` components
        of displacement fields (``phi_r``) are projections on it, positive away from the journal.
        """
        x = self.coords[self.film_to_pad]
        e = np.zeros_like(x)
        e[:, :2] = x[:, :2] / np.linalg.norm(x[:, :2], axis=1, keepdims=True)
        return e

    def film_angles(self) -> np.ndarray:
        """Pad-local angle ψ about O_p of every film-face node [rad] (= φ = y/R − γ α0 for
        ``angles="pad"``)."""
        k0 = self.film_to_pad
        return np.arctan2(self.coords[k0, 1], self.coords[k0, 0] + self.shift)

    def tilt_field(self) -> np.ndarray:
        """Rigid rotation of 1 rad (CCW, +z) about the pivot line, (n_nodes, 3) [m/rad].

        u = e_z × (X − P) = (−y', x' − R_piv, 0): exactly representable by Hex20 and zero on the
        pivot line. Its film-face radial component is −R_piv sin φ_X, φ_X the node's angle about O.
        """
        u = np.zeros_like(self.coords)
        u[:, 0] = -self.coords[:, 1]
        u[:, 1] = self.coords[:, 0] - self.r_pivot
        return u


def hex20_grid(n_i: int, n_j: int, n_k: int) -> tuple[np.ndarray, np.ndarray]:
    """Node numbering and connectivity of a structured Hex20 grid of node lines.

    Parameters
    ----------
    n_i, n_j, n_k : numbers of node lines (odd: element edges plus mid-edge lines) along ξ, η, ζ.

    Returns
    -------
    grid_index : (n_i, n_j, n_k) node number or −1 (k outer, j, i inner numbering).
    conn : (n_el, 20) connectivity (elements i fastest, then j, then k).
    """
    if min(n_i, n_j, n_k) < 3 or not (n_i % 2 and n_j % 2 and n_k % 2):
        raise ValueError(f"node-line counts must be odd and >= 3, got {(n_i, n_j, n_k)}")
    ii, jj, kk = np.meshgrid(np.arange(n_i), np.arange(n_j), np.arange(n_k), indexing="ij")
    is_node = (ii % 2 + jj % 2 + kk % 2) <= 1
    order = np.argwhere(is_node.transpose(2, 1, 0))          # (k, j, i), i fastest
    grid = -np.ones((n_i, n_j, n_k), dtype=np.int64)
    grid[order[:, 2], order[:, 1], order[:, 0]] = np.arange(len(order))
    ek, ej, ei = np.meshgrid(np.arange(0, n_k - 1, 2), np.arange(0, n_j - 1, 2),
                             np.arange(0, n_i - 1, 2), indexing="ij")
    ei, ej, ek = ei.ravel(), ej.ravel(), ek.ravel()
    off = (HEX_NODES + 1).astype(int)                          # (20, 3) offsets 0, 1, 2
    conn = grid[ei[:, None] + off[:, 0], ej[:, None] + off[:, 1], ek[:, None] + off[:, 2]]
    return grid, conn


def grid_face(grid: np.ndarray, axis: int, index: int, u_axis: int, v_axis: int) -> np.ndarray:
    """Q8 faces of the grid plane ``axis = index`` with Q8 ξ along ``u_axis``, η along ``v_axis``."""
    nu, nv = grid.shape[u_axis], grid.shape[v_axis]
    eu, ev = np.meshgrid(np.arange(0, nu - 1, 2), np.arange(0, nv - 1, 2), indexing="xy")
    eu, ev = eu.ravel(), ev.ravel()
    off = (Q8_NODES + 1).astype(int)                            # (8, 2)
    idx = [None, None, None]
    idx[axis] = np.full((eu.size, 8), index)
    idx[u_axis] = eu[:, None] + off[:, 0]
    idx[v_axis] = ev[:, None] + off[:, 1]
    return grid[idx[0], idx[1], idx[2]]


def box_mesh(x_lines: np.ndarray, y_lines: np.ndarray,
             z_lines: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Structured Hex20 mesh of a box from node lines (incl. mid-edge lines; odd counts).

    Returns (coords (n, 3) [m], conn (n_el, 20), grid_index (n_x, n_y, n_z)). For tests and
    verification (straight bars, blocks).
    """
    grid, conn = hex20_grid(len(x_lines), len(y_lines), len(z_lines))
    ii, jj, kk = np.nonzero(grid >= 0)
    coords = np.zeros((int(grid.max()) + 1, 3))
    coords[grid[ii, jj, kk]] = np.column_stack([np.asarray(x_lines)[ii], np.asarray(y_lines)[jj],
                                                np.asarray(z_lines)[kk]])
    return coords, conn, grid


def build_pad_mesh(film_mesh: FilmMesh, *, pad_clearance: float, assembled_clearance: float,
                   thickness: float, n_radial: int = 4, angles: str = "pad",
                   pivot_width: float = 0.0) -> PadMesh:
    """Hex20 mesh of one pad built on the node lines of ``film_mesh``.

    Parameters
    ----------
    film_mesh : the Q8 film mesh (must have a node line on the pivot, ``pivot_line >= 0``). Its
        radius is R, its arc R α0, its pivot line gives the offset γ.
    pad_clearance : machined clearance C_p = R_s − R [m].
    assembled_clearance : assembled clearance C_b [m] (preload offset d = C_p − C_b).
    thickness : pad thickness Δs [m].
    n_radial : number of elements through the thickness.
    angles : placement of the film-face nodes. ``"pad"`` (default): pad-local angle about O_p
        ψ = φ = y/R − γ α0. ``"bearing"``: the film-face node of film angle φ lies on the bearing
        radius at φ (ψ = atan2(ρ sin φ, ρ cos φ + d), ρ = −d cos φ + √(R_s² − d² sin² φ)), so the
        tilt's radial component is exactly −R_piv sin φ with the film's φ; the radial node lines
        still run along the pad's own radii about O_p.
    pivot_width : 0 (default) for the line pivot; > 0 [m]: the back-face nodes within ±w/2 of the
        pivot line (arc length on the back) keep frictionless contact with a rigid pivot rotating
        with the pad (:mod:`tpjb.pad.elasticity`). The strip snaps to the node lines inside it.
    """
    if film_mesh.pivot_line < 0:
        raise ValueError("film_mesh.pivot_line: the pad mesh needs a film node line on the pivot "
                         "(build_film_mesh(..., pivot_line=True))")
    if n_radial < 1:
        raise ValueError(f"n_radial must be >= 1, got {n_radial}")
    if not thickness > 0:
        raise ValueError(f"thickness must be > 0, got {thickness}")
    R = film_mesh.radius
    Rs = R + float(pad_clearance)
    d = float(pad_clearance) - float(assembled_clearance)
    arc = film_mesh.arc_length / R
    y_piv = float(film_mesh.y_lines[film_mesh.pivot_line])
    offset = y_piv / film_mesh.arc_length
    ny, nz, nr = len(film_mesh.y_lines), len(film_mesh.z_lines), 2 * n_radial + 1
    grid, conn = hex20_grid(ny, nz, nr)
    psi = (np.asarray(film_mesh.y_lines) - y_piv) / R            # ψ = y/R − γ α0, exactly 0 at pivot
    if angles == "bearing":
        rho = -d * np.cos(psi) + np.sqrt(Rs**2 - (d * np.sin(psi)) ** 2)
        psi = np.arctan2(rho * np.sin(psi), rho * np.cos(psi) + d)
    elif angles != "pad":
        raise ValueError(f"angles: must be 'pad' or 'bearing', got {angles!r}")
    r = np.linspace(Rs, Rs + float(thickness), nr)
    ii, jj, kk = np.nonzero(grid >= 0)
    n = grid[ii, jj, kk]
    coords = np.zeros((int(grid.max()) + 1, 3))
    coords[n, 0] = -d + r[kk] * np.cos(psi[ii])
    coords[n, 1] = r[kk] * np.sin(psi[ii])
    coords[n, 2] = np.asarray(film_mesh.z_lines)[jj]
    # exact pivot coordinates (avoid cos(0) round-off questions): x' = R_s + Δs − d, y' = 0
    r_piv = Rs + float(thickness) - d
    gi = np.asarray(film_mesh.grid_index)
    film_to_pad = np.empty(film_mesh.n_nodes, dtype=np.int64)
    film_to_pad[gi[gi >= 0]] = grid[:, :, 0][gi >= 0]
    faces = {
        "film": grid_face(grid, 2, 0, 1, 0),            # ξ→z, η→y: e_z × e_ψ = −e_r (outward)
        "back": grid_face(grid, 2, nr - 1, 0, 1),       # e_ψ × e_z = +e_r
        "leading": grid_face(grid, 0, 0, 2, 1),         # e_r × e_z = −e_ψ
        "trailing": grid_face(grid, 0, ny - 1, 1, 2),   # e_z × e_r = +e_ψ
        "side": grid_face(grid, 1, nz - 1, 2, 0),       # e_r × e_ψ = +e_z
    }
    low = grid_face(grid, 1, 0, 0, 2)                   # e_ψ × e_r = −e_z
    if film_mesh.half:
        faces["symmetry"] = low
    else:
        faces["side"] = np.concatenate([low, faces["side"]])

    def nodes_of(mask_grid: np.ndarray) -> np.ndarray:
        v = mask_grid[mask_grid >= 0]
        return np.unique(v)

    node_sets = {
        "film": nodes_of(grid[:, :, 0]),
        "back": nodes_of(grid[:, :, -1]),
        "leading": nodes_of(grid[0]),
        "trailing": nodes_of(grid[-1]),
        "side": nodes_of(grid[:, -1, :]) if film_mesh.half
        else np.union1d(nodes_of(grid[:, -1, :]), nodes_of(grid[:, 0, :])),
        "symmetry": nodes_of(grid[:, 0, :]) if film_mesh.half else np.zeros(0, dtype=np.int64),
        "pivot": nodes_of(grid[film_mesh.pivot_line, :, -1]),
    }
    coords[node_sets["pivot"], 0] = r_piv
    coords[node_sets["pivot"], 1] = 0.0
    if not pivot_width >= 0:
        raise ValueError(f"pivot_width must be >= 0, got {pivot_width}")
    back = node_sets["back"]
    arc_back = np.abs(np.arctan2(coords[back, 1], coords[back, 0] + d)) * (Rs + float(thickness))
    strip = back[arc_back <= 0.5 * float(pivot_width) * (1 + 1e-9) + 1e-15]
    node_sets["pivot_strip"] = np.union1d(strip, node_sets["pivot"])
    for a in (coords, conn, grid, film_to_pad, *faces.values(), *node_sets.values()):
        a.setflags(write=False)
    return PadMesh(coords=coords, conn=conn, grid_index=grid, film_to_pad=film_to_pad, faces=faces,
                   node_sets=node_sets, radius=float(R), pad_radius=float(Rs), shift=float(d),
                   thickness=float(thickness), arc=float(arc), offset=float(offset),
                   r_pivot=float(r_piv), half=bool(film_mesh.half), pivot_width=float(pivot_width))


def nested_dissection(grid_index: np.ndarray) -> np.ndarray:
    """Geometric nested-dissection node ordering of a structured Hex20 grid.

    The grid is viewed as columns of nodes along its thinnest axis (the pad's thickness); the other
    two axes are bisected recursively at element boundaries, the separating node plane being
    numbered after both halves. For the paper mesh it cuts the fill of a sparse LU of K − σM from
    ~8·10⁷ (SuperLU's MMD/COLAMD) to ~5·10⁷ entries and the factorisation time 5-fold.

    Returns a permutation of the node numbers (n_nodes,): node ``perm[m]`` is eliminated m-th.
    """
    return np.concatenate(nested_dissection_blocks(grid_index))


def nested_dissection_blocks(grid_index: np.ndarray) -> list[np.ndarray]:
    """The blocks of :func:`nested_dissection` in elimination order: the nodes of each smallest
    subdomain and of each separating plane (their concatenation is the ordering). A system with
    several kinds of unknown per node keeps each block's unknowns of one kind together, so that
    they form dense supernodes (:mod:`tpjb.pad.influence`)."""
    g = np.asarray(grid_index)
    col_axis = int(np.argmin(g.shape))
    g = np.moveaxis(g, col_axis, 2)                       # (n_a, n_b, n_col)
    na, nb = g.shape[0], g.shape[1]
    assigned = np.zeros((na, nb), dtype=bool)
    order: list[np.ndarray] = []

    def take(a0: int, a1: int, b0: int, b1: int) -> np.ndarray:
        block = ~assigned[a0:a1 + 1, b0:b1 + 1]
        ia, ib = np.nonzero(block)
        assigned[a0:a1 + 1, b0:b1 + 1] = True
        cols = g[a0 + ia, b0 + ib, :]                     # (m, n_col)
        return cols[cols >= 0]

    def rec(a: int, b: int, c: int, d: int) -> None:     # element ranges [a, b) × [c, d)
        if max(b - a, d - c) <= 1:
            order.append(take(2 * a, 2 * b, 2 * c, 2 * d))
            return
        if b - a >= d - c:
            m = (a + b) // 2
            sep = take(2 * m, 2 * m, 2 * c, 2 * d)
            rec(a, m, c, d)
            rec(m, b, c, d)
        else:
            m = (c + d) // 2
            sep = take(2 * a, 2 * b, 2 * m, 2 * m)
            rec(a, b, c, m)
            rec(a, b, m, d)
        order.append(sep)

    rec(0, (na - 1) // 2, 0, (nb - 1) // 2)
    return order
