"""The assembled bearing as a discrete model: coordinates, film thickness, film forces and the
film's linearised coefficients (docs/conventions.md, docs/pads.md, docs/theory/coefficients.md).

Coordinates X = [e_x, e_y, q_1,1 … q_1,m, …, q_P,1 … q_P,m]: the journal centre [m] and, per pad,
its m pad coordinates (tilt [rad], then bending modes [m]). Every coordinate i has a film-thickness
sensitivity field g_i = ∂h/∂X_i and its generalised film force is Q_i = ∫ p g_i dA (the virtual
work of the pressure), which for the journal is the film force F = −∫ p e_r dA.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tpjb.bearing.geometry import pad_geometry, pad_inertia_about_pivot, rigid_tilt_field
from tpjb.config.bearing import Bearing
from tpjb.film.injection import hole_integrals
from tpjb.film.reynolds import FilmState, InjectionState, ReynoldsSystem
from tpjb.mesh.film import FilmMesh, build_film_mesh


@dataclass(frozen=True)
class PadCoordinates:
    """Pad coordinates of one pad (identical for all pads of a bearing).

    Attributes
    ----------
    names : coordinate names, ``("tilt", "mode1", …)``.
    fields : (m, n) outward radial film-face displacement per unit coordinate at the film nodes.
    stiffness : (m,) structural modal stiffness of the full pad (tilt: pivot stiffness).
    mass : (m,) modal mass of the full pad (tilt: inertia about the pivot line [kg m²]).
    """

    names: tuple[str, ...]
    fields: np.ndarray
    stiffness: np.ndarray
    mass: np.ndarray

    @property
    def count(self) -> int:
        return len(self.names)


def rigid_pad_modes(bearing: Bearing, mesh: FilmMesh) -> PadCoordinates:
    """The rigid tilting pad: one coordinate, the tilt angle (none for fixed pads)."""
    n = mesh.n_nodes
    if bearing.pads.type == "fixed":
        return PadCoordinates((), np.zeros((0, n)), np.zeros(0), np.zeros(0))
    return PadCoordinates(("tilt",), rigid_tilt_field(bearing, mesh)[None, :],
                    np.array([bearing.pads.pivot_stiffness]),
                    np.array([pad_inertia_about_pivot(bearing)]))


def film_mesh_for(bearing: Bearing, *, circumferential: int | None = None, axial: int | None = None,
                  min_hole_elements: int = 6) -> FilmMesh:
    """The bearing's film mesh (its ``mesh:`` block unless overridden)."""
    spec = bearing.mesh
    d0 = bearing.injection.diameter if bearing.injection is not None else 0.0
    return build_film_mesh(radius=bearing.journal_radius, arc=bearing.pads.arc, width=bearing.pads.width,
                           offset=bearing.pad_offset,
                           n_circumferential=circumferential or spec.circumferential,
                           n_axial=axial or spec.axial, half=spec.half_symmetry,
                           holes=[tuple(c) for c in bearing.hole_centres()], hole_diameter=d0,
                           min_hole_elements=min_hole_elements,
                           pivot_line=bearing.pads.type == "tilting")


class BearingModel:
    """Discrete bearing: mesh, Reynolds system, pad coordinates and their sensitivity fields."""

    def __init__(self, bearing: Bearing, mesh: FilmMesh | None = None,
                 modes: PadCoordinates | None = None) -> None:
        self.bearing = bearing
        self.mesh = mesh if mesh is not None else film_mesh_for(bearing)
        self.geom = pad_geometry(bearing, self.mesh)
        holes = None
        if bearing.injection is not None:
            holes = hole_integrals(self.mesh, bearing.hole_centres(), bearing.injection.diameter)
        self.reynolds = ReynoldsSystem(self.mesh, bearing.pads.count, holes)
        self._holes = holes
        self._single: ReynoldsSystem | None = None          # one-pad system for pad probes
        self.modes = modes if modes is not None else rigid_pad_modes(bearing, self.mesh)
        if self.modes.fields.shape != (self.modes.count, self.mesh.n_nodes):
            raise ValueError(f"pad mode fields have shape {self.modes.fields.shape}, expected "
                             f"({self.modes.count}, {self.mesh.n_nodes}) for this film mesh")
        P, m = self.n_pads, self.modes.count
        self.n_coords = 2 + P * m
        names = ["x", "y"]
        for k in range(1, P + 1):
            names += [f"pad{k}_{name}" for name in self.modes.names]
        self.dofs = tuple(names)
        G = np.empty((2 + m, P, self.mesh.n_nodes))
        G[0], G[1] = self.geom.g_x, self.geom.g_y
        G[2:] = self.modes.fields[:, None, :]
        self.sensitivities = G                                 # (2+m, P, n)
        af = self.mesh.area_factor
        Mg = (self.reynolds.mass @ G.reshape(-1, self.mesh.n_nodes).T).T
        self._weighted = af * Mg.reshape(G.shape)              # af ∫ N_a g: forces are p · this
        self.structural_stiffness = np.concatenate([[0.0, 0.0], np.tile(self.modes.stiffness, P)])
        self.structural_mass = np.concatenate([[0.0, 0.0], np.tile(self.modes.mass, P)])

    @property
    def n_pads(self) -> int:
        return self.bearing.pads.count

    def pad_moments(self, h: np.ndarray, viscosity: np.ndarray | float, U: float,
                    injection: InjectionState | None, cavitation: str, pads: np.ndarray) -> np.ndarray:
        """Film moment about the pivot (first pad coordinate) [N m] of the selected ``pads`` only.

        ``h`` (P, n) [m]; ``viscosity`` constant or (P, ne, nq) [Pa s]; ``pads`` (P,) bool. Each
        selected pad is solved alone (the films of the pads are independent), so probing a few
        pads costs a fraction of a full film solve. Returns (P,), NaN where not selected.
        """
        if self._single is None:
            self._single = ReynoldsSystem(self.mesh, 1, self._holes)
        out = np.full(self.n_pads, np.nan)
        mu = np.asarray(viscosity, dtype=float)
        for k in np.nonzero(pads)[0]:
            st = self._single.solve(h[k:k + 1], mu[k:k + 1] if mu.ndim == 3 else mu, U, injection,
                                    cavitation)
            out[k] = float(self._weighted[2, k] @ st.p[0])
        return out

    # -- coordinates ---------------------------------------------------------------------------
    def pad_coordinates(self, X: np.ndarray) -> np.ndarray:
        """(P, m) view of the pad coordinates in X."""
        return np.asarray(X[2:]).reshape(self.n_pads, self.modes.count)

    def coordinate_scales(self) -> np.ndarray:
        """Natural size of each coordinate: C_b for lengths, C_b/R_piv for tilts."""
        Cb = self.bearing.assembled_clearance
        per_pad = np.array([Cb / self.bearing.pivot_radius if name == "tilt" else Cb
                            for name in self.modes.names])
        return np.concatenate([[Cb, Cb], np.tile(per_pad, self.n_pads)])

    def film_thickness(self, X: np.ndarray, extra: np.ndarray | None = None) -> np.ndarray:
        """h (P, n) [m] at coordinates X; ``extra`` (P, n) adds thermal distortion/growth [m]."""
        h = self.geom.h_rigid + X[0] * self.geom.g_x + X[1] * self.geom.g_y
        if self.modes.count:
            h = h + self.pad_coordinates(X) @ self.modes.fields
        if extra is not None:
            h = h + extra
        return h

    # -- film forces and coefficients ----------------------------------------------------------
    def forces(self, state: FilmState) -> np.ndarray:
        """Generalised film forces Q (n_coords,): journal [N], tilt [N m], bending [N]."""
        return self.forces_of(state.p)

    def forces_of(self, p: np.ndarray) -> np.ndarray:
        """Generalised forces (n_coords,) of a nodal pressure field p (P, n) [Pa] (or of ∂p/∂q)."""
        Q = np.einsum("kpn,pn->kp", self._weighted, p)                 # (2+m, P)
        return np.concatenate([Q[:2].sum(axis=1), Q[2:].T.ravel()])

    def film_coefficients(self, state: FilmState) -> tuple[np.ndarray, np.ndarray]:
        """Film stiffness and damping (n_coords × n_coords), f = −K q − C q̇ (film part only)."""
        return self.film_stiffness(state), self.film_damping(state)

    def film_damping(self, state: FilmState) -> np.ndarray:
        """Film damping only, −∂Q/∂Ẋ [N s/m ...] (evaluated once per state, a copy returned)."""
        return self._coefficient(state, velocity=True)

    def film_stiffness(self, state: FilmState) -> np.ndarray:
        """Film stiffness only (the Newton Jacobian), −∂Q/∂X (evaluated once per state, a copy
        returned)."""
        return self._coefficient(state, velocity=False)

    def _coefficient(self, state: FilmState, velocity: bool) -> np.ndarray:
        # kept on the state with the sensitivity fields it was taken with (a state of this model's
        # Reynolds system; another model on the same mesh has other fields)
        key = "C_film" if velocity else "K_film"
        hit = state.cache.get(key)
        if hit is None or hit[0] is not self.sensitivities:
            hit = (self.sensitivities,
                   self._assemble(self.reynolds.perturb(state, self.sensitivities, velocity=velocity)))
            state.cache[key] = hit
        return hit[1].copy()

    def _assemble(self, dp: np.ndarray) -> np.ndarray:
        # I[i, j, k] = ∫_pad k (∂p/∂q_j) g_i dA for field i, column j
        I = np.einsum("jpn,ipn->ijp", dp, self._weighted)
        P, m = self.n_pads, self.modes.count
        K = np.zeros((self.n_coords, self.n_coords))
        K[:2, :2] = -I[:2, :2].sum(axis=2)
        for k in range(P):
            s = slice(2 + k * m, 2 + (k + 1) * m)
            K[:2, s] = -I[:2, 2:, k]
            K[s, :2] = -I[2:, :2, k]
            K[s, s] = -I[2:, 2:, k]
        return K
