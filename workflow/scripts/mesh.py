"""mesh: the film mesh of one pad of the bearing, to NetCDF."""
import logging

snakemake = globals()["snakemake"]  # injected by the script: directive

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, force=True,
                    format="%(asctime)s %(levelname)s %(name)s: %(message)s")
logging.captureWarnings(True)  # warnings (extrapolation, starvation...) into the rule log

from tpjb import database  # noqa: E402
from tpjb.config import load_bearing  # noqa: E402

bearing = load_bearing(snakemake.input.bearing, mesh=snakemake.params.mesh)
ds = database.film_mesh_dataset(bearing)
logging.getLogger("mesh").info("%s: %d elements, %d nodes", bearing.name, ds.attrs["n_elements"],
                               ds.attrs["n_nodes"])
database.write(ds, snakemake.output[0])
