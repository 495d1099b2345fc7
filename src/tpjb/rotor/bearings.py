"""Bearings and other linear supports in the rotor model (docs/theory/coefficients.md, paper eq. 11).

A support is a node plus a :class:`CoefficientModel`, anything with

    coefficients(speed_rpm, load_n, p_inj_bar) -> tpjb.coefficients.BearingCoefficients

``load_n`` is the static load the bearing carries [N], acting in −y (from :mod:`tpjb.rotor.statics`);
``p_inj_bar`` the injection pressure. Implementations here:

* :class:`ConstantBearing` — fixed 2×2 K, C (seals, simple supports, tests);
* :class:`TabulatedBearing` — 2×2 K, C against speed, linear interpolation, held constant and
  warned (:class:`ExtrapolationWarning`) outside the table (docs/contracts.md rotor-file form);
* :class:`FullSetBearing` — a fixed full coefficient set with pad DOFs, or a table of them against
  speed (precomputed solver output, synthetic sets);
* :class:`SolvedBearing` — a bearing file solved by ``tpjb.bearing.solve_point`` at each
  (speed, load, injection pressure), cached;
* :class:`SurrogateBearing` — adapter for a predictor with
  ``predict(speed_rpm=..., p_inj_bar=...)`` returning a Dataset with ``K_reduced``/``C_reduced``
  (dims ``row``, ``col``); the surrogate itself lives in ``tpjb.surrogate``.

:func:`tilting_pad_set` builds a full set from per-pad film coefficients with Lund's kinematics
(rigid tilting pads on line pivots, docs/theory/coefficients.md); used for tests and benchmarks when no solver
output is at hand.
"""

from __future__ import annotations

import warnings
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol, runtime_checkable

import numpy as np

from tpjb.coefficients import BearingCoefficients


class ExtrapolationWarning(UserWarning):
    """A tabulated bearing was asked for a speed outside its table (value held at the end)."""


@runtime_checkable
class CoefficientModel(Protocol):
    """Anything that gives a bearing's linearised coefficients at an operating point."""

    def coefficients(self, speed_rpm: float, load_n: float, p_inj_bar: float) -> BearingCoefficients:
        """Coefficient set at speed [rpm], static load [N, acting in −y], injection pressure [bar]."""
        ...


def two_by_two(K: np.ndarray, C: np.ndarray) -> BearingCoefficients:
    """A journal-only coefficient set (no pad DOFs) from 2×2 K [N/m] and C [N s/m]."""
    return BearingCoefficients(dofs=("x", "y"), K=np.asarray(K, float), C=np.asarray(C, float),
                               M=np.zeros((2, 2)))


@dataclass(frozen=True)
class ConstantBearing:
    """Speed-independent 2×2 coefficients [N/m, N s/m]."""

    K: np.ndarray
    C: np.ndarray

    def coefficients(self, speed_rpm: float, load_n: float, p_inj_bar: float) -> BearingCoefficients:
        return two_by_two(self.K, self.C)


@dataclass(frozen=True)
class TabulatedBearing:
    """2×2 coefficients tabulated against speed.

    Attributes
    ----------
    speeds_rpm : (n,) ascending
    K, C : (n, 2, 2) [N/m], [N s/m]
    """

    speeds_rpm: np.ndarray
    K: np.ndarray
    C: np.ndarray

    def coefficients(self, speed_rpm: float, load_n: float, p_inj_bar: float) -> BearingCoefficients:
        s = _table_speed(self.speeds_rpm, speed_rpm)
        return two_by_two(_interp(self.speeds_rpm, self.K, s), _interp(self.speeds_rpm, self.C, s))


@dataclass(frozen=True)
class FullSetBearing:
    """Full coefficient sets (with pad DOFs) at fixed speeds, interpolated linearly in speed.

    One set means constant coefficients. All sets must share their ``dofs``.
    """

    sets: tuple[BearingCoefficients, ...]
    speeds_rpm: tuple[float, ...] = ()

    def __post_init__(self) -> None:
        if len(self.sets) == 0:
            raise ValueError("FullSetBearing needs at least one coefficient set")
        if len(self.sets) > 1 and len(self.speeds_rpm) != len(self.sets):
            raise ValueError("give one speed per coefficient set")
        if any(s.dofs != self.sets[0].dofs for s in self.sets):
            raise ValueError("all coefficient sets must have the same dofs")

    def coefficients(self, speed_rpm: float, load_n: float, p_inj_bar: float) -> BearingCoefficients:
        if len(self.sets) == 1:
            return self.sets[0]
        sp = np.asarray(self.speeds_rpm, float)
        s = _table_speed(sp, speed_rpm)
        stack = {k: np.stack([getattr(c, k) for c in self.sets]) for k in ("K", "C", "M")}
        return BearingCoefficients(dofs=self.sets[0].dofs, **{k: _interp(sp, v, s) for k, v in stack.items()})


@dataclass
class SolvedBearing:
    """A bearing file solved by tpjb at each operating point (lazy import of ``tpjb.bearing``).

    Results are cached per (speed, load, injection pressure), rounded to 1e-6 in each. A point
    that does not converge raises ``RuntimeError`` (never used silently).

    A hydrodynamic bearing has no film at standstill: below ``min_speed_rpm`` the coefficients of
    ``min_speed_rpm`` are used (with an :class:`ExtrapolationWarning`), so that a Campbell diagram
    can start at 0 rpm. A negative load (the bearing pulled up) is solved as its magnitude acting
    in the opposite direction.

    With ``table_rpm`` the bearing is solved only at those speeds (for the load and pressure
    asked) and the full coefficient sets are interpolated linearly in speed between them (held,
    with a warning, outside): a Bode plot over 100 speeds then costs a dozen solves.

    Attributes
    ----------
    bearing : the object returned by ``tpjb.config.load_bearing``
    physics, viscosity_pa_s, modes_per_pad, cavitation : passed to ``solve_point``
    load_angle_deg : direction of the static load (270 = −y)
    pad_modes : precomputed pad modal basis (``tpjb.pad.basis.PadBasis``) for flexible
        pads, passed as ``solve_point(..., basis=)``; None: the solver builds the basis it needs
        (rigid tilting pads for ``modes_per_pad = 1``)
    """

    bearing: Any
    physics: str = "isothermal"
    viscosity_pa_s: float | None = None
    modes_per_pad: int = 1
    cavitation: str = "gumbel"
    load_angle_deg: float = 270.0
    min_speed_rpm: float = 500.0
    table_rpm: tuple[float, ...] | None = None
    pad_modes: Any = None
    _cache: dict = field(default_factory=dict, repr=False)

    def result(self, speed_rpm: float, load_n: float, p_inj_bar: float) -> Any:
        """The solver's result object at the point (cached)."""
        key = (round(float(speed_rpm), 6), round(float(load_n), 6), round(float(p_inj_bar), 6))
        if key not in self._cache:
            from tpjb.bearing import solve_point

            angle = self.load_angle_deg if load_n >= 0 else (self.load_angle_deg + 180.0) % 360.0
            res = solve_point(self.bearing, speed_rpm=float(speed_rpm), load_n=abs(float(load_n)),
                              load_angle_deg=angle, p_inj_bar=float(p_inj_bar),
                              physics=self.physics, viscosity_pa_s=self.viscosity_pa_s,
                              modes_per_pad=self.modes_per_pad, cavitation=self.cavitation,
                              basis=self.pad_modes)
            if not getattr(res, "converged", False):
                raise RuntimeError(f"bearing did not converge at {speed_rpm} rpm, {load_n} N, "
                                   f"{p_inj_bar} bar")
            self._cache[key] = res
        return self._cache[key]

    def coefficients(self, speed_rpm: float, load_n: float, p_inj_bar: float) -> BearingCoefficients:
        if speed_rpm < self.min_speed_rpm:
            warnings.warn(f"no hydrodynamic film at {speed_rpm:g} rpm: bearing coefficients of "
                          f"{self.min_speed_rpm:g} rpm used", ExtrapolationWarning, stacklevel=2)
            speed_rpm = self.min_speed_rpm
        if self.table_rpm is None:
            return self.result(speed_rpm, load_n, p_inj_bar).coefficients
        sets = tuple(self.result(s, load_n, p_inj_bar).coefficients for s in self.table_rpm)
        return FullSetBearing(sets, tuple(self.table_rpm)).coefficients(speed_rpm, load_n, p_inj_bar)


@dataclass
class SurrogateBearing:
    """Reduced 2×2 coefficients from a fitted surrogate (hook for ``tpjb.surrogate``).

    ``predictor.predict(speed_rpm=..., p_inj_bar=...)`` must return a mapping (xarray Dataset)
    with ``K_reduced`` and ``C_reduced`` of dims (row, col) [N/m, N s/m]. The load is the one the
    surrogate was trained for (``load_n`` [N], checked, one warning if the rotor's differs) and is
    not passed. A predictor with a training box (``x_lo``, ``x_hi`` over speed [rpm] and pressure
    [bar]) is held at its edge outside it, with one :class:`ExtrapolationWarning` per side.
    """

    predictor: Any
    load_n: float | None = None
    label: str = "surrogate"
    _warned: set = field(default_factory=set, repr=False)

    def coefficients(self, speed_rpm: float, load_n: float, p_inj_bar: float) -> BearingCoefficients:
        warn_load(load_n, self.load_n, self.label, self._warned)
        s, p = float(speed_rpm), float(p_inj_bar)
        lo, hi = getattr(self.predictor, "x_lo", None), getattr(self.predictor, "x_hi", None)
        if lo is not None and hi is not None:
            s = held(s, float(lo[0]), float(hi[0]), "speed", "rpm", self.label, self._warned)
            p = held(p, float(lo[1]), float(hi[1]), "p_inj_bar", "bar", self.label, self._warned)
        ds = self.predictor.predict(speed_rpm=s, p_inj_bar=p)
        K = np.asarray(ds["K_reduced"].transpose("row", "col").values, float).reshape(2, 2)
        C = np.asarray(ds["C_reduced"].transpose("row", "col").values, float).reshape(2, 2)
        return two_by_two(K, C)


@dataclass(frozen=True)
class Support:
    """A bearing, seal or other linear support at a rotor node.

    Attributes
    ----------
    node : rotor node (numbered as in the rotor file)
    model : the coefficient model
    name : label for reports
    carries_load : True for bearings (they take the static weight, :mod:`tpjb.rotor.statics`);
        False for seals and similar supports.
    """

    node: int
    model: CoefficientModel
    name: str = ""
    carries_load: bool = True


def tilting_pad_set(pivot_angles_rad: Sequence[float], k_radial: Sequence[float],
                    c_radial: Sequence[float], k_tangential: float | Sequence[float] = 0.0,
                    c_tangential: float | Sequence[float] = 0.0, pivot_radius: float = 0.0612,
                    tilt_inertia: float = 8.13e-5, bending: Sequence[tuple[float, float, float]] = ()
                    ) -> BearingCoefficients:
    """Full coefficient set of rigid tilting pads with Lund's kinematics (docs/theory/coefficients.md).

    Pad k at pivot angle θ_k has the radial unit vector ``e = (cos θ, sin θ)`` and the tangential
    ``t = (−sin θ, cos θ)``. Its film sees the radial approach ``r = e·u`` and the tangential
    slip ``ξ = t·u + R_piv δ`` (journal displacement u, tilt δ); the film forces are
    ``−k_r r − c_r r'`` radially and ``−k_t ξ − c_t ξ'`` tangentially, the tilt moment is
    ``R_piv`` times the tangential force. Optional bending coordinates per pad
    ``(modal stiffness [N/m], modal mass [kg], film coupling [-])`` couple to r with the given
    fraction of the radial film stiffness.

    Parameters
    ----------
    pivot_angles_rad : pivot angles from +x, ccw [rad]
    k_radial, c_radial : per-pad radial film stiffness [N/m] and damping [N s/m]
    k_tangential, c_tangential : tangential film stiffness/damping (0 for Lund's ideal pad)
    pivot_radius : R_piv [m]
    tilt_inertia : pad inertia about the pivot line [kg m²]
    bending : one tuple per pad or empty

    Returns
    -------
    BearingCoefficients with dofs ``x, y, pad1_tilt[, pad1_mode1], pad2_tilt, …``.
    """
    n = len(pivot_angles_rad)
    kt = np.broadcast_to(np.asarray(k_tangential, float), (n,))
    ct = np.broadcast_to(np.asarray(c_tangential, float), (n,))
    dofs = ["x", "y"]
    for k in range(n):
        dofs.append(f"pad{k + 1}_tilt")
        if bending:
            dofs.append(f"pad{k + 1}_mode1")
    m = len(dofs)
    K, C, M = np.zeros((m, m)), np.zeros((m, m)), np.zeros((m, m))
    col = 2
    for k, th in enumerate(pivot_angles_rad):
        e = np.zeros(m)
        t = np.zeros(m)
        e[:2] = np.cos(th), np.sin(th)
        t[:2] = -np.sin(th), np.cos(th)
        t[col] = pivot_radius
        M[col, col] = tilt_inertia
        if bending:
            kb, mb, frac = bending[k]
            b = col + 1
            e[b] = -frac                      # bending opens the film: reduces the approach
            K[b, b] += kb
            M[b, b] = mb
        K += k_radial[k] * np.outer(e, e) + kt[k] * np.outer(t, t)
        C += c_radial[k] * np.outer(e, e) + ct[k] * np.outer(t, t)
        col += 2 if bending else 1
    return BearingCoefficients(dofs=tuple(dofs), K=K, C=C, M=M)


def _table_speed(speeds: np.ndarray, speed: float) -> float:
    lo, hi = float(speeds[0]), float(speeds[-1])
    if speed < lo or speed > hi:
        warnings.warn(f"speed {speed:g} rpm outside the bearing table [{lo:g}, {hi:g}] rpm; "
                      "coefficients held at the nearest end", ExtrapolationWarning, stacklevel=3)
        return min(max(speed, lo), hi)
    return float(speed)


def _interp(x: np.ndarray, table: np.ndarray, s: float) -> np.ndarray:
    x = np.asarray(x, float)
    table = np.asarray(table, float)
    if x.size == 1:
        return table[0].copy()
    j = int(np.clip(np.searchsorted(x, s) - 1, 0, x.size - 2))
    w = (s - x[j]) / (x[j + 1] - x[j])
    return (1 - w) * table[j] + w * table[j + 1]


#: Relative difference of the rotor's static load from the database's above which it is warned.
LOAD_RTOL = 0.02


def warn_load(load_n: float, stored_n: float | None, label: str, warned: set) -> None:
    """One :class:`ExtrapolationWarning` when the rotor's static load [N] differs from the stored one."""
    if stored_n is None or "load" in warned or not np.isfinite(stored_n) or stored_n == 0:
        return
    if abs(abs(load_n) - stored_n) > LOAD_RTOL * abs(stored_n):
        warned.add("load")
        warnings.warn(f"{label}: stored for a static load of {stored_n:g} N, the rotor puts "
                      f"{abs(load_n):.4g} N on it (stored coefficients used)", ExtrapolationWarning,
                      stacklevel=3)


def held(value: float, lo: float, hi: float, what: str, unit: str, label: str, warned: set) -> float:
    """``value`` clipped to [lo, hi]; outside, one :class:`ExtrapolationWarning` per side."""
    if lo <= value <= hi:
        return float(value)
    side = "below" if value < lo else "above"
    if (what, side) not in warned:
        warned.add((what, side))
        warnings.warn(f"{label}: {what} {value:g} {unit} {side} the stored range [{lo:g}, {hi:g}] {unit}; "
                      f"coefficients held at {min(max(value, lo), hi):g} {unit}", ExtrapolationWarning,
                      stacklevel=4)
    return float(min(max(value, lo), hi))
