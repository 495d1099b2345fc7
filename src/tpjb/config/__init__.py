"""Typed, validated input (frozen dataclasses in SI) and the one error type for bad input."""

from tpjb.config.bearing import (
    Bearing,
    Injection,
    MeshSpec,
    Oil,
    PadMaterial,
    Pads,
    Thermal,
    bearing_from_dict,
    load_bearing,
)
from tpjb.config.errors import ConfigError
from tpjb.config.rotor import load_rotor

__all__ = ["Bearing", "ConfigError", "Injection", "MeshSpec", "Oil", "PadMaterial", "Pads", "Thermal",
           "bearing_from_dict", "load_bearing",
           "load_rotor"]
