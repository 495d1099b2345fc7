"""Comparisons with published tables (``data/literature/``), as error tables.

Sources (each CSV has a YAML beside it with the full citation and the frame mapping):

- Lund, J. W. & Thomsen, K. K. (1978), "A calculation method and data for the dynamic coefficients
  of oil-lubricated journal bearings", ASME: two-axial-groove bearing, L/D = 0.5, two 160° pads,
  grooves at the horizontal split, load through the middle of the lower pad, isoviscous,
  Swift–Stieber cavitation. Tolerances: ε within 0.01, attitude within 0.5°, every
  coefficient within 3 % of the row's largest direct term.

The tables put x along the (downward) load and y horizontal; in tpjb's frame (load −y):
K_xx(table) = k_yy, K_xy(table) = −k_yx, K_yx(table) = −k_xy, K_yy(table) = k_xx, likewise for damping.
Dimensionless groups use the pad clearance C: S = μ N L D (R/C)²/W, K = kC/W, B = cCω/W.
"""

from __future__ import annotations

import csv
import math
from pathlib import Path
from typing import Any

import numpy as np

from tpjb.bearing.solve import solve_point
from tpjb.config.bearing import Bearing, bearing_from_dict

DATA = Path(__file__).resolve().parents[3] / "data" / "literature"


def plain_bearing(*, radius: float = 0.05, clearance: float = 1e-4, length: float = 0.05,
                  pad_arc_deg: float = 160.0, centres_deg: tuple[float, ...] = (90.0, 270.0),
                  circumferential: int = 40, axial: int = 10, name: str = "plain") -> Bearing:
    """A fixed-pad (plain, axial-groove) bearing without preload, through the validated loader."""
    return bearing_from_dict({
        "name": name,
        "journal_radius_mm": radius * 1e3,
        "assembled_clearance_um": clearance * 1e6,
        "pads": {"type": "fixed", "count": len(centres_deg), "arc_deg": pad_arc_deg,
                 "pivot_angles_deg": list(centres_deg), "pad_radius_mm": (radius + clearance) * 1e3,
                 "thickness_mm": 10.0, "width_mm": length * 1e3},
        "pad_material": {"youngs_modulus_gpa": 200, "poisson_ratio": 0.3, "density_kg_m3": 7800},
        "oil": {"viscosity_points": [[40, 0.02], [80, 0.01]], "density_kg_m3": 860,
                "specific_heat_j_kgk": 2000, "conductivity_w_mk": 0.13, "supply_temperature_c": 40},
        "mesh": {"circumferential": circumferential, "axial": axial, "half_symmetry": True},
    })


def read_table(name: str, data_dir: Path = DATA) -> list[dict[str, Any]]:
    """Rows of ``data_dir/name.csv`` with numbers parsed."""
    with open(data_dir / f"{name}.csv", newline="") as fh:
        rows = list(csv.DictReader(fh))
    out = []
    for r in rows:
        out.append({k: _num(v) for k, v in r.items()})
    return out


def two_axial_groove_table(name: str = "lund_thomsen1978_two_axial_groove_LD0.5", *,
                           data_dir: Path = DATA, circumferential: int = 40, axial: int = 10,
                           rows: list[int] | None = None) -> list[dict[str, Any]]:
    """Solve every row of a two-axial-groove L/D = 0.5 table at its Sommerfeld number.

    Returns, per row: the table's S, ε, attitude and the eight coefficients, tpjb's values in the
    table's frame, and the errors (ε absolute, attitude in degrees, coefficients relative to the
    row's largest direct term).
    """
    R, C, L, mu, N = 0.05, 1e-4, 0.05, 0.01, 50.0
    arc = 180.0 - (20.0 if "lund" in name else 10.0)
    bearing = plain_bearing(radius=R, clearance=C, length=L, pad_arc_deg=arc,
                            circumferential=circumferential, axial=axial)
    table = read_table(name, data_dir)
    out = []
    for i, row in enumerate(table):
        if rows is not None and i not in rows:
            continue
        W = mu * N * L * 2 * R * (R / C) ** 2 / row["S"]
        res = solve_point(bearing, speed_rpm=60 * N, load_n=W, viscosity_pa_s=mu, cavitation="reynolds")
        omega = 2 * math.pi * N
        K, Cd = res.coefficients.K[:2, :2], res.coefficients.C[:2, :2]
        k = K * C / W
        b = Cd * C * omega / W
        mine = {"eps": res.eccentricity_ratio, "phi_deg": res.attitude_angle_deg,
                "Kxx": k[1, 1], "Kxy": -k[1, 0], "Kyx": -k[0, 1], "Kyy": k[0, 0],
                "Bxx": b[1, 1], "Bxy": -b[1, 0], "Byx": -b[0, 1], "Byy": b[0, 0]}
        kmax = max(abs(row["Kxx"]), abs(row["Kyy"]))
        bmax = max(abs(row["Bxx"]), abs(row["Byy"]))
        err = {"eps": mine["eps"] - row["eps"], "phi_deg": mine["phi_deg"] - row["phi_deg"]}
        for key in ("Kxx", "Kxy", "Kyx", "Kyy"):
            err[key] = (mine[key] - row[key]) / kmax
        for key in ("Bxx", "Bxy", "Byx", "Byy"):
            err[key] = (mine[key] - row[key]) / bmax
        out.append({"row": i, "S": row["S"], "reference": {k2: row[k2] for k2 in mine},
                    "tpjb": mine, "error": err, "converged": res.converged})
    return out


def error_table_markdown(results: list[dict[str, Any]]) -> str:
    """Markdown table of the errors of :func:`two_axial_groove_table`."""
    keys = ["eps", "phi_deg", "Kxx", "Kxy", "Kyx", "Kyy", "Bxx", "Bxy", "Byx", "Byy"]
    head = "| S | " + " | ".join(f"Δ{k}" for k in keys) + " |"
    sep = "|" + "---|" * (len(keys) + 1)
    lines = [head, sep]
    for r in results:
        e = r["error"]
        cells = [f"{e['eps']:+.4f}", f"{e['phi_deg']:+.2f}°"] + [f"{100 * e[k]:+.2f}%" for k in keys[2:]]
        lines.append(f"| {r['S']:g} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def _num(v: str) -> Any:
    try:
        return float(v)
    except ValueError:
        return v


if __name__ == "__main__":  # pragma: no cover
    res = two_axial_groove_table()
    print(error_table_markdown(res))
    print("max |Δε| =", np.max([abs(r["error"]["eps"]) for r in res]))
