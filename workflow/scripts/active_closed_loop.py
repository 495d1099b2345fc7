"""active_closed_loop: fixed bias pressure against each controller's closed loop, per speed."""

from tpjb.pipeline_job import start_job

snakemake = globals()["snakemake"]  # injected by the script: directive
log = start_job(snakemake, "active_closed_loop")

import numpy as np  # noqa: E402

from tpjb import export  # noqa: E402
from tpjb.config import load_bearing  # noqa: E402
from tpjb.config.controller import load_controller  # noqa: E402
from tpjb.config.rotor import load_rotor  # noqa: E402
from tpjb.io.atomic import atomic_path  # noqa: E402
from tpjb.plots.active import closed_loop_figure  # noqa: E402
from tpjb.rotor import RotorSystem  # noqa: E402
from tpjb.rotor.studies import closed_loop_study  # noqa: E402

p = snakemake.params
rf = load_rotor(snakemake.input.rotor)
mesh = p.mesh or None
sups = rf.supports(bearing_loader=lambda f: load_bearing(f, mesh=mesh), physics="isothermal",
                   modes_per_pad=1, cavitation=p.cavitation)
system = RotorSystem(rf.rotor, sups, zeta=rf.damping_ratio)
controllers = [load_controller(f) for f in snakemake.input.controllers]
sp = p.speeds
speeds = np.linspace(sp["start"], sp["stop"], sp["num"])
case = p.case or rf.unbalance[0].name
ds = closed_loop_study(system, controllers, speeds, unbalances=rf.case(case), probe_node=p.probe_node,
                       nodes=p.nodes, q0_speed_rpm=float(rf.speed_range_rpm[1]),
                       q_grid_n_m=np.unique(np.asarray(p.q_grid, float)), n_modes=p.n_modes)
ds.attrs.update({"rotor_file": snakemake.input.rotor, "unbalance_case": case,
                 "operating_speed_min_rpm": float(rf.speed_range_rpm[0]),
                 "operating_speed_max_rpm": float(rf.speed_range_rpm[1]),
                 "bearings": "rotor file's bearing files solved isothermally at mu(T_supply), rigid pads",
                 "controller_files": ", ".join(snakemake.input.controllers)})
for loop in ds["loop"].values:
    r = ds.sel(loop=loop)
    log.info("%s: least log decrement %s, amplitude %s um, Q0 %.4g N/m", loop,
             np.round(r["least_log_decrement"].values, 4), np.round(r["amplitude_um"].values, 2),
             float(r["q0_n_m"]))
export.write_dataset(ds, snakemake.output.nc)
with atomic_path(snakemake.output.fig) as tmp:
    closed_loop_figure(ds, rf.speed_range_rpm).savefig(tmp, dpi=120)
