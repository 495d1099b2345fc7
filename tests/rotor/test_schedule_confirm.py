"""The schedule's direct check reuses the pipeline's own point file where the optimum lies on a grid
point (tpjb.stages.active.confirm_schedule) and solves every other speed; the values it reports are
the file's, not the surrogate's."""

from types import SimpleNamespace

import numpy as np
import xarray as xr

import tpjb.database as database
import tpjb.rotor.studies as studies
from tpjb.stages import active


def _point(h_min: float) -> xr.Dataset:
    eye = np.eye(2)
    return xr.Dataset({"K_reduced": (("row", "col"), 1e8 * eye), "C_reduced": (("row", "col"), 1e5 * eye),
                       "h_min": ((), h_min)}, attrs={"converged": 1})


def test_grid_point_file_matches_exactly(tmp_path):
    f = tmp_path / "p.nc"
    _point(3e-5).to_netcdf(f)
    grid = {"4500/4000": str(f), "9000/4000": str(tmp_path / "missing.nc")}
    assert active._grid_point_file(grid, 4500.0, 40.0) == str(f)
    assert active._grid_point_file(grid, 4500.0, 39.99) is None          # off the grid's pressure
    assert active._grid_point_file(grid, 4500.4, 40.0) is None           # off its speed
    assert active._grid_point_file(grid, 9000.0, 40.0) is None           # not written
    assert active._grid_point_file(None, 4500.0, 40.0) is None


def test_confirm_reads_grid_points_and_solves_the_rest(tmp_path, monkeypatch):
    f = tmp_path / "p.nc"
    _point(3e-5).to_netcdf(f)
    solved = []

    def solve(bearing_file, *, speed_rpm, p_inj_bar, **kw):
        solved.append((speed_rpm, p_inj_bar))
        return _point(2e-5)

    monkeypatch.setattr(database, "solve_point_dataset", solve)
    monkeypatch.setattr(studies, "amplitude_with_coefficients",
                        lambda system, nodes, K, C, *a: K[0, 0] * 1e-7)
    speeds = np.array([3000.0, 6000.0, 12000.0])
    sch = SimpleNamespace(p_inj_opt_bar=np.array([40.0, 40.0, 12.5]))
    predict = lambda N, p: {studies.AMPLITUDE: (1.0, 0.1), "h_min": (2.5e-5, 1e-6)}  # noqa: E731
    out = active.confirm_schedule(sch, speeds, predict, None, None,
                                  schedule={"confirm_speeds_rpm": [4500, 12000]}, bearing_file="b.yaml",
                                  load={"load_n": 1918.0, "load_angle_deg": 270.0}, settings={},
                                  bearing_nodes={"b": [8]}, probe_node=28, modal=None, influence=None,
                                  grid_points={"4500/4000": str(f)})
    assert solved == [(12000.0, 12.5)]                  # 4500 rpm lies on the grid point at 40 bar
    assert out["from_grid_point"] == [1, 0]
    assert out["h_min_direct_m"] == [3e-5, 2e-5]       # the file's h_min, then the solve's
    np.testing.assert_allclose(out["amplitude_direct_um"], [10.0, 10.0])
