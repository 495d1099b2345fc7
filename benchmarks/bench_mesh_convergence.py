"""Mesh convergence of the paper's bearing (isothermal, rigid pads, 9000 rpm, 1918 N, μ = 0.014 Pa s).

Prints e_y, h_min, the reduced K_yy and C_yy and the solve time on meshes refined by 2 in each
direction (the hole's resolution refined with them), the changes between levels and the observed
order of convergence p = log2(|Δ_k| / |Δ_k+1|).

    python benchmarks/bench_mesh_convergence.py [p_inj_bar | passive]

``passive`` removes the holes (no kink of the pressure on a hole rim), which shows the element's
own rate; with holes the rim limits the rate to about 2.
"""

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import sys  # noqa: E402
from dataclasses import replace  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

from tpjb.bearing.model import BearingModel, film_mesh_for  # noqa: E402
from tpjb.bearing.solve import _MODELS, solve_point  # noqa: E402
from tpjb.config import load_bearing  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
LEVELS = [(13, 4, 3), (25, 8, 3), (50, 16, 6), (100, 32, 12), (200, 64, 24)]


def main(p_inj: float | None = 0.0) -> None:
    base = load_bearing(ROOT / "config/bearings/cerda-varela-santos-2012.yaml")
    if p_inj is None:
        base, p_inj = replace(base, injection=None), 0.0
    rows = []
    for n, a, k in LEVELS:
        b = base.with_mesh(circumferential=n, axial=a)
        # the hole resolution grows with the mesh: register a model built with it
        _MODELS[(b, "fine", None)] = BearingModel(b, mesh=film_mesh_for(b, min_hole_elements=k))
        r = solve_point(b, speed_rpm=9000, load_n=1918, p_inj_bar=p_inj, viscosity_pa_s=0.014)
        K, C = r.reduced()
        rows.append((n, a, k, r.journal_position[1], r.h_min, K[1, 1], C[1, 1], r.wall_time, r.converged))
    print("passive (no holes)" if base.injection is None else f"P_inj = {p_inj:g} bar")
    print(f"{'mesh':>12} {'e_y um':>10} {'h_min um':>10} {'Kyy MN/m':>10} {'Cyy kNs/m':>10} {'time s':>7}")
    for n, a, k, ey, h, kyy, cyy, t, ok in rows:
        print(f"{n:4d}x{a:<3d}({k:2d}) {ey * 1e6:10.4f} {h * 1e6:10.4f} {kyy / 1e6:10.4f} {cyy / 1e3:10.4f} "
              f"{t:7.3f}" + ("" if ok else " NOT CONVERGED"))
    arr = np.array([[r[3] * 1e6, r[4] * 1e6, r[5] / 1e6, r[6] / 1e3] for r in rows])
    d = np.abs(np.diff(arr, axis=0))
    print("changes between levels |Δ| (e_y um, h_min um, Kyy MN/m, Cyy kNs/m):")
    for i, row in enumerate(d):
        print(f"  level {i}->{i + 1}: " + "  ".join(f"{v:.2e}" for v in row))
    with np.errstate(divide="ignore", invalid="ignore"):
        print("observed order:", np.round(np.log2(d[:-1] / d[1:]), 2).tolist())


if __name__ == "__main__":
    arg = sys.argv[1] if len(sys.argv) > 1 else "0"
    main(None if arg == "passive" else float(arg))
