"""THD and ETHD continuation along speed (docs/theory/equilibrium.md §3), on a coarse mesh.

The paper's bearing at 20 bar, film mesh 20 × 6 × 2 layers: THD (adiabatic pads) at 6000–9000 rpm,
ETHD (conducting, flexible pads: tilt and one bending mode, the paper's two coordinates per pad) at
7500 and 9000 rpm (marked slow: it builds the pad model).
Every continued point starts from its neighbours' converged states, temperatures included
(``StartState.thermal``, extrapolated along the chain from the third point on). Reference: the
same points solved independently from the default start — the THD fixed point does not depend on
where its iteration starts, so both must agree to the loop's own tolerance (RMS temperature change
below 0.05 K: T within 0.1 K, K, C and h_min within 1e-3).
The thermal predictor (below): the same points in fewer outer iterations than from the neighbours'
temperatures, on both drivers (ETHD, marked slow, at 6000–8250 rpm: 3 outer iterations at the
predicted points against 5).
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

import tpjb.bearing.continuation as continuation
from tpjb.bearing.point import StartState
from tpjb.bearing.solve import solve_point
from tpjb.config import load_bearing

ROOT = Path(__file__).resolve().parents[2]
SPEEDS = {"thd": (6000.0, 7500.0, 9000.0), "ethd": (7500.0, 9000.0)}
MODES = {"thd": 1, "ethd": 2}


@pytest.fixture(scope="module")
def coarse():
    b = load_bearing(ROOT / "config/bearings/cerda-varela-santos-2012.yaml")
    return dataclasses.replace(b, mesh=dataclasses.replace(b.mesh, circumferential=20, axial=6, radial=2))


def _same_as_from_scratch(bearing, physics: str, speed_rpm: float, r):
    """The point solved from scratch, asserted equal to ``r`` to the loop's tolerance (module
    docstring); returned."""
    d = solve_point(bearing, speed_rpm=speed_rpm, load_n=1918, p_inj_bar=20.0, physics=physics,
                    modes_per_pad=MODES[physics])
    assert d.converged
    (K, C), (Kd, Cd) = r.reduced(), d.reduced()
    assert np.max(np.abs(K - Kd) / np.abs(np.diag(Kd))[:, None]) < 1e-3
    assert np.max(np.abs(C - Cd) / np.abs(np.diag(Cd))[:, None]) < 1e-3
    assert abs(r.h_min - d.h_min) < 1e-3 * d.h_min
    assert abs(r.T_max_c - d.T_max_c) < 0.1 and abs(r.T_mean_c - d.T_mean_c) < 0.1
    return d


@pytest.mark.parametrize("physics", ["thd", pytest.param("ethd", marks=pytest.mark.slow)])
def test_thermal_speed_sweep_carries_temperatures(coarse, monkeypatch, physics) -> None:
    starts = []
    solve = continuation.solve_point

    def spy(*args, **kwargs):
        starts.append(kwargs.get("start"))
        return solve(*args, **kwargs)

    monkeypatch.setattr(continuation, "solve_point", spy)
    rs = continuation.speed_sweep(coarse, SPEEDS[physics], load_n=1918, p_inj_bar=20.0, physics=physics,
                                  modes_per_pad=MODES[physics])
    assert all(r.converged and not r.warnings for r in rs), [(r.message, r.warnings) for r in rs]
    assert starts[1:] and all(s is not None and s.thermal is not None and s.thermal.get("T") is not None
                              for s in starts[1:])
    for n, r in zip(SPEEDS[physics], rs, strict=True):
        d = _same_as_from_scratch(coarse, physics, n, r)
        if n != SPEEDS[physics][0]:
            assert r.iterations <= d.iterations      # the neighbour's temperatures are a better start


# -- the thermal predictor ---------------------------------------------------------------------------
#
# Four speeds in 750 rpm steps. From the third point on, the chain extrapolates the driver's
# temperatures (film, grooves, walls, thermal distortion) with the polynomial that extrapolates X.
# Reference: the same points solved from scratch. The outer loop stops when its last update is below
# 0.05 K RMS (1 K at any node) and 1e-4 of each coordinate's scale; the loop contracts (~5x per
# iteration), so a converged state lies within about that update of the fixed point and two of them
# within twice it: T_max and T_mean within 0.1 K, K, C (relative to the direct terms) and h_min
# within 1e-3 — whatever the start. The predictor's benefit is counted in outer iterations (every
# solve of the chain after the first point, trial steps included), against the same chain started
# from the neighbours' temperatures (measured ETHD: 3 outer iterations at the third and fourth point
# against 5; THD fewer too).

PREDICTOR_SPEEDS = (6000.0, 6750.0, 7500.0, 8250.0)


def _chain_iterations(bearing, physics: str, monkeypatch, thermal_predictor: bool):
    counted: list[int] = []
    solve = continuation.solve_point

    def spy(*args, **kwargs):
        r = solve(*args, **kwargs)
        counted.append(int(r.iterations))
        return r

    monkeypatch.setattr(continuation, "solve_point", spy)
    rs = continuation.speed_sweep(bearing, PREDICTOR_SPEEDS, load_n=1918, p_inj_bar=20.0, physics=physics,
                                  modes_per_pad=MODES[physics], thermal_predictor=thermal_predictor)
    monkeypatch.setattr(continuation, "solve_point", solve)
    return rs, sum(counted[1:])


@pytest.mark.parametrize("physics", ["thd", pytest.param("ethd", marks=pytest.mark.slow)])   # (ETHD: ~1 min)
def test_thermal_predictor_same_points_fewer_outer_iterations(coarse, monkeypatch, physics) -> None:
    rs, its = _chain_iterations(coarse, physics, monkeypatch, thermal_predictor=True)
    plain, its_plain = _chain_iterations(coarse, physics, monkeypatch, thermal_predictor=False)
    assert all(r.converged and not r.warnings for r in rs + plain), [(r.message, r.warnings) for r in rs]
    assert its < its_plain, (its, its_plain)
    for n, r in zip(PREDICTOR_SPEEDS, rs, strict=True):
        _same_as_from_scratch(coarse, physics, n, r)


def test_thermal_prediction_is_the_polynomial_of_x() -> None:
    # every array of the thermal data is extrapolated with X's weights (here: a quadratic in log
    # speed, exact for data quadratic in log speed); entries that are not arrays in every state are
    # the newest state's
    speeds = (3000.0, 3750.0, 4500.0)
    target = 5250.0

    def quad(n: float) -> np.ndarray:
        u = np.log(n)
        return np.array([1.0 + 2.0 * u - 0.3 * u**2, -0.5 * u**2])

    history = [(float(i), StartState(X=quad(n), thermal={"T": 50.0 + 10.0 * quad(n), "walls": None,
                                                           "tag": i}),
                continuation.Point(n, 1918.0)) for i, n in enumerate(speeds)]
    pred = continuation._predict(history, 3.0, target=continuation.Point(target, 1918.0))
    np.testing.assert_allclose(pred.X, quad(target), rtol=1e-10)
    np.testing.assert_allclose(pred.thermal["T"], 50.0 + 10.0 * quad(target), rtol=1e-10)
    assert pred.thermal["walls"] is None and pred.thermal["tag"] == 2
    off = continuation._predict(history, 3.0, target=continuation.Point(target, 1918.0), thermal=False)
    assert off.thermal is history[-1][1].thermal
