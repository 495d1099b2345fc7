"""modal_basis: the pads' pseudo-modal basis (tpjb.pad), to NetCDF."""
import logging

snakemake = globals()["snakemake"]  # injected by the script: directive

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, force=True,
                    format="%(asctime)s %(levelname)s %(name)s: %(message)s")
logging.captureWarnings(True)  # warnings (extrapolation, starvation...) into the rule log

from tpjb import database  # noqa: E402
from tpjb.config import load_bearing  # noqa: E402

bearing = load_bearing(snakemake.input.bearing, mesh=snakemake.params.mesh)
ds = database.modal_dataset(bearing, snakemake.params.modes_per_pad)
logging.getLogger("modal_basis").info("%s: %s", bearing.name, ds.attrs.get("status"))
database.write(ds, snakemake.output[0])
