"""The paper figures name the passive baseline (bearing without holes, stored at pressure 0) "passive",
never "0 bar", which is the bearing with its holes open."""

import numpy as np
import xarray as xr

from tpjb.plots import paper


def _unbalance(case, p):
    s = np.linspace(1000, 9000, 5)
    attrs = {"p_inj_bar": p, "probe_node": 3, **({"bearing_case": case} if case else {})}
    return xr.Dataset({"amplitude_pkpk": (("case", "speed_rpm"), np.ones((1, s.size)) * 1e-5),
                       "api_limit": ((), 5e-5)}, coords={"case": ["u1"], "speed_rpm": s}, attrs=attrs)


def _stability(case, p):
    s = np.linspace(1000, 9000, 5)
    return xr.Dataset({"least_log_decrement": (("p_inj_bar", "speed_rpm"), np.full((1, s.size), 0.1)),
                       "onset_speed": (("p_inj_bar",), [np.nan])},
                      coords={"p_inj_bar": [p], "speed_rpm": s}, attrs={"bearing_case": case})


def test_passive_and_open_holes_are_told_apart():
    cases = [_unbalance("passive", 0.0), _unbalance("0 bar", 0.0), _unbalance(None, 20.0)]
    fig = paper.unbalance_figure(cases)
    labels = [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
    assert labels[:3] == ["passive", "0 bar", "20 bar"]
    fig = paper.stability_figure([_stability("passive", 0.0), _stability("0 bar", 0.0)])
    assert [t.get_text() for t in fig.axes[0].get_legend().get_texts()] == ["passive", "0 bar"]
