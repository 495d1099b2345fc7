"""Workflow integration: the `.test` configuration end to end in a temporary directory.

Checks: the run completes (the grid as continuation chains, ``grid.jobs: chain``); database
variables carry ``units`` and ``long_name``; a second ``snakemake -n`` has nothing to do; a point
forced to fail (``debug.fail_points``) is recorded with ``converged = 0`` and its message, masked
in the database and listed in the report; removing one point file reruns its chain, which takes
its finished points from the store, and what depends on it, nothing else; a chain job stopped
after one solved point, rerun, solves only the others; the point jobs of ``grid.jobs: point`` give
the chains' database to the solver's tolerance; the surrogate's held-out error table is written.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
import yaml

REPO = Path(__file__).resolve().parents[2]
SNAKEMAKE = Path(sys.executable).with_name("snakemake")

pytest.importorskip("snakemake")
try:
    from tpjb.database import _solver

    _solver()
except ImportError:  # the solver has not landed
    pytest.skip("tpjb.bearing.solve_point not available", allow_module_level=True)


def run(workdir: Path, *args: str,
        configfile: Path = REPO / ".test" / "config.yaml") -> subprocess.CompletedProcess:
    exe = str(SNAKEMAKE) if SNAKEMAKE.exists() else shutil.which("snakemake")
    cmd = [exe, "--snakefile", str(REPO / "Snakefile"), "--configfile", str(configfile),
           "--directory", str(workdir), "--cores", "2", *args]
    env = {**os.environ, "PYTHONWARNINGS": "ignore"}
    return subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=600)


def job_counts(out: str) -> dict[str, int]:
    """{rule: jobs} of a ``--quiet rules`` dry run's table."""
    return {line.split()[0]: int(line.split()[-1]) for line in out.splitlines()
            if line.strip() and line.split()[-1].isdigit() and not line.startswith("total")}


def chain_log_lines(workdir: Path, chain: str) -> list[str]:
    """The per-point lines of a chain job's last run in its log (``[i/n] ... (solved | from the store
    | forced failure)``; a rerun appends to the log)."""
    text = (workdir / f"results/logs/chains/ethd/bearing2/{chain}.log").read_text()
    last = text.split("ethd_chain: chain at")[-1]
    return [line for line in last.splitlines() if "tpjb.database.chain: [" in line]


@pytest.fixture(scope="module")
def workdir(tmp_path_factory) -> Path:
    wd = tmp_path_factory.mktemp("pipeline")
    proc = run(wd)
    assert proc.returncode == 0, proc.stderr[-4000:]
    return wd


def test_outputs_exist(workdir):
    res = workdir / "results"
    for rel in ("database/bearing2.nc", "database/bearing2_points.nc", "database/bearing2_coefficients.csv",
                "surrogate/bearing2.nc", "surrogate/bearing2_validation.csv", "mesh/bearing2.nc",
                "modal/bearing2.nc", "validation/summary.md", "report.md"):
        assert (res / rel).is_file(), rel
    assert any((res / "figures").glob("fig08_*")), "no performance figure"


def test_database_units_and_reproduction_attrs(workdir):
    with xr.open_dataset(workdir / "results/database/bearing2.nc") as db:
        for name, da in db.data_vars.items():
            if name == "error":
                continue
            assert "units" in da.attrs and "long_name" in da.attrs, name
        assert db["K_reduced"].dims == ("speed_rpm", "p_inj_bar", "row", "col")
        for key in ("bearing_file", "load_n", "load_angle_deg", "physics", "modes_per_pad", "cavitation",
                    "mesh", "Conventions", "config_hash", "tpjb_version", "history"):
            assert key in db.attrs, key
        assert db.sizes["speed_rpm"] >= 2 and db.sizes["p_inj_bar"] >= 2
        point = xr.open_dataset(workdir / "results/ethd/bearing2/rpm~4500/pinj~0.nc")
        with point:
            xr.testing.assert_allclose(db["K_reduced"].sel(speed_rpm=4500, p_inj_bar=0).drop_vars(
                ["speed_rpm", "p_inj_bar"]), point["K_reduced"].drop_vars(["speed_rpm", "p_inj_bar"]))


def test_forced_failure_is_recorded_and_masked(workdir):
    with xr.open_dataset(workdir / "results/ethd/bearing2/rpm~9000/pinj~4000.nc") as p:
        assert int(p["converged"]) == 0
        assert "forced" in p.attrs["error"]
    with xr.open_dataset(workdir / "results/database/bearing2.nc") as db:
        assert int(db["converged"].sel(speed_rpm=9000, p_inj_bar=40)) == 0
        assert np.isnan(db["K_reduced"].sel(speed_rpm=9000, p_inj_bar=40)).all()
        assert int(db["converged"].sum()) >= 1
    report = (workdir / "results/report.md").read_text()
    assert "failed" in report and "| 9000 | 40 |" in report


def test_surrogate_held_out_table(workdir):
    lines = (workdir / "results/surrogate/bearing2_validation.csv").read_text().splitlines()
    assert lines[0].startswith("output,units")
    assert any(line.startswith('"K_reduced[x,x]"') or line.startswith("K_reduced[x,x]") for line in lines[1:])


def test_passive_baseline_onset_map_schedule_and_closed_loop(workdir):
    """The bearing without holes is stiffer than open holes at 0 bar (the film vents into them) and
    injects nothing; the onset speed never rises with cross-coupling; the schedule is never worse than
    the best fixed pressure and keeps h_min above its limit; the report answers the paper's claims."""
    res = workdir / "results"
    with xr.open_dataset(res / "database/bearing2_passive.nc") as pv, \
            xr.open_dataset(res / "database/bearing2.nc") as db:
        assert pv.attrs["bearing_case"] == "passive" and pv.sizes["p_inj_bar"] == 1
        assert float(pv["flow_injected"].sel(speed_rpm=4500).max()) == 0.0
        k_p = float(pv["K_reduced"].sel(speed_rpm=4500, row="x", col="x").squeeze())
        k_0 = float(db["K_reduced"].sel(speed_rpm=4500, p_inj_bar=0, row="x", col="x"))
        assert k_p > 1.3 * k_0
    for k in ("campbell", "stability", "unbalance"):
        with xr.open_dataset(res / f"rotor/{k}_passive.nc") as ds:
            assert ds.attrs["bearing_case"] == "passive"
    with xr.open_dataset(res / "rotor/onset_map.nc") as om:
        assert om["case"].values.tolist() == ["passive", "0 bar", "40 bar"]
        assert om["onset_speed_rpm"].dims == ("case", "cross_coupling_n_m")
        assert om["monotone"].values.tolist() == [1, 1, 1]
    with xr.open_dataset(res / "rotor/modes_compared.nc") as mc:
        assert np.allclose(mc["mac"].sel(case="passive").values, 1.0)
    with xr.open_dataset(res / "active/schedule.nc") as sch:
        for key in ("p_inj_opt_bar", "amplitude_opt_um", "amplitude_fixed_um", "h_min_opt_m"):
            assert key in sch, key
        best, opt = sch["amplitude_best_fixed_um"].values, sch["amplitude_opt_um"].values
        ok = np.isfinite(best)
        assert np.all(opt[ok] <= best[ok] * (1 + 1e-9))
        assert np.nanmin(sch["h_min_opt_m"].values) >= sch.attrs["h_min_limit_m"]
        assert sch.attrs["p_inj_max_bar"] == 40.0
    with xr.open_dataset(res / "active/closed_loop.nc") as cl:
        assert cl["loop"].values.tolist() == ["fixed 20 bar", "pd-example"]
    report = (res / "report.md").read_text()
    assert "The paper's claims, answered" in report and "Active lubrication" in report


def test_second_dry_run_has_nothing_to_do(workdir):
    proc = run(workdir, "-n")
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert "Nothing to be done" in proc.stdout + proc.stderr


def test_resume_recomputes_only_the_missing_point(workdir):
    # an interrupted run: one grid point and everything after the grid not yet written
    (workdir / "results/ethd/bearing2/rpm~4500/pinj~4000.nc").unlink()
    for rel in ("database/bearing2.nc", "database/bearing2_points.nc", "database/bearing2_coefficients.csv"):
        (workdir / "results" / rel).unlink()
    proc = run(workdir, "-n", "--quiet", "rules")
    out = proc.stdout + proc.stderr
    assert proc.returncode == 0, out[-2000:]
    counts = job_counts(out)
    assert counts.get("ethd_chain_pinj4000") == 1 and "ethd_chain_pinj0" not in counts, out
    assert "ethd_point" not in counts, out
    proc = run(workdir)
    assert proc.returncode == 0, proc.stderr[-4000:]
    lines = chain_log_lines(workdir, "pinj~4000")
    assert lines and all("(from the store)" in line or "(forced failure)" in line for line in lines), lines


def test_default_ethd_run_solves_the_cross_film_model_without_the_influence_map(tmp_path):
    """The default configuration (the paper's ETHD case, with the default film model resolved across
    the film): no ``thermal_influence`` job (it serves only the paper's adiabatic film); the grid as
    one chain job per bearing variant and pressure, or with ``grid.jobs: point`` every grid point an
    ``ethd_point`` job (dry runs); a bad ``grid.jobs`` is refused in one line."""
    default = REPO / "config" / "config.yaml"
    proc = run(tmp_path, "-n", "--quiet", "rules", configfile=default)
    out = proc.stdout + proc.stderr
    assert proc.returncode == 0, out[-2000:]
    counts = job_counts(out)
    assert counts.get("thermal_influence", 0) == 0, out
    chains = {r for r in counts if "_chain_" in r}
    assert chains == {f"{v}_chain_pinj{p}" for v in ("ethd", "compare") for p in (0, 2000, 4000)} | {
        "passive_chain_pinj0"}, out
    assert not {"ethd_point", "passive_point", "compare_point"} & set(counts), out
    proc = run(tmp_path, "-n", "--quiet", "rules", "--config", "grid={jobs: point}", configfile=default)
    out = proc.stdout + proc.stderr
    assert proc.returncode == 0, out[-2000:]
    counts = job_counts(out)
    assert counts.get("ethd_point", 0) > 30 and not [r for r in counts if "_chain_" in r], out
    proc = run(tmp_path, "-n", "--config", "grid={jobs: bogus}", configfile=default)
    err = [line for line in (proc.stdout + proc.stderr).splitlines() if line.startswith("tpjb config:")]
    assert proc.returncode != 0
    assert err == ["tpjb config: grid.jobs = 'bogus': must be one of ['chain', 'point']"]


def _k_reduced(workdir: Path) -> xr.DataArray:
    with xr.open_dataset(workdir / "results/database/bearing2.nc") as db:
        return db["K_reduced"].load()


def test_damaged_point_files_are_named_removed_and_recomputed(workdir):
    """A truncated point file and a NetCDF file that is not a point file: both named, removed and
    solved again in the same run; the database is rebuilt with the same values."""
    from tpjb import database

    before = _k_reduced(workdir)
    pts = workdir / "results/ethd/bearing2"
    truncated, foreign = pts / "rpm~9000/pinj~0.nc", pts / "rpm~4500/pinj~0.nc"
    data = truncated.read_bytes()
    truncated.write_bytes(data[: len(data) // 2])
    xr.Dataset({"something": ("x", [1.0, 2.0])}).to_netcdf(foreign, engine="netcdf4")
    proc = run(workdir)
    out = proc.stdout + proc.stderr
    assert proc.returncode == 0, out[-4000:]
    assert out.count("removed, it will be recomputed") == 2
    for f, why in ((truncated, "unreadable"), (foreign, "not a point file")):
        assert f"{f.parent.name}/{f.name}: {why}" in out, out[-3000:]
        assert database.unreadable_reason(f) is None
    xr.testing.assert_allclose(_k_reduced(workdir), before, rtol=1e-9)


def test_kill_mid_run_keeps_the_database_and_resumes(workdir):
    """SIGKILL the whole snakemake process group while points are being recomputed: the previous
    database, points file and CSV are still there; after ``--unlock`` the rerun completes, every
    point file is readable and the database has the same values."""
    import signal
    import time

    from tpjb import database

    before = _k_reduced(workdir)
    pts = workdir / "results/ethd/bearing2"
    damaged = [pts / "rpm~9000/pinj~0.nc", pts / "rpm~4500/pinj~4000.nc"]
    for f in damaged:
        f.write_bytes(b"")
    exe = str(SNAKEMAKE) if SNAKEMAKE.exists() else shutil.which("snakemake")
    cmd = [exe, "--snakefile", str(REPO / "Snakefile"), "--configfile", str(REPO / ".test" / "config.yaml"),
           "--directory", str(workdir), "--cores", "1"]
    env = {**os.environ, "PYTHONWARNINGS": "ignore"}
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env,
                            start_new_session=True)
    t0 = time.monotonic()
    def recomputed():
        return [f for f in damaged if f.exists() and database.unreadable_reason(f) is None]

    while not recomputed() and time.monotonic() - t0 < 300 and proc.poll() is None:
        time.sleep(0.1)
    killed = proc.poll() is None
    if killed:
        os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    assert killed, "the run ended before it could be killed"
    assert len(recomputed()) == 1                          # killed between the two points
    for rel in ("bearing2.nc", "bearing2_points.nc", "bearing2_coefficients.csv"):
        assert (workdir / "results/database" / rel).is_file(), rel
    xr.testing.assert_allclose(_k_reduced(workdir), before, rtol=0)
    assert subprocess.run([*cmd, "--unlock"], capture_output=True, env=env, timeout=300).returncode == 0
    done = run(workdir, "--rerun-incomplete")      # as the profile does: a killed job's output is redone
    assert done.returncode == 0, done.stderr[-4000:]
    assert all(database.unreadable_reason(f) is None for f in pts.glob("rpm~*/pinj~*.nc"))
    xr.testing.assert_allclose(_k_reduced(workdir), before, rtol=1e-9)


def test_point_mode_gives_the_chains_database(workdir, tmp_path):
    """``grid.jobs: point`` (one job per point, each from its isothermal start state) gives the
    database of the chains to the isothermal Newton tolerance (equilibrium residual 1e-9 of the load,
    tpjb.bearing.equilibrium: the coefficients agree to far better than 1e-6)."""
    proc = run(tmp_path, "--config", "grid={jobs: point}", "--", "results/database/bearing2.nc")
    assert proc.returncode == 0, proc.stderr[-4000:]
    assert not (tmp_path / "results/store").exists()
    assert (tmp_path / "results/logs/ethd/bearing2/rpm~4500/pinj~0.log").is_file()
    with xr.open_dataset(tmp_path / "results/database/bearing2.nc") as pt, \
            xr.open_dataset(workdir / "results/database/bearing2.nc") as ch:
        np.testing.assert_array_equal(pt["converged"].values, ch["converged"].values)
        for name in ("K_reduced", "C_reduced", "h_min", "eccentricity_ratio"):
            xr.testing.assert_allclose(pt[name], ch[name], rtol=1e-6)


def test_a_stopped_chain_job_resumes_from_the_store(tmp_path):
    """A single point file as the target runs its chain; stopped with an error after one solved point
    (``debug.stop_chains_after``), the job fails and Snakemake deletes its outputs; the rerun takes
    that point from the store and solves the others only."""
    target = "results/ethd/bearing2/rpm~9000/pinj~0.nc"
    cfg = yaml.safe_load((REPO / ".test" / "config.yaml").read_text())
    cfg["debug"]["stop_chains_after"] = 1          # (--config would pass the number as a string)
    stopping = tmp_path / "stopping.yaml"
    stopping.write_text(yaml.safe_dump(cfg, sort_keys=False))   # (the same params as .test: no rerun)
    proc = run(tmp_path, target, configfile=stopping)
    assert proc.returncode != 0 and not (tmp_path / target).exists()
    assert "stopped after 1 solved points" in proc.stdout + proc.stderr
    proc = run(tmp_path, target)
    assert proc.returncode == 0, proc.stderr[-4000:]
    lines = chain_log_lines(tmp_path, "pinj~0")
    assert len(lines) >= 3 and "(from the store)" in lines[0], lines
    assert all("(solved)" in line for line in lines[1:]), lines
    with xr.open_dataset(tmp_path / target) as p:
        assert int(p["converged"]) == 1
