"""``tpjb sweep``: the grid by continuation against separate single solves, resumption, failed
points kept, ``--jobs 2``, a load ramp, and one-line errors for bad input.

Coarse mesh (20 × 6), isothermal 0.014 Pa s, the paper's bearing. The reference is
:func:`tpjb.bearing.solve.solve_point` from scratch at each point (what separate ``tpjb solve``
calls give). Where the bearing has a unique equilibrium (20 and 40 bar: every pad loaded) the
continued state must be that solution: Newton stops at a scaled residual of 1e-9, which leaves
the state within about 1e-9 of its scale (measured: positions 4e-15 m, tilts 2e-12 rad against
C_b/R = 2e-3 rad), so positions and tilts are compared to 1e-8 of C_b and C_b/R, h_min to 1e-9
relative (measured 1.4e-11). The coefficients are compared to 1e-9 of the direct terms (the
issue's bound): the equilibrium solver polishes its converged state with one more Newton step, so
the continued point and the point from scratch end on the same state to round-off (measured
~1e-13), although Gumbel's clipping makes the coefficients a non-smooth function of the state.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from tpjb.bearing.solve import solve_point
from tpjb.cli import main
from tpjb.config import load_bearing

ROOT = Path(__file__).resolve().parents[2]
BEARING = ROOT / "config/bearings/cerda-varela-santos-2012.yaml"
MESH = {"circumferential": 20, "axial": 6}
COMMON = ["--viscosity-pa-s", "0.014", "--mesh-circumferential", "20", "--mesh-axial", "6"]
C_B = 102e-6          # the paper bearing's assembled clearance [m]


def sweep(tmp: Path, *extra: str, speeds: str = "4000:7000:1500", p: str = "20,40", load: str = "1918",
          out: str = "db.nc") -> int:
    return main(["sweep", str(BEARING), "--speeds-rpm", speeds, "--p-inj-bar", p, "--load-n", load,
                 *COMMON, "--out", str(tmp / out), "--csv", str(tmp / "table.csv"), *extra])


@pytest.fixture(scope="module")
def grid(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("sweep")
    assert sweep(tmp) == 0
    return tmp


#: The issue's bound on the coefficients: 1e-9 of the direct terms (continuation and a from-scratch
#: solve end on the same state to round-off: the equilibrium solver's final Newton polish).
COEF_TOL = 1e-9


def test_the_grid_is_the_single_solves(grid):
    db = xr.load_dataset(grid / "db.nc")
    assert db.attrs["kind"] == "database" and db["K_reduced"].dims == ("speed_rpm", "p_inj_bar", "row", "col")
    assert list(db["speed_rpm"].values) == [4000, 5500, 7000] and list(db["p_inj_bar"].values) == [20, 40]
    bearing = load_bearing(BEARING, mesh=MESH)
    tilt_scale = C_B / bearing.journal_radius
    for n in db["speed_rpm"].values:
        for p in db["p_inj_bar"].values:
            ref = solve_point(bearing, speed_rpm=float(n), load_n=1918, p_inj_bar=float(p),
                              viscosity_pa_s=0.014)
            assert ref.converged and not ref.unloaded_pads
            pt = db.sel(speed_rpm=n, p_inj_bar=p)
            assert int(pt["converged"]) == 1
            np.testing.assert_allclose(pt["journal_position"].values, ref.journal_position, atol=1e-8 * C_B)
            np.testing.assert_allclose(pt["pad_tilt"].values, ref.pad_tilts, atol=1e-8 * tilt_scale)
            np.testing.assert_allclose(float(pt["h_min"]), ref.h_min, rtol=1e-9)
            K, C = ref.reduced()
            for name, M in (("K_reduced", K), ("C_reduced", C)):
                scale = np.abs(np.diag(M)).max()
                np.testing.assert_allclose(pt[name].values, M, atol=COEF_TOL * scale,
                                           err_msg=f"{n} {p} {name}")


def test_point_files_and_csv(grid):
    files = sorted((grid / "db.points").glob("*.json"))
    assert len(files) == 6
    data = json.loads(files[0].read_text())
    for key in ("converged", "K_reduced_n_m", "C_reduced_n_s_m", "h_min_m", "warnings", "start_state_x",
                "sweep_settings", "speed_rpm", "p_inj_bar", "load_n"):
        assert key in data
    rows = (grid / "table.csv").read_text().splitlines()
    assert rows[0].startswith("speed_rpm,p_inj_bar,converged,kxx") and len(rows) == 7
    db = xr.load_dataset(grid / "db.nc")
    first = rows[1].split(",")
    assert float(first[0]) == 4000 and float(first[1]) == 20
    assert float(first[6]) == pytest.approx(float(db["K_reduced"].sel(speed_rpm=4000, p_inj_bar=20,
                                                                     row="y", col="y")), rel=1e-7)


def test_interrupted_and_rerun_solves_only_what_is_missing(grid, tmp_path, monkeypatch):
    """A run stopped after its first chain keeps that chain's points; the rerun solves the other
    chain only, and a deleted point is solved again from its neighbour, leaving the rest untouched."""
    import tpjb.bearing.continuation as cont
    import tpjb.cli.sweep as sw

    real_run, real_cont = sw.solve_run, cont.continuation
    calls = {"runs": 0}

    def stop_after_one(job, run):
        if calls["runs"] == 1:
            raise KeyboardInterrupt
        calls["runs"] += 1
        return real_run(job, run)

    monkeypatch.setattr(sw, "solve_run", stop_after_one)
    with pytest.raises(KeyboardInterrupt):
        sweep(tmp_path)
    assert len(list((tmp_path / "db.points").glob("*.json"))) == 3 and not (tmp_path / "db.nc").exists()
    monkeypatch.setattr(sw, "solve_run", real_run)

    solved: list[list[float]] = []

    def counting(bearing, points, **kw):
        solved.append([(pt.speed_rpm, pt.p_inj_bar) for pt in points])
        return real_cont(bearing, points, **kw)

    monkeypatch.setattr(cont, "continuation", counting)
    assert sweep(tmp_path) == 0
    assert len(solved) == 1 and len(solved[0]) == 3          # the other chain, and only it
    stamps = {f.name: f.stat().st_mtime_ns for f in (tmp_path / "db.points").glob("*.json")}
    middle = tmp_path / "db.points" / "rpm~5500_pinj~40_load~1918.json"
    middle.unlink()
    solved.clear()
    assert sweep(tmp_path) == 0
    assert solved == [[(5500.0, 40.0)]]
    for f in (tmp_path / "db.points").glob("*.json"):
        assert f.name == middle.name or f.stat().st_mtime_ns == stamps[f.name]
    a, b = xr.load_dataset(grid / "db.nc"), xr.load_dataset(tmp_path / "db.nc")
    scale = float(np.abs(a["K_reduced"]).max())
    np.testing.assert_allclose(b["K_reduced"].values, a["K_reduced"].values, atol=1e-6 * scale)
    solved.clear()
    assert sweep(tmp_path, "--viscosity-pa-s", "0.02") == 0      # other settings: nothing reused
    assert sum(len(s) for s in solved) == 6


def test_jobs_two_gives_the_same_database(grid, tmp_path):
    assert sweep(tmp_path, "--jobs", "2") == 0
    a, b = xr.load_dataset(grid / "db.nc"), xr.load_dataset(tmp_path / "db.nc")
    for name in ("K_reduced", "C_reduced", "h_min", "journal_position"):
        np.testing.assert_array_equal(a[name].values, b[name].values)


def test_load_ramp_keeps_the_point_beyond_capacity(tmp_path, capsys):
    """A ramp to a load no film carries: exit 1, the point kept with converged = 0, its message."""
    rc = sweep(tmp_path, "--summary", speeds="6000", p="0", load="1918,3e6")
    err = capsys.readouterr().err
    assert rc == 1
    assert "1 of 2 points did not converge" in err and "6000 rpm / 0 bar / 3e+06 N" in err
    table = [line.split() for line in err.splitlines() if line.startswith("6000")]
    assert [row[:4] for row in table] == [["6000", "0", "1918", "yes"], ["6000", "0", "3e+06", "NO"]]
    assert "capacity" in " ".join(table[1])
    db = xr.load_dataset(tmp_path / "db.nc")
    assert db.attrs["kind"] == "load_ramp" and list(db["load_n"].values) == [1918, 3e6]
    assert list(db["converged"].values) == [1, 0] and np.isnan(float(db["h_min"][1]))
    assert "capacity" in str(db["error"].values[1])
    rows = (tmp_path / "table.csv").read_text().splitlines()
    assert rows[0].startswith("speed_rpm,p_inj_bar,load_n,converged")
    assert rows[2].split(",")[2:5] == ["3000000", "0", ""]
    data = json.loads((tmp_path / "db.points" / "rpm~6000_pinj~0_load~3000000.json").read_text())
    assert data["converged"] is False and "capacity" in data["message"]


@pytest.mark.parametrize(("args", "needle"), [
    (["--speeds-rpm", "0,1000"], "--speeds-rpm"),
    (["--speeds-rpm", "fast"], "--speeds-rpm"),
    (["--speeds-rpm", "1000:0:10"], "stop ≥ start"),
    (["--p-inj-bar", "-5"], "--p-inj-bar"),
    (["--load-n", "100,200"], "load ramp"),
    (["--jobs", "0"], "--jobs"),
    (["--physics", "thd", "--modes-per-pad", "2"], "--modes-per-pad"),
    (["--thermal-influence", "x.nc"], "--thermal-influence"),
])
def test_bad_input_is_one_line_and_exit_2(tmp_path, capsys, args, needle):
    base = {"--speeds-rpm": "1000,2000", "--p-inj-bar": "0", "--load-n": "1918"}
    argv = ["sweep", str(BEARING), "--out", str(tmp_path / "db.nc")]
    for k, v in base.items():
        if k not in args:
            argv += [k, v]
    assert main([*argv, *args]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and needle in err, err
    assert not (tmp_path / "db.nc").exists()


def test_bad_files_are_one_line_and_exit_2(tmp_path, capsys):
    argv = ["--speeds-rpm", "1000", "--load-n", "10"]
    assert main(["sweep", str(tmp_path / "none.yaml"), *argv, "--out", str(tmp_path / "a.nc")]) == 2
    assert main(["sweep", str(BEARING), *argv, "--out", str(tmp_path)]) == 2
    (tmp_path / "f").write_text("")
    assert main(["sweep", str(BEARING), *argv, "--out", str(tmp_path / "a.nc"),
                 "--points-dir", str(tmp_path / "f")]) == 2
    lines = capsys.readouterr().err.strip().splitlines()
    assert len(lines) == 3 and "none.yaml" in lines[0]
    assert "directory" in lines[1] and "--points-dir" in lines[2]
