"""The film conditions of a bearing solve and the film state at given coordinates."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tpjb.bearing.model import BearingModel
from tpjb.film.reynolds import FilmState, InjectionState


@dataclass(frozen=True)
class FilmConditions:
    """Everything the film needs besides the coordinates: speed, viscosity, injection, cavitation."""

    surface_speed: float                  # U = ΩR [m/s]
    viscosity: np.ndarray | float         # μ at the Gauss points (P, ne, nq) or constant [Pa s]
    injection: InjectionState | None
    cavitation: str = "gumbel"
    extra_thickness: np.ndarray | None = None   # (P, n) thermal distortion − shaft growth [m]


def film_state(model: BearingModel, X: np.ndarray, cond: FilmConditions,
               p_guess: np.ndarray | None = None) -> FilmState:
    """The film's static state (pressure, active set, factorised operator) at coordinates X."""
    h = model.film_thickness(X, cond.extra_thickness)
    return model.reynolds.solve(h, cond.viscosity, cond.surface_speed, cond.injection,
                                cond.cavitation, p_guess=p_guess)
