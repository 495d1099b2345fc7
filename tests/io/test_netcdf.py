"""The one NetCDF writer and reader (tpjb.io.netcdf): kind required and recorded, CF attributes,
NaN as the fill value, object strings, atomic replacement, and the one-line unreadable reason."""

from __future__ import annotations

import netCDF4
import numpy as np
import pytest
import xarray as xr

from tpjb.io.netcdf import CONVENTIONS, read_netcdf, unreadable_reason, write_netcdf


def _ds() -> xr.Dataset:
    return xr.Dataset({"a": ("x", np.array([1.0, np.nan, 3.0]), {"units": "m", "long_name": "a"}),
                       "label": ("x", np.array(["p", "qq", ""], dtype=object))},
                      coords={"x": [0, 1, 2]}, attrs={"title": "t"})


def test_round_trip_with_kind_and_cf_attributes(tmp_path):
    path = tmp_path / "sub" / "f.nc"
    write_netcdf(_ds(), path, kind="database")
    back = read_netcdf(path)
    assert back.attrs["kind"] == "database" and back.attrs["Conventions"] == CONVENTIONS
    assert "history" in back.attrs and "tpjb_version" in back.attrs and back.attrs["title"] == "t"
    np.testing.assert_array_equal(back["a"].values, [1.0, np.nan, 3.0])
    assert list(back["label"].values) == ["p", "qq", ""]
    with netCDF4.Dataset(path) as nc:          # NaN is the declared fill value of float variables
        assert np.isnan(nc["a"].getncattr("_FillValue"))


def test_a_file_without_kind_is_refused(tmp_path):
    with pytest.raises(ValueError, match="no kind"):
        write_netcdf(_ds(), tmp_path / "f.nc")
    assert not (tmp_path / "f.nc").exists()
    ds = _ds().assign_attrs(kind="surrogate")           # the dataset's own kind is used
    write_netcdf(ds, tmp_path / "f.nc")
    assert read_netcdf(tmp_path / "f.nc").attrs["kind"] == "surrogate"


def test_a_failed_write_leaves_the_previous_file(tmp_path):
    path = tmp_path / "f.nc"
    write_netcdf(_ds(), path, kind="database")
    bad = _ds().assign(obj=("x", np.array([object(), object(), object()], dtype=object)))
    bad["obj"] = bad["obj"].astype(object)
    bad = bad.assign_attrs(nested={"not": "netcdf"})          # an attribute NetCDF cannot hold
    with pytest.raises((TypeError, ValueError)):
        write_netcdf(bad, path, kind="database")
    assert read_netcdf(path).attrs["kind"] == "database"
    assert [p.name for p in tmp_path.iterdir()] == ["f.nc"]    # no temporary file left behind


def test_unreadable_reason(tmp_path):
    path = tmp_path / "f.nc"
    write_netcdf(_ds(), path, kind="database")
    assert unreadable_reason(path, ["a"]) is None
    assert unreadable_reason(path, ["b"]) == "no b"
    trunc = tmp_path / "t.nc"
    trunc.write_bytes(path.read_bytes()[:100])
    why = unreadable_reason(trunc)
    assert why.startswith("unreadable") and "\n" not in why
