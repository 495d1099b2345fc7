"""The pad's thermal influence map from one bordered sparse factorisation (docs/pads.md).

The map (:class:`tpjb.pad.thermal.ThermalInfluence`) gives the film-face radial distortion u_r of the
pad for its boundary temperatures: pad conduction (:mod:`tpjb.pad.conduction`, Dirichlet film face)
followed by the thermo-elastic distortion with the tilt removed (:class:`tpjb.pad.thermal.PadThermalModel`).
Column by column it costs one conduction and one elastic back-substitution per film node; on the
paper mesh (2533 film nodes, an elastic factor of 5.4·10⁷ entries) that is about a minute.

Here both problems and the map's inputs and outputs are put in one sparse system

    [ K_ff   0    B_T  0 ] [T_f]   [0]      K_ff T_f = −B_T y           (conduction, free nodes)
    [ −G_f   K_r  B_u  0 ] [ r ]   [0]      K_r r = G_f T_f − B_u y     (elasticity, reduced)
    [ 0      0    I    0 ] [ y ] = [g]      y = g                       (the inputs)
    [ 0      R    0    I ] [ w ]   [0]      w = −R r                    (the outputs)

with G = Tᵀ C the reduced thermal load per nodal temperature rise, B = [B_T; B_u] the coupling of
each input (a film node's temperature, a face's temperature, the ambient temperature, a uniform
rise) and R the outputs (film-face radial displacement of u = T r, and the tilt weight of the
projection). Its LU factorisation without pivoting — the pivots are those of K_ff and K_r, both
symmetric positive definite, and ones — eliminates T_f and r first and leaves in L's (w, y) block
the Schur complement −R M⁻¹ B: the outputs per unit input, i.e. the map itself, exact to round-off.
The trailing identity blocks keep that block out of the factorisation's own work: nothing of size
n_film³ is factorised, and no back-substitution is made.

Cost: the unknowns are ordered by the blocks of the pad grid's nested dissection
(:func:`tpjb.mesh.pad.nested_dissection_blocks`), in each block its temperatures and then its
displacements; the inputs and outputs come last. On the paper mesh the factorisation (9.5·10⁷
entries, ~1.1 GB) costs ~11 s CPU at load 5 — about three elastic factorisations, against ~70 s
column by column. What it adds to the elastic one is the coupling and the dense (n_film × n_film)
border, whose update costs O(n_film² · s) for separators of s unknowns: time grows like
n_film^2.5 and memory like n_film² (the map itself: 8 n_film² bytes, 51 MB on the paper mesh) plus
the factor's fill; reading the map out of the factor doubles the memory for a moment (2.4 GB peak).
"""

from __future__ import annotations

import logging
import time
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as sla

from tpjb.mesh.pad import nested_dissection_blocks

if TYPE_CHECKING:
    from tpjb.pad.conduction import PadConduction
    from tpjb.pad.thermal import PadThermalModel

log = logging.getLogger(__name__)

#: the inputs besides the film nodes, in the order of their columns
FACE_INPUTS = ("leading", "back", "ambient", "uniform")


def _inputs(conduction: PadConduction, G: sp.csr_matrix) -> tuple[sp.csr_matrix, sp.csr_matrix]:
    """B_T (n_free, n_film + 4) and B_u (n_r, n_film + 4): film nodes, then :data:`FACE_INPUTS`."""
    c, m = conduction, conduction.mesh
    n_nodes, n_film = m.n_nodes, len(m.film_to_pad)
    film = c.owner[m.film_to_pad] == (c.dirichlet.index("film") if "film" in c.dirichlet else -2)
    E_film = sp.csr_matrix((np.ones(int(film.sum())), (m.film_to_pad[film], np.flatnonzero(film))),
                           shape=(n_nodes, n_film))
    faces = np.zeros((n_nodes, len(FACE_INPUTS)))           # nodal temperatures of a unit input
    for k, name in enumerate(FACE_INPUTS[:2]):
        if name in c.dirichlet:
            faces[c.owner == c.dirichlet.index(name), k] = 1.0
    faces[:, 3] = 1.0                                       # uniform rise: a load, not a conduction
    K_free = c.K.tocsr()[c.free]
    heat = np.zeros(n_nodes)                                # ∫ h N dA of a unit ambient temperature
    for load in c.robin_load.values():
        heat += load
    face_T = np.column_stack([K_free @ faces[:, 0], K_free @ faces[:, 1], -heat[c.free],
                              np.zeros(len(c.free))])
    B_T = sp.hstack([K_free @ E_film, sp.csr_matrix(face_T)], format="csr")
    B_u = sp.hstack([-(G @ E_film), sp.csr_matrix(-(G @ faces))], format="csr")
    return B_T, B_u


def _order(mesh, free: np.ndarray, u_nodes: np.ndarray, u_comp: np.ndarray, n_border: int) -> np.ndarray:
    """Elimination order: per nested-dissection block its temperatures then its displacements;
    the border (inputs, then outputs) last."""
    blocks = nested_dissection_blocks(mesh.grid_index)
    block = np.empty(mesh.n_nodes, dtype=np.int64)
    rank = np.empty(mesh.n_nodes, dtype=np.int64)
    for k, nodes in enumerate(blocks):
        block[nodes] = k
    rank[np.concatenate(blocks)] = np.arange(mesh.n_nodes)
    last = len(blocks)
    key_block = np.concatenate([block[free], block[u_nodes], np.full(n_border, last)])
    key_kind = np.concatenate([np.zeros(len(free)), np.ones(len(u_nodes)), np.full(n_border, 2)])
    key_rank = np.concatenate([rank[free], 3 * rank[u_nodes] + u_comp, np.arange(n_border)])
    return np.lexsort((key_rank, key_kind, key_block))


@dataclass(frozen=True)
class BorderedSystem:
    """The bordered system of the module docstring, permuted to its elimination order.

    Attributes
    ----------
    matrix : (k, k) CSC, the border (``n_inputs`` then ``n_outputs`` unknowns) last.
    n_inputs : n_film + 4 (film nodes, then :data:`FACE_INPUTS`). n_outputs : n_film + 1 (film-face
    radial displacement, then the tilt weight). tilt_radial : (n_film,) film-face radial component
    of the rigid tilt [m/rad].
    """

    matrix: sp.csc_matrix
    n_inputs: int
    n_outputs: int
    tilt_radial: np.ndarray


def bordered_system(conduction: PadConduction, distortion: PadThermalModel) -> BorderedSystem:
    """Assemble the bordered system of the pad's conduction and (unfactorised) distortion models."""
    c, d, m = conduction, distortion, conduction.mesh
    T = d.reduction.tocsc()
    if np.any(np.diff(T.indptr) != 1) or np.any(T.data != 1.0):
        raise ValueError("influence map: the reduced displacement unknowns must be a selection "
                         "(the pivot strip's rotation is the temporary tilt constraint)")
    u_dof = T.indices                                       # full unknown of each reduced one
    G = sp.csr_matrix(T.T @ d.thermal_load)                 # (n_r, n_nodes) reduced thermal load
    B_T, B_u = _inputs(c, G)
    t, weight = d.tilt_projection()
    radial = film_radial_matrix(m)
    R = sp.vstack([radial @ T, sp.csr_matrix(weight @ T)])  # (n_film + 1, n_r)
    n_in, n_out = B_T.shape[1], R.shape[0]
    K_ff = sp.csr_matrix(c.K)[c.free][:, c.free]
    Z = sp.bmat([[K_ff, None, B_T, None],
                 [-G[:, c.free], d.reduced_stiffness, B_u, None],
                 [None, None, sp.identity(n_in), None],
                 [None, R, None, sp.identity(n_out)]], format="csr")
    perm = _order(m, c.free, u_dof // 3, u_dof % 3, n_in + n_out)
    return BorderedSystem(matrix=Z[perm][:, perm].tocsc(), n_inputs=n_in, n_outputs=n_out,
                          tilt_radial=radial @ t)


def influence_arrays(system: BorderedSystem) -> dict[str, np.ndarray]:
    """The influence map's arrays [m/K] from the bordered system's LU: ``film`` (n_film, n_film),
    S[i, j] = u_r at film node i per unit temperature of film node j, and ``leading``, ``back``,
    ``ambient``, ``uniform`` (n_film,) (zeros where the face is not of that kind), all with the
    tilt removed (module docstring). Neither model is factorised on its own."""
    n_in, n_out = system.n_inputs, system.n_outputs
    n_film = n_out - 1
    c0 = time.process_time()
    lu = sla.splu(system.matrix, permc_spec="NATURAL", diag_pivot_thresh=0.0,
                  options=dict(SymmetricMode=True))
    log.info("bordered LU: %d unknowns (%d inputs, %d outputs), %d factor entries, %.1f s CPU",
             lu.shape[0], n_in, n_out, lu.nnz, time.process_time() - c0)
    if not np.array_equal(lu.perm_r, np.arange(lu.shape[0])):
        raise RuntimeError("influence map: the bordered factorisation pivoted off the diagonal")
    k0 = lu.shape[0] - n_in - n_out
    L = lu.L
    del lu                                                  # the factors' memory, before slicing
    out = L[:, k0:k0 + n_in][k0 + n_in:].toarray()          # (n_out, n_in): outputs per input
    del L
    mapped = out[:n_film] - system.tilt_radial[:, None] * out[n_film][None, :]
    arrays = {"film": np.ascontiguousarray(mapped[:, :n_film])}
    for k, name in enumerate(FACE_INPUTS):
        arrays[name] = mapped[:, n_film + k].copy()
    return arrays


def film_radial_matrix(mesh) -> sp.csr_matrix:
    """(n_film, 3 n_nodes): outward radial film-face component of a displacement field
    (:func:`tpjb.pad.modes.film_radial` as a matrix)."""
    e = mesh.film_radial_directions()
    n_film = len(mesh.film_to_pad)
    rows = np.repeat(np.arange(n_film), 3)
    cols = (3 * np.asarray(mesh.film_to_pad)[:, None] + np.arange(3)).ravel()
    return sp.csr_matrix((e.ravel(), (rows, cols)), shape=(n_film, 3 * mesh.n_nodes))
