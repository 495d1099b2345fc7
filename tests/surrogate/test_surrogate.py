"""Gaussian-process surrogate (tpjb.surrogate): accuracy on an analytic function, exact storage."""

from __future__ import annotations

import numpy as np
import xarray as xr

from tpjb import database as db
from tpjb import surrogate as sg


def analytic(speed_rpm: np.ndarray, p_inj_bar: np.ndarray) -> dict[str, np.ndarray]:
    """Smooth stand-ins for bearing outputs: a positive one (log-fitted) and a signed one."""
    w = speed_rpm / 9000.0
    p = p_inj_bar / 40.0
    return {"kxx": 2e8 * w**0.8 * (1 - 0.2 * p), "kxy": 1e7 * np.sin(2 * w) * (p - 0.3),
            "h_min": 3e-5 * w**0.5}


def analytic_dataset(speed_rpm: np.ndarray, p_inj_bar: np.ndarray) -> xr.Dataset:
    f = analytic(speed_rpm, p_inj_bar)
    n = speed_rpm.size
    K = np.zeros((n, 2, 2))
    K[:, 0, 0], K[:, 0, 1], K[:, 1, 0], K[:, 1, 1] = f["kxx"], f["kxy"], -f["kxy"], 1.5 * f["kxx"]
    return xr.Dataset(
        {"K_reduced": (("point", "row", "col"), K, {"units": "N m-1", "long_name": "stiffness"}),
         "h_min": (("point",), f["h_min"], {"units": "m", "long_name": "minimum film thickness"}),
         "converged": (("point",), np.ones(n, dtype=np.int8))},
        coords={"speed_rpm": ("point", speed_rpm), "p_inj_bar": ("point", p_inj_bar), "row": ["x", "y"],
                "col": ["x", "y"]})


def training_design(n: int = 30, seed: int = 3) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    s = np.concatenate([np.repeat(np.linspace(3000, 12000, 6), 3), rng.uniform(3000, 12000, n - 18)])
    p = np.concatenate([np.tile([0.0, 20.0, 40.0], 6), rng.uniform(0, 40, n - 18)])
    return s, p


def test_recovers_analytic_function_within_uncertainty():
    s, p = training_design()
    sur = sg.fit(analytic_dataset(s, p))
    rng = np.random.default_rng(11)
    st, pt = rng.uniform(3500, 11500, 40), rng.uniform(2, 38, 40)
    pred = sur.predict(speed_rpm=st, p_inj_bar=pt)
    true = analytic(st, pt)
    kxx = pred["K_reduced"].sel(row="x", col="x").values
    kxx_sd = pred["K_reduced_std"].sel(row="x", col="x").values
    kxy = pred["K_reduced"].sel(row="x", col="y").values
    kxy_sd = pred["K_reduced_std"].sel(row="x", col="y").values
    assert np.max(np.abs(kxx / true["kxx"] - 1)) < 1e-2
    assert np.max(np.abs(kxy - true["kxy"])) < 2e-2 * np.ptp(true["kxy"])
    # within the predicted uncertainty: nearly every point inside 3 standard deviations
    assert np.mean(np.abs(kxx - true["kxx"]) <= 3 * kxx_sd) >= 0.9
    assert np.mean(np.abs(kxy - true["kxy"]) <= 3 * kxy_sd) >= 0.9
    assert sur.transforms[sur.outputs.index("K_reduced[x,x]")] == "log"
    assert sur.transforms[sur.outputs.index("K_reduced[x,y]")] == "identity"
    rows = sg.validate(sur, analytic_dataset(st, pt))
    by = {r["output"]: r for r in rows}
    assert by["h_min"]["nrmse"] < 1e-2
    assert "coverage_2sigma" in sg.rows_to_csv(rows).splitlines()[0]


def test_predict_shapes_and_names():
    s, p = training_design(20)
    sur = sg.fit(analytic_dataset(s, p), n_restarts=0)
    one = sur.predict(speed_rpm=9000.0, p_inj_bar=20.0)
    assert one["K_reduced"].dims == ("row", "col") and "K_reduced_std" in one
    assert list(one["K_reduced"].coords["row"].values) == ["x", "y"]
    vec = sur.predict(speed_rpm=np.array([4000.0, 8000.0, 11000.0]), p_inj_bar=10.0)
    assert vec["K_reduced"].dims == ("point", "row", "col") and vec.sizes["point"] == 3
    grid = sur.predict(speed_rpm=[4000, 9000], p_inj_bar=[0, 20, 40], grid=True)
    assert grid["h_min"].dims == ("speed_rpm", "p_inj_bar")
    assert grid["K_reduced"].attrs["units"] == "N m-1"


def test_save_load_predict_is_exact(tmp_path):
    s, p = training_design(24)
    ds = analytic_dataset(s, p)
    ds["converged"][5] = 0  # a masked training point
    sur = sg.fit(ds)
    sur.save(tmp_path / "sur.nc")
    back = sg.load(tmp_path / "sur.nc")
    st = np.linspace(3000, 12000, 17)
    pt = np.linspace(0, 40, 17)
    xr.testing.assert_identical(sur.predict(speed_rpm=st, p_inj_bar=pt),
                                back.predict(speed_rpm=st, p_inj_bar=pt))
    np.testing.assert_array_equal(sur.thetas, back.thetas)


def test_fits_a_database_grid():
    try:
        from test_database import synthetic_result
    except ImportError:  # tests/ as a package
        from tests.database.test_database import synthetic_result

    attrs = db.global_attrs(bearing_file="b.yaml", load_n=1918.0)
    pts = [db.point_dataset(synthetic_result(r, p), speed_rpm=r, p_inj_bar=p, attrs=attrs)
           for r in (3000, 6000, 9000, 12000) for p in (0, 20, 40)]
    grid = db.to_grid(db.combine_points(pts))
    sur = sg.fit(grid, n_restarts=0)
    pred = sur.predict(speed_rpm=9000, p_inj_bar=20)
    np.testing.assert_allclose(pred["K_reduced"].values, grid["K_reduced"].sel(speed_rpm=9000, p_inj_bar=20),
                               rtol=1e-3)
    assert {"pad_tilt", "T_max", "flow_injected"} <= set(pred.data_vars)


# ----------------------------------------------------------------------------------------------
# file checks, extrapolation, reproduction of a training point


def _saved(tmp_path):
    s, p = training_design(20)
    sur = sg.fit(analytic_dataset(s, p), n_restarts=0)
    path = tmp_path / "sur.nc"
    sur.save(path)
    return sur, path


def _one_line_error(path):
    import pytest

    with pytest.raises(sg.SurrogateFileError) as info:
        sg.load(path)
    msg = str(info.value)
    assert "\n" not in msg and str(path) in msg
    from tpjb.config.errors import ConfigError

    assert isinstance(info.value, ConfigError)
    return msg


def test_load_refuses_bad_files_with_one_line(tmp_path):
    sur, good = _saved(tmp_path)
    assert not list(tmp_path.glob(".sur.nc.*"))                 # atomic write left no temporary
    data = good.read_bytes()
    (tmp_path / "trunc.nc").write_bytes(data[: len(data) // 2])
    assert "not a readable NetCDF" in _one_line_error(tmp_path / "trunc.nc")
    (tmp_path / "empty.nc").write_bytes(b"")
    assert "empty" in _one_line_error(tmp_path / "empty.nc")
    (tmp_path / "text.nc").write_text("speed,K\n1,2\n")
    assert "not a readable NetCDF" in _one_line_error(tmp_path / "text.nc")
    assert "no such file" in _one_line_error(tmp_path / "absent.nc")
    ds = sur.to_dataset()
    variants = {
        "foreign": (xr.Dataset({"a": ("x", [1.0])}), "missing"),
        "no_theta": (ds.drop_vars("theta"), "missing theta"),
        "nan_theta": (ds.assign(theta=ds["theta"].where(ds["output"] != ds["output"][0])), "theta holds NaN"),
        "transform": (ds.assign(transform=ds["transform"].copy(data=np.where(
            np.arange(ds.sizes["output"]) == 1, "sqrt", ds["transform"].values))),
            "unknown transform 'sqrt'"),
        "kind": (ds.assign_attrs(kind="database"), "kind is 'database'"),
    }
    for name, (bad, expect) in variants.items():
        bad.to_netcdf(tmp_path / f"{name}.nc", engine="netcdf4")
        assert expect in _one_line_error(tmp_path / f"{name}.nc"), name


def test_predict_outside_the_training_box_warns_or_raises():
    import warnings

    import pytest

    s, p = training_design(20)
    sur = sg.fit(analytic_dataset(s, p), n_restarts=0)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        sur.predict(speed_rpm=[3000.0, 12000.0], p_inj_bar=[0.0, 40.0])      # the box's corners: silent
    for speed, pressure in ((-5000.0, 20.0), (9000.0, 400.0)):
        with pytest.warns(sg.SurrogateExtrapolationWarning, match="outside the training range"):
            sur.predict(speed_rpm=speed, p_inj_bar=pressure)
        with pytest.raises(ValueError, match="extrapolation refused"):
            sur.predict(speed_rpm=speed, p_inj_bar=pressure, extrapolate=False)
    with pytest.raises(ValueError, match="finite"):
        sur.predict(speed_rpm=float("nan"), p_inj_bar=10.0)


def test_training_point_reproduced_from_the_file_attributes_alone(tmp_path):
    """Solve a small flexible-pad database (coarse isothermal bearing), fit and save a surrogate;
    then solve one training point again from nothing but the file's attributes and compare with
    the stored training value. The pads' bending coordinate matters (rigid pads differ by more
    than the tolerance), so ``modes_per_pad`` must come from the file."""
    import json
    from pathlib import Path

    import pytest

    pytest.importorskip("tpjb.bearing.solve")
    from tpjb.bearing.solve import solve_point
    from tpjb.config import load_bearing

    root = Path(__file__).resolve().parents[2]
    settings = dict(bearing_file=str(root / "config/bearings/cerda-varela-santos-2012.yaml"), load_n=1918.0,
                    physics="isothermal", modes_per_pad=2, viscosity_pa_s=0.014,
                    mesh={"circumferential": 16, "axial": 4, "radial": 1})
    pts = [db.solve_point_dataset(speed_rpm=s, p_inj_bar=p, **settings)
           for s, p in ((4500, 0.0), (4500, 20.0), (9000, 0.0), (9000, 20.0), (6500, 10.0))]
    assert all(int(pt["converged"]) for pt in pts)
    for i, pt in enumerate(pts):            # through NetCDF, as in the pipeline (numpy attributes)
        db.write(pt, tmp_path / f"p{i}.nc")
    pts = [db.read(tmp_path / f"p{i}.nc") for i in range(len(pts))]
    attrs = {k: v for k, v in pts[0].attrs.items() if k not in ("converged", "error", "command")}
    sur = sg.fit(db.combine_points(pts, attrs=attrs), ["K_reduced", "C_reduced"], n_restarts=0)
    sur.save(tmp_path / "sur.nc")

    back = sg.load(tmp_path / "sur.nc")
    a = back.attrs
    assert a["modes_per_pad"] == 2
    assert set(db.REPRO_ATTRS) <= set(a)
    with xr.open_dataset(tmp_path / "sur.nc") as raw:
        assert raw.attrs["kind"] == "surrogate"
    j = 4
    speed, pressure = back.x_train[j]
    mesh = json.loads(a["mesh"])
    visc = json.loads(a["viscosity_pa_s"]) if a["physics"] == "isothermal" else None
    bearing = load_bearing(a["bearing_file"], mesh=mesh)

    def solve(modes):
        res = solve_point(bearing, speed_rpm=float(speed), load_n=float(a["load_n"]),
                          load_angle_deg=float(a["load_angle_deg"]), p_inj_bar=float(pressure),
                          physics=a["physics"], viscosity_pa_s=visc, modes_per_pad=modes,
                          cavitation=a["cavitation"])
        assert res.converged
        return res.to_json_dict()

    again = solve(int(a["modes_per_pad"]))
    for name, key in (("K_reduced", "K_reduced_n_m"), ("C_reduced", "C_reduced_n_s_m")):
        stored = np.array([back.y_train[back.outputs.index(f"{name}[{r},{c}]"), j]
                           for r in "xy" for c in "xy"])
        scale = np.max(np.abs(stored))
        dev = np.max(np.abs(np.ravel(again[key]) - stored)) / scale
        print(f"{name}: reproduced from the attributes to {dev:.1e} of its largest element")
        assert dev < 1e-6, name
    rigid = solve(1)
    stored = np.array([back.y_train[back.outputs.index(f"K_reduced[{r},{c}]"), j]
                       for r in "xy" for c in "xy"])
    assert np.max(np.abs(np.ravel(rigid["K_reduced_n_m"]) - stored)) > 1e-3 * np.max(np.abs(stored))
