"""paper_figures: the counterparts of the paper's Figs 6-11 in results/figures/."""
from tpjb.pipeline_job import start_job

snakemake = globals()["snakemake"]  # injected by the script: directive
log = start_job(snakemake, "paper_figures", threads=False)

from tpjb.stages.figures import paper_figures  # noqa: E402

p, inp = snakemake.params, snakemake.input
mode_shapes = "rotor_file" in inp.keys()
paper_figures(snakemake.output[0], fields=inp.fields, database_file=inp.database,
              surrogate_file=inp.surrogate, rotor=inp.rotor, field_speeds_rpm=p.field_speeds_rpm, fmt=p.fmt,
              dpi=p.dpi, compared_file=inp.compared if "compared" in inp.keys() else None,
              rotor_file=inp.rotor_file if mode_shapes else None,
              sources={b: inp[f"source_{b}"] for b in p.bearing_nodes} if mode_shapes else None,
              bearing_nodes=p.bearing_nodes, reduced=p.reduced, n_modes=p.n_modes)
