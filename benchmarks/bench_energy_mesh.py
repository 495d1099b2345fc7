"""Convergence of the cross-film energy mesh: ETHD points of the paper's bearing on several energy meshes.

For each energy mesh (``thermal.energy_mesh``: circumferential, axial, radial elements; the film mesh's
own counts solve the energy equation on the film mesh) and each operating point, one ETHD solve
(2 pad modes, 1918 N) as ``bench_thermal.py`` runs it: the process CPU seconds of the solve (start-up
excluded), the outer iterations, T_max (the film's peak, across the film), T_pad (the pads' metal peak),
T_mean, h_min, K_yy, C_yy, and where the film's peak sits on the film mesh (pad, ȳ from the leading
edge, z̄ from the mid-plane, level from the journal). docs/theory/energy.md §11.1 tabulates the results.

    python benchmarks/bench_energy_mesh.py --speeds-rpm 9000 --pressures 40 \\
        --energy-meshes "50,16,4 25,8,2 33,8,2 50,8,2 25,12,2 50,16,2"
    python benchmarks/bench_energy_mesh.py --energy-meshes "25,8,2" --cross-film-layers 16   # layers
    python benchmarks/bench_energy_mesh.py --mesh 75,24,4 --energy-meshes "75,24,4"   # finer film mesh
"""

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import argparse  # noqa: E402
import json  # noqa: E402
import sys  # noqa: E402
from dataclasses import replace  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_thermal import BEARING, _cpu, _solve  # noqa: E402

from tpjb.bearing.ethd import thermal_growth_model  # noqa: E402
from tpjb.bearing.flexible import pad_basis_for, pad_modes_from_basis  # noqa: E402
from tpjb.bearing.model import film_mesh_for  # noqa: E402
from tpjb.bearing.solve import bearing_model  # noqa: E402
from tpjb.config import load_bearing  # noqa: E402


def _counts(text: str) -> tuple[int, int, int]:
    c, a, r = (int(v) for v in text.split(","))
    return c, a, r


def _row(bearing, rpm: float, p_bar: float) -> dict:
    """One ETHD point on ``bearing``'s energy mesh (its start-up done first, not timed)."""
    growth = thermal_growth_model(bearing)
    em = growth.energy_mesh()
    _ = growth.energy_distortion() if em is not None else growth.pads.distortion
    bearing_model(bearing, "fine", pad_modes_from_basis(bearing, pad_basis_for(bearing, 2), 2))
    bearing_model(bearing, "coarse")
    c0 = _cpu()
    r = _solve(bearing, "ethd", rpm, p_bar)
    cpu = _cpu() - c0
    K, C = r.reduced()
    film = film_mesh_for(bearing)
    levels = r.fields["temperature_levels"]                       # (pads, film nodes, levels)
    pad, node, level = np.unravel_index(np.argmax(levels), levels.shape)
    y, z = film.nodes[node]
    return {"speed_rpm": rpm, "p_inj_bar": p_bar, "cpu_time_s": cpu, "iterations": r.iterations,
            "converged": r.converged, "energy_nodes": (em.film if em is not None else film).n_nodes,
            "T_max_c": r.T_max_c, "T_pad_max_c": r.T_pad_max_c, "T_mean_c": r.T_mean_c,
            "h_min_m": r.h_min, "Kyy_n_m": float(K[1, 1]), "Cyy_n_s_m": float(C[1, 1]),
            "peak": {"pad": int(pad) + 1, "y_mm": float(y * 1e3), "z_mm": float(z * 1e3),
                     "level": int(level), "levels": int(levels.shape[2])}}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--speeds-rpm", default="9000")
    ap.add_argument("--pressures", default="40", help="injection pressures [bar]")
    ap.add_argument("--energy-meshes", default="50,16,4 25,8,2",
                    help="energy meshes as circumferential,axial,radial, separated by spaces")
    ap.add_argument("--mesh", default=None, help="film mesh circumferential,axial,radial (default: "
                                                  "the file's, 50,16,4)")
    ap.add_argument("--cross-film-layers", type=int, default=None)
    ap.add_argument("--cross-film-order", type=int, default=None)
    ap.add_argument("--json", default=None, help="write the rows to this JSON file")
    args = ap.parse_args()
    mesh = None
    if args.mesh:
        c, a, r = _counts(args.mesh)
        mesh = {"circumferential": c, "axial": a, "radial": r}
    base = load_bearing(BEARING, mesh=mesh)
    th = {"film_walls": "cross_film"}
    if args.cross_film_layers is not None:
        th["cross_film_layers"] = args.cross_film_layers
    if args.cross_film_order is not None:
        th["cross_film_order"] = args.cross_film_order
    m, rule = base.mesh, replace(base.thermal, **th)
    print(f"{base.name}: film mesh {m.circumferential} x {m.axial} x {m.radial}, {rule.cross_film_layers} "
          f"elements of order {rule.cross_film_order} across; process CPU s per point (start-up "
          "excluded); one core")
    print(f"{'energy mesh':>12} {'nodes':>5} {'rpm':>5} {'bar':>3} {'cpu s':>6} {'it':>3} {'T_max':>6} "
          f"{'T_pad':>6} {'T_mean':>6} {'h_min':>6} {'K_yy':>6} {'C_yy':>6}  peak: pad, y mm, z mm, level")
    rows = []
    for text in args.energy_meshes.split():
        bearing = replace(base, thermal=replace(base.thermal, energy_mesh=_counts(text), **th))
        for rpm in (float(v) for v in args.speeds_rpm.split(",")):
            for p in (float(v) for v in args.pressures.split(",")):
                row = {"energy_mesh": text, **_row(bearing, rpm, p)}
                rows.append(row)
                pk = row["peak"]
                print(f"{text:>12} {row['energy_nodes']:5d} {rpm:5.0f} {p:3.0f} {row['cpu_time_s']:6.2f} "
                      f"{row['iterations']:3d} {row['T_max_c']:6.2f} {row['T_pad_max_c']:6.2f} "
                      f"{row['T_mean_c']:6.2f} {row['h_min_m'] * 1e6:6.2f} {row['Kyy_n_m'] / 1e6:6.2f} "
                      f"{row['Cyy_n_s_m'] / 1e3:6.2f}  {pk['pad']}, {pk['y_mm']:.2f}, {pk['z_mm']:.2f}, "
                      f"{pk['level']}/{pk['levels'] - 1}{'' if row['converged'] else '  NOT CONVERGED'}",
                      flush=True)
    if args.json:
        Path(args.json).write_text(json.dumps(rows, indent=1))


if __name__ == "__main__":
    main()
