"""Benchmark: the pad's thermal influence map on the paper mesh (the pipeline's `thermal_influence`
and `compare_thermal_influence` jobs; target ≤ 10 s CPU on one core).

Paper bearing (config/bearings/cerda-varela-santos-2012.yaml, its mesh: 50 × 16 × 4 Hex20 elements,
half pad, 2533 film nodes) with the thickness-averaged adiabatic film. Prints

* the build of ``tpjb.database.thermal_influence_dataset`` (one bordered sparse LU of conduction and
  distortion, ``tpjb.pad.influence``): wall and CPU time, peak memory of the process;
* the NetCDF file: size, and the CPU time of reading it back as every adiabatic grid point does
  (best of 3);
* unless ``--no-columns``: what the map cost column by column (the method it replaces): the conduction
  and elastic factorisations and one block of 256 film nodes through the factorised chain, timed and
  extrapolated to all film nodes — and those 256 columns against the map (independent reference);
* the film-face distortion error of the single-precision ``film`` stored in the file, for a film
  temperature from 40 to 90 °C;
* with ``--point``: one adiabatic ETHD point (4500 rpm, 1918 N, 40 bar) with the map in double and in
  single precision: the differences in T_mean, T_max [K] and h_min.

    OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/bench_thermal_influence.py [--no-columns] [--point]

CPU times are inflated by the machine's load (the load average is printed beside them).
"""

from __future__ import annotations

import argparse
import logging
import os
import resource
import tempfile
import time
import warnings
from dataclasses import replace
from pathlib import Path

import numpy as np

from tpjb import database
from tpjb.config import load_bearing

BEARING = Path(__file__).resolve().parents[1] / "config/bearings/cerda-varela-santos-2012.yaml"


def _load() -> str:
    return f"load average {os.getloadavg()[0]:.2f}"


def _columns(inf, block: int = 256) -> None:
    """The replaced method: factorisations, then conduction and distortion per block of film nodes."""
    from tpjb.bearing.ethd import thermal_growth_model

    pads = thermal_growth_model(_bearing()).pads
    c0 = time.process_time()
    c, d = pads.conduction, pads.distortion
    factors = (c.factor, d._factor)                    # both built here, timed
    c1 = time.process_time()
    n = len(pads.mesh.film_to_pad)
    nodes = np.linspace(0, n - 1, block).astype(int)
    E = np.zeros((block, n))
    E[np.arange(block), nodes] = 1.0
    T = c.fields_many(film=E, leading=0.0, back=0.0, ambient=dict.fromkeys(c.robin, 0.0))
    S = d.radial_film_increments(T).T
    c2 = time.process_time()
    per = (c2 - c1) / block
    print(f"column by column: factorisations {c1 - c0:.1f} s CPU ({sum(f.nnz for f in factors)} "
          f"entries), {block} film nodes {c2 - c1:.1f} s "
          f"CPU ({per * 1e3:.1f} ms each) -> {c1 - c0 + per * n:.0f} s CPU for all {n} ({_load()})")
    err = np.abs(inf.film[:, nodes] - S).max() / np.abs(S).max()
    print(f"  those {block} columns against the bordered map: max difference {err:.1e} of max |S|")


def _bearing():
    b = load_bearing(BEARING)
    return replace(b, thermal=replace(b.thermal, film_walls="adiabatic"))


def _point(inf, inf32) -> None:
    from tpjb.bearing.solve import solve_point

    res = []
    for m in (inf, inf32):
        c0 = time.process_time()
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            r = solve_point(_bearing(), speed_rpm=4500, load_n=1918, p_inj_bar=40, physics="ethd",
                            modes_per_pad=2, thermal_influence=m)
        print(f"ETHD point with the {'double' if m is inf else 'single'}-precision map: converged "
              f"{r.converged}, {time.process_time() - c0:.1f} s CPU ({_load()})")
        res.append(r)
    a, b = res
    print(f"  single - double: T_mean {b.T_mean_c - a.T_mean_c:+.1e} K, T_max "
          f"{b.T_max_c - a.T_max_c:+.1e} K, h_min {(b.h_min - a.h_min) * 1e9:+.2e} nm")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--no-columns", action="store_true", help="skip the column-by-column timing")
    ap.add_argument("--point", action="store_true", help="solve one ETHD point with either map")
    args = ap.parse_args()
    logging.basicConfig(level=logging.INFO, format="  %(name)s: %(message)s")
    bearing = _bearing()
    print(_load(), f"on {os.cpu_count()} CPUs")
    from tpjb.bearing.ethd import thermal_influence_for

    w0, c0 = time.perf_counter(), time.process_time()
    inf = thermal_influence_for(bearing)               # what thermal_influence_dataset builds
    w1, c1 = time.perf_counter(), time.process_time()
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    ds = database.thermal_influence_dataset(bearing, influence=inf)
    n = ds.sizes["film_node"]
    print(f"influence map: {n} film nodes, wall {w1 - w0:.1f} s, CPU {c1 - c0:.1f} s, peak memory "
          f"{peak:.0f} MB ({_load()}; target <= 10 s CPU)")
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "thermal.nc"
        database.write(ds, path)
        size = path.stat().st_size
        reads = []
        for _ in range(3):
            r0 = time.process_time()
            inf32 = database.thermal_influence(path, bearing)
            reads.append(time.process_time() - r0)
    print(f"file: {size / 1e6:.1f} MB; reading it: {reads[0]:.3f} s CPU the first time in the "
          f"process (as a grid point does), {min(reads[1:]):.3f} s after ({_load()})")
    x = np.linspace(0.0, 1.0, n)
    Tf = 40.0 + 50.0 * x[None, :] ** 2
    du = np.abs(inf32.radial(Tf, 45.0, 40.0, 40.0) - inf.radial(Tf, 45.0, 40.0, 40.0)).max()
    u = np.abs(inf.radial(Tf, 45.0, 40.0, 40.0)).max()
    print(f"single-precision film: film-face distortion moves by {du:.1e} m (of {u * 1e6:.1f} um)")
    if not args.no_columns:
        _columns(inf)
    if args.point:
        _point(inf, inf32)


if __name__ == "__main__":
    main()
