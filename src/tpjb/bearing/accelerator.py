"""The outer THD/ETHD loop's accelerator and convergence monitor (:func:`tpjb.bearing.thermal.
thermal_equilibrium`; docs/theory/energy.md §9).

* :class:`Relaxation` — the adaptive relaxation factor ω of the temperature update, steered by the
  RMS of the update;
* :class:`Anderson` — Anderson mixing of the loop's state (film, groove and shaft temperatures and,
  where the wall model allows, its state);
* :class:`ConvergenceMonitor` — the loop's criteria, one structured entry per quantity and
  iteration (quantity, iteration, value, tolerance, met), and the reason the loop stopped.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

#: default depth of the outer loop's Anderson mixing (docs/theory/energy.md §9)
ANDERSON_DEPTH = 5


class Anderson:
    """Anderson mixing (type II, Walker & Ni 2011) of the fixed-point map T ↦ G(T).

    With the residuals f_k = G(x_k) − x_k and the differences ΔX, ΔF of the last ``depth`` iterates,
    γ = argmin ‖f_k − ΔF γ‖ and x_{k+1} = x_k + ω f_k − (ΔX + ω ΔF) γ: a multisecant quasi-Newton
    step, which can settle a fixed point whose slow mode the relaxed iteration circles around (it
    needs no contraction). A step larger than ``bound`` [K] anywhere, or a residual that grew by
    half since the last iterate, restarts the history with the plain relaxed step.
    """

    def __init__(self, depth: int) -> None:
        self.depth = int(depth)
        self.prev: tuple[np.ndarray, np.ndarray] | None = None
        self.dX: list[np.ndarray] = []
        self.dF: list[np.ndarray] = []

    def reset(self) -> None:
        self.prev = None
        self.dX.clear()
        self.dF.clear()

    def step(self, x: np.ndarray, f: np.ndarray, omega: float, bound: float) -> np.ndarray:
        xv, fv = x.ravel(), f.ravel()
        relaxed = omega * f
        if self.prev is not None and np.linalg.norm(fv) > 1.5 * np.linalg.norm(self.prev[1]):
            self.reset()
        if self.prev is not None:
            self.dX.append(xv - self.prev[0])
            self.dF.append(fv - self.prev[1])
            del self.dX[:-self.depth], self.dF[:-self.depth]
        self.prev = (xv.copy(), fv.copy())
        if not self.dF:
            return relaxed
        dF, dX = np.column_stack(self.dF), np.column_stack(self.dX)
        gamma = np.linalg.lstsq(dF, fv, rcond=1e-8)[0]
        s = omega * fv - (dX + omega * dF) @ gamma
        if not np.all(np.isfinite(s)) or np.max(np.abs(s)) > bound:
            self.reset()
            self.prev = (xv.copy(), fv.copy())
            return relaxed
        return s.reshape(x.shape)



class Relaxation:
    """Adaptive relaxation of the temperature update: ω is halved (down to ``minimum``) whenever the
    RMS update grows by more than half from one outer iteration to the next, and raised by half (up
    to ``maximum``) after three shrinking updates in a row — a spike early on must not leave the loop
    creeping at the smallest ω. The RMS, not the largest nodal change, steers ω: one stagnation-zone
    node must not slow the whole film down."""

    def __init__(self, maximum: float, minimum: float) -> None:
        self.maximum, self.minimum = float(maximum), float(minimum)
        self.omega = float(maximum)
        self._shrinking = 0
        self._last: float | None = None

    def update(self, dT_rms: float) -> float:
        """The ω for this iteration's RMS update [K]."""
        last = self._last
        if last is not None and dT_rms > 1.5 * last:
            self.omega = max(0.5 * self.omega, self.minimum)
            self._shrinking = 0
        elif last is not None and dT_rms < last:
            self._shrinking += 1
            if self._shrinking >= 3 and self.omega < self.maximum:
                self.omega = min(1.5 * self.omega, self.maximum)
                self._shrinking = 0
        else:
            self._shrinking = 0
        self._last = float(dT_rms)
        return self.omega


@dataclass
class ConvergenceMonitor:
    """The outer loop's convergence criteria and record.

    Converged when the RMS and the largest nodal temperature update, the largest scaled coordinate
    change and the wall state's largest change are below their tolerances: those of one iteration,
    or — checked right after an iteration's equilibrium, where the previous update took the new
    temperatures as solved (ω = 1, no mixing) — its coordinate change with the previous iteration's
    temperature and wall changes (that equilibrium then agrees with the temperatures it was solved
    for, which had settled, and the loop stops without another energy solve). ``entries`` holds
    one dict per quantity and iteration (``quantity``, ``iteration``, ``value``, ``tolerance``,
    ``met``); ``reason`` why the loop stopped.
    """

    tol_temperature: float
    tol_temperature_max: float
    tol_position: float
    tol_equilibrium: float
    max_iter: int
    entries: list[dict[str, Any]] = field(default_factory=list)
    reason: str = ""

    def _rows(self, dT: float, dT_rms: float, dX: float, dW: float) -> tuple:
        return (("temperature_rms_k", dT_rms, self.tol_temperature),
                ("temperature_max_k", dT, self.tol_temperature_max),
                ("position", dX, self.tol_position),
                ("walls_k", dW, self.tol_temperature_max))

    def met(self, *, dT: float, dT_rms: float, dX: float, dW: float) -> bool:
        """Whether every criterion is met by these changes (nothing recorded)."""
        return all(value < tol for _, value, tol in self._rows(dT, dT_rms, dX, dW))

    def check(self, iteration: int, *, dT: float, dT_rms: float, dX: float, dW: float) -> bool:
        """Record one iteration's changes; True when every criterion is met."""
        ok = True
        for name, value, tol in self._rows(dT, dT_rms, dX, dW):
            met = bool(value < tol)
            ok &= met
            self.entries.append({"quantity": name, "iteration": int(iteration), "value": float(value),
                                 "tolerance": float(tol), "met": met})
        return ok

    def summary(self) -> dict[str, Any]:
        """The criteria, the last iteration's values and the reason (the result's ``thermal.convergence``)."""
        out: dict[str, Any] = {"tol_temperature_rms_k": self.tol_temperature,
                               "tol_temperature_max_k": self.tol_temperature_max,
                               "tol_position": self.tol_position, "tol_equilibrium": self.tol_equilibrium,
                               "max_iter": self.max_iter, "reason": self.reason}
        if self.entries:
            last = self.entries[-1]["iteration"]
            out["last_iteration"] = {e["quantity"]: e["value"] for e in self.entries
                                     if e["iteration"] == last}
        return out
