"""Rotor studies across cases: the passive bearing file, the onset map's dataset, the schedule's
surrogate cache and dataset, the closed-loop study and ``tpjb rotor … --controller``.

References: the rigid Jeffcott rotor with cross-coupling Q at the disk has an onset at Q = c√(k/m) at
every speed (so below it no onset in any range, above it onset at the range's first speed); a PD loop
through a fast valve adds k_p, k_d to each journal (error O(ωτ)); a loop with zero gains is the open
loop at its bias pressure.
"""

from __future__ import annotations

import argparse
import json
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
import yaml

ROOT = Path(__file__).parents[2]
PAPER = ROOT / "config" / "bearings" / "cerda-varela-santos-2012.yaml"
COMPRESSOR = ROOT / "config" / "rotors" / "compressor-391kg.yaml"


# ------------------------------------------------------------------ passive baseline


def test_passive_bearing_file_is_the_bearing_without_holes(tmp_path):
    from tpjb.baseline import case_label, write_passive_bearing
    from tpjb.config import load_bearing

    out = tmp_path / "passive.yaml"
    write_passive_bearing(PAPER, out)
    b, p = load_bearing(PAPER), load_bearing(out)
    assert b.injection is not None and p.injection is None
    assert p.name == b.name + "-passive"
    assert replace(p, name=b.name, source=b.source) == replace(b, injection=None)
    assert case_label(None) == "passive" and case_label(20.0) == "20 bar"


def test_film_walls_bearing_file_changes_only_the_wall_model(tmp_path):
    from tpjb.baseline import write_film_walls_bearing
    from tpjb.config import ConfigError, load_bearing

    out = tmp_path / "adiabatic.yaml"
    write_film_walls_bearing(PAPER, out, "adiabatic")
    b, a = load_bearing(PAPER), load_bearing(out)
    assert b.thermal.film_walls == "cross_film" and a.thermal.film_walls == "adiabatic"
    assert a.name == b.name + "-adiabatic"
    assert replace(a, name=b.name, source=b.source) == replace(b, thermal=replace(b.thermal,
                                                                                 film_walls="adiabatic"))
    with pytest.raises(ConfigError, match="film_walls"):
        write_film_walls_bearing(PAPER, tmp_path / "bad.yaml", "porous")


def test_passive_bearing_is_stiffer_than_open_holes_at_zero_gauge(tmp_path):
    """An open hole at 0 bar vents the film over its area: the bearing without holes carries the load
    at a smaller eccentricity, with more direct stiffness and damping, and injects nothing."""
    from tpjb.baseline import write_passive_bearing
    from tpjb.bearing import solve_point
    from tpjb.config import load_bearing

    write_passive_bearing(PAPER, tmp_path / "p.yaml")
    mesh = {"circumferential": 20, "axial": 6, "radial": 2}
    kw = {"speed_rpm": 4500.0, "load_n": 1918.0, "p_inj_bar": 0.0, "viscosity_pa_s": 0.014}
    holes = solve_point(load_bearing(PAPER, mesh=mesh), **kw)
    plain = solve_point(load_bearing(tmp_path / "p.yaml", mesh=mesh), **kw)
    assert holes.converged and plain.converged
    assert plain.flow_injected == 0.0
    assert plain.eccentricity_ratio < holes.eccentricity_ratio
    kp, kh = plain.to_json_dict()["K_reduced_n_m"], holes.to_json_dict()["K_reduced_n_m"]
    cp, ch = plain.to_json_dict()["C_reduced_n_s_m"], holes.to_json_dict()["C_reduced_n_s_m"]
    assert kp[0][0] > 1.3 * kh[0][0] and cp[0][0] > 1.2 * ch[0][0]


# ------------------------------------------------------------------ onset map dataset


M, K, C = 50.0, 1.0e7, 2.0e3


def _jeffcott_modes(speed_rpm: float, q: float):
    from tpjb.rotor.modal import damped_modes
    from tpjb.rotor.system import SystemMatrices

    Kq = np.diag([K, K, 3e5, 3e5])
    Kq[0, 1], Kq[1, 0] = q, -q
    sm = SystemMatrices(M=np.diag([M, M, 0.4, 0.4]), C=np.diag([C, C, 20.0, 20.0]), G=np.zeros((4, 4)),
                        K=Kq, n_rotor=4, T=np.eye(4), dofs=(), speed_rpm=speed_rpm)
    return damped_modes(sm, None)


def test_onset_dataset_on_the_jeffcott_rotor():
    from tpjb.export import onset_dataset
    from tpjb.rotor.onset import OnsetMap, onset_map

    q_onset = C * np.sqrt(K / M)
    speeds = np.array([3000.0, 6000.0, 9000.0])
    qs = q_onset * np.array([0.0, 0.5, 0.95, 1.05, 2.0])
    m = onset_map(_jeffcott_modes, speeds, qs, refine=False)
    rising = OnsetMap(qs, np.array([np.nan, np.nan, 6000.0, 3000.0, 9000.0]), speeds, m.least_log_decrement)
    ds = onset_dataset({"passive": m, "odd": rising}, {"passive": q_onset}, {"note": "test"})
    on = ds["onset_speed_rpm"].sel(case="passive").values
    assert np.all(np.isnan(on[:3])) and np.all(on[3:] == speeds[0])
    assert float(ds["onset_zone_low_rpm"].sel(case="passive")) == float(ds["onset_zone_high_rpm"].sel(
        case="passive")) == speeds[0]
    assert ds["monotone"].values.tolist() == [1, 0]
    assert float(ds["q0_n_m"].sel(case="passive")) == q_onset
    assert np.isnan(float(ds["q0_n_m"].sel(case="odd")))
    d = ds["least_log_decrement"].sel(case="passive").values      # δ sign changes at Q = c√(k/m)
    assert np.all(d[:3] > 0) and np.all(d[3:] < 0)


# ------------------------------------------------------------------ schedule


class FakeSurrogate:
    """h_min = a − b p + c s, std 1 µm; K, C reduced linear in p; counts its calls."""

    x_lo, x_hi = np.array([3000.0, 0.0]), np.array([12000.0, 40.0])

    def __init__(self):
        self.calls = 0

    def predict(self, *, speed_rpm, p_inj_bar):
        self.calls += 1
        s, p = np.broadcast_arrays(np.atleast_1d(np.asarray(speed_rpm, float)),
                                   np.atleast_1d(np.asarray(p_inj_bar, float)))
        h = 40e-6 - 0.5e-6 * p + 1e-9 * s
        Kr = np.stack([np.array([[4e7, 1e6], [-1e6, 5e7]]) * (1 + 0.01 * pi) for pi in p])
        Cr = np.stack([np.array([[8e4, 0.0], [0.0, 9e4]]) * (1 - 0.005 * pi) for pi in p])
        rc = {"row": ["x", "y"], "col": ["x", "y"]}
        return xr.Dataset({"h_min": ("point", h), "h_min_std": ("point", np.full(h.size, 1e-6)),
                           "K_reduced": (("point", "row", "col"), Kr),
                           "C_reduced": (("point", "row", "col"), Cr)}, coords=rc)


def test_cached_surrogate_equals_the_surrogate_with_one_call_per_speed():
    from tpjb.rotor.studies import CachedSurrogate

    fake = FakeSurrogate()
    cached = CachedSurrogate(fake, prefetch_bar=[0.0, 10.0, 20.0, 40.0])
    for p in (0.0, 10.0, 20.0, 40.0, 10.0):
        got = cached.predict(speed_rpm=6000.0, p_inj_bar=p)
        ref = FakeSurrogate().predict(speed_rpm=6000.0, p_inj_bar=p).isel(point=0)
        assert float(got["h_min"]) == pytest.approx(float(ref["h_min"]), rel=1e-15)
        Kg = got["K_reduced"].transpose("row", "col").values
        assert np.allclose(Kg, ref["K_reduced"].values, rtol=1e-15)
    assert fake.calls == 1
    cached.predict(speed_rpm=6000.0, p_inj_bar=33.0)                  # off the prefetch grid: one more
    assert fake.calls == 2


def test_schedule_on_surrogate_bearings_is_never_worse_than_a_fixed_pressure_and_keeps_h_min():
    from tpjb.config.rotor import load_rotor
    from tpjb.rotor.bearings import Support, SurrogateBearing
    from tpjb.rotor.schedule import Constraint, optimal_schedule
    from tpjb.rotor.studies import AMPLITUDE, CachedSurrogate, schedule_dataset, schedule_predictor
    from tpjb.rotor.system import RotorSystem

    rf = load_rotor(COMPRESSOR)
    sur = CachedSurrogate(FakeSurrogate(), np.union1d([0.0, 20.0, 40.0], np.linspace(0, 40, 9)))
    system = RotorSystem(rf.rotor, [Support(node=b.node, model=SurrogateBearing(sur), name=b.name)
                                    for b in rf.bearings], zeta=rf.damping_ratio)
    predict = schedule_predictor(system, rf.case("impeller3"), 28, sur)
    limit, k = 25e-6, 2.0
    sch = optimal_schedule([4000.0, 8000.0], predict, AMPLITUDE, [Constraint("h_min", "min", limit, k)],
                           p_grid_bar=[0.0, 20.0, 40.0], n_search=9)
    ds = schedule_dataset(sch, {"unbalance_case": "impeller3"})
    for key in ("p_inj_opt_bar", "amplitude_opt_um", "amplitude_fixed_um", "h_min_opt_m"):
        assert key in ds
    assert ds.attrs["h_min_limit_m"] == limit and ds.attrs["p_inj_max_bar"] == 40.0
    best = ds["amplitude_best_fixed_um"].values
    assert np.all(ds["amplitude_opt_um"].values <= best * (1 + 1e-12))
    # h_min − 2σ ≥ limit at the optimum, with the fake's closed form h = 40e-6 − 0.5e-6 p + 1e-9 s
    h = 40e-6 - 0.5e-6 * ds["p_inj_opt_bar"].values + 1e-9 * ds["speed_rpm"].values
    assert np.all(h - k * 1e-6 >= limit - 1e-12)
    assert np.allclose(ds["h_min_opt_m"].values, h, rtol=1e-12)


# ------------------------------------------------------------------ closed-loop study


def test_closed_loop_study_fast_pd_equals_added_bearing_coefficients():
    from tpjb.bearing.control import ControlCoefficients
    from tpjb.config.controller import controller_from_dict
    from tpjb.config.rotor import load_rotor
    from tpjb.rotor.bearings import ConstantBearing, Support
    from tpjb.rotor.modal import damped_modes
    from tpjb.rotor.studies import closed_loop_study
    from tpjb.rotor.system import RotorSystem
    from tpjb.rotor.unbalance import unbalance_response

    rf = load_rotor(COMPRESSOR)
    Kb, Cb = np.array([[4e7, 5e6], [-3e6, 5e7]]), np.array([[6e4, 0.0], [0.0, 7e4]])
    kp, kd, speed = 2e7, 3e4, 9000.0

    def system(k, c):
        return RotorSystem(rf.rotor, [Support(node=b.node, model=ConstantBearing(k, c), name=b.name)
                                      for b in rf.bearings], zeta=rf.damping_ratio)

    piv = np.radians([45.0, 135.0, 225.0, 315.0])
    cc = ControlCoefficients(dofs=("x", "y"), B=-4e-4 * np.vstack([np.cos(piv), np.sin(piv)]), K=Kb)
    ctl = controller_from_dict({"name": "fast-pd", "bias_pressure_bar": 20,
                                "valve": {"bandwidth_hz": 1e5, "p_max_bar": 40},
                                "law": {"type": "pd", "kp_n_m": kp, "kd_n_s_m": kd}})
    unb = rf.case("impeller3")
    ds = closed_loop_study(system(Kb, Cb), [ctl], [speed], unbalances=unb, probe_node=28, nodes=[28],
                           q0_speed_rpm=speed, q_grid_n_m=[0.0], n_modes=6,
                           control_for=lambda i, s, w, p: cc)
    assert ds["loop"].values.tolist() == ["fixed 20 bar", "fast-pd"]
    ref = damped_modes(system(Kb + kp * np.eye(2), Cb + kd * np.eye(2)).matrices(speed), 6)
    tol = 2 * np.pi * ref.frequencies_hz.max() / ctl.valve.omega                 # O(ω τ)
    d = ds["least_log_decrement"].sel(loop="fast-pd").values[0]
    assert d == pytest.approx(ref.log_decrements.min(), rel=5 * tol)
    a_ref = unbalance_response(system(Kb + kp * np.eye(2), Cb + kd * np.eye(2)), [speed], unb, 28)
    assert ds["amplitude_um"].sel(loop="fast-pd").values[0] == pytest.approx(a_ref.amplitude_pkpk[0] * 1e6,
                                                                             rel=5 * tol)
    gain = ds["log_decrement_gain"].sel(loop="fast-pd").values[0]
    assert gain == pytest.approx(d - ds["least_log_decrement"].sel(loop="fixed 20 bar").values[0], abs=1e-15)
    assert np.all(np.isnan(ds["q0_n_m"].values))                                  # stable at Q = 0 only


# ------------------------------------------------------------------ command line


def _cli(argv):
    from tpjb.cli import rotor as cli_rotor

    parser = argparse.ArgumentParser()
    cli_rotor.add_parser(parser.add_subparsers(dest="command"))
    args = parser.parse_args(argv)
    return args.func(args)


def _file_bearing_rotor(tmp_path: Path) -> Path:
    b = yaml.safe_load(PAPER.read_text())
    b["mesh"] = {"circumferential": 16, "axial": 6, "radial": 2, "half_symmetry": True}
    (tmp_path / "bearing.yaml").write_text(yaml.safe_dump(b))
    r = yaml.safe_load(COMPRESSOR.read_text())
    for e in r["bearings"]:
        e["file"] = str(tmp_path / "bearing.yaml")
    (tmp_path / "rotor.yaml").write_text(yaml.safe_dump(r))
    return tmp_path / "rotor.yaml"


def test_cli_zero_gain_controller_is_the_open_loop_at_its_bias(tmp_path):
    rotor = _file_bearing_rotor(tmp_path)
    ctl = {"name": "zero", "bias_pressure_bar": 20, "valve": {"bandwidth_hz": 200, "p_max_bar": 40},
           "law": {"type": "pd", "kp_n_m": 0.0, "kd_n_s_m": 0.0}}
    (tmp_path / "zero.yaml").write_text(yaml.safe_dump(ctl))
    common = ["rotor", "modes", str(rotor), "--speeds-rpm", "9000", "--physics", "isothermal",
              "--n-modes", "4"]
    assert _cli([*common, "--p-inj-bar", "20", "--out", str(tmp_path / "open.json")]) == 0
    assert _cli([*common, "--controller", str(tmp_path / "zero.yaml"),
                 "--out", str(tmp_path / "cl.json")]) == 0
    op, cl = (json.loads((tmp_path / f).read_text()) for f in ("open.json", "cl.json"))
    assert cl["controller"]["bias_pressure_bar"] == 20.0 and cl["p_inj_bar"] == 20.0
    assert np.allclose(cl["frequencies_hz"], op["frequencies_hz"], rtol=1e-8)
    assert np.allclose(cl["log_decrements"], op["log_decrements"], rtol=1e-6, atol=1e-9)
    u = ["rotor", "unbalance", str(rotor), "--speeds-rpm", "9000", "--physics", "isothermal",
         "--case", "impeller3"]
    assert _cli([*u, "--p-inj-bar", "20", "--out", str(tmp_path / "uo.json")]) == 0
    assert _cli([*u, "--controller", str(tmp_path / "zero.yaml"), "--out", str(tmp_path / "uc.json")]) == 0
    uo, uc = (json.loads((tmp_path / f).read_text()) for f in ("uo.json", "uc.json"))
    assert np.allclose(uc["amplitude_um_pkpk"], uo["amplitude_um_pkpk"], rtol=1e-8)
    assert uc["valve_pressure_amplitude_max_bar"] == [0.0] and uc["valve_saturated"] == [False]


def test_cli_controller_refuses_stored_coefficients_and_stability(tmp_path, capsys):
    from tpjb.config.errors import ConfigError

    rotor = _file_bearing_rotor(tmp_path)
    pd = str(ROOT / "config" / "controllers" / "pd-example.yaml")
    with pytest.raises(ConfigError, match="--controller"):
        _cli(["rotor", "stability", str(rotor), "--speeds-rpm", "9000", "--controller", pd])
    with pytest.raises(ConfigError, match="isothermal"):
        _cli(["rotor", "modes", str(rotor), "--speeds-rpm", "9000", "--physics", "thd", "--controller", pd])
    with pytest.raises(ConfigError, match="--reduced"):
        _cli(["rotor", "modes", str(rotor), "--speeds-rpm", "9000", "--reduced", "--controller", pd])


# ------------------------------------------------------------------ sensitivity variants


@pytest.mark.parametrize("assumption,factor", [("shaft_diameter", 1.05), ("disk_inertia", 0.8),
                                               ("bearing_span", 0.95)])
def test_rotor_variants_scale_what_they_say(assumption, factor):
    """Closed forms: the shaft's mass scales by f² with its diameters; the disks' inertias by f; the
    distance between the bearings by f with the overhangs unchanged; nothing else moves."""
    from tpjb.config.rotor import rotor_from_dict
    from tpjb.config.yamlfile import read_yaml
    from tpjb.rotor.sensitivity import rotor_variant

    data = read_yaml(COMPRESSOR, "rotor")
    base = rotor_from_dict(data, base=COMPRESSOR.parent).rotor
    var = rotor_from_dict(rotor_variant(data, assumption, factor, [8, 50]), base=COMPRESSOR.parent).rotor
    x0, x1 = base.positions, var.positions
    i8, i50 = base.index(8), base.index(50)
    disks = [(d.polar_inertia, d.diametral_inertia, d.mass) for d in base.disks]
    disks_v = [(d.polar_inertia, d.diametral_inertia, d.mass) for d in var.disks]
    if assumption == "shaft_diameter":
        assert var.shaft_mass == pytest.approx(factor**2 * base.shaft_mass, rel=1e-12)
        assert np.allclose(x1, x0) and disks_v == disks
    elif assumption == "disk_inertia":
        assert np.allclose([d[:2] for d in disks_v], [[factor * a for a in d[:2]] for d in disks], rtol=1e-12)
        assert var.shaft_mass == base.shaft_mass and np.allclose(x1, x0)
    else:
        assert x1[i50] - x1[i8] == pytest.approx(factor * (x0[i50] - x0[i8]), rel=1e-12)
        assert x1[i8] - x1[0] == pytest.approx(x0[i8] - x0[0], rel=1e-12)
        assert x1[-1] - x1[i50] == pytest.approx(x0[-1] - x0[i50], rel=1e-12)
