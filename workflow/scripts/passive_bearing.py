"""passive_bearing: the bearing file without injection holes (the passive baseline)."""
import logging

snakemake = globals()["snakemake"]  # injected by the script: directive

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, force=True,
                    format="%(asctime)s %(levelname)s %(name)s: %(message)s")

from tpjb.baseline import write_passive_bearing  # noqa: E402

data = write_passive_bearing(snakemake.input.bearing, snakemake.output[0])
logging.getLogger("passive_bearing").info("%s: %s without its injection block", snakemake.output[0],
                                          data["name"])
