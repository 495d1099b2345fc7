"""``tpjb check FILE``: validate a bearing or rotor file and print what it describes.

The kind of file is told by its keys (a rotor file has ``shaft``, a bearing file ``pads``); the file
is then read by the same loader the solvers use (:func:`tpjb.config.load_bearing`,
:func:`tpjb.config.load_rotor`), so a file that passes here is accepted by ``tpjb solve`` and
``tpjb rotor``. ``--plot OUT.png`` draws its geometry (:mod:`tpjb.plots.geometry`).
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path
from typing import Any

from tpjb.cli.boundary import check_output, number_arg, parse_list
from tpjb.config import ranges
from tpjb.config.errors import ConfigError
from tpjb.plots import save_figure


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("check", help="validate a bearing or rotor file and summarise it",
                       description="Validate a bearing file or a rotor file (told apart by their keys) "
                                   "and print a summary: geometry, clearances, preload, oil and mesh for a "
                                   "bearing (and its Sommerfeld number range with --speeds-rpm and "
                                   "--load-n); mass, length, nodes, bearing and disk positions, unbalance "
                                   "cases and speed range for a rotor.")
    p.add_argument("file", type=Path, help="bearing or rotor file (YAML)")
    p.add_argument("--speeds-rpm", default=None,
                   help="speed range for the bearing's Sommerfeld number, a:b [rpm] (or a list a,b,c or "
                        "start:stop:step), in (0, 2e5]; default for a rotor file: its speed_range_rpm")
    p.add_argument("--load-n", type=number_arg(0.0, ranges.LOAD_N[1], lo_open=True), default=None,
                   help="static load on the bearing for the Sommerfeld number [N], (0, 1e8]")
    p.add_argument("--plot", type=Path, default=None,
                   help="also draw the geometry to this image file (format from the suffix, e.g. .png)")
    p.set_defaults(func=run)


def speeds_arg(text: str) -> list[float]:
    """``a:b`` (a range: its two ends) or what :func:`~tpjb.cli.boundary.parse_list` takes [rpm]."""
    if text.count(":") == 1:
        try:
            lo, hi = (float(x) for x in text.split(":"))
        except ValueError:
            raise ConfigError("--speeds-rpm", text, "give a:b in rpm (two numbers)") from None
        if not hi >= lo:
            raise ConfigError("--speeds-rpm", text, "needs b ≥ a")
        text = f"{lo!r},{hi!r}"
    return parse_list(text, "--speeds-rpm", lo=ranges.SPEED_RPM[0], hi=ranges.SPEED_RPM[1],
                      max_count=10_000, unit="rpm")


def file_kind(path: Path) -> str:
    """``"rotor"`` or ``"bearing"``, from the file's top-level keys (ConfigError if neither)."""
    from tpjb.config.yamlfile import read_yaml

    data = read_yaml(path, "model")
    if isinstance(data, dict):
        if "shaft" in data:
            return "rotor"
        if "pads" in data or "journal_radius_mm" in data:
            return "bearing"
    keys = sorted(map(str, data)) if isinstance(data, dict) else type(data).__name__
    raise ConfigError("<file>", keys, "neither a bearing file (has 'pads') nor a rotor file (has 'shaft')",
                      source=str(path))


def run(args: argparse.Namespace) -> int:
    from tpjb.config import load_bearing, load_rotor

    check_output(args.plot, "--plot")
    speeds = speeds_arg(args.speeds_rpm) if args.speeds_rpm is not None else None
    if file_kind(args.file) == "bearing":
        bearing = load_bearing(args.file)
        print(bearing_summary(bearing, speeds, args.load_n))
        if args.plot is not None:
            from tpjb.plots.geometry import bearing_figure

            save_figure(bearing_figure(bearing), args.plot)
    else:
        model = load_rotor(args.file)
        print(rotor_summary(model))
        if args.plot is not None:
            from tpjb.plots.geometry import rotor_figure

            save_figure(rotor_figure(model), args.plot)
    if args.plot is not None:
        print(f"geometry plot: {args.plot}", file=sys.stderr)
    return 0


def sommerfeld(viscosity: float, speed_rpm: float, width: float, radius: float, clearance: float,
               load: float) -> float:
    """S = (μ N L D / W) (R / C)², N in rev/s [-] (μ [Pa s], L, R, C [m], W [N])."""
    return viscosity * (speed_rpm / 60.0) * width * 2 * radius / load * (radius / clearance) ** 2


def sommerfeld_range(b: Any, speeds_rpm: Any, load: float) -> tuple[float, float]:
    """S at the slowest and fastest of ``speeds_rpm`` for bearing ``b`` under ``load`` [N], μ at supply."""
    mu = float(b.oil.viscosity(b.oil.supply_temperature_c))
    lo, hi = (sommerfeld(mu, s, b.pads.width, b.journal_radius, b.assembled_clearance, load)
              for s in (min(speeds_rpm), max(speeds_rpm)))
    return lo, hi


def _table(title: str, rows: list[tuple[str, str]]) -> str:
    w = max(len(k) for k, _ in rows)
    return "\n".join([title, *(f"  {k:<{w}}  {v}" for k, v in rows)])


def bearing_summary(b: Any, speeds_rpm: list[float] | None, load_n: float | None) -> str:
    """Human summary of a validated :class:`~tpjb.config.bearing.Bearing` (SI inside, mm/um/deg out)."""
    p, oil = b.pads, b.oil
    mu = float(oil.viscosity(oil.supply_temperature_c))
    rows = [
        ("pads", f"{p.count} {p.type}, arc {math.degrees(p.arc):.1f} deg, pivots at "
                 + ", ".join(f"{math.degrees(a):.0f}" for a in p.pivot_angles) + " deg"
                 + (f", offset {p.offset:.3f}" if p.type == "tilting" else "")),
        ("journal", f"R {b.journal_radius * 1e3:.3f} mm (D {2 * b.journal_radius * 1e3:.3f} mm), "
                    f"rotation {b.rotation}"),
        ("clearances", f"C_b {b.assembled_clearance * 1e6:.1f} um, C_p {b.pad_clearance * 1e6:.1f} um, "
                       f"preload m = 1 - C_b/C_p = {b.preload:.3f}"),
        ("pad", f"width L {p.width * 1e3:.2f} mm, thickness {p.thickness * 1e3:.3f} mm, "
                f"L/D = {p.width / (2 * b.journal_radius):.3f}"),
        ("oil", f"{mu:.4g} Pa s at the supply temperature {oil.supply_temperature_c:g} degC "
                f"(beta {oil.beta:.4f} 1/K), density {oil.density:g} kg/m3, supply "
                f"{oil.supply_flow * 6e4:.2f} L/min"),
    ]
    inj = b.injection
    if inj is None or inj.holes_per_pad == 0:
        rows.append(("injection", "none"))
    else:
        where = "; ".join(f"{f:.3f} of the arc from the leading edge, z {z * 1e3:+.1f} mm"
                          for f, z in inj.positions[: inj.holes_per_pad])
        rows.append(("injection", f"{inj.holes_per_pad} hole(s) per pad, d {inj.diameter * 1e3:g} mm, "
                                  f"l {inj.length * 1e3:g} mm, at {where}"))
    m = b.mesh
    rows.append(("mesh", f"{m.circumferential} x {m.axial} film elements per pad, {m.radial} through "
                         f"the pad, half symmetry {'on' if m.half_symmetry else 'off'}"))
    rows.append(("Sommerfeld", _sommerfeld_text(b, speeds_rpm, load_n)))
    return _table(f"bearing {b.name} ({b.source or ''}): valid", rows)


def _sommerfeld_text(b: Any, speeds_rpm: list[float] | None, load_n: float | None) -> str:
    if speeds_rpm is None or load_n is None:
        return ("S = (mu N L D / W)(R/C_b)^2 needs --speeds-rpm a:b and --load-n W (a bearing file has "
                "neither)")
    lo, hi = sommerfeld_range(b, speeds_rpm, load_n)
    return (f"S = {lo:.4g} ... {hi:.4g} for {min(speeds_rpm):g} ... {max(speeds_rpm):g} rpm at W = "
            f"{load_n:g} N (mu at the supply temperature, C_b; S grows with speed)")


def _static_loads(f: Any) -> dict[int, float]:
    """Vertical load of each load-carrying support under the rotor's weight (rigid pins) [N], by node."""
    from tpjb.rotor.statics import bearing_reactions

    nodes = [b.node for b in f.bearings if b.kind == "bearing"]
    if len(set(nodes)) < 2:
        return {}
    st = bearing_reactions(f.rotor, nodes)
    return {int(n): float(w) for n, w in zip(st.nodes, st.loads_n, strict=True)}


def _rotor_sommerfeld(path: Path, speed_range_rpm: tuple[float, float], load: float) -> str:
    from tpjb.config import load_bearing

    lo, hi = sommerfeld_range(load_bearing(path), speed_range_rpm, load)
    return (f"S = {lo:.4g} ... {hi:.4g} over the speed range at the static load (mu at the supply "
            f"temperature, C_b)")


def rotor_summary(f: Any) -> str:
    """Human summary of a validated :class:`~tpjb.config.rotor.RotorFile`."""
    r = f.rotor
    z = r.positions

    def at(node: int) -> str:
        return f"node {node} (z {z[r.index(node)] * 1e3:.1f} mm)"

    disk_mass = sum(d.mass for d in r.disks)
    rows = [
        ("mass", f"{r.mass:.2f} kg (shaft {r.shaft_mass:.2f} kg + disks {disk_mass:.2f} kg)"),
        ("length", f"{z[-1] * 1e3:.1f} mm, {r.n_nodes} nodes ({r.nodes[0]}...{r.nodes[-1]}), "
                   f"{r.n_nodes - 1} elements, {len(r.layers)} shaft layers"),
        ("speed range", f"{f.speed_range_rpm[0]:g} ... {f.speed_range_rpm[1]:g} rpm"),
    ]
    loads = _static_loads(f)
    for b in f.bearings:
        what = (f"file {b.file}" if b.file is not None else "constant coefficients" if b.speeds_rpm is None
                else f"coefficients at {len(b.speeds_rpm)} speeds")
        load = f", static load {loads[b.node]:.1f} N" if b.node in loads else ""
        rows.append((f"{b.kind} {b.name}", f"{at(b.node)}, {what}{load}"))
        if b.file is not None and b.node in loads and loads[b.node] > 0:
            rows.append((f"Sommerfeld {b.name}", _rotor_sommerfeld(b.file, f.speed_range_rpm, loads[b.node])))
    for d in r.disks:
        rows.append((f"disk {d.name or d.node}", f"{at(d.node)}, {d.mass:g} kg, Ip {d.polar_inertia:.4g}, "
                                                  f"Id {d.diametral_inertia:.4g} kg m2"))
    cases: dict[str, list[str]] = {}
    for u in f.unbalance:
        cases.setdefault(u.name, []).append(
            f"{u.magnitude * 1e6:g} g mm at {at(u.node)}, phase {math.degrees(u.phase):g} deg")
    for name, items in cases.items():
        rows.append((f"unbalance {name}", "; ".join(items)))
    if not cases:
        rows.append(("unbalance", "none"))
    if f.probe_node is not None:
        rows.append(("probe", at(f.probe_node)))
    return _table(f"rotor {f.name} ({f.source or ''}): valid", rows)
