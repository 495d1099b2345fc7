"""Thermal loop over the default pipeline's speed × pressure grid: which points settle, at what cost,
and how well each pad's energy balance closes, for any weak-inflow variant of the film energy
equation (``two_stream``, docs/theory/energy.md §4) and options of the outer loop.

Paper bearing and mesh, 1918 N, speeds 3000–12000 rpm in steps of 750, 0/20/40 bar (the 39 grid
points of ``config/config.yaml``; the pipeline adds 30 design points). ETHD runs as the pipeline
runs it: the pad basis (and, for the averaged adiabatic film, the thermal influence map) is built
once here and handed to the worker processes (each worker's first point also pays its own
start-up). Prints one row per point and a summary: points not converged, total CPU, the largest pad
energy-balance miss over the converged injected points.

    python benchmarks/bench_thermal_grid.py                           # ETHD, the defaults
    python benchmarks/bench_thermal_grid.py --physics thd --two-stream false   # or true
    python benchmarks/bench_thermal_grid.py --physics thd --anderson 0         # relaxed loop
"""

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import argparse  # noqa: E402
import time  # noqa: E402
import warnings  # noqa: E402
from concurrent.futures import ProcessPoolExecutor  # noqa: E402
from pathlib import Path  # noqa: E402

BEARING = Path(__file__).resolve().parents[1] / "config/bearings/cerda-varela-santos-2012.yaml"
LOAD_N = 1918.0
_SHARED: dict = {}


def _init(physics: str, two_stream, basis, influence, loop: dict) -> None:
    _SHARED.update(physics=physics, two_stream=two_stream, basis=basis, influence=influence, loop=loop)


def _point(args: tuple[float, float]) -> tuple:
    from tpjb.bearing.ethd import solve_point_ethd
    from tpjb.bearing.thermal import solve_point_thd
    from tpjb.config import load_bearing

    rpm, p_bar = args
    bearing = load_bearing(BEARING)
    opts = {"energy_options": {"two_stream": _SHARED["two_stream"]}, **_SHARED["loop"]}
    t0 = time.process_time()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        if _SHARED["physics"] == "ethd":
            r = solve_point_ethd(bearing, speed_rpm=rpm, load_n=LOAD_N, p_inj_bar=p_bar,
                                 basis=_SHARED["basis"], thermal_influence=_SHARED["influence"], **opts)
        else:
            r = solve_point_thd(bearing, speed_rpm=rpm, load_n=LOAD_N, p_inj_bar=p_bar, **opts)
    miss = max(abs(x) for x in r.thermal["energy_residual"])
    return rpm, p_bar, r.converged, r.iterations, time.process_time() - t0, r.T_max_c, miss


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--physics", default="ethd", choices=["thd", "ethd"])
    ap.add_argument("--two-stream", default="inflow", choices=["true", "false", "inflow"],
                    help="FilmEnergy two_stream: inflow (default: two streams where the net flow "
                         "enters, blended), true (two everywhere), false (net-flow upwinding)")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--anderson", type=int, default=None,
                    help="depth of the outer loop's Anderson mixing (0 = plain relaxation)")
    ap.add_argument("--anderson-after", type=int, default=None,
                    help="outer iterations of plain relaxation before the Anderson mixing starts")
    ap.add_argument("--pseudo-time", type=float, default=None,
                    help="pseudo_time_transits of the loop (0 = steady energy solves)")
    a = ap.parse_args()
    loop = {}
    if a.anderson is not None:
        loop["anderson"] = a.anderson
    if a.anderson_after is not None:
        loop["anderson_after"] = a.anderson_after
    if a.pseudo_time is not None:
        loop["pseudo_time_transits"] = a.pseudo_time or None
    basis = influence = None
    if a.physics == "ethd":
        from tpjb.bearing.ethd import thermal_influence_for
        from tpjb.bearing.flexible import pad_basis_for
        from tpjb.config import load_bearing

        t0 = time.perf_counter()
        bearing = load_bearing(BEARING)
        basis = pad_basis_for(bearing, 2)
        if bearing.thermal.film_walls == "adiabatic":      # only the averaged film uses the map
            influence = thermal_influence_for(bearing)
        print(f"pad basis{' and thermal influence map' if influence is not None else ''}: "
              f"{time.perf_counter() - t0:.1f} s")
    points = [(float(s), float(p)) for s in range(3000, 12001, 750) for p in (0, 20, 40)]
    two = {"true": True, "false": False, "inflow": "inflow"}[a.two_stream]
    with ProcessPoolExecutor(a.jobs, initializer=_init,
                             initargs=(a.physics, two, basis, influence, loop)) as ex:
        rows = list(ex.map(_point, points))
    print("   rpm  bar  conv  iter  cpu s  T_max C  balance %")
    for rpm, p, conv, it, cpu, tmax, miss in rows:
        flag = "yes" if conv else "NO"
        print(f"{rpm:6.0f} {p:4.0f} {flag:>5} {it:5d} {cpu:6.2f} {tmax:8.2f} {100 * miss:9.2f}")
    failed = [f"{r[0]:.0f}/{r[1]:.0f}" for r in rows if not r[2]]
    injected = [r[6] for r in rows if r[2] and r[1] > 0]
    print(f"{a.physics}, two_stream={two}, {loop}: {len(failed)}/{len(rows)} not converged {failed}; "
          f"CPU {sum(r[4] for r in rows):.0f} s; largest balance miss, converged injected points "
          f"{100 * max(injected, default=0.0):.2f} %")


if __name__ == "__main__":
    main()
