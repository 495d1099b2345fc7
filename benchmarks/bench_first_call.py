"""First and repeated ``tpjb solve --physics ethd`` on a bearing, as a user runs it.

Runs the command twice in fresh processes with an empty user cache (``XDG_CACHE_HOME`` set to a
temporary directory): the first call builds the pad data — the pad modal basis and the energy mesh's
pad distortion map — and writes them to the cache, the second reads them. Prints each call's CPU
seconds (user + system of the child process) and wall seconds, the same first call with
``--no-cache``, the cache entries written, and the load average (timings on a shared machine are
inflated by load). One core: ``OPENBLAS_NUM_THREADS=1``. Target: first call ≤ 10 s, repeated ≤ 3 s.

    python benchmarks/bench_first_call.py                                  # paper bearing, 4500 rpm
    python benchmarks/bench_first_call.py --speed-rpm 9000 --p-inj-bar 40
"""

import argparse
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _run(cmd: list[str], env: dict[str, str]) -> tuple[float, float, int]:
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    rc = subprocess.run(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE).returncode
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return cpu, wall, rc


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bearing", default=str(ROOT / "config/bearings/cerda-varela-santos-2012.yaml"))
    ap.add_argument("--speed-rpm", default="4500")
    ap.add_argument("--p-inj-bar", default="40")
    ap.add_argument("--load-n", default="1918")
    args = ap.parse_args()
    base = [sys.executable, "-m", "tpjb.cli", "solve", args.bearing, "--speed-rpm", args.speed_rpm,
            "--load-n", args.load_n, "--p-inj-bar", args.p_inj_bar, "--physics", "ethd"]
    with tempfile.TemporaryDirectory() as tmp:
        env = {**os.environ, "XDG_CACHE_HOME": tmp, "OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1"}
        load0 = os.getloadavg()[0]
        rows = [("first call (empty cache)", _run(base, env)),
                ("repeated call (cache filled)", _run(base, env))]
        entries = sorted((p.name, p.stat().st_size) for p in (Path(tmp) / "tpjb").glob("*"))
        rows.append(("first call --no-cache", _run(base + ["--no-cache"], env)))
    print(f"tpjb solve {Path(args.bearing).name} {args.speed_rpm} rpm {args.p_inj_bar} bar --physics ethd "
          f"(load average {load0:.2f} before, {os.getloadavg()[0]:.2f} after)")
    for name, (cpu, wall, rc) in rows:
        print(f"  {name:30s} CPU {cpu:6.1f} s   wall {wall:6.1f} s   exit {rc}")
    for name, size in entries:
        print(f"  cache entry {name}: {size / 1e6:.2f} MB")


if __name__ == "__main__":
    main()
