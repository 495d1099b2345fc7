"""The non-thermal work of an ETHD point: static equilibria, Reynolds solves, film coefficients.

Solves the paper's bearing (1918 N, ``--physics ethd`` as ``tpjb solve`` runs it: 2 modes per pad,
the user cache of pad data) in this process and counts, per point, the deterministic measures of
the film side — ``solve_equilibrium`` calls and their Newton iterations, Reynolds solves, banded
Cholesky factorisations, stiffness (displacement) and damping (velocity) perturbation solves —
with the CPU seconds spent inside ``solve_equilibrium`` and in the whole point. CPU times on a shared
machine wander with the load (printed); the counts do not. The discrete model (film mesh, Reynolds
system, hole integrals) is built once per process: its CPU is printed first. One core:
``OPENBLAS_NUM_THREADS=1`` is set before numpy is imported. The first point of a process also
pays for lazy imports and caches: ``--repeats`` > 1 shows the settled figures.

    python benchmarks/bench_equilibrium.py                      # 4500/9000 rpm x 0/40 bar
    python benchmarks/bench_equilibrium.py --speeds 4500 --pressures 40 --repeats 3
"""

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import argparse  # noqa: E402
import time  # noqa: E402
from collections import Counter  # noqa: E402
from pathlib import Path  # noqa: E402

import tpjb.bearing.point as point_module  # noqa: E402
import tpjb.bearing.thermal as thermal_module  # noqa: E402
from tpjb import cache  # noqa: E402
from tpjb.bearing import equilibrium  # noqa: E402
from tpjb.bearing.solve import bearing_model, solve_point  # noqa: E402
from tpjb.config import load_bearing  # noqa: E402
from tpjb.fem import banded  # noqa: E402
from tpjb.film import reynolds  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
COUNTS: Counter = Counter()
CPU = {"equilibrium": 0.0}


def _counted(owner, name: str, key, timed: bool = False):
    """Wrap ``owner.name`` so that each call adds to COUNTS[key(args)] (and to the equilibrium CPU)."""
    inner = getattr(owner, name)

    def wrapper(*args, **kwargs):
        COUNTS[key(args, kwargs)] += 1
        if not timed:
            return inner(*args, **kwargs)
        t0 = time.process_time()
        out = inner(*args, **kwargs)
        CPU["equilibrium"] += time.process_time() - t0
        COUNTS["newton iterations"] += out.iterations
        return out

    setattr(owner, name, wrapper)
    return wrapper


def _instrument() -> None:
    _counted(reynolds.ReynoldsSystem, "solve", lambda a, k: "Reynolds solves")
    _counted(banded.BandedCholesky, "__init__", lambda a, k: "factorisations")
    _counted(reynolds.ReynoldsSystem, "perturb",
             lambda a, k: "damping perturbations" if (k.get("velocity") or a[3:4] == (True,))
             else "stiffness perturbations")
    wrapped = _counted(equilibrium, "solve_equilibrium", lambda a, k: "equilibria", timed=True)
    for module in (thermal_module, point_module):       # the names the drivers call
        module.solve_equilibrium = wrapped


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bearing", default=str(ROOT / "config/bearings/cerda-varela-santos-2012.yaml"))
    ap.add_argument("--speeds", default="4500,9000", help="rpm, comma separated")
    ap.add_argument("--pressures", default="0,40", help="injection pressure [bar], comma separated")
    ap.add_argument("--repeats", type=int, default=1)
    args = ap.parse_args()
    cache.enable(True)                  # the user cache of pad data, as ``tpjb solve`` uses it
    bearing = load_bearing(args.bearing)
    _instrument()
    c0 = time.process_time()
    bearing_model(bearing, "fine")
    bearing_model(bearing, "coarse")
    print(f"model build (fine + coarse film models): CPU {time.process_time() - c0:.3f} s; "
          f"load average {os.getloadavg()[0]:.2f}")
    keys = ["equilibria", "newton iterations", "Reynolds solves", "factorisations",
            "stiffness perturbations", "damping perturbations"]
    print(f"{'rpm':>5} {'bar':>4} {'outer':>5} " + " ".join(f"{k.split()[0][:10]:>10}" for k in keys)
          + f" {'eq CPU s':>8} {'point CPU s':>11}  load")
    for rpm in (float(s) for s in args.speeds.split(",")):
        for bar in (float(s) for s in args.pressures.split(",")):
            for _ in range(args.repeats):
                COUNTS.clear()
                CPU["equilibrium"] = 0.0
                c0 = time.process_time()
                r = solve_point(bearing, speed_rpm=rpm, load_n=1918.0, p_inj_bar=bar, physics="ethd",
                                modes_per_pad=2)
                cpu = time.process_time() - c0
                print(f"{rpm:5.0f} {bar:4.0f} {r.iterations:5d} "
                      + " ".join(f"{COUNTS[k]:10d}" for k in keys)
                      + f" {CPU['equilibrium']:8.3f} {cpu:11.3f}  {os.getloadavg()[0]:.2f}"
                      + ("" if r.converged else "  NOT CONVERGED"))


if __name__ == "__main__":
    main()
