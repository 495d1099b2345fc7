"""Rotor file (docs/contracts.md) → validated frozen dataclasses in SI.

Keys and units (converted here, once)::

    name: str                                  # optional
    materials: {NAME: {youngs_modulus_gpa, shear_modulus_gpa, density_kg_m3}}
    shear_coefficient: cowper | hutchinson     # optional, default cowper
    damping_ratio: 0.001                       # optional, Rayleigh ζ on the first two free–free modes
    shaft:  [{node, length_mm, outer_diameter_mm, inner_diameter_mm, material}]
    disks:  [{node, mass_kg, polar_inertia_kg_m2, diametral_inertia_kg_m2, name}]
    bearings: [{node, file: ../bearings/X.yaml, [name, kind, physics, viscosity_pa_s,
                 modes_per_pad, cavitation]}
               | {node, database: ../../results/database/X.nc, [name, kind]}
               | {node, kxx, kxy, kyx, kyy, cxx, cxy, cyx, cyy, [speeds_rpm, name, kind]}]
    unbalance: [{node, magnitude_g_mm, phase_deg, name}]
    speed_range_rpm: [min, max]                # operating range; max = maximum continuous speed
    probe_node: N                              # optional default probe of ``tpjb rotor unbalance``

``node`` of a shaft entry is the element's left node; entries sharing a node are concentric
layers; nodes are numbered from the first shaft node. Coefficients are N/m and N s/m, each a
number or a list paired with ``speeds_rpm``. ``kind`` is ``bearing`` (takes static load; default)
or ``seal`` (a linear support that takes none). Several unbalance entries with the same name form
one case. Relative ``file`` and ``database`` paths are relative to the rotor file. ``database`` is a
coefficient database or a surrogate file (told apart by its ``kind`` attribute): the bearing's
coefficients are then interpolated from it at each speed and injection pressure, not solved.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from tpjb.config import ranges
from tpjb.config.errors import ConfigError, check_keys, check_number, choice, integer, number
from tpjb.config.yamlfile import read_yaml
from tpjb.rotor.bearings import ConstantBearing, SolvedBearing, Support, TabulatedBearing
from tpjb.rotor.model import Disk, Rotor, ShaftLayer
from tpjb.rotor.unbalance import G_MM, Unbalance
from tpjb.units import GPA, MM

COEFS = ("kxx", "kxy", "kyx", "kyy", "cxx", "cxy", "cyx", "cyy")
SOLVE_KEYS = ("physics", "viscosity_pa_s", "modes_per_pad", "cavitation")


@dataclass(frozen=True)
class BearingSpec:
    """A support of the rotor file.

    Attributes
    ----------
    node : rotor node
    name : label
    kind : ``"bearing"`` (carries static load) or ``"seal"``
    file : resolved bearing file path, or None for the coefficient form
    database : resolved coefficient database or surrogate file path, or None
    speeds_rpm : table speeds, or None for constant coefficients
    K, C : (2, 2) or (n, 2, 2) [N/m], [N s/m]; None with ``file``
    solve : solver options from the file (physics, viscosity_pa_s, modes_per_pad, cavitation)
    """

    node: int
    name: str
    kind: str = "bearing"
    file: Path | None = None
    database: Path | None = None
    speeds_rpm: tuple[float, ...] | None = None
    K: np.ndarray | None = None
    C: np.ndarray | None = None
    solve: dict[str, Any] = field(default_factory=dict)


@dataclass(frozen=True)
class RotorFile:
    """A validated rotor file.

    Attributes
    ----------
    name : label
    rotor : shaft and disks (SI)
    bearings : supports
    unbalance : all unbalance entries (kg m, rad)
    speed_range_rpm : (minimum operating, maximum continuous) [rpm]
    damping_ratio : Rayleigh ζ
    probe_node : default probe node or None
    source : the file read
    """

    name: str
    rotor: Rotor
    bearings: tuple[BearingSpec, ...]
    unbalance: tuple[Unbalance, ...]
    speed_range_rpm: tuple[float, float]
    damping_ratio: float = 0.001
    probe_node: int | None = None
    source: str | None = None

    def case(self, name: str) -> tuple[Unbalance, ...]:
        """The unbalances of the case ``name`` (``"all"``: every entry)."""
        if name == "all":
            return self.unbalance
        sel = tuple(u for u in self.unbalance if u.name == name)
        if not sel:
            names = sorted({u.name for u in self.unbalance})
            raise ConfigError("--case", name, f"no unbalance of that name; cases are {names} or 'all'",
                              source=self.source)
        return sel

    def supports(self, bearing_loader: Any = None, **solve_options: Any) -> list[Support]:
        """Support models for :class:`tpjb.rotor.RotorSystem`.

        File bearings become :class:`~tpjb.rotor.bearings.SolvedBearing` (the bearing file is read
        with ``bearing_loader``, default ``tpjb.config.load_bearing``); ``solve_options`` not None
        override the file's solver options. ``database`` bearings interpolate their file
        (:func:`tpjb.rotor.sources.model_from_file`; each file read once).
        """
        out = []
        stored: dict[Path, Any] = {}
        for i, b in enumerate(self.bearings):
            if b.database is not None:
                from tpjb.rotor.sources import model_from_file

                if b.database not in stored:
                    try:
                        stored[b.database] = model_from_file(b.database)
                    except (OSError, ValueError) as err:
                        raise ConfigError(f"bearings[{i}].database", str(b.database),
                                          str(err).splitlines()[0], source=self.source) from None
                model: Any = stored[b.database]
            elif b.file is not None:
                if bearing_loader is None:
                    from tpjb.config.bearing import load_bearing as bearing_loader
                opts = dict(b.solve)
                opts.update({k: v for k, v in solve_options.items() if v is not None})
                model = SolvedBearing(bearing_loader(b.file), **opts)
            elif b.speeds_rpm is None:
                model = ConstantBearing(b.K, b.C)
            else:
                model = TabulatedBearing(np.asarray(b.speeds_rpm), b.K, b.C)
            out.append(Support(node=b.node, model=model, name=b.name, carries_load=b.kind == "bearing"))
        return out


def load_rotor(path: str | Path) -> RotorFile:
    """Read and validate a rotor file (FileNotFoundError if absent, ConfigError if invalid)."""
    path = Path(path)
    data = read_yaml(path, "rotor")
    try:
        return rotor_from_dict(data, base=path.parent, source=str(path))
    except ConfigError as err:
        raise ConfigError(err.field, err.value, err.allowed, source=str(path)) from None


def rotor_from_dict(data: Any, base: Path | None = None, source: str | None = None) -> RotorFile:
    """Validate a parsed rotor file; ``base`` resolves relative bearing file paths."""
    data = _yaml11_floats(data)
    check_keys(data, "", ["materials", "shaft", "bearings", "speed_range_rpm"],
               ["name", "description", "shear_coefficient", "disks", "unbalance", "damping_ratio",
                "probe_node"])
    materials = _materials(data["materials"])
    shear = choice(data, "shear_coefficient", "", ["cowper", "hutchinson"], default="cowper")
    layers = _shaft(data["shaft"], materials)
    first = min(la.node for la in layers)
    last = max(la.node for la in layers) + 1

    def on_shaft(d: Any, key: str, prefix: str) -> int:
        n = integer(d, key, prefix, lo=-1_000_000, hi=1_000_000)
        if not first <= n <= last:
            raise ConfigError(f"{prefix}.{key}", n, f"must be a shaft node, {first}…{last}")
        return n

    disks = []
    for i, d in enumerate(_list(data.get("disks", []), "disks")):
        p = f"disks[{i}]"
        check_keys(d, p, ["node", "mass_kg"], ["polar_inertia_kg_m2", "diametral_inertia_kg_m2", "name"])
        disks.append(Disk(node=on_shaft(d, "node", p), mass=number(d, "mass_kg", p, lo=0.0, hi=1e7),
                          polar_inertia=number(d, "polar_inertia_kg_m2", p, lo=0.0, hi=1e7, default=0.0),
                          diametral_inertia=number(d, "diametral_inertia_kg_m2", p, lo=0.0, hi=1e7,
                                                   default=0.0),
                          name=str(d.get("name", ""))))
    rotor = Rotor(layers=tuple(layers), disks=tuple(disks), shear_coefficient=shear)

    bearings = []
    for i, d in enumerate(_list(data["bearings"], "bearings")):
        bearings.append(_bearing(d, f"bearings[{i}]", on_shaft, base))
    if sum(b.kind == "bearing" for b in bearings) < 2 or len({b.node for b in bearings
                                                               if b.kind == "bearing"}) < 2:
        raise ConfigError("bearings", [b.node for b in bearings],
                          "need at least two load-carrying bearings (kind: bearing) at different nodes")

    unb = []
    for i, d in enumerate(_list(data.get("unbalance", []), "unbalance")):
        p = f"unbalance[{i}]"
        check_keys(d, p, ["node", "magnitude_g_mm"], ["phase_deg", "name"])
        unb.append(Unbalance(node=on_shaft(d, "node", p),
                             magnitude=number(d, "magnitude_g_mm", p, lo=0.0, hi=1e9) * G_MM,
                             phase=np.radians(number(d, "phase_deg", p, lo=ranges.ANGLE_DEG[0],
                                                     hi=ranges.ANGLE_DEG[1], default=0.0)),
                             name=str(d.get("name", f"unbalance{i + 1}"))))

    sr = data["speed_range_rpm"]
    if not isinstance(sr, Sequence) or isinstance(sr, str) or len(sr) != 2:
        raise ConfigError("speed_range_rpm", sr, "must be [min, max] in rpm")
    lo = check_number(sr[0], "speed_range_rpm[0]", lo=0.0, hi=ranges.SPEED_RPM[1], lo_open=True)
    hi = check_number(sr[1], "speed_range_rpm[1]", lo=0.0, hi=ranges.SPEED_RPM[1], lo_open=True)
    if hi < lo:
        raise ConfigError("speed_range_rpm", sr, "max must not be below min")
    probe = on_shaft(data, "probe_node", "") if "probe_node" in data else None
    return RotorFile(name=str(data.get("name", "")), rotor=rotor, bearings=tuple(bearings),
                     unbalance=tuple(unb), speed_range_rpm=(lo, hi),
                     damping_ratio=number(data, "damping_ratio", "", lo=0.0, hi=1.0, lo_open=True,
                                          hi_open=True, default=0.001),
                     probe_node=probe, source=source)


_FLOAT = re.compile(r"^[-+]?(\d+\.?\d*|\.\d+)[eE][-+]?\d+$")


def _yaml11_floats(x: Any) -> Any:
    """PyYAML (YAML 1.1) reads ``1.0e5`` or ``5e7`` as strings; take such strings as numbers."""
    if isinstance(x, dict):
        return {k: _yaml11_floats(v) for k, v in x.items()}
    if isinstance(x, list):
        return [_yaml11_floats(v) for v in x]
    if isinstance(x, str) and _FLOAT.match(x.strip()):
        return float(x)
    return x


def _list(v: Any, field_: str) -> list:
    if not isinstance(v, list):
        raise ConfigError(field_, v, "must be a list")
    return v


def _materials(d: Any) -> dict[str, tuple[float, float, float]]:
    if not isinstance(d, dict) or not d:
        raise ConfigError("materials", d, "must be a non-empty mapping NAME: {youngs_modulus_gpa, "
                          "shear_modulus_gpa, density_kg_m3}")
    out = {}
    for name, m in d.items():
        p = f"materials.{name}"
        check_keys(m, p, ["youngs_modulus_gpa", "shear_modulus_gpa", "density_kg_m3"])
        E = number(m, "youngs_modulus_gpa", p, lo=0.0, hi=2000.0, lo_open=True) * GPA
        G = number(m, "shear_modulus_gpa", p, lo=0.0, hi=2000.0, lo_open=True) * GPA
        nu = E / (2 * G) - 1
        if not -1.0 < nu < 0.5:
            raise ConfigError(f"{p}.shear_modulus_gpa", m["shear_modulus_gpa"],
                              f"gives Poisson's ratio E/(2G) − 1 = {nu:.3f}; must lie in (−1, 0.5), "
                              "i.e. G > E/3 (steel: G ≈ E/2.6)")
        out[str(name)] = (E, G, number(m, "density_kg_m3", p, lo=0.0, hi=30_000.0, lo_open=True))
    return out


def _shaft(v: Any, materials: dict[str, tuple[float, float, float]]) -> list[ShaftLayer]:
    layers = []
    for i, d in enumerate(_list(v, "shaft")):
        p = f"shaft[{i}]"
        check_keys(d, p, ["node", "length_mm", "outer_diameter_mm", "material"], ["inner_diameter_mm"])
        node = integer(d, "node", p, lo=0, hi=100_000)
        L = number(d, "length_mm", p, lo=0.0, hi=100_000.0, lo_open=True) * MM
        do = number(d, "outer_diameter_mm", p, lo=0.0, hi=100_000.0, lo_open=True) * MM
        di = number(d, "inner_diameter_mm", p, lo=0.0, hi=100_000.0, default=0.0) * MM
        if di >= do:
            raise ConfigError(f"{p}.inner_diameter_mm", d["inner_diameter_mm"],
                              f"must be smaller than outer_diameter_mm = {d['outer_diameter_mm']}")
        mat = d["material"]
        if mat not in materials:
            raise ConfigError(f"{p}.material", mat, f"unknown material; defined: {sorted(materials)}")
        E, G, rho = materials[mat]
        layers.append(ShaftLayer(node=node, length=L, outer_diameter=do, inner_diameter=di,
                                 youngs_modulus=E, shear_modulus=G, density=rho, material=str(mat)))
    if not layers:
        raise ConfigError("shaft", v, "needs at least one element")
    nodes = sorted({la.node for la in layers})
    missing = sorted(set(range(nodes[0], nodes[-1] + 1)) - set(nodes))
    if missing:
        raise ConfigError("shaft", f"left nodes {nodes[0]}…{nodes[-1]}",
                          f"elements missing for left nodes {missing}; nodes must be consecutive")
    for i, la in enumerate(layers):
        first = next(x for x in layers if x.node == la.node)
        if la.length != first.length:
            raise ConfigError(f"shaft[{i}].length_mm", la.length / MM,
                              f"layers of node {la.node} must share one length ({first.length / MM:g} mm)")
    return layers


def _bearing(d: Any, p: str, on_shaft: Any, base: Path | None) -> BearingSpec:
    if isinstance(d, dict) and "database" in d:
        check_keys(d, p, ["node", "database"], ["name", "kind"])
        node = on_shaft(d, "node", p)
        f = Path(str(d["database"]))
        if not f.is_absolute() and base is not None:
            f = base / f
        if not f.is_file():
            raise ConfigError(f"{p}.database", d["database"],
                              f"coefficient database or surrogate file not found (looked for {f})")
        return BearingSpec(node=node, name=str(d.get("name", f"bearing@{node}")),
                           kind=choice(d, "kind", p, ["bearing", "seal"], default="bearing"), database=f)
    if isinstance(d, dict) and "file" in d:
        check_keys(d, p, ["node", "file"], ["name", "kind", *SOLVE_KEYS])
        node = on_shaft(d, "node", p)
        f = Path(str(d["file"]))
        if not f.is_absolute() and base is not None:
            f = base / f
        if not f.is_file():
            raise ConfigError(f"{p}.file", d["file"], f"bearing file not found (looked for {f})")
        solve: dict[str, Any] = {}
        if "physics" in d:
            solve["physics"] = choice(d, "physics", p, ["isothermal", "thd", "ethd"])
        if "viscosity_pa_s" in d:
            solve["viscosity_pa_s"] = number(d, "viscosity_pa_s", p, lo=0.0, hi=ranges.VISCOSITY_PA_S[1],
                                             lo_open=True)
        if "modes_per_pad" in d:
            solve["modes_per_pad"] = integer(d, "modes_per_pad", p, lo=ranges.MODES_PER_PAD[0],
                                             hi=ranges.MODES_PER_PAD[1])
        if "cavitation" in d:
            solve["cavitation"] = choice(d, "cavitation", p, ["gumbel", "reynolds"])
        return BearingSpec(node=node, name=str(d.get("name", f"bearing@{node}")),
                           kind=choice(d, "kind", p, ["bearing", "seal"], default="bearing"),
                           file=f, solve=solve)
    check_keys(d, p, ["node", *COEFS], ["speeds_rpm", "name", "kind"])
    node = on_shaft(d, "node", p)
    speeds = None
    if "speeds_rpm" in d:
        sp = _list(d["speeds_rpm"], f"{p}.speeds_rpm")
        if len(sp) > ranges.MAX_SPEEDS:
            raise ConfigError(f"{p}.speeds_rpm", sp, f"at most {ranges.MAX_SPEEDS} speeds")
        speeds = tuple(check_number(s, f"{p}.speeds_rpm[{j}]", lo=0.0, hi=ranges.SPEED_RPM[1])
                       for j, s in enumerate(sp))
        if len(speeds) < 1 or any(b <= a for a, b in zip(speeds, speeds[1:], strict=False)):
            raise ConfigError(f"{p}.speeds_rpm", sp, "must be a non-empty, strictly ascending list")
    vals = {}
    for k in COEFS:
        v = d[k]
        bound = ranges.STIFFNESS_N_M if k[0] == "k" else ranges.DAMPING_N_S_M
        if isinstance(v, list):
            if speeds is None or len(v) != len(speeds):
                raise ConfigError(f"{p}.{k}", v, "a list needs speeds_rpm of the same length"
                                  + ("" if speeds is None else f" ({len(speeds)})"))
            vals[k] = np.array([check_number(x, f"{p}.{k}[{j}]", lo=-bound, hi=bound)
                                for j, x in enumerate(v)])
        else:
            x = check_number(v, f"{p}.{k}", lo=-bound, hi=bound)
            vals[k] = np.full(len(speeds), x) if speeds is not None else np.array(x)
    K = np.stack([np.stack([vals["kxx"], vals["kxy"]], -1), np.stack([vals["kyx"], vals["kyy"]], -1)], -2)
    C = np.stack([np.stack([vals["cxx"], vals["cxy"]], -1), np.stack([vals["cyx"], vals["cyy"]], -1)], -2)
    return BearingSpec(node=node, name=str(d.get("name", f"support@{node}")),
                       kind=choice(d, "kind", p, ["bearing", "seal"], default="bearing"),
                       speeds_rpm=speeds, K=K, C=C)
