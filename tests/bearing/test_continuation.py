"""Continuation along speed (docs/theory/equilibrium.md §3).

* The paper's bearing with its holes open at 0 bar (isothermal, 0.014 Pa s), 3000–12000 rpm in
  750 rpm steps: the lightly loaded upper pads have several tilt branches. Reference for "one
  branch": every point lies within 0.5 % of its direct term of the cubic in log speed through two
  neighbours on each side (K, C reduced synchronously; h_min relative). Where the continued branch
  ends the point must say so (a branch switch or fold in ``warnings`` and ``message``), and only
  the points before it are held to the smoothness test. The upward branch ends because its lightly
  loaded pad 2 runs into its unloaded tilt δ₀ (its margin above δ₀ falls monotonically to under a
  tenth of its 3000 rpm value, and the pad's unloaded state is unstable there): the switch note
  must name pad 2.
* The passive bearing (no holes) has one branch over the whole range.
* The algorithm itself on a manufactured problem with two branches whose fold is known: the step
  is halved where the full step fails, and the jump past the fold is reported.
* A clockwise bearing is solved mirrored: its start state restarts Newton at its own solution.
* The predictor: the exact tangents dX/dq against central differences of neighbouring
  equilibria, and the Hermite extrapolation exact for a quintic.
"""

from __future__ import annotations

import dataclasses
import re
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from tpjb.bearing.continuation import Point, _advance, _predict, curve_deviation, speed_sweep
from tpjb.bearing.equilibrium import unloaded_tilt
from tpjb.bearing.point import StartState, bearing_model, mirrored
from tpjb.bearing.solve import solve_point
from tpjb.config import load_bearing

ROOT = Path(__file__).resolve().parents[2]
SPEEDS = np.arange(3000, 12001, 750)


@pytest.fixture(scope="module")
def paper():
    return load_bearing(ROOT / "config/bearings/cerda-varela-santos-2012.yaml")


def test_open_holes_speed_chain_one_branch(paper) -> None:
    rs = speed_sweep(paper, SPEEDS, load_n=1918, viscosity_pa_s=0.014)
    assert all(r.converged for r in rs)
    ends = [i for i, r in enumerate(rs) if any(w.startswith(("branch switch", "fold")) for w in r.warnings)]
    for i in ends:
        assert "branch switch" in rs[i].message or "fold" in rs[i].message
    n = ends[0] if ends else len(rs)
    assert n >= 9, "the continued branch must reach at least 9000 rpm"
    dev = curve_deviation(rs[:n], SPEEDS[:n])
    assert max(dev.values()) <= 5e-3, dev
    unloaded = {tuple(r.unloaded_pads) for r in rs[:n]}
    assert len(unloaded) == 1, unloaded          # one branch: the same pads unloaded throughout
    if ends:
        # why the branch ends: its lightly loaded pad 2 approaches its unloaded tilt δ₀ (its film
        # just stops converging) linearly in speed, and the note names it among the pads that jump
        model = bearing_model(paper, "fine")
        margin = [float(r.start_state.X[3] - unloaded_tilt(model, r.start_state.X)[0][1]) for r in rs[:n]]
        assert all(m > 0.0 for m in margin) and np.all(np.diff(margin) < 0.0), margin
        assert margin[-1] < 0.1 * margin[0], margin
        assert re.search(r"tilt jumped on pad\(s\) .*\b2 \(", rs[ends[0]].warnings[0]), rs[ends[0]].warnings


def test_passive_speed_chain(paper) -> None:
    passive = dataclasses.replace(paper, injection=None)
    rs = speed_sweep(passive, SPEEDS, load_n=1918, viscosity_pa_s=0.014)
    assert all(r.converged and not r.warnings for r in rs)
    dev = curve_deviation(rs, SPEEDS)
    assert max(dev.values()) <= 5e-3, dev


def test_clockwise_start_state_restarts_at_its_solution(paper) -> None:
    cw = mirrored(paper)                         # the mirror image about x: the load goes to +y
    r = solve_point(cw, speed_rpm=9000, load_n=1918, load_angle_deg=90, viscosity_pa_s=0.014)
    ccw = solve_point(paper, speed_rpm=9000, load_n=1918, viscosity_pa_s=0.014)
    np.testing.assert_allclose(r.journal_position, ccw.journal_position * [1, -1], atol=1e-9 * 102e-6)
    again = solve_point(cw, speed_rpm=9000, load_n=1918, load_angle_deg=90, viscosity_pa_s=0.014,
                        start=r.start_state)
    assert again.converged and again.iterations == 1
    np.testing.assert_allclose(again.journal_position, r.journal_position, atol=1e-12)


# -- the algorithm on a manufactured problem ---------------------------------------------------------
#
# States X(λ) on two branches: the upper branch x = +sqrt(λ) exists for all λ ≥ 0, the lower branch
# x = −sqrt(2 − λ) ends in a fold at λ = 2. The fake solver "converges" to the branch
# root nearest to its start if that root lies within 0.3 of it (a Newton basin), else fails.

def _fake_solver(p: Point, start: StartState | None):
    lam = p.load_n
    roots = [np.sqrt(lam)] + ([-np.sqrt(2.0 - lam)] if lam <= 2.0 else [])
    x0 = start.X[0]
    best = min(roots, key=lambda r: abs(r - x0))
    ok = abs(best - x0) <= 0.3
    X = np.array([best if ok else x0])
    return SimpleNamespace(converged=ok, start_state=StartState(X=X) if ok else None,
                           message="converged" if ok else "line search failed", warnings=[])


def test_step_halving_and_fold_report() -> None:
    a, b = Point(0.0, 1.0), Point(0.0, 1.9)
    history = [(0.0, StartState(X=np.array([-1.0])))]
    r = _advance(a, b, 0.0, history, _fake_solver, np.ones(1), jump_tol=0.05, min_step=1 / 64)
    assert r.converged and not r.warnings
    np.testing.assert_allclose(r.start_state.X, [-np.sqrt(0.1)])
    assert len(history) > 2                     # the full step was too far: it was halved
    # past the fold the lower branch is gone: the jump to the upper branch is reported
    r2 = _advance(b, Point(0.0, 2.3), 1.0, history, _fake_solver, np.ones(1), jump_tol=0.05,
                  min_step=1 / 64)
    folds = [w for w in r2.warnings if w.startswith("fold")]
    assert folds and not r2.converged, r2.warnings
    lo, hi = (float(v) for v in re.findall(r"load_n ([0-9.]+) and ([0-9.]+)", folds[0])[0])
    assert lo <= 2.0 <= hi and hi - lo <= 0.4 / 64 + 1e-12, folds[0]


@pytest.mark.parametrize(("key", "step"), [("speed_rpm", 5.0), ("load_n", 5.0), ("p_inj_bar", 0.05)])
def test_start_state_tangent_matches_finite_differences(paper, key, step) -> None:
    # the exact derivative dX/dq that the Hermite predictor uses, against central differences of two
    # neighbouring equilibria (second order: the difference is ~ step² X''' ≪ 1e-4 of dX/dq here)
    base = {"speed_rpm": 6000.0, "load_n": 1918.0, "p_inj_bar": 10.0}
    r0 = solve_point(paper, **base, viscosity_pa_s=0.014)
    X = []
    for sign in (1.0, -1.0):
        kw = dict(base, **{key: base[key] + sign * step})
        r = solve_point(paper, **kw, viscosity_pa_s=0.014, start=r0.start_state)
        assert r.converged and r.unloaded_pads == r0.unloaded_pads
        X.append(r.start_state.X)
    fd = (X[0] - X[1]) / (2.0 * step)
    exact = r0.start_state.dX[key]
    assert np.max(np.abs(fd - exact)) <= 1e-4 * np.max(np.abs(exact))


def test_hermite_predictor_is_exact_for_quintics() -> None:
    # values and slopes at three speeds determine a degree-5 polynomial: its extrapolation is exact
    coef = np.array([[0.3, -1.2, 0.5, 2.0, -0.7, 0.25], [1.0, 0.0, -0.4, 0.1, 0.3, -0.05]])  # per power

    def state(rpm: float) -> StartState:
        x = rpm / 1000.0
        X = coef @ x ** np.arange(6)
        dX = coef @ (np.arange(6) * x ** np.maximum(np.arange(6) - 1, 0)) / 1000.0    # per rpm
        return StartState(X=X, dX={"speed_rpm": dX, "load_n": 0 * dX, "p_inj_bar": 0 * dX})

    history = [(float(i), state(n), Point(n, 1918.0)) for i, n in enumerate((3000.0, 3750.0, 4125.0))]
    pred = _predict(history, 3.0, target=Point(5250.0, 1918.0))
    np.testing.assert_allclose(pred.X, state(5250.0).X, rtol=1e-10)


def test_restart_on_an_unstable_tilt_root_finds_the_stable_state(paper) -> None:
    # At 5250 rpm, 0 bar, pad 2's pivot moment has three roots above its unloaded tilt δ₀ (scanned
    # at the equilibrium journal position: δ₀ + 0.014, + 0.29 and + 0.42 tilt scales, the middle
    # one with dM/dδ > 0, unstable). A restart with pad 2 at the unstable root must not end there
    # (nor fail): the pad is unloaded and re-examined, and the state is the stable one that the
    # default start reaches (reference: that solve, the same pads unloaded, to the tolerance).
    ref = solve_point(paper, speed_rpm=5250, load_n=1918, viscosity_pa_s=0.014)
    model = bearing_model(paper, "fine")
    X = ref.start_state.X.copy()
    scale = model.coordinate_scales()[3]
    X[3] = unloaded_tilt(model, X)[0][1] + 0.29 * scale
    r = solve_point(paper, speed_rpm=5250, load_n=1918, viscosity_pa_s=0.014, start=StartState(X=X),
                    fallback=False)
    assert r.converged and not r.warnings, (r.message, r.warnings)
    assert r.unloaded_pads == ref.unloaded_pads
    assert np.max(np.abs((r.start_state.X - ref.start_state.X) / model.coordinate_scales())) < 1e-6


def test_branch_note_names_the_pads_that_changed_state(paper) -> None:
    # the start state's unloaded pads, read off its tilts (at δ₀), are the ones its solve reported
    from tpjb.bearing.solve import _branch_notes

    r = solve_point(paper, speed_rpm=5250, load_n=1918, viscosity_pa_s=0.014)
    assert r.unloaded_pads                                  # a state with unloaded pads
    same = SimpleNamespace(unloaded_pads=list(r.unloaded_pads), physics="ethd")
    assert _branch_notes(paper, r.start_state, same) == []
    other = SimpleNamespace(unloaded_pads=[], physics="ethd")
    (note,) = _branch_notes(paper, r.start_state, other)
    assert note.startswith("tilt branch") and str(list(r.unloaded_pads)) in note, note
