"""Coefficient database (tpjb.database): point files, masking of failed points, NetCDF round trip."""

from __future__ import annotations

import numpy as np
import pytest
import xarray as xr

from tpjb import database as db


def synthetic_result(speed_rpm: float, p_inj_bar: float, *, converged: bool = True, npad: int = 5) -> dict:
    """A solver JSON dict (docs/contracts.md keys) with smooth, made-up values."""
    w, p = speed_rpm / 9000.0, p_inj_bar / 40.0
    dofs = ["x", "y"] + [f"pad{k}_tilt" for k in range(1, npad + 1)]
    n = len(dofs)
    K = np.arange(n * n, dtype=float).reshape(n, n) * 1e7 * w
    return {"converged": converged, "iterations": 9, "journal_position_m": [2e-6 * w, -40e-6 / w],
            "eccentricity_ratio": 0.4 / w, "attitude_angle_deg": 5.0 * p, "h_min_m": 30e-6 * np.sqrt(w),
            "p_max_pa": 2e6 * (1 + p), "T_max_c": 60 + 20 * w + 3 * p, "T_mean_c": 55 + 10 * w - 3 * p,
            "power_loss_w": 1000 * w**2, "flow_side_m3_s": 1e-4 * w, "flow_injected_m3_s": 1e-5 * p,
            "pad_tilt_rad": list(1e-4 * np.arange(1, npad + 1) * (1 + p)),
            "K_reduced_n_m": [[2e8 * w, 1e6], [-1e6, 3e8 * w]],
            "C_reduced_n_s_m": [[2e5, 1e3 * p], [1e3 * p, 3e5 / w]],
            "dofs": dofs, "K_full": K.tolist(), "C_full": (K / 1e3).tolist(), "M_full": np.eye(n).tolist(),
            "wall_time_s": 0.5}


@pytest.fixture
def attrs() -> dict:
    return db.global_attrs(bearing_file="config/bearings/x.yaml", load_n=1918.0, physics="thd",
                           mesh={"circumferential": 20, "axial": 6})


def test_point_carries_units_and_reproduction_attrs(attrs):
    ds = db.point_dataset(synthetic_result(9000, 20), speed_rpm=9000, p_inj_bar=20, attrs=attrs)
    for name in ("K_reduced", "C_reduced", "h_min", "T_max", "pad_tilt", "K_full", "converged"):
        assert "units" in ds[name].attrs and "long_name" in ds[name].attrs, name
    assert ds["K_reduced"].dims == ("row", "col")
    assert list(ds["K_reduced"].row.values) == ["x", "y"]
    assert float(ds["K_reduced"].sel(row="x", col="y")) == 1e6
    for key in db.REPRO_ATTRS:
        assert key in ds.attrs
    assert ds.attrs["converged"] == 1


def test_failed_points_are_masked_and_listed(attrs, tmp_path):
    points = [db.point_dataset(synthetic_result(r, p), speed_rpm=r, p_inj_bar=p, attrs=attrs)
              for r in (3000, 6000) for p in (0, 40)]
    points[1] = db.point_dataset(synthetic_result(3000, 40, converged=False), speed_rpm=3000, p_inj_bar=40,
                                 attrs=attrs)
    points[2] = db.point_dataset(None, speed_rpm=6000, p_inj_bar=0, attrs=attrs, error="ValueError: boom")
    for i, p in enumerate(points):
        db.write(p, tmp_path / f"p{i}.nc")
    grid = db.build(sorted(tmp_path.glob("p*.nc")))
    assert grid["K_reduced"].dims == ("speed_rpm", "p_inj_bar", "row", "col")
    assert grid["converged"].sel(speed_rpm=3000, p_inj_bar=40) == 0
    assert np.isnan(grid["h_min"].sel(speed_rpm=3000, p_inj_bar=40))
    assert np.isnan(grid["K_full"].sel(speed_rpm=6000, p_inj_bar=0)).all()
    assert np.isfinite(grid["K_full"].sel(speed_rpm=6000, p_inj_bar=40)).all()
    failed = db.failed_points(grid)
    assert {(f["speed_rpm"], f["p_inj_bar"]) for f in failed} == {(3000.0, 40.0), (6000.0, 0.0)}
    assert any("boom" in f["error"] for f in failed)
    assert grid.attrs["n_failed"] == 2


def test_write_read_round_trip(attrs, tmp_path):
    points = [db.point_dataset(synthetic_result(r, p), speed_rpm=r, p_inj_bar=p, attrs=attrs)
              for r in (3000, 6000, 9000) for p in (0, 20, 40)]
    grid = db.to_grid(db.combine_points(points))
    db.write(grid, tmp_path / "db.nc")
    back = db.read(tmp_path / "db.nc")
    xr.testing.assert_allclose(grid, back)
    assert back.attrs == grid.attrs
    for name, da in grid.data_vars.items():
        assert back[name].attrs.get("units") == da.attrs.get("units"), name



def test_failed_write_keeps_the_previous_file_and_point_checks(attrs, tmp_path):
    import pytest

    good = db.point_dataset(synthetic_result(3000, 0), speed_rpm=3000, p_inj_bar=0, attrs=attrs)
    path = tmp_path / "p.nc"
    db.write(good, path)
    before = path.read_bytes()
    bad = good.assign_attrs(unwritable={"a": 1})          # NetCDF attributes cannot be mappings
    with pytest.raises((TypeError, ValueError)):
        db.write(bad, path)
    assert path.read_bytes() == before and [f.name for f in tmp_path.iterdir()] == ["p.nc"]
    assert db.unreadable_reason(path) is None
    (tmp_path / "t.nc").write_bytes(before[: len(before) // 2])
    (tmp_path / "e.nc").write_bytes(b"")
    xr.Dataset({"a": ("x", [1.0])}).to_netcdf(tmp_path / "f.nc")
    for name, why in (("t.nc", "unreadable"), ("e.nc", "unreadable"), ("f.nc", "not a point file")):
        assert db.unreadable_reason(tmp_path / name).startswith(why), name
        with pytest.raises(db.PointFileError, match=name):
            db.read_point(tmp_path / name)

def test_solve_point_dataset_records_exceptions(attrs):
    def broken_solver(*args, **kwargs):
        raise RuntimeError("Newton diverged")

    ds = db.solve_point_dataset("nonexistent.yaml", speed_rpm=9000, p_inj_bar=0, load_n=1918,
                                solver=broken_solver)
    assert ds.attrs["converged"] == 0 and "error" in ds.attrs
    forced = db.solve_point_dataset("nonexistent.yaml", speed_rpm=9000, p_inj_bar=0, load_n=1918,
                                    force_failure=True)
    assert "forced" in forced.attrs["error"]


def test_solve_command_reproduces_point(attrs):
    cmd = db.solve_command(attrs, 4500, 20)
    assert cmd.startswith("tpjb solve config/bearings/x.yaml --speed-rpm 4500 --load-n 1918")
    assert "--physics thd" in cmd and "--p-inj-bar 20" in cmd


def test_from_tpjb_solve_json_files(tmp_path, attrs):
    import json

    for r in (3000, 9000):
        for p in (0, 40):
            d = synthetic_result(r, p) | {"speed_rpm": r, "p_inj_bar": p}
            (tmp_path / f"{r}_{p}.json").write_text(json.dumps(d))
    grid = db.from_json_files(sorted(tmp_path.glob("*.json")), attrs=attrs)
    assert grid["K_reduced"].dims == ("speed_rpm", "p_inj_bar", "row", "col")
    assert float(grid["h_min"].sel(speed_rpm=9000, p_inj_bar=40)) == synthetic_result(9000, 40)["h_min_m"]
