"""report: results/report.md linking every figure and table, with a short reading of each."""
from pathlib import Path

from tpjb.pipeline_job import start_job

snakemake = globals()["snakemake"]  # injected by the script: directive
log = start_job(snakemake, "report", threads=False)

from tpjb.io.atomic import write_text_atomic  # noqa: E402
from tpjb.report.pipeline import ReportInputs, pipeline_report  # noqa: E402

inp = snakemake.input
inputs = ReportInputs(results=Path(snakemake.params.results), config=snakemake.params.config, loads=inp.loads,
                      databases=list(inp.databases), validations=list(inp.validations), figures=inp.figures,
                      literature=inp.literature, rotor=list(inp.rotor), passive=list(inp.passive),
                      active=list(inp.active))
write_text_atomic(snakemake.output[0], pipeline_report(inputs))
