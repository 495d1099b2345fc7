"""rotor_mode_shapes: the rotor's mode shapes at the critical speeds of its Campbell diagram."""
import logging

import numpy as np

snakemake = globals()["snakemake"]  # injected by the script: directive

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, force=True,
                    format="%(asctime)s %(levelname)s %(name)s: %(message)s")
logging.captureWarnings(True)  # warnings (extrapolation, starvation...) into the rule log

from tpjb import database, export  # noqa: E402
from tpjb.plots.rotor import speeds_mode_shapes_figure  # noqa: E402

p = snakemake.params
sources = export.load_sources({b: snakemake.input[b] for b in p.bearing_nodes})
rf, system = export.rotor_system(snakemake.input.rotor, sources, p.bearing_nodes, p.p_inj_bar,
                                 reduced=p.reduced)
camp = database.read(snakemake.input.campbell)
speeds = [float(s) for s in np.atleast_1d(camp.attrs.get("critical_speeds_rpm", []))]
logging.getLogger("rotor_mode_shapes").info("critical speeds at %g bar: %s rpm", p.p_inj_bar, speeds)
speeds_mode_shapes_figure(system, speeds, p.p_inj_bar, snakemake.output[0], reduced=p.reduced,
                          n_modes=p.n_modes + 4,
                          title=f"Mode shapes at the critical speeds, {p.p_inj_bar:g} bar ({p.coefficients})")
