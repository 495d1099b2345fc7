"""Content-addressed user cache of pad data, for ``tpjb solve``: the pad's pseudo-modal basis
(``pad-basis-*.npz``) and the thermal distortion map of the energy mesh's pad
(``energy-pad-distortion-*.npy``, :class:`tpjb.pad.thermal.DistortionMap`), both uncompressed NumPy
files read in milliseconds.

Location: ``$XDG_CACHE_HOME/tpjb``, default ``~/.cache/tpjb``. An entry is named by the kind of data
and a fingerprint — SHA-256 of the canonical JSON of everything the data depend on (journal radius,
clearances, pad geometry, pad material, mesh block, hole layout; for the basis the number of modes and
the axial count of its pad mesh, for the distortion map the energy-mesh setting and a digest of its pad
mesh; and the entry format) — so a changed input is a new entry and a stale one is never read.
An entry that cannot be read (truncated, corrupt, from another format) is rebuilt and replaced.
Entries are written atomically (:func:`tpjb.io.atomic.atomic_path`): two processes filling the same
entry at once each rename a complete file onto it, and a reader sees either or the other.

The library leaves the cache off (the pipeline keeps its own files); the ``tpjb solve`` command turns
it on unless ``--no-cache`` is given.
"""

from __future__ import annotations

import hashlib
import json
import logging
import os
from collections.abc import Callable
from dataclasses import asdict, is_dataclass
from pathlib import Path
from typing import Any, TypeVar

from tpjb.io.atomic import atomic_path

log = logging.getLogger(__name__)
T = TypeVar("T")

#: entry format; bump when what an entry holds changes
FORMAT = 2
_ENABLED = False


def cache_dir() -> Path:
    """``$XDG_CACHE_HOME/tpjb`` (default ``~/.cache/tpjb``)."""
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "tpjb"


def enable(on: bool = True) -> None:
    """Turn the user cache on or off for this process (off by default)."""
    global _ENABLED
    _ENABLED = bool(on)


def enabled() -> bool:
    """Whether :func:`cached` reads and writes the user cache."""
    return _ENABLED


def plain(obj: Any) -> Any:
    """``obj`` as plain JSON values (dataclasses as dicts, arrays as lists, floats by ``repr``)."""
    if is_dataclass(obj) and not isinstance(obj, type):
        return plain(asdict(obj))
    if isinstance(obj, dict):
        return {str(k): plain(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [plain(v) for v in obj]
    if hasattr(obj, "tolist"):
        return plain(obj.tolist())
    if isinstance(obj, float):
        return repr(obj)            # every digit: 0.1 and 0.1000000001 are different inputs
    return obj


def fingerprint(kind: str, inputs: dict[str, Any]) -> str:
    """SHA-256 (hex) of the canonical JSON of ``kind``, :data:`FORMAT` and ``inputs``."""
    text = json.dumps({"kind": kind, "format": FORMAT, "inputs": plain(inputs)}, sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()


def pad_inputs(bearing: Any) -> dict[str, Any]:
    """The pad's geometry, material and meshes: journal radius, clearances, pad geometry, pad
    material, mesh block and hole layout (the film mesh follows from these)."""
    inj = bearing.injection
    return {"journal_radius": bearing.journal_radius, "pad_clearance": bearing.pad_clearance,
            "assembled_clearance": bearing.assembled_clearance, "pads": bearing.pads,
            "pad_material": bearing.pad_material, "mesh": bearing.mesh,
            "holes": bearing.hole_centres() if inj is not None else [],
            "hole_diameter": inj.diameter if inj is not None else 0.0}


def pad_basis_inputs(bearing: Any, n_modes: int) -> dict[str, Any]:
    """Everything the pad's modal basis depends on: :func:`pad_inputs` and the number of modes."""
    return {**pad_inputs(bearing), "n_modes": int(n_modes)}


def energy_pad_inputs(bearing: Any, pad_mesh: Any) -> dict[str, Any]:
    """Everything the thermal distortion map of the energy mesh's pad depends on: :func:`pad_inputs`,
    the ``thermal.energy_mesh`` setting and a digest of that pad mesh (nodes, connectivity, film face
    and constrained node sets), so that a changed energy-mesh rule is a new entry."""
    from tpjb.digest import content_digest

    sets = [(k, pad_mesh.node_sets[k]) for k in ("pivot", "pivot_strip", "symmetry")
            if k in pad_mesh.node_sets]
    return {**pad_inputs(bearing), "energy_mesh": bearing.thermal.energy_mesh,
            "pad_mesh": content_digest(pad_mesh.coords, pad_mesh.conn, pad_mesh.film_to_pad,
                                       *(a for kv in sets for a in kv))}


def cached(kind: str, inputs: dict[str, Any], build: Callable[[], T], save: Callable[[T, Path], None],
           load: Callable[[Path], T], suffix: str = ".nc") -> T:
    """``build()``, or the cached entry of (``kind``, ``inputs``) where the cache is on.

    ``save(obj, path)`` writes an entry, ``load(path)`` reads one back (any exception: the entry is
    treated as corrupt, rebuilt and replaced). A cache directory that cannot be written only costs
    the rebuild next time (logged).
    """
    if not _ENABLED:
        return build()
    path = cache_dir() / f"{kind}-{fingerprint(kind, inputs)[:32]}{suffix}"
    if path.is_file():
        try:
            return load(path)
        except Exception as err:                       # corrupt or foreign: rebuild below
            log.warning("cache entry %s unreadable (%s); rebuilding it", path, err)
    obj = build()
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        with atomic_path(path) as tmp:
            save(obj, tmp)
    except OSError as err:
        log.warning("could not write cache entry %s: %s", path, err)
    return obj
