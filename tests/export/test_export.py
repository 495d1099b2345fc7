"""Export (tpjb.export): CSV coefficient table, rotor bearing models, ROSS bearing element."""

from __future__ import annotations

import numpy as np
import pytest

from tpjb import database as db
from tpjb import export

try:
    from test_database import synthetic_result
except ImportError:  # tests/ as a package
    from tests.database.test_database import synthetic_result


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


def test_ross_tags_unique_per_node_and_pressure(grid):
    tags = {export.ross_tag(grid, n, p) for n in (0, 10) for p in (0.0, 40.0)}
    assert len(tags) == 4 and all("b.yaml" in t for t in tags)


def test_ross_rotor_with_two_bearings_from_one_database(grid):
    """Two bearings exported from one database build a ROSS rotor with their default tags, and its
    Campbell at a stored speed has the rotor's first two modes where a one-mass model puts them:
    the shaft's centre stiffness 48EI/L³ (pinned ends) in series with the two bearings in parallel
    (kxx, then kyy of the database at 6000 rpm), carrying the disk and half the shaft (Rayleigh
    0.49 of its mass); 5 % for the one-mass model and the bearings' damping."""
    rs = pytest.importorskip("ross")
    steel = rs.Material(name="steel_tpjb_test", rho=7850.0, E=2.1e11, G_s=8.1e10)
    shaft = [rs.ShaftElement(L=0.1, idl=0.0, odl=0.1, material=steel, n=i) for i in range(10)]
    disk = rs.DiskElement(n=5, m=100.0, Id=0.5, Ip=1.0)
    brgs = [export.to_ross_bearing(grid, node=n, p_inj_bar=0.0) for n in (0, 10)]
    assert brgs[0].tag != brgs[1].tag
    rotor = rs.Rotor(shaft, [disk], brgs)
    camp = rotor.run_campbell(np.array([6000.0]) * 2 * np.pi / 60, frequencies=4)
    wd_hz = np.sort(np.asarray(camp.wd)[0]) / (2 * np.pi)
    E, d, L = 2.1e11, 0.1, 1.0
    k_beam = 48 * E * (np.pi * d**4 / 64) / L**3
    m_eff = 100.0 + 0.49 * 7850.0 * np.pi * d**2 / 4 * L
    K = grid["K_reduced"].sel(speed_rpm=6000, p_inj_bar=0)
    k_brg = np.sort([float(K.sel(row="x", col="x")), float(K.sel(row="y", col="y"))])
    f_est = np.sqrt(1 / (1 / k_beam + 1 / (2 * k_brg)) / m_eff) / (2 * np.pi)
    np.testing.assert_allclose(wd_hz[:2], f_est, rtol=0.05)
