"""rotor_modes_compared: the mode approaching instability and the mode the unbalance excites, found in
every case by shape (MAC against the passive baseline at the same speed): damping ratio against speed."""

from tpjb.pipeline_job import start_job

snakemake = globals()["snakemake"]  # injected by the script: directive
log = start_job(snakemake, "rotor_modes_compared", threads=False)

import numpy as np  # noqa: E402
import xarray as xr  # noqa: E402

from tpjb import export  # noqa: E402
from tpjb.baseline import PASSIVE, case_label  # noqa: E402
from tpjb.io.atomic import atomic_path  # noqa: E402
from tpjb.plots.active import modes_compared_figure  # noqa: E402
from tpjb.rotor.studies import compare_modes  # noqa: E402

p = snakemake.params
cases = {}
rf = None
if p.passive:
    passive = export.load_sources({b: snakemake.input[f"passive_{b}"] for b in p.bearing_nodes})
    rf, s0 = export.rotor_system(snakemake.input.rotor, passive, p.bearing_nodes, 0.0, reduced=p.reduced)
    cases[PASSIVE] = (s0, 0.0)
main = export.load_sources({b: snakemake.input[b] for b in p.bearing_nodes})
for pb in p.pressures_bar:
    rf, sys_p = export.rotor_system(snakemake.input.rotor, main, p.bearing_nodes, pb, reduced=p.reduced)
    cases[case_label(pb)] = (sys_p, pb)
reference = next(iter(cases))
with xr.open_dataset(snakemake.input.onset) as om:
    row = om["onset_speed_rpm"].sel(case=reference).values
    q = om["cross_coupling_n_m"].values
    finite = np.flatnonzero(np.isfinite(row) & (q > 0))
    q_ref = float(q[finite[0]] if finite.size else q.max())      # the least Q with an onset in range
    s_on = float(row[finite[0]]) if finite.size else float(om["speed_rpm"].values[-1])
case = p.case or rf.unbalance[0].name
sp = p.speeds
speeds = np.linspace(sp["start"], sp["stop"], sp["num"])
ds = compare_modes(cases, reference, speeds, unbalances=rf.case(case), nodes=p.nodes, q_ref_n_m=q_ref,
                   onset_speed_rpm=s_on, n_modes=p.n_modes)
ds.attrs.update({"operating_speed_min_rpm": float(rf.speed_range_rpm[0]),
                 "operating_speed_max_rpm": float(rf.speed_range_rpm[1]), "unbalance_case": case,
                 "rotor_file": snakemake.input.rotor, "coefficients": p.coefficients})
for kind in ds["kind"].values:
    for c in ds["case"].values:
        r = ds.sel(kind=kind, case=c)
        log.info("%s, %s: damping ratio %s, MAC min %.3f", kind, c, np.round(r["damping_ratio"].values, 4),
                 float(np.nanmin(r["mac"].values)) if np.isfinite(r["mac"].values).any() else float("nan"))
export.write_dataset(ds, snakemake.output.nc)
with atomic_path(snakemake.output.fig) as tmp:
    modes_compared_figure(ds, rf.speed_range_rpm).savefig(tmp, dpi=120)
