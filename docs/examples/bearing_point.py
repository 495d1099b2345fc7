"""One operating point of the paper's bearing: equilibrium, film, coefficients, warnings.

Run from the repository root::

    python docs/examples/bearing_point.py            # the bearing file's own mesh
    python docs/examples/bearing_point.py --coarse   # a 20 x 6 mesh, a quick look (the docs test)
"""

import argparse
import math

from tpjb.bearing.solve import solve_point
from tpjb.config import load_bearing

args = argparse.ArgumentParser(description=__doc__.splitlines()[0])
args.add_argument("--coarse", action="store_true", help="20 x 6 film elements per half pad")
coarse = args.parse_args().coarse

bearing = load_bearing("config/bearings/cerda-varela-santos-2012.yaml",
                       mesh={"circumferential": 20, "axial": 6} if coarse else None)
# 9000 rpm, 1918 N downwards (load angle 270 deg), 20 bar injection, constant 0.014 Pa s
r = solve_point(bearing, speed_rpm=9000, load_n=1918, p_inj_bar=20, viscosity_pa_s=0.014)
assert r.converged, r.message

print(f"eccentricity {r.eccentricity_ratio:.3f}, attitude {r.attitude_angle_deg:.1f} deg")
print(f"h_min {r.h_min * 1e6:.1f} um, p_max {r.p_max / 1e6:.2f} MPa, power loss {r.power_loss:.0f} W")
print(f"injected flow {r.flow_injected * 6e4:.3f} L/min, side flow {r.flow_side * 6e4:.3f} L/min")

K, C = r.reduced()                   # synchronously reduced 2x2 sets [N/m], [N s/m] (f = -K q - C dq/dt)
print("K_reduced [MN/m]:", (K / 1e6).round(2).tolist())
print("C_reduced [kN s/m]:", (C / 1e3).round(2).tolist())
# the full sets over journal and pad coordinates, for a rotor model that keeps the pads
print("full set over", r.coefficients.dofs, "shape", r.coefficients.K.shape)
K_half, _ = r.reduced(0.5 * 9000 * 2 * math.pi / 60)   # reduced at a whirl of half the running speed
print("K_yy at half-speed whirl [MN/m]:", round(K_half[1, 1] / 1e6, 2))
print("warnings:", r.warnings or "none")
