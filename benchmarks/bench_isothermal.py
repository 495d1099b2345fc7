"""Isothermal benchmark: the paper's bearing (paper-size mesh), rigid pads, 1918 N.

Median wall time of equilibrium + full dynamic coefficients over 5 runs at 4500 and 9000 rpm,
0 and 40 bar, one core (OPENBLAS_NUM_THREADS=1 is set before numpy loads). The CPU time of the
process is printed beside the wall time: on a shared machine it is the better measure of the code's
own cost. The model build (mesh, quadrature, hole integrals) is done once per bearing and reported
separately.

    python benchmarks/bench_isothermal.py
"""

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import statistics  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

from tpjb.bearing.solve import bearing_model, solve_point  # noqa: E402
from tpjb.config import load_bearing  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    bearing = load_bearing(ROOT / "config/bearings/cerda-varela-santos-2012.yaml")
    t = time.perf_counter()
    fine = bearing_model(bearing, "fine")
    bearing_model(bearing, "coarse")
    build = time.perf_counter() - t
    print(f"mesh: {fine.mesh.n_elements} Q8 elements x {bearing.pads.count} pads, "
          f"{fine.reynolds.band.n} unknowns; model build {build:.3f} s (once per bearing)")
    print(f"{'rpm':>6} {'bar':>5} {'median s':>9} {'min s':>7} {'cpu s':>7} {'iter':>5} {'ecc':>7} "
          f"{'h_min um':>9} {'Kyy MN/m':>9} {'Cyy kNs/m':>10}")
    for rpm in (4500, 9000):
        for p in (0.0, 40.0):
            times, cpu = [], []
            for _ in range(5):
                c0 = time.process_time()
                r = solve_point(bearing, speed_rpm=rpm, load_n=1918, p_inj_bar=p, viscosity_pa_s=0.014)
                cpu.append(time.process_time() - c0)
                times.append(r.wall_time)
            K, C = r.reduced()
            print(f"{rpm:6d} {p:5.0f} {statistics.median(times):9.3f} {min(times):7.3f} "
                  f"{statistics.median(cpu):7.3f} {r.iterations:5d} "
                  f"{r.eccentricity_ratio:7.4f} {r.h_min * 1e6:9.2f} {K[1, 1] / 1e6:9.2f} "
                  f"{C[1, 1] / 1e3:10.2f}" + ("" if r.converged else "  NOT CONVERGED"))


if __name__ == "__main__":
    main()
