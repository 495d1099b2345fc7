"""passive_bearing: the bearing file without injection holes (the passive baseline)."""

from tpjb.pipeline_job import start_job

snakemake = globals()["snakemake"]  # injected by the script: directive
log = start_job(snakemake, "passive_bearing", threads=False)

from tpjb.baseline import write_passive_bearing  # noqa: E402

data = write_passive_bearing(snakemake.input.bearing, snakemake.output[0])
log.info("%s: %s without its injection block", snakemake.output[0],
                                          data["name"])
