"""An ETHD point does not depend on the points solved before it in the same process, and solving
does not change the cached pad model (its views carry the point's influence map and warm-start
history). The reference is the same point solved first: a repeat must give it to 1e-9 — the pads'
warm-start projections are accepted within 1e-3 of the load, and a shared history showed at 2e-6
in h_min; what is left is the iterative solvers' own tolerance (GMRES 1e-10; measured 1e-11)."""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np

from tpjb.bearing.ethd import thermal_growth_model
from tpjb.bearing.solve import solve_point
from tpjb.config import load_bearing

PAPER = Path(__file__).resolve().parents[2] / "config/bearings/cerda-varela-santos-2012.yaml"
MESH = {"circumferential": 12, "axial": 4, "radial": 2}


KEYS = ("T_max_c", "T_pad_max_c", "h_min_m", "journal_position_m", "K_reduced_n_m", "C_reduced_n_s_m")


def test_a_repeated_ethd_point_is_the_first_one():
    b = load_bearing(PAPER, mesh=MESH)
    kw = dict(load_n=1918.0, physics="ethd", modes_per_pad=2)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        first = solve_point(b, speed_rpm=9000.0, p_inj_bar=20.0, **kw)
        solve_point(b, speed_rpm=4500.0, p_inj_bar=40.0, **kw)
        again = solve_point(b, speed_rpm=9000.0, p_inj_bar=20.0, **kw)
    assert first.converged and again.converged
    a, c = first.to_json_dict(), again.to_json_dict()
    assert a["iterations"] == c["iterations"]
    for k in KEYS:
        x, y = np.asarray(a[k], dtype=float), np.asarray(c[k], dtype=float)
        np.testing.assert_allclose(y, x, rtol=0, atol=1e-9 * np.abs(x).max(), err_msg=k)
    cached = thermal_growth_model(b)
    assert cached.pads.influence_map is None and cached.pads._history is None and cached._history is None
