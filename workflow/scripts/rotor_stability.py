"""rotor_stability: least log decrement against speed and the onset speed at one injection pressure."""

from tpjb.pipeline_job import start_job

snakemake = globals()["snakemake"]  # injected by the script: directive
log = start_job(snakemake, "rotor_stability", threads=False)

import numpy as np  # noqa: E402

from tpjb import export, rotor  # noqa: E402
from tpjb.baseline import case_label  # noqa: E402
from tpjb.plots.rotor import stability_figure  # noqa: E402

p = snakemake.params
case = getattr(p, "case", None) or case_label(p.p_inj_bar)   # "passive" (no holes) or "<p> bar"
sources = export.load_sources({b: snakemake.input[b] for b in p.bearing_nodes})
rf, system = export.rotor_system(snakemake.input.rotor, sources, p.bearing_nodes, p.p_inj_bar,
                                 reduced=p.reduced)
speeds = np.linspace(p.speeds["start"], p.speeds["stop"], p.speeds["num"])
smap = rotor.stability_map(system, speeds, [p.p_inj_bar], n_modes=p.n_modes, reduced=p.reduced)
ds = export.stability_dataset(smap, {"rotor_file": snakemake.input.rotor, "coefficients": p.coefficients,
                                     "bearing_case": case})
export.write_dataset(ds, snakemake.output.nc)
stability_figure(smap, snakemake.output.fig, rf.speed_range_rpm)
