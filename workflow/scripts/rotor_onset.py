"""rotor_onset: instability onset speed against destabilising cross-coupling for every case (onset map)."""

from tpjb.pipeline_job import start_job

snakemake = globals()["snakemake"]  # injected by the script: directive
log = start_job(snakemake, "rotor_onset", threads=False)

import numpy as np  # noqa: E402

from tpjb import export  # noqa: E402
from tpjb.baseline import PASSIVE, case_label  # noqa: E402
from tpjb.io.atomic import atomic_path  # noqa: E402
from tpjb.plots.active import onset_figure  # noqa: E402
from tpjb.rotor.onset import onset_cross_coupling, onset_map, system_modes, wachel_cross_coupling  # noqa: E402

p = snakemake.params
o = p.onset
speeds = np.linspace(o["speeds_rpm"]["start"], o["speeds_rpm"]["stop"], o["speeds_rpm"]["num"])
cases = [(PASSIVE, {b: snakemake.input[f"passive_{b}"] for b in p.bearing_nodes}, 0.0)] if p.passive else []
cases += [(case_label(pb), {b: snakemake.input[b] for b in p.bearing_nodes}, pb) for pb in p.pressures_bar]

rf = None
q_a = float("nan")
maps, q0 = {}, {}
for name, files, pb in cases:
    rf, system = export.rotor_system(snakemake.input.rotor, export.load_sources(files), p.bearing_nodes, pb,
                                     reduced=p.reduced)
    n_max = float(rf.speed_range_rpm[1])
    if o["stages"] and not np.isfinite(q_a):
        st = o["stages"]
        q_a = float(np.sum(wachel_cross_coupling(np.asarray(st["power_kw"], float) * 1e3,
                                                 np.asarray(st["impeller_diameter_mm"], float) * 1e-3,
                                                 np.asarray(st["discharge_width_mm"], float) * 1e-3, n_max,
                                                 st.get("density_ratio"))))
    qs = np.asarray(o["cross_coupling_n_m"], float)
    if np.isfinite(q_a):
        qs = np.concatenate([qs, [q_a, 10 * q_a]])
    qs = np.unique(qs)
    modes = system_modes(system, o["nodes"], pb, n_modes=p.n_modes, reduced=p.reduced)
    maps[name] = onset_map(modes, speeds, qs, refine=False, check=False)
    q0[name] = onset_cross_coupling(modes, n_max, qs)
    log.info("%s: onset speeds %s rpm at Q %s N/m; Q0 at %g rpm = %.4g N/m", name,
             np.round(maps[name].onset_speed_rpm, 1), qs, n_max, q0[name])

ds = export.onset_dataset(maps, q0, {"rotor_file": snakemake.input.rotor, "coefficients": p.coefficients,
                                     "cross_coupling_nodes": ", ".join(str(n) for n in o["nodes"]),
                                     "max_continuous_speed_rpm": float(rf.speed_range_rpm[1]),
                                     "wachel_q_a_n_m": q_a,
                                     "refinement": "log decrement interpolated linearly between speeds"})
for c, m in zip(ds["case"].values, ds["monotone"].values, strict=True):
    if not m:
        log.warning("%s: the onset speed rises with cross-coupling somewhere (see onset_speed_rpm)", c)
export.write_dataset(ds, snakemake.output.nc)
with atomic_path(snakemake.output.fig) as tmp:
    onset_figure(ds, rf.speed_range_rpm).savefig(tmp, dpi=120)
