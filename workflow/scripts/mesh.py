"""mesh: the film mesh of one pad of the bearing, to NetCDF."""

from tpjb.pipeline_job import start_job

snakemake = globals()["snakemake"]  # injected by the script: directive
log = start_job(snakemake, "mesh", threads=False)

from tpjb import database  # noqa: E402
from tpjb.config import load_bearing  # noqa: E402

bearing = load_bearing(snakemake.input.bearing, mesh=snakemake.params.mesh)
ds = database.film_mesh_dataset(bearing)
log.info("%s: %d elements, %d nodes", bearing.name, ds.attrs["n_elements"],
                               ds.attrs["n_nodes"])
database.write(ds, snakemake.output[0])
