"""rotor_modes_compared: the mode approaching instability and the mode the unbalance excites, found in
every case by shape (MAC against the passive baseline at the same speed): damping ratio against speed."""

from tpjb.pipeline_job import start_job

snakemake = globals()["snakemake"]  # injected by the script: directive
log = start_job(snakemake, "rotor_modes_compared", threads=False)

from tpjb import export  # noqa: E402
from tpjb.plots import save_figure  # noqa: E402
from tpjb.plots.active import modes_compared_figure  # noqa: E402
from tpjb.stages.rotor import modes_compared_stage  # noqa: E402

p, inp = snakemake.params, snakemake.input
passive = {b: inp[f"passive_{b}"] for b in p.bearing_nodes} if p.passive else None
ds, rf = modes_compared_stage(inp.rotor, passive, {b: inp[b] for b in p.bearing_nodes}, p.bearing_nodes,
                              p.pressures_bar, inp.onset, case=p.case, speeds=p.speeds, nodes=p.nodes,
                              n_modes=p.n_modes, reduced=p.reduced, coefficients=p.coefficients)
export.write_dataset(ds, snakemake.output.nc)
save_figure(modes_compared_figure(ds, rf.speed_range_rpm), snakemake.output.fig)
