"""The in-plane mesh of the cross-film energy equation (``thermal.energy_mesh``; docs/theory/energy.md
§11).

The Reynolds equation and the pad's elasticity need the bearing's film mesh (its ``mesh:`` block) to
resolve the pressure peaks and the pad's bending; the film temperature resolved across the film is
smoother in the plane, and the cross-film problem — film levels times film nodes plus the pad's
conduction, one monolithic system per pad and outer iteration — costs far more per node. It is
therefore solved on a coarser mesh of the same pad where the film mesh is fine (by default its
element counts capped at :data:`ENERGY_MESH_CAP`; the same grading rules, so hole edges and pivot
stay node lines and the hole keeps its elements), and the fields are transferred by the elements'
own interpolation (:mod:`tpjb.mesh.transfer`, exact for quadratics):

* film thickness, pressure, viscosity and their gradients are evaluated from the model mesh's
  elements at the energy mesh's quadrature points (so the flow that carries the heat is the
  Reynolds solution's own, with its mass balance);
* film temperatures (thickness mean, levels, pad face) → the model mesh's nodes;
* the pad temperatures stay on the energy mesh's pad, whose own factorised thermal distortion
  turns them into film-face displacements, interpolated to the model mesh's film nodes.

Every integral (flows, heats, dissipation) is computed on the energy mesh, so each pad's energy
balance is that of the energy mesh's own discrete problem.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import scipy.sparse as sp

from tpjb.config.bearing import Bearing
from tpjb.mesh.film import FilmMesh
from tpjb.mesh.pad import PadMesh, build_pad_mesh
from tpjb.mesh.transfer import film_transfer


@dataclass(frozen=True)
class EnergyMesh:
    """The energy equation's film and pad meshes and the transfers to and from the model meshes.

    Attributes
    ----------
    film, pad : the energy mesh's Q8 film mesh and the Hex20 pad mesh built on it.
    to_model : (model film nodes, film.n_nodes) interpolation of energy-mesh film fields.
    counts : (circumferential, axial, radial) element counts requested for the energy mesh.
    """

    film: FilmMesh
    pad: PadMesh
    to_model: sp.csr_matrix
    counts: tuple[int, int, int]

    def solution_on_model(self, sol):
        """:class:`tpjb.film.energy3d.CrossFilmSolution` with its film fields on the model mesh
        (``T_pad_c`` stays on the energy mesh's pad)."""
        return replace(sol, T_c=self.to_model @ sol.T_c, T_levels=self.to_model @ sol.T_levels,
                       T_wall_c=self.to_model @ sol.T_wall_c)


#: the default energy mesh: the film mesh's element counts capped at these (circumferential,
#: axial, radial). On the paper bearing (film mesh 50 × 16 × 4), at 4500 and 9000 rpm × 0, 20 and
#: 40 bar, this energy mesh changes the pad metal peak by at most 0.2 K, T_mean by 0.02 K, h_min by
#: 0.05 µm and K_yy, C_yy by 0.16 % against the energy equation on the film mesh, and the film's
#: peak by 0.21 K except at 9000 rpm / 40 bar (−1.6 K: a stagnation spike whose value is that of the
#: nearest node and grows under refinement; docs/theory/energy.md §11.1).
ENERGY_MESH_CAP = (25, 8, 2)


def default_energy_counts(bearing: Bearing) -> tuple[int, int, int]:
    """The energy mesh of ``thermal.energy_mesh: null``: the film mesh's element counts capped at
    :data:`ENERGY_MESH_CAP` (the hole keeps its own minimum of elements)."""
    m, (c, a, r) = bearing.mesh, ENERGY_MESH_CAP
    return min(m.circumferential, c), min(m.axial, a), min(m.radial, r)


def energy_mesh_for(bearing: Bearing, model_film: FilmMesh) -> EnergyMesh | None:
    """The cross-film energy mesh of ``bearing`` (``thermal.energy_mesh``, default
    :func:`default_energy_counts`), or None when it is the model mesh itself."""
    from tpjb.bearing.model import film_mesh_for

    counts = bearing.thermal.energy_mesh or default_energy_counts(bearing)
    c, a, r = (int(v) for v in counts)
    if (c, a, r) == (bearing.mesh.circumferential, bearing.mesh.axial, bearing.mesh.radial):
        return None
    film = film_mesh_for(bearing, circumferential=c, axial=a)
    pad = build_pad_mesh(film, pad_clearance=bearing.pad_clearance,
                         assembled_clearance=bearing.assembled_clearance,
                         thickness=bearing.pads.thickness, n_radial=r)
    return EnergyMesh(film=film, pad=pad, to_model=film_transfer(film, model_film), counts=(c, a, r))
