"""Active lubrication in the rotor: servo-valves on the pads' injection lines, feedback laws (PD, LQR)
and the closed-loop rotor–bearing system as one linear state-space model.

Plant. The rotor–bearing system at a speed (:class:`tpjb.rotor.system.SystemMatrices`,
``M q'' + (C + ΩG) q' + K q = f``) receives at each active bearing the film force of its pads'
injection-pressure perturbations p (n_pads,) [Pa] about the bias pressure:

    f = E_b B p,

with B the bearing's control coefficients (:mod:`tpjb.bearing.control`, rows ``x, y, pad…``) and E_b
the placement of the bearing's coordinates in the global vector (journal x, y at its node through the
rotor basis T; pad coordinates at their appended columns). The film answers the injection
quasi-statically (the Reynolds equation has no time derivative of p; the squeeze term is already in
C), so B is frequency-independent within the linearised film model.

Servo-valve, one per pad: the commanded pressure u [Pa] reaches the film as p through

    first order:   τ p' = −p + g u,                  τ = 1/(2π f_b)
    second order:  p'' + 2ζ ω_v p' + ω_v² p = g ω_v² u,  ω_v = 2π f_b

(g the static gain, f_b the bandwidth). Its pressure limits [p_min, p_max] (absolute) bound the
perturbation about the bias to ``headroom = min(P_bias − p_min, p_max − P_bias)``; the linear analysis
does not clip, it reports where the predicted pressure amplitude exceeds the headroom (saturation).

State z = (q, q', v) with v the valve states; descriptor form E z' = A z + B_u u + B_f f_ext with
E = diag(I, M, I), so that massless pad coordinates are allowed. Feedback u = −F z:

* PD on the journal at the bearing: a journal force F_c = −k_p y − k_d y' [N] (y = journal x, y)
  distributed over the pads by the pseudo-inverse of the statically condensed 2 × n_pads control
  matrix, u = B_red⁺ F_c — with an ideal valve (g = 1, infinite bandwidth) and rigid pads the bearing
  gains exactly the stiffness k_p and damping k_d.
* LQR (:func:`lqr_gain`): full-state feedback designed on a reduced model (the bearings condensed to
  2×2 at a frequency, rotor coordinates and valves; the pad coordinates are not fed back) with
  :func:`scipy.linalg.solve_continuous_are`; cost J = ∫ (zᵀQz + uᵀRu) dt, Q from a displacement and a
  velocity scale on the rotor's translational coordinates, R from a pressure scale.

Closed-loop modes come from the generalised eigenproblem (A − B_u F) z = λ E z; the unbalance response
from (iΩE − A + B_u F) z = B_f f at each speed — one linear system for eigenvalues, log decrements,
response and valve pressures.
"""

from __future__ import annotations

import warnings
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla

from tpjb.bearing.control import ControlCoefficients
from tpjb.coefficients import BearingCoefficients
from tpjb.rotor.modal import (
    NEAREST_FROM,
    SINGULAR_RTOL,
    Modes,
    cross_coupling,
    modes_from_eigen,
    nearest_modes,
)
from tpjb.rotor.riccati import riccati
from tpjb.rotor.system import RotorSystem, SystemMatrices
from tpjb.rotor.unbalance import Unbalance


@dataclass(frozen=True)
class ServoValve:
    """Pressure servo-valve of one pad's injection line.

    Attributes
    ----------
    bandwidth_hz : f_b [Hz] (first order: corner frequency; second order: natural frequency)
    gain : static gain g, film pressure per commanded pressure [-]
    order : 1 or 2
    damping_ratio : ζ of the second-order valve [-]
    p_min, p_max : absolute pressure limits of the injection line [Pa]
    """

    bandwidth_hz: float
    gain: float = 1.0
    order: int = 1
    damping_ratio: float = 0.7
    p_min: float = 0.0
    p_max: float = np.inf

    def __post_init__(self) -> None:
        if self.order not in (1, 2):
            raise ValueError(f"valve order must be 1 or 2, got {self.order}")
        if not (self.bandwidth_hz > 0 and np.isfinite(self.bandwidth_hz)):
            raise ValueError(f"valve bandwidth must be positive and finite, got {self.bandwidth_hz}")

    @property
    def omega(self) -> float:
        """2π f_b [rad/s]."""
        return 2.0 * np.pi * self.bandwidth_hz

    def state_space(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(A_v, b_v, c_v) of one valve: v' = A_v v + b_v u, p = c_v v."""
        w, g = self.omega, self.gain
        if self.order == 1:
            return np.array([[-w]]), np.array([g * w]), np.array([1.0])
        return (np.array([[0.0, 1.0], [-w * w, -2.0 * self.damping_ratio * w]]),
                np.array([0.0, g * w * w]), np.array([1.0, 0.0]))

    def response(self, s: complex) -> complex:
        """Transfer function p/u at s [-]."""
        w, g = self.omega, self.gain
        if self.order == 1:
            return g * w / (s + w)
        return g * w * w / (s * s + 2.0 * self.damping_ratio * w * s + w * w)

    def headroom(self, p_bias: float) -> float:
        """Largest pressure perturbation amplitude about ``p_bias`` inside the limits [Pa]."""
        return float(min(p_bias - self.p_min, self.p_max - p_bias))


@dataclass(frozen=True)
class ActiveBearing:
    """An actively lubricated bearing in the assembled system.

    Attributes
    ----------
    placement : (n, n_b) E_b, the bearing's coordinates (``control.dofs`` order) in the global vector
    control : the bearing's control coefficients (rows ``control.dofs``, one column per pad)
    valve : the servo-valve of every pad of this bearing
    p_bias : bias injection pressure the coefficients belong to [Pa]
    name : label
    """

    placement: np.ndarray
    control: ControlCoefficients
    valve: ServoValve
    p_bias: float
    name: str = ""

    @property
    def n_pads(self) -> int:
        return self.control.n_pads

    @property
    def journal(self) -> np.ndarray:
        """(n, 2) placement of the journal x, y (the measured displacement is ``journalᵀ q``)."""
        return self.placement[:, :2]


def active_bearing(system: RotorSystem, sm: SystemMatrices, support: int, control: ControlCoefficients,
                   valve: ServoValve, p_bias: float) -> ActiveBearing:
    """Place support number ``support`` (index in ``system.supports``) of an assembled system.

    ``control.dofs`` must be the support's coefficient dofs in ``sm``: the full set (pad coordinates
    appended in ``sm``) or ``("x", "y")`` for a system assembled with ``reduced=True`` (use
    :meth:`~tpjb.bearing.control.ControlCoefficients.condensed` for its B).
    """
    s = system.supports[support]
    name = s.name or f"support{support + 1}"
    n, nr = sm.M.shape[0], sm.n_rotor
    E = np.zeros((n, len(control.dofs)))
    i = system.rotor.index(s.node)
    E[:nr, 0], E[:nr, 1] = sm.T[4 * i], sm.T[4 * i + 1]
    labels = [f"{name}:{d}" for d in control.dofs[2:]]
    for j, lab in enumerate(labels):
        if lab not in sm.dofs:
            raise ValueError(f"pad coordinate {lab!r} is not in the assembled system (dofs {sm.dofs[:6]}…)")
        E[nr + sm.dofs.index(lab), 2 + j] = 1.0
    return ActiveBearing(placement=E, control=control, valve=valve, p_bias=float(p_bias), name=name)


@dataclass(frozen=True)
class ActivePlant:
    """Open-loop descriptor model E z' = A z + B_u u (+ B_f f) of a system with active bearings.

    Attributes
    ----------
    E, A : (N, N) with z = (q, q', v)
    Bu : (N, n_u) valve commands, one per pad of each active bearing in order [Pa]
    Bf : (N, n) generalised external force on q [N]
    Cp : (n_u, N) film pressure perturbation of each pad [Pa]
    n : number of mechanical coordinates
    sm : the assembled system
    bearings : the active bearings
    """

    E: np.ndarray
    A: np.ndarray
    Bu: np.ndarray
    Bf: np.ndarray
    Cp: np.ndarray
    n: int
    sm: SystemMatrices
    bearings: tuple[ActiveBearing, ...]

    @property
    def n_valve_states(self) -> int:
        return self.A.shape[0] - 2 * self.n


def active_plant(sm: SystemMatrices, bearings: Sequence[ActiveBearing]) -> ActivePlant:
    """Assemble the open-loop state-space model (module docstring)."""
    bearings = tuple(bearings)
    n = sm.M.shape[0]
    blocks = [b.valve.state_space() for b in bearings for _ in range(b.n_pads)]
    nv = sum(a.shape[0] for a, _, _ in blocks)
    nu = len(blocks)
    N = 2 * n + nv
    E = np.eye(N)
    E[n:2 * n, n:2 * n] = sm.M
    A = np.zeros((N, N))
    A[:n, n:2 * n] = np.eye(n)
    A[n:2 * n, :n] = -sm.K
    A[n:2 * n, n:2 * n] = -(sm.C + sm.omega * sm.G)
    Bu = np.zeros((N, nu))
    Cp = np.zeros((nu, N))
    r, k = 2 * n, 0
    for b in bearings:
        F = b.placement @ b.control.B                    # (n, n_pads) force per unit pad pressure
        for j in range(b.n_pads):
            Av, bv, cv = blocks[k]
            m = Av.shape[0]
            A[r:r + m, r:r + m] = Av
            Bu[r:r + m, k] = bv
            Cp[k, r:r + m] = cv
            A[n:2 * n, r:r + m] += np.outer(F[:, j], cv)
            r += m
            k += 1
    Bf = np.zeros((N, n))
    Bf[n:2 * n] = np.eye(n)
    return ActivePlant(E=E, A=A, Bu=Bu, Bf=Bf, Cp=Cp, n=n, sm=sm, bearings=bearings)


def pd_gain(plant: ActivePlant, kp: float | Sequence[float], kd: float | Sequence[float]) -> np.ndarray:
    """Feedback matrix F (u = −F z) of PD laws on each active bearing's journal.

    Parameters
    ----------
    kp : journal stiffness asked of each bearing [N/m] (one value or one per bearing)
    kd : journal damping asked of each bearing [N s/m]
    """
    nb = len(plant.bearings)
    kp = np.broadcast_to(np.asarray(kp, float), (nb,))
    kd = np.broadcast_to(np.asarray(kd, float), (nb,))
    n = plant.n
    F = np.zeros((plant.Bu.shape[1], plant.A.shape[0]))
    row = 0
    for b, p, d in zip(plant.bearings, kp, kd, strict=True):
        _, Bred = b.control.condensed()
        D = np.linalg.pinv(Bred)                         # (n_pads, 2): pressures per journal force
        J = b.journal.T                                  # (2, n)
        F[row:row + b.n_pads, :n] = p * (D @ J)
        F[row:row + b.n_pads, n:2 * n] = d * (D @ J)
        row += b.n_pads
    return F


@dataclass(frozen=True)
class LQRDesign:
    """An LQR design: gain on the design model's state, its Riccati solution and weights.

    Attributes
    ----------
    gain : (n_u, N_d) K_lqr on the design model's state (u = −K_lqr z_d)
    riccati : (N_d, N_d) P of AᵀP + PA − PBR⁻¹BᵀP + Q = 0 (explicit form, z_d' = A z_d + B u)
    A, B, Q, R : the design model in explicit form and the weights
    n_rotor : rotor coordinates of the design model (they map one to one onto the full model's)
    """

    gain: np.ndarray
    riccati: np.ndarray
    A: np.ndarray
    B: np.ndarray
    Q: np.ndarray
    R: np.ndarray
    n_rotor: int

    def cost(self, z0: np.ndarray) -> float:
        """Optimal cost z0ᵀ P z0 from the design model's initial state."""
        return float(z0 @ self.riccati @ z0)


def state_weights(plant: ActivePlant, displacement_scale: float, velocity_scale: float,
                  pressure_scale: float) -> tuple[np.ndarray, np.ndarray]:
    """Q, R of Bryson's rule on the rotor's translational coordinates and the valve commands.

    zᵀQz = Σ_nodes (x² + y²)/x_s² + (x'² + y'²)/v_s² (rotor coordinates through T),
    uᵀRu = Σ u²/p_s²  [x_s m, v_s m/s, p_s Pa].
    """
    sm, n = plant.sm, plant.n
    nr = sm.n_rotor
    tr = np.zeros(sm.T.shape[0], dtype=bool)
    tr[0::4] = tr[1::4] = True
    Ct = sm.T[tr]                                        # (2 nodes, nr)
    N = plant.A.shape[0]
    Q = np.zeros((N, N))
    Q[:nr, :nr] = Ct.T @ Ct / displacement_scale**2
    Q[n:n + nr, n:n + nr] = Ct.T @ Ct / velocity_scale**2
    R = np.eye(plant.Bu.shape[1]) / pressure_scale**2
    return Q, R


def lqr_gain(design: ActivePlant, Q: np.ndarray, R: np.ndarray) -> LQRDesign:
    """LQR on a design plant (its M must be invertible: assemble it with ``reduced=True``)."""
    if design.n != design.sm.n_rotor:
        raise ValueError("the LQR design model must have no pad coordinates (assemble it with reduced=True)")
    Einv_A = np.linalg.solve(design.E, design.A)
    Einv_B = np.linalg.solve(design.E, design.Bu)
    # the states differ in scale by many orders (m, m/s, Pa): solve the Riccati equation for the
    # balanced state z = D z_s and commands u = r u_s, then transform back
    _, (d, _) = sla.matrix_balance(np.abs(Einv_A), permute=False, separate=True)
    r = 1.0 / np.sqrt(np.diag(R))
    As = Einv_A * d[None, :] / d[:, None]
    Bs = Einv_B * r[None, :] / d[:, None]
    Ps = riccati(As, Bs, Q * np.outer(d, d), R * np.outer(r, r))
    P = Ps / np.outer(d, d)
    P = 0.5 * (P + P.T)
    K = np.linalg.solve(R, Einv_B.T @ P)
    return LQRDesign(gain=K, riccati=P, A=Einv_A, B=Einv_B, Q=Q, R=R, n_rotor=design.sm.n_rotor)


def lqr_feedback(plant: ActivePlant, design: LQRDesign) -> np.ndarray:
    """The design's gain on the full plant's state: rotor coordinates and valves, pads not fed back."""
    nd, nr, n = design.n_rotor, design.n_rotor, plant.n
    if plant.sm.n_rotor != nr or plant.n_valve_states != design.A.shape[0] - 2 * nd:
        raise ValueError("the LQR design and the plant have different rotor coordinates or valve states")
    K = design.gain
    F = np.zeros((K.shape[0], plant.A.shape[0]))
    F[:, :nr] = K[:, :nr]
    F[:, n:n + nr] = K[:, nd:nd + nr]
    F[:, 2 * n:] = K[:, 2 * nd:]
    return F


@dataclass(frozen=True)
class ClosedLoop:
    """A plant with its feedback u = −F z."""

    plant: ActivePlant
    F: np.ndarray

    @property
    def A(self) -> np.ndarray:
        return self.plant.A - self.plant.Bu @ self.F

    def eigenvalues(self) -> np.ndarray:
        """All finite closed-loop eigenvalues [1/s]."""
        return descriptor_eig(self.A, self.plant.E, self.plant.n)[0]

    def modes(self, n_modes: int | None = 8, min_rotor_fraction: float = 0.5,
              min_frequency_hz: float = 1e-3, method: str = "auto") -> Modes:
        """Closed-loop rotor modes, as :func:`tpjb.rotor.modal.damped_modes` selects them (``method``
        as there: ``"auto"`` takes the eigenvalues of smallest |λ| by shift-invert ARPACK,
        :func:`descriptor_nearest`, for a big model and a bounded ``n_modes``)."""
        A, E, n = self.A, self.plant.E, self.plant.n
        if method not in ("auto", "dense", "arpack"):
            raise ValueError(f"method must be 'auto', 'dense' or 'arpack', got {method!r}")

        def dense() -> tuple[np.ndarray, np.ndarray]:
            lam, Z = descriptor_eig(A, E, n)
            return lam, Z[:n]

        if n_modes is not None and (method == "arpack" or (method == "auto" and A.shape[0] >= NEAREST_FROM)):
            def nearest(k: int) -> tuple[np.ndarray, np.ndarray]:
                lam, Z = descriptor_nearest(A, E, k)
                return lam, Z[:n]

            return nearest_modes(self.plant.sm, nearest, dense, A.shape[0], n_modes, min_rotor_fraction,
                                 min_frequency_hz)
        lam, Z = dense()
        ok = lam.imag > 2 * np.pi * min_frequency_hz
        return modes_from_eigen(self.plant.sm, lam[ok], Z[:, ok], n_modes, min_rotor_fraction)

    def forced(self, s: complex, f: np.ndarray) -> np.ndarray:
        """State amplitude z at s for a generalised force amplitude f (n,) on q."""
        return np.linalg.solve(s * self.plant.E - self.A, self.plant.Bf @ f)


def descriptor_eig(A: np.ndarray, E: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray]:
    """Finite eigenvalues and right eigenvectors of A z = λ E z with E = diag(I, M, I).

    The states differ in scale by many orders (metres against pascals), so the problem is solved in
    explicit form E⁻¹A with LAPACK's balancing when M is invertible; otherwise (massless pad
    coordinates) by QZ after a diagonal scaling of the states that balances A + E.
    """
    M = E[n:2 * n, n:2 * n]
    try:
        cho = sla.cho_factor(M)
    except np.linalg.LinAlgError:
        _, (d, _) = sla.matrix_balance(np.abs(A) + np.abs(E), permute=False, separate=True)
        lam, Z = sla.eig(A * d[None, :] / d[:, None], E * d[None, :] / d[:, None])
        ok = np.isfinite(lam)
        return lam[ok], d[:, None] * Z[:, ok]
    Ax = A.copy()
    Ax[n:2 * n] = sla.cho_solve(cho, A[n:2 * n])
    lam, Z = sla.eig(Ax)
    return lam, Z


def descriptor_nearest(A: np.ndarray, E: np.ndarray, k: int) -> tuple[np.ndarray, np.ndarray]:
    """The ``k`` eigenvalues of A z = λ E z of smallest |λ| and their eigenvectors (ARPACK,
    shift-invert at 0: ``A⁻¹E z = z/λ``, one LU of A), on the states balanced as in
    :func:`descriptor_eig`. ``LinAlgError`` for a singular A."""
    from scipy.sparse.linalg import LinearOperator, eigs

    _, (d, _) = sla.matrix_balance(np.abs(A) + np.abs(E), permute=False, separate=True)
    As, Es = A * d[None, :] / d[:, None], E * d[None, :] / d[:, None]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", sla.LinAlgWarning)
        lu = sla.lu_factor(As, check_finite=False)
    pivots = np.abs(np.diag(lu[0]))
    if not pivots.min() > SINGULAR_RTOL * pivots.max():
        raise np.linalg.LinAlgError("the closed-loop matrix is singular: no shift-invert at 0")
    N = A.shape[0]
    def op(v: np.ndarray) -> np.ndarray:
        return sla.lu_solve(lu, Es @ np.ravel(v), check_finite=False)

    mu, Z = eigs(LinearOperator((N, N), matvec=op, dtype=float), k=min(int(k), N - 2), which="LM",
                 v0=np.ones(N), tol=1e-13)
    ok = np.abs(mu) > 0
    return 1.0 / mu[ok], d[:, None] * Z[:, ok]


@dataclass(frozen=True)
class ActiveResponse:
    """Closed-loop synchronous unbalance response at one speed.

    Attributes
    ----------
    speed_rpm : speed
    X, Y : complex amplitudes at the probe [m]
    pressure : (n_u,) complex pad pressure perturbation amplitudes [Pa]
    headroom : (n_u,) allowed amplitude of each pad's valve about its bias [Pa]
    """

    speed_rpm: float
    X: complex
    Y: complex
    pressure: np.ndarray
    headroom: np.ndarray

    @property
    def amplitude_pkpk(self) -> float:
        """Major-axis peak-to-peak amplitude [m]."""
        return float(abs(self.X + 1j * self.Y) + abs(self.X - 1j * self.Y))

    @property
    def saturated(self) -> bool:
        """True where a valve would leave its pressure limits (the linear result is then invalid)."""
        return bool(np.any(np.abs(self.pressure) > self.headroom))


def closed_loop_unbalance(loop: ClosedLoop, system: RotorSystem, unbalances: Sequence[Unbalance],
                       probe_node: int) -> ActiveResponse:
    """Synchronous response of a closed loop at its speed (forces as in :mod:`tpjb.rotor.unbalance`)."""
    sm = loop.plant.sm
    rot = system.rotor
    w = sm.omega
    f_rot = np.zeros(rot.n_dofs, complex)
    for u in unbalances:
        a = u.magnitude * w**2 * np.exp(1j * u.phase)
        f_rot[rot.dof(u.node, "x")] += a
        f_rot[rot.dof(u.node, "y")] += -1j * a
    f = np.zeros(loop.plant.n, complex)
    f[:sm.n_rotor] = sm.T.T @ f_rot
    z = loop.forced(1j * w, f)
    q = sm.rotor_shape(z[:loop.plant.n])
    head = np.concatenate([np.full(b.n_pads, b.valve.headroom(b.p_bias)) for b in loop.plant.bearings])
    return ActiveResponse(speed_rpm=sm.speed_rpm, X=complex(q[rot.dof(probe_node, "x")]),
                          Y=complex(q[rot.dof(probe_node, "y")]), pressure=loop.plant.Cp @ z,
                          headroom=head)


def active_supports(system: RotorSystem, names: Sequence[str] | None) -> list[int]:
    """Indices of the active supports: the named ones, or every load-carrying bearing (None)."""
    labels = [s.name or f"support{i + 1}" for i, s in enumerate(system.supports)]
    if names is None:
        return [i for i, s in enumerate(system.supports) if s.carries_load]
    missing = [n for n in names if n not in labels]
    if missing:
        raise ValueError(f"active bearings {missing} are not supports of the rotor (supports {labels})")
    return [labels.index(n) for n in names]


def closed_loop(system: RotorSystem, speed_rpm: float, controller,
                control_for: Callable[[int, float, float, float], ControlCoefficients],
                extra: Sequence[tuple[int, BearingCoefficients]] = (),
                designs: dict | None = None) -> ClosedLoop:
    """The closed loop of a controller (:class:`tpjb.config.controller.Controller`) at one speed.

    Parameters
    ----------
    system : the rotor on its supports
    speed_rpm : speed [rpm]; the supports are evaluated at the controller's bias pressure
    controller : valve, law, active bearings and bias pressure
    control_for : ``(support index, speed_rpm, load_n, p_inj_bar) -> ControlCoefficients`` of that
        support's full coefficient set (e.g. :func:`tpjb.bearing.control.control_coefficients` of
        the support's solved result)
    extra : additional (node, coefficients) in the plant only, e.g. destabilising cross-coupling
        (the LQR is designed on the nominal model)
    designs : a cache of LQR designs per (speed, controller): the design does not depend on
        ``extra``, so a sweep over cross-coupling at one speed solves one Riccati equation
    """
    p_bar = controller.p_bias / 1e5
    coefs = system.coefficients(speed_rpm, p_bar)
    sm = system.matrices(speed_rpm, p_bar, coefficients=coefs, extra=extra)
    loads = system.loads_n
    idx = active_supports(system, controller.bearings)
    controls = {i: control_for(i, speed_rpm, float(loads[i]), p_bar) for i in idx}
    for i, cc in controls.items():
        if cc.dofs != coefs[i].dofs:
            raise ValueError(f"control coefficients of support {i + 1} have dofs {cc.dofs[:4]}…, the "
                             f"support's coefficient set {coefs[i].dofs[:4]}…")
    plant = active_plant(sm, [active_bearing(system, sm, i, controls[i], controller.valve, controller.p_bias)
                              for i in idx])
    law = controller.law
    if hasattr(law, "kp"):
        return ClosedLoop(plant, pd_gain(plant, law.kp, law.kd))
    key = (float(speed_rpm), controller)   # a frozen dataclass: equal content, same design
    if designs is not None and key in designs:
        return ClosedLoop(plant, lqr_feedback(plant, designs[key]))
    w = None if law.design_frequency_hz is None else 2 * np.pi * law.design_frequency_hz
    sm_r = system.matrices(speed_rpm, p_bar, reduced=True, frequency=w, coefficients=coefs)
    design_bearings = []
    for i in idx:
        Kr, Br = controls[i].condensed()
        design_bearings.append(active_bearing(system, sm_r, i, ControlCoefficients(("x", "y"), Br, Kr),
                                              controller.valve, controller.p_bias))
    design = active_plant(sm_r, design_bearings)
    Q, R = state_weights(design, law.displacement_scale, law.velocity_scale, law.pressure_scale)
    lqr = lqr_gain(design, Q, R)
    if designs is not None:
        designs[key] = lqr
    return ClosedLoop(plant, lqr_feedback(plant, lqr))


def solved_control(system: RotorSystem) -> Callable[[int, float, float, float], ControlCoefficients]:
    """``control_for`` of supports solved by the bearing solver (:class:`tpjb.rotor.bearings.SolvedBearing`),
    or read from a database that stores them (:class:`tpjb.rotor.sources.GridBearing` with ``B``).

    The control coefficients are taken at the same cached equilibrium as the support's K and C
    (isothermal physics); with a ``table_rpm`` they are interpolated linearly in speed like the
    coefficient sets (held outside the table).
    """
    from tpjb.bearing.control import control_coefficients

    def control_for(i: int, speed_rpm: float, load_n: float, p_inj_bar: float) -> ControlCoefficients:
        model = system.supports[i].model
        if getattr(model, "B", None) is not None:          # a database with its control coefficients
            return model.control(speed_rpm, load_n, p_inj_bar)
        if not hasattr(model, "result"):
            raise ValueError(f"support {i + 1} is not solved by the bearing solver: give its control "
                             "coefficients explicitly")
        speed = max(float(speed_rpm), float(getattr(model, "min_speed_rpm", 0.0)))

        def at(s: float) -> ControlCoefficients:
            res = model.result(s, load_n, p_inj_bar)
            return control_coefficients(res, viscosity_pa_s=model.viscosity_pa_s)

        table = getattr(model, "table_rpm", None)
        if table is None:
            return at(speed)
        sp = np.asarray(table, float)
        s = float(np.clip(speed, sp[0], sp[-1]))
        k = int(np.clip(np.searchsorted(sp, s) - 1, 0, sp.size - 2))
        t = (s - sp[k]) / (sp[k + 1] - sp[k])
        a, b = at(sp[k]), at(sp[k + 1])
        return ControlCoefficients(dofs=a.dofs, B=(1 - t) * a.B + t * b.B, K=(1 - t) * a.K + t * b.K)

    return control_for


def closed_loop_modes(system: RotorSystem, controller,
                      control_for: Callable[[int, float, float, float], ControlCoefficients],
                      nodes: Sequence[int], n_modes: int | None = 8) -> Callable[[float, float], Modes]:
    """``modes(speed_rpm, q_n_m)`` of the closed loop, Q shared by ``nodes`` (:mod:`tpjb.rotor.onset`)."""
    nodes = list(nodes)
    designs: dict = {}

    def modes(speed_rpm: float, q_n_m: float) -> Modes:
        extra = [(nd, cross_coupling(q_n_m / len(nodes))) for nd in nodes]
        return closed_loop(system, speed_rpm, controller, control_for, extra, designs).modes(n_modes)

    return modes


__all__ = ["ServoValve", "ActiveBearing", "ActivePlant", "ClosedLoop", "LQRDesign", "ActiveResponse",
           "active_bearing", "active_plant", "pd_gain", "state_weights", "lqr_gain", "lqr_feedback",
           "riccati",
           "closed_loop_unbalance", "descriptor_eig", "descriptor_nearest", "active_supports", "closed_loop",
           "closed_loop_modes", "solved_control"]
