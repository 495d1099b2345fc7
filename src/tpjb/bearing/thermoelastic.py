"""Thermal growth of pads and shaft for the ETHD loop (paper §2.4, eqs. 8–9; docs/pads.md).

Per pad, from the film temperature on its face and the mixing temperature at its leading edge:

1. 3-D steady conduction in the pad (:class:`tpjb.pad.conduction.PadConduction`): film temperature on
   the film face, mixing temperature on the leading-edge face, supply temperature on the back (the
   paper's conditions), trailing edge, sides and symmetry plane adiabatic;
2. thermal distortion from ε = α_p (T − T_ref) with the tilt removed
   (:class:`tpjb.pad.thermal.PadThermalModel`): its outward radial film-face displacement enters h.

Shaft: ΔR_sh = α_sh R (T_shaft − T_ref) with T_shaft the area-mean film temperature, reducing h
everywhere. T_ref is the bearing file's ``thermal.reference_temperature_c`` (default: the supply
temperature, so C_b is the gap at supply temperature).

Both factorisations depend only on the mesh, the material and the boundary-condition pattern: they are
built once per bearing and reused for every temperature field of every pad.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass
from typing import Any

import numpy as np

from tpjb.bearing.energy_mesh import EnergyMesh, energy_mesh_for
from tpjb.bearing.model import film_mesh_for
from tpjb.config.bearing import Bearing
from tpjb.mesh.pad import build_pad_mesh
from tpjb.pad.thermal import (
    DistortionMap,
    PadThermalModel,
    PadThermoElastic,
    own_history,
    shaft_thermal_growth,
)

#: largest (film nodes × pad nodes) of the energy mesh's pad for which the user cache keeps its
#: explicit distortion map (8 bytes an entry; the paper bearing's 25 × 8 × 2 energy mesh: 1.6·10⁶,
#: 13 MB, built in 1.3 s): a finer energy mesh costs more to build (one back-substitution per film
#: node) and to read than its factorised model
DISTORTION_MAP_MAX_ENTRIES = 6_000_000


@dataclass(frozen=True)
class ThermalGrowth:
    """Film-thickness change from heat, per pad (P, n) [m], and what produced it."""

    extra_thickness: np.ndarray        # u_r,pad − ΔR_shaft at the film nodes [m]
    pad_radial: np.ndarray             # (P, n) outward radial thermal displacement of the pad face [m]
    shaft_growth: float                # ΔR_shaft [m]
    shaft_temperature_c: float
    pad_max_temperature_c: np.ndarray  # (P,) maximum temperature in each pad solid [°C]
    heat_into_pads_w: np.ndarray       # (P,) heat conducted from the film into each (full) pad [W]


class _Built:
    """An attribute kept in the model's shared ``_built`` dict, so that its views see it too."""

    def __set_name__(self, owner: type, name: str) -> None:
        self.name = name

    def __get__(self, obj: Any, objtype: type | None = None) -> Any:
        return self if obj is None else obj._built.get(self.name)

    def __set__(self, obj: Any, value: Any) -> None:
        obj._built[self.name] = value


class BearingThermalGrowth:
    """The bearing's pad, meshed on its film mesh, with factorised conduction and distortion.

    The factorisations are built on first use and kept (the model is cached per bearing); the solver
    works on a :meth:`for_point` view, which shares them but has its own influence map and
    warm-start history, so that no operating point changes the cached model or depends on the points
    solved before it.
    """

    def __init__(self, bearing: Bearing, robin: dict[str, float] | None = None) -> None:
        self.bearing = bearing
        th = bearing.thermal
        if robin is None and th.pad_convection is not None:
            robin = dict.fromkeys(th.pad_convection_faces, th.pad_convection)
        self.mesh = build_pad_mesh(film_mesh_for(bearing), pad_clearance=bearing.pad_clearance,
                                   assembled_clearance=bearing.assembled_clearance,
                                   thickness=bearing.pads.thickness, n_radial=bearing.mesh.radial)
        mat = bearing.pad_material
        t_ref = bearing.thermal.reference_temperature_c
        self.T_ref = bearing.oil.supply_temperature_c if t_ref is None else t_ref
        self.robin = dict(robin or {})
        self.pads = PadThermoElastic(self.mesh, mat.conductivity, mat.youngs_modulus, mat.poisson_ratio,
                                     mat.expansion, self.T_ref, robin=self.robin)
        # built on first use and shared with the views: FilmCoupledConduction (``coupled``, by
        # ConductiveWalls), the PadConduction without film face (``contact_pad``, by CrossFilmWalls),
        # the energy mesh and its pad's distortion
        self._built: dict[str, object] = {}
        self._history: dict[str, PadThermalModel] | None = None    # a view's own warm-start models

    def for_point(self, influence=None) -> BearingThermalGrowth:
        """A view for one operating point: the same factorisations, the pad's film-face distortion
        from ``influence`` (a :class:`~tpjb.pad.thermal.ThermalInfluence`; None: the factorised
        model) and its own warm-start history. This model is not changed."""
        view = copy.copy(self)
        view.pads = self.pads.for_point(influence)
        view._history = {}
        return view

    coupled = _Built()        # FilmCoupledConduction (ConductiveWalls)
    contact_pad = _Built()    # PadConduction without the film face (CrossFilmWalls)

    def energy_mesh(self) -> EnergyMesh | None:
        """The cross-film energy mesh (:func:`tpjb.bearing.energy_mesh.energy_mesh_for`), built once;
        None when it is the film mesh itself."""
        if "energy_mesh" not in self._built:
            self._built["energy_mesh"] = energy_mesh_for(self.bearing, film_mesh_for(self.bearing))
        return self._built["energy_mesh"]

    def energy_distortion(self) -> PadThermalModel | DistortionMap:
        """The thermal distortion of the energy mesh's pad (built once): the cross-film pad
        temperatures live there, and its elastic factorisation costs a fraction of the film mesh's
        pad (0.3 s against 7–11 s on the paper bearing). With the user cache on (:mod:`tpjb.cache`,
        ``tpjb solve``) its explicit :class:`~tpjb.pad.thermal.DistortionMap`, read from the cache
        (or computed and written there) where it has at most :data:`DISTORTION_MAP_MAX_ENTRIES`
        entries; otherwise the factorised model."""
        if "energy_distortion" not in self._built:
            from tpjb import cache

            mat = self.bearing.pad_material
            pad = self.energy_mesh().pad

            def model() -> PadThermalModel:
                return PadThermalModel(pad, mat.youngs_modulus, mat.poisson_ratio, mat.expansion, self.T_ref)

            shape = (len(pad.film_to_pad), pad.n_nodes)
            if cache.enabled() and shape[0] * shape[1] <= DISTORTION_MAP_MAX_ENTRIES:
                self._built["energy_distortion"] = cache.cached(
                    "energy-pad-distortion", cache.energy_pad_inputs(self.bearing, pad),
                    lambda: model().distortion_map(), lambda d, path: d.to_npy(path),
                    lambda path: DistortionMap.from_npy(path, self.T_ref, shape), suffix=".npy")
            else:
                self._built["energy_distortion"] = model()
        built = self._built["energy_distortion"]
        if isinstance(built, DistortionMap):
            return built                  # no warm-start history: each product is exact
        return own_history(self._history, "energy_distortion", built)

    def growth(self, T_film: np.ndarray, T_mix: np.ndarray, T_shaft: float,
               outputs: bool = True) -> ThermalGrowth:
        """Thermal film-thickness change for film temperatures (P, n) and mixing temperatures (P,) [°C].
        ``outputs=False``: the pad maximum temperatures and heats may be NaN (with an influence
        map the pad conduction is skipped; :meth:`tpjb.pad.thermal.PadThermoElastic.solve`)."""
        Ts = self.bearing.oil.supply_temperature_c
        st = self.pads.solve(T_film, T_mix, Ts, ambient=dict.fromkeys(self.robin, Ts), outputs=outputs)
        return self.combine(st.radial_film, T_shaft, st.pad_max_temperature, st.heat_from_film)

    def from_pad_temperatures(self, T_pad: np.ndarray, T_shaft: float,
                              heat_into_pads: np.ndarray) -> ThermalGrowth:
        """Thermal film-thickness change for given nodal pad temperatures (P, n_pad_nodes) [°C]."""
        radial = self.pads.distortion.radial_film_many(T_pad)
        return self.combine(radial, T_shaft, T_pad.max(axis=1), heat_into_pads)

    def combine(self, pad_radial: np.ndarray, T_shaft: float, pad_max: np.ndarray,
                heat_into_pads: np.ndarray) -> ThermalGrowth:
        """Pad distortion (P, n) and the shaft's growth at ``T_shaft`` as one :class:`ThermalGrowth`."""
        b = self.bearing
        dR = shaft_thermal_growth(b.journal_radius, b.thermal.shaft_expansion, T_shaft, self.T_ref)
        return ThermalGrowth(extra_thickness=pad_radial - dR, pad_radial=pad_radial, shaft_growth=dR,
                             shaft_temperature_c=float(T_shaft), pad_max_temperature_c=pad_max,
                             heat_into_pads_w=np.asarray(heat_into_pads))


class ConductiveWalls:
    """Two-way heat exchange of the film with pads and journal (``thermal.film_walls: conductive``;
    quadratic cross-film profile, :mod:`tpjb.pad.coupling`, ``docs/theory/energy.md`` §7).

    State carried between outer iterations of :func:`tpjb.bearing.thermal.thermal_equilibrium`:
    the pad temperatures (warm start of the coupled conduction solve), the pad-face temperatures
    T_p the film sees and the journal temperature T_j, from which the film's cross-film losses are
    computed at the next energy solve. The journal is in thermal equilibrium (no net heat):

        Σ_pads ∫ α (T̄ − (2/3) T_j − (1/3) T_p) dA = 0,   α = 6 k_c/h,

    which replaces the paper's "shaft temperature = mean film temperature" (it is that mean, weighted
    by 1/h and corrected for the pad-face temperature). Thermal distortion of the pads uses the
    coupled pad temperatures, the shaft growth T_j.
    """

    NUSSELT = 6.0      # α = 6 k_c/h on each wall: the quadratic profile's mean-to-wall relation
    name = "conductive"
    anderson = False       # relaxed: its pad-temperature state is large and the loop settles relaxed
    relaxation = 0.8

    def __init__(self, growth_model: BearingThermalGrowth, n_pads: int, n_film_nodes: int) -> None:
        from tpjb.pad.coupling import FilmCoupledConduction

        b = growth_model.bearing
        self.model = growth_model
        if growth_model.robin:
            from tpjb.config.errors import ConfigError

            raise ConfigError("thermal.pad_convection_w_m2k", b.thermal.pad_convection,
                              "convective pad faces are not supported with film_walls: conductive "
                              "(use adiabatic or cross_film)")
        if growth_model.coupled is None:
            alpha_ref = (2.0 / 3.0) * self.NUSSELT * b.oil.conductivity / b.assembled_clearance
            growth_model.coupled = FilmCoupledConduction(growth_model.mesh,
                                                         b.pad_material.conductivity, alpha_ref)
        self.conduction = growth_model.coupled
        self.n_pads, self.n_film = n_pads, n_film_nodes
        self.reset()

    def reset(self) -> None:
        """Start state: pads, faces and journal at the supply temperature."""
        Ts = float(self.model.bearing.oil.supply_temperature_c)
        self.T_pad = np.full((self.n_pads, self.model.mesh.n_nodes), Ts)
        self.T_face = np.full((self.n_pads, self.n_film), Ts)
        self.T_journal = Ts
        self.last = None

    def energy_options(self, k: int) -> dict:
        """Keywords of :class:`tpjb.film.energy.FilmEnergy` for pad ``k``."""
        return dict(pad_nusselt=self.NUSSELT, journal_nusselt=self.NUSSELT,
                    T_pad_c=self.T_face[k], T_journal_c=self.T_journal)

    def make_energy(self, k: int, mesh, h, p, mu, U, oil, injection, *, p_injection,
                    film_options: dict):
        """The averaged film energy problem of pad ``k`` with losses to pad face and journal."""
        from tpjb.film.energy import FilmEnergy

        return FilmEnergy.from_keywords(mesh, h, p, mu, U, oil, injection, p_injection=p_injection,
                          **film_options, **self.energy_options(k))

    def summary(self, energies: list) -> dict:
        """The result's wall keys."""
        last = self.last
        return {
            "film_walls": self.name,
            "T_shaft_c": float(self.T_journal),
            "heat_film_to_pads_w": [float(e.heat_to_pad) for e in energies],
            "heat_film_to_journal_w": [float(e.heat_to_journal) for e in energies],
            "heat_into_pads_w": [float(q) for q in last.heat_from_film] if last else [],
            "heat_out_pad_backs_w": [float(q) for q in last.heat_out_back] if last else [],
            "heat_out_pad_leading_faces_w": [float(q) for q in last.heat_out_leading] if last else [],
            "pad_face_max_c": [float(t) for t in self.T_face.max(axis=1)],
        }

    def update(self, T_film: np.ndarray, T_mix: np.ndarray, energies: list,
               solutions: list | None = None) -> float:
        """Solve the coupled pad conduction for the film temperatures (P, n) and groove temperatures
        (P,), with the coupling matrices of the pads' :class:`FilmEnergy`; update T_p and T_j.
        Returns the largest change of T_p or T_j [K]."""
        Ts = float(self.model.bearing.oil.supply_temperature_c)
        M = [e.pad_coupling_matrix() for e in energies]
        res = self.conduction.solve(M, T_film, self.T_journal, T_mix, Ts, T_start=self.T_pad)
        w = [e.journal_weights() for e in energies]
        num = sum(float(wk @ (T_film[k] - res.face_temperature[k] / 3.0)) for k, wk in enumerate(w))
        den = sum(float(wk.sum()) for wk in w)
        T_j = 1.5 * num / den if den > 0 else self.T_journal
        change = max(float(np.max(np.abs(res.face_temperature - self.T_face))),
                     abs(T_j - self.T_journal))
        self.T_pad, self.T_face, self.T_journal = res.temperature, res.face_temperature, T_j
        self.last = res
        return change

    def state(self) -> np.ndarray:
        """The lagged wall state as one vector: pad temperatures (P·n_nodes) and T_j [°C]."""
        return np.concatenate([self.T_pad.ravel(), [self.T_journal]])

    def set_state(self, v: np.ndarray) -> None:
        """Set the wall state from a vector of :meth:`state`'s layout."""
        v = np.asarray(v, dtype=float)
        self.T_pad = v[:-1].reshape(self.n_pads, -1).copy()
        self.T_face = self.T_pad[:, self.model.mesh.film_to_pad]
        self.T_journal = float(v[-1])

    def growth(self, T_film: np.ndarray, T_mix: np.ndarray, T_shaft: float,
               outputs: bool = True) -> ThermalGrowth:
        """Thermal film-thickness change from the coupled pad temperatures and T_j (the arguments
        are those of :meth:`BearingThermalGrowth.growth`; ``T_shaft`` is ignored for T_j)."""
        heat = self.last.heat_from_film if self.last is not None else np.zeros(self.n_pads)
        return self.model.from_pad_temperatures(self.T_pad, self.T_journal, heat)


class CrossFilmWalls:
    """Film temperature resolved across the thickness, in perfect thermal contact with pads and
    journal (``thermal.film_walls: cross_film``; :mod:`tpjb.film.energy3d`, docs/theory/energy.md §11).

    Each outer iteration of :func:`tpjb.bearing.thermal.thermal_equilibrium` solves, per pad, the
    cross-film energy equation and the pad's conduction as one system (:meth:`make_energy`: the
    film's top level is the pad's film face; the pad keeps the paper's leading-face and back
    conditions) with the journal temperature T_j at ξ = 0. :meth:`update` then sets T_j so that the
    journal takes no net heat — exact for the current film, which is affine in T_j — and keeps the
    pad temperatures for the thermal distortion. The journal temperature is relaxed with the film's.
    The cross-film equation takes no pseudo-time steps: the counter-flow it resolves is what the
    averaged film needs them for (9–10 outer iterations on the paper bearing without).
    """

    name = "cross_film"
    anderson = False
    #: unrelaxed updates: the monolithic film–pad solve makes the outer map strongly contracting
    #: (the update shrinks ~5× per iteration at ω = 1; ω = 0.8 only slowed it to ~4×): 5–7
    #: outer iterations on the paper bearing instead of 7–8, the same solution
    relaxation = 1.0

    def __init__(self, growth_model: BearingThermalGrowth, n_pads: int, n_film_nodes: int,
                 layers: int = 8, order: int = 1, energy_mesh: EnergyMesh | None = None) -> None:
        from tpjb.pad.conduction import PadConduction

        b = growth_model.bearing
        self.model = growth_model
        self.layers, self.order = int(layers), int(order)
        self.n_pads, self.n_film = n_pads, n_film_nodes
        self.energy_mesh = energy_mesh
        pad_mesh = growth_model.mesh if energy_mesh is None else energy_mesh.pad
        pad = growth_model.contact_pad
        if pad is None or pad.mesh is not pad_mesh:
            robin = growth_model.robin
            fixed = tuple(f for f in ("leading", "back") if f not in robin)
            pad = PadConduction(pad_mesh, b.pad_material.conductivity, dirichlet=fixed, robin=robin)
            growth_model.contact_pad = pad
        self.pad = pad
        self.reset()

    def reset(self) -> None:
        """Start state: pads, walls and journal at the supply temperature."""
        Ts = float(self.model.bearing.oil.supply_temperature_c)
        self.T_wall = np.full((self.n_pads, self.n_film), Ts)
        self.T_journal = Ts
        self.pad_T = np.full((self.n_pads, self.pad.mesh.n_nodes), Ts)   # on the energy mesh's pad
        self.last_heat = np.zeros(self.n_pads)
        self.previous: list = [None] * self.n_pads   # last energy problem of each pad (reuse)

    def make_energy(self, k: int, mesh, h, p, mu, U, oil, injection, *, p_injection=None,
                    film_options: dict | None = None):
        """The coupled film–pad energy problem of pad ``k`` for the current journal temperature
        (``film_options``, the averaged film's keywords, do not apply), on the energy mesh with
        its solutions returned on the model meshes."""
        from tpjb.film.energy3d import CrossFilmEnergy

        em = self.energy_mesh
        energy = CrossFilmEnergy(mesh if em is None else em.film, h, p, mu, U, oil, injection,
                                 layers=self.layers, order=self.order, T_journal_c=self.T_journal,
                                 pad=self.pad, T_back_c=float(self.model.bearing.oil.supply_temperature_c),
                                 p_injection=p_injection, reuse=self.previous[k],
                                 fields_mesh=None if em is None else mesh)
        self.previous[k] = energy
        return energy if em is None else _OnModelMesh(energy, em)

    def update(self, T_film: np.ndarray, T_mix: np.ndarray, energies: list,
               solutions: list | None = None) -> float:
        """New T_j from the journal's heat balance; the largest change of a pad-face temperature or
        of T_j [K]."""
        sols = solutions if solutions is not None else energies
        T_wall = np.stack([e.T_wall_c for e in sols])
        H = sum(float(e.heat_to_journal) for e in sols)
        S = sum(float(e.journal_heat_slope) for e in sols)
        T_j = self.T_journal - H / S if S < 0 else self.T_journal
        change = max(float(np.max(np.abs(T_wall - self.T_wall))), abs(T_j - self.T_journal))
        self.T_wall, self.T_journal = T_wall, T_j
        self.pad_T = np.stack([e.T_pad_c for e in sols])
        self.last_heat = np.array([float(e.heat_to_pad) for e in sols])
        return change

    def state(self) -> np.ndarray:
        """The journal temperature (the only lagged quantity) as a vector."""
        return np.array([self.T_journal])

    def set_state(self, v: np.ndarray) -> None:
        """Set the journal temperature from :meth:`state`'s layout."""
        self.T_journal = float(np.asarray(v, dtype=float)[-1])

    def growth(self, T_film: np.ndarray, T_mix: np.ndarray, T_shaft: float,
               outputs: bool = True) -> ThermalGrowth:
        """Thermal film-thickness change from the last pad temperatures and T_j (on the energy
        mesh's pad, its film-face distortion interpolated to the film mesh)."""
        em = self.energy_mesh
        if em is None:
            return self.model.from_pad_temperatures(self.pad_T, self.T_journal, self.last_heat)
        radial = self.model.energy_distortion().radial_film_many(self.pad_T)     # (P, n_energy)
        return self.model.combine((em.to_model @ radial.T).T, self.T_journal, self.pad_T.max(axis=1),
                                  self.last_heat)

    def summary(self, energies: list) -> dict:
        """The result's wall keys."""
        return {
            "film_walls": self.name,
            "T_shaft_c": float(self.T_journal),
            "heat_film_to_pads_w": [float(e.heat_to_pad) for e in energies],
            "heat_film_to_journal_w": [float(e.heat_to_journal) for e in energies],
            "heat_into_pads_w": [float(q) for q in self.last_heat],
            "pad_face_max_c": [float(t) for t in self.T_wall.max(axis=1)],
        }


class _OnModelMesh:
    """A cross-film energy problem on the energy mesh whose solutions come on the model meshes."""

    def __init__(self, energy, energy_mesh: EnergyMesh) -> None:
        self.energy, self.energy_mesh = energy, energy_mesh

    def solve(self, T_inlet_c: float):
        return self.energy_mesh.solution_on_model(self.energy.solve(T_inlet_c))
