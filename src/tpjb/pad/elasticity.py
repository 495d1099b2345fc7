"""Pad elasticity: stiffness K_s and consistent mass M_s on the Hex20 mesh, line-pivot constraints
and consistent film-pressure loads (paper eq. 6; PHYSICS.md §4.1–4.2).

Constraints (PHYSICS.md §4.2): u_x' = u_y' = 0 at every node of the pivot line (all z) and u_z = 0
on the symmetry plane of a half model. For a full pad, which has no symmetry plane, u_z = 0 is set at
the single pivot-line node nearest the mid-plane (it removes the axial rigid translation and nothing
else). The only zero-energy mode left is the rotation about the pivot line (the rigid tilt).

Displacement unknowns are numbered node-major, dof = 3·node + component (x', y', z).
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from tpjb.fem import hex20
from tpjb.mesh.pad import PadMesh


def elasticity_matrices(mesh: PadMesh, youngs_modulus: float, poisson_ratio: float,
                        density: float) -> tuple[sp.csr_matrix, sp.csr_matrix]:
    """Unconstrained K_s [N/m] and M_s [kg] of the modelled pad (half pad for a half model).

    Both share one sparsity pattern (one :class:`~tpjb.fem.hex20.VectorAssembler`, i.e. the node
    pattern of :class:`~tpjb.fem.assembly.Assembler` expanded to 3 × 3 blocks).
    """
    asm = hex20.VectorAssembler(mesh.conn, mesh.n_nodes, 3)
    K = asm.matrix(hex20.elastic_stiffness(mesh.coords, mesh.conn, youngs_modulus, poisson_ratio))
    M = asm.matrix(hex20.mass(mesh.coords, mesh.conn, density))
    return K, M


def constrained_dofs(mesh: PadMesh) -> np.ndarray:
    """Sorted indices of the displacement unknowns fixed by the pivot (and symmetry) constraints."""
    piv = mesh.node_sets["pivot"]
    fixed = [3 * piv, 3 * piv + 1]
    if mesh.half:
        fixed.append(3 * mesh.node_sets["symmetry"] + 2)
    else:
        k = piv[np.argmin(np.abs(mesh.coords[piv, 2]))]
        fixed.append(np.array([3 * k + 2]))
    return np.unique(np.concatenate(fixed))


def free_dofs(mesh: PadMesh) -> np.ndarray:
    """Sorted indices of the unconstrained displacement unknowns."""
    return np.setdiff1d(np.arange(3 * mesh.n_nodes), constrained_dofs(mesh))


def film_pressure_load(mesh: PadMesh, pressure_film: np.ndarray) -> np.ndarray:
    """Consistent nodal forces (3 n_nodes,) [N] of the film pressure on the film face.

    ``pressure_film`` : (n_film_nodes,) film pressure [Pa] in film-node order. The traction on the
    pad is +p e_r (away from the journal); corner loads of the Q8 face are kept as they come
    (negative for a uniform p, PHYSICS.md §4.1).
    """
    p = np.zeros(mesh.n_nodes)
    p[mesh.film_to_pad] = pressure_film
    faces = mesh.faces["film"]
    fe = hex20.face_pressure_load(mesh.coords, faces, p)
    return np.bincount(hex20.dof_connectivity(faces).ravel(), weights=fe.ravel(),
                       minlength=3 * mesh.n_nodes)
