"""Many points: stacked along a ``point`` dimension, and reshaped onto the speed × pressure grid.

``combine_points``
    many point datasets along a ``point`` dimension (scattered designs, e.g. for the surrogate;
    ``kind = "points"``).
``to_grid``
    the points that lie on a full speed × pressure grid, as dims ``(speed_rpm, p_inj_bar)``
    (``kind = "database"``).
"""

from __future__ import annotations

import json
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr

from tpjb.database.files import read
from tpjb.database.points import point_dataset
from tpjb.database.schema import KIND

#: The ``kind`` attribute of a points file (grid, design and held-out points together).
POINTS_KIND = "points"


def _strip_point(ds: xr.Dataset) -> xr.Dataset:
    drop = [v for v in ds.data_vars if str(v).startswith(("raw_", "field_"))]
    return ds.drop_vars(drop)


def combine_points(points: Sequence[xr.Dataset], *, attrs: Mapping[str, Any] | None = None,
                   role: Sequence[str] | None = None) -> xr.Dataset:
    """Stack point datasets along a ``point`` dimension.

    Missing variables (e.g. the full matrices of a point that raised) are filled with NaN; the dof
    labels come from the first point that has them. The per-point ``error`` attributes become a
    string variable ``error`` ("" for a good point).

    Parameters
    ----------
    points : datasets from :func:`point_dataset` (or files read with :func:`read`).
    attrs : global attributes of the result (default: those of the first point, minus per-point
        ones).
    role : optional label per point (e.g. ``"grid"``, ``"design"``, ``"holdout"``).
    """
    if not points:
        raise ValueError("combine_points needs at least one point")
    stripped = [_strip_point(p) for p in points]
    dofs = next((p["K_full"].coords["dof_row"].values for p in stripped if "K_full" in p), None)
    npad = max((p.sizes.get("pad", 0) for p in stripped), default=0)
    template = next((p for p in stripped if "K_full" in p), stripped[0])
    aligned = []
    for p in stripped:
        for name, da in template.data_vars.items():
            if name not in p:
                p = p.assign({name: xr.full_like(da, np.nan)})
        if dofs is not None and "K_full" in p:
            p = p.reindex(dof_row=dofs, dof_col=dofs)
        if npad and "pad_tilt" in p and p.sizes.get("pad", 0) != npad:
            p = p.reindex(pad=np.arange(1, npad + 1))
        p = p.reset_coords(["speed_rpm", "p_inj_bar"]).expand_dims("point")
        aligned.append(p)
    ds = xr.concat(aligned, dim="point", data_vars="all", coords="minimal", compat="override",
                   join="outer", combine_attrs="drop_conflicts")
    ds = ds.set_coords(["speed_rpm", "p_inj_bar"])
    ds["converged"] = ds["converged"].astype(np.int8)
    ds["error"] = xr.DataArray(np.array([p.attrs.get("error", "") for p in points], dtype=object),
                               dims=["point"], attrs={"long_name": "error message of a failed point"})
    if role is not None:
        ds = ds.assign_coords(role=("point", np.array(list(role), dtype=object)))
    for name, da in template.data_vars.items():
        ds[name].attrs = dict(da.attrs)
    base = dict(attrs) if attrs is not None else {k: v for k, v in points[0].attrs.items()
                                                  if k not in ("converged", "error", "command")}
    if attrs is None:
        base["title"] = "tpjb bearing coefficient database"
    ds.attrs = base
    ds.attrs["kind"] = POINTS_KIND
    ds.attrs["n_points"] = int(ds.sizes["point"])
    ds.attrs["n_failed"] = int((ds["converged"] == 0).sum())
    return ds


def to_grid(points: xr.Dataset) -> xr.Dataset:
    """Reshape a point dataset on a full tensor grid to dims ``(speed_rpm, p_inj_bar)``.

    Raises ``ValueError`` if the points do not fill the grid exactly once.
    """
    speeds = np.unique(points["speed_rpm"].values)
    pressures = np.unique(points["p_inj_bar"].values)
    if speeds.size * pressures.size != points.sizes["point"]:
        raise ValueError(f"{points.sizes['point']} points do not form a {speeds.size} x {pressures.size} "
                         "speed x pressure grid")
    extra = [c for c in points.coords if c not in ("speed_rpm", "p_inj_bar") and "point" in points[c].dims]
    ds = points.drop_vars(extra).set_index(point=["speed_rpm", "p_inj_bar"]).unstack("point")
    ds = ds.sortby("speed_rpm").sortby("p_inj_bar").transpose("speed_rpm", "p_inj_bar", ...)
    for name in ("speed_rpm", "p_inj_bar"):
        ds[name].attrs = dict(points[name].attrs)
    ds["converged"] = ds["converged"].fillna(0).astype(np.int8)
    for name, da in points.data_vars.items():
        ds[name].attrs = dict(da.attrs)
    ds.attrs = dict(points.attrs)
    ds.attrs["kind"] = KIND
    return ds


def from_json_files(paths: Iterable[str | Path], *, attrs: Mapping[str, Any] | None = None) -> xr.Dataset:
    """A point database from ``tpjb solve --out`` JSON files (docs/contracts.md).

    Speed and pressure come from each file's ``speed_rpm`` and ``p_inj_bar`` keys. Returns the
    grid form when the points fill a speed × pressure grid, else the point form.
    """
    points = []
    for path in paths:
        with open(path) as fh:
            result = json.load(fh)
        points.append(point_dataset(result, speed_rpm=float(result["speed_rpm"]),
                                    p_inj_bar=float(result.get("p_inj_bar", 0.0)), attrs=attrs))
    ds = combine_points(points, attrs=attrs)
    try:
        return to_grid(ds)
    except ValueError:
        return ds


def build(point_files: Iterable[str | Path], *, attrs: Mapping[str, Any] | None = None) -> xr.Dataset:
    """Read point files and return the grid database (:func:`combine_points` + :func:`to_grid`)."""
    points = [read(f) for f in point_files]
    return to_grid(combine_points(points, attrs=attrs))


def failed_points(ds: xr.Dataset) -> list[dict[str, Any]]:
    """The points with ``converged == 0``: speed [rpm], pressure [bar] and the error message."""
    flat = ds if "point" in ds.dims else ds.stack(point=["speed_rpm", "p_inj_bar"])
    out = []
    for i in np.flatnonzero(flat["converged"].values == 0):
        p = flat.isel(point=i)
        err = str(p["error"].values) if "error" in flat else ""
        out.append({"speed_rpm": float(p["speed_rpm"]), "p_inj_bar": float(p["p_inj_bar"]),
                    "error": err if err and err != "nan" else "not converged"})
    return out
