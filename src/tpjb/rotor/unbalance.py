"""Synchronous unbalance response and the API 617 figures (docs/rotor.md).

Unbalance ``U`` [kg m] at a node with phase ϕ, CCW rotation: ``F_x = UΩ² e^{iϕ}``,
``F_y = −i UΩ² e^{iϕ}`` (so that ``x = UΩ² cos(Ωt + ϕ)…`` leads y by 90°). At each speed
``[K − Ω²M + iΩ(C + ΩG)] Q = F`` with the bearings evaluated at that speed: the full coefficient
sets with pad DOFs (default) or their synchronously reduced 2×2 sets, which give the same response
to round-off (the condensation is exact at s = iΩ).

At the probe node the response ``x = Re(X e^{iΩt})``, ``y = Re(Y e^{iΩt})`` splits into forward
``(X + iY)/2`` and backward ``(X − iY)/2`` circles; the major-axis peak-to-peak amplitude is
``2a = |X + iY| + |X − iY|``. The reported phase is the phase of the forward component,
``arg(X + iY)``, relative to the unbalance (lag negative).

API 617 (via API 684; docs/rotor.md):

* amplitude limit ``A1 = 25.4 √(12000/N_mc)`` µm pk-pk, N_mc the maximum continuous speed; by
  default capped at 25.4 µm as the standard is commonly quoted (``cap=False`` gives the bare formula);
* critical speeds: local maxima of the response amplitude (refined by a parabola through the
  three grid points about the peak);
* amplification factor by the half-power method ``AF = N_c / (N_2 − N_1)``, N_1, N_2 the speeds
  where the amplitude equals 0.707 of the peak (linear interpolation; NaN if a side is not
  resolved within the speed range);
* separation margin required when AF ≥ 2.5: ``min(16, 17 (1 − 1/(AF − 1.5)))`` % for a critical
  below the minimum operating speed, ``min(26, 10 + 17 (1 − 1/(AF − 1.5)))`` % above the maximum;
  0 when AF < 2.5. Actual margin: ``100 (N_min − N_c)/N_min`` below, ``100 (N_c − N_max)/N_max``
  above, negative inside the range.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from tpjb.rotor.system import RPM, RotorSystem

G_MM = 1e-6  # kg m per g mm


@dataclass(frozen=True)
class Unbalance:
    """One unbalance: node, magnitude [kg m], phase [rad], name."""

    node: int
    magnitude: float
    phase: float = 0.0
    name: str = ""


@dataclass(frozen=True)
class UnbalanceResponse:
    """Synchronous response at a probe node.

    Attributes
    ----------
    speeds_rpm : (s,)
    probe_node : node number
    X, Y : (s,) complex amplitudes of x and y at the probe [m]
    amplitude_pkpk : (s,) major-axis peak-to-peak amplitude [m]
    phase_deg : (s,) phase of the forward component [deg]
    """

    speeds_rpm: np.ndarray
    probe_node: int
    X: np.ndarray
    Y: np.ndarray

    @property
    def forward(self) -> np.ndarray:
        """Forward circular component ``(X + iY)/2`` [m]."""
        return (self.X + 1j * self.Y) / 2

    @property
    def backward(self) -> np.ndarray:
        """Backward circular component ``(X − iY)/2`` [m]."""
        return (self.X - 1j * self.Y) / 2

    @property
    def amplitude_pkpk(self) -> np.ndarray:
        return np.abs(self.X + 1j * self.Y) + np.abs(self.X - 1j * self.Y)

    @property
    def phase_deg(self) -> np.ndarray:
        return np.degrees(np.angle(self.X + 1j * self.Y))


def unbalance_response(system: RotorSystem, speeds_rpm: Sequence[float], unbalances: Sequence[Unbalance],
                       probe_node: int, p_inj_bar: float = 0.0, *, reduced: bool = False
                       ) -> UnbalanceResponse:
    """Steady synchronous response to the unbalances at ``probe_node`` (docs/rotor.md)."""
    sp = np.asarray(speeds_rpm, float)
    rot = system.rotor
    px, py = rot.dof(probe_node, "x"), rot.dof(probe_node, "y")
    X = np.zeros(sp.size, complex)
    Y = np.zeros(sp.size, complex)
    for k, s in enumerate(sp):
        q = unbalance_shape(system, float(s), unbalances, p_inj_bar, reduced=reduced)
        X[k], Y[k] = q[px], q[py]
    return UnbalanceResponse(speeds_rpm=sp, probe_node=int(probe_node), X=X, Y=Y)


def unbalance_shape(system: RotorSystem, speed_rpm: float, unbalances: Sequence[Unbalance],
                    p_inj_bar: float = 0.0, *, reduced: bool = False) -> np.ndarray:
    """Complex amplitudes of every rotor coordinate (the operating deflection shape) in the steady
    synchronous response to the unbalances at one speed [m, rad]; zero at standstill."""
    rot = system.rotor
    w = speed_rpm * RPM
    if w == 0.0:              # no unbalance force at standstill: no response
        return np.zeros(rot.n_dofs, complex)
    sm = system.matrices(speed_rpm, p_inj_bar, reduced=reduced)
    F = np.zeros(sm.M.shape[0], complex)
    f_rot = np.zeros(rot.n_dofs, complex)
    for u in unbalances:
        a = u.magnitude * w**2 * np.exp(1j * u.phase)
        f_rot[rot.dof(u.node, "x")] += a
        f_rot[rot.dof(u.node, "y")] += -1j * a
    F[: sm.n_rotor] = sm.T.T @ f_rot
    return sm.rotor_shape(np.linalg.solve(sm.impedance(1j * w), F))


def api_limit_um(max_continuous_rpm: float, cap: bool = True) -> float:
    """API 617 vibration limit ``25.4 √(12000/N)`` µm pk-pk, capped at 25.4 µm unless ``cap=False``."""
    a = 25.4 * np.sqrt(12000.0 / max_continuous_rpm)
    return float(min(a, 25.4)) if cap else float(a)


def required_margin_percent(af: float, below: bool) -> float:
    """API separation margin required for a critical with amplification factor ``af``."""
    if not np.isfinite(af) or af < 2.5:
        return 0.0
    core = 17.0 * (1.0 - 1.0 / (af - 1.5))
    return float(min(16.0, core)) if below else float(min(26.0, 10.0 + core))


@dataclass(frozen=True)
class ApiReport:
    """API 617 figures of an unbalance response.

    Attributes
    ----------
    limit_um_pkpk : A1
    max_amplitude_um_pkpk : largest amplitude within the operating range
    critical_speeds_rpm, amplification_factors, peak_amplitudes_um_pkpk : per response peak
    half_power_rpm : (N1, N2) per peak
    separation_margins_percent : actual margins (negative: inside the operating range)
    required_margins_percent : API requirement per peak
    margins_ok : actual ≥ required per peak
    amplitude_ok : max amplitude in the operating range ≤ A1
    """

    limit_um_pkpk: float
    max_amplitude_um_pkpk: float
    critical_speeds_rpm: list[float]
    amplification_factors: list[float]
    peak_amplitudes_um_pkpk: list[float]
    half_power_rpm: list[tuple[float, float]]
    separation_margins_percent: list[float]
    required_margins_percent: list[float]
    margins_ok: list[bool]
    amplitude_ok: bool

    @property
    def passes(self) -> bool:
        """Amplitude within A1 and every critical's margin as required."""
        return bool(self.amplitude_ok and all(self.margins_ok))


def _half_power_side(s: np.ndarray, a: np.ndarray, k: int, level: float, step: int) -> float:
    j = k
    while 0 <= j + step < len(s):
        if a[j + step] <= level:
            t = (a[j] - level) / (a[j] - a[j + step])
            return float(s[j] + t * (s[j + step] - s[j]))
        j += step
    return float("nan")


def api617(response: UnbalanceResponse, speed_range_rpm: tuple[float, float], *, cap: bool = True,
           min_prominence: float = 0.05) -> ApiReport:
    """API 617 figures (module docstring) from a response over a speed grid.

    Parameters
    ----------
    response : unbalance response over a grid that extends past the operating range
    speed_range_rpm : (minimum operating, maximum continuous) speed [rpm]
    cap : cap A1 at 25.4 µm
    min_prominence : ignore peaks lower than this fraction of the largest one
    """
    s = response.speeds_rpm
    a = response.amplitude_pkpk * 1e6
    nmin, nmax = speed_range_rpm
    limit = api_limit_um(nmax, cap)
    inside = (s >= nmin) & (s <= nmax)
    amax = float(a[inside].max()) if inside.any() else float("nan")
    peaks = [k for k in range(1, len(s) - 1) if a[k] > a[k - 1] and a[k] >= a[k + 1]]
    peaks = [k for k in peaks if a[k] >= min_prominence * a.max()]
    crit, afs, amps, hp, sms, req, ok = [], [], [], [], [], [], []
    for k in peaks:
        # parabola through the three points about the peak
        y0, y1, y2 = a[k - 1], a[k], a[k + 1]
        den = y0 - 2 * y1 + y2
        t = 0.5 * (y0 - y2) / den if den != 0 else 0.0
        t = float(np.clip(t, -1.0, 1.0))
        h = 0.5 * (s[k + 1] - s[k - 1])
        nc = float(s[k] + t * h)
        peak = float(y1 - 0.25 * (y0 - y2) * t)
        level = peak / np.sqrt(2.0)
        n1 = _half_power_side(s, a, k, level, -1)
        n2 = _half_power_side(s, a, k, level, +1)
        af = nc / (n2 - n1) if np.isfinite(n1) and np.isfinite(n2) else float("nan")
        below = nc < nmin
        sm = 100 * (nmin - nc) / nmin if below else 100 * (nc - nmax) / nmax
        if nmin <= nc <= nmax:
            sm = -100 * min(nc - nmin, nmax - nc) / nmax
        r = required_margin_percent(af, below)
        crit.append(nc)
        afs.append(float(af))
        amps.append(peak)
        hp.append((n1, n2))
        sms.append(float(sm))
        req.append(r)
        ok.append(bool(sm >= r) if r > 0 else True)   # AF < 2.5: no margin required
    return ApiReport(limit_um_pkpk=limit, max_amplitude_um_pkpk=amax, critical_speeds_rpm=crit,
                     amplification_factors=afs, peak_amplitudes_um_pkpk=amps, half_power_rpm=hp,
                     separation_margins_percent=sms, required_margins_percent=req, margins_ok=ok,
                     amplitude_ok=bool(amax <= limit))
