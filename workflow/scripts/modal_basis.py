"""modal_basis: the pads' pseudo-modal basis (tpjb.pad) on the mesh stage's film mesh, to NetCDF."""

from tpjb.pipeline_job import start_job

snakemake = globals()["snakemake"]  # injected by the script: directive
log = start_job(snakemake, "modal_basis", threads=False)

from tpjb import database  # noqa: E402
from tpjb.config import load_bearing  # noqa: E402

bearing = load_bearing(snakemake.input.bearing, mesh=snakemake.params.mesh)
ds = database.modal_dataset(bearing, snakemake.params.modes_per_pad, mesh_file=snakemake.input.mesh)
log.info("%s: %s", bearing.name, ds.attrs.get("status"))
database.write(ds, snakemake.output[0])
