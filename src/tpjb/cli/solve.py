"""``tpjb solve``: one operating point of a bearing file, results as JSON (docs/contracts.md)."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from tpjb.cli.boundary import check_output, emit_json, guarded, int_arg, number_arg, read_pipeline_file
from tpjb.config import ranges
from tpjb.config.errors import ConfigError, one_line


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("solve", help="solve one operating point of a bearing",
                       description="Static equilibrium, flows, power and dynamic coefficients of a "
                                   "bearing at one operating point. Writes JSON (SI units).")
    p.add_argument("bearing", help="bearing file (YAML, docs/contracts.md)")
    p.add_argument("--speed-rpm", type=number_arg(0.0, ranges.SPEED_RPM[1], lo_open=True), required=True,
                   help="journal speed [rpm], (0, 2e5]")
    p.add_argument("--load-n", type=number_arg(*ranges.LOAD_N), required=True,
                   help="static load on the journal [N], [0, 1e8]")
    p.add_argument("--load-angle-deg", type=number_arg(*ranges.ANGLE_DEG), default=270.0,
                   help="direction the load acts in, from +x counter-clockwise [deg] (270 = -y)")
    p.add_argument("--p-inj-bar", type=number_arg(*ranges.P_INJ_BAR), default=0.0,
                   help="injection pressure [bar], [0, 2000]")
    add_solver_options(p)
    p.add_argument("--out", type=Path, default=None, help="write the JSON here instead of stdout")
    p.add_argument("--summary", action="store_true",
                   help="also print a short table on stderr (also for a result that did not converge): "
                        "position, film, temperatures, power, flows, coefficients, warnings")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from tpjb.bearing.solve import solve_point

    check_output(args.out)
    bearing, options, extra = solver_setup(args)
    point = {"speed_rpm": args.speed_rpm, "load_n": args.load_n, "load_angle_deg": args.load_angle_deg,
             "p_inj_bar": args.p_inj_bar}
    result = guarded(lambda: solve_point(bearing, **point, **options, **extra), args.out,
                     {"bearing": bearing.name, **point, **options})
    data = result.to_json_dict()
    emit_json(data, args.out)
    if args.summary:
        print(summary_table(data), file=sys.stderr)
    if not data["converged"]:
        print(f"tpjb: solve did not converge: {one_line(str(data.get('message', '')))}", file=sys.stderr)
        return 1
    return 0


def add_solver_options(p: argparse.ArgumentParser) -> None:
    """The solver options shared by ``tpjb solve`` and ``tpjb sweep`` (read by :func:`solver_setup`)."""
    p.add_argument("--physics", choices=["isothermal", "thd", "ethd"], default="isothermal")
    p.add_argument("--viscosity-pa-s", type=number_arg(*ranges.VISCOSITY_PA_S, lo_open=True), default=None,
                   help="constant viscosity for isothermal [Pa s], (0, 100] (default: at the supply "
                        "temperature)")
    p.add_argument("--modes-per-pad", type=int_arg(*ranges.MODES_PER_PAD), default=None,
                   help="pad coordinates per pad (1 = rigid tilt; default 2 for ethd — tilt and the "
                        "first bending mode, as the paper — and 1 otherwise)")
    p.add_argument("--cavitation", choices=["gumbel", "reynolds"], default="gumbel")
    p.add_argument("--mesh-circumferential", type=int_arg(4, 2000), default=None,
                   help="override mesh.circumferential, [4, 2000]")
    p.add_argument("--mesh-axial", type=int_arg(2, 1000), default=None, help="override mesh.axial, [2, 1000]")
    p.add_argument("--mesh-radial", type=int_arg(1, 100), default=None, help="override mesh.radial, [1, 100]")
    p.add_argument("--basis", type=Path, default=None,
                   help="pad modal basis NetCDF (the pipeline's results/modal/{bearing}.nc) instead of "
                        "building it (flexible pads)")
    p.add_argument("--thermal-influence", type=Path, default=None,
                   help="pad thermal influence map NetCDF (the pipeline's results/thermal/{bearing}.nc), "
                        "ethd only: spares the pad's elastic factorisation")
    p.add_argument("--no-cache", action="store_true",
                   help="neither read nor write the user cache of pad data (the pad modal basis and "
                        "the energy mesh's pad distortion map), kept in $XDG_CACHE_HOME/tpjb "
                        "(default ~/.cache/tpjb)")


def solver_setup(args: argparse.Namespace) -> tuple[Any, dict[str, Any], dict[str, Any]]:
    """The bearing (mesh overrides applied), the solver options and the extra inputs (pad basis,
    thermal influence map) of :func:`add_solver_options`' arguments; bad input is a ConfigError."""
    from tpjb import cache
    from tpjb.config import load_bearing

    cache.enable(not args.no_cache)
    bearing = load_bearing(args.bearing, mesh=mesh_override(args))
    options = solver_options(args)
    extra: dict[str, Any] = {}
    if args.thermal_influence is not None and args.physics != "ethd":
        raise ConfigError("--thermal-influence", str(args.thermal_influence), "only used with --physics ethd")
    if args.basis is not None:
        from tpjb.database import pad_basis

        extra["basis"] = read_pipeline_file(args.basis, "--basis",
                                            lambda f: pad_basis(f, bearing, options["modes_per_pad"]),
                                            "pad modal basis (NetCDF)")
    if args.thermal_influence is not None:
        from tpjb.database import thermal_influence

        extra["thermal_influence"] = read_pipeline_file(args.thermal_influence, "--thermal-influence",
                                                        lambda f: thermal_influence(f, bearing),
                                                        "thermal influence map (NetCDF)")
    return bearing, options, extra


def mesh_override(args: argparse.Namespace) -> dict[str, int] | None:
    """The ``--mesh-*`` overrides as a ``mesh`` mapping (``None`` when none is given)."""
    mesh = {k: v for k, v in (("circumferential", args.mesh_circumferential),
                              ("axial", args.mesh_axial), ("radial", args.mesh_radial)) if v is not None}
    return mesh or None


def solver_options(args: argparse.Namespace) -> dict[str, Any]:
    """``physics``, ``viscosity_pa_s``, ``modes_per_pad`` (default 2 for ethd, else 1), ``cavitation``."""
    return {"physics": args.physics, "viscosity_pa_s": args.viscosity_pa_s,
            "modes_per_pad": (args.modes_per_pad if args.modes_per_pad is not None
                              else 2 if args.physics == "ethd" else 1),
            "cavitation": args.cavitation}


def _num(value: Any, fmt: str, scale: float = 1.0, unit: str = "") -> str:
    """``value * scale`` formatted, or ``n/a`` where the result has none (``None``, a failed point)."""
    if value is None:
        return "n/a"
    return f"{value * scale:{fmt}}{unit}"


def _pair_rows(M: Any, scale: float) -> str:
    if not M:
        return "n/a"
    return "  ".join(f"{name} {_num(M[i][j], '.3f', scale)}"
                     for name, (i, j) in (("xx", (0, 0)), ("xy", (0, 1)), ("yx", (1, 0)), ("yy", (1, 1))))


def summary_table(d: dict[str, Any]) -> str:
    """A few lines a person reads: position, film, temperatures, power, flows, coefficients, warnings.

    Works for a result that did not converge too (its missing values print as ``n/a``).
    """
    g = d.get
    tilts = g("pad_tilt_rad") or []
    rows = [
        ("converged", f"{g('converged')} ({g('iterations')} iterations: {g('message')})"),
        ("speed / load", f"{_num(g('speed_rpm'), '.0f')} rpm / {_num(g('load_n'), '.0f')} N at "
                         f"{_num(g('load_angle_deg'), '.0f')} deg, P_inj {_num(g('p_inj_bar'), '.1f')} bar"),
        ("eccentricity", f"{_num(g('eccentricity_ratio'), '.4f')}  attitude "
                         f"{_num(g('attitude_angle_deg'), '.2f', unit=' deg')}"),
        ("h_min / p_max", f"{_num(g('h_min_m'), '.2f', 1e6, ' um')} / "
                          f"{_num(g('p_max_pa'), '.3f', 1e-6, ' MPa')}"),
        ("T_max / T_mean", f"{_num(g('T_max_c'), '.1f', unit=' degC')} / "
                           f"{_num(g('T_mean_c'), '.1f', unit=' degC')} (film)"),
        ("T_pad_max", _num(g("T_pad_max_c"), ".1f", unit=" degC")),
        ("power loss", _num(g("power_loss_w"), ".0f", unit=" W")),
        ("flows", f"side {_num(g('flow_side_m3_s'), '.3f', 6e4)} L/min, "
                  f"injected {_num(g('flow_injected_m3_s'), '.3f', 6e4)} L/min"),
        ("pad tilts", (" ".join(_num(t, ".4f", 1e3) for t in tilts) + " mrad") if tilts else "n/a"),
        ("K_red [MN/m]", _pair_rows(g("K_reduced_n_m"), 1e-6)),
        ("C_red [kN s/m]", _pair_rows(g("C_reduced_n_s_m"), 1e-3)),
        ("wall time", _num(g("wall_time_s"), ".3f", unit=" s")),
    ]
    warned = g("warnings") or []
    rows += [("warnings", one_line(str(w))) for w in warned] or [("warnings", "none")]
    w = max(len(k) for k, _ in rows)
    return "\n".join(f"{k:<{w}}  {v}" for k, v in rows)
