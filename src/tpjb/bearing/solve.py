"""``solve_point``: one operating point of a bearing, from validated input to results (DESIGN.md §6).

Isothermal points use a constant viscosity (``viscosity_pa_s``; default: the oil's viscosity at its
supply temperature). The equilibrium is found on two levels: tilts are bracketed and Newton
converged on a coarse film mesh (a third of the elements each way), then Newton is finished on the
bearing's own mesh from there — two or three fine iterations instead of a dozen.

A clockwise-rotating bearing is solved as its mirror image about the x axis (θ → −θ), where it
rotates counter-clockwise, and the results are mirrored back: y → −y, tilts → −tilts.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from tpjb.bearing.equilibrium import Equilibrium, FilmConditions, solve_equilibrium
from tpjb.bearing.model import BearingModel, PadModes, film_mesh_for
from tpjb.coefficients import BearingCoefficients
from tpjb.config.bearing import Bearing
from tpjb.config.errors import ConfigError, check_number
from tpjb.film.reynolds import CAVITATION_MODELS, InjectionState
from tpjb.pad.basis import PadBasis

PHYSICS_MODELS = ("isothermal", "thd", "ethd")
BAR = 1e5


@dataclass(frozen=True)
class OperatingPoint:
    """Speed Ω [rad/s], load W [N] and its direction [rad from +x], injection pressure [Pa]."""

    speed: float
    load: float
    load_angle: float
    injection_pressure: float

    @classmethod
    def from_user(cls, speed_rpm: float, load_n: float, load_angle_deg: float = 270.0,
                  p_inj_bar: float = 0.0) -> OperatingPoint:
        """Validate user units (rpm, N, deg, bar) and convert them to SI."""
        rpm = check_number(speed_rpm, "speed_rpm", lo=0.0, lo_open=True)
        load = check_number(load_n, "load_n", lo=0.0)
        ang = check_number(load_angle_deg, "load_angle_deg")
        pinj = check_number(p_inj_bar, "p_inj_bar", lo=0.0)
        return cls(speed=rpm * math.pi / 30.0, load=load, load_angle=math.radians(ang),
                   injection_pressure=pinj * BAR)

    @property
    def speed_rpm(self) -> float:
        return self.speed * 30.0 / math.pi


@dataclass
class BearingResult:
    """Everything computed at one operating point (SI)."""

    bearing: Bearing
    operating: OperatingPoint
    physics: str
    cavitation: str
    converged: bool
    iterations: int
    message: str
    residual: float
    journal_position: np.ndarray          # (2,) [m]
    pad_coordinates: np.ndarray           # (P, m): tilt [rad], bending modes [m]
    coefficients: BearingCoefficients
    h_min: float
    p_max: float
    power_loss: float
    flow_side: float
    flow_injected: float
    flow_leading: np.ndarray              # (P,) into each pad at its leading edge [m³/s]
    flow_trailing: np.ndarray             # (P,) out at the trailing edge [m³/s]
    wall_time: float
    T_max_c: float | None = None
    T_mean_c: float | None = None
    thermal: dict[str, Any] = field(default_factory=dict)
    fields: dict[str, np.ndarray] = field(default_factory=dict)

    @property
    def eccentricity_ratio(self) -> float:
        return float(np.hypot(*self.journal_position) / self.bearing.assembled_clearance)

    @property
    def attitude_angle_deg(self) -> float:
        """From the load direction to the journal displacement, positive in the rotation sense."""
        ex, ey = self.journal_position
        ang = math.atan2(ey, ex) - self.operating.load_angle
        if self.bearing.rotation == "cw":
            ang = -ang
        return math.degrees(math.atan2(math.sin(ang), math.cos(ang)))

    @property
    def pad_tilts(self) -> list[float]:
        if self.bearing.pads.type != "tilting":
            return []
        return [float(t) for t in self.pad_coordinates[:, 0]]

    def reduced(self, omega: float | None = None) -> tuple[np.ndarray, np.ndarray]:
        """2×2 K [N/m], C [N s/m] reduced at ``omega`` [rad/s] (default: synchronous, Ω)."""
        return self.coefficients.reduced(self.operating.speed if omega is None else omega)

    def to_json_dict(self) -> dict[str, Any]:
        """The JSON of DESIGN.md §6 (SI), plus a few additions (``message``, flows per pad...)."""
        Kr, Cr = self.reduced()
        c = self.coefficients
        return {
            "converged": bool(self.converged),
            "iterations": int(self.iterations),
            "message": self.message,
            "physics": self.physics,
            "cavitation": self.cavitation,
            "speed_rpm": self.operating.speed_rpm,
            "load_n": self.operating.load,
            "load_angle_deg": math.degrees(self.operating.load_angle),
            "p_inj_bar": self.operating.injection_pressure / BAR,
            "journal_position_m": [float(v) for v in self.journal_position],
            "eccentricity_ratio": self.eccentricity_ratio,
            "attitude_angle_deg": self.attitude_angle_deg,
            "h_min_m": float(self.h_min),
            "p_max_pa": float(self.p_max),
            "T_max_c": self.T_max_c,
            "T_mean_c": self.T_mean_c,
            "power_loss_w": float(self.power_loss),
            "flow_side_m3_s": float(self.flow_side),
            "flow_injected_m3_s": float(self.flow_injected),
            "flow_leading_edge_m3_s": [float(v) for v in self.flow_leading],
            "flow_trailing_edge_m3_s": [float(v) for v in self.flow_trailing],
            "pad_tilt_rad": self.pad_tilts,
            "K_reduced_n_m": Kr.tolist(),
            "C_reduced_n_s_m": Cr.tolist(),
            "dofs": list(c.dofs),
            "K_full": c.K.tolist(),
            "C_full": c.C.tolist(),
            "M_full": c.M.tolist(),
            "residual": float(self.residual),
            "wall_time_s": float(self.wall_time),
            **({"thermal": self.thermal} if self.thermal else {}),
        }


_MODELS: dict[tuple[Any, ...], BearingModel] = {}


def bearing_model(bearing: Bearing, level: str = "fine", modes: PadModes | None = None) -> BearingModel:
    """Cached discrete model of ``bearing`` (``level`` "fine" = its mesh, "coarse" = a third)."""
    key = (bearing, level, id(modes) if modes is not None else None)
    if key not in _MODELS:
        if level == "coarse":
            spec = bearing.mesh
            mesh = film_mesh_for(bearing, circumferential=max(9, spec.circumferential // 3),
                                 axial=max(3, spec.axial // 3), min_hole_elements=4)
            _MODELS[key] = BearingModel(bearing, mesh=mesh)
        else:
            _MODELS[key] = BearingModel(bearing, modes=modes)
        if len(_MODELS) > 32:
            _MODELS.pop(next(iter(_MODELS)))
    return _MODELS[key]


def mirrored(bearing: Bearing) -> Bearing:
    """The bearing mirrored about the x axis (θ → −θ): clockwise becomes counter-clockwise."""
    pads = replace(bearing.pads, pivot_angles=tuple(-a for a in bearing.pads.pivot_angles))
    return replace(bearing, pads=pads, rotation="ccw" if bearing.rotation == "cw" else "cw")


def solve_point(bearing: Bearing, *, speed_rpm: float, load_n: float, load_angle_deg: float = 270.0,
                p_inj_bar: float = 0.0, physics: str = "isothermal", viscosity_pa_s: float | None = None,
                modes_per_pad: int = 1, cavitation: str = "gumbel",
                basis: PadBasis | None = None, thermal_influence=None) -> BearingResult:
    """Solve one operating point: static equilibrium, flows, power and dynamic coefficients.

    Parameters
    ----------
    bearing : validated bearing (:func:`tpjb.config.load_bearing`).
    speed_rpm, load_n, load_angle_deg, p_inj_bar : operating point in user units; the load acts
        on the journal in direction ``load_angle_deg`` (270 = −y).
    physics : ``isothermal`` (constant viscosity), ``thd`` or ``ethd``.
    viscosity_pa_s : constant viscosity for ``isothermal`` [Pa s]; default μ(T_supply).
    modes_per_pad : pad coordinates per pad: 1 = rigid tilt (analytic −R_piv sin φ field unless a
        ``basis`` is given), N > 1 = tilt and N − 1 bending modes of the Hex20 pad model.
    cavitation : ``gumbel`` or ``reynolds``.
    basis : precomputed pseudo-modal basis of the pad (:func:`tpjb.pad.basis.build_pad_basis`, e.g.
        read from the pipeline's NetCDF); built and cached here when flexible pads need one.
    thermal_influence : ``ethd`` only: the pad's precomputed
        :class:`~tpjb.pad.thermal.ThermalInfluence` (:func:`tpjb.bearing.ethd.thermal_influence_for`,
        or read from the pipeline's NetCDF), which spares the pad's elastic factorisation.
    """
    op = OperatingPoint.from_user(speed_rpm, load_n, load_angle_deg, p_inj_bar)
    if physics not in PHYSICS_MODELS:
        raise ConfigError("physics", physics, f"must be one of {list(PHYSICS_MODELS)}")
    if cavitation not in CAVITATION_MODELS:
        raise ConfigError("cavitation", cavitation, f"must be one of {list(CAVITATION_MODELS)}")
    if thermal_influence is not None and physics != "ethd":
        raise ConfigError("thermal_influence", "given", "only used by physics 'ethd'")
    if physics == "thd":
        from tpjb.bearing.thermal import solve_point_thd

        if modes_per_pad != 1:
            raise ConfigError("modes_per_pad", modes_per_pad, "thd physics has rigid pads; use 1 "
                              "(or physics 'ethd' for flexible, conducting pads)")
        return solve_point_thd(bearing, speed_rpm=speed_rpm, load_n=load_n,
                               load_angle_deg=load_angle_deg, p_inj_bar=p_inj_bar, cavitation=cavitation)
    if physics == "ethd":
        from tpjb.bearing.ethd import solve_point_ethd

        return solve_point_ethd(bearing, speed_rpm=speed_rpm, load_n=load_n,
                                load_angle_deg=load_angle_deg, p_inj_bar=p_inj_bar,
                                cavitation=cavitation, modes_per_pad=modes_per_pad, basis=basis,
                                thermal_influence=thermal_influence)
    if isinstance(modes_per_pad, bool) or not isinstance(modes_per_pad, int) or not 1 <= modes_per_pad <= 12:
        raise ConfigError("modes_per_pad", modes_per_pad, "must be an integer in [1, 12]")
    if modes_per_pad > 1 and bearing.pads.type != "tilting":
        raise ConfigError("modes_per_pad", modes_per_pad, "fixed pads are rigid; use 1")
    modes = None
    if bearing.pads.type == "tilting" and (modes_per_pad > 1 or basis is not None):
        from tpjb.bearing.flexible import pad_basis_for, pad_modes_from_basis

        modes = pad_modes_from_basis(bearing, basis or pad_basis_for(bearing, modes_per_pad),
                                     modes_per_pad)
    if viscosity_pa_s is None:
        mu = float(bearing.oil.viscosity(bearing.oil.supply_temperature_c))
    else:
        mu = check_number(viscosity_pa_s, "viscosity_pa_s", lo=0.0, lo_open=True)
    sign = 1.0
    solved = bearing
    load_angle = op.load_angle
    if bearing.rotation == "cw":
        solved, sign, load_angle = mirrored(bearing), -1.0, -op.load_angle
    bearing_model(solved, "fine", modes)          # start-up (mesh, quadrature, hole integrals)
    bearing_model(solved, "coarse")
    t0 = time.perf_counter()
    inj = None
    if bearing.injection is not None:
        T_inj = bearing.injection.temperature_c
        mu_inj = float(bearing.oil.viscosity(bearing.oil.supply_temperature_c if T_inj is None else T_inj))
        inj = InjectionState(op.injection_pressure, mu_inj, bearing.injection.length)
    U = op.speed * bearing.journal_radius
    cond = FilmConditions(surface_speed=U, viscosity=mu, injection=inj, cavitation=cavitation)
    eq = _two_level_equilibrium(solved, cond, op.load, load_angle, modes)
    model = bearing_model(solved, "fine", modes)
    result = _result(solved, model, eq, op, physics, cavitation, sign)
    result.bearing = bearing
    result.wall_time = time.perf_counter() - t0
    return result


def _two_level_equilibrium(bearing: Bearing, cond: FilmConditions, load: float, load_angle: float,
                           modes: PadModes | None) -> Equilibrium:
    fine = bearing_model(bearing, "fine", modes)
    coarse = bearing_model(bearing, "coarse")
    eq_c = solve_equilibrium(coarse, cond, load=load, load_angle=load_angle, tol=1e-6)
    if eq_c.converged:
        X0 = np.zeros(fine.n_coords)
        X0[:2] = eq_c.X[:2]
        mc, mf = coarse.modes.count, fine.modes.count
        if mc:
            X0[2:].reshape(fine.n_pads, mf)[:, 0] = eq_c.X[2:].reshape(coarse.n_pads, mc)[:, 0]
        eq = solve_equilibrium(fine, cond, load=load, load_angle=load_angle, X0=X0, scan_tilts=False)
        if eq.converged:
            eq.iterations += eq_c.iterations
            return eq
    return solve_equilibrium(fine, cond, load=load, load_angle=load_angle)


def _result(bearing: Bearing, model: BearingModel, eq: Equilibrium, op: OperatingPoint, physics: str,
            cavitation: str, sign: float) -> BearingResult:
    rs = model.reynolds
    st = eq.state
    af = model.mesh.area_factor
    K = eq.K_film + np.diag(model.structural_stiffness)
    C = eq.C_film
    M = np.diag(model.structural_mass)
    # mirror back (cw bearings): y → −y, tilt → −tilt
    S = np.ones(model.n_coords)
    if sign < 0:
        S[1] = -1.0
        names = model.dofs
        S[[i for i, n in enumerate(names) if n.endswith("_tilt")]] = -1.0
    K, C, M = S[:, None] * K * S[None, :], S[:, None] * C * S[None, :], S[:, None] * M * S[None, :]
    X = S * eq.X
    flows = rs.boundary_outflows(st)
    coeffs = BearingCoefficients(dofs=model.dofs, K=K, C=C, M=M)
    theta = model.geom.theta if sign > 0 else -model.geom.theta
    return BearingResult(
        bearing=bearing, operating=op, physics=physics, cavitation=cavitation,
        converged=eq.converged, iterations=eq.iterations, message=eq.message, residual=eq.residual,
        journal_position=X[:2].copy(), pad_coordinates=model.pad_coordinates(X).copy(),
        coefficients=coeffs, h_min=float(st.h.min()), p_max=float(st.p.max()),
        power_loss=float(af * rs.shear_power(st).sum()),
        flow_side=float(af * flows["side"].sum()),
        flow_injected=float(af * rs.injected_flow(st).sum()),
        flow_leading=-af * flows["leading"], flow_trailing=af * flows["trailing"],
        wall_time=0.0,
        fields={"theta": theta, "z": model.mesh.nodes[:, 1].copy(), "y": model.mesh.nodes[:, 0].copy(),
                "pressure": st.p.copy(), "film_thickness": st.h.copy()},
    )
