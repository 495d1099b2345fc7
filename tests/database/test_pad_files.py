"""Pad files are refused when built for another bearing: the modal basis and the thermal influence
map carry a fingerprint of everything they depend on; reading one for a bearing it was not built
for is one line naming the file and the first input that differs. A basis handed to the solver
directly is checked against the bearing's pad geometry and material."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import pytest
import xarray as xr

from tpjb import database
from tpjb.bearing.flexible import pad_basis_for, pad_modes_from_basis
from tpjb.config import load_bearing
from tpjb.config.errors import ConfigError

PAPER = Path(__file__).parents[2] / "config" / "bearings" / "cerda-varela-santos-2012.yaml"
COARSE = {"circumferential": 8, "axial": 3, "radial": 1}


@pytest.fixture(scope="module")
def basis_file(tmp_path_factory) -> tuple[Path, object]:
    bearing = load_bearing(PAPER, mesh=COARSE)
    path = tmp_path_factory.mktemp("pad") / "modal.nc"
    database.write(database.modal_dataset(bearing, 2), path)
    return path, bearing


def test_the_basis_file_is_read_for_its_own_bearing(basis_file):
    path, bearing = basis_file
    assert database.read(path).attrs["kind"] == "pad_basis"
    basis = database.pad_basis(path, bearing, 2)
    assert basis.equals(pad_basis_for(bearing, 2))


def test_another_clearance_is_refused_naming_file_and_input(basis_file):
    path, bearing = basis_file
    other = replace(bearing, assembled_clearance=bearing.assembled_clearance * 1.1)
    with pytest.raises(database.PadFileError) as err:
        database.pad_basis(path, other, 2)
    msg = str(err.value)
    assert str(path) in msg and "assembled_clearance" in msg and "\n" not in msg


def test_another_material_or_mode_count_is_refused(basis_file):
    path, bearing = basis_file
    soft = replace(bearing, pad_material=replace(bearing.pad_material,
                                                 youngs_modulus=bearing.pad_material.youngs_modulus / 2))
    with pytest.raises(database.PadFileError, match="pad_material.youngs_modulus"):
        database.pad_basis(path, soft, 2)
    with pytest.raises(database.PadFileError, match="n_modes"):
        database.pad_basis(path, bearing, 3)


def test_the_solver_refuses_a_basis_of_another_pad(basis_file):
    path, bearing = basis_file
    basis = database.pad_basis(path)                         # read unchecked (e.g. tpjb solve --basis)
    other = replace(bearing, pads=replace(bearing.pads, thickness=bearing.pads.thickness * 1.2))
    with pytest.raises(ConfigError, match="thickness"):
        pad_modes_from_basis(other, basis, 2)


def test_thermal_influence_inputs_name_what_differs():
    bearing = load_bearing(PAPER, mesh=COARSE)
    ds = xr.Dataset()
    kind, inputs = database.THERMAL_INFLUENCE_KIND, database.thermal_influence_inputs(bearing)
    database.stamp_inputs(ds, kind, inputs)
    database.check_inputs(ds, "t.nc", kind, inputs)                   # its own bearing: accepted
    other = replace(bearing, rotation="cw" if bearing.rotation == "ccw" else "ccw")
    with pytest.raises(database.PadFileError, match=r"t\.nc: thermal_influence .*rotation"):
        database.check_inputs(ds, "t.nc", database.THERMAL_INFLUENCE_KIND,
                              database.thermal_influence_inputs(other))


def test_the_mesh_stage_file_is_the_basis_mesh(tmp_path):
    bearing = load_bearing(PAPER, mesh=COARSE)
    path = tmp_path / "mesh.nc"
    database.write(database.film_mesh_dataset(bearing), path)
    database.check_film_mesh(path, bearing)                             # the solver's own mesh
    finer = load_bearing(PAPER, mesh={**COARSE, "circumferential": 10})
    with pytest.raises(database.PadFileError, match=r"mesh\.nc: film mesh of \d+ nodes"):
        database.modal_dataset(finer, 2, mesh_file=path)
