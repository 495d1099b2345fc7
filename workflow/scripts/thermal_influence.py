"""thermal_influence: the pad's thermal influence map (tpjb.pad.thermal.ThermalInfluence), to NetCDF."""

from tpjb.pipeline_job import start_job

snakemake = globals()["snakemake"]  # injected by the script: directive
log = start_job(snakemake, "thermal_influence")

from tpjb import database  # noqa: E402
from tpjb.config import load_bearing  # noqa: E402

bearing = load_bearing(snakemake.input.bearing, mesh=snakemake.params.mesh)
ds = database.thermal_influence_dataset(bearing)
log.info("%s: %d film nodes, built in %s s (%s s CPU)", bearing.name, ds.sizes["film_node"],
         ds.attrs["build_time_s"], ds.attrs["build_cpu_s"])
database.write(ds, snakemake.output[0])
