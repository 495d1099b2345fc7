"""Pressure, film-thickness and temperature fields on the pads, unrolled along the circumference.

Input: a point dataset of :mod:`tpjb.database` with the per-pad nodal fields ``field_theta``
[rad], ``field_z`` [m] and ``field_pressure`` [Pa] / ``field_temperature`` [degC] /
``field_film_thickness`` [m] (dims ``pad, node``). A half-symmetry model (all z ≥ 0) is mirrored
to show the full pad width. Each pad is drawn with ``tricontourf`` over its own nodes, so the
grooves between pads stay blank.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import xarray as xr
from matplotlib.axes import Axes
from matplotlib.tri import Triangulation

ALIASES = {"pressure": ("pressure", "p"), "temperature": ("temperature", "T", "T_film"),
           "film_thickness": ("film_thickness", "h"), "theta": ("theta", "theta_rad"), "z": ("z", "z_m")}
SCALE = {"pressure": (1e-6, "MPa"), "temperature": (1.0, "°C"), "film_thickness": (1e6, "µm")}


def find_field(ds: xr.Dataset, name: str) -> xr.DataArray | None:
    """The nodal field ``name`` (or an alias) of a point dataset, None if absent."""
    for alias in ALIASES.get(name, (name,)):
        if f"field_{alias}" in ds:
            return ds[f"field_{alias}"]
    return None


def has_field(ds: xr.Dataset, name: str) -> bool:
    """True when the point dataset holds the nodal field and its coordinates."""
    return all(find_field(ds, n) is not None for n in (name, "theta", "z"))


def plot_field(ax: Axes, ds: xr.Dataset, name: str, *, levels: Any = 20, cmap: str = "viridis",
               vmin: float | None = None, vmax: float | None = None) -> Any:
    """Filled contours of a nodal field over all pads on ``ax`` (θ [deg] against z [mm]).

    Returns the last contour set (for a colour bar), or None when the field is missing.
    """
    f, th, z = find_field(ds, name), find_field(ds, "theta"), find_field(ds, "z")
    if f is None or th is None or z is None:
        ax.text(0.5, 0.5, f"no {name} field", ha="center", va="center", transform=ax.transAxes)
        return None
    scale, unit = SCALE.get(name, (1.0, f.attrs.get("units", "")))
    values = f.values * scale
    finite = values[np.isfinite(values)]
    if finite.size == 0:
        ax.text(0.5, 0.5, f"{name}: no finite values", ha="center", va="center", transform=ax.transAxes)
        return None
    lo = float(finite.min()) if vmin is None else vmin
    hi = float(finite.max()) if vmax is None else vmax
    if hi <= lo:
        hi = lo + 1e-12 + abs(lo) * 1e-9
    lev = np.linspace(lo, hi, levels) if isinstance(levels, int) else levels
    cs = None
    for k in range(values.shape[0]):
        t = np.degrees(th.values[k])
        zz = z.values[k] * 1e3
        v = values[k]
        ok = np.isfinite(t) & np.isfinite(zz) & np.isfinite(v)
        t, zz, v = t[ok], zz[ok], v[ok]
        if np.all(zz >= -1e-12):  # half model: mirror (the symmetry-plane nodes only once)
            m = zz > 1e-12
            t, zz, v = np.concatenate([t, t[m]]), np.concatenate([zz, -zz[m]]), np.concatenate([v, v[m]])
        if t.size < 3:
            continue
        try:
            tri = Triangulation(t, zz)
            cs = ax.tricontourf(tri, np.clip(v, lo, hi), levels=lev, cmap=cmap)
        except (ValueError, RuntimeError):
            continue
    ax.set_xlabel("θ [deg]")
    ax.set_ylabel("z [mm]")
    ax.set_title(f"{name.replace('_', ' ')} [{unit}]", fontsize=9)
    return cs
