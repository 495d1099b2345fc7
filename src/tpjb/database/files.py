"""Database and point files on disk, through the one NetCDF writer and reader (:mod:`tpjb.io.netcdf`)."""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr

from tpjb.io import netcdf

#: What every point file holds (besides the physical variables).
POINT_KEYS = ("converged", "speed_rpm", "p_inj_bar")


def write(ds: xr.Dataset, path: str | Path, *, kind: str | None = None) -> None:
    """Write a database, point or pad file (:func:`tpjb.io.netcdf.write_netcdf`: atomic, NaN fill,
    ``kind`` from the argument or the dataset's attribute)."""
    netcdf.write_netcdf(ds, path, kind=kind)


class PointFileError(RuntimeError):
    """A point file that cannot be read or is not a point file (one line naming it)."""


def unreadable_reason(path: str | Path, require: Sequence[str] = POINT_KEYS) -> str | None:
    """Why a point file cannot be used (``None`` if it can): unreadable (truncated, empty, not
    NetCDF; every variable is read) or without the variables ``require``."""
    why = netcdf.unreadable_reason(path, require)
    return f"not a point file ({why})" if why is not None and why.startswith("no ") else why


def read_point(path: str | Path) -> xr.Dataset:
    """:func:`read` for a point file; an unusable one raises :class:`PointFileError` naming it."""
    why = unreadable_reason(path)
    if why is not None:
        raise PointFileError(f"point file {path}: {why}")
    return read(path)


def read(path: str | Path) -> xr.Dataset:
    """Read a file written by :func:`write` fully into memory (the file is closed afterwards)."""
    out = netcdf.read_netcdf(path)
    if "converged" in out:
        out["converged"] = out["converged"].astype(np.int8)
    return out


def is_finite_number(x: Any) -> bool:
    """True for a real finite number."""
    try:
        return math.isfinite(float(x))
    except (TypeError, ValueError):
        return False
