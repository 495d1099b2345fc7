"""start_states: isothermal continuation over a bearing's grid; one start state per ETHD point."""
import json

from tpjb.pipeline_job import start_job

snakemake = globals()["snakemake"]  # injected by the script: directive
log = start_job(snakemake, "start_states")

from tpjb.bearing.continuation import grid_start_states  # noqa: E402
from tpjb.config import load_bearing  # noqa: E402
from tpjb.io.atomic import write_json_atomic  # noqa: E402

s = snakemake.params.settings
with open(snakemake.input.loads) as f:
    load = json.load(f)[snakemake.wildcards.bearing]
bearing = load_bearing(snakemake.input.bearing, mesh=s["mesh"] or None)
points = [(float(rpm), int(kpa) / 100.0) for rpm, kpa in snakemake.params.points]
states = grid_start_states(bearing, points, load_n=load["load_n"], load_angle_deg=load["load_angle_deg"],
                           viscosity_pa_s=s["viscosity_pa_s"], cavitation=s["cavitation"])
log = log
for (rpm, p), st in states.items():
    if st["warnings"] or not st["converged"]:
        log.warning("%g rpm / %g bar: %s %s", rpm, p, st["message"], st["warnings"])
write_json_atomic(snakemake.output[0], {
    "bearing": snakemake.wildcards.bearing, "physics": "isothermal", "load_n": load["load_n"],
    "points": {f"rpm~{int(round(rpm))}/pinj~{int(round(p * 100))}": st for (rpm, p), st in states.items()}})
