"""Continuation along a sequence of operating points (docs/theory/equilibrium.md §3).

A speed sweep at fixed injection pressure, an injection sweep at fixed speed or a load ramp is
solved point after point, each started from its neighbours' converged states (journal position, pad
coordinates and, for THD/ETHD, the driver's temperatures in ``StartState.thermal``). The start is a
quadratic predictor through the last three accepted states (a secant with two; Hermite where the
states carry exact derivatives), which extrapolates the temperatures with the same weights as X. A
step that fails — Newton does not converge, or the converged state lies farther from the prediction
than ``jump_tol`` (a jump to another branch) — is halved, down to ``min_step`` of the interval; there
a distance that shrank with the step (to less than 0.6 of the last converged larger step's) is the
branch itself (from a single state without derivatives, whose prediction is that state, already at
the first halving). The jump test always compares a converged state with the prediction from
converged states of the same physics; a rejected step's converged state is taken over when the
prediction from nearer puts it within ``jump_tol``.
What cannot be resolved that way is reported, never silent, in the point's ``message`` and
``warnings``:

* a *fold or end of the branch* — no converged state however small the step (the last attempt is
  returned as the point's result, e.g. the capacity message of a load ramp);
* a *branch switch* — the state jumps even at the smallest step;
* a sign change of the statically condensed journal stiffness between neighbours (a fold or a
  bifurcation passed between them).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from tpjb.bearing.equilibrium import LEFT_TRUST
from tpjb.bearing.point import BearingResult, StartState
from tpjb.bearing.solve import solve_point
from tpjb.config.bearing import Bearing

OP_KEYS = ("speed_rpm", "load_n", "load_angle_deg", "p_inj_bar")
#: trust radius of a trial step's Newton solve, in units of ``jump_tol``
TRUST = 5.0


@dataclass(frozen=True)
class Point:
    """One operating point in user units (rpm, N, deg, bar)."""

    speed_rpm: float
    load_n: float
    load_angle_deg: float = 270.0
    p_inj_bar: float = 0.0

    def towards(self, other: Point, t: float) -> Point:
        """The point a fraction ``t`` of the way to ``other`` (linear in every quantity)."""
        return Point(*(a + t * (b - a) for a, b in zip(self.values(), other.values(), strict=True)))

    def values(self) -> tuple[float, float, float, float]:
        return (self.speed_rpm, self.load_n, self.load_angle_deg, self.p_inj_bar)

    def kwargs(self) -> dict[str, float]:
        return dict(zip(OP_KEYS, self.values(), strict=True))


def speed_sweep(bearing: Bearing, speeds_rpm: Sequence[float], *, load_n: float, p_inj_bar: float = 0.0,
                load_angle_deg: float = 270.0, **options: Any) -> list[BearingResult]:
    """Speeds [rpm] at fixed load [N] and injection pressure [bar]; see :func:`continuation`."""
    pts = [Point(float(n), load_n, load_angle_deg, p_inj_bar) for n in speeds_rpm]
    return continuation(bearing, pts, **options)


def injection_sweep(bearing: Bearing, p_inj_bar: Sequence[float], *, speed_rpm: float, load_n: float,
                    load_angle_deg: float = 270.0, **options: Any) -> list[BearingResult]:
    """Injection pressures [bar] at fixed speed [rpm] and load [N]; see :func:`continuation`."""
    pts = [Point(speed_rpm, load_n, load_angle_deg, float(p)) for p in p_inj_bar]
    return continuation(bearing, pts, **options)


def load_ramp(bearing: Bearing, loads_n: Sequence[float], *, speed_rpm: float, p_inj_bar: float = 0.0,
              load_angle_deg: float = 270.0, **options: Any) -> list[BearingResult]:
    """Loads [N] at fixed speed [rpm] and injection pressure [bar]; see :func:`continuation`."""
    pts = [Point(speed_rpm, float(w), load_angle_deg, p_inj_bar) for w in loads_n]
    return continuation(bearing, pts, **options)


def continuation(bearing: Bearing, points: Sequence[Point], *, physics: str = "isothermal",
                 jump_tol: float = 0.05, min_step: float = 1.0 / 8.0,
                 start: StartState | None = None, thermal_predictor: bool = True,
                 **solve_options: Any) -> list[BearingResult]:
    """Solve ``points`` in order, each from its neighbour's state; one result per point.

    Parameters
    ----------
    bearing : validated bearing.
    points : operating points (:class:`Point`), neighbours close enough to share a branch.
    physics : ``isothermal``, ``thd`` or ``ethd`` (THD/ETHD carry their temperatures).
    jump_tol : largest accepted distance of a converged state from the secant prediction, in
        clearances (journal C_b, tilts C_b/R_piv); beyond it the step is halved.
    min_step : smallest step, as a fraction of the interval between two points.
    start : state to start the first point from (default: solved from scratch).
    thermal_predictor : extrapolate the THD/ETHD driver's temperatures along the chain as X is
        (default); False starts each point from its neighbour's temperatures (for comparison).
    solve_options : passed on to :func:`tpjb.bearing.solve.solve_point` (viscosity, cavitation...).
    """
    def solve(p: Point, st: StartState | None) -> BearingResult:
        return solve_point(bearing, **p.kwargs(), physics=physics, start=st, fallback=False, **solve_options)

    first = solve(points[0], start)
    if not first.converged and start is not None:
        first = solve(points[0], None)
    results = [first]
    history: list[tuple] = [] if first.start_state is None else [(0.0, first.start_state, points[0])]
    for i in range(1, len(points)):
        # the scales of the states' own coordinates (flexible pads: tilt and bending modes)
        scale, pad_coords = _coordinate_scales(bearing, history[-1][1].X.size if history else 2)
        results.append(_advance(points[i - 1], points[i], float(i - 1), history, solve, scale,
                                jump_tol, min_step, pad_coords, thermal_predictor))
        _check_stiffness_sign(results[-2], results[-1])
    return results


def _coordinate_scales(bearing: Bearing, n_coords: int) -> tuple[np.ndarray, int]:
    """Natural size of each of a state's ``n_coords`` coordinates (as
    :meth:`~tpjb.bearing.model.BearingModel.coordinate_scales`: C_b for the journal and bending
    modes, C_b/R_piv for the tilt, the first coordinate of each pad) and the coordinates per pad."""
    Cb = bearing.assembled_clearance
    per_pad = (n_coords - 2) // bearing.pads.count if bearing.pads.type == "tilting" else 0
    pad = np.full(per_pad, Cb)
    pad[:1] = Cb / bearing.pivot_radius
    return np.concatenate([[Cb, Cb], np.tile(pad, bearing.pads.count)]), per_pad


def _predict(history: list[tuple], s: float, order: int = 2, target: Point | None = None,
             thermal: bool = True) -> StartState:
    """Extrapolation of X and of the driver's temperatures to parameter ``s`` (stiffness: the last
    state's).

    History entries are (s, state) or (s, state, point). When the last states carry their exact
    derivatives (``StartState.dX``, isothermal points) and lie with ``target`` on one line of
    operating points, the prediction of X is the Hermite extrapolation along that line through up
    to three of them (values and slopes: degree 5; the tangent alone from one state). Otherwise it
    is the polynomial through the last ``order`` + 1 states: in the position along that line where
    at least two of them lie on it (so that intervals of different lengths are weighted by their
    lengths; in log speed along a pure speed line, :func:`_log_speed`), else in s. The same
    polynomial extrapolates the arrays of the states' ``thermal``
    data (THD/ETHD: film, groove and wall temperatures, thermal distortion;
    :func:`_extrapolated_thermal`; ``thermal`` False: the last state's).
    """
    st_last = history[-1][1]
    X = _hermite(history[-3:], target)
    temperatures = st_last.thermal
    if X is None:
        last = history[-(order + 1):]
        sig, _, _ = _on_line(last, target)
        if len(sig) < 2:
            sig, states, at = [h[0] for h in last], [h[1] for h in last], s
        else:                                   # (newest first, as _on_line walks back)
            states = [h[1] for h in last[::-1][:len(sig)]]
            sig, at = _log_speed(sig, last[-1][2], target)
        weights = _lagrange_weights(sig, at)
        X = sum(w * st.X for w, st in zip(weights, states, strict=True))
        if thermal:
            temperatures = _extrapolated_thermal(st_last.thermal, [st.thermal for st in states], weights)
    return StartState(X=X, thermal=temperatures, K=st_last.K)


def _log_speed(sig: list[float], a: Point, b: Point) -> tuple[list[float], float]:
    """Abscissae for the polynomial along the line from ``a`` (σ = 0) to ``b`` (σ = 1): log speed
    where only the speed changes along it (a speed sweep, whose states vary smoothly in log speed:
    the quadratic's error on the paper bearing's ETHD chain is 3–5 times smaller in X and a fifth
    smaller in the film temperature than in speed), else σ itself; and the target's."""
    da = np.array(b.values()) - np.array(a.values())
    if da[0] == 0.0 or np.any(da[1:]) or min(a.speed_rpm, b.speed_rpm) <= 0.0:
        return sig, 1.0
    return [float(np.log(a.speed_rpm + t * da[0])) for t in sig], float(np.log(b.speed_rpm))


def _lagrange_weights(nodes: Sequence[float], at: float) -> list[float]:
    """Weights w_i of the interpolating polynomial through ``nodes`` evaluated at ``at``:
    p(at) = Σ w_i y_i."""
    weights = []
    for i, si in enumerate(nodes):
        w = 1.0
        for j, sj in enumerate(nodes):
            if j != i:
                w *= (at - sj) / (si - sj)
        weights.append(w)
    return weights


def _extrapolated_thermal(newest: Any, thermals: list[Any], weights: list[float]) -> Any:
    """The driver's thermal data extrapolated like X: each entry of the ``newest`` state's that is
    a floating-point array of one shape in every state (THD/ETHD: ``T``, ``T_mix``, ``walls``,
    ``extra_thickness``) becomes Σ w_i v_i; any other entry, and data that is not a dict in every
    state, is the newest state's."""
    if len(thermals) < 2 or not all(isinstance(t, dict) for t in thermals):
        return newest
    out = dict(newest)
    for key, value in newest.items():
        vals = [t.get(key) for t in thermals]
        if all(isinstance(v, np.ndarray) and v.dtype.kind == "f" and v.shape == value.shape for v in vals):
            out[key] = sum(w * v for w, v in zip(weights, vals, strict=True))
    return out


_DERIVATIVE_KEYS = ("speed_rpm", "load_n", None, "p_inj_bar")   # as Point.values(); angle: none


def _on_line(last: list[tuple], target: Point | None,
             slopes: bool = False) -> tuple[list[float], list[np.ndarray], list[np.ndarray]]:
    """The trailing entries of ``last`` on the line of operating points from the last entry's point
    (σ = 0) to ``target`` (σ = 1): their σ, X and (``slopes``) dX/dσ, newest first; the walk back
    stops at the first entry without a point, off the line, at a repeated σ or (``slopes``)
    without derivatives."""
    sig: list[float] = []
    Xs: list[np.ndarray] = []
    Ds: list[np.ndarray] = []
    if target is None or len(last[-1]) < 3:
        return sig, Xs, Ds
    q1 = np.array(last[-1][2].values())
    d = np.array(target.values()) - q1
    if not np.any(d):
        return sig, Xs, Ds
    for entry in reversed(last):
        if len(entry) < 3 or (slopes and entry[1].dX is None):
            break
        off = np.array(entry[2].values()) - q1
        t = float(off @ d / (d @ d))
        if np.max(np.abs(off - t * d)) > 1e-9 * np.max(np.abs(d)) or any(abs(t - u) < 1e-9 for u in sig):
            break
        sig.append(t)
        Xs.append(entry[1].X)
        if slopes:
            Ds.append(sum(entry[1].dX[k] * dk for k, dk in zip(_DERIVATIVE_KEYS, d, strict=True) if k))
    return sig, Xs, Ds


def _hermite(last: list[tuple], target: Point | None) -> np.ndarray | None:
    """Hermite extrapolation of X to ``target`` through the trailing states of ``last`` that carry
    derivatives and lie on the line from the last state's point to ``target``; None if none can."""
    if target is None or len(last[-1]) < 3 or last[-1][1].dX is None:
        return None
    d = np.array(target.values()) - np.array(last[-1][2].values())
    if d[2] != 0.0:                                           # (no derivative along the load angle)
        return None
    if not np.any(d):
        return last[-1][1].X.copy()
    sig, Xs, Ds = _on_line(last, target, slopes=True)
    if len(sig) == 1:
        return Xs[0] + Ds[0]                                  # the tangent
    # the polynomial of degree 2n − 1 through the n values and slopes, evaluated at σ = 1
    sig_a = np.array(sig)
    powers = np.arange(2 * len(sig))
    V = np.vstack([sig_a[:, None] ** powers,
                   powers * np.where(powers > 0, sig_a[:, None], 1.0) ** np.maximum(powers - 1, 0)])
    coef = np.linalg.solve(V, np.vstack([np.array(Xs), np.array(Ds)]))
    return coef.sum(axis=0)


def _advance(a: Point, b: Point, s_a: float, history: list[tuple], solve: Any,
             scale: np.ndarray, jump_tol: float, min_step: float, pad_coords: int = 0,
             thermal_predictor: bool = True) -> BearingResult:
    """Go from point ``a`` (parameter s_a, already solved) to ``b`` with step halving (``pad_coords``:
    coordinates per tilting pad, to name the pads of a branch switch; 0 for none)."""
    if not history:                         # the neighbour did not converge: start b afresh
        r = solve(b, None)
        if r.start_state is not None:
            history.append((s_a + 1.0, r.start_state, b))
        return r
    t, h = 0.0, 1.0
    notes: list[str] = []
    last: BearingResult | None = None
    failed = ""                             # the last failure on the continued branch
    ahead = np.inf                          # the nearest rejected parameter beyond t
    jumps: list[float] = []                 # distances from the prediction of the rejected attempts
    rejected: dict[float, BearingResult] = {}   # converged states of rejected steps, by parameter
    while t < 1.0 - 1e-12:
        h = min(h, 1.0 - t, ahead - t)      # (never again beyond a rejected point from nearer)
        p = a.towards(b, t + h)
        pred = _predict(history, s_a + t + h, target=p, thermal=thermal_predictor)
        trial = h > min_step * (1.0 + 1e-9)
        # a state rejected here from a cruder prediction that the prediction from nearer accepts is
        # this point's solution (the test of a fresh solve, on the same state): no second solve
        r = rejected.pop(round(t + h, 12), None)
        if r is not None and _distance(r.start_state.X, pred.X, scale) > jump_tol:
            r = None
        if r is None:
            if trial:   # a state farther than the trust radius would be rejected: stop Newton there
                pred = replace(pred, trust=TRUST * jump_tol)
            r = solve(p, pred)
        left = trial and r.message.startswith(LEFT_TRUST)
        jump = (TRUST * jump_tol if left           # (a lower bound: Newton stopped there)
                else np.inf if r.start_state is None
                else _distance(r.start_state.X, pred.X, scale))
        if not (r.converged or left):
            failed = r.message
        # on a smooth branch the prediction error falls at least linearly with the step: a jump
        # that halving has shrunk is the branch itself, one that stays is another branch. From a
        # single state without derivatives (a THD/ETHD chain's first interval, or after a switch)
        # the prediction is that state and its error the change itself, linear in the step: the
        # first halving that shrinks it so shows the branch (the rejected longer step's state is
        # then tested against the secant through the two, as any other prediction)
        finite = [j for j in jumps if np.isfinite(j)]
        smooth = r.converged and bool(finite) and jump < 0.6 * finite[-1]
        constant = len(history) == 1 and history[0][1].dX is None
        if r.converged and (jump <= jump_tol or (smooth and (constant or h <= min_step * (1.0 + 1e-9)))):
            t += h
            history.append((s_a + t, r.start_state, p))
            last, h = r, min(1.0, 2.0 * h)
            if t >= ahead - 1e-12:
                ahead, jumps = np.inf, []
            continue
        ahead = t + h
        jumps.append(jump)
        if r.converged:
            rejected[round(t + h, 12)] = r
        if h > min_step * (1.0 + 1e-9):
            h *= 0.5
            continue
        where = _describe(a, b, t, h)
        if r.converged:
            why = f"; on the continued branch: {failed}" if failed else ""
            moved = _moved_pads(history[-1][1].X, r.start_state.X, scale, jump_tol, pad_coords)
            notes.append(f"branch switch {where}: the state jumped by {jump:.3g} clearances from the "
                         f"continued branch even at the smallest step{moved}{why}")
            t += h
            history[:] = [(s_a + t, r.start_state, p)]   # no extrapolation across the switch
            last, h, ahead, jumps = r, min(1.0, 2.0 * h), np.inf, []
            continue
        notes.append(f"fold or end of the branch {where}: no converged state at the smallest step "
                     f"({r.message})")
        last = r if t + h >= 1.0 - 1e-12 else solve(b, history[-1][1])
        break
    assert last is not None
    if notes:
        last.warnings = notes + last.warnings
        tag = "; ".join(n.split(":")[0] for n in notes)
        if not last.message.startswith("no equilibrium"):
            last.message = f"{last.message} ({tag})"
    return last


def _distance(X: np.ndarray, X_pred: np.ndarray, scale: np.ndarray) -> float:
    """Largest distance of a state from its prediction, in coordinate scales (clearances)."""
    return float(np.max(np.abs((X - X_pred) / scale)))


def _moved_pads(X_old: np.ndarray, X_new: np.ndarray, scale: np.ndarray, tol: float, per_pad: int) -> str:
    """'' or '; the tilt jumped on pad(s) 2 (-0.000322 → 0.000445 rad)': the pads whose first
    coordinate (``per_pad`` coordinates each after the journal's two; 0: not described) moved by
    more than ``tol`` of its scale between two states."""
    if per_pad <= 0:
        return ""
    idx = np.arange(2, X_old.size, per_pad)
    jumped = np.nonzero(np.abs(X_new[idx] - X_old[idx]) > tol * scale[idx])[0]
    if not jumped.size:
        return ""
    parts = [f"{k + 1} ({X_old[i]:.3g} → {X_new[i]:.3g} rad)"
             for k, i in zip(jumped, idx[jumped], strict=True)]
    return "; the tilt jumped on pad(s) " + ", ".join(parts)


def _describe(a: Point, b: Point, t: float, h: float) -> str:
    p0, p1 = a.towards(b, t), a.towards(b, t + h)
    changed = [k for k, x, y in zip(OP_KEYS, p0.values(), p1.values(), strict=True) if x != y]
    return "between " + ", ".join(f"{k} {getattr(p0, k):.6g} and {getattr(p1, k):.6g}" for k in changed)


def _check_stiffness_sign(prev: BearingResult, cur: BearingResult) -> None:
    """Warn when det of the statically condensed 2×2 stiffness changes sign between neighbours."""
    if not (prev.converged and cur.converged):
        return
    d0 = np.linalg.det(prev.coefficients.reduced(0.0)[0])
    d1 = np.linalg.det(cur.coefficients.reduced(0.0)[0])
    if np.sign(d0) != np.sign(d1):
        note = ("fold or bifurcation passed since the previous point: the static journal stiffness "
                "changes sign")
        cur.warnings = [note] + cur.warnings
        cur.message = f"{cur.message} ({note.split(':')[0]})"


def curve_deviation(results: Sequence[BearingResult], parameter: Sequence[float]) -> dict[str, float]:
    """Largest distance of each point from the cubic through two neighbours on each side.

    The cubic is fitted in ``log(parameter)`` (e.g. speed) through points i−2, i−1, i+1, i+2 and
    evaluated at point i, for the interior points. K and C (synchronously reduced) are measured
    relative to the point's direct terms, h_min relative to itself. Returns {"K", "C", "h_min"}
    (:func:`curve_deviation_absolute`: h_min and the temperatures in their own units).
    """
    x = np.log(np.asarray(parameter, dtype=float))
    K = np.array([r.reduced()[0] for r in results])
    C = np.array([r.reduced()[1] for r in results])
    h = np.array([r.h_min for r in results])
    direct = lambda M: np.abs(np.einsum("...ii->...i", M))[..., :, None]     # noqa: E731
    return {"K": _cubic_misfit(x, K, direct(K)), "C": _cubic_misfit(x, C, direct(C)),
            "h_min": _cubic_misfit(x, h, h)}


def curve_deviation_absolute(results: Sequence[BearingResult],
                             parameter: Sequence[float]) -> dict[str, float]:
    """As :func:`curve_deviation`, in the quantities' own units: {"h_min_m" [m], "T_max_k",
    "T_mean_k" [K]} (the temperatures NaN where a result has none, e.g. isothermal)."""
    x = np.log(np.asarray(parameter, dtype=float))
    out = {"h_min_m": _cubic_misfit(x, np.array([r.h_min for r in results]), 1.0)}
    for key, attr in (("T_max_k", "T_max_c"), ("T_mean_k", "T_mean_c")):
        vals = [getattr(r, attr) for r in results]
        out[key] = (float("nan") if any(v is None for v in vals)
                    else _cubic_misfit(x, np.array(vals, dtype=float), 1.0))
    return out


def _cubic_misfit(x: np.ndarray, Y: np.ndarray, unit: np.ndarray | float) -> float:
    """max over the interior points i (two on each side) and the entries of Y[i] of
    |cubic(x_i) − Y[i]| / unit[i], the cubic through the points i−2, i−1, i+1, i+2 (``unit``
    broadcasts against Y: a scalar, or one value per point and entry)."""
    unit = np.broadcast_to(np.asarray(unit, dtype=float), Y.shape) if np.ndim(unit) else unit
    worst = 0.0
    for i in range(2, len(x) - 2):
        nb = [i - 2, i - 1, i + 1, i + 2]
        coef = np.polyfit(x[nb], Y[nb].reshape(4, -1), 3)                   # (4, entries)
        fit = (x[i] ** np.arange(3, -1, -1)) @ coef
        u = unit[i] if np.ndim(unit) else unit
        worst = max(worst, float(np.max(np.abs(fit - Y[i].ravel()) / np.ravel(u))))
    return worst


def grid_start_states(bearing: Bearing, points: Sequence[tuple[float, float]], *, load_n: float,
                      load_angle_deg: float = 270.0, **solve_options: Any) -> dict[tuple[float, float], dict]:
    """Isothermal start states for a grid of (speed [rpm], injection pressure [bar]) points.

    One cheap pass that puts every point on one branch: the points of each injection pressure are
    swept in speed (ascending); the first pressure starts from scratch, every later pressure from
    the solved point nearest to its slowest point (a continuation leg in speed and pressure).
    ``solve_options`` go to :func:`tpjb.bearing.solve.solve_point` (``viscosity_pa_s``,
    ``cavitation``; rigid pads). Returns ``{(rpm, bar): {"X", "converged", "message", "warnings"}}``
    with X in the solver's frame (:class:`~tpjb.bearing.point.StartState`).
    """
    by_p: dict[float, list[float]] = {}
    for rpm, p in points:
        by_p.setdefault(float(p), []).append(float(rpm))
    out: dict[tuple[float, float], dict] = {}
    solved: dict[tuple[float, float], StartState] = {}
    s_span = max(1.0, max(r for r, _ in points) - min(r for r, _ in points))
    p_span = max(1.0, max(p for _, p in points) - min(p for _, p in points))
    for p in sorted(by_p):
        speeds = sorted(set(by_p[p]))
        chain = [Point(n, load_n, load_angle_deg, p) for n in speeds]
        start = None
        if solved:
            near = min(solved, key=lambda k: ((k[0] - speeds[0]) / s_span) ** 2 + ((k[1] - p) / p_span) ** 2)
            chain = [Point(near[0], load_n, load_angle_deg, near[1]), *chain]
            start = solved[near]
        rs = continuation(bearing, chain, start=start, **solve_options)
        if start is not None:
            rs = rs[1:]
        for n, r in zip(speeds, rs, strict=True):
            out[(n, p)] = {"X": None if r.start_state is None else [float(v) for v in r.start_state.X],
                           "converged": bool(r.converged), "message": r.message, "warnings": list(r.warnings)}
            if r.start_state is not None:
                solved[(n, p)] = r.start_state
    return out
