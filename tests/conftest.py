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


@pytest.fixture
def film_stiffness_fd():
    """``fd(model, bearing, result, p_inj_bar, viscosity_pa_s, speed_rpm)`` → (X, conditions, film
    state, K_fd): the film state of an isoviscous ``model`` at a solved ``result`` and the central
    finite differences of its forces in every coordinate (steps 1e-5 of the coordinates' scales),
    the independent reference for the perturbation stiffness."""
    from tpjb.bearing.equilibrium import FilmConditions, film_state
    from tpjb.film.reynolds import InjectionState

    def fd(m, b, r, p_inj_bar, mu, speed_rpm):
        inj = InjectionState(p_inj_bar * 1e5, float(b.oil.viscosity(50.0)), b.injection.length)
        cond = FilmConditions(speed_rpm * np.pi / 30 * b.journal_radius, mu, inj)
        X = np.concatenate([r.journal_position, r.pad_coordinates.ravel()])
        s = m.coordinate_scales()
        K_fd = np.zeros((m.n_coords, m.n_coords))
        for j in range(m.n_coords):
            d = np.zeros(m.n_coords)
            d[j] = 1e-5 * s[j]
            fp, fm = m.forces(film_state(m, X + d, cond)), m.forces(film_state(m, X - d, cond))
            K_fd[:, j] = -(fp - fm) / (2 * d[j])
        return X, cond, film_state(m, X, cond), K_fd

    return fd
