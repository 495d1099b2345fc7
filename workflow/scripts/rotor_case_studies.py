"""rotor_case_studies: Campbell diagram, stability map and unbalance response of one bearing case (an
injection pressure, or the passive baseline), each NetCDF + figure."""

from tpjb.pipeline_job import start_job

snakemake = globals()["snakemake"]  # injected by the script: directive
log = start_job(snakemake, "rotor_case_studies", threads=False)

from tpjb import export  # noqa: E402
from tpjb.baseline import case_label  # noqa: E402
from tpjb.io.atomic import atomic_path  # noqa: E402
from tpjb.plots import paper  # noqa: E402
from tpjb.plots.rotor import campbell_figure, stability_figure  # noqa: E402
from tpjb.stages.rotor import case_studies_stage  # noqa: E402

p, out = snakemake.params, snakemake.output
case = getattr(p, "case", None) or case_label(p.p_inj_bar)   # "passive" (no holes) or "<p> bar"
res = case_studies_stage(snakemake.input.rotor, {b: snakemake.input[b] for b in p.bearing_nodes},
                         p.bearing_nodes, p.p_inj_bar, case=case, campbell_speeds=p.campbell_speeds,
                         unbalance_speeds=p.unbalance_speeds, unbalance_cases=p.cases,
                         probe_node=p.probe_node, n_modes=p.n_modes, reduced=p.reduced,
                         coefficients=p.coefficients)
for kind in ("campbell", "stability", "unbalance"):
    export.write_dataset(res.datasets[kind], out[f"{kind}_nc"])
rng = res.rotor_file.speed_range_rpm
campbell_figure(res.campbell, out.campbell_fig, rng, title=f"Campbell diagram, {case} ({p.coefficients})")
stability_figure(res.stability, out.stability_fig, rng)
with atomic_path(out.unbalance_fig) as tmp:
    paper.unbalance_figure([res.datasets["unbalance"]], rng).savefig(tmp)
