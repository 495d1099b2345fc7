"""Injection holes in a pad (paper eqs. 1, 2, 4; docs/theory/reynolds.md).

Hole i is the disc of diameter d0 centred at (ȳ_i, z̄_i) on the pad surface (the paper's eq. 2 prints
"−" between the squares; the hole is a disc). Its paraboloid weight is

    F_i = d0²/4 − (ȳ − ȳ_i)² − (z̄ − z̄_i)²   inside the disc, 0 outside  [m²],

the Hagen–Poiseuille profile of the orifice of length l0. In the Reynolds equation the holes add the
reaction term a p with a = 3 ΣF_i/(μ_inj l0) and the source a P_inj; the injection velocity into the
film is w = (P_inj − p) ΣF_i/(4 μ_inj l0) (= −V_inj of eq. 4) and the injected flow is ∫ w dA.
This module is the one home of that orifice law (:meth:`InjectionState.velocity`) and of the
operating-state injection types: :class:`InjectionState` (P_inj, μ_inj, l0: what the Reynolds
equation needs) and :class:`PadInjection` (that state plus one pad's holes and T_inj: what the
film energy equations need).

F has a kink on the rim, so elements that meet a hole are integrated with a composite Gauss rule
(``sub`` × ``sub`` cells of 3 × 3 points); the integrals depend on the mesh only and are computed once.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from tpjb.fem import q8
from tpjb.fem.assembly import Assembler, element_gradients
from tpjb.fem.quadrature import composite_square
from tpjb.mesh.film import FilmMesh


@dataclass(frozen=True)
class InjectionState:
    """Injection state of an operating point, shared by the film equations.

    Attributes
    ----------
    pressure : P_inj [Pa] (gauge, as the film pressure p).
    viscosity : μ_inj [Pa s] of the oil in the orifice.
    length : l0 [m], the orifice (hole) length.
    """

    pressure: float
    viscosity: float
    length: float

    @property
    def reaction(self) -> float:
        """3/(μ_inj l0) [1/(Pa s m)], the factor of ΣF in the Reynolds reaction coefficient a."""
        return 3.0 / (self.viscosity * self.length)

    def velocity(self, p: np.ndarray | float, F: np.ndarray | float) -> np.ndarray:
        """Orifice law (paper eq. 4): w = (P_inj − p) ΣF/(4 μ_inj l0) [m/s] into the film.

        Parameters
        ----------
        p : film pressure [Pa] at the points.
        F : hole function ΣF_i [m²] at the same points (:func:`hole_function`).
        """
        return (self.pressure - p) * F / (4.0 * self.viscosity * self.length)

    def flow(self, F_total: np.ndarray | float, pF: np.ndarray | float) -> np.ndarray:
        """∫ w dA [m³/s] of :meth:`velocity` from its two integrals (w is linear in p):
        (P_inj ∫ΣF dA − ∫ p ΣF dA)/(4 μ_inj l0), with ``F_total`` = ∫ΣF dA [m⁴] and ``pF`` =
        ∫ p ΣF dA [Pa m⁴]."""
        return (self.pressure * F_total - pF) / (4.0 * self.viscosity * self.length)


@dataclass(frozen=True)
class PadInjection:
    """The injection of one pad at an operating point: its holes, the orifice state and T_inj.

    Attributes
    ----------
    centres : (n_holes, 2) hole centres (ȳ, z̄) [m] in the film-mesh frame.
    diameter : d0 [m].
    state : P_inj, μ_inj and l0 (:class:`InjectionState`).
    temperature_c : T_inj [°C] of the injected oil.
    """

    centres: np.ndarray
    diameter: float
    state: InjectionState
    temperature_c: float

    @classmethod
    def of(cls, centres: np.ndarray, diameter: float, length: float, pressure: float, viscosity: float,
           temperature_c: float) -> PadInjection:
        """From flat values: centres [m], d0 [m], l0 [m], P_inj [Pa], μ_inj [Pa s], T_inj [°C]."""
        return cls(centres, diameter, InjectionState(pressure, viscosity, length), temperature_c)

    @property
    def pressure(self) -> float:
        """P_inj [Pa]."""
        return self.state.pressure

    @property
    def viscosity(self) -> float:
        """μ_inj [Pa s]."""
        return self.state.viscosity

    @property
    def length(self) -> float:
        """l0 [m]."""
        return self.state.length

    def velocity(self, y: np.ndarray, z: np.ndarray, p: np.ndarray) -> np.ndarray:
        """w [m/s] into the film at points (y, z) [m] with film pressure p [Pa] (the orifice law)."""
        return self.state.velocity(p, hole_function(y, z, np.atleast_2d(self.centres), self.diameter))

    def indicator(self, y: np.ndarray, z: np.ndarray) -> np.ndarray:
        """χ: 1 inside a hole, 0 outside."""
        F = hole_function(y, z, np.atleast_2d(self.centres), self.diameter)
        return (F > 0.0).astype(float)


def hole_function(y: np.ndarray, z: np.ndarray, centres: np.ndarray, d0: float) -> np.ndarray:
    """ΣF_i(ȳ, z̄) [m²] at points (y, z) [m] for holes at ``centres`` (n, 2) [m] of diameter d0 [m].

    A half model (z ≥ 0, symmetry at z = 0) gets the half of a centred hole automatically, since
    only points with z ≥ 0 are evaluated.
    """
    y = np.asarray(y, dtype=float)
    z = np.asarray(z, dtype=float)
    out = np.zeros(np.broadcast(y, z).shape)
    for yc, zc in np.atleast_2d(centres):
        out += np.maximum(0.25 * d0 * d0 - (y - yc) ** 2 - (z - zc) ** 2, 0.0)
    return out


@dataclass(frozen=True)
class HoleIntegrals:
    """Mesh integrals of the hole function on one pad's film (half-model values, no area factor).

    Attributes
    ----------
    F_mass : (n_nodes, n_nodes) sparse, ∫ ΣF N_a N_b dA [m⁴].
    F_load : (n_nodes,) ∫ ΣF N_a dA [m⁴].
    F_total : ∫ ΣF dA [m⁴] (exact value π d0⁴/32 per full hole).
    hole_elements : indices of elements that meet a hole.
    chi_load : (n_nodes,) ∫ χ N_a dA [m²] with χ the hole indicator.
    """

    F_mass: sp.csr_matrix
    F_load: np.ndarray
    F_total: float
    hole_elements: np.ndarray
    chi_load: np.ndarray


def hole_elements(mesh: FilmMesh, centres: np.ndarray, d0: float) -> np.ndarray:
    """Boolean mask (n_elements,) of the elements whose bounding box meets a hole disc of
    diameter ``d0`` [m] at ``centres`` (n, 2) [m]."""
    xe = mesh.nodes[mesh.conn]                                    # (ne, 8, 2)
    lo, hi = xe.min(axis=1), xe.max(axis=1)
    r0 = 0.5 * d0
    meets = np.zeros(mesh.n_elements, dtype=bool)
    for yc, zc in np.atleast_2d(np.asarray(centres, dtype=float)):
        dy = np.maximum(0.0, np.maximum(lo[:, 0] - yc, yc - hi[:, 0]))
        dz = np.maximum(0.0, np.maximum(lo[:, 1] - zc, zc - hi[:, 1]))
        meets |= dy * dy + dz * dz < r0 * r0
    return meets


def hole_integrals(mesh: FilmMesh, centres: np.ndarray, d0: float, sub: int = 8) -> HoleIntegrals:
    """Integrate ΣF against the Q8 basis with a composite rule in the elements that meet a hole."""
    centres = np.atleast_2d(np.asarray(centres, dtype=float))
    xe = mesh.nodes[mesh.conn]                                    # (ne, 8, 2)
    elems = np.nonzero(hole_elements(mesh, centres, d0))[0]
    n = mesh.n_nodes
    if elems.size == 0:
        return HoleIntegrals(sp.csr_matrix((n, n)), np.zeros(n), 0.0, elems, np.zeros(n))
    pts, wts = composite_square(3, sub)
    N = q8.shape(pts)
    dN, detJ = element_gradients(mesh.nodes, mesh.conn[elems], q8.shape_derivatives(pts))
    xq = np.einsum("qa,ead->eqd", N, xe[elems])
    F = hole_function(xq[..., 0], xq[..., 1], centres, d0)        # (ne_h, nq)
    wdet = detJ * wts
    Fe = np.einsum("eq,qa,qb->eab", F * wdet, N, N)
    asm = Assembler(mesh.conn[elems], n)
    F_mass = asm.matrix(Fe)
    F_load = asm.vector(np.einsum("eq,qa->ea", F * wdet, N))
    chi = (F > 0.0).astype(float)
    chi_load = asm.vector(np.einsum("eq,qa->ea", chi * wdet, N))
    return HoleIntegrals(F_mass, F_load, float(np.sum(F * wdet)), elems, chi_load)


def hagen_poiseuille_flow(d0: float, l0: float, mu: float, dp: float) -> float:
    """Flow [m³/s] of fully developed laminar flow through a hole: π d0⁴ Δp / (128 μ l0)."""
    return np.pi * d0**4 * dp / (128.0 * mu * l0)
