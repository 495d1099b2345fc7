"""ETHD: the THD loop of :mod:`tpjb.bearing.thermal` with flexible pads (pseudo-modal basis), 3-D
heat conduction in the pads and thermal growth of pads and shaft (paper §2.5 and §3 steps 2–4).

At every outer iteration the film temperature, after the energy equation and the groove mixing,
drives the pad conduction (film temperature on the face, mixing temperature at the leading edge,
supply temperature on the back), whose thermal distortion (tilt removed) and the shaft growth
ΔR = α R (T_shaft − T_ref), T_shaft = mean film temperature, change h for the next equilibrium — so
viscosity, elastic deformation, thermal growth and the equilibrium converge together.

With ``thermal.film_walls: conductive`` the film also loses heat across its thickness to the pads and
the journal (:class:`tpjb.bearing.thermoelastic.ConductiveWalls`): the pads' film faces become
coupled Robin faces, the journal temperature follows from its heat balance, and the energy balance
closes over film, pads and journal (``docs/theory/energy.md`` §7).

The pad model (mesh, conduction and elasticity factorisations) is built once per bearing and cached;
each point solves on a view of it (:meth:`~tpjb.bearing.thermoelastic.BearingThermalGrowth.for_point`).
"""

from __future__ import annotations

from typing import Any

from tpjb.bearing.flexible import pad_basis_for, pad_modes_from_basis
from tpjb.bearing.point import mirrored
from tpjb.bearing.thermal import solve_point_thd
from tpjb.bearing.thermoelastic import BearingThermalGrowth, ConductiveWalls, CrossFilmWalls
from tpjb.config.bearing import Bearing
from tpjb.config.errors import ConfigError
from tpjb.pad.thermal import ThermalInfluence

_GROWTH: dict[Bearing, BearingThermalGrowth] = {}


def thermal_growth_model(bearing: Bearing) -> BearingThermalGrowth:
    """Cached conduction + distortion model of the bearing's pad."""
    if bearing not in _GROWTH:
        _GROWTH[bearing] = BearingThermalGrowth(bearing)
        if len(_GROWTH) > 4:
            _GROWTH.pop(next(iter(_GROWTH)))
    return _GROWTH[bearing]


def thermal_influence_for(bearing: Bearing) -> ThermalInfluence:
    """The bearing pad's :class:`~tpjb.pad.thermal.ThermalInfluence` (for the rotation the solver
    uses: a clockwise bearing is solved mirrored): one bordered sparse LU (:mod:`tpjb.pad.influence`),
    ~17 s CPU and 2.4 GB on the paper mesh."""
    solved = mirrored(bearing) if bearing.rotation == "cw" else bearing
    return thermal_growth_model(solved).pads.influence()


def solve_point_ethd(bearing: Bearing, *, speed_rpm: float, load_n: float, load_angle_deg: float = 270.0,
                     p_inj_bar: float = 0.0, cavitation: str = "gumbel", modes_per_pad: int = 2,
                     basis: Any = None, thermal_influence: ThermalInfluence | None = None,
                     start: Any = None, **options: Any):
    """``solve_point`` for ``physics="ethd"`` (see the module docstring); ``modes_per_pad`` counts
    the tilt (the paper uses 2: tilt and first bending mode). ``thermal_influence``
    (:func:`thermal_influence_for`, e.g. read from the pipeline's NetCDF) replaces the pad's elastic
    factorisation for the adiabatic film; the two wall models need the factorised pad and ignore it.
    ``start``: a :class:`tpjb.bearing.point.StartState` (:func:`~tpjb.bearing.thermal.solve_point_thd`)."""
    if bearing.pads.type != "tilting":
        raise ConfigError("physics", "ethd", "needs tilting pads (the pad model is pivoted)")
    solved = mirrored(bearing) if bearing.rotation == "cw" else bearing
    modes = None
    if modes_per_pad > 1 or basis is not None:
        modes = pad_modes_from_basis(solved, basis or pad_basis_for(solved, modes_per_pad), modes_per_pad)
    # a view of the cached pad model: its factorisations, this point's influence map and a warm-start
    # history of its own (each point independent of the ones solved before it)
    growth: Any = thermal_growth_model(solved).for_point(
        thermal_influence if solved.thermal.film_walls == "adiabatic" else None)
    if solved.thermal.film_walls == "conductive":
        from tpjb.bearing.model import film_mesh_for

        growth = ConductiveWalls(growth, solved.pads.count, film_mesh_for(solved).n_nodes)
    elif solved.thermal.film_walls == "cross_film":
        from tpjb.bearing.model import film_mesh_for

        growth = CrossFilmWalls(growth, solved.pads.count, film_mesh_for(solved).n_nodes,
                                layers=solved.thermal.cross_film_layers,
                                order=solved.thermal.cross_film_order,
                                energy_mesh=growth.energy_mesh())
    return solve_point_thd(bearing, speed_rpm=speed_rpm, load_n=load_n, load_angle_deg=load_angle_deg,
                           p_inj_bar=p_inj_bar, cavitation=cavitation, modes=modes,
                           thermal_growth=growth, physics="ethd", start=start, **options)
