"""The grid's continuation chains (tpjb.database.chain) and their store of finished points.

References: a chain's points against the same points solved from scratch (a converged point does
not depend on its start beyond the outer loop's convergence criterion, tpjb.bearing.thermal:
RMS temperature update below 0.05 K, coordinates settled to 1e-4 of their scale — two solves
each within it differ by at most twice); the solves a rerun makes, counted, against the points a
killed chain had finished; the start each point is given, against the rule (its neighbour's
converged state; after a failure, the last converged one).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from tpjb.bearing import solve_point
from tpjb.bearing.point import StartState
from tpjb.database import read, solve_point_dataset
from tpjb.database.chain import ChainPoint, ChainStopped, plan_chains, solve_chain
from tpjb.database.points import PointInputs
from tpjb.database.store import PointStore, chain_base, point_fingerprint

ROOT = Path(__file__).resolve().parents[2]
PAPER = ROOT / "config" / "bearings" / "cerda-varela-santos-2012.yaml"
MESH = {"circumferential": 16, "axial": 4, "radial": 1}
LOAD = 1918.0
#: the outer loop's criteria (tpjb.bearing.thermal.thermal_equilibrium's defaults)
TOL_TEMPERATURE_K, TOL_POSITION = 0.05, 1e-4


def test_plan_orders_the_chain_fastest_first_and_puts_other_points_on_the_nearest_pressure():
    points = [(3000, 0), (6000, 0), (9000, 0), (3000, 4000), (9000, 4000), (5000, 1000), (7000, 3000),
              (4000, 2000), (8000, 2000)]
    plan = plan_chains(points, [0, 4000])
    # 2000 kPa is as near 0 as 4000 kPa: the lower chain takes it; off the chain slowest first
    assert plan[0] == [(9000, 0, True), (6000, 0, True), (3000, 0, True), (4000, 2000, False),
                       (5000, 1000, False), (8000, 2000, False)]
    assert plan[4000] == [(9000, 4000, True), (3000, 4000, True), (7000, 3000, False)]
    plan3 = plan_chains(points, [0, 2000, 4000])
    assert [p[:2] for p in plan3[2000]] == [(8000, 2000), (4000, 2000), (7000, 3000)]
    assert plan3[0][-1] == (5000, 1000, False)


def _chain(tmp: Path, speeds, p_bar: float, **kw) -> list[ChainPoint]:
    return [ChainPoint(float(n), p_bar, str(tmp / f"rpm~{n}.nc"), **kw) for n in speeds]


class Recorder:
    """``solve_point`` that records the start it was given; raises KeyboardInterrupt (as a kill
    would end the process: not an Exception the point recorder catches) on call ``kill_at``."""

    def __init__(self, kill_at: int | None = None) -> None:
        self.starts: list[StartState | None] = []
        self.kill_at = kill_at

    def __call__(self, *args, **kw):
        if self.kill_at is not None and len(self.starts) + 1 == self.kill_at:
            raise KeyboardInterrupt
        self.starts.append(kw.get("start"))
        return solve_point(*args, **kw)


def test_chain_points_equal_points_solved_from_scratch(tmp_path):
    """ETHD at 20 bar, 9000 → 6000 rpm: each chain point started from its neighbour's temperatures
    equals the point solved from scratch to twice the loop's criterion."""
    inputs = PointInputs(PAPER, physics="ethd", modes_per_pad=1, mesh=MESH)
    rec = Recorder()
    speeds = [9000, 7500, 6000]
    out = solve_chain(inputs, _chain(tmp_path, speeds, 20.0), load_n=LOAD, solver=rec)
    assert all(o.converged and not o.reused for o in out)
    assert rec.starts[0] is None and all(s is not None and s.thermal["T"] is not None for s in rec.starts[1:])
    cb_um = float(read(tmp_path / "rpm~9000.nc").attrs["assembled_clearance_m"]) * 1e6
    for n in speeds:
        chained = read(tmp_path / f"rpm~{n}.nc")
        alone = solve_point_dataset(PAPER, speed_rpm=n, p_inj_bar=20.0, load_n=LOAD, physics="ethd",
                                    modes_per_pad=1, mesh=MESH)
        assert int(alone["converged"]) == 1
        for name in ("T_max", "T_mean"):
            assert abs(float(chained[name]) - float(alone[name])) <= 2 * TOL_TEMPERATURE_K, (n, name)
        dh = abs(float(chained["h_min"]) - float(alone["h_min"])) * 1e6
        assert dh <= 2 * TOL_POSITION * cb_um, n


def _predicted(speeds: list[float], states: list, at: float, p_inj_bar: float) -> np.ndarray:
    """Continuation's prediction at ``at`` rpm from converged ``states`` at ``speeds`` (oldest first;
    the predictor itself is tested in tests/bearing/test_continuation*.py): what the chain must
    start a point from after two or more converged neighbours."""
    from tpjb.bearing.continuation import Point, _predict

    history = [(float(i), st, Point(float(n), LOAD, 270.0, p_inj_bar))
               for i, (n, st) in enumerate(zip(speeds, states, strict=True))]
    return _predict(history, float(len(states)), target=Point(float(at), LOAD, 270.0, p_inj_bar)).X


def test_a_failed_point_does_not_stop_the_chain(tmp_path):
    """The failed point is written with converged = 0 and its reason; the next point starts from
    the extrapolation of the last converged states (the two points before the failure)."""
    inputs = PointInputs(PAPER, physics="isothermal", mesh=MESH)
    pts = _chain(tmp_path, [9000, 7500], 20.0) + [ChainPoint(6000.0, 20.0, str(tmp_path / "rpm~6000.nc"),
                                                               force_failure=True),
                                                    ChainPoint(4500.0, 20.0, str(tmp_path / "rpm~4500.nc"))]
    rec = Recorder()
    out = solve_chain(inputs, pts, load_n=LOAD, viscosity_pa_s=0.014, solver=rec)
    assert [o.converged for o in out] == [True, True, False, True]
    failed = read(tmp_path / "rpm~6000.nc")
    assert int(failed["converged"]) == 0 and "forced" in failed.attrs["error"]
    at_7500 = solve_point(inputs.load()[0], speed_rpm=7500.0, load_n=LOAD, p_inj_bar=20.0,
                          viscosity_pa_s=0.014, start=rec.starts[1])
    assert len(rec.starts) == 3                             # the forced failure is not solved
    expected = _predicted([9000.0, 7500.0], [rec.starts[1], at_7500.start_state], 4500.0, 20.0)
    np.testing.assert_allclose(rec.starts[2].X, expected, rtol=0, atol=1e-12)


def test_a_killed_chain_is_resumed_without_solving_its_finished_points(tmp_path):
    """Killed during its 4th solve, a chain of 6 has written 3 points and stored them; the rerun
    solves the other 3 only (counted), from the stored state, and writes the same files as an
    uninterrupted chain. A changed setting (the load) changes every fingerprint: all solved."""
    inputs = PointInputs(PAPER, physics="isothermal", mesh=MESH)
    speeds = [12000, 10500, 9000, 7500, 6000, 4500]
    store = PointStore(tmp_path / "store")
    settings = {"physics": "isothermal", "modes_per_pad": 1, "cavitation": "gumbel",
                "viscosity_pa_s": 0.014, "mesh": MESH}
    base = chain_base(bearing_file=PAPER, settings=settings, load_n=LOAD, load_angle_deg=270.0)
    run = tmp_path / "run"
    run.mkdir()
    kw = {"load_n": LOAD, "viscosity_pa_s": 0.014, "store": store, "base": base}
    with pytest.raises(KeyboardInterrupt):
        solve_chain(inputs, _chain(run, speeds, 0.0), solver=Recorder(kill_at=4), **kw)
    assert sorted(p.name for p in run.iterdir()) == sorted(f"rpm~{n}.nc" for n in speeds[:3])
    for f in run.iterdir():                 # Snakemake deletes a failed job's outputs
        f.unlink()
    rec = Recorder()
    out = solve_chain(inputs, _chain(run, speeds, 0.0), solver=rec, **kw)
    assert len(rec.starts) == 3 and [o.reused for o in out] == [True] * 3 + [False] * 3
    stored = [store.get(point_fingerprint(base, speed_rpm=float(n), p_inj_bar=0.0))[1] for n in speeds[:3]]
    np.testing.assert_allclose(rec.starts[0].X,             # from the stored neighbours
                               _predicted(speeds[:3], stored, 7500.0, 0.0), rtol=0, atol=1e-12)
    ref = tmp_path / "ref"
    ref.mkdir()
    solve_chain(inputs, _chain(ref, speeds, 0.0), load_n=LOAD, viscosity_pa_s=0.014)
    for n in speeds:
        a, b = read(run / f"rpm~{n}.nc"), read(ref / f"rpm~{n}.nc")
        xr.testing.assert_allclose(a.drop_vars("wall_time"), b.drop_vars("wall_time"), rtol=1e-9)
    heavier = chain_base(bearing_file=PAPER, settings=settings, load_n=1.1 * LOAD, load_angle_deg=270.0)
    rec = Recorder()
    solve_chain(inputs, _chain(run, speeds, 0.0), solver=rec, **{**kw, "base": heavier, "load_n": 1.1 * LOAD})
    assert len(rec.starts) == len(speeds)


def test_stop_after_raises_once_the_chain_has_solved_that_many(tmp_path):
    inputs = PointInputs(PAPER, physics="isothermal", mesh=MESH)
    with pytest.raises(ChainStopped, match="after 2 solved points"):
        solve_chain(inputs, _chain(tmp_path, [9000, 7500, 6000], 0.0), load_n=LOAD, viscosity_pa_s=0.014,
                    stop_after=2)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["rpm~7500.nc", "rpm~9000.nc"]


def test_store_keeps_a_thermal_state_and_ignores_a_damaged_entry(tmp_path):
    store = PointStore(tmp_path)
    T = np.arange(12.0).reshape(3, 4)
    state = StartState(X=np.array([1e-5, -2e-5, 3e-4]), thermal={"T": T, "T_mix": np.ones(3), "walls": None,
                                                                  "extra_thickness": 2 * T})
    ds = solve_point_dataset(PAPER, speed_rpm=9000.0, p_inj_bar=0.0, load_n=LOAD, physics="isothermal",
                             viscosity_pa_s=0.014, mesh=MESH)
    store.put("k", ds, state)
    got_ds, got = store.get("k")
    np.testing.assert_array_equal(got.X, state.X)
    np.testing.assert_array_equal(got.thermal["T"], T)
    np.testing.assert_array_equal(got.thermal["extra_thickness"], 2 * T)
    assert got.thermal["walls"] is None and got.K is None and got.dX is None
    xr.testing.assert_identical(got_ds.drop_vars("wall_time"), read(tmp_path / "k.nc").drop_vars("wall_time"))
    (tmp_path / "k.nc").write_bytes(b"truncated")
    assert store.get("k") is None and store.get("missing") is None
