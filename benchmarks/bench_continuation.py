"""Continuation benchmark: a 13-speed chain on the paper's bearing (3000–12000 rpm in 750 rpm
steps, 1918 N). Default: isothermal (0.014 Pa s, rigid pads), open holes at 0 bar and the passive
bearing; ``--physics ethd``: ETHD (the bearing file's film model, two coordinates per pad) at 0, 20
and 40 bar (``--pressures 0,20``), see :func:`ethd_chains`.

Prints the CPU time of the chain (its first point solved from scratch, the 12 others continued) and
of one point solved from scratch for comparison, the Newton iterations per point, the largest
deviation of K, C (relative to the direct terms) and h_min from the cubic in log speed through two
neighbours on each side (up to the first reported branch switch), and the notes. With ``--independent``
it also solves every speed from scratch and prints how far those points lie from the chain (the
largest K, C and h_min difference, and at how many the from-scratch K lies within 1 % of the chain's
direct terms). One core (OPENBLAS_NUM_THREADS=1 is set before numpy loads); the model
build is done before the clock starts.

    python benchmarks/bench_continuation.py [--independent]
    python benchmarks/bench_continuation.py --physics ethd [--pressures 0,20,40] [--independent]
                                            [--no-thermal-predictor]
"""

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import argparse  # noqa: E402
import dataclasses  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

import tpjb.bearing.continuation as continuation  # noqa: E402
from tpjb.bearing.continuation import curve_deviation, curve_deviation_absolute, speed_sweep  # noqa: E402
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


def isothermal_chains(with_independent: bool) -> None:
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
        if with_independent:
            print(independent(bearing, rs))


class _Solves:
    """Every solve the chain makes (trial steps included): speed, CPU seconds, outer iterations."""

    def __init__(self) -> None:
        self.calls: list[tuple[float, float, int]] = []
        self._solve = continuation.solve_point

    def __call__(self, *args, **kwargs):
        c0 = time.process_time()
        r = self._solve(*args, **kwargs)
        self.calls.append((float(kwargs["speed_rpm"]), time.process_time() - c0, int(r.iterations)))
        return r


def ethd_chains(pressures: list[float], with_independent: bool, thermal_predictor: bool) -> None:
    """ETHD speed chains at each injection pressure: the CPU seconds and outer iterations per
    continued point (every solve of its interval: trial steps, halvings), the smoothness (the
    largest deviation from the cubic in log speed through two neighbours on each side: K, C
    relative to the direct terms, h_min in µm, T_max and T_mean in K) and the notes; with
    ``--independent`` every speed solved from scratch too, and the largest chain − scratch
    differences."""
    paper = load_bearing(ROOT / "config/bearings/cerda-varela-santos-2012.yaml")
    c0 = time.process_time()
    solve_point(paper, speed_rpm=9000.0, load_n=1918, p_inj_bar=20.0, physics="ethd")   # model build
    print(f"ETHD ({paper.thermal.film_walls} film walls), start-up and one point: "
          f"{time.process_time() - c0:.1f} s CPU; thermal predictor {'on' if thermal_predictor else 'off'}")
    for p in pressures:
        spy = _Solves()
        continuation.solve_point = spy
        try:
            c1 = time.process_time()
            rs = speed_sweep(paper, SPEEDS, load_n=1918, p_inj_bar=p, physics="ethd",
                             thermal_predictor=thermal_predictor)
            total = time.process_time() - c1
        finally:
            continuation.solve_point = spy._solve
        first = spy.calls[0]
        rest = spy.calls[1:]
        n_cont = SPEEDS.size - 1
        print(f"{p:g} bar: {total:.1f} s CPU for {SPEEDS.size} points; first (from scratch) "
              f"{first[1]:.2f} s, {first[2]} outer iterations; continued: "
              f"{sum(c[1] for c in rest) / n_cont:.2f} s CPU and {sum(c[2] for c in rest) / n_cont:.2f} "
              f"outer iterations per point ({len(rest)} solves for {n_cont} points); "
              f"converged {sum(r.converged for r in rs)}/{len(rs)}")
        print(f"    outer iterations per point {[r.iterations for r in rs]}")
        for line in _segments(rs):
            print(line)
        for i, r in enumerate(rs):
            for w in r.warnings:
                print(f"    {int(SPEEDS[i])} rpm: {w}")
        if with_independent:
            print(independent_ethd(paper, rs, p))


def _segments(rs) -> list[str]:
    """The smoothness of each stretch of the chain between reported branch switches or folds (the
    cubic needs five points; shorter stretches are only listed), one line each."""
    ends = [i for i, r in enumerate(rs) if any(w.startswith(("branch switch", "fold")) for w in r.warnings)]
    bounds = [0, *ends, len(rs)]
    lines = []
    for lo, hi in zip(bounds[:-1], bounds[1:], strict=True):
        seg, sp = rs[lo:hi], SPEEDS[lo:hi]
        where = f"{sp[0]}–{sp[-1]} rpm, unloaded pads {sorted({tuple(r.unloaded_pads) for r in seg})}"
        if len(seg) < 5:
            lines.append(f"    {where}: {len(seg)} point(s), too few for the cubic")
            continue
        dev, ab = curve_deviation(seg, sp), curve_deviation_absolute(seg, sp)
        lines.append(f"    smoothness {where}: K {dev['K']:.2e}  C {dev['C']:.2e}  "
                     f"h_min {ab['h_min_m'] * 1e6:.3f} µm  T_max {ab['T_max_k']:.3f} K  "
                     f"T_mean {ab['T_mean_k']:.3f} K")
    return lines


def independent_ethd(bearing, chain, p: float) -> str:
    """From-scratch ETHD solves at the chain's speeds, against the chain's points."""
    worst = dict.fromkeys(("K", "C", "h_min", "T_max", "T_mean"), 0.0)
    cpu, its = 0.0, 0
    for n, rc in zip(SPEEDS, chain, strict=True):
        c0 = time.process_time()
        r = solve_point(bearing, speed_rpm=float(n), load_n=1918, p_inj_bar=p, physics="ethd")
        cpu += time.process_time() - c0
        its += r.iterations
        (Kc, Cc), (K, C) = rc.reduced(), r.reduced()
        worst["K"] = max(worst["K"], float(np.max(np.abs(K - Kc) / np.abs(np.diag(Kc))[:, None])))
        worst["C"] = max(worst["C"], float(np.max(np.abs(C - Cc) / np.abs(np.diag(Cc))[:, None])))
        worst["h_min"] = max(worst["h_min"], abs(r.h_min - rc.h_min))
        worst["T_max"] = max(worst["T_max"], abs(r.T_max_c - rc.T_max_c))
        worst["T_mean"] = max(worst["T_mean"], abs(r.T_mean_c - rc.T_mean_c))
    return (f"    from scratch: {cpu / SPEEDS.size:.2f} s CPU and {its / SPEEDS.size:.2f} outer iterations "
            f"per point; chain − scratch: K {worst['K']:.2e}  C {worst['C']:.2e}  "
            f"h_min {worst['h_min'] * 1e6:.4f} µm  T_max {worst['T_max']:.4f} K  "
            f"T_mean {worst['T_mean']:.4f} K")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--physics", choices=("isothermal", "ethd"), default="isothermal")
    ap.add_argument("--pressures", default="0,20,40",
                    help="ETHD: injection pressures [bar], comma-separated")
    ap.add_argument("--independent", action="store_true", help="also solve every speed from scratch")
    ap.add_argument("--no-thermal-predictor", action="store_true",
                    help="ETHD: start each point from its neighbour's temperatures, not extrapolated ones")
    args = ap.parse_args()
    if args.physics == "isothermal":
        isothermal_chains(args.independent)
        return
    try:
        pressures = [float(v) for v in args.pressures.split(",")]
    except ValueError:
        pressures = []
    if not pressures or any(not np.isfinite(v) or v < 0.0 for v in pressures):
        print(f"--pressures: '{args.pressures}' must be comma-separated injection pressures >= 0 bar",
              file=sys.stderr)
        raise SystemExit(2)
    ethd_chains(pressures, args.independent, not args.no_thermal_predictor)


if __name__ == "__main__":
    main()
