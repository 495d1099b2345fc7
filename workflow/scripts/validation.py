"""validation: every literature dataset against tpjb (tpjb.validation.compare), figures and error tables."""

from tpjb.pipeline_job import start_job

snakemake = globals()["snakemake"]  # injected by the script: directive
log = start_job(snakemake, "validation", threads=False)

from tpjb.report.literature import literature_summary  # noqa: E402

literature_summary(snakemake.input.datasets, snakemake.output.figdir, snakemake.params.fmt,
                   snakemake.output.table, snakemake.output.markdown)
