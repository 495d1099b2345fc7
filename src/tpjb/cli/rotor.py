"""``tpjb rotor modes|stability|unbalance`` — rotor analyses from a rotor file (DESIGN.md §6).

``modes`` writes, in SI and with the keys of DESIGN.md §6: ``speed_rpm`` (list) and per speed the
lists ``frequencies_hz`` (damped, ascending, positive), ``log_decrements``, ``damping_ratios``,
``whirl`` (``forward``/``backward``) — as parallel lists of lists and, the same numbers, as one
record per speed under ``speeds``; plus the tracked branches, the 1× critical speeds, the least
log decrement and the onset speed within the list, the static bearing loads and the Rayleigh
coefficients.

``unbalance`` writes ``speed_rpm``, ``amplitude_um_pkpk`` (major axis) and ``phase_deg`` at the
probe node, and the API 617 figures ``limit_um_pkpk``, ``critical_speeds_rpm``,
``amplification_factors``, ``separation_margins_percent`` (and more, see ``api617``).

``stability`` writes the least log decrement against speed for each injection pressure with the
onset speeds, and optionally an API 617 Level-I style map (``--level1-node``).

Speeds are ``a,b,c`` or ``start:stop:step`` (stop included). Bearing files are solved by tpjb at
every speed with the static load of the rotor's gravity statics.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import warnings
from pathlib import Path
from typing import Any

import numpy as np

from tpjb.config.errors import ConfigError


def parse_speeds(text: str, field: str = "--speeds-rpm") -> list[float]:
    """``"0,5000,10000"`` or ``"0:12000:100"`` (inclusive stop) → list of speeds [rpm]."""
    try:
        if ":" in text:
            parts = [float(x) for x in text.split(":")]
            if len(parts) != 3 or parts[2] <= 0 or parts[1] < parts[0]:
                raise ValueError
            n = int(math.floor((parts[1] - parts[0]) / parts[2] + 1e-9)) + 1
            out = [parts[0] + k * parts[2] for k in range(n)]
        else:
            out = [float(x) for x in text.split(",") if x.strip()]
    except ValueError:
        raise ConfigError(field, text, "give speeds as a,b,c or start:stop:step in rpm") from None
    if not out or any(s < 0 for s in out):
        raise ConfigError(field, text, "needs at least one speed, none negative")
    return out


def parse_floats(text: str, field: str) -> list[float]:
    try:
        return [float(x) for x in text.split(",") if x.strip()]
    except ValueError:
        raise ConfigError(field, text, "give a comma-separated list of numbers") from None


def add_parser(subparsers: Any) -> None:
    """Register ``tpjb rotor`` and its sub-subcommands."""
    p = subparsers.add_parser("rotor", help="rotor dynamics: modes, stability, unbalance response",
                              description=__doc__.splitlines()[0])
    sub = p.add_subparsers(dest="rotor_command", required=True)

    def common(q: argparse.ArgumentParser) -> None:
        q.add_argument("rotor_file", metavar="ROTOR.yaml")
        q.add_argument("--speeds-rpm", required=True, help="a,b,c or start:stop:step [rpm]")
        q.add_argument("--physics", choices=["isothermal", "thd", "ethd"], default=None,
                       help="bearing model for file bearings (default: the file's, else isothermal)")
        q.add_argument("--viscosity-pa-s", type=float, default=None,
                       help="constant viscosity for isothermal bearing solves [Pa s]")
        q.add_argument("--modes-per-pad", type=int, default=None, help="bending modes per pad")
        q.add_argument("--cavitation", choices=["gumbel", "reynolds"], default=None)
        q.add_argument("--reduced", action="store_true",
                       help="bearings as synchronously reduced 2x2 sets instead of the full set "
                            "with pad DOFs")
        q.add_argument("--table-rpm", default=None,
                       help="solve file bearings only at these speeds (a,b,c or start:stop:step) "
                            "and interpolate the full coefficient sets in between")
        q.add_argument("--cb-modes", type=int, default=None,
                       help="Craig-Bampton reduction of the shaft to N fixed-interface modes")
        q.add_argument("--eig", choices=["dense", "arpack"], default="dense",
                       help="eigensolver: all eigenvalues (LAPACK) or the smallest |λ| by ARPACK "
                            "shift-invert (faster for big models)")
        q.add_argument("--out", default=None, help="JSON output file (default: stdout)")
        q.add_argument("--plot", default=None, metavar="FILE", help="write a figure (png, pdf, svg)")

    m = sub.add_parser("modes", help="damped modes against speed (Campbell diagram)")
    common(m)
    m.add_argument("--p-inj-bar", type=float, default=0.0)
    m.add_argument("--n-modes", type=int, default=8)
    m.set_defaults(func=run_modes)

    u = sub.add_parser("unbalance", help="synchronous unbalance response and API 617 figures")
    common(u)
    u.add_argument("--case", required=True, help="unbalance name in the rotor file, or 'all'")
    u.add_argument("--probe-node", type=int, default=None, help="default: the file's probe_node")
    u.add_argument("--p-inj-bar", type=float, default=0.0)
    u.add_argument("--no-cap", action="store_true",
                   help="do not cap the API limit 25.4*sqrt(12000/N) at 25.4 um")
    u.set_defaults(func=run_unbalance)

    s = sub.add_parser("stability", help="stability map and API 617 Level-I style map")
    common(s)
    s.add_argument("--p-inj-bar", default="0", help="comma-separated injection pressures [bar]")
    s.add_argument("--n-modes", type=int, default=None,
                   help="modes considered (lowest first; default: all below --max-frequency-hz)")
    s.add_argument("--max-frequency-hz", type=float, default=None,
                   help="highest damped frequency considered (default: twice the maximum "
                        "continuous speed)")
    s.add_argument("--level1-node", type=int, default=None,
                   help="node for the applied cross-coupled stiffness (Level-I map)")
    s.add_argument("--level1-q-n-m", default="0:2e7:1e6",
                   help="cross-coupled stiffnesses start:stop:step or a,b,c [N/m]")
    s.set_defaults(func=run_stability)


def _system(args: argparse.Namespace):
    from tpjb.config.rotor import load_rotor
    from tpjb.rotor import RotorSystem

    rf = load_rotor(args.rotor_file)
    table = None
    if args.table_rpm is not None:
        table = tuple(parse_speeds(args.table_rpm, "--table-rpm"))
        if len(table) < 2 or table[0] <= 0:
            raise ConfigError("--table-rpm", args.table_rpm, "needs two or more speeds above 0 rpm")
    sups = rf.supports(physics=args.physics, viscosity_pa_s=args.viscosity_pa_s,
                       modes_per_pad=args.modes_per_pad, cavitation=args.cavitation, table_rpm=table)
    if args.cb_modes is not None and args.cb_modes < 1:
        raise ConfigError("--cb-modes", args.cb_modes, "must be a positive integer")
    system = RotorSystem(rf.rotor, sups, zeta=rf.damping_ratio, cb_modes=args.cb_modes)
    return rf, system


def _clean(x: Any) -> Any:
    if isinstance(x, dict):
        return {k: _clean(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_clean(v) for v in x]
    if isinstance(x, np.ndarray):
        return _clean(x.tolist())
    if isinstance(x, (np.floating, float)):
        return None if not math.isfinite(float(x)) else float(x)
    if isinstance(x, np.integer):
        return int(x)
    if isinstance(x, np.bool_):
        return bool(x)
    return x


def _write(payload: dict[str, Any], out: str | None) -> None:
    text = json.dumps(_clean(payload), indent=1)
    if out is None:
        sys.stdout.write(text + "\n")
    else:
        Path(out).write_text(text + "\n")


def _common_info(rf, system, args) -> dict[str, Any]:
    return {
        "rotor": rf.name, "rotor_file": str(args.rotor_file), "mass_kg": system.rotor.mass,
        "bearing_model": "reduced_2x2_synchronous" if args.reduced else "full_with_pad_dofs",
        "bearing_loads_n": {s.name or f"support{i + 1}": w
                            for i, (s, w) in enumerate(zip(system.supports, system.loads_n, strict=True))},
        "rayleigh": {"alpha_1_s": system.damping.alpha, "beta_s": system.damping.beta,
                     "target_frequencies_hz": [system.damping.omega1 / (2 * np.pi),
                                               system.damping.omega2 / (2 * np.pi)],
                     "damping_ratio": system.damping.zeta},
        "speed_range_rpm": list(rf.speed_range_rpm),
    }


def run_modes(args: argparse.Namespace) -> int:
    from tpjb.rotor.modal import campbell, crossing

    speeds = parse_speeds(args.speeds_rpm)
    rf, system = _system(args)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        cm = campbell(system, speeds, args.p_inj_bar, args.n_modes, reduced=args.reduced,
                      method=args.eig)
    per = cm.per_speed
    least = [float(np.min(md.log_decrements[: args.n_modes])) for md in per]
    onset = crossing(np.array(speeds), np.array(least)) if len(speeds) > 1 else (
        speeds[0] if least[0] <= 0 else None)
    rec = [{"speed_rpm": md.speed_rpm,
            "frequencies_hz": md.frequencies_hz[: args.n_modes],
            "log_decrements": md.log_decrements[: args.n_modes],
            "damping_ratios": md.damping_ratios[: args.n_modes],
            "whirl": list(md.whirl[: args.n_modes])} for md in per]
    payload = {
        **_common_info(rf, system, args), "p_inj_bar": args.p_inj_bar,
        "speed_rpm": speeds,
        "frequencies_hz": [r["frequencies_hz"] for r in rec],
        "log_decrements": [r["log_decrements"] for r in rec],
        "damping_ratios": [r["damping_ratios"] for r in rec],
        "whirl": [r["whirl"] for r in rec],
        "speeds": rec,
        "tracked": {"frequencies_hz": cm.frequencies_hz, "log_decrements": cm.log_decrements,
                    "damping_ratios": cm.damping_ratios, "whirl": cm.whirl.tolist()},
        "critical_speeds_rpm": [n for _, n in cm.critical_speeds_rpm()],
        "least_log_decrement": least,
        "onset_speed_rpm": onset,
        "warnings": sorted({str(w.message) for w in caught}),
    }
    _write(payload, args.out)
    if args.plot:
        from tpjb.plots.rotor import campbell_figure

        campbell_figure(cm, args.plot, rf.speed_range_rpm,
                        title=f"{rf.name}: Campbell diagram, {args.p_inj_bar:g} bar")
    return 0


def run_unbalance(args: argparse.Namespace) -> int:
    from tpjb.rotor.unbalance import api617, api_limit_um, unbalance_response

    speeds = parse_speeds(args.speeds_rpm)
    rf, system = _system(args)
    case = rf.case(args.case)
    probe = args.probe_node if args.probe_node is not None else rf.probe_node
    if probe is None:
        raise ConfigError("--probe-node", None, "required (the rotor file has no probe_node)")
    try:
        system.rotor.index(probe)
    except ValueError as err:
        raise ConfigError("--probe-node", probe, str(err)) from None
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        resp = unbalance_response(system, speeds, case, probe, args.p_inj_bar, reduced=args.reduced)
    rep = api617(resp, rf.speed_range_rpm, cap=not args.no_cap)
    payload = {
        **_common_info(rf, system, args), "p_inj_bar": args.p_inj_bar, "case": args.case,
        "unbalance": [{"node": u.node, "magnitude_g_mm": u.magnitude * 1e6,
                       "phase_deg": math.degrees(u.phase), "name": u.name} for u in case],
        "probe_node": probe,
        "speed_rpm": speeds,
        "amplitude_um_pkpk": resp.amplitude_pkpk * 1e6,
        "phase_deg": resp.phase_deg,
        "limit_um_pkpk": rep.limit_um_pkpk,
        "limit_capped": not args.no_cap,
        "limit_uncapped_um_pkpk": api_limit_um(rf.speed_range_rpm[1], cap=False),
        "max_amplitude_in_range_um_pkpk": rep.max_amplitude_um_pkpk,
        "critical_speeds_rpm": rep.critical_speeds_rpm,
        "amplification_factors": rep.amplification_factors,
        "peak_amplitudes_um_pkpk": rep.peak_amplitudes_um_pkpk,
        "half_power_speeds_rpm": rep.half_power_rpm,
        "separation_margins_percent": rep.separation_margins_percent,
        "required_separation_margins_percent": rep.required_margins_percent,
        "margins_ok": rep.margins_ok,
        "amplitude_ok": rep.amplitude_ok,
        "api617_pass": rep.passes,
        "warnings": sorted({str(w.message) for w in caught}),
    }
    _write(payload, args.out)
    if args.plot:
        from tpjb.plots.rotor import unbalance_figure

        unbalance_figure(resp, rep, args.plot, rf.speed_range_rpm,
                         title=f"{rf.name}: unbalance '{args.case}', probe node {probe}, "
                               f"{args.p_inj_bar:g} bar")
    return 0


def run_stability(args: argparse.Namespace) -> int:
    from tpjb.rotor.modal import level_one, stability_map

    speeds = parse_speeds(args.speeds_rpm)
    pressures = parse_floats(args.p_inj_bar, "--p-inj-bar")
    rf, system = _system(args)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        fmax = args.max_frequency_hz
        if fmax is None and args.n_modes is None:
            fmax = 2 * rf.speed_range_rpm[1] / 60.0
        st = stability_map(system, speeds, pressures, args.n_modes, reduced=args.reduced,
                           max_frequency_hz=fmax)
        lv = None
        if args.level1_node is not None:
            q = parse_speeds(args.level1_q_n_m, "--level1-q-n-m")
            lv = level_one(system, rf.speed_range_rpm[1], args.level1_node, q, pressures[0],
                           args.n_modes or 8, args.reduced)
    payload = {
        **_common_info(rf, system, args), "speed_rpm": speeds, "p_inj_bar": pressures,
        "least_log_decrement": st.least_log_decrement, "least_mode_hz": st.least_mode_hz,
        "onset_speed_rpm": st.onset_speed_rpm, "max_frequency_hz": fmax,
        "warnings": sorted({str(w.message) for w in caught}),
    }
    if lv is not None:
        payload["level1"] = {"speed_rpm": lv.speed_rpm, "node": lv.node, "q_n_m": lv.q_n_m,
                             "log_decrement": lv.log_decrement, "frequency_hz": lv.frequency_hz,
                             "q0_n_m": lv.q0_n_m, "p_inj_bar": pressures[0]}
    _write(payload, args.out)
    if args.plot:
        from tpjb.plots.rotor import level_one_figure, stability_figure

        stability_figure(st, args.plot, rf.speed_range_rpm)
        if lv is not None:
            p = Path(args.plot)
            level_one_figure(lv, p.with_name(p.stem + "-level1" + p.suffix))
    return 0
