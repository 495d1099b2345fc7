"""Export (tpjb.export): CSV coefficient table, rotor bearing models, ROSS bearing element."""

from __future__ import annotations

import numpy as np
import pytest

from tpjb import database as db
from tpjb import export

try:
    from test_database import synthetic_result
except ImportError:  # tests/ as a package
    from tests.test_database import synthetic_result


@pytest.fixture
def grid():
    attrs = db.global_attrs(bearing_file="b.yaml", load_n=1918.0)
    pts = [db.point_dataset(synthetic_result(r, p, converged=(r, p) != (6000, 40)), speed_rpm=r,
                            p_inj_bar=p, attrs=attrs) for r in (3000, 6000, 9000) for p in (0, 40)]
    return db.to_grid(db.combine_points(pts))


def test_coefficient_table(grid):
    lines = export.coefficient_table(grid).splitlines()
    assert lines[0].startswith("speed_rpm,p_inj_bar,converged,kxx,kxy,kyx,kyy,cxx")
    assert len(lines) == 1 + 6
    row = dict(zip(lines[0].split(","), lines[1].split(","), strict=True))
    assert float(row["kxx"]) == pytest.approx(float(grid["K_reduced"].sel(speed_rpm=3000, p_inj_bar=0,
                                                                           row="x", col="x")))
    failed = next(line for line in lines if line.startswith("6000,40,"))
    assert failed.split(",")[2] == "0" and failed.split(",")[3] == ""


def test_rotor_bearing_models(grid):
    full = export.rotor_bearing_model(grid, 0.0)
    c = full.coefficients(6000.0, 1918.0, 0.0)
    assert c.dofs[:2] == ("x", "y") and c.K.shape == (7, 7)
    np.testing.assert_allclose(c.K, grid["K_full"].sel(speed_rpm=6000, p_inj_bar=0).values)
    red = export.rotor_bearing_model(grid, 40.0, reduced=True)   # 6000 rpm at 40 bar masked
    assert list(red.speeds_rpm) == [3000.0, 9000.0]
    with pytest.raises(ValueError, match="not in the database"):
        export.rotor_bearing_model(grid, 20.0)


def test_to_ross_bearing(grid):
    pytest.importorskip("ross")
    brg = export.to_ross_bearing(grid, node=3, p_inj_bar=0.0)
    assert brg.n == 3
    speeds = grid["speed_rpm"].values
    np.testing.assert_allclose(np.asarray(brg.frequency, float), speeds * 2 * np.pi / 60)
    np.testing.assert_allclose(np.asarray(brg.kxx, float),
                               grid["K_reduced"].sel(p_inj_bar=0, row="x", col="x").values)
