"""The pipeline's active-lubrication stages: the injection schedule and the closed loop.

:func:`schedule_stage` finds the injection pressure per speed that minimises the unbalance
amplitude at the probe, from the surrogate under film limits (mean less k sigma), and checks it by
direct bearing solves at a few speeds; :func:`closed_loop_stage` compares fixed bias pressures with
each controller's closed loop.
"""

from __future__ import annotations

import json
import logging
import os
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import xarray as xr

from tpjb.rotor.sources import load_sources, rotor_system
from tpjb.stages.rotor import speed_grid

log = logging.getLogger(__name__)


def schedule_constraints(schedule: Mapping[str, Any], predicts_temperature: bool) -> list[Any]:
    """The film limits of the schedule block: h_min always, T_max when the surrogate predicts it."""
    from tpjb.rotor.schedule import Constraint

    k = float(schedule["k_sigma"])
    out = [Constraint("h_min", "min", float(schedule["h_min_limit_m"]), k)]
    if predicts_temperature:
        out.append(Constraint("T_max", "max", float(schedule["T_max_limit_c"]), k))
    else:
        log.warning("the surrogate predicts no T_max (isothermal database): "
                    "the temperature limit is not applied")
    return out


def confirm_schedule(sch: Any, speeds: np.ndarray, predict: Any, system: Any, unbalances: Any, *,
                     schedule: Mapping[str, Any], bearing_file: str, load: Mapping[str, float],
                     settings: Mapping[str, Any], bearing_nodes: Mapping[str, Sequence[int]], probe_node: int,
                     modal: str | None, influence: str | None,
                     grid_points: Mapping[str, str] | None = None) -> dict[str, list[Any]]:
    """The scheduled optimum checked by direct bearing solves (the pipeline's solver settings) at
    ``schedule["confirm_speeds_rpm"]``: amplitude and h_min, direct and from the surrogate.

    ``grid_points``: {"rpm/kPa": point file} of the pipeline's own solves of ``bearing_file`` with the
    same settings; where the optimum lies on one of them (often p_max), that file is the direct solve
    (``from_grid_point`` 1) instead of solving the point again."""
    from tpjb import database
    from tpjb.rotor.studies import AMPLITUDE, amplitude_with_coefficients

    s = {k: v for k, v in settings.items() if k not in ("load_angle_deg", "bearing_file")}
    nodes = [n for b in bearing_nodes for n in bearing_nodes[b]]
    confirm: dict[str, list[Any]] = {k: [] for k in (
        "speed_rpm", "p_inj_direct_bar", "amplitude_direct_um", "amplitude_surrogate_um", "h_min_direct_m",
        "h_min_surrogate_m", "converged", "from_grid_point")}
    for speed in schedule["confirm_speeds_rpm"]:
        po = float(np.interp(speed, speeds, sch.p_inj_opt_bar))
        if not np.isfinite(po):
            continue
        known = _grid_point_file(grid_points, float(speed), po)
        if known is not None:
            with xr.open_dataset(known) as f:
                ds = f.load()
            log.info("direct solve %g rpm / %.2f bar: the grid's point file %s", speed, po, known)
        else:
            ds = database.solve_point_dataset(bearing_file, speed_rpm=float(speed), p_inj_bar=po,
                                              load_n=load["load_n"], load_angle_deg=load["load_angle_deg"],
                                              basis_file=modal, influence_file=influence, **s)
        ok = bool(ds.attrs.get("converged", 0))
        K = ds["K_reduced"].transpose("row", "col").values
        C = ds["C_reduced"].transpose("row", "col").values
        a_dir = (amplitude_with_coefficients(system, nodes, K, C, float(speed), unbalances, probe_node) if ok
                 else np.nan)
        pred = predict(float(speed), po)
        for k, v in (("speed_rpm", speed), ("p_inj_direct_bar", po), ("amplitude_direct_um", a_dir),
                     ("amplitude_surrogate_um", pred[AMPLITUDE][0]), ("h_min_direct_m", float(ds["h_min"])),
                     ("h_min_surrogate_m", pred["h_min"][0]), ("converged", int(ok)),
                     ("from_grid_point", int(known is not None))):
            confirm[k].append(v)
        log.info("direct solve %g rpm / %.2f bar: amplitude %.3f um (surrogate %.3f), "
                 "h_min %.2f um (surrogate %.2f)",
                 speed, po, a_dir, pred[AMPLITUDE][0], float(ds["h_min"]) * 1e6, pred["h_min"][0] * 1e6)
    return confirm


def _grid_point_file(grid_points: Mapping[str, str] | None, speed_rpm: float, p_inj_bar: float) -> str | None:
    """The point file of ``grid_points`` ({"rpm/kPa": path}) at exactly this speed [rpm] and pressure
    [bar] (to 1e-6 rpm and 1e-6 kPa), if it exists."""
    rpm, kpa = round(speed_rpm), round(p_inj_bar * 100.0)
    if not grid_points or abs(speed_rpm - rpm) > 1e-6 or abs(p_inj_bar * 100.0 - kpa) > 1e-6:
        return None
    path = grid_points.get(f"{rpm}/{kpa}")
    return path if path is not None and os.path.exists(path) else None


def schedule_stage(rotor: str, surrogates: Mapping[str, str], bearing_nodes: Mapping[str, Sequence[int]],
                   pressures_bar: Sequence[float], schedule: Mapping[str, Any], *, probe_node: int,
                   bearing_file: str, loads_file: str, settings: Mapping[str, Any], modal: str | None = None,
                   influence: str | None = None,
                   grid_points: Mapping[str, str] | None = None) -> tuple[xr.Dataset, Any]:
    """(schedule dataset, rotor file): the optimal injection pressure per speed from the surrogates
    (bearing → surrogate file; the first bearing's surrogate gives the film limits), checked by
    direct solves of ``bearing_file`` (:func:`confirm_schedule`; ``grid_points`` the pipeline's own
    point files of it, reused where the optimum lies on one)."""
    from tpjb.rotor.schedule import optimal_schedule
    from tpjb.rotor.studies import AMPLITUDE, CachedSurrogate, schedule_dataset, schedule_predictor

    name = next(iter(bearing_nodes))                 # the surrogate's bearing (it serves every node below)
    grid = np.asarray(pressures_bar, float)
    p_max = float(schedule["p_inj_max_bar"] or grid.max())
    search = np.union1d(grid, np.linspace(0.0, p_max, 41))          # optimal_schedule's search grid
    sources = {b: CachedSurrogate(s, search) for b, s in load_sources(dict(surrogates)).items()}
    rf, system = rotor_system(rotor, sources, bearing_nodes, 0.0)
    case = schedule["case"] or rf.unbalance[0].name
    unb = rf.case(case)
    predict = schedule_predictor(system, unb, probe_node, sources[name])
    probe = predict(float(schedule["speeds_rpm"]["start"]), float(grid[0]))
    speeds = speed_grid(schedule["speeds_rpm"])
    sch = optimal_schedule(speeds, predict, AMPLITUDE, schedule_constraints(schedule, "T_max" in probe),
                           p_grid_bar=grid, p_min_bar=0.0, p_max_bar=p_max)
    for s, po, fo, fb in zip(speeds, sch.p_inj_opt_bar, sch.objective_opt, sch.best_fixed(), strict=True):
        log.info("%6.0f rpm: p_opt %5.2f bar, amplitude %.3f um (best fixed %.3f um)", s, po, fo, fb)
    with open(loads_file) as f:
        load = json.load(f)[name]
    confirm = confirm_schedule(sch, speeds, predict, system, unb, schedule=schedule,
                               bearing_file=bearing_file, load=load, settings=settings,
                               bearing_nodes=bearing_nodes, probe_node=probe_node, modal=modal,
                               influence=influence, grid_points=grid_points)
    out = schedule_dataset(sch, {"unbalance_case": case, "probe_node": int(probe_node), "rotor_file": rotor,
                                 "coefficients": "surrogate",
                                 "amplitude": "major-axis peak-to-peak at the probe, surrogate mean"},
                           confirm if confirm["speed_rpm"] else None)
    return out, rf


def closed_loop_stage(rotor: str, controller_files: Sequence[str], *, mesh: Mapping[str, int] | None,
                      cavitation: str, case: str | None, speeds: Mapping[str, Any], probe_node: int,
                      nodes: Sequence[int], q_grid: Sequence[float], n_modes: int) -> tuple[xr.Dataset, Any]:
    """(closed-loop dataset, rotor file): fixed bias pressures against each controller's closed loop
    (:func:`tpjb.rotor.studies.closed_loop_study`), the rotor file's bearings solved isothermally
    with rigid pads."""
    from tpjb.config import load_bearing
    from tpjb.config.controller import load_controller
    from tpjb.config.rotor import load_rotor
    from tpjb.rotor import RotorSystem
    from tpjb.rotor.studies import closed_loop_study

    rf = load_rotor(rotor)
    sups = rf.supports(bearing_loader=lambda f: load_bearing(f, mesh=mesh or None), physics="isothermal",
                       modes_per_pad=1, cavitation=cavitation)
    system = RotorSystem(rf.rotor, sups, zeta=rf.damping_ratio)
    controllers = [load_controller(f) for f in controller_files]
    case = case or rf.unbalance[0].name
    ds = closed_loop_study(system, controllers, speed_grid(speeds), unbalances=rf.case(case),
                           probe_node=probe_node, nodes=nodes, q0_speed_rpm=float(rf.speed_range_rpm[1]),
                           q_grid_n_m=np.unique(np.asarray(q_grid, float)), n_modes=n_modes)
    ds.attrs.update({"rotor_file": rotor, "unbalance_case": case,
                     "operating_speed_min_rpm": float(rf.speed_range_rpm[0]),
                     "operating_speed_max_rpm": float(rf.speed_range_rpm[1]),
                     "bearings": "rotor file's bearing files solved isothermally at mu(T_supply), rigid pads",
                     "controller_files": ", ".join(controller_files)})
    for loop in ds["loop"].values:
        r = ds.sel(loop=loop)
        log.info("%s: least log decrement %s, amplitude %s um, Q0 %.4g N/m", loop,
                 np.round(r["least_log_decrement"].values, 4), np.round(r["amplitude_um"].values, 2),
                 float(r["q0_n_m"]))
    return ds, rf
