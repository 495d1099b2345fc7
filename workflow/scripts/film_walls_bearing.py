"""film_walls_bearing: the bearing file with another film wall model (grid.compare_film_walls)."""

from tpjb.pipeline_job import start_job

snakemake = globals()["snakemake"]  # injected by the script: directive
log = start_job(snakemake, "film_walls_bearing", threads=False)

from tpjb.baseline import write_film_walls_bearing  # noqa: E402

data = write_film_walls_bearing(snakemake.input.bearing, snakemake.output[0], snakemake.params.film_walls)
log.info("%s: %s with thermal.film_walls %s", snakemake.output[0], data["name"], snakemake.params.film_walls)
