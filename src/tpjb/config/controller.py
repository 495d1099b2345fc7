"""Controller file (active lubrication) → validated frozen dataclasses in SI.

Keys and units (converted here, once)::

    name: str                              # optional
    description: str                       # optional
    bearings: all | [NAME, ...]            # rotor-file bearing names that are active (default all)
    bias_pressure_bar: 20                  # injection pressure the loop works about, (0, 1000]
    valve:
      order: 1 | 2                         # default 1
      bandwidth_hz: 100                    # (0, 1e5]
      gain: 1.0                            # static film pressure per commanded pressure, (0, 100]
      damping_ratio: 0.7                   # order 2 only, (0, 10]
      p_min_bar: 0                         # absolute limits of the injection line, [0, p_max_bar)
      p_max_bar: 60                        # (p_min_bar, 1000]; the bias must lie inside
    law:
      type: pd
      kp_n_m: 5.0e7                        # journal stiffness asked of each active bearing
      kd_n_s_m: 2.0e4                      # journal damping asked of each active bearing
    # or
    law:
      type: lqr
      displacement_scale_um: 10            # Bryson scales of Q and R, all > 0
      velocity_scale_mm_s: 5
      pressure_scale_bar: 5
      design_frequency_hz: synchronous     # condensation frequency of the design model, or a number

Every number must be finite and in its range; an error names the field, the value and the range.
See ``docs/active.md``.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from tpjb.config.errors import ConfigError, check_keys, choice, integer, number
from tpjb.config.rotor import _yaml11_floats
from tpjb.rotor.active import ServoValve
from tpjb.units import BAR


@dataclass(frozen=True)
class PDLaw:
    """PD on the journal at each active bearing: F_c = −k_p y − k_d y' [N/m, N s/m]."""

    kp: float
    kd: float


@dataclass(frozen=True)
class LQRLaw:
    """LQR weights (Bryson scales, SI) and the design model's condensation frequency [Hz] (None: Ω)."""

    displacement_scale: float
    velocity_scale: float
    pressure_scale: float
    design_frequency_hz: float | None = None


@dataclass(frozen=True)
class Controller:
    """A validated controller file.

    Attributes
    ----------
    name : label
    bearings : names of the active bearings, or None for all bearings of the rotor file
    p_bias : bias injection pressure [Pa]
    valve : the pads' servo-valve
    law : :class:`PDLaw` or :class:`LQRLaw`
    source : the file read
    """

    name: str
    bearings: tuple[str, ...] | None
    p_bias: float
    valve: ServoValve
    law: PDLaw | LQRLaw
    source: str | None = None

    @property
    def p_bias_bar(self) -> float:
        return self.p_bias / BAR


def load_controller(path: str | Path) -> Controller:
    """Read and validate a controller file (FileNotFoundError if absent, ConfigError if invalid)."""
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(2, "controller file not found", str(path))
    try:
        data = yaml.safe_load(path.read_text())
    except yaml.YAMLError as err:
        raise ConfigError("<file>", str(path), f"not valid YAML: {err}", source=str(path)) from None
    try:
        return controller_from_dict(data, source=str(path))
    except ConfigError as err:
        raise ConfigError(err.field, err.value, err.allowed, source=str(path)) from None


def controller_from_dict(data: Any, source: str | None = None) -> Controller:
    """Validate a parsed controller file."""
    data = _yaml11_floats(data)
    check_keys(data, "", ["bias_pressure_bar", "valve", "law"], ["name", "description", "bearings"])
    p_bias = number(data, "bias_pressure_bar", "", lo=0.0, hi=1000.0, lo_open=True)
    valve = _valve(data["valve"], p_bias)
    law = _law(data["law"])
    names = data.get("bearings", "all")
    if names == "all":
        bearings = None
    elif isinstance(names, list) and names and all(isinstance(n, str) and n for n in names):
        bearings = tuple(names)
    else:
        raise ConfigError("bearings", names, "must be 'all' or a non-empty list of bearing names")
    return Controller(name=str(data.get("name", "")), bearings=bearings, p_bias=p_bias * BAR, valve=valve,
                      law=law, source=source)


def _valve(d: Any, p_bias_bar: float) -> ServoValve:
    p = "valve"
    check_keys(d, p, ["bandwidth_hz", "p_max_bar"], ["order", "gain", "damping_ratio", "p_min_bar"])
    order = integer(d, "order", p, lo=1, hi=2, default=1)
    if order == 1 and "damping_ratio" in d:
        raise ConfigError("valve.damping_ratio", d["damping_ratio"], "only used with valve.order 2")
    p_max = number(d, "p_max_bar", p, lo=0.0, hi=1000.0, lo_open=True)
    p_min = number(d, "p_min_bar", p, lo=0.0, hi=p_max, hi_open=True, default=0.0)
    if not p_min < p_bias_bar < p_max:
        raise ConfigError("bias_pressure_bar", p_bias_bar,
                          f"must lie strictly inside the valve limits ({p_min:g}, {p_max:g}) bar")
    return ServoValve(bandwidth_hz=number(d, "bandwidth_hz", p, lo=0.0, hi=1e5, lo_open=True),
                      gain=number(d, "gain", p, lo=0.0, hi=100.0, lo_open=True, default=1.0),
                      order=order,
                      damping_ratio=number(d, "damping_ratio", p, lo=0.0, hi=10.0, lo_open=True,
                                           default=0.7),
                      p_min=p_min * BAR, p_max=p_max * BAR)


def _law(d: Any) -> PDLaw | LQRLaw:
    p = "law"
    if not isinstance(d, dict):
        raise ConfigError(p, d, "must be a mapping with a 'type' (pd or lqr)")
    kind = choice(d, "type", p, ["pd", "lqr"])
    if kind == "pd":
        check_keys(d, p, ["type", "kp_n_m", "kd_n_s_m"])
        return PDLaw(kp=number(d, "kp_n_m", p, lo=-1e12, hi=1e12),
                     kd=number(d, "kd_n_s_m", p, lo=-1e9, hi=1e9))
    check_keys(d, p, ["type", "displacement_scale_um", "velocity_scale_mm_s", "pressure_scale_bar"],
               ["design_frequency_hz"])
    f = d.get("design_frequency_hz", "synchronous")
    freq = None if f == "synchronous" else number(d, "design_frequency_hz", p, lo=0.0, hi=1e5)
    def scale(key: str, hi: float) -> float:
        return number(d, key, p, lo=0.0, hi=hi, lo_open=True)

    return LQRLaw(displacement_scale=scale("displacement_scale_um", 1e6) * 1e-6,
                  velocity_scale=scale("velocity_scale_mm_s", 1e6) * 1e-3,
                  pressure_scale=scale("pressure_scale_bar", 1000.0) * BAR, design_frequency_hz=freq)
