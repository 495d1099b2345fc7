"""THD and ETHD continuation along speed (docs/theory/equilibrium.md §3), on a coarse mesh.

The paper's bearing at 20 bar, film mesh 20 × 6 × 2 layers: THD (adiabatic pads) at 6000–9000 rpm,
ETHD (conducting, flexible pads: tilt and one bending mode, the paper's two coordinates per pad) at
7500 and 9000 rpm (marked slow: it builds the pad model).
Every continued point starts from its neighbour's converged state, temperatures included
(``StartState.thermal``). Reference: the same points solved independently from the default start —
the THD fixed point does not depend on where its iteration starts, so both must agree to the loop's
own tolerance (RMS temperature change below 0.05 K: T within 0.1 K, K, C and h_min within 1e-3).
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

import tpjb.bearing.continuation as continuation
from tpjb.bearing.solve import solve_point
from tpjb.config import load_bearing

ROOT = Path(__file__).resolve().parents[2]
SPEEDS = {"thd": (6000.0, 7500.0, 9000.0), "ethd": (7500.0, 9000.0)}
MODES = {"thd": 1, "ethd": 2}


@pytest.fixture(scope="module")
def coarse():
    b = load_bearing(ROOT / "config/bearings/cerda-varela-santos-2012.yaml")
    return dataclasses.replace(b, mesh=dataclasses.replace(b.mesh, circumferential=20, axial=6, radial=2))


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
        d = solve_point(coarse, speed_rpm=n, load_n=1918, p_inj_bar=20.0, physics=physics,
                        modes_per_pad=MODES[physics])
        assert d.converged
        (K, C), (Kd, Cd) = r.reduced(), d.reduced()
        assert np.max(np.abs(K - Kd) / np.abs(np.diag(Kd))[:, None]) < 1e-3
        assert np.max(np.abs(C - Cd) / np.abs(np.diag(Cd))[:, None]) < 1e-3
        assert abs(r.h_min - d.h_min) < 1e-3 * d.h_min
        assert abs(r.T_max_c - d.T_max_c) < 0.1 and abs(r.T_mean_c - d.T_mean_c) < 0.1
        if n != SPEEDS[physics][0]:
            assert r.iterations <= d.iterations      # the neighbour's temperatures are a better start
