"""``tpjb rotor modes|stability|unbalance`` — rotor analyses from a rotor file (docs/contracts.md);
``tpjb rotor import-ross`` (:mod:`tpjb.cli.import_ross`) converts a ROSS rotor into one.

``modes`` writes, in SI and with the keys of docs/contracts.md: ``speed_rpm`` (list) and per speed the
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
every speed with the static load of the rotor's gravity statics. With ``--database [NAME=]DB`` or
``--surrogate [NAME=]SUR`` (or a ``database:`` key of a bearing in the rotor file) the bearing's
stored coefficients are interpolated at each speed and injection pressure instead: full sets with
pad DOFs from a database, reduced 2x2 sets from a surrogate; outside the stored range they are held
at its edge with one warning line. Without ``NAME=`` the file serves every load-carrying bearing.
The eigen-solves run with one BLAS thread.
"""

from __future__ import annotations

import argparse
import math
import warnings
from pathlib import Path
from typing import Any

from tpjb.cli.boundary import (
    check_output,
    emit_json,
    guarded,
    int_arg,
    number_arg,
    parse_list,
    read_pipeline_file,
)
from tpjb.config import ranges
from tpjb.config.errors import ConfigError
from tpjb.plots import save_figure


def parse_speeds(text: str, field: str = "--speeds-rpm") -> list[float]:
    """``"0,5000,10000"`` or ``"0:12000:100"`` (inclusive stop) → list of speeds [rpm], each in
    [0, 2e5], at most ``ranges.MAX_SPEEDS``."""
    return parse_list(text, field, lo=0.0, hi=ranges.SPEED_RPM[1], max_count=ranges.MAX_SPEEDS, unit="rpm")


def parse_floats(text: str, field: str) -> list[float]:
    """``"0,20,40"`` → injection pressures [bar], each in [0, 2000]."""
    if ":" in text:
        raise ConfigError(field, text, "give a comma-separated list of pressures in bar")
    return parse_list(text, field, lo=ranges.P_INJ_BAR[0], hi=ranges.P_INJ_BAR[1],
                      max_count=ranges.MAX_PRESSURES, unit="bar")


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
        q.add_argument("--viscosity-pa-s", type=number_arg(*ranges.VISCOSITY_PA_S, lo_open=True),
                       default=None,
                       help="constant viscosity for isothermal bearing solves [Pa s], (0, 100]")
        q.add_argument("--modes-per-pad", type=int_arg(*ranges.MODES_PER_PAD), default=None,
                       help="pad coordinates per pad, [1, 12]")
        q.add_argument("--cavitation", choices=["gumbel", "reynolds"], default=None)
        q.add_argument("--reduced", action="store_true",
                       help="bearings as synchronously reduced 2x2 sets instead of the full set "
                            "with pad DOFs")
        q.add_argument("--table-rpm", default=None,
                       help="solve file bearings only at these speeds (a,b,c or start:stop:step) "
                            "and interpolate the full coefficient sets in between")
        q.add_argument("--database", action="append", default=[], metavar="[NAME=]DB.nc",
                       help="coefficient database (the pipeline's results/database/BEARING.nc) for the "
                            "bearing NAME, or without NAME= for every load-carrying bearing; repeatable")
        q.add_argument("--surrogate", action="append", default=[], metavar="[NAME=]SUR.nc",
                       help="surrogate file (tpjb.surrogate) for the bearing NAME, or every "
                            "load-carrying bearing; repeatable")
        q.add_argument("--cb-modes", type=int_arg(*ranges.CB_MODES), default=None,
                       help="Craig-Bampton reduction of the shaft to N fixed-interface modes")
        q.add_argument("--eig", choices=["dense", "arpack"], default="dense",
                       help="eigensolver: all eigenvalues (LAPACK) or the smallest |λ| by ARPACK "
                            "shift-invert (faster for big models)")
        q.add_argument("--out", default=None, help="JSON output file (default: stdout)")
        q.add_argument("--plot", default=None, metavar="FILE", help="write a figure (png, pdf, svg)")
        q.add_argument("--controller", default=None, metavar="FILE",
                       help="close an active-lubrication loop (controller file, docs/active.md) about its "
                            "bias pressure; the active bearings must be bearing files solved isothermally "
                            "or a --database holding B_inj_full")

    m = sub.add_parser("modes", help="damped modes against speed (Campbell diagram)")
    common(m)
    m.add_argument("--p-inj-bar", type=number_arg(*ranges.P_INJ_BAR), default=0.0,
                   help="injection pressure [bar], [0, 2000]")
    m.add_argument("--n-modes", type=int_arg(*ranges.N_MODES), default=8, help="modes reported, [1, 500]")
    m.add_argument("--plot-modes", default=None, metavar="FILE",
                   help="also draw the mode shapes at the critical speeds (png, pdf, svg)")
    m.set_defaults(func=run_modes)

    u = sub.add_parser("unbalance", help="synchronous unbalance response and API 617 figures")
    common(u)
    u.add_argument("--case", required=True, help="unbalance name in the rotor file, or 'all'")
    u.add_argument("--probe-node", type=int, default=None, help="default: the file's probe_node")
    u.add_argument("--p-inj-bar", type=number_arg(*ranges.P_INJ_BAR), default=0.0,
                   help="injection pressure [bar], [0, 2000]")
    u.add_argument("--no-cap", action="store_true",
                   help="do not cap the API limit 25.4*sqrt(12000/N) at 25.4 um")
    u.set_defaults(func=run_unbalance)

    s = sub.add_parser("stability", help="stability map and API 617 Level-I style map")
    common(s)
    s.add_argument("--p-inj-bar", default="0", help="comma-separated injection pressures [bar]")
    s.add_argument("--n-modes", type=int_arg(*ranges.N_MODES), default=None,
                   help="modes considered (lowest first; default: all below --max-frequency-hz), [1, 500]")
    s.add_argument("--max-frequency-hz", type=number_arg(*ranges.FREQUENCY_HZ, lo_open=True), default=None,
                   help="highest damped frequency considered, (0, 1e6] Hz (default: twice the "
                        "maximum continuous speed)")
    s.add_argument("--level1-node", type=int, default=None,
                   help="node for the applied cross-coupled stiffness (Level-I map)")
    s.add_argument("--level1-q-n-m", default="0:2e7:1e6",
                   help="cross-coupled stiffnesses start:stop:step or a,b,c [N/m]")
    s.set_defaults(func=run_stability)

    from tpjb.cli import import_ross

    import_ross.add_parser(sub)


def _controller(args: argparse.Namespace, system: Any) -> Any:
    """The ``--controller`` file's controller (None without it), checked against the rotor's supports."""
    if getattr(args, "controller", None) is None:
        return None
    from tpjb.config.controller import load_controller
    from tpjb.rotor.active import active_supports

    ctl = load_controller(args.controller)
    if args.reduced:
        raise ConfigError("--controller", args.controller, "the closed loop needs the full coefficient sets: "
                          "drop --reduced")
    try:
        idx = active_supports(system, ctl.bearings)
    except ValueError as err:
        raise ConfigError("--controller", args.controller, str(err)) from None
    for i in idx:
        m = system.supports[i].model
        stored = getattr(m, "B", None) is not None
        if not stored and (not hasattr(m, "result") or getattr(m, "physics", None) != "isothermal"):
            raise ConfigError("--controller", args.controller,
                              f"active bearing {system.supports[i].name!r} must be solved from its bearing "
                              "file with isothermal physics (the control coefficients need the film state), "
                              "or come from a --database that stores them (B_inj_full, isothermal)")
    return ctl


def _controller_info(ctl: Any) -> dict[str, Any]:
    v = ctl.valve
    return {"name": ctl.name, "file": str(ctl.source), "bias_pressure_bar": ctl.p_bias_bar,
            "law": type(ctl.law).__name__, "valve": {"order": v.order, "bandwidth_hz": v.bandwidth_hz,
                                                     "gain": v.gain, "p_min_bar": v.p_min / 1e5,
                                                     "p_max_bar": v.p_max / 1e5}}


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
    sources = {sup.name: str(b.database) if b.database is not None else ("file" if b.file else "coefficients")
               for b, sup in zip(rf.bearings, sups, strict=True)}
    sups = _stored_supports(rf, sups, args, sources)
    system = RotorSystem(rf.rotor, sups, zeta=rf.damping_ratio, cb_modes=args.cb_modes)
    args.bearing_sources = sources
    return rf, system


def _stored_supports(rf: Any, sups: list, args: argparse.Namespace, sources: dict[str, str]) -> list:
    """Supports with the ``--database`` / ``--surrogate`` models put in; ``sources`` updated."""
    from tpjb.rotor import Support
    from tpjb.rotor.sources import DATABASE_KIND, SURROGATE_KIND, model_from_source, read_source

    names = [s.name for s in sups]
    chosen: dict[str, Any] = {}
    for flag, kind, items in (("--database", DATABASE_KIND, args.database),
                              ("--surrogate", SURROGATE_KIND, args.surrogate)):
        for item in items:
            name, _, path = item.rpartition("=") if "=" in item else ("", "", item)
            if name and name not in names:
                raise ConfigError(flag, item, f"no bearing named {name!r}; bearings are {names}")
            got, src = read_pipeline_file(Path(path), flag, read_source, f"{kind} file")
            if got != kind:
                raise ConfigError(flag, path, f"kind is {got!r}, not a {kind} file")
            try:
                model = model_from_source(kind, src, Path(path).name)
            except ValueError as err:
                raise ConfigError(flag, path, str(err)) from None
            for s in sups:
                if (s.name == name) if name else s.carries_load:
                    if s.name in chosen:
                        raise ConfigError(flag, item, f"bearing {s.name!r} already has a stored source")
                    chosen[s.name] = model
                    sources[s.name] = f"{kind} {path}"
    return [Support(node=s.node, model=chosen[s.name], name=s.name, carries_load=s.carries_load)
            if s.name in chosen else s for s in sups]


def _write(payload: dict[str, Any], out: str | None) -> None:
    emit_json(payload, out, indent=1)


def _check_outputs(args: argparse.Namespace) -> None:
    """``--out`` and ``--plot`` checked before anything is computed."""
    check_output(args.out)
    check_output(args.plot, "--plot")


def _analysis(args: argparse.Namespace, speeds: list[float], compute: Any) -> Any:
    """Run ``compute()``; a bearing that does not converge (or any solver exception) writes the
    failure JSON and ends the command with exit status 1."""
    from tpjb.fem.banded import single_thread_blas

    info = {"rotor_file": str(args.rotor_file), "command": f"rotor {args.rotor_command}", "speed_rpm": speeds}
    with single_thread_blas():
        return guarded(compute, args.out, info)


def _common_info(rf, system, args) -> dict[str, Any]:
    return {
        "rotor": rf.name, "rotor_file": str(args.rotor_file), "mass_kg": system.rotor.mass,
        "bearing_model": "reduced_2x2_synchronous" if args.reduced else "full_with_pad_dofs",
        "bearing_sources": dict(getattr(args, "bearing_sources", {})),
        "bearing_loads_n": {s.name or f"support{i + 1}": w
                            for i, (s, w) in enumerate(zip(system.supports, system.loads_n, strict=True))},
        "rayleigh": {"alpha_1_s": system.damping.alpha, "beta_s": system.damping.beta,
                     "target_frequencies_hz": [system.damping.omega1 / (2 * math.pi),
                                               system.damping.omega2 / (2 * math.pi)],
                     "damping_ratio": system.damping.zeta},
        "speed_range_rpm": list(rf.speed_range_rpm),
    }


def run_modes(args: argparse.Namespace) -> int:
    import numpy as np

    from tpjb.rotor.modal import API_MAX_DAMPING_RATIO, campbell, crossing

    speeds = parse_speeds(args.speeds_rpm)
    _check_outputs(args)
    check_output(args.plot_modes, "--plot-modes")
    rf, system = _system(args)
    ctl = _controller(args, system)
    if ctl is not None:
        args.p_inj_bar = ctl.p_bias_bar
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        if ctl is None:
            cm = _analysis(args, speeds, lambda: campbell(system, speeds, args.p_inj_bar, args.n_modes,
                                                          reduced=args.reduced, method=args.eig))
        else:
            cm = _analysis(args, speeds, lambda: _closed_campbell(system, speeds, ctl, args.n_modes))
    per = cm.per_speed
    n = cm.frequencies_hz.shape[1]      # n_modes, or one more where a near-degenerate pair would split
    least = [float(np.min(md.log_decrements[:n])) for md in per]
    onset = crossing(np.array(speeds), np.array(least)) if len(speeds) > 1 else (
        speeds[0] if least[0] <= 0 else None)
    rec = [{"speed_rpm": md.speed_rpm,
            "frequencies_hz": md.frequencies_hz[:n],
            "log_decrements": md.log_decrements[:n],
            "damping_ratios": md.damping_ratios[:n],
            "whirl": list(md.whirl[:n])} for md in per]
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
        "critical_speeds_rpm": [s for _, s in
                                cm.critical_speeds_rpm(max_damping_ratio=API_MAX_DAMPING_RATIO)],
        "critical_crossings": [{"speed_rpm": c.speed_rpm, "mode": c.mode, "whirl": c.whirl,
                                "forward_fraction": c.forward_fraction, "log_decrement": c.log_decrement,
                                "damping_ratio": c.damping_ratio} for c in cm.criticals()],
        "least_log_decrement": least,
        "onset_speed_rpm": onset,
        "warnings": sorted({str(w.message) for w in caught}),
    }
    if ctl is not None:
        payload["controller"] = _controller_info(ctl)
    _write(payload, args.out)
    if args.plot:
        from tpjb.plots.rotor import campbell_figure

        save_figure(campbell_figure(cm, None, rf.speed_range_rpm,
                                    title=f"{rf.name}: Campbell diagram, {args.p_inj_bar:g} bar"), args.plot)
    if args.plot_modes:
        from tpjb.plots.rotor import critical_mode_shapes_figure

        save_figure(critical_mode_shapes_figure(system, cm, args.p_inj_bar, reduced=args.reduced,
                                                title=f"{rf.name}: mode shapes at the critical speeds, "
                                                      f"{args.p_inj_bar:g} bar"), args.plot_modes)
    return 0


def run_unbalance(args: argparse.Namespace) -> int:
    from tpjb.rotor.unbalance import api617, api_limit_um, unbalance_response

    speeds = parse_speeds(args.speeds_rpm)
    _check_outputs(args)
    rf, system = _system(args)
    case = rf.case(args.case)
    probe = args.probe_node if args.probe_node is not None else rf.probe_node
    if probe is None:
        raise ConfigError("--probe-node", None, "required (the rotor file has no probe_node)")
    try:
        system.rotor.index(probe)
    except ValueError as err:
        raise ConfigError("--probe-node", probe, str(err)) from None
    ctl = _controller(args, system)
    valves: dict[str, Any] = {}
    if ctl is not None:
        args.p_inj_bar = ctl.p_bias_bar
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        if ctl is None:
            resp = _analysis(args, speeds, lambda: unbalance_response(system, speeds, case, probe,
                                                                      args.p_inj_bar, reduced=args.reduced))
        else:
            resp, valves = _analysis(args, speeds,
                                     lambda: _closed_unbalance(system, speeds, ctl, case, probe))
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
    if ctl is not None:
        payload.update({"controller": _controller_info(ctl), **valves})
    _write(payload, args.out)
    if args.plot:
        from tpjb.plots.rotor import unbalance_figure

        save_figure(unbalance_figure(resp, rep, None, rf.speed_range_rpm,
                                     title=f"{rf.name}: unbalance '{args.case}', probe node {probe}, "
                                           f"{args.p_inj_bar:g} bar"), args.plot)
    return 0


def run_stability(args: argparse.Namespace) -> int:
    from tpjb.rotor.modal import level_one, stability_map

    speeds = parse_speeds(args.speeds_rpm)
    if args.controller is not None:
        raise ConfigError("--controller", args.controller, "closes the loop for 'tpjb rotor modes' (least "
                          "log decrement and onset speed) and 'tpjb rotor unbalance', not for 'stability'")
    pressures = parse_floats(args.p_inj_bar, "--p-inj-bar")
    q = None
    if args.level1_node is not None:
        q = parse_list(args.level1_q_n_m, "--level1-q-n-m", lo=-ranges.STIFFNESS_N_M, hi=ranges.STIFFNESS_N_M,
                       max_count=ranges.MAX_SPEEDS, unit="N/m")
    _check_outputs(args)
    rf, system = _system(args)
    if args.level1_node is not None:
        try:
            system.rotor.index(args.level1_node)
        except ValueError as err:
            raise ConfigError("--level1-node", args.level1_node, str(err)) from None
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        fmax = args.max_frequency_hz
        if fmax is None and args.n_modes is None:
            fmax = 2 * rf.speed_range_rpm[1] / 60.0
        st = _analysis(args, speeds, lambda: stability_map(system, speeds, pressures, args.n_modes,
                                                           reduced=args.reduced, max_frequency_hz=fmax))
        lv = None
        if q is not None:
            lv = _analysis(args, speeds, lambda: level_one(system, rf.speed_range_rpm[1], args.level1_node, q,
                                                           pressures[0], args.n_modes or 8, args.reduced))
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

        save_figure(stability_figure(st, None, rf.speed_range_rpm), args.plot)
        if lv is not None:
            p = Path(args.plot)
            save_figure(level_one_figure(lv, None), p.with_name(p.stem + "-level1" + p.suffix))
    return 0


def _closed_campbell(system: Any, speeds: list[float], ctl: Any, n_modes: int) -> Any:
    """Campbell diagram of the closed loop (modes tracked by shape as for the open loop)."""
    from tpjb.rotor.active import closed_loop, solved_control
    from tpjb.rotor.modal import track

    control_for = solved_control(system)
    return track([closed_loop(system, s, ctl, control_for).modes(n_modes + 4) for s in speeds], n_modes)


def _closed_unbalance(system: Any, speeds: list[float], ctl: Any, case: Any, probe: int) -> tuple[Any, dict]:
    """Closed-loop unbalance response at the probe and the valves' pressure amplitudes per speed."""
    import numpy as np

    from tpjb.rotor.active import closed_loop, closed_loop_unbalance, solved_control
    from tpjb.rotor.unbalance import UnbalanceResponse

    control_for = solved_control(system)
    rs = [closed_loop_unbalance(closed_loop(system, s, ctl, control_for), system, case, probe)
          for s in speeds]
    resp = UnbalanceResponse(speeds_rpm=np.asarray(speeds, float), probe_node=int(probe),
                             X=np.array([r.X for r in rs]), Y=np.array([r.Y for r in rs]))
    return resp, {"valve_pressure_amplitude_max_bar": [float(np.abs(r.pressure).max()) / 1e5 for r in rs],
                  "valve_headroom_bar": [float(r.headroom.min()) / 1e5 for r in rs],
                  "valve_saturated": [r.saturated for r in rs]}
