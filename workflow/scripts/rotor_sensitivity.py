"""rotor_sensitivity: do the rotor conclusions hold when the assumed rotor changes within its bounds?"""

from tpjb.pipeline_job import start_job

snakemake = globals()["snakemake"]  # injected by the script: directive
log = start_job(snakemake, "rotor_sensitivity", threads=False)

from tpjb import export  # noqa: E402
from tpjb.stages.rotor import sensitivity_stage  # noqa: E402

p, inp = snakemake.params, snakemake.input
ds = sensitivity_stage(inp.rotor, {b: inp[f"passive_{b}"] for b in p.bearing_nodes},
                       {b: inp[b] for b in p.bearing_nodes}, p.bearing_nodes, p.pressures_bar, case=p.case,
                       speeds=p.speeds, probe_node=p.probe_node, nodes=p.nodes, q_grid=p.q_grid,
                       n_modes=p.n_modes)
export.write_dataset(ds, snakemake.output.nc)
