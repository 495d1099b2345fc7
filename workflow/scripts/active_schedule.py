"""active_schedule: the injection pressure per speed that minimises the unbalance amplitude at the probe,
from the surrogate under film limits (mean less k sigma), checked by direct bearing solves."""

from tpjb.pipeline_job import start_job

snakemake = globals()["snakemake"]  # injected by the script: directive
log = start_job(snakemake, "active_schedule")

from tpjb import export  # noqa: E402
from tpjb.plots import save_figure  # noqa: E402
from tpjb.plots.active import schedule_figure  # noqa: E402
from tpjb.stages.active import schedule_stage  # noqa: E402

p, inp = snakemake.params, snakemake.input
out, rf = schedule_stage(inp.rotor, {b: inp[f"surrogate_{b}"] for b in p.bearing_nodes}, p.bearing_nodes,
                         p.pressures_bar, p.schedule, probe_node=p.probe_node, bearing_file=inp.bearing,
                         loads_file=inp.loads, settings=p.settings, modal=inp.modal[0] if inp.modal else None,
                         influence=inp.influence[0] if inp.influence else None, grid_points=p.grid_points)
export.write_dataset(out, snakemake.output.nc)
save_figure(schedule_figure(out, rf.speed_range_rpm), snakemake.output.fig)
