"""Finished operating points kept across jobs, keyed by a fingerprint of everything they depend on.

A chain job of the pipeline (docs/pipeline.md, "How the grid is solved") solves many points in one
process. Snakemake deletes the outputs of a job that fails, and reruns a killed job from its
start; so each point the job finishes is also written here, and a rerun takes it from here
instead of solving it again.

A point is stored as ``<fingerprint>.nc`` (the point file, exactly as the job writes it) and,
where it converged, ``<fingerprint>.npz`` (its converged :class:`~tpjb.bearing.point.StartState`,
from which the chain's next point starts). The NetCDF file is written last: its presence marks a
complete entry. Both are written atomically (a temporary file, then a rename). The fingerprint
(:func:`point_fingerprint`) covers the bearing file's contents, the pad files' contents, the
solver settings, the load and the operating point, and the package version; a stored point is
reused only when it matches. It does not cover the state the point was started from: a converged
point is the solution of its own equations whatever the start (to the solver's tolerance). An
unreadable entry is ignored and solved again.
"""

from __future__ import annotations

import hashlib
import logging
import os
import tempfile
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr

from tpjb import __version__
from tpjb.cache import fingerprint
from tpjb.database.files import read, unreadable_reason, write

log = logging.getLogger(__name__)

#: fingerprint kind of a stored point
STORED_POINT = "stored_point"


def file_digest(path: str | Path | None) -> str | None:
    """SHA-256 (hex) of a file's contents; None for no file."""
    if path is None:
        return None
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def point_fingerprint(base: Mapping[str, Any], *, speed_rpm: float, p_inj_bar: float) -> str:
    """The fingerprint of one operating point of a bearing: ``base`` (what every point of the
    bearing shares: :func:`chain_base`) and the point's speed [rpm] and injection pressure [bar]."""
    return fingerprint(STORED_POINT, {**base, "speed_rpm": float(speed_rpm), "p_inj_bar": float(p_inj_bar)})


def chain_base(*, bearing_file: str | Path, settings: Mapping[str, Any], load_n: float,
               load_angle_deg: float, basis_file: str | Path | None = None,
               influence_file: str | Path | None = None) -> dict[str, Any]:
    """What every point of a bearing's grid depends on besides its speed and pressure: the bearing
    file's contents, the pad basis and influence map's contents (files), the solver ``settings``
    (physics, modes per pad, cavitation, viscosity, mesh), the load [N, deg] and the version."""
    keys = ("physics", "modes_per_pad", "cavitation", "viscosity_pa_s", "mesh")
    return {"bearing": file_digest(bearing_file), "basis": file_digest(basis_file),
            "influence": file_digest(influence_file), "load_n": float(load_n),
            "load_angle_deg": float(load_angle_deg), "tpjb_version": __version__,
            **{k: settings.get(k) for k in keys}}


class PointStore:
    """The finished points of a directory (created on the first :meth:`put`)."""

    def __init__(self, directory: str | Path) -> None:
        self.directory = Path(directory)

    def _paths(self, key: str) -> tuple[Path, Path]:
        return self.directory / f"{key}.nc", self.directory / f"{key}.npz"

    def get(self, key: str) -> tuple[xr.Dataset, Any] | None:
        """(the point's Dataset, its StartState or None) of a complete, readable entry; else None."""
        nc, npz = self._paths(key)
        if not nc.exists() or unreadable_reason(nc) is not None:
            return None
        ds = read(nc)
        state = None
        if bool(ds.attrs.get("converged", 0)):
            try:
                state = _load_state(npz)
            except (OSError, ValueError, KeyError) as err:
                log.warning("stored point %s: its state is unreadable (%s); solved again", nc.name, err)
                return None
        return ds, state

    def put(self, key: str, ds: xr.Dataset, state: Any = None) -> None:
        """Store a finished point (its state first, then the point file)."""
        nc, npz = self._paths(key)
        self.directory.mkdir(parents=True, exist_ok=True)
        if state is not None:
            _save_state(npz, state)
        write(ds, nc)


def _save_state(path: Path, state: Any) -> None:
    """A StartState as ``.npz``: X, K, ``dX.<key>`` and ``thermal.<key>`` arrays (None left out)."""
    arrays: dict[str, np.ndarray] = {"X": np.asarray(state.X, dtype=float)}
    if state.K is not None:
        arrays["K"] = np.asarray(state.K, dtype=float)
    for group in ("dX", "thermal"):
        for k, v in (getattr(state, group) or {}).items():
            if v is not None:
                arrays[f"{group}.{k}"] = np.asarray(v, dtype=float)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.stem}.", suffix=".npz")
    try:
        with os.fdopen(fd, "wb") as fh:
            np.savez(fh, **arrays)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def _load_state(path: Path) -> Any:
    from tpjb.bearing.point import StartState

    with np.load(path) as z:
        groups: dict[str, dict[str, np.ndarray]] = {"dX": {}, "thermal": {}}
        for name in z.files:
            if "." in name:
                group, key = name.split(".", 1)
                groups[group][key] = z[name]
        thermal = groups["thermal"] or None
        if thermal is not None:       # the THD/ETHD driver reads these keys, None where absent
            thermal = {k: thermal.get(k) for k in ("T", "T_mix", "walls", "extra_thickness")} | thermal
        return StartState(X=z["X"], K=z["K"] if "K" in z.files else None, dX=groups["dX"] or None,
                          thermal=thermal)
