"""Typed, validated input (frozen dataclasses in SI) and the one error type for bad input.

The readers load on first use (PEP 562), so that :mod:`tpjb.config.errors` can be imported by the
physics modules that report bad input without loading the bearing reader, which itself uses the
physics' viscosity law (:mod:`tpjb.film.viscosity`).
"""

from __future__ import annotations

from tpjb.config.errors import ConfigError

_BEARING = ("Bearing", "InjectionHoles", "MeshSpec", "Oil", "PadMaterial", "Pads", "Thermal",
            "bearing_from_dict", "load_bearing")

__all__ = ["ConfigError", *_BEARING, "load_rotor"]


def __getattr__(name: str) -> object:  # PEP 562: the readers (and tpjb.rotor) only when used
    if name in _BEARING:
        from tpjb.config import bearing

        return getattr(bearing, name)
    if name == "load_rotor":
        from tpjb.config.rotor import load_rotor

        return load_rotor
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
