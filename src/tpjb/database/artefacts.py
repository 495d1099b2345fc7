"""Pad artefacts of the pipeline: the pad's modal basis and its thermal influence map as NetCDF.

Each file carries ``inputs`` (canonical JSON of everything it depends on: journal radius,
clearances C_b and C_p, pad geometry and material, mesh block, hole layout, and the mode count for
the basis or the thermal block and rotation for the influence map) and ``inputs_fingerprint``
(:func:`tpjb.cache.fingerprint` of them). Read for a bearing, a file whose fingerprint differs from
the bearing's is refused with :class:`PadFileError`: one line naming the file and the first input
that differs. Files without a fingerprint (written before it existed) are read as before.
"""

from __future__ import annotations

import json
import time
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr

from tpjb import __version__
from tpjb.cache import fingerprint, pad_basis_inputs, plain
from tpjb.io.netcdf import read_netcdf

#: ``kind`` attributes of the two files.
PAD_BASIS_KIND = "pad_basis"
THERMAL_INFLUENCE_KIND = "thermal_influence"


class PadFileError(ValueError):
    """A pad file built for another bearing (one line: the file and what differs)."""


def thermal_influence_inputs(bearing: Any) -> dict[str, Any]:
    """Everything the pad's thermal influence map depends on."""
    inputs = pad_basis_inputs(bearing, 0)
    inputs.pop("n_modes")
    return {**inputs, "thermal": bearing.thermal, "rotation": bearing.rotation}


def stamp_inputs(ds: xr.Dataset, kind: str, inputs: dict[str, Any]) -> None:
    """Record ``kind``, the ``inputs`` (canonical JSON) and their fingerprint in ``ds.attrs``."""
    ds.attrs["kind"] = kind
    ds.attrs["inputs"] = json.dumps(plain(inputs), sort_keys=True)
    ds.attrs["inputs_fingerprint"] = fingerprint(kind, inputs)


def _first_difference(stored: Any, current: Any, prefix: str = "") -> str:
    """The first key path where two plain (JSON) structures differ, with both values."""
    if isinstance(stored, dict) and isinstance(current, dict):
        for key in sorted(set(stored) | set(current)):
            if stored.get(key) != current.get(key):
                return _first_difference(stored.get(key), current.get(key), f"{prefix}{key}.")
    return f"{prefix.rstrip('.') or 'inputs'}: file {stored!r}, this bearing {current!r}"


def check_inputs(ds: xr.Dataset, path: str | Path, kind: str, inputs: dict[str, Any]) -> None:
    """Refuse (:class:`PadFileError`) a pad file whose ``inputs_fingerprint`` is not that of
    ``inputs``; a file without one is accepted (older files)."""
    stored = ds.attrs.get("inputs_fingerprint")
    if stored is None or str(stored) == fingerprint(kind, inputs):
        return
    try:
        what = _first_difference(json.loads(str(ds.attrs.get("inputs", "{}"))), plain(inputs))
    except json.JSONDecodeError:
        what = "inputs fingerprint"
    raise PadFileError(f"{path}: {kind} built for another bearing ({what}); rebuild it for this bearing")


def check_film_mesh(mesh_file: str | Path, bearing: Any) -> None:
    """Refuse (:class:`PadFileError`) a film mesh file (:func:`tpjb.database.film_mesh.film_mesh_dataset`)
    whose nodes are not those of the bearing's film mesh, on which its pad files are built."""
    from tpjb.bearing.model import film_mesh_for

    ds = read_netcdf(mesh_file)
    nodes = film_mesh_for(bearing).nodes
    stored = np.column_stack([ds["node_y"].values, ds["node_z"].values])
    if stored.shape != nodes.shape or not np.array_equal(stored, nodes):
        raise PadFileError(f"{mesh_file}: film mesh of {stored.shape[0]} nodes is not the bearing's "
                           f"({nodes.shape[0]} nodes); rebuild it for this bearing and mesh")


def modal_dataset(bearing: Any, modes_per_pad: int, mesh_file: str | Path | None = None) -> xr.Dataset:
    """The pad pseudo-modal basis of the bearing (``tpjb.pad.PadBasis.to_dataset``), stamped with
    its inputs (module docstring).

    Built by ``tpjb.bearing.flexible.pad_basis_for(bearing, modes_per_pad)`` on the bearing's own
    film mesh (tilt + bending modes, full-pad modal masses and stiffnesses, film-face radial
    shapes), readable back with :func:`pad_basis` (checked) or ``tpjb.pad.PadBasis.from_netcdf``.
    ``mesh_file``: the mesh stage's film mesh, checked to be the one the basis is built on
    (:func:`check_film_mesh`).
    """
    from tpjb.bearing.flexible import pad_basis_for

    if mesh_file is not None:
        check_film_mesh(mesh_file, bearing)

    ds = pad_basis_for(bearing, int(modes_per_pad)).to_dataset()
    ds.attrs["status"] = f"pseudo-modal basis from tpjb.pad, {int(modes_per_pad)} coordinate(s) per pad"
    ds.attrs["bearing"] = bearing.name
    stamp_inputs(ds, PAD_BASIS_KIND, pad_basis_inputs(bearing, int(modes_per_pad)))
    return ds


def thermal_influence_dataset(bearing: Any, influence: Any = None) -> xr.Dataset:
    """The pad's thermal influence map (:class:`tpjb.pad.thermal.ThermalInfluence`) as a dataset:
    ``film`` (film_node, film_node_in) [m/K] and the ``leading``, ``back``, ``ambient`` and
    ``uniform`` vectors (film_node) [m/K]; attributes ``reference_temperature_c``, the pad
    model's ``fingerprint`` and the inputs stamp (module docstring). Read back with
    :func:`thermal_influence`.

    ``film`` is stored in single precision (half the file, 26 MB on the paper mesh, and half the
    reading of every grid point): its rounding, 6·10⁻⁸ of each entry, moves the film-face
    distortion by less than 10⁻¹² m. ``build_cpu_s`` records the CPU time of the build.
    ``influence``: the bearing's map already built (:func:`tpjb.bearing.ethd.thermal_influence_for`;
    the build times are then those of writing it into the dataset)."""
    from tpjb.bearing.ethd import thermal_influence_for

    t0, c0 = time.perf_counter(), time.process_time()
    inf = thermal_influence_for(bearing) if influence is None else influence
    dims = ("film_node",)
    ds = xr.Dataset(
        {"film": (("film_node", "film_node_in"), inf.film.astype(np.float32), {"units": "m K-1",
                  "long_name": "film-face radial distortion per unit film-face temperature"}),
         "leading": (dims, inf.leading, {"units": "m K-1"}),
         "back": (dims, inf.back, {"units": "m K-1"}),
         "ambient": (dims, inf.ambient, {"units": "m K-1"}),
         "uniform": (dims, inf.uniform, {"units": "m K-1",
                     "long_name": "distortion of a uniform unit temperature rise"})},
        attrs={"title": "tpjb pad thermal influence map", "bearing": bearing.name,
               "reference_temperature_c": float(inf.reference_temperature),
               "fingerprint": inf.fingerprint, "tpjb_version": __version__,
               "build_time_s": round(time.perf_counter() - t0, 2),
               "build_cpu_s": round(time.process_time() - c0, 2)})
    stamp_inputs(ds, THERMAL_INFLUENCE_KIND, thermal_influence_inputs(bearing))
    return ds


def thermal_influence(path: str | Path, bearing: Any = None) -> Any:
    """The :class:`tpjb.pad.thermal.ThermalInfluence` of a :func:`thermal_influence_dataset` file, for
    ``solve_point(..., thermal_influence=...)``; given ``bearing``, refused (:class:`PadFileError`)
    when built for another."""
    from tpjb.pad.thermal import ThermalInfluence

    ds = read_netcdf(path)
    if bearing is not None:
        check_inputs(ds, path, THERMAL_INFLUENCE_KIND, thermal_influence_inputs(bearing))
    return ThermalInfluence(film=ds["film"].values.astype(float), leading=ds["leading"].values,
                            back=ds["back"].values, ambient=ds["ambient"].values,
                            uniform=ds["uniform"].values,
                            reference_temperature=float(ds.attrs["reference_temperature_c"]),
                            fingerprint=str(ds.attrs["fingerprint"]))


def pad_basis(basis_file: str | Path, bearing: Any = None, modes_per_pad: int | None = None) -> Any:
    """The ``tpjb.pad.PadBasis`` of a :func:`modal_dataset` file, for ``solve_point(..., basis=...)``;
    given ``bearing`` and ``modes_per_pad``, refused (:class:`PadFileError`) when built for another
    bearing or mode count."""
    from tpjb.pad import PadBasis

    ds = read_netcdf(basis_file)
    if bearing is not None and modes_per_pad is not None:
        check_inputs(ds, basis_file, PAD_BASIS_KIND, pad_basis_inputs(bearing, int(modes_per_pad)))
    return PadBasis.from_dataset(ds)
