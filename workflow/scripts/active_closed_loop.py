"""active_closed_loop: fixed bias pressure against each controller's closed loop, per speed."""

from tpjb.pipeline_job import start_job

snakemake = globals()["snakemake"]  # injected by the script: directive
log = start_job(snakemake, "active_closed_loop")

from tpjb import export  # noqa: E402
from tpjb.plots import save_figure  # noqa: E402
from tpjb.plots.active import closed_loop_figure  # noqa: E402
from tpjb.stages.active import closed_loop_stage  # noqa: E402

p = snakemake.params
ds, rf = closed_loop_stage(snakemake.input.rotor, list(snakemake.input.controllers), mesh=p.mesh,
                           cavitation=p.cavitation, case=p.case, speeds=p.speeds, probe_node=p.probe_node,
                           nodes=p.nodes, q_grid=p.q_grid, n_modes=p.n_modes)
export.write_dataset(ds, snakemake.output.nc)
save_figure(closed_loop_figure(ds, rf.speed_range_rpm), snakemake.output.fig)
