"""rotor_unbalance: unbalance response at the probe node for each case, API 617 figures."""
import logging

from tpjb.pipeline_job import start_job

snakemake = globals()["snakemake"]  # injected by the script: directive
log = start_job(snakemake, "rotor_unbalance", threads=False)

import numpy as np  # noqa: E402

from tpjb import export, rotor  # noqa: E402
from tpjb.baseline import case_label  # noqa: E402
from tpjb.io.atomic import atomic_path  # noqa: E402
from tpjb.plots import paper  # noqa: E402

p = snakemake.params
case = getattr(p, "case", None) or case_label(p.p_inj_bar)   # "passive" (no holes) or "<p> bar"
sources = export.load_sources({b: snakemake.input[b] for b in p.bearing_nodes})
rf, system = export.rotor_system(snakemake.input.rotor, sources, p.bearing_nodes, p.p_inj_bar,
                                 reduced=p.reduced)
speeds = np.linspace(p.speeds["start"], p.speeds["stop"], p.speeds["num"])
cases = p.cases or sorted({u.name for u in rf.unbalance})
responses = {c: rotor.unbalance_response(system, speeds, rf.case(c), p.probe_node, p.p_inj_bar,
                                         reduced=p.reduced) for c in cases}
reports = {c: rotor.api617(r, rf.speed_range_rpm) for c, r in responses.items()}
for c, r in reports.items():
    logging.info("%s: criticals %s rpm, AF %s, max amplitude %.2f um (limit %.2f), passes %s", c,
                 r.critical_speeds_rpm, r.amplification_factors, r.max_amplitude_um_pkpk, r.limit_um_pkpk,
                 r.passes)
ds = export.unbalance_dataset(responses, reports, p.p_inj_bar,
                              {"rotor_file": snakemake.input.rotor, "coefficients": p.coefficients,
                              "bearing_case": case})
export.write_dataset(ds, snakemake.output.nc)
with atomic_path(snakemake.output.fig) as tmp:
    paper.unbalance_figure([ds], rf.speed_range_rpm).savefig(tmp)
