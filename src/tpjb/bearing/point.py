"""One operating point's shared pieces: the operating point, the result object, the cached discrete
models and the mirrored (clockwise) bearing, plus the two-level isothermal equilibrium and the
assembly of a result from an equilibrium.

Every physics driver builds on this module: :func:`tpjb.bearing.solve.solve_point` (isothermal and
dispatch), :func:`tpjb.bearing.thermal.solve_point_thd` and :func:`tpjb.bearing.ethd.solve_point_ethd`.
It imports none of them, so the drivers never import each other in a cycle.

A clockwise-rotating bearing is solved as its mirror image about the x axis (θ → −θ), where it
rotates counter-clockwise, and the results are mirrored back: y → −y, tilts → −tilts. The
equilibrium is found on two levels: tilts are bracketed and Newton converged on a coarse film mesh
(a third of the elements each way), then Newton is finished on the bearing's own mesh from there.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from tpjb.bearing.control import result_control
from tpjb.bearing.equilibrium import Equilibrium, FilmConditions, solve_equilibrium
from tpjb.bearing.limits import capacity_exceeded
from tpjb.bearing.model import BearingModel, PadCoordinates, film_mesh_for
from tpjb.coefficients import BearingCoefficients
from tpjb.config.bearing import Bearing
from tpjb.config.errors import ConfigError, check_number
from tpjb.digest import content_digest
from tpjb.units import BAR

PHYSICS_MODELS = ("isothermal", "thd", "ethd")
CAPACITY_MESSAGE = "no equilibrium: the load exceeds the film's capacity at this speed"


@dataclass(frozen=True)
class StartState:
    """A converged state to start a neighbouring operating point from (continuation).

    X : journal position and pad coordinates in the solver's frame (as ``Equilibrium.X``: a
        clockwise bearing is solved mirrored, so these are the mirrored coordinates) [m, rad].
    thermal : data of the THD/ETHD driver (a dict of its temperatures: film ``T``, groove ``T_mix``,
        wall state ``walls``, thermal distortion ``extra_thickness``), filled and read by it;
        continuation extrapolates its floating-point arrays along the chain as it does X.
    K : optional film stiffness at X (n_coords × n_coords) [N/m, N/rad, N m/rad] in the same frame
        (kept for callers; the isothermal restart evaluates the stiffness at its start instead,
        which converges in fewer steps from continuation's predictor).
    dX : optional exact derivatives of X along the operating quantities, keyed like
        :class:`~tpjb.bearing.continuation.Point` (``speed_rpm``, ``load_n``, ``p_inj_bar``) [X per
        rpm, N, bar]: continuation extrapolates with them (isothermal points fill them in).
    trust : optional trust radius of an isothermal restart, in coordinate scales (C_b, C_b/R_piv):
        Newton stops, not converged, when an iterate leaves it (continuation's trial steps, whose
        state would be rejected that far from the prediction anyway).
    """

    X: np.ndarray
    thermal: Any = None
    K: np.ndarray | None = None
    dX: dict[str, np.ndarray] | None = None
    trust: float | None = None


def start_coordinates(model: BearingModel, X: np.ndarray) -> np.ndarray:
    """A start state's coordinates on ``model``: as they are when the counts match, else the journal
    position and the tilts, the bending modes at zero (e.g. a rigid-pad isothermal pass starting
    flexible-pad points). A state that fits neither way is bad input (:class:`ConfigError`)."""
    X = np.asarray(X, dtype=float)
    if X.shape == (model.n_coords,):
        return X.copy()
    n_pads, m = model.n_pads, model.modes.count
    m_start, rest = divmod(X.size - 2, n_pads)
    if X.ndim != 1 or rest or m_start < 1 or m < 1:
        raise ConfigError("start", f"X of shape {X.shape}", f"must have shape ({model.n_coords},) for this "
                          f"bearing and modes_per_pad, or carry the journal position and one tilt per pad")
    X0 = np.zeros(model.n_coords)
    X0[:2] = X[:2]
    X0[2:].reshape(n_pads, m)[:, 0] = X[2:].reshape(n_pads, m_start)[:, 0]
    return X0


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
    warnings: list[str] = field(default_factory=list)    # physical-validity and continuation notes
    unloaded_pads: list[int] = field(default_factory=list)   # 1-based pads without film pressure
    #: peak metal temperature of each pad solid [°C] (ETHD: the pads' 3-D conduction; else None)
    T_pad_max_per_pad_c: np.ndarray | None = None
    #: state to start a neighbouring point from (continuation; thermal drivers add their temperatures)
    start_state: StartState | None = None
    #: control coefficients ∂Q/∂P_inj per pad at the result's own film state
    #: (:func:`tpjb.bearing.control.result_control`; None without injection holes)
    control: Any = None

    @property
    def T_pad_max_c(self) -> float | None:
        """The pads' peak metal temperature [°C] (None without a pad conduction model)."""
        if self.T_pad_max_per_pad_c is None:
            return None
        return float(np.max(self.T_pad_max_per_pad_c))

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
        """The JSON of docs/contracts.md (SI), plus a few additions (``message``, flows per pad...)."""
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
            "T_pad_max_c": self.T_pad_max_c,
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
            "warnings": list(self.warnings),
            "unloaded_pads": [int(k) for k in self.unloaded_pads],
            **({"thermal": self.thermal} if self.thermal else {}),
            **(self.control.to_json_dict() if self.control is not None else {}),
        }


_MODELS: dict[tuple[Any, ...], BearingModel] = {}   # keyed on content: the bearing (frozen) and the modes


def bearing_model(bearing: Bearing, level: str = "fine", modes: PadCoordinates | None = None) -> BearingModel:
    """Cached discrete model of ``bearing`` (``level`` "fine" = its mesh, "coarse" = a third).

    The cache key is the bearing (a frozen dataclass, compared by value) and a digest of the pad
    coordinates' content (:func:`tpjb.digest.content_digest`), never an object's identity."""
    digest = None if modes is None else content_digest(modes.names, modes.fields, modes.stiffness, modes.mass)
    key = (bearing, level, digest)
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


def two_level_equilibrium(bearing: Bearing, cond: FilmConditions, load: float, load_angle: float,
                          modes: PadCoordinates | None) -> Equilibrium:
    """Equilibrium on the coarse mesh (tilts bracketed), finished by Newton on the fine one."""
    fine = bearing_model(bearing, "fine", modes)
    coarse = bearing_model(bearing, "coarse")
    eq_c = solve_equilibrium(coarse, cond, load=load, load_angle=load_angle, tol=1e-6, polish=False)
    if eq_c.converged:
        X0 = np.zeros(fine.n_coords)
        X0[:2] = eq_c.X[:2]
        mc, mf = coarse.modes.count, fine.modes.count
        if mc:
            X0[2:].reshape(fine.n_pads, mf)[:, 0] = eq_c.X[2:].reshape(coarse.n_pads, mc)[:, 0]
        # the coarse film stiffness (a mesh-independent quantity, off by the discretisation error)
        # takes the first fine step: one fine stiffness evaluation fewer, the same steps
        K0 = eq_c.K_film if eq_c.K_film is not None and mc == mf else None
        eq = solve_equilibrium(fine, cond, load=load, load_angle=load_angle, X0=X0, scan_tilts=False,
                               jacobian=K0)
        if eq.converged:
            eq.iterations += eq_c.iterations
            return eq
    return solve_equilibrium(fine, cond, load=load, load_angle=load_angle)


def result_from_equilibrium(bearing: Bearing, model: BearingModel, eq: Equilibrium, op: OperatingPoint,
                            physics: str, cavitation: str, sign: float) -> BearingResult:
    """The :class:`BearingResult` of an equilibrium (``sign`` −1: mirror a clockwise bearing back)."""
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
    # control coefficients at the same film state and convention as K and C (every physics)
    control = result_control(model, st, eq.K_film, S)
    theta = model.geom.theta if sign > 0 else -model.geom.theta
    converged, message, notes = eq.converged, eq.message, []
    if capacity_exceeded(model, eq):
        converged, message = False, CAPACITY_MESSAGE
        notes.append(f"film capacity: the solver ended with: {eq.message}")
    unloaded = [] if eq.unloaded is None else [int(k) + 1 for k in np.nonzero(eq.unloaded)[0]]
    return BearingResult(
        bearing=bearing, operating=op, physics=physics, cavitation=cavitation,
        converged=converged, iterations=eq.iterations, message=message, residual=eq.residual,
        journal_position=X[:2].copy(), pad_coordinates=model.pad_coordinates(X).copy(),
        coefficients=coeffs, h_min=float(st.h.min()), p_max=float(st.p.max()),
        power_loss=float(af * rs.shear_power(st).sum()),
        flow_side=float(af * flows["side"].sum()),
        flow_injected=float(af * rs.injected_flow(st).sum()),
        flow_leading=-af * flows["leading"], flow_trailing=af * flows["trailing"],
        wall_time=0.0,
        fields={"theta": theta, "z": model.mesh.nodes[:, 1].copy(), "y": model.mesh.nodes[:, 0].copy(),
                "pressure": st.p.copy(), "film_thickness": st.h.copy()},
        unloaded_pads=unloaded, warnings=notes,
        start_state=StartState(X=eq.X.copy(), K=eq.K_film) if converged else None,
        control=control,
    )
