"""The whole process of ``tpjb solve`` for one isothermal point, as a user runs it.

Runs ``python -m tpjb.cli solve BEARING --physics isothermal`` several times in fresh processes and
prints, for the fastest run, the process's CPU seconds (user + system of the child) and wall
seconds beside the solve's own ``wall_time_s`` from the JSON: the rest is interpreter start,
imports and file handling. Compiled bytecode is kept in a temporary ``PYTHONPYCACHEPREFIX`` (warmed
by a first run that is not counted), as an installed package has it, even when the environment sets
``PYTHONDONTWRITEBYTECODE``. Then the import cost alone: ``import numpy, scipy.sparse,
scipy.linalg, yaml`` (what any solve needs) and ``import tpjb.bearing.solve``. Prints the load
average: on a shared machine the wall figures rise with it. One core: ``OPENBLAS_NUM_THREADS=1``.

    python benchmarks/bench_process.py                 # paper bearing, 9000 rpm, 1918 N, 5 runs
    python benchmarks/bench_process.py --runs 10
"""

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _run(cmd: list[str], env: dict[str, str]) -> tuple[float, float, int]:
    """CPU seconds (user + system, this child's own ``wait4`` usage), wall seconds, exit status."""
    t0 = time.perf_counter()
    child = subprocess.Popen(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    _, status, usage = os.wait4(child.pid, 0)
    wall = time.perf_counter() - t0
    child.returncode = os.waitstatus_to_exitcode(status)
    return usage.ru_utime + usage.ru_stime, wall, child.returncode


def _best(cmd: list[str], env: dict[str, str], runs: int) -> tuple[float, float, int]:
    """Fastest of ``runs`` by CPU (the least disturbed by other work on the machine)."""
    return min((_run(cmd, env) for _ in range(runs)), key=lambda r: r[0])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bearing", default=str(ROOT / "config/bearings/cerda-varela-santos-2012.yaml"))
    ap.add_argument("--speed-rpm", default="9000")
    ap.add_argument("--load-n", default="1918")
    ap.add_argument("--viscosity-pa-s", default="0.014")
    ap.add_argument("--runs", type=int, default=5)
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "point.json"
        env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
        env.update(PYTHONPYCACHEPREFIX=str(Path(tmp) / "pycache"), OPENBLAS_NUM_THREADS="1",
                   OMP_NUM_THREADS="1")
        solve = [sys.executable, "-m", "tpjb.cli", "solve", args.bearing, "--speed-rpm", args.speed_rpm,
                 "--load-n", args.load_n, "--physics", "isothermal", "--viscosity-pa-s",
                 args.viscosity_pa_s, "--out", str(out)]
        _run(solve, env)                                             # compiles and caches the bytecode
        load_before = os.getloadavg()
        cpu, wall, rc = _best(solve, env, args.runs)
        solve_wall = json.loads(out.read_text())["wall_time_s"] if out.exists() else float("nan")
        floor = "import numpy, scipy.sparse, scipy.linalg, yaml"
        stack = _best([sys.executable, "-c", floor], env, args.runs)
        tpjb = _best([sys.executable, "-c", "import tpjb.bearing.solve"], env, args.runs)
        bare = _best([sys.executable, "-c", "pass"], env, args.runs)
        load_after = os.getloadavg()
    print(f"tpjb solve {Path(args.bearing).name} {args.speed_rpm} rpm {args.load_n} N --physics isothermal "
          f"(best of {args.runs}; load average {load_before[0]:.2f} before, {load_after[0]:.2f} after)")
    print(f"  whole process                       CPU {cpu:5.2f} s   wall {wall:5.2f} s   exit {rc}")
    print(f"  the solve inside it (wall_time_s)                     wall {solve_wall:5.2f} s")
    for name, (c, w, _) in (("python -c pass", bare), ("import numpy, scipy.sparse/linalg, yaml", stack),
                            ("import tpjb.bearing.solve (with those)", tpjb)):
        print(f"  {name:38s}  CPU {c:5.2f} s   wall {w:5.2f} s")


if __name__ == "__main__":
    main()
