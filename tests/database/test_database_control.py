"""Control coefficients in the database: ``B_inj_full`` of an isothermal point against finite
differences of the equilibrium (a uniform pressure step moves the coordinates by K⁻¹ Σ_k B[:, k]),
stacked by the database with its DOF names; none for a bearing without holes."""

from pathlib import Path

import numpy as np

from tpjb import database

PAPER = Path(__file__).parents[2] / "config" / "bearings" / "cerda-varela-santos-2012.yaml"
KW = {"speed_rpm": 9000.0, "load_n": 1918.0, "physics": "isothermal", "viscosity_pa_s": 0.014,
      "mesh": {"circumferential": 20, "axial": 6, "radial": 2}}


def _coords(ds):
    return np.concatenate([ds["journal_position"].values, ds["pad_tilt"].values])


def test_b_inj_full_against_finite_differences_of_the_equilibrium(tmp_path):
    ds = database.solve_point_dataset(PAPER, p_inj_bar=20.0, **KW)
    h = 0.05                                                   # bar: central differences, O(h²)
    up = database.solve_point_dataset(PAPER, p_inj_bar=20.0 + h, **KW)
    dn = database.solve_point_dataset(PAPER, p_inj_bar=20.0 - h, **KW)
    fd = (_coords(up) - _coords(dn)) / (2 * h * 1e5)
    B = ds["B_inj_full"]
    assert B.dims == ("dof_row", "pad") and B.attrs["units"] == "N Pa-1"
    assert list(B["dof_row"].values) == list(ds["dof_row"].values)
    pred = np.linalg.solve(ds["K_full"].values, B.values.sum(axis=1))
    assert np.max(np.abs(pred - fd)) < 1e-4 * np.max(np.abs(fd))
    # the database stacks it like K_full (a failed point gets NaN)
    bad = database.solve_point_dataset(PAPER, p_inj_bar=20.0, force_failure=True, **KW)
    pts = database.combine_points([ds, bad])
    assert pts["B_inj_full"].dims == ("point", "dof_row", "pad")
    assert np.array_equal(pts["B_inj_full"].isel(point=0).values, B.values)
    assert np.isnan(pts["B_inj_full"].isel(point=1).values).all()


def test_no_control_coefficients_without_holes(tmp_path):
    from tpjb.baseline import write_passive_bearing

    write_passive_bearing(PAPER, tmp_path / "p.yaml")
    ds = database.solve_point_dataset(tmp_path / "p.yaml", p_inj_bar=0.0, **KW)
    assert int(ds.attrs["converged"]) == 1 and "B_inj_full" not in ds


def test_database_bearing_carries_the_control_coefficients_to_the_closed_loop(tmp_path,
                                                                           closed_loop_against_open):
    """Stored points give back their B and K exactly, midway in speed their mean (linear in speed);
    ``tpjb rotor modes --database DB --controller`` with zero gains is the open loop at the bias, and a
    PD loop changes the modes."""
    from tpjb.rotor.sources import database_bearing

    pts = [database.solve_point_dataset(PAPER, p_inj_bar=p, **{**KW, "speed_rpm": s})
           for s in (6000.0, 9000.0) for p in (10.0, 20.0)]
    grid = database.to_grid(database.combine_points(pts))
    db = tmp_path / "db.nc"
    database.write(grid, db)
    gb = database_bearing(database.read(db))
    cc = gb.control(9000.0, 1918.0, 20.0)
    assert np.array_equal(cc.B, pts[3]["B_inj_full"].values)
    assert np.array_equal(cc.K, pts[3]["K_full"].values)
    mid = gb.control(7500.0, 1918.0, 10.0)
    assert np.allclose(mid.B, 0.5 * (pts[0]["B_inj_full"].values + pts[2]["B_inj_full"].values), rtol=1e-12)

    closed_loop_against_open(["--database", str(db)])
