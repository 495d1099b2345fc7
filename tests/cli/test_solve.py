"""``tpjb solve``: the JSON contract of docs/contracts.md and one-line errors with exit status 2."""

import json
import subprocess
import sys

PAPER = "config/bearings/cerda-varela-santos-2012.yaml"
KEYS = ["converged", "iterations", "journal_position_m", "eccentricity_ratio", "attitude_angle_deg",
        "h_min_m", "p_max_pa", "T_max_c", "T_mean_c", "power_loss_w", "flow_side_m3_s",
        "flow_injected_m3_s", "pad_tilt_rad", "K_reduced_n_m", "C_reduced_n_s_m", "dofs", "K_full",
        "C_full", "M_full", "wall_time_s"]


def _run(*args):
    return subprocess.run([sys.executable, "-m", "tpjb.cli", *args], capture_output=True, text=True)


def test_solve_writes_the_contract(tmp_path):
    out = tmp_path / "r.json"
    p = _run("solve", PAPER, "--speed-rpm", "9000", "--load-n", "1918", "--physics", "isothermal",
             "--viscosity-pa-s", "0.014", "--mesh-circumferential", "20", "--mesh-axial", "6",
             "--out", str(out))
    assert p.returncode == 0, p.stderr
    d = json.loads(out.read_text())
    for k in KEYS:
        assert k in d
    assert d["converged"] is True
    assert d["dofs"] == ["x", "y"] + [f"pad{k}_tilt" for k in range(1, 6)]
    assert len(d["K_full"]) == 7 and len(d["M_full"][6]) == 7
    assert len(d["pad_tilt_rad"]) == 5
    assert d["attitude_angle_deg"] is not None and 0 < d["eccentricity_ratio"] < 1


def test_bad_input_is_one_line_and_exit_2(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text(open(PAPER).read().replace("assembled_clearance_um: 102", "assembled_clearance_um: -5"))
    p = _run("solve", str(bad), "--speed-rpm", "9000", "--load-n", "1918")
    assert p.returncode == 2
    assert "assembled_clearance_um" in p.stderr and "Traceback" not in p.stderr
    assert len(p.stderr.strip().splitlines()) == 1
    p = _run("solve", str(tmp_path / "missing.yaml"), "--speed-rpm", "9000", "--load-n", "1918")
    assert p.returncode == 2 and "not found" in p.stderr


def test_solve_reads_the_pipeline_files_for_ethd(tmp_path):
    """``--basis`` and ``--thermal-influence`` (the pipeline's modal and thermal files) give the same
    ETHD point as building both in the process (loop tolerances: 1e-4 C_b, 0.05 K)."""
    from tpjb import database
    from tpjb.config import load_bearing

    mesh = {"circumferential": 20, "axial": 6, "radial": 2}
    bearing = load_bearing(PAPER, mesh=mesh)
    database.write(database.modal_dataset(bearing, 2), tmp_path / "modal.nc")
    database.write(database.thermal_influence_dataset(bearing), tmp_path / "thermal.nc")
    common = ["solve", PAPER, "--speed-rpm", "9000", "--load-n", "1918", "--p-inj-bar", "20",
              "--physics", "ethd", "--mesh-circumferential", "20", "--mesh-axial", "6",
              "--mesh-radial", "2"]
    a = _run(*common, "--out", str(tmp_path / "a.json"))
    b = _run(*common, "--basis", str(tmp_path / "modal.nc"), "--thermal-influence",
             str(tmp_path / "thermal.nc"), "--out", str(tmp_path / "b.json"))
    assert a.returncode == 0 and b.returncode == 0, (a.stderr, b.stderr)
    da, db = (json.loads((tmp_path / f).read_text()) for f in ("a.json", "b.json"))
    assert abs(da["h_min_m"] - db["h_min_m"]) < 1e-4 * bearing.assembled_clearance
    assert abs(da["T_mean_c"] - db["T_mean_c"]) < 0.05


def test_missing_or_misused_pipeline_files_are_one_line_errors(tmp_path):
    base = ["solve", PAPER, "--speed-rpm", "9000", "--load-n", "1918"]
    p = _run(*base, "--physics", "ethd", "--thermal-influence", str(tmp_path / "none.nc"))
    assert p.returncode == 2 and "--thermal-influence" in p.stderr and "Traceback" not in p.stderr
    f = tmp_path / "t.nc"
    f.write_text("not used")
    p = _run(*base, "--thermal-influence", str(f))
    assert p.returncode == 2 and "only used with --physics ethd" in p.stderr


def test_argument_errors_are_one_line_in_a_real_process(tmp_path):
    """As a user's shell sees it: argparse's errors and an unusable ``--out`` are one line with
    exit status 2, before anything is solved."""
    base = ["solve", PAPER, "--speed-rpm", "9000", "--load-n", "1918"]
    for extra, word in ((["--p-inj-bar", "1e6"], "--p-inj-bar"), (["--physics", "magic"], "--physics"),
                        (["--out", str(tmp_path)], "--out")):
        p = _run(*base, *extra)
        assert p.returncode == 2 and word in p.stderr and "Traceback" not in p.stderr, p.stderr
        assert len(p.stderr.strip().splitlines()) == 1, p.stderr


def test_summary_has_the_temperatures_and_warnings_rows(tmp_path):
    out = tmp_path / "r.json"
    p = _run("solve", PAPER, "--speed-rpm", "9000", "--load-n", "1918", "--physics", "isothermal",
             "--viscosity-pa-s", "0.014", "--mesh-circumferential", "20", "--mesh-axial", "6",
             "--out", str(out), "--summary", "-v")
    assert p.returncode == 0, p.stderr
    d = json.loads(out.read_text())
    rows = {line.split("  ")[0]: line for line in p.stderr.splitlines() if "  " in line}
    assert {"T_max / T_mean", "T_pad_max", "warnings", "eccentricity"} <= set(rows)
    assert f"{d['eccentricity_ratio']:.4f}" in rows["eccentricity"]
    assert "n/a" in rows["T_pad_max"]                        # isothermal: no pad temperature


def test_a_pad_basis_of_another_bearing_is_refused_in_one_line(tmp_path):
    """``--basis`` built for another assembled clearance: the file's recorded inputs differ from the
    bearing's, so the command stops with one line naming the argument (exit 2), before any solve."""
    from pathlib import Path

    from tpjb import database
    from tpjb.config import load_bearing

    text = Path(PAPER).read_text().replace("assembled_clearance_um: 102", "assembled_clearance_um: 110")
    other = tmp_path / "other.yaml"
    other.write_text(text)
    mesh = {"circumferential": 12, "axial": 4, "radial": 2}
    database.write(database.modal_dataset(load_bearing(other, mesh=mesh), 2), tmp_path / "modal.nc")
    p = _run("solve", PAPER, "--speed-rpm", "9000", "--load-n", "1918", "--modes-per-pad", "2",
             "--mesh-circumferential", "12", "--mesh-axial", "4", "--mesh-radial", "2",
             "--basis", str(tmp_path / "modal.nc"))
    assert p.returncode == 2, p.stderr
    assert "--basis" in p.stderr and "Traceback" not in p.stderr
    assert len(p.stderr.strip().splitlines()) == 1
