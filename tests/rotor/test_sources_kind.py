"""The rotor's coefficient sources are told apart by the file's ``kind`` attribute: a database, a
surrogate, one solved point (its coefficient set at every speed); a file without ``kind`` (written
before it existed) by its layout; any other kind is refused with a message naming it."""

from __future__ import annotations

import numpy as np
import pytest
import xarray as xr

from tpjb.io.netcdf import write_netcdf
from tpjb.rotor.sources import file_kind, model_from_file

DOFS = ["x", "y", "pad1_tilt"]


def _point(converged: int = 1) -> xr.Dataset:
    K = np.array([[2e8, 1e7, 3e5], [-1e7, 3e8, 2e5], [1e4, 2e4, 5e3]])
    full = {f"{k}_full": (("dof_row", "dof_col"), K * s) for k, s in (("K", 1.0), ("C", 1e-3), ("M", 1e-8))}
    return xr.Dataset({**full, "converged": ((), np.int8(converged))},
                      coords={"dof_row": DOFS, "dof_col": DOFS, "speed_rpm": 6000.0, "p_inj_bar": 0.0})


def test_a_solved_point_gives_its_set_at_every_speed(tmp_path):
    path = tmp_path / "point.nc"
    write_netcdf(_point(), path, kind="solved")
    model = model_from_file(path)
    for speed in (3000.0, 6000.0, 12000.0):
        c = model.coefficients(speed, 1000.0, 0.0)
        assert c.dofs == tuple(DOFS)
        np.testing.assert_array_equal(c.K, _point()["K_full"].values)
        np.testing.assert_array_equal(c.C, _point()["C_full"].values)


def test_a_solved_point_serves_the_rotor_studies_like_a_database(tmp_path):
    """``load_sources`` and the rotor's bearing models take a solved point file too (kind
    ``solved``): the stored set at every speed, whatever the pressure column asked for."""
    from tpjb.rotor.sources import load_sources, rotor_bearing_model

    path = tmp_path / "point.nc"
    write_netcdf(_point(), path, kind="solved")
    src = load_sources({"b1": str(path)})["b1"]
    for p_inj in (0.0, 20.0):
        c = rotor_bearing_model(src, p_inj).coefficients(9000.0, 1000.0, 0.0)
        np.testing.assert_array_equal(c.K, _point()["K_full"].values)


def test_a_failed_point_and_a_foreign_kind_are_refused(tmp_path):
    write_netcdf(_point(converged=0), tmp_path / "bad.nc", kind="solved")
    with pytest.raises(ValueError, match="did not converge"):
        model_from_file(tmp_path / "bad.nc")
    write_netcdf(_point(), tmp_path / "mesh.nc", kind="film_mesh")
    with pytest.raises(ValueError, match="kind 'film_mesh'"):
        model_from_file(tmp_path / "mesh.nc")


def test_older_files_by_their_layout():
    grid = xr.Dataset({"converged": (("speed_rpm", "p_inj_bar"), np.ones((2, 1), np.int8))},
                      coords={"speed_rpm": [1.0, 2.0], "p_inj_bar": [0.0]})
    assert file_kind(grid) == "database"
    sur = xr.Dataset({"x_train": (("train", "input"), np.zeros((2, 2))), "theta": (("output",), [0.0])})
    assert file_kind(sur) == "surrogate"
    assert file_kind(xr.Dataset()) == "unknown"
    assert file_kind(grid.assign_attrs(kind="points")) == "points"
