"""rotor_case_figures: Figs 9 and 10 with every case labelled (passive, 0 bar with open holes, pressures)."""

from tpjb.pipeline_job import start_job

snakemake = globals()["snakemake"]  # injected by the script: directive
log = start_job(snakemake, "rotor_case_figures", threads=False)

from tpjb import database  # noqa: E402
from tpjb.config.rotor import load_rotor  # noqa: E402
from tpjb.io.atomic import atomic_path  # noqa: E402
from tpjb.plots.active import stability_cases_figure, unbalance_cases_figure  # noqa: E402

rng = load_rotor(snakemake.input.rotor).speed_range_rpm
unb = [database.read(f) for f in snakemake.input.unbalance]
stab = [database.read(f) for f in snakemake.input.stability]
with atomic_path(snakemake.output.unbalance) as tmp:
    unbalance_cases_figure(unb, rng).savefig(tmp, dpi=120)
with atomic_path(snakemake.output.stability) as tmp:
    stability_cases_figure(stab, rng).savefig(tmp, dpi=120)
