"""active_schedule: the injection pressure per speed that minimises the unbalance amplitude at the probe,
from the surrogate under film limits (mean less k sigma), checked by direct bearing solves."""
import json

from tpjb.pipeline_job import start_job

snakemake = globals()["snakemake"]  # injected by the script: directive
log = start_job(snakemake, "active_schedule")

import numpy as np  # noqa: E402

from tpjb import database, export  # noqa: E402
from tpjb.io.atomic import atomic_path  # noqa: E402
from tpjb.plots.active import schedule_figure  # noqa: E402
from tpjb.rotor.schedule import Constraint, optimal_schedule  # noqa: E402
from tpjb.rotor.studies import (  # noqa: E402
    AMPLITUDE,
    CachedSurrogate,
    amplitude_with_coefficients,
    schedule_dataset,
    schedule_predictor,
)

p = snakemake.params
c = p.schedule
name = next(iter(p.bearing_nodes))                 # the surrogate's bearing (it serves every node below)
grid = np.asarray(p.pressures_bar, float)
p_max = float(c["p_inj_max_bar"] or grid.max())
search = np.union1d(grid, np.linspace(0.0, p_max, 41))          # optimal_schedule's search grid
sources = {b: CachedSurrogate(s, search) for b, s in
           export.load_sources({b: snakemake.input[f"surrogate_{b}"] for b in p.bearing_nodes}).items()}
rf, system = export.rotor_system(snakemake.input.rotor, sources, p.bearing_nodes, 0.0)
case = c["case"] or rf.unbalance[0].name
unb = rf.case(case)
predict = schedule_predictor(system, unb, p.probe_node, sources[name])
probe = predict(float(c["speeds_rpm"]["start"]), float(grid[0]))
constraints = [Constraint("h_min", "min", float(c["h_min_limit_m"]), float(c["k_sigma"]))]
if "T_max" in probe:
    constraints.append(Constraint("T_max", "max", float(c["T_max_limit_c"]), float(c["k_sigma"])))
else:
    log.warning("the surrogate predicts no T_max (isothermal database): the temperature limit is not applied")
speeds = np.linspace(c["speeds_rpm"]["start"], c["speeds_rpm"]["stop"], c["speeds_rpm"]["num"])
sch = optimal_schedule(speeds, predict, AMPLITUDE, constraints, p_grid_bar=grid, p_min_bar=0.0,
                       p_max_bar=p_max)
for s, po, fo, fb in zip(speeds, sch.p_inj_opt_bar, sch.objective_opt, sch.best_fixed(), strict=True):
    log.info("%6.0f rpm: p_opt %5.2f bar, amplitude %.3f um (best fixed %.3f um)", s, po, fo, fb)

# the optimum checked by direct bearing solves (the pipeline's solver settings) at a few speeds
with open(snakemake.input.loads) as f:
    load = json.load(f)[name]
s = dict(p.settings)
s.pop("load_angle_deg")
bearing_file = snakemake.input.bearing
s.pop("bearing_file")
confirm = {k: [] for k in ("speed_rpm", "p_inj_direct_bar", "amplitude_direct_um",
                           "amplitude_surrogate_um",
                           "h_min_direct_m", "h_min_surrogate_m", "converged")}
for speed in c["confirm_speeds_rpm"]:
    po = float(np.interp(speed, speeds, sch.p_inj_opt_bar))
    if not np.isfinite(po):
        continue
    inp = snakemake.input
    ds = database.solve_point_dataset(bearing_file, speed_rpm=float(speed), p_inj_bar=po,
                                      load_n=load["load_n"], load_angle_deg=load["load_angle_deg"],
                                      basis_file=inp.modal[0] if inp.modal else None,
                                      influence_file=inp.influence[0] if inp.influence else None, **s)
    ok = bool(ds.attrs.get("converged", 0))
    K = ds["K_reduced"].transpose("row", "col").values
    C = ds["C_reduced"].transpose("row", "col").values
    nodes = [n for b in p.bearing_nodes for n in p.bearing_nodes[b]]
    a_dir = (amplitude_with_coefficients(system, nodes, K, C, float(speed), unb, p.probe_node) if ok
             else np.nan)
    pred = predict(float(speed), po)
    for k, v in (("speed_rpm", speed), ("p_inj_direct_bar", po), ("amplitude_direct_um", a_dir),
                 ("amplitude_surrogate_um", pred[AMPLITUDE][0]), ("h_min_direct_m", float(ds["h_min"])),
                 ("h_min_surrogate_m", pred["h_min"][0]), ("converged", int(ok))):
        confirm[k].append(v)
    log.info("direct solve %g rpm / %.2f bar: amplitude %.3f um (surrogate %.3f), "
             "h_min %.2f um (surrogate %.2f)",
             speed, po, a_dir, pred[AMPLITUDE][0], float(ds["h_min"]) * 1e6, pred["h_min"][0] * 1e6)
out = schedule_dataset(sch, {"unbalance_case": case, "probe_node": int(p.probe_node),
                             "rotor_file": snakemake.input.rotor, "coefficients": "surrogate",
                             "amplitude": "major-axis peak-to-peak at the probe, surrogate mean"},
                       confirm if confirm["speed_rpm"] else None)
export.write_dataset(out, snakemake.output.nc)
with atomic_path(snakemake.output.fig) as tmp:
    schedule_figure(out, rf.speed_range_rpm).savefig(tmp, dpi=120)
