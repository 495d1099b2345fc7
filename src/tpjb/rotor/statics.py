"""Static bearing reactions under gravity, for statically indeterminate rotors.

The bearings (supports with ``carries_load``) are taken as rigid pins in x and y at their nodes.
For two bearings the split is statically determinate and this is exact; for three or more the
shaft's bending flexibility decides the split (computed here) and the bearings' own film
compliance, neglected, would shift it slightly. The shaft is the Nelson FE model with the
consistent gravity load ``f = −g M e_y`` (:func:`tpjb.rotor.model.gravity_load`). The
constrained problem

    [[K, Bᵀ], [B, 0]] [q; λ] = [f; 0],   B q = (x, y at the bearings)

gives the reactions on the shaft ``R = −λ``; the loads the bearings carry are ``R`` in +y, i.e. the
bearing is pushed in −y by ``load = R_y``. Seals and other non-load-carrying supports take no
static load.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from tpjb.rotor.model import GRAVITY, Rotor, RotorMatrices, assemble, gravity_load


@dataclass(frozen=True)
class StaticLoads:
    """Static reactions.

    Attributes
    ----------
    nodes : support nodes, in the order given
    reaction_n : (n, 2) reaction of each support on the shaft [N] (x, y); gravity → y > 0
    deflection_m : static shaft displacement, (rotor.n_dofs,) [m, rad]
    weight_n : total weight of the rotor [N]
    """

    nodes: tuple[int, ...]
    reaction_n: np.ndarray
    deflection_m: np.ndarray
    weight_n: float

    @property
    def loads_n(self) -> np.ndarray:
        """The vertical load each bearing carries [N] (positive: the journal pushes down)."""
        return self.reaction_n[:, 1].copy()


def bearing_reactions(rotor: Rotor, nodes: Sequence[int], mats: RotorMatrices | None = None,
                      g: float = GRAVITY) -> StaticLoads:
    """Reactions of rigid pin supports at ``nodes`` under the rotor's weight.

    Parameters
    ----------
    rotor : the rotor
    nodes : load-carrying support nodes (at least two distinct)
    mats : assembled matrices (assembled here if omitted)
    g : gravitational acceleration [m/s²]
    """
    nodes = tuple(int(n) for n in nodes)
    if len(set(nodes)) < 2:
        raise ValueError(f"need at least two distinct load-carrying bearings, got nodes {nodes}")
    mats = assemble(rotor) if mats is None else mats
    n = rotor.n_dofs
    f = gravity_load(rotor, mats, g)
    cons = [rotor.dof(nd, w) for nd in nodes for w in ("x", "y")]
    B = np.zeros((len(cons), n))
    B[np.arange(len(cons)), cons] = 1.0
    A = np.block([[mats.K, B.T], [B, np.zeros((len(cons), len(cons)))]])
    sol = np.linalg.solve(A, np.concatenate([f, np.zeros(len(cons))]))
    lam = sol[n:]
    reaction = -lam.reshape(len(nodes), 2)
    return StaticLoads(nodes=nodes, reaction_n=reaction, deflection_m=sol[:n],
                       weight_n=float(rotor.mass * g))
