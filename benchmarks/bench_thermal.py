"""Thermal benchmark: THD and ETHD points on the paper's bearing, paper-size mesh, 1918 N.

For each physics (``thd``: rigid adiabatic pads; ``ethd``: 2 pad modes, pad conduction, thermal growth)
at 4500 and 9000 rpm and 0 and 40 bar, the median over ``--repeats`` solves of the solve's own wall
time (``BearingResult.wall_time``: the THD/ETHD loop and the coefficients, start-up excluded) and of
the process CPU time (``os.times()``, user + system: on a shared machine the better measure of the
code's cost), the outer THD iterations and the results: T_max, T_mean, h_min, synchronously reduced
K_yy and C_yy. Start-up (film model build; for ETHD also the pad modal basis and the pad
conduction/distortion factorisations) is timed once per bearing and physics and printed separately.
One core: ``OPENBLAS_NUM_THREADS=1`` is set before numpy is imported.

Targets: THD ≤ 2 s and ETHD ≤ 5 s per point on one core.

    python benchmarks/bench_thermal.py                       # the issue's 8 points, 3 repeats
    python benchmarks/bench_thermal.py --pressures 0,20,40 --repeats 1   # also the 20 bar rows
    python benchmarks/bench_thermal.py --mesh 20,6,2 --repeats 1         # coarse test mesh
    python benchmarks/bench_thermal.py --physics ethd --repeats 1      # the default ETHD (cross-film)
    python benchmarks/bench_thermal.py --physics ethd --energy-mesh 50,16,4 --repeats 1   # on the film mesh
    python benchmarks/bench_thermal.py --physics ethd --film-walls adiabatic   # the paper's film
    python benchmarks/bench_thermal.py --physics ethd --film-walls cross_film --cross-film-layers 1 \
        --cross-film-order 3 --pressures 0,20,40 --repeats 1     # one cubic element across the film
    python benchmarks/bench_thermal.py --physics ethd --film-walls adiabatic --influence  # paper's film,
        # with the pad's thermal influence map as the pipeline runs it
"""

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import argparse  # noqa: E402
import json  # noqa: E402
import math  # noqa: E402
import statistics  # noqa: E402
import time  # noqa: E402
import warnings  # noqa: E402
from dataclasses import replace  # noqa: E402
from pathlib import Path  # noqa: E402

from tpjb.bearing.ethd import thermal_growth_model, thermal_influence_for  # noqa: E402
from tpjb.bearing.flexible import pad_basis_for, pad_modes_from_basis  # noqa: E402
from tpjb.bearing.solve import bearing_model, solve_point  # noqa: E402
from tpjb.config import load_bearing  # noqa: E402
from tpjb.film.mixing import StarvationWarning  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
BEARING = ROOT / "config/bearings/cerda-varela-santos-2012.yaml"
LOAD_N = 1918.0
TARGET_S = {"thd": 2.0, "ethd": 5.0}


def _cpu() -> float:
    t = os.times()
    return t.user + t.system


def _solve(bearing, physics: str, rpm: float, p_bar: float, influence=None):
    extra = {"thermal_influence": influence} if physics == "ethd" and influence is not None else {}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", StarvationWarning)
        return solve_point(bearing, speed_rpm=rpm, load_n=LOAD_N, p_inj_bar=p_bar, physics=physics,
                           modes_per_pad=2 if physics == "ethd" else 1, **extra)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--physics", default="thd,ethd")
    ap.add_argument("--speeds-rpm", default="4500,9000")
    ap.add_argument("--pressures", default="0,40", help="injection pressures [bar]")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--mesh", default=None, help="circumferential,axial,radial (default: the file's)")
    ap.add_argument("--json", default=None, help="write the rows to this JSON file")
    ap.add_argument("--film-walls", default=None, choices=["adiabatic", "conductive", "cross_film"],
                    help="thermal.film_walls of the ETHD solves (default: the bearing file's, i.e. "
                         "cross_film; docs/theory/energy.md §10-11)")
    ap.add_argument("--energy-mesh", default=None,
                    help="thermal.energy_mesh as circumferential,axial,radial (default: the bearing "
                         "file's; the film mesh's own counts solve the energy on the film mesh)")
    ap.add_argument("--cross-film-layers", type=int, default=None,
                    help="thermal.cross_film_layers (default: the bearing file's)")
    ap.add_argument("--cross-film-order", type=int, default=None,
                    help="thermal.cross_film_order (default: the bearing file's)")
    ap.add_argument("--influence", action="store_true",
                    help="ETHD with the pad's precomputed thermal influence map, as the pipeline runs "
                         "it (its build time is printed apart)")
    args = ap.parse_args()
    mesh = None
    if args.mesh:
        c, a, r = (int(v) for v in args.mesh.split(","))
        mesh = {"circumferential": c, "axial": a, "radial": r}
    bearing = load_bearing(BEARING, mesh=mesh)
    th = {} if args.film_walls is None else {"film_walls": args.film_walls}
    if args.energy_mesh:
        th["energy_mesh"] = tuple(int(v) for v in args.energy_mesh.split(","))
    if args.cross_film_layers is not None:
        th["cross_film_layers"] = args.cross_film_layers
    if args.cross_film_order is not None:
        th["cross_film_order"] = args.cross_film_order
    bearing = replace(bearing, thermal=replace(bearing.thermal, **th))
    speeds = [float(v) for v in args.speeds_rpm.split(",")]
    pressures = [float(v) for v in args.pressures.split(",")]
    m = bearing.mesh
    print(f"{bearing.name}: mesh {m.circumferential} x {m.axial} Q8 (x {m.radial} Hex20 layers), "
          f"{bearing.pads.count} pads, W = {LOAD_N:g} N; median of {args.repeats} solve(s); one core")
    rows = []
    for physics in args.physics.split(","):
        # start-up, once per bearing and physics: film models; for ETHD the pad modal basis and the
        # pad conduction/distortion factorisations (all cached, so the solves below only reuse them)
        t0, c0 = time.perf_counter(), _cpu()
        modes, influence = None, None
        if physics == "ethd":
            modes = pad_modes_from_basis(bearing, pad_basis_for(bearing, 2), 2)
            if args.influence:
                t1 = time.perf_counter()
                influence = thermal_influence_for(bearing)
                print(f"\nthermal influence map: {time.perf_counter() - t1:.1f} s (once per bearing, "
                      "the pipeline's thermal_influence job)")
            elif bearing.thermal.film_walls == "cross_film" and thermal_growth_model(bearing).energy_mesh():
                _ = thermal_growth_model(bearing).energy_distortion()   # the energy mesh's pad
            else:
                _ = thermal_growth_model(bearing).pads.distortion   # the elastic factorisation
        bearing_model(bearing, "fine", modes)
        bearing_model(bearing, "coarse")
        startup, startup_cpu = time.perf_counter() - t0, _cpu() - c0
        print(f"\n{physics}: start-up {startup:.2f} s wall, {startup_cpu:.2f} s CPU (once per bearing); "
              f"target {TARGET_S.get(physics, float('nan')):g} s per point")
        print(f"{'rpm':>6} {'bar':>4} {'wall s':>7} {'cpu s':>7} {'iter':>4} {'T_max C':>8} "
              f"{'T_mean C':>8} {'h_min um':>8} {'Kyy MN/m':>8} {'Cyy kNs/m':>9} {'T_pad C':>7}  status")
        for rpm in speeds:
            for p in pressures:
                walls, cpus = [], []
                for _ in range(max(args.repeats, 1)):
                    c0 = _cpu()
                    r = _solve(bearing, physics, rpm, p, influence)
                    cpus.append(_cpu() - c0)
                    walls.append(r.wall_time)
                K, C = r.reduced()
                row = {"physics": physics, "speed_rpm": rpm, "p_inj_bar": p,
                       "wall_time_s": statistics.median(walls), "cpu_time_s": statistics.median(cpus),
                       "iterations": r.iterations, "converged": r.converged, "message": r.message,
                       "T_max_c": r.T_max_c, "T_mean_c": r.T_mean_c, "h_min_m": r.h_min,
                       "T_pad_max_c": r.T_pad_max_c,
                       "Kyy_n_m": float(K[1, 1]), "Cyy_n_s_m": float(C[1, 1]),
                       "pad_tilt_rad": r.pad_tilts, "power_loss_w": r.power_loss,
                       "flow_injected_m3_s": r.flow_injected,
                       "energy_residual": r.thermal.get("energy_residual"),
                       "heat_into_pads_w": r.thermal.get("heat_into_pads_w")}
                rows.append(row)
                status = "ok" if r.converged else "NOT CONVERGED: " + r.message
                print(f"{rpm:6.0f} {p:4.0f} {row['wall_time_s']:7.2f} {row['cpu_time_s']:7.2f} "
                      f"{r.iterations:4d} {r.T_max_c:8.2f} {r.T_mean_c:8.2f} {r.h_min * 1e6:8.2f} "
                      f"{K[1, 1] / 1e6:8.2f} {C[1, 1] / 1e3:9.2f} "
                      f"{math.nan if r.T_pad_max_c is None else r.T_pad_max_c:7.2f}  {status}",
                      flush=True)
    if args.json:
        Path(args.json).write_text(json.dumps({"bearing": bearing.name, "mesh": [m.circumferential, m.axial,
                                                                                  m.radial],
                                               "rows": rows}, indent=1))


if __name__ == "__main__":
    main()
