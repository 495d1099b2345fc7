"""The pipeline's CF-NetCDF files: one writer, one reader.

Every NetCDF file tpjb writes goes through :func:`write_netcdf`: NetCDF4 (``netcdf4`` engine), NaN
as the fill value of floating variables, object (string) variables as fixed strings, written
atomically (:func:`tpjb.io.atomic.atomic_path`: a temporary file beside the target renamed onto
it), with the global attributes ``Conventions``, ``tpjb_version``, ``history`` (no wall-clock
time: files are compared by tests) and an explicit ``kind`` saying what the file is:

==================== ==========================================================================
``kind``             file
==================== ==========================================================================
``database``         grid coefficient database (:mod:`tpjb.database`)
``points``           the points of a database, grid, design and held-out (:mod:`tpjb.database`)
``solved``           one solved operating point (:mod:`tpjb.database.points`)
``surrogate``        Gaussian-process surrogate (:mod:`tpjb.surrogate`)
``pad_basis``        pad pseudo-modal basis (:class:`tpjb.pad.PadBasis`)
``thermal_influence`` pad thermal influence map (:mod:`tpjb.database.artefacts`)
``film_mesh``        film mesh of one pad (:mod:`tpjb.database.film_mesh`)
``campbell``, ...    rotor results (:mod:`tpjb.export`)
==================== ==========================================================================

:func:`read_netcdf` reads a file fully into memory and closes it; :func:`unreadable_reason` says
why a file cannot be used, in one line.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr

from tpjb import __version__
from tpjb.io.atomic import atomic_path

CONVENTIONS = "CF-1.10"


def write_netcdf(ds: xr.Dataset, path: str | os.PathLike[str], *, kind: str | None = None) -> None:
    """Write ``ds`` to ``path`` as NetCDF4, atomically, with its ``kind`` and the CF attributes.

    Parameters
    ----------
    ds : the dataset; not modified.
    path : target file; its directory is created.
    kind : what the file is (table in the module docstring); default the dataset's own ``kind``
        attribute. A dataset with neither raises ``ValueError`` (every file says what it is).
    """
    kind = kind or str(ds.attrs.get("kind", ""))
    if not kind:
        raise ValueError(f"{path}: no kind given for the NetCDF file (e.g. 'database', 'surrogate')")
    target = Path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    out = ds.copy()
    out.attrs["kind"] = kind
    out.attrs.setdefault("Conventions", CONVENTIONS)
    out.attrs.setdefault("tpjb_version", __version__)
    out.attrs.setdefault("history", f"created by tpjb {__version__}")
    encoding: dict[str, dict[str, Any]] = {}
    for name, da in out.variables.items():
        if da.dtype == object:
            out[name] = da.astype(str)
        elif np.issubdtype(da.dtype, np.floating):
            encoding[str(name)] = {"_FillValue": np.nan}
    with atomic_path(target) as tmp:
        out.to_netcdf(tmp, engine="netcdf4", encoding=encoding)


def read_netcdf(path: str | os.PathLike[str]) -> xr.Dataset:
    """The dataset of a NetCDF file, loaded into memory (the file is closed afterwards)."""
    with xr.open_dataset(path, engine="netcdf4") as ds:
        return ds.load()


def file_kind(ds: xr.Dataset) -> str:
    """The ``kind`` attribute of a dataset read from a file (``""`` for a file without one)."""
    return str(ds.attrs.get("kind", ""))


def unreadable_reason(path: str | os.PathLike[str], require: Sequence[str] = ()) -> str | None:
    """Why a NetCDF file cannot be used (``None`` if it can): unreadable (truncated, empty, not
    NetCDF; every variable is read) or without the variables ``require``."""
    try:
        with xr.open_dataset(path, engine="netcdf4") as ds:
            ds.load()
            missing = [k for k in require if k not in ds.variables]
    except (OSError, ValueError, RuntimeError, KeyError) as err:
        return f"unreadable ({str(err).splitlines()[0] if str(err) else type(err).__name__})"
    return f"no {', '.join(missing)}" if missing else None
