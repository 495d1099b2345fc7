"""Cost of repeated ETHD points with the cross-film energy model, and the share of the cross-film
problems (:class:`tpjb.film.energy3d.CrossFilmEnergy`: element matrices, factorisations, GMRES).

After a warm-up (pad basis, distortion map, film models and the points themselves once), each
point is solved ``--repeats`` times; printed per solve: the process CPU of the point, the CPU spent
building and solving the pads' cross-film problems, the outer iterations, and T_max. One core:
``OPENBLAS_NUM_THREADS=1`` is set before numpy is imported. Report the load average (printed) with
the figures: on a shared machine CPU seconds grow with it.

    python benchmarks/bench_cross_film_point.py
    python benchmarks/bench_cross_film_point.py --points 9000/20,4500/40 --repeats 3
"""

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import argparse  # noqa: E402
import statistics  # noqa: E402
import time  # noqa: E402
import warnings  # noqa: E402
from pathlib import Path  # noqa: E402

import tpjb.film.energy3d as energy3d  # noqa: E402
from tpjb.bearing.ethd import thermal_growth_model  # noqa: E402
from tpjb.bearing.flexible import pad_basis_for, pad_modes_from_basis  # noqa: E402
from tpjb.bearing.solve import bearing_model, solve_point  # noqa: E402
from tpjb.config import load_bearing  # noqa: E402
from tpjb.film.mixing import StarvationWarning  # noqa: E402

BEARING = Path(__file__).resolve().parents[1] / "config/bearings/cerda-varela-santos-2012.yaml"
LOAD_N = 1918.0
_CROSS_FILM_CPU = [0.0]


def _timed_cross_film() -> None:
    """Accumulate the CPU of every CrossFilmEnergy construction (assembly and unit solves)."""
    init = energy3d.CrossFilmEnergy.__init__

    def timed(self, *args, **kwargs):
        c0 = time.process_time()
        init(self, *args, **kwargs)
        _CROSS_FILM_CPU[0] += time.process_time() - c0

    energy3d.CrossFilmEnergy.__init__ = timed


def _solve(bearing, rpm: float, p_bar: float):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", StarvationWarning)
        return solve_point(bearing, speed_rpm=rpm, load_n=LOAD_N, p_inj_bar=p_bar, physics="ethd",
                           modes_per_pad=2)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--points", default="4500/0,4500/40,9000/20", help="rpm/bar,...")
    ap.add_argument("--repeats", type=int, default=2)
    args = ap.parse_args()
    points = [tuple(float(v) for v in p.split("/")) for p in args.points.split(",")]
    bearing = load_bearing(BEARING)
    modes = pad_modes_from_basis(bearing, pad_basis_for(bearing, 2), 2)
    _ = thermal_growth_model(bearing).energy_distortion()
    bearing_model(bearing, "fine", modes)
    bearing_model(bearing, "coarse")
    for rpm, p in points:                     # warm-up: the caches of each point's meshes and holes
        _solve(bearing, rpm, p)
    _timed_cross_film()
    print(f"load average before: {os.getloadavg()[0]:.2f}")
    print(f"{'rpm':>6} {'bar':>4} {'point cpu s':>11} {'cross-film s':>12} {'iter':>4} {'T_max C':>9}")
    for rpm, p in points:
        cpus, cross = [], []
        for _ in range(max(args.repeats, 1)):
            _CROSS_FILM_CPU[0] = 0.0
            c0 = time.process_time()
            r = _solve(bearing, rpm, p)
            cpus.append(time.process_time() - c0)
            cross.append(_CROSS_FILM_CPU[0])
        print(f"{rpm:6.0f} {p:4.0f} {statistics.median(cpus):11.2f} {statistics.median(cross):12.2f} "
              f"{r.iterations:4d} {r.T_max_c:9.4f}", flush=True)
    print(f"load average after: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
