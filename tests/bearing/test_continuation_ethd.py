"""ETHD continuation along speed on the paper's bearing with its holes open at 0 bar (slow: the
paper mesh, 13 speeds 3000–12000 rpm in 750 rpm steps, 1918 N; the bearing file's cross-film model
and two coordinates per pad).

The lightly loaded upper pads (1 and 2) have several ETHD tilt branches below ~5200 rpm. The chain
must stay on one branch wherever it can and say where it cannot: every change of the unloaded pads
(a tilt branch) comes at a point whose ``warnings`` and ``message`` report a branch switch or a
fold, never silently. Reference for "one branch" (issue criterion): between reported switches every
interior point lies within 0.5 % of its direct terms (K, C, reduced synchronously), 0.5 µm in h_min
and 1 K in T_max and T_mean of the cubic in log speed through two neighbours on each side; the
segment from the last switch up to 12000 rpm (all pads loaded) is long enough for that test.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from tpjb.bearing.continuation import curve_deviation, curve_deviation_absolute, speed_sweep
from tpjb.config import load_bearing

ROOT = Path(__file__).resolve().parents[2]
SPEEDS = np.arange(3000, 12001, 750)


@pytest.mark.slow
def test_open_holes_ethd_chain_one_branch_between_reported_switches() -> None:
    paper = load_bearing(ROOT / "config/bearings/cerda-varela-santos-2012.yaml")
    rs = speed_sweep(paper, SPEEDS, load_n=1918, p_inj_bar=0.0, physics="ethd")
    assert all(r.converged for r in rs), [r.message for r in rs]
    reported = [i for i, r in enumerate(rs)
                if any(w.startswith(("branch switch", "fold")) for w in r.warnings)]
    for i in reported:
        assert "branch switch" in rs[i].message or "fold" in rs[i].message, rs[i].message
    bounds = [0, *reported, len(rs)]
    long_segments = 0
    for lo, hi in zip(bounds[:-1], bounds[1:], strict=True):
        segment = rs[lo:hi]
        # the unloaded pads change only at a reported point
        assert len({tuple(r.unloaded_pads) for r in segment}) == 1, [r.unloaded_pads for r in segment]
        if len(segment) < 5:
            continue
        long_segments += 1
        dev = curve_deviation(segment, SPEEDS[lo:hi])
        ab = curve_deviation_absolute(segment, SPEEDS[lo:hi])
        assert dev["K"] <= 5e-3 and dev["C"] <= 5e-3, dev
        assert ab["h_min_m"] <= 0.5e-6 and ab["T_max_k"] <= 1.0 and ab["T_mean_k"] <= 1.0, ab
    assert long_segments >= 1 and len(rs) - bounds[-2] >= 9, bounds   # one branch 6000–12000 rpm
