"""Continuation benchmark: a 13-speed isothermal chain on the paper's bearing (3000–12000 rpm in
750 rpm steps, 1918 N, 0.014 Pa s, rigid pads), open holes at 0 bar and the passive bearing.

Prints the CPU time of the chain (its first point solved from scratch, the 12 others continued) and
of one point solved from scratch for comparison, the Newton iterations per point, the largest
deviation of K, C (relative to the direct terms) and h_min from the cubic in log speed through two
neighbours on each side (up to the first reported branch switch), and the notes. With ``--independent``
it also solves every speed from scratch and prints how far those points lie from the chain (the
largest K, C and h_min difference, and at how many the from-scratch K lies within 1 % of the chain's
direct terms). One core (OPENBLAS_NUM_THREADS=1 is set before numpy loads); the model
build is done before the clock starts.

    python benchmarks/bench_continuation.py [--independent]
"""

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import dataclasses  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

from tpjb.bearing.continuation import curve_deviation, speed_sweep  # noqa: E402
from tpjb.bearing.solve import bearing_model, solve_point  # noqa: E402
from tpjb.config import load_bearing  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
SPEEDS = np.arange(3000, 12001, 750)


def independent(bearing, chain) -> str:
    """From-scratch solves at the chain's speeds, against the chain's points."""
    worst = {"K": 0.0, "C": 0.0, "h_min": 0.0}
    same = 0
    for n, rc in zip(SPEEDS, chain, strict=True):
        r = solve_point(bearing, speed_rpm=float(n), load_n=1918, viscosity_pa_s=0.014)
        (Kc, Cc), (K, C) = rc.reduced(), r.reduced()
        dK = float(np.max(np.abs(K - Kc) / np.abs(np.diag(Kc))[:, None]))
        worst["K"] = max(worst["K"], dK)
        worst["C"] = max(worst["C"], float(np.max(np.abs(C - Cc) / np.abs(np.diag(Cc))[:, None])))
        worst["h_min"] = max(worst["h_min"], abs(r.h_min - rc.h_min) / rc.h_min)
        same += int(dK <= 0.01)
    return (f"    independent solves vs the chain: K {worst['K']:.2e}  C {worst['C']:.2e}  "
            f"h_min {worst['h_min']:.2e}; K within 1 % of the chain at {same}/{SPEEDS.size}")


def main() -> None:
    paper = load_bearing(ROOT / "config/bearings/cerda-varela-santos-2012.yaml")
    for label, bearing in (("open holes, 0 bar", paper),
                           ("passive (no holes)", dataclasses.replace(paper, injection=None))):
        bearing_model(bearing, "fine")
        bearing_model(bearing, "coarse")
        c0 = time.process_time()
        solve_point(bearing, speed_rpm=float(SPEEDS[0]), load_n=1918, viscosity_pa_s=0.014)
        c1 = time.process_time()
        rs = speed_sweep(bearing, SPEEDS, load_n=1918, viscosity_pa_s=0.014)
        c2 = time.process_time()
        ends = [int(SPEEDS[i]) for i, r in enumerate(rs) if r.warnings]
        n = SPEEDS.size if not ends else int(np.searchsorted(SPEEDS, ends[0]))
        dev = curve_deviation(rs[:n], SPEEDS[:n])
        print(f"{label}: chain of {SPEEDS.size} speeds {c2 - c1:.3f} s CPU (one point from scratch: "
              f"{c1 - c0:.3f} s); iterations "
              f"{[r.iterations for r in rs]}; converged {sum(r.converged for r in rs)}/{len(rs)}")
        print(f"    smoothness up to {SPEEDS[n - 1]} rpm: K {dev['K']:.2e}  C {dev['C']:.2e}  "
              f"h_min {dev['h_min']:.2e}; notes at {ends or 'none'}")
        for i, r in enumerate(rs):
            for w in r.warnings:
                print(f"    {int(SPEEDS[i])} rpm: {w}")
        if "--independent" in sys.argv[1:]:
            print(independent(bearing, rs))


if __name__ == "__main__":
    main()
