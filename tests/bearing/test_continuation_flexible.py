"""Continuation and start states with flexible pads (tilt + one bending mode per pad).

* A speed sweep with ``modes_per_pad=2`` measures its states in their own coordinates (12 on the
  paper's five pads, not the rigid model's 7).
* The pipeline's isothermal pass solves rigid pads (journal + one tilt per pad); a flexible-pad
  point started from such a state takes its journal position and tilts, bending modes at zero.

Reference: the same points solved from the default start where that start lands on the same branch
(the same pads unloaded): the equilibrium is a root of R(X) = 0, independent of where Newton
starts, so both agree to the Newton tolerance (1e-9 of the load on the scaled residual: far below
1e-6 of the direct stiffness and of the eccentricity).
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from tpjb.bearing.continuation import grid_start_states, speed_sweep
from tpjb.bearing.point import StartState
from tpjb.bearing.solve import solve_point
from tpjb.config import load_bearing
from tpjb.config.errors import ConfigError

ROOT = Path(__file__).resolve().parents[2]
MU = 0.014


@pytest.fixture(scope="module")
def paper():
    return load_bearing(ROOT / "config/bearings/cerda-varela-santos-2012.yaml")


def assert_same_point(r, d, rtol: float = 1e-6) -> None:
    assert r.converged and d.converged, (r.message, d.message)
    assert r.unloaded_pads == d.unloaded_pads                 # the same branch
    (K, C), (Kd, Cd) = r.reduced(), d.reduced()
    assert np.max(np.abs(K - Kd) / np.abs(np.diag(Kd))[:, None]) < rtol
    assert np.max(np.abs(C - Cd) / np.abs(np.diag(Cd))[:, None]) < rtol
    assert abs(r.eccentricity_ratio - d.eccentricity_ratio) < rtol * d.eccentricity_ratio
    assert r.coefficients.dofs == d.coefficients.dofs


def test_flexible_speed_sweep(paper) -> None:
    passive = dataclasses.replace(paper, injection=None)     # one branch over the whole range
    speeds = (7500.0, 8250.0, 9000.0)
    rs = speed_sweep(passive, speeds, load_n=1918, viscosity_pa_s=MU, modes_per_pad=2)
    assert all(r.start_state.X.shape == (12,) for r in rs)
    for n, r in zip(speeds, rs, strict=True):
        assert not r.warnings, r.warnings
        assert_same_point(r, solve_point(passive, speed_rpm=n, load_n=1918, viscosity_pa_s=MU,
                                         modes_per_pad=2))


def test_flexible_point_from_rigid_start_state(paper) -> None:
    # (at 40 bar every pad carries pressure: one branch, which the default start finds too)
    states = grid_start_states(paper, [(6000.0, 40.0), (7500.0, 40.0)], load_n=1918, viscosity_pa_s=MU)
    X = np.array(states[(7500.0, 40.0)]["X"])
    assert X.shape == (7,)
    kw = dict(speed_rpm=7500, load_n=1918, p_inj_bar=40.0, viscosity_pa_s=MU, modes_per_pad=2)
    r = solve_point(paper, **kw, start=StartState(X=X))
    assert not r.warnings, r.warnings                         # no fallback to the default start
    assert_same_point(r, solve_point(paper, **kw))


def test_start_state_of_another_bearing_is_bad_input(paper) -> None:
    with pytest.raises(ConfigError, match="start"):
        solve_point(paper, speed_rpm=7500, load_n=1918, viscosity_pa_s=MU, start=StartState(X=np.zeros(5)))
