"""A continuation chain of the pipeline's grid: one injection pressure's points solved in one process.

``plan_chains``
    which points each chain solves, in order: the chain's own speeds at its pressure from the
    fastest down, then the points off the grid's pressures (the surrogate's design and held-out
    points) whose pressure is nearest the chain's.
``solve_chain``
    solve them: the first from its start state (the isothermal continuation pass), the second from
    its neighbour's converged state (journal position, pad coordinates and, for THD/ETHD,
    temperatures), every next one from continuation's extrapolation of the last three converged
    states (quadratic in log speed, the temperatures with the same weights), each point off the
    chain from the chain's converged state at the nearest speed. Each point file is written
    (atomically) as soon as it is solved; a failed point is written with ``converged = 0`` and the
    reason and the chain goes on from its last converged state. Finished points are kept in a
    :class:`~tpjb.database.store.PointStore` and reused on a rerun when their fingerprint matches.

Why from the fastest speed down: at high speed every pad carries load and the equilibrium is
unique; followed downwards, the branch keeps its pads loaded as long as they can carry pressure,
and a pad that unloads does so continuously. Followed upwards from the slowest speed, the chain
starts on a branch with unloaded upper pads that ends in a fold, where the state jumps
(docs/pipeline.md gives the measured smoothness of both directions).

The chain's checks of its branch are those of :mod:`tpjb.bearing.continuation`, reported in the
point's ``warnings`` (never silent) but not resolved by step halving, which would cost extra
solves at every point: a converged state farther than ``jump_tol`` from the extrapolation of the
chain's last states (naming the pads whose tilt jumped), a sign change of the statically condensed
journal stiffness between neighbours, and the solver's own note where a point's unloaded pads
differ from its start's.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from tpjb.database.files import write
from tpjb.database.points import PointInputs, solve_point_record
from tpjb.database.store import PointStore, point_fingerprint

log = logging.getLogger(__name__)

#: largest distance [clearances] of a converged chain state from its neighbours' extrapolation
#: before the point's warnings name it (continuation's default ``jump_tol``)
JUMP_TOL = 0.05


def plan_chains(points: Iterable[tuple[int, int]],
                chain_kpa: Sequence[int]) -> dict[int, list[tuple[int, int, bool]]]:
    """Each chain's points in solve order.

    Parameters
    ----------
    points : operating points as (speed [rpm], injection pressure [kPa]) integer keys.
    chain_kpa : the chains' pressures [kPa] (the grid's).

    Returns
    -------
    {chain pressure: [(rpm, kPa, on_chain), ...]}: the points at the chain's pressure by speed,
    fastest first (``on_chain`` True), then the other points whose pressure is nearest the
    chain's (the lower chain on a tie) by speed, slowest first (``on_chain`` False).
    """
    chains = sorted(set(chain_kpa))
    plan: dict[int, list[tuple[int, int, bool]]] = {p: [] for p in chains}
    off: dict[int, list[tuple[int, int, bool]]] = {p: [] for p in chains}
    for rpm, kpa in sorted(set(points)):
        if kpa in plan:
            plan[kpa].append((rpm, kpa, True))
        else:
            off[min(chains, key=lambda c: (abs(c - kpa), c))].append((rpm, kpa, False))
    return {p: sorted(plan[p], reverse=True) + off[p] for p in chains}


class ChainStopped(RuntimeError):
    """A chain stopped on purpose before its end (``stop_after``)."""


@dataclass(frozen=True)
class ChainPoint:
    """One point of a chain: speed [rpm], injection pressure [bar], its output file, whether it lies
    on the chain (its pressure the chain's) and whether its failure is forced (tests)."""

    speed_rpm: float
    p_inj_bar: float
    path: str
    on_chain: bool = True
    force_failure: bool = False


@dataclass(frozen=True)
class ChainOutcome:
    """What the chain did at one point (the job's log line)."""

    point: ChainPoint
    converged: bool
    iterations: int
    cpu_s: float
    reused: bool

    def line(self) -> str:
        p = self.point
        how = "from the store" if self.reused else ("forced failure" if p.force_failure else "solved")
        where = "" if p.on_chain else " (off the chain)"
        return (f"{p.speed_rpm:g} rpm, {p.p_inj_bar:g} bar{where}: converged {int(self.converged)}, "
                f"{self.iterations} iterations, {self.cpu_s:.2f} s CPU ({how})")


def solve_chain(inputs: PointInputs, points: Sequence[ChainPoint], *, load_n: float,
                load_angle_deg: float = 270.0, cavitation: str = "gumbel",
                viscosity_pa_s: float | None = None, starts: Mapping[tuple[float, float], Any] | None = None,
                store: PointStore | None = None, base: Mapping[str, Any] | None = None,
                solver: Callable[..., Any] | None = None,
                checked: Callable[[Any], None] | None = None,
                stop_after: int | None = None) -> list[ChainOutcome]:
    """Solve a chain's points in order, writing each point file as soon as it is finished.

    Parameters
    ----------
    inputs : the bearing's shared solver inputs (loaded once for the whole chain).
    points : the chain (:func:`plan_chains` order): points on the chain first, then off it.
    load_n, load_angle_deg, cavitation, viscosity_pa_s : as in :func:`solve_point_dataset`.
    starts : {(speed [rpm], pressure [bar]): StartState or None}: the start of a point that has no
        converged neighbour (the chain's first point, or every point while none converged).
    store : finished points, reused when their fingerprint (``base`` and the point) matches; None
        solves every point.
    base : :func:`~tpjb.database.store.chain_base` of the chain (needed with ``store``).
    solver : replacement for ``tpjb.bearing.solve_point`` (tests).
    checked : called with each point's Dataset before it is written or stored (the pipeline stops
        there on a configuration error).
    stop_after : raise :class:`ChainStopped` after solving this many points (tests of resumption).

    Returns
    -------
    One :class:`ChainOutcome` per point, in order (each also logged as one line).
    """
    starts = starts or {}
    on_chain: dict[float, Any] = {}        # speed -> converged state of the chain's points
    last = None                            # the last converged chain state
    history: list[tuple] = []              # (index, state, continuation Point) for the branch checks
    prev_result = None
    out = []
    for i, pt in enumerate(points):
        c0 = time.process_time()
        key = point_fingerprint(base or {}, speed_rpm=pt.speed_rpm, p_inj_bar=pt.p_inj_bar)
        hit = None if (store is None or pt.force_failure) else store.get(key)
        if hit is not None:
            ds, state = hit
            result = None
        else:
            start = _start_for(pt, last, on_chain, starts, history, load_n, load_angle_deg)
            ds, result = solve_point_record(inputs, speed_rpm=pt.speed_rpm, p_inj_bar=pt.p_inj_bar,
                                            load_n=load_n, load_angle_deg=load_angle_deg,
                                            cavitation=cavitation, viscosity_pa_s=viscosity_pa_s,
                                            force_failure=pt.force_failure, solver=solver, start=start)
            if checked is not None:
                checked(ds)
            converged = bool(ds.attrs.get("converged", 0))
            state = result.start_state if (result is not None and converged) else None
            if pt.on_chain and state is not None:
                _add_branch_notes(ds, inputs, result, prev_result, history, load_n, load_angle_deg)
            if store is not None and not pt.force_failure:
                store.put(key, ds, state)
        write(ds, pt.path)
        converged = bool(ds.attrs.get("converged", 0))
        if pt.on_chain and converged and state is not None:
            last = on_chain[pt.speed_rpm] = state
            prev_result = result
            history[:] = [*history[-2:], (float(i), state, _point(ds, load_n, load_angle_deg))]
        outcome = ChainOutcome(pt, converged, int(ds["iterations"].values), time.process_time() - c0,
                               hit is not None)
        log.info("[%d/%d] %s", i + 1, len(points), outcome.line())
        out.append(outcome)
        if stop_after is not None and sum(not o.reused for o in out) >= stop_after:
            raise ChainStopped(f"chain stopped after {stop_after} solved points (debug.stop_chains_after)")
    return out


def _start_for(pt: ChainPoint, last: Any, on_chain: Mapping[float, Any],
               starts: Mapping[tuple[float, float], Any], history: list[tuple] = (),
               load_n: float = 0.0, load_angle_deg: float = 0.0) -> Any:
    """A chain point's start: with two or more converged chain states before it, their
    extrapolation to the point (continuation's predictor: the quadratic in log speed through the
    last three, the driver's temperatures with the same weights as X), else its neighbour's state;
    an off-chain point's chain state at the nearest speed (the slower on a tie); the point's own
    start where there is none."""
    if pt.on_chain and len(history) >= 2:
        from tpjb.bearing.continuation import Point, _predict

        target = Point(float(pt.speed_rpm), float(load_n), float(load_angle_deg), float(pt.p_inj_bar))
        return _predict(history, history[-1][0] + 1.0, target=target)
    if pt.on_chain and last is not None:
        return last
    if not pt.on_chain and on_chain:
        return on_chain[min(on_chain, key=lambda s: (abs(s - pt.speed_rpm), s))]
    return starts.get((pt.speed_rpm, pt.p_inj_bar))


def _point(ds: Any, load_n: float, load_angle_deg: float) -> Any:
    """The continuation :class:`~tpjb.bearing.continuation.Point` of a point's Dataset."""
    from tpjb.bearing.continuation import Point

    return Point(float(ds["speed_rpm"]), float(load_n), float(load_angle_deg), float(ds["p_inj_bar"]))


def _add_branch_notes(ds: Any, inputs: PointInputs, result: Any, prev_result: Any, history: list[tuple],
                      load_n: float, load_angle_deg: float) -> None:
    """Continuation's branch checks on a converged chain point (module docstring) against the chain's
    previous converged points (``history``: (index, state, Point), oldest first; ``prev_result``:
    the last one's result where it was solved in this process), appended to the Dataset's
    ``warnings`` attribute."""
    from tpjb.bearing.continuation import _check_stiffness_sign, _coordinate_scales, _moved_pads, _predict

    state = result.start_state
    notes = []
    if len(history) >= 2:
        bearing = inputs.load()[0]
        scale, per_pad = _coordinate_scales(bearing, state.X.size)
        pred = _predict(history, history[-1][0] + 1.0, target=_point(ds, load_n, load_angle_deg))
        jump = float(np.max(np.abs((state.X - pred.X) / scale)))
        if jump > JUMP_TOL:
            moved = _moved_pads(history[-1][1].X, state.X, scale, JUMP_TOL, per_pad)
            notes.append(f"branch check: the state lies {jump:.3g} clearances from the extrapolation of "
                         f"the chain's previous points (more than {JUMP_TOL:g}){moved}")
    if all(getattr(r, "coefficients", None) is not None for r in (prev_result, result)):
        before = list(result.warnings)
        _check_stiffness_sign(prev_result, result)
        notes += [w for w in result.warnings if w not in before]
    if notes:
        old = ds.attrs.get("warnings")
        ds.attrs["warnings"] = "; ".join([*([old] if old else []), *notes])


def read_start_states(path: str) -> dict[tuple[float, float], Any]:
    """The start states of a ``start_states`` file (the isothermal continuation pass):
    {(speed [rpm], pressure [bar]): StartState, or None where the pass found none}."""
    import json

    from tpjb.bearing.point import StartState

    with open(path) as fh:
        points = json.load(fh)["points"]
    out: dict[tuple[float, float], Any] = {}
    for name, st in points.items():
        rpm, kpa = (int(part.split("~")[1]) for part in name.split("/"))
        out[(float(rpm), kpa / 100.0)] = (StartState(X=np.asarray(st["X"], dtype=float))
                                          if st and st.get("X") else None)
    return out
