"""Options of the thickness-averaged film energy equation, grouped by lifetime (all frozen).

- :class:`EnergyOptions`: the model and its discretisation, fixed for a run (stabilisation,
  inflow condition, pressure-work switch, quadrature, discontinuity capturing).
- :class:`FilmWalls`: the heat exchange with the pad and the journal, which changes with every
  outer (THD/ETHD) iteration as the wall temperatures move.
- :class:`TimeStep`: one implicit-Euler pseudo-time step and the field it starts from.
- :class:`SolveStart`: what a previous solve leaves for the next one (first guess, inflow set).

:func:`split_keywords` maps the flat keywords of :meth:`tpjb.film.energy.FilmEnergy.from_keywords`
(and :func:`tpjb.film.energy.solve_energy`) onto these objects.
"""

from __future__ import annotations

from dataclasses import dataclass, fields, replace
from typing import Any

import numpy as np

STABILISATIONS = ("supg", "none")
INFLOWS = ("weak", "strong")
TWO_STREAMS = (True, False, "inflow")


def as_nodal(value: np.ndarray | float, n: int, name: str) -> np.ndarray:
    """``value`` as nodal values (n,): a scalar is broadcast, an array must have shape (n,)."""
    arr = np.asarray(value, dtype=float)
    if arr.ndim == 0:
        return np.full(n, float(arr))
    if arr.shape != (n,):
        raise ValueError(f"{name} must be a scalar or nodal values of shape ({n},), got {arr.shape}")
    return arr


@dataclass(frozen=True)
class EnergyOptions:
    """Model and discretisation options of the averaged film energy equation (one run).

    Attributes
    ----------
    stabilisation : ``"supg"`` (default) or ``"none"`` (plain Galerkin, for comparison only).
    pressure_work : λ_pw, factor of the paper's pressure-work source p w (default 0).
    hole_subcells : composite-rule cells per direction in elements meeting a hole.
    inflow : ``"weak"`` (upwind enthalpy flux on every edge, default) or ``"strong"`` (T = T_in at
        the nodes with q·n < 0).
    two_stream : weak leading-edge inflow: ``"inflow"`` (default, two streams where the net flow
        enters, blended), True (two streams everywhere) or False (the net flow).
    backflow_tolerance : strong inflow only: leading-edge nodes whose reverse flow is weaker than
        this fraction of Uh/2 still get T_inlet (default 0).
    discontinuity_capturing : C_dc ≥ 0 of the crosswind discontinuity-capturing diffusion (0: off).
    dc_iterations, dc_tolerance : Picard iterations and their max |ΔT| stop [K] when C_dc > 0.
    T_ambient_c : temperature [°C] of oil entering across the trailing or side edges (None: the
        leading-edge temperature of each solve).
    """

    stabilisation: str = "supg"
    pressure_work: float = 0.0
    hole_subcells: int = 4
    inflow: str = "weak"
    two_stream: bool | str = "inflow"
    backflow_tolerance: float = 0.0
    discontinuity_capturing: float = 0.0
    dc_iterations: int = 60
    dc_tolerance: float = 1e-3
    T_ambient_c: float | None = None

    def __post_init__(self) -> None:
        if self.stabilisation not in STABILISATIONS:
            raise ValueError(f"stabilisation must be 'supg' or 'none', got {self.stabilisation!r}")
        if self.inflow not in INFLOWS:
            raise ValueError(f"inflow must be 'weak' or 'strong', got {self.inflow!r}")
        if self.two_stream not in TWO_STREAMS:
            raise ValueError(f"two_stream must be True, False or 'inflow', got {self.two_stream!r}")


@dataclass(frozen=True)
class FilmWalls:
    """Heat exchange of the film with its walls (one outer iteration).

    Attributes
    ----------
    wall_htc : α_w [W/(m² K)] film-to-pad heat-transfer coefficient, scalar or nodal (default 0).
    T_wall_c : pad-surface temperature [°C] for ``wall_htc``, scalar or nodal.
    pad_nusselt, journal_nusselt : Nu_p, Nu_j ≥ 0 of the cross-film conduction to the pad face and
        the journal, α = Nu k_c/h (default 0: adiabatic walls).
    T_pad_c : pad-face temperature [°C] for ``pad_nusselt``, scalar or nodal (film-node order).
    T_journal_c : journal surface temperature [°C] for ``journal_nusselt``.
    """

    wall_htc: np.ndarray | float = 0.0
    T_wall_c: np.ndarray | float = 0.0
    pad_nusselt: float = 0.0
    T_pad_c: np.ndarray | float = 0.0
    journal_nusselt: float = 0.0
    T_journal_c: float = 0.0

    def __post_init__(self) -> None:
        if not (self.pad_nusselt >= 0.0 and self.journal_nusselt >= 0.0):
            raise ValueError(f"Nusselt numbers must be >= 0, got pad {self.pad_nusselt}, journal "
                             f"{self.journal_nusselt}")

    def nodal(self, n: int) -> FilmWalls:
        """The same walls with every field as nodal values (n,)."""
        return replace(self, wall_htc=as_nodal(self.wall_htc, n, "wall_htc"),
                       T_wall_c=as_nodal(self.T_wall_c, n, "T_wall_c"),
                       pad_nusselt=float(self.pad_nusselt), T_pad_c=as_nodal(self.T_pad_c, n, "T_pad_c"),
                       journal_nusselt=float(self.journal_nusselt), T_journal_c=float(self.T_journal_c))


@dataclass(frozen=True)
class TimeStep:
    """One implicit-Euler step of the transient equation (ρc_p h ∂T/∂t).

    Attributes
    ----------
    dt : Δt [s] (> 0).
    T_previous_c : the field the step starts from [°C], scalar or nodal.
    """

    dt: float
    T_previous_c: np.ndarray | float = 0.0

    def __post_init__(self) -> None:
        if not self.dt > 0:
            raise ValueError(f"time_step must be > 0 or None, got {self.dt}")


@dataclass(frozen=True)
class SolveStart:
    """What a previous solve leaves for the next one.

    Attributes
    ----------
    T_guess : nodal first guess [°C] of the discontinuity-capturing Picard iteration, or None.
    leading_hint : node indices prescribed on the leading edge in a previous solve (strong inflow:
        ``backflow_tolerance`` then applies only to them, so the inflow set does not flip).
    """

    T_guess: np.ndarray | None = None
    leading_hint: np.ndarray | None = None


_OPTION_KEYS = frozenset(f.name for f in fields(EnergyOptions))
_WALL_KEYS = frozenset(f.name for f in fields(FilmWalls))


def split_keywords(keywords: dict[str, Any]) -> dict[str, Any]:
    """Sort the flat keywords of the film energy problem into its option objects.

    Returns the keywords of :class:`tpjb.film.energy.FilmEnergy`: ``options``, ``walls``,
    ``step``, ``start`` and the remaining field inputs (``source``, ``p_injection``).

    Raises
    ------
    TypeError
        An unknown keyword.
    """
    kw = dict(keywords)
    opts = {k: kw.pop(k) for k in list(kw) if k in _OPTION_KEYS}
    walls = {k: kw.pop(k) for k in list(kw) if k in _WALL_KEYS}
    dt = kw.pop("time_step", None)
    T_prev = kw.pop("T_previous_c", 0.0)
    start = SolveStart(T_guess=kw.pop("T_guess", None), leading_hint=kw.pop("leading_hint", None))
    unknown = set(kw) - {"source", "p_injection"}
    if unknown:
        raise TypeError(f"unknown film energy keyword(s): {sorted(unknown)}")
    return dict(options=EnergyOptions(**opts), walls=FilmWalls(**walls),
                step=None if dt is None else TimeStep(dt, T_prev), start=start, **kw)
