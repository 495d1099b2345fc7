"""rotor_onset: instability onset speed against destabilising cross-coupling for every case (onset map)."""

from tpjb.pipeline_job import start_job

snakemake = globals()["snakemake"]  # injected by the script: directive
log = start_job(snakemake, "rotor_onset", threads=False)

from tpjb import export  # noqa: E402
from tpjb.plots import save_figure  # noqa: E402
from tpjb.plots.active import onset_figure  # noqa: E402
from tpjb.stages.rotor import onset_stage  # noqa: E402

p, inp = snakemake.params, snakemake.input
passive = {b: inp[f"passive_{b}"] for b in p.bearing_nodes} if p.passive else None
ds, rf = onset_stage(inp.rotor, passive, {b: inp[b] for b in p.bearing_nodes}, p.bearing_nodes,
                     p.pressures_bar, p.onset, n_modes=p.n_modes, reduced=p.reduced,
                     coefficients=p.coefficients)
export.write_dataset(ds, snakemake.output.nc)
save_figure(onset_figure(ds, rf.speed_range_rpm), snakemake.output.fig)
