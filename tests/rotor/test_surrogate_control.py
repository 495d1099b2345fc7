"""Control coefficients through the surrogate: learned over speed × P_inj from a database that stores
``B_inj_full`` and checked on held-out direct solves (the independent reference); served by the rotor's
surrogate source, so ``tpjb rotor … --surrogate SUR --controller FILE`` closes the loop.

The database is isothermal on a coarse film mesh (12 × 4, a few seconds), 5 × 5 training points and 6
held-out points inside the box. The bounds: the surrogate's own uncertainty (held-out errors within
two predicted standard deviations at 80 % of the points on average) and, for the loaded pads' journal
rows (smooth in speed and pressure), a largest relative error of 3 % (measured 0.3–1 %; the upper,
lightly loaded pads, which unload at some speeds, are only covered by the uncertainty).
"""

from pathlib import Path

import numpy as np
import pytest

from tpjb import database
from tpjb import surrogate as sg

ROOT = Path(__file__).resolve().parents[2]
PAPER = ROOT / "config" / "bearings" / "cerda-varela-santos-2012.yaml"
KW = {"load_n": 1918.0, "physics": "isothermal", "mesh": {"circumferential": 12, "axial": 4, "radial": 2}}
OUTPUTS = ["K_reduced", "C_reduced", "B_inj_journal", "B_inj_reduced", "B_inj_pad"]


def _points(speeds, pressures):
    return database.combine_points([
        database.solve_point_dataset(PAPER, speed_rpm=float(s), p_inj_bar=float(p), **KW)
        for s, p in zip(speeds, pressures, strict=True)])


@pytest.fixture(scope="module")
def data():
    S, P = np.meshgrid([3000, 5250, 7500, 9750, 12000], [0, 10, 20, 30, 40], indexing="ij")
    train = database.to_grid(_points(S.ravel(), P.ravel()))
    rng = np.random.default_rng(5)
    hold = _points(rng.uniform(3500, 11500, 6), rng.uniform(2, 38, 6))
    return train, hold, sg.fit(train, OUTPUTS)


def test_surrogate_learns_the_control_coefficients(data):
    train, hold, sur = data
    assert {"B_inj_journal", "B_inj_reduced"} <= set(sur.layout)
    assert sur.layout["B_inj_journal"]["dims"] == ["row", "pad"]
    rows = {r["output"]: r for r in sg.validate(sur, hold)}
    control = [r for name, r in rows.items() if name.startswith("B_inj")]
    assert len(control) == 2 * 2 * 5 + 5 and all(r["n_test"] == 6 for r in control)
    assert sur.layout["B_inj_pad"]["coords"]["pad_coordinate"] == ["tilt"]
    assert np.mean([r["coverage_2sigma"] for r in control]) >= 0.8
    for pad in (3, 4, 5):                          # the loaded pads, about the 270° load
        for row in "xy":
            assert rows[f"B_inj_journal[{row},{pad}]"]["max_rel_error"] < 0.03

    # what it learns: a free tilting pad transmits no moment about its pivot, so (linear kinematics)
    # the condensed rows of pad k act along its pivot direction, B_red[:, k] ∥ (cos φ_k, sin φ_k)
    from tpjb.config import load_bearing

    derived = sg.with_control_outputs(hold)
    own = derived["B_inj_pad"].sel(pad_coordinate="tilt")
    for k in range(1, 6):
        ref = hold["B_inj_full"].sel(dof_row=f"pad{k}_tilt", pad=k)
        np.testing.assert_array_equal(own.sel(pad=k).values, ref.values)
    red = derived["B_inj_reduced"]
    phi = np.asarray(load_bearing(PAPER).pads.pivot_angles)
    cross = red.sel(row="x").values * np.sin(phi) - red.sel(row="y").values * np.cos(phi)
    assert np.max(np.abs(cross)) <= 1e-10 * np.max(np.abs(red.values))


def test_save_load_keeps_the_control_outputs(data, tmp_path):
    _, _, sur = data
    sur.save(tmp_path / "s.nc")
    back = sg.load(tmp_path / "s.nc")
    a = sur.predict(speed_rpm=[4000.0, 8000.0], p_inj_bar=15.0)
    b = back.predict(speed_rpm=[4000.0, 8000.0], p_inj_bar=15.0)
    np.testing.assert_array_equal(a["B_inj_reduced"].values, b["B_inj_reduced"].values)


def test_rotor_closed_loop_on_a_surrogate(data, tmp_path, closed_loop_against_open):
    """Zero gains: the open loop at the bias pressure; a PD loop moves the log decrements."""
    from tpjb.rotor.sources import SurrogateControlBearing, model_from_file

    _, _, sur = data
    path = tmp_path / "sur.nc"
    sur.save(path)
    model = model_from_file(path)
    assert isinstance(model, SurrogateControlBearing)
    cc = model.control(9000.0, 1918.0, 20.0)
    assert cc.dofs == ("x", "y") and cc.B.shape == (2, 5)
    closed_loop_against_open(["--surrogate", str(path)])
