"""A bearing sweep into a coefficient database, then the compressor's Campbell diagram, critical
speeds, mode shapes and unbalance response on the stored coefficients.

Run from the repository root::

    python docs/examples/sweep_to_rotor.py results/example            # paper mesh, about a minute
    python docs/examples/sweep_to_rotor.py results/example --coarse   # a 20 x 6 mesh (the docs test)
"""

import argparse
from pathlib import Path

import numpy as np

from tpjb.cli import main as tpjb
from tpjb.config.rotor import load_rotor
from tpjb.plots.rotor import campbell_figure, critical_mode_shapes_figure, unbalance_figure
from tpjb.rotor import RotorSystem, Support
from tpjb.rotor.modal import API_MAX_DAMPING_RATIO, campbell
from tpjb.rotor.sources import model_from_file
from tpjb.rotor.unbalance import api617, unbalance_response

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("out", type=Path, help="directory for the database and the figures")
parser.add_argument("--coarse", action="store_true", help="20 x 6 film elements per half pad")
args = parser.parse_args()
mesh = ["--mesh-circumferential", "20", "--mesh-axial", "6"] if args.coarse else []

# 1. the bearing over speed x injection pressure (the same as `tpjb sweep ...` in a shell); a rerun
#    reuses the stored points
db = args.out / "bearing.nc"
rc = tpjb(["-q", "sweep", "config/bearings/cerda-varela-santos-2012.yaml", "--speeds-rpm", "3000:12000:1500",
           "--p-inj-bar", "0,20", "--load-n", "1918", "--viscosity-pa-s", "0.0198", *mesh,
           "--out", str(db), "--csv", str(args.out / "bearing.csv")])
assert rc == 0, "a point did not converge: see the CSV's converged column"

# 2. the rotor on the stored coefficients (both bearings from the one database)
rf = load_rotor("config/rotors/compressor-391kg.yaml")
stored = model_from_file(db)
supports = [Support(s.node, stored if s.carries_load else s.model, s.name, s.carries_load)
            for s in rf.supports()]
system = RotorSystem(rf.rotor, supports, zeta=rf.damping_ratio)

step = 1000.0 if args.coarse else 250.0                  # rotor speed steps [rpm]
speeds = np.arange(3000.0, 12001.0, step)
cm = campbell(system, speeds, p_inj_bar=20.0, n_modes=6)
crit = cm.critical_speeds_rpm(max_damping_ratio=API_MAX_DAMPING_RATIO)
print("critical speeds at 20 bar [rpm]:", [round(n) for _, n in crit])
campbell_figure(cm, args.out / "campbell.png", rf.speed_range_rpm)
critical_mode_shapes_figure(system, cm, 20.0, args.out / "mode_shapes.png")

# 3. the unbalance response (Bode plot with the API 617 figures) at the probe node
case = rf.case(rf.unbalance[0].name)
resp = unbalance_response(system, np.arange(3000.0, 12001.0, step / 5), case, rf.probe_node or 1,
                          p_inj_bar=20.0)
rep = api617(resp, rf.speed_range_rpm)
print(f"peak {rep.max_amplitude_um_pkpk:.1f} um pk-pk, API limit {rep.limit_um_pkpk:.1f} um,"
      f" passes: {rep.passes}")
unbalance_figure(resp, rep, args.out / "unbalance.png", rf.speed_range_rpm)
print("figures in", args.out)
