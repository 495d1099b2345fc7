"""Fixtures shared across the test directories."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
import pytest
import yaml

ROTOR = Path(__file__).resolve().parents[1] / "config" / "rotors" / "compressor-391kg.yaml"


@pytest.fixture
def closed_loop_against_open(tmp_path):
    """``check(source_args)``: ``tpjb rotor modes`` of the compressor at 9000 rpm with the bearings
    from ``source_args`` (``["--database", DB]`` or ``["--surrogate", SUR]``) and a PD controller —
    with zero gains it must be the open loop at the bias pressure (20 bar), and with a derivative gain
    its log decrements must move."""
    from tpjb.cli import rotor as cli_rotor

    def cli(argv):
        parser = argparse.ArgumentParser()
        cli_rotor.add_parser(parser.add_subparsers(dest="command"))
        args = parser.parse_args(argv)
        return args.func(args)

    def check(source_args):
        common = ["rotor", "modes", str(ROTOR), "--speeds-rpm", "9000", "--n-modes", "4", *source_args]
        out = {}
        for name, kd in (("zero", 0.0), ("pd", 5.0e4)):
            (tmp_path / f"{name}.yaml").write_text(yaml.safe_dump(
                {"name": name, "bias_pressure_bar": 20, "valve": {"bandwidth_hz": 150, "p_max_bar": 40},
                 "law": {"type": "pd", "kp_n_m": 0.0, "kd_n_s_m": kd}}))
            assert cli([*common, "--controller", str(tmp_path / f"{name}.yaml"),
                        "--out", str(tmp_path / f"{name}.json")]) == 0
            out[name] = json.loads((tmp_path / f"{name}.json").read_text())
        assert cli([*common, "--p-inj-bar", "20", "--out", str(tmp_path / "open.json")]) == 0
        op = json.loads((tmp_path / "open.json").read_text())
        assert np.allclose(out["zero"]["frequencies_hz"], op["frequencies_hz"], rtol=1e-8)
        assert np.allclose(out["zero"]["log_decrements"], op["log_decrements"], rtol=1e-6)
        assert not np.allclose(out["pd"]["log_decrements"], op["log_decrements"], rtol=1e-3)

    return check
