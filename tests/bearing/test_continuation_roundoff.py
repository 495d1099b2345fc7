"""A point reached by continuation is the point solved from scratch, to round-off.

Reference: the same operating point solved from the default start (coarse level, tilt scan), on the
same branch (the same pads unloaded). Both are roots of R(X) = 0 reached from different sides;
Newton stops at its tolerance (1e-9 of the load), and one more Newton step from there (quadratic
convergence) puts both at round-off: their scaled residuals below 1e-12, so their states differ by
round-off over the smallest scaled stiffness. The coefficients, evaluated at those states, then
agree to 1e-9 of the direct terms — the Newton tolerance alone would leave ~1e-7 (the residual
over a soft tilt's stiffness, and the stiffness of the iterate before the last).
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from tpjb.bearing.continuation import speed_sweep
from tpjb.bearing.solve import solve_point
from tpjb.config import load_bearing

ROOT = Path(__file__).resolve().parents[2]
SPEEDS = (4500.0, 6000.0, 7500.0, 9000.0)
RTOL = 1e-9


@pytest.fixture(scope="module")
def paper():
    return load_bearing(ROOT / "config/bearings/cerda-varela-santos-2012.yaml")


@pytest.mark.parametrize("case", ["injected 40 bar", "passive"])
def test_continued_point_equals_point_from_scratch(paper, case) -> None:
    bearing, p = (paper, 40.0) if case != "passive" else (dataclasses.replace(paper, injection=None), 0.0)
    chain = speed_sweep(bearing, SPEEDS, load_n=1918, p_inj_bar=p, viscosity_pa_s=0.014)
    for n, rc in zip(SPEEDS, chain, strict=True):
        rs = solve_point(bearing, speed_rpm=n, load_n=1918, p_inj_bar=p, viscosity_pa_s=0.014)
        assert rc.converged and rs.converged and rc.unloaded_pads == rs.unloaded_pads
        assert rc.residual < 1e-12 and rs.residual < 1e-12, (rc.residual, rs.residual)
        (Kc, Cc), (K, C) = rc.reduced(), rs.reduced()
        assert np.max(np.abs(K - Kc) / np.abs(np.diag(K))[:, None]) < RTOL
        assert np.max(np.abs(C - Cc) / np.abs(np.diag(C))[:, None]) < RTOL
        full = np.abs(np.diag(rs.coefficients.K))
        assert np.max(np.abs(rs.coefficients.K - rc.coefficients.K) / np.sqrt(np.outer(full, full))) < RTOL
        assert abs(rc.eccentricity_ratio - rs.eccentricity_ratio) < RTOL * rs.eccentricity_ratio
        assert abs(rc.h_min - rs.h_min) < RTOL * rs.h_min
