"""The coefficient database's schema: variables, units, and the attributes that reproduce a point.

Naming: the JSON key of docs/contracts.md without its unit suffix (``h_min_m`` → ``h_min``); the
unit goes into the ``units`` attribute (UDUNITS spelling), a ``long_name`` beside it. ``K_reduced``
and ``C_reduced`` have dims ``(row, col)`` with coordinates ``x``, ``y``; the full matrices have
dims ``(dof_row, dof_col)`` labelled by the ``dofs`` names.

Global attributes carry what reproduces any point with ``tpjb solve`` (:data:`REPRO_ATTRS`), the
CF attributes, ``config_hash`` (of the reproduction attributes) and, when the bearing file can be
read, ``bearing_sha256`` (hash of the file's *contents*), ``assembled_clearance_m`` (C_b) and
``pad_clearance_m`` (C_p).
"""

from __future__ import annotations

import hashlib
import json
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from tpjb import __version__
from tpjb.io.netcdf import CONVENTIONS

__all__ = ["AXES", "CONVENTIONS", "KIND", "REPRO_ATTRS", "VARIABLES", "VARIABLE_BY_NAME", "Variable",
           "bearing_attrs", "config_hash", "global_attrs", "solve_command"]

#: The ``kind`` attribute of a grid database.
KIND = "database"


@dataclass(frozen=True)
class Variable:
    """How one JSON key of the solver result becomes a database variable."""

    key: str  # JSON key (docs/contracts.md)
    name: str  # database variable name
    units: str  # UDUNITS string
    long_name: str
    kind: str = "scalar"  # scalar | axis | pad | matrix2 | full


VARIABLES: tuple[Variable, ...] = (
    Variable("journal_position_m", "journal_position", "m",
             "journal centre position in the bearing frame (x horizontal, y up)", "axis"),
    Variable("eccentricity_ratio", "eccentricity_ratio", "1",
             "eccentricity ratio e/C_b (assembled clearance)"),
    Variable("attitude_angle_deg", "attitude_angle", "degree",
             "attitude angle from the load direction to the journal displacement, positive with rotation"),
    Variable("h_min_m", "h_min", "m", "minimum film thickness"),
    Variable("p_max_pa", "p_max", "Pa", "maximum film pressure"),
    Variable("T_max_c", "T_max", "degree_Celsius", "maximum film temperature"),
    Variable("T_mean_c", "T_mean", "degree_Celsius", "mean film temperature"),
    Variable("T_pad_max_c", "T_pad_max", "degree_Celsius", "peak pad metal temperature (ETHD)"),
    Variable("power_loss_w", "power_loss", "W", "friction power loss"),
    Variable("flow_side_m3_s", "flow_side", "m3 s-1", "side leakage flow"),
    Variable("flow_injected_m3_s", "flow_injected", "m3 s-1", "flow injected through the pad holes"),
    Variable("pad_tilt_rad", "pad_tilt", "rad", "pad tilt angle about the pivot line", "pad"),
    Variable("K_reduced_n_m", "K_reduced", "N m-1",
             "synchronously reduced stiffness coefficients (f = f0 - K q - C dq/dt)", "matrix2"),
    Variable("C_reduced_n_s_m", "C_reduced", "N s m-1",
             "synchronously reduced damping coefficients (f = f0 - K q - C dq/dt)", "matrix2"),
    Variable("K_full", "K_full", "1",
             "full stiffness matrix over journal and pad coordinates (SI, per dof: N/m, N, N m/rad, ...)",
             "full"),
    Variable("C_full", "C_full", "1",
             "full damping matrix over journal and pad coordinates (SI, per dof: N s/m, ...)", "full"),
    Variable("M_full", "M_full", "1",
             "full mass matrix over journal and pad coordinates (pad modal masses; tilt: kg m2)", "full"),
)
VARIABLE_BY_NAME = {v.name: v for v in VARIABLES}

#: Attributes that, with speed and injection pressure, reproduce a point with ``tpjb solve``.
REPRO_ATTRS = ("bearing_file", "load_n", "load_angle_deg", "physics", "modes_per_pad", "cavitation",
               "mesh", "viscosity_pa_s")

AXES = ["x", "y"]


# ----------------------------------------------------------------------------------------------
# attributes


def config_hash(settings: Mapping[str, Any]) -> str:
    """Short SHA-256 of a settings mapping (sorted-key JSON), to tell databases apart."""
    text = json.dumps(settings, sort_keys=True, default=str)
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def global_attrs(*, bearing_file: str, load_n: float, load_angle_deg: float = 270.0,
                 physics: str = "ethd", modes_per_pad: int = 1, cavitation: str = "gumbel",
                 mesh: Mapping[str, Any] | None = None, viscosity_pa_s: float | None = None,
                 title: str = "tpjb bearing coefficient database",
                 extra: Mapping[str, Any] | None = None) -> dict[str, Any]:
    """Global attributes of a point file or database (CF + what reproduces a point).

    Parameters
    ----------
    bearing_file : path of the bearing YAML, as passed to ``tpjb solve``.
    load_n : static load on the bearing [N].
    load_angle_deg : direction the load acts in [deg from +x], 270 = −y.
    physics, modes_per_pad, cavitation : solver options (docs/contracts.md).
    mesh : film/pad mesh override (``None``: the bearing file's ``mesh:`` block).
    viscosity_pa_s : constant viscosity for isothermal runs [Pa s], ``None`` otherwise.
    extra : further attributes (must be NetCDF-compatible: str, int, float).
    """
    repro = {"bearing_file": str(bearing_file), "load_n": float(load_n),
             "load_angle_deg": float(load_angle_deg), "physics": str(physics),
             "modes_per_pad": int(modes_per_pad), "cavitation": str(cavitation),
             "mesh": json.dumps(dict(mesh) if mesh else None, sort_keys=True),
             "viscosity_pa_s": json.dumps(viscosity_pa_s)}
    attrs: dict[str, Any] = {
        "Conventions": CONVENTIONS,
        "title": title,
        "source": f"tpjb {__version__} (tpjb.bearing.solve_point)",
        "history": f"created by tpjb {__version__} tpjb.database",
        "references": "Cerda Varela & Santos (2012), Mechanics & Industry 13, 17-30",
        "tpjb_version": __version__,
        **repro,
        "config_hash": config_hash(repro),
    }
    if extra:
        attrs.update(extra)
    return attrs


def solve_command(attrs: Mapping[str, Any], speed_rpm: float, p_inj_bar: float) -> str:
    """The ``tpjb solve`` command line that reproduces one point of a database with ``attrs``."""
    cmd = (f"tpjb solve {attrs['bearing_file']} --speed-rpm {speed_rpm:g} --load-n {attrs['load_n']:.12g} "
           f"--load-angle-deg {attrs['load_angle_deg']:g} --p-inj-bar {p_inj_bar:g} "
           f"--physics {attrs['physics']} --modes-per-pad {attrs['modes_per_pad']} "
           f"--cavitation {attrs['cavitation']}")
    visc = json.loads(attrs.get("viscosity_pa_s", "null"))
    if visc is not None and attrs["physics"] == "isothermal":      # thd/ethd compute μ(T)
        cmd += f" --viscosity-pa-s {visc:g}"
    mesh = json.loads(attrs.get("mesh", "null"))
    if mesh:
        cmd += f"  # mesh override {mesh} (tpjb.config.load_bearing(..., mesh=...))"
    return cmd




def bearing_attrs(bearing_file: str | Path, bearing: Any = None) -> dict[str, Any]:
    """What identifies the bearing a point was solved for, beyond its path: ``bearing_sha256``
    (SHA-256 of the file's contents; absent when the file cannot be read) and, given the loaded
    ``bearing`` (``tpjb.config.load_bearing``), ``assembled_clearance_m`` (C_b) and
    ``pad_clearance_m`` (C_p) [m]."""
    out: dict[str, Any] = {}
    path = Path(bearing_file)
    if path.is_file():
        out["bearing_sha256"] = hashlib.sha256(path.read_bytes()).hexdigest()
    if bearing is not None:
        out["assembled_clearance_m"] = float(bearing.assembled_clearance)
        out["pad_clearance_m"] = float(bearing.pad_clearance)
    return out
