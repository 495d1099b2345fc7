"""Unit conversions at the boundary (files, command line, pipeline keys) — the one home of each factor.

Everything inside the library is SI; the bearing, rotor and pipeline files say rpm, bar, mm, µm,
GPa, MPa in their key names. Multiply a file value by the constant to get SI, divide an SI value
by it to write a file value: ``speed [rad/s] = speed_rpm * RPM``, ``p [Pa] = p_bar * BAR``.

The pipeline names its grid points by integer keys — the speed in whole rpm and the injection
pressure in whole kPa (``rpm~9000/pinj~2000`` is 9000 rpm, 20 bar): :func:`rpm_key`,
:func:`kpa_key`, :func:`bar_of_kpa_key` and :func:`point_key` make and read them.
"""

from __future__ import annotations

import math

RPM = 2.0 * math.pi / 60.0     #: rad/s per rpm
BAR = 1e5                      #: Pa per bar
KPA = 1e3                      #: Pa per kPa
MM = 1e-3                      #: m per mm
UM = 1e-6                      #: m per µm
GPA = 1e9                      #: Pa per GPa
MPA = 1e6                      #: Pa per MPa
KPA_PER_BAR = BAR / KPA        #: 100 kPa per bar


def rpm_key(speed_rpm: float) -> int:
    """The pipeline's speed key: the speed [rpm] rounded to a whole rpm."""
    return int(round(float(speed_rpm)))


def kpa_key(p_bar: float) -> int:
    """The pipeline's pressure key: the injection pressure [bar] as a whole number of kPa."""
    return int(round(float(p_bar) * KPA_PER_BAR))


def bar_of_kpa_key(key: int | str) -> float:
    """The injection pressure [bar] of a pressure key [kPa] (inverse of :func:`kpa_key`)."""
    return int(key) / KPA_PER_BAR


def point_key(speed_rpm: float, p_bar: float) -> str:
    """``rpm~<rpm>/pinj~<kPa>``: the name of a grid point in the pipeline's files."""
    return f"rpm~{rpm_key(speed_rpm)}/pinj~{kpa_key(p_bar)}"
