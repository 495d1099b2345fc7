"""thermal_influence: the pad's thermal influence map (tpjb.pad.thermal.ThermalInfluence), to NetCDF."""
import logging
import os

snakemake = globals()["snakemake"]  # injected by the script: directive

for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(var, str(snakemake.threads))
logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, force=True,
                    format="%(asctime)s %(levelname)s %(name)s: %(message)s")
logging.captureWarnings(True)

from tpjb import database  # noqa: E402
from tpjb.config import load_bearing  # noqa: E402

bearing = load_bearing(snakemake.input.bearing, mesh=snakemake.params.mesh)
ds = database.thermal_influence_dataset(bearing)
logging.getLogger("thermal_influence").info("%s: %d film nodes, built in %s s", bearing.name,
                                            ds.sizes["film_node"], ds.attrs["build_time_s"])
database.write(ds, snakemake.output[0])
