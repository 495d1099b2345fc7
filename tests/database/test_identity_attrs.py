"""What identifies a database's bearing beyond its path: the SHA-256 of the file's contents (the
same for a copy elsewhere, different after an edit) and the clearances C_b and C_p as the bearing
file states them; the ``kind`` of every file the database writes."""

from __future__ import annotations

import hashlib
from pathlib import Path

import numpy as np
import yaml

from tpjb import database

PAPER = Path(__file__).parents[2] / "config" / "bearings" / "cerda-varela-santos-2012.yaml"


def _forced(path: Path):
    return database.solve_point_dataset(path, speed_rpm=9000, p_inj_bar=0, load_n=1918, force_failure=True)


def test_contents_hash_follows_the_contents_not_the_path(tmp_path):
    a = _forced(PAPER).attrs
    assert a["bearing_sha256"] == hashlib.sha256(PAPER.read_bytes()).hexdigest()
    copy = tmp_path / "elsewhere.yaml"
    copy.write_bytes(PAPER.read_bytes())
    assert _forced(copy).attrs["bearing_sha256"] == a["bearing_sha256"]
    data = yaml.safe_load(PAPER.read_text())
    data["assembled_clearance_um"] = float(data["assembled_clearance_um"]) + 1.0
    edited = tmp_path / "edited.yaml"
    edited.write_text(yaml.safe_dump(data))
    b = _forced(edited).attrs
    assert b["bearing_sha256"] != a["bearing_sha256"]
    assert np.isclose(b["assembled_clearance_m"] - a["assembled_clearance_m"], 1e-6, rtol=1e-9)


def test_clearances_as_the_bearing_file_states_them():
    data = yaml.safe_load(PAPER.read_text())
    a = _forced(PAPER).attrs
    assert np.isclose(a["assembled_clearance_m"], float(data["assembled_clearance_um"]) * 1e-6, rtol=1e-12)
    # C_p = R_s - R: the pad's machined radius less the journal's
    cp = (float(data["pads"]["pad_radius_mm"]) - float(data["journal_radius_mm"])) * 1e-3
    assert np.isclose(a["pad_clearance_m"], cp, rtol=1e-9)


def test_every_file_says_what_it_is(tmp_path):
    pt = _forced(PAPER)
    assert pt.attrs["kind"] == "solved"
    pts = database.combine_points([pt, pt.assign_coords(p_inj_bar=40.0)])
    assert pts.attrs["kind"] == "points"
    assert database.to_grid(pts).attrs["kind"] == "database"
    database.write(pts, tmp_path / "p.nc")
    assert database.read(tmp_path / "p.nc").attrs["kind"] == "points"
