"""Smoothness of a coefficient database along speed: every interior grid point against the cubic in
log speed through its two neighbours on each side, per injection pressure — the largest deviation of
T_max, T_mean, T_pad_max [K] and h_min [µm], and of K and C relative to their direct terms [%].

    python benchmarks/bench_grid_smoothness.py results/database/bearing2.nc
    python benchmarks/bench_grid_smoothness.py results/database/bearing2_adiabatic.nc
"""

import argparse

import numpy as np
import xarray as xr


def _cubic_deviation(s: np.ndarray, y: np.ndarray) -> np.ndarray:
    """|y_i − cubic through i−2, i−1, i+1, i+2 at s_i| for the interior points i = 2 … n−3."""
    out = []
    for i in range(2, len(s) - 2):
        idx = [i - 2, i - 1, i + 1, i + 2]
        out.append(abs(np.polyval(np.polyfit(s[idx], y[idx], 3), s[i]) - y[i]))
    return np.array(out)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("database", help="a grid database (dims speed_rpm, p_inj_bar)")
    db = xr.load_dataset(ap.parse_args().database)
    s = np.log(db["speed_rpm"].values)
    speeds = db["speed_rpm"].values[2:-2]
    conv = db["converged"].values.astype(bool)
    print(f"{ap.parse_args().database}: {int(conv.sum())}/{conv.size} grid points converged; "
          f"{len(s)} speeds")
    for p in db["p_inj_bar"].values:
        row = []
        for name, scale, unit in (("T_max", 1, "K"), ("T_mean", 1, "K"), ("T_pad_max", 1, "K"),
                                  ("h_min", 1e6, "µm")):
            if name in db:
                d = _cubic_deviation(s, db[name].sel(p_inj_bar=p).values * scale)
                row.append(f"{name} {np.nanmax(d):.2f} {unit} @{speeds[np.nanargmax(d)]:.0f}")
        for name in ("K_reduced", "C_reduced"):
            v = db[name].sel(p_inj_bar=p)
            worst = 0.0
            for r, c in (("x", "x"), ("y", "y"), ("x", "y"), ("y", "x")):
                d = _cubic_deviation(s, v.sel(row=r, col=c).values)
                worst = max(worst, float(np.nanmax(d / np.abs(v.sel(row=r, col=r).values[2:-2]))))
            row.append(f"{name} {100 * worst:.2f} %")
        print(f"  {p:g} bar: " + "; ".join(row))


if __name__ == "__main__":
    main()
