"""Bearing file (docs/contracts.md) → validated frozen dataclasses in SI.

Units are converted here, once: ``*_mm`` → m, ``*_um`` → m, ``*_deg`` → rad, ``*_gpa`` → Pa,
temperatures stay in °C where the key says ``_c`` (only temperature *differences* enter the
physics, except the viscosity law which is written in °C).

Geometry (docs/conventions.md): pad k spans θ_p,k − γ α0 … θ_p,k + (1 − γ) α0 for tilting pads
(θ_p the pivot angle, γ the offset) and θ_c,k ± α0/2 for fixed pads (θ_c the pad centre line).
Pad clearance C_p = R_s − R, assembled clearance C_b, preload m = 1 − C_b/C_p ∈ [0, 1).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from functools import cached_property
from pathlib import Path
from typing import Any

import numpy as np

from tpjb.config.errors import ConfigError, check_keys, check_number, choice, integer, number
from tpjb.config.ranges import EXTRAPOLATION_K, TEMPERATURE_C
from tpjb.config.yamlfile import read_yaml
from tpjb.film.injection import InjectionState, PadInjection
from tpjb.film.viscosity import ViscosityLaw, viscosity_law
from tpjb.units import GPA, MM, MPA, UM


@dataclass(frozen=True)
class Pads:
    """Pad set. Angles in rad, lengths in m."""

    type: str                      # "tilting" | "fixed"
    count: int
    arc: float                     # α0 [rad]
    pivot_angles: tuple[float, ...]  # θ_p (tilting) or pad centre line (fixed) [rad], from +x, ccw
    offset: float                  # γ, fraction of the arc from the leading edge to the pivot
    pad_radius: float              # R_s [m]
    thickness: float               # Δs [m]
    width: float                   # L [m]
    pivot_stiffness: float = 0.0   # rotational stiffness of the pivot [N m/rad]; 0 = frictionless line


@dataclass(frozen=True)
class PadMaterial:
    youngs_modulus: float          # [Pa]
    poisson_ratio: float
    density: float                 # [kg/m³]
    conductivity: float            # [W/(m K)]
    expansion: float               # [1/K]


@dataclass(frozen=True)
class Oil:
    viscosity_points: tuple[tuple[float, float], ...]   # ((T [°C], μ [Pa s]), ...)
    density: float                 # [kg/m³]
    specific_heat: float           # [J/(kg K)]
    conductivity: float            # [W/(m K)]
    supply_temperature_c: float    # [°C]
    supply_flow: float             # [m³/s] per bearing
    extrapolation_margin_k: float = EXTRAPOLATION_K   # supply/injection temperatures allowed beyond the
    #   viscosity data [K] (oil.allow_extrapolation_k)

    @cached_property
    def law(self) -> ViscosityLaw:
        """The viscosity–temperature law μ = μ* exp(−β (T − T*)) through (or fitted by least squares
        in ln μ to) the bearing file's points (:func:`tpjb.film.viscosity.viscosity_law`)."""
        return viscosity_law(self.viscosity_points, "oil.viscosity_points")

    @property
    def beta(self) -> float:
        """Temperature coefficient β of μ = μ* exp(−β (T − T*)) [1/K] (:attr:`law`)."""
        return self.law.beta

    def viscosity(self, temperature_c: float | np.ndarray) -> np.ndarray:
        """μ(T) [Pa s] at ``temperature_c`` [°C] by the oil's law (paper eq. 5; :attr:`law`)."""
        return self.law(temperature_c)


@dataclass(frozen=True)
class InjectionHoles:
    """The bearing file's ``injection:`` block: the holes of every pad (SI)."""

    holes_per_pad: int
    diameter: float                # d0 [m]
    length: float                  # l0 [m]
    positions: tuple[tuple[float, float], ...]   # (fraction of arc from leading edge, axial offset [m])
    temperature_c: float | None = None           # T_inj [°C]; None = oil supply temperature


@dataclass(frozen=True)
class MeshSpec:
    circumferential: int
    axial: int
    radial: int
    half_symmetry: bool


# thermal.inflow_streams → tpjb.film.energy.EnergyOptions.two_stream (docs/theory/energy.md §4)
INFLOW_STREAMS = {"two": True, "one": False, "two_where_entering": "inflow"}


@dataclass(frozen=True)
class Thermal:
    """Thermal options (not in the paper's table; documented assumptions)."""

    reference_temperature_c: float | None = None   # T_ref of thermal growth; None = supply temperature
    shaft_expansion: float = 1.2e-5                # α_shaft [1/K]
    mixing: str = "supply"                         # "supply" | "carry_over"
    hot_oil_carry_over: float = 0.8                # λ for mixing = carry_over
    film_walls: str = "cross_film"                 # ETHD: "cross_film" | "adiabatic" (paper) | "conductive"
    pad_convection: float | None = None            # h [W/(m² K)] of convective pad faces; None = paper's
    pad_convection_faces: tuple[str, ...] = ("back", "trailing", "side")   # faces it applies to
    cross_film_layers: int = 8                     # elements across the film (cross_film)
    cross_film_order: int = 1                      # their polynomial order (1 = linear layers)
    energy_mesh: tuple[int, int, int] | None = None   # (circumferential, axial, radial) elements of
    #   the cross-film energy mesh; None = the film mesh's capped at 25 x 8 x 2 (bearing.energy_mesh)
    inflow_streams: str = "two_where_entering"     # leading-edge inflow of the averaged film energy
    #   equation: "two_where_entering" | "two" (Couette and Poiseuille streams) | "one" (net flow)


@dataclass(frozen=True)
class Limits:
    """Design limits that give result warnings (docs/theory/equilibrium.md §4); SI except °C.

    Defaults: h_min 10 µm (a film a few times the combined peak roughness of a run-in babbitt and
    a ground journal), p_max 35 MPa (peak film pressure for tin babbitt fatigue), pad metal 130 °C
    (babbitt temperature above which manufacturers advise a design change).
    """

    h_min: float = 10.0 * UM       # [m]
    p_max: float = 35e6            # [Pa]
    T_pad_max_c: float = 130.0     # [°C]


@dataclass(frozen=True)
class Bearing:
    """A tilting- or fixed-pad journal bearing, all SI."""

    name: str
    journal_radius: float          # R [m]
    assembled_clearance: float     # C_b [m]
    rotation: str                  # "ccw" | "cw", seen from +z
    pads: Pads
    pad_material: PadMaterial
    oil: Oil
    injection: InjectionHoles | None
    mesh: MeshSpec
    thermal: Thermal = field(default_factory=Thermal)
    source: str | None = None
    limits: Limits = field(default_factory=Limits)

    @property
    def pad_clearance(self) -> float:
        """C_p = R_s − R [m]."""
        return self.pads.pad_radius - self.journal_radius

    @property
    def preload(self) -> float:
        """m = 1 − C_b/C_p."""
        return 1.0 - self.assembled_clearance / self.pad_clearance

    @property
    def pivot_radius(self) -> float:
        """R_piv = R + C_b + Δs, bearing centre to pivot line [m] (docs/conventions.md)."""
        return self.journal_radius + self.assembled_clearance + self.pads.thickness

    @property
    def pad_offset(self) -> float:
        """Offset used for the pad span: γ for tilting pads, 0.5 for fixed pads (centre line)."""
        return self.pads.offset if self.pads.type == "tilting" else 0.5

    def leading_edges(self) -> np.ndarray:
        """θ_le of every pad [rad]."""
        return np.asarray(self.pads.pivot_angles) - self.pad_offset * self.pads.arc

    @property
    def injection_temperature_c(self) -> float:
        """T_inj [°C]: ``injection.temperature_c`` of the file, else the oil supply temperature."""
        T = self.injection.temperature_c if self.injection is not None else None
        return float(self.oil.supply_temperature_c if T is None else T)

    def injection_state(self, pressure: float) -> InjectionState | None:
        """The orifice state at injection pressure ``pressure`` [Pa]: μ_inj from the oil's law at
        :attr:`injection_temperature_c`, l0 from the file; None without holes."""
        if self.injection is None:
            return None
        mu_inj = float(self.oil.viscosity(self.injection_temperature_c))
        return InjectionState(float(pressure), mu_inj, self.injection.length)

    def pad_injection(self, pressure: float) -> PadInjection | None:
        """One pad's holes (:meth:`hole_centres`, d0) with :meth:`injection_state` and T_inj, for
        the film energy equations; None without holes."""
        state = self.injection_state(pressure)
        if state is None:
            return None
        return PadInjection(self.hole_centres(), self.injection.diameter, state, self.injection_temperature_c)

    def hole_centres(self) -> np.ndarray:
        """Hole centres (n, 2) in pad-local film coordinates (ȳ = R(θ − θ_le), z̄) [m]."""
        if self.injection is None or self.injection.holes_per_pad == 0:
            return np.zeros((0, 2))
        L = self.journal_radius * self.pads.arc
        return np.array([[f * L, z] for f, z in self.injection.positions])

    def with_mesh(self, **overrides: Any) -> Bearing:
        """Copy with mesh entries replaced (keys of the ``mesh:`` block)."""
        data = {"circumferential": self.mesh.circumferential, "axial": self.mesh.axial,
                "radial": self.mesh.radial, "half_symmetry": self.mesh.half_symmetry}
        unknown = set(overrides) - set(data)
        if unknown:
            raise ConfigError(f"mesh.{sorted(unknown)[0]}", overrides[sorted(unknown)[0]],
                              f"unknown key; allowed keys are {sorted(data)}")
        data.update(overrides)
        mesh = _parse_mesh(data, "mesh", self.injection)
        out = replace(self, mesh=mesh)
        _check_mesh_symmetry(out)
        return out


# ------------------------------------------------------------------------------------------------
# loading

_TOP_REQUIRED = ["name", "journal_radius_mm", "assembled_clearance_um", "pads", "pad_material", "oil"]
_TOP_OPTIONAL = ["rotation", "injection", "mesh", "thermal", "description", "notes", "assumptions",
                 "limits"]


def load_bearing(path: str | Path, mesh: dict[str, Any] | None = None) -> Bearing:
    """Read and validate a bearing file; ``mesh`` overrides entries of its ``mesh:`` block."""
    path = Path(path)
    data = read_yaml(path, "bearing")
    try:
        bearing = bearing_from_dict(data, source=str(path))
    except ConfigError as err:
        raise ConfigError(err.field, err.value, err.allowed, source=str(path)) from None
    if mesh:
        bearing = bearing.with_mesh(**mesh)
    return bearing


def bearing_from_dict(data: Any, source: str | None = None) -> Bearing:
    """Validate a bearing mapping (the parsed YAML) and convert it to SI."""
    check_keys(data, "", _TOP_REQUIRED, _TOP_OPTIONAL)
    name = data["name"]
    if not isinstance(name, str) or not 0 < len(name) <= 200:
        raise ConfigError("name", name, "must be a non-empty string of at most 200 characters")
    R = number(data, "journal_radius_mm", "", lo=0.0, hi=5000.0, lo_open=True) * MM
    Cb = number(data, "assembled_clearance_um", "", lo=0.0, hi=10_000.0, lo_open=True) * UM
    rotation = choice(data, "rotation", "", ["ccw", "cw"], default="ccw")
    pads = _parse_pads(data["pads"], R, Cb)
    material = _parse_material(data["pad_material"])
    oil = _parse_oil(data["oil"])
    injection = _parse_injection(data.get("injection"), pads, R, oil)
    mesh = _parse_mesh(data.get("mesh", {}), "mesh", injection)
    thermal = _parse_thermal(data.get("thermal", {}))
    bearing = Bearing(name=name, journal_radius=R, assembled_clearance=Cb, rotation=rotation,
                      pads=pads, pad_material=material, oil=oil, injection=injection, mesh=mesh,
                      thermal=thermal, source=source, limits=_parse_limits(data.get("limits", {})))
    _check_mesh_symmetry(bearing)
    return bearing


def _parse_pads(d: Any, R: float, Cb: float) -> Pads:
    p = "pads"
    check_keys(d, p, ["count", "arc_deg", "pivot_angles_deg", "pad_radius_mm", "thickness_mm",
                      "width_mm"], ["type", "offset", "pivot_stiffness_nm_rad"])
    kind = choice(d, "type", p, ["tilting", "fixed"], default="tilting")
    count = integer(d, "count", p, lo=1, hi=64)
    arc = number(d, "arc_deg", p, lo=0.0, hi=360.0, lo_open=True)
    angles = d["pivot_angles_deg"]
    if not isinstance(angles, list) or len(angles) != count:
        raise ConfigError(f"{p}.pivot_angles_deg", angles, f"must be a list of {count} angles (pads.count)")
    angles = [check_number(a, f"{p}.pivot_angles_deg[{i}]", lo=-720.0, hi=720.0)
              for i, a in enumerate(angles)]
    if kind == "tilting":
        offset = number(d, "offset", p, lo=0.0, hi=1.0, lo_open=True, hi_open=True)
    else:
        offset = number(d, "offset", p, lo=0.0, hi=1.0, lo_open=True, hi_open=True, default=0.5)
    Rs = number(d, "pad_radius_mm", p, lo=0.0, hi=5100.0, lo_open=True) * MM
    Cp = Rs - R
    if Cp <= 0.0:
        raise ConfigError(f"{p}.pad_radius_mm", d["pad_radius_mm"],
                          f"must exceed journal_radius_mm = {R / MM:g} (pad clearance C_p = R_s − R > 0)")
    m = 1.0 - Cb / Cp
    if not 0.0 <= m < 1.0:
        raise ConfigError(f"{p}.pad_radius_mm", d["pad_radius_mm"],
                          f"gives preload m = 1 − C_b/C_p = {m:.4g}; allowed 0 ≤ m < 1 "
                          f"(R_s ≥ R + C_b = {(R + Cb) / MM:.6g} mm)")
    thickness = number(d, "thickness_mm", p, lo=0.0, hi=1000.0, lo_open=True) * MM
    width = number(d, "width_mm", p, lo=0.0, hi=10_000.0, lo_open=True) * MM
    kpiv = number(d, "pivot_stiffness_nm_rad", p, lo=0.0, hi=1e12, default=0.0)
    gamma = offset if kind == "tilting" else 0.5
    starts = np.sort(np.mod(np.array(angles) - gamma * arc, 360.0))
    gaps = np.diff(np.concatenate([starts, [starts[0] + 360.0]]))
    if count * arc > 360.0 + 1e-9 or np.any(gaps < arc - 1e-9):
        raise ConfigError(f"{p}.arc_deg", arc, f"pads overlap: {count} pads of {arc:g}° at "
                          f"{angles} deg; each pad needs arc_deg ≤ the spacing of its neighbours")
    rad = math.pi / 180.0
    return Pads(type=kind, count=count, arc=arc * rad, pivot_angles=tuple(a * rad for a in angles),
                offset=offset, pad_radius=Rs, thickness=thickness, width=width, pivot_stiffness=kpiv)


def _parse_material(d: Any) -> PadMaterial:
    p = "pad_material"
    check_keys(d, p, ["youngs_modulus_gpa", "poisson_ratio", "density_kg_m3"],
               ["conductivity_w_mk", "expansion_1_k"])
    return PadMaterial(
        youngs_modulus=number(d, "youngs_modulus_gpa", p, lo=0.0, hi=2000.0, lo_open=True) * GPA,
        poisson_ratio=number(d, "poisson_ratio", p, lo=-1.0, hi=0.5, lo_open=True, hi_open=True),
        density=number(d, "density_kg_m3", p, lo=0.0, hi=30_000.0, lo_open=True),
        conductivity=number(d, "conductivity_w_mk", p, lo=0.0, hi=5000.0, lo_open=True, default=45.0),
        expansion=number(d, "expansion_1_k", p, lo=0.0, hi=1e-3, default=1.2e-5),
    )


def _parse_oil(d: Any) -> Oil:
    p = "oil"
    check_keys(d, p, ["viscosity_points", "density_kg_m3", "specific_heat_j_kgk", "conductivity_w_mk",
                      "supply_temperature_c"], ["supply_flow_m3_s", "allow_extrapolation_k"])
    pts = d["viscosity_points"]
    if not isinstance(pts, list) or not 2 <= len(pts) <= 1000:
        raise ConfigError(f"{p}.viscosity_points", pts,
                          "must be a list of 2 to 1000 [temperature_degC, viscosity_pa_s] pairs")
    parsed = []
    for i, pt in enumerate(pts):
        f = f"{p}.viscosity_points[{i}]"
        if not isinstance(pt, list) or len(pt) != 2:
            raise ConfigError(f, pt, "must be a pair [temperature_degC, viscosity_pa_s]")
        T = check_number(pt[0], f + "[0]", lo=TEMPERATURE_C[0], hi=TEMPERATURE_C[1])
        mu = check_number(pt[1], f + "[1]", lo=0.0, hi=1e4, lo_open=True)
        parsed.append((T, mu))
    parsed.sort()
    Ts = [t for t, _ in parsed]
    if min(np.diff(Ts)) < VISCOSITY_DT_MIN_K:
        raise ConfigError(f"{p}.viscosity_points", pts,
                          f"temperatures must be at least {VISCOSITY_DT_MIN_K:g} K apart")
    for (t0, m0), (t1, m1) in zip(parsed[:-1], parsed[1:], strict=True):
        if m1 >= m0:
            raise ConfigError(f"{p}.viscosity_points", pts,
                              f"viscosity must fall as temperature rises (μ({t1:g}) = {m1:g} ≥ "
                              f"μ({t0:g}) = {m0:g})")
    margin = number(d, "allow_extrapolation_k", p, lo=0.0, hi=1000.0, default=EXTRAPOLATION_K)
    return Oil(
        viscosity_points=tuple(parsed),
        density=number(d, "density_kg_m3", p, lo=0.0, hi=30_000.0, lo_open=True),
        specific_heat=number(d, "specific_heat_j_kgk", p, lo=0.0, hi=100_000.0, lo_open=True),
        conductivity=number(d, "conductivity_w_mk", p, lo=0.0, hi=100.0, lo_open=True),
        supply_temperature_c=oil_temperature(d.get("supply_temperature_c"), f"{p}.supply_temperature_c",
                                             Ts, margin),
        supply_flow=number(d, "supply_flow_m3_s", p, lo=0.0, hi=100.0, default=0.0),
        extrapolation_margin_k=margin,
    )


VISCOSITY_DT_MIN_K = 0.1       # the viscosity law's temperatures must differ by this much [K]


def oil_temperature(value: Any, field: str, data_c: list[float], margin_k: float) -> float:
    """An oil temperature [degC] within the viscosity law's data ``data_c`` ± ``margin_k``.

    Outside the data the exponential law is an extrapolation (at −200 °C it claims a viscosity
    10^3 times the coldest point's); ``oil.allow_extrapolation_k`` widens the margin on purpose.
    """
    T = check_number(value, field, lo=TEMPERATURE_C[0], hi=TEMPERATURE_C[1])
    lo, hi = min(data_c) - margin_k, max(data_c) + margin_k
    if not lo <= T <= hi:
        raise ConfigError(field, value, f"must lie in [{lo:g}, {hi:g}] degC: the viscosity data span "
                          f"{min(data_c):g}-{max(data_c):g} degC and oil.allow_extrapolation_k = "
                          f"{margin_k:g} K (raise it to accept the extrapolation)")
    return T


def _parse_injection(d: Any, pads: Pads, R: float, oil: Oil) -> InjectionHoles | None:
    p = "injection"
    if d is None:
        return None
    check_keys(d, p, ["holes_per_pad"], ["diameter_mm", "length_mm", "positions", "temperature_c"])
    n = integer(d, "holes_per_pad", p, lo=0, hi=16)
    if n == 0:
        return None
    d0 = number(d, "diameter_mm", p, lo=0.0, hi=1000.0, lo_open=True) * MM
    l0 = number(d, "length_mm", p, lo=0.0, hi=1000.0, lo_open=True) * MM
    pos = d.get("positions")
    if not isinstance(pos, list) or len(pos) != n:
        raise ConfigError(f"{p}.positions", pos, f"must be a list of {n} [fraction, axial_mm] pairs "
                          "(injection.holes_per_pad)")
    arc_len = R * pads.arc
    out = []
    for i, pr in enumerate(pos):
        f = f"{p}.positions[{i}]"
        if not isinstance(pr, list) or len(pr) != 2:
            raise ConfigError(f, pr, "must be a pair [fraction of arc from leading edge, axial offset mm]")
        frac = check_number(pr[0], f + "[0]", lo=0.0, hi=1.0, lo_open=True, hi_open=True)
        zmm = check_number(pr[1], f + "[1]", lo=-5000.0, hi=5000.0)
        y, z, r0 = frac * arc_len, zmm * MM, 0.5 * d0
        if y - r0 <= 0.0 or y + r0 >= arc_len or abs(z) + r0 >= 0.5 * pads.width:
            raise ConfigError(f, pr, f"hole of diameter {d0 / MM:g} mm leaves the pad (arc length "
                              f"{arc_len / MM:.4g} mm, width {pads.width / MM:g} mm); keep the disc inside")
        out.append((frac, z))
    for i in range(n):
        for j in range(i):
            dy = (out[i][0] - out[j][0]) * arc_len
            dz = out[i][1] - out[j][1]
            if math.hypot(dy, dz) < d0:
                raise ConfigError(f"{p}.positions[{i}]", pos[i], f"overlaps hole {j}")
    T_inj = d.get("temperature_c")
    if T_inj is not None:
        T_inj = oil_temperature(T_inj, f"{p}.temperature_c", [t for t, _ in oil.viscosity_points],
                                oil.extrapolation_margin_k)
    return InjectionHoles(holes_per_pad=n, diameter=d0, length=l0, positions=tuple(out), temperature_c=T_inj)


def _parse_mesh(d: Any, p: str, injection: InjectionHoles | None) -> MeshSpec:
    check_keys(d, p, [], ["circumferential", "axial", "radial", "half_symmetry"])
    half = d.get("half_symmetry", True)
    if not isinstance(half, bool):
        raise ConfigError(f"{p}.half_symmetry", half, "must be true or false")
    return MeshSpec(circumferential=integer(d, "circumferential", p, lo=4, hi=2000, default=50),
                    axial=integer(d, "axial", p, lo=2, hi=1000, default=16),
                    radial=integer(d, "radial", p, lo=1, hi=100, default=4),
                    half_symmetry=half)


def _parse_thermal(d: Any) -> Thermal:
    p = "thermal"
    check_keys(d, p, [], ["reference_temperature_c", "shaft_expansion_1_k", "mixing", "hot_oil_carry_over",
                          "film_walls", "pad_convection_w_m2k", "pad_convection_faces",
                          "cross_film_layers", "cross_film_order", "inflow_streams", "energy_mesh"])
    h_conv = d.get("pad_convection_w_m2k")
    if h_conv is not None:
        h_conv = check_number(h_conv, f"{p}.pad_convection_w_m2k", lo=0.0, hi=1e7)
    faces = d.get("pad_convection_faces", ["back", "trailing", "side"])
    allowed = ["back", "trailing", "side", "leading"]
    if (not isinstance(faces, (list, tuple)) or not faces
            or any(f not in allowed for f in faces) or len(set(faces)) != len(faces)):
        raise ConfigError(f"{p}.pad_convection_faces", faces,
                          f"must be a non-empty list of distinct faces from {allowed}")
    tref = d.get("reference_temperature_c")
    if tref is not None:
        tref = check_number(tref, f"{p}.reference_temperature_c", lo=TEMPERATURE_C[0], hi=TEMPERATURE_C[1])
    return Thermal(reference_temperature_c=tref,
                   shaft_expansion=number(d, "shaft_expansion_1_k", p, lo=0.0, hi=1e-3, default=1.2e-5),
                   mixing=choice(d, "mixing", p, ["supply", "carry_over"], default="supply"),
                   hot_oil_carry_over=number(d, "hot_oil_carry_over", p, lo=0.0, hi=1.0, default=0.8),
                   film_walls=choice(d, "film_walls", p, ["adiabatic", "conductive", "cross_film"],
                                     default="cross_film"),
                   pad_convection=h_conv, pad_convection_faces=tuple(faces),
                   cross_film_layers=integer(d, "cross_film_layers", p, lo=1, hi=64, default=8),
                   cross_film_order=integer(d, "cross_film_order", p, lo=1, hi=8, default=1),
                   inflow_streams=choice(d, "inflow_streams", p, list(INFLOW_STREAMS),
                                         default="two_where_entering"),
                   energy_mesh=_parse_energy_mesh(d.get("energy_mesh"), f"{p}.energy_mesh"))


def _parse_energy_mesh(d: Any, p: str) -> tuple[int, int, int] | None:
    """``thermal.energy_mesh``: null or {circumferential, axial, radial} element counts."""
    if d is None:
        return None
    if not isinstance(d, dict):
        raise ConfigError(p, d, "must be null or a mapping with circumferential, axial and radial")
    check_keys(d, p, ["circumferential", "axial", "radial"], [])
    return (integer(d, "circumferential", p, lo=4, hi=2000), integer(d, "axial", p, lo=2, hi=1000),
            integer(d, "radial", p, lo=1, hi=100))


def _parse_limits(d: Any) -> Limits:
    p = "limits"
    check_keys(d, p, [], ["h_min_um", "p_max_mpa", "T_pad_max_c"])
    base = Limits()
    return Limits(h_min=number(d, "h_min_um", p, lo=0.0, default=base.h_min / UM) * UM,
                  p_max=number(d, "p_max_mpa", p, lo=0.0, lo_open=True, default=base.p_max / MPA) * MPA,
                  T_pad_max_c=number(d, "T_pad_max_c", p, lo=-273.15, lo_open=True,
                                     default=base.T_pad_max_c))


def _check_mesh_symmetry(b: Bearing) -> None:
    if b.mesh.half_symmetry and b.injection is not None:
        for i, (_, z) in enumerate(b.injection.positions):
            if z != 0.0:
                raise ConfigError("mesh.half_symmetry", True,
                                  f"needs axially centred holes; injection.positions[{i}] is "
                                  f"{z / MM:g} mm off the mid-plane — set half_symmetry: false")
