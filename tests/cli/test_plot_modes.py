"""``tpjb rotor modes --plot-modes``: the mode shapes at the critical speeds, written atomically;
an unwritable path is refused before anything is computed (exit 2, one line)."""

from __future__ import annotations

from pathlib import Path

import yaml

from tpjb.cli import main

ROOT = Path(__file__).resolve().parents[2]


def _coefficient_rotor(tmp: Path) -> Path:
    """The rotor template with its solved bearing replaced by constant coefficients (no solve)."""
    data = yaml.safe_load((ROOT / "docs/examples/rotor_template.yaml").read_text())
    data["bearings"][0] = {"node": 2, "name": "drive_end", "kxx": 3e7, "kxy": 0, "kyx": 0, "kyy": 5e7,
                           "cxx": 5e4, "cxy": 0, "cyx": 0, "cyy": 8e4}
    path = tmp / "rotor.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def test_mode_shapes_figure_is_written(tmp_path):
    rotor = _coefficient_rotor(tmp_path)
    out = tmp_path / "shapes.png"
    assert main(["-q", "rotor", "modes", str(rotor), "--speeds-rpm", "500:9000:500", "--n-modes", "4",
                 "--out", str(tmp_path / "m.json"), "--plot-modes", str(out)]) == 0
    assert out.stat().st_size > 0


def test_an_unwritable_mode_shapes_path_is_one_line(tmp_path, capsys):
    rotor = _coefficient_rotor(tmp_path)
    assert main(["rotor", "modes", str(rotor), "--speeds-rpm", "1000", "--plot-modes", str(tmp_path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--plot-modes" in err[0]
