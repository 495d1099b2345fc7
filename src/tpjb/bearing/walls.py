"""The wall-model protocol of the THD/ETHD loop (:func:`tpjb.bearing.thermal.thermal_equilibrium`).

A wall model exchanges heat between the film and its walls (pads, journal) and carries the walls'
state from one outer iteration to the next. The adiabatic film (the paper's) has no wall model
(``walls=None``); :class:`tpjb.bearing.thermoelastic.ConductiveWalls` (``thermal.film_walls:
conductive``) and :class:`tpjb.bearing.thermoelastic.CrossFilmWalls` (``cross_film``) implement it.

Per outer iteration the loop calls :meth:`WallModel.make_energy` for each pad (the energy problem
with the walls' current conditions), solves it with the groove mixing, then :meth:`WallModel.update`
with the solutions, relaxes the wall state through :meth:`state`/:meth:`set_state` and asks
:meth:`growth` for the thermal film-thickness change; :meth:`summary` gives the result's wall keys.
"""

from __future__ import annotations

from typing import Any, Protocol, runtime_checkable

import numpy as np


@runtime_checkable
class WallModel(Protocol):
    """Two-way film–wall heat exchange with a state relaxed by the outer loop."""

    #: the ``thermal.film_walls`` name of the model
    name: str
    #: journal temperature [°C] (the shaft temperature of the thermal growth)
    T_journal: float
    #: whether the loop's Anderson mixing takes this model's state along (else it is relaxed apart
    #: and the loop runs relaxed)
    anderson: bool
    #: the loop's initial relaxation factor ω of the temperature update with this model
    relaxation: float

    def make_energy(self, k: int, mesh: Any, h: np.ndarray, p: np.ndarray, mu: np.ndarray, U: float,
                    oil: Any, injection: Any, *, p_injection: np.ndarray,
                    film_options: dict[str, Any]) -> Any:
        """The energy problem of pad ``k`` for the frozen film (h, p, μ) [SI] with the walls'
        current conditions; ``film_options`` are the averaged film's keywords (the loop's
        pseudo-time step, warm start, inflow options), which a model may ignore."""
        ...

    def update(self, T_film: np.ndarray, T_mix: np.ndarray, energies: list,
               solutions: list | None = None) -> float:
        """New wall state from the film solutions; returns its largest change [K]."""
        ...

    def state(self) -> np.ndarray:
        """The lagged wall state as a vector (relaxed by the loop)."""
        ...

    def set_state(self, v: np.ndarray) -> None:
        """Set the wall state from a vector of :meth:`state`'s layout."""
        ...

    def growth(self, T_film: np.ndarray, T_mix: np.ndarray, T_shaft: float, outputs: bool = True) -> Any:
        """Thermal film-thickness change (:class:`tpjb.bearing.thermoelastic.ThermalGrowth`)."""
        ...

    def summary(self, energies: list) -> dict[str, Any]:
        """The result's wall keys (``film_walls``, heats, shaft and pad-face temperatures)."""
        ...
