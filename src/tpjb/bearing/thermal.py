"""THD outer loop: temperature → viscosity → equilibrium → energy + mixing (paper §3 steps 2–4;
docs/theory/energy.md).

One outer iteration:

1. viscosity at the Reynolds solver's Gauss points from the current nodal temperatures,
   μ_g = μ(T_g) with T interpolated (:mod:`tpjb.film.viscosity`, paper eq. 5);
2. static equilibrium of journal and pads with that viscosity frozen
   (:func:`tpjb.bearing.equilibrium.solve_equilibrium`, started from the previous position);
3. the film energy equation of every pad (:class:`tpjb.film.energy.FilmEnergy`, one factorisation
   per pad) iterated with the groove mixing balance around the bearing
   (:func:`tpjb.film.mixing.iterate_mixing`, to 0.01 K);
4. relaxation T ← T + ω (T_new − T) (adiabatic film: ω = 0.8 to start, 7 outer iterations at
   9000 rpm against 12 with 0.5 and 9 with 1.0 on the paper bearing; the wall models set their own
   start, the cross-film model ω = 1), halved whenever the RMS update grows by half
   and raised again (×1.5, up to its start value) after three shrinking updates in a row — a spike
   early on does not leave the loop creeping at the smallest ω; from the seventh iteration on,
   each energy solve is an implicit pseudo-time step of two transit times from the current
   temperature (``pseudo_time_transits``), which settles the slow
   stagnation zone an injection hole makes at a leading edge;
5. from the third iteration on, Anderson mixing (depth 5, :class:`~tpjb.bearing.accelerator.Anderson`)
   of the film, groove
   and shaft temperatures replaces the relaxed update: the least-squares combination of the last
   five residuals, a multisecant quasi-Newton step that settles the slow stagnation-zone mode in
   10–25 iterations where the relaxed loop needed 30–130 at 40 bar (docs/theory/energy.md §9).

Converged when the RMS of T_new − T over all film nodes is below ``tol_temperature`` (0.05 K), its
largest nodal value below ``tol_temperature_max`` (1 K) and the change of the coordinates between
outer iterations below ``tol_position`` (1e-4) × their natural scale (C_b for lengths, C_b/R_piv
for tilts). The three are consistent: an RMS change of 0.05 K changes μ by β ΔT ≈ 1.5e-3 and the
positions by ~1e-4 C_b (measured on the paper bearing: with 1e-5 the loop spent 20–40 more
iterations moving the journal by nanometres). A point that does not converge is returned with
``converged = False`` and the reason.

``thd`` physics: rigid, adiabatic, non-conducting pads and no thermal growth (the film's energy
equation is adiabatic, as the paper's). The shaft temperature (for the ETHD growth) is the
area-mean film temperature over all pads (paper §2.4).

Assumptions (documented, docs/theory/energy.md): each groove receives Q_s / n_pads of fresh supply at
T_s; the injected oil comes from a separate line at T_inj (default T_s), so it is not subtracted
from the groove supply; T_inj also sets μ_inj.
"""

from __future__ import annotations

import logging
import math
import time
import warnings
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from tpjb.bearing.accelerator import ANDERSON_DEPTH, Anderson, ConvergenceMonitor, Relaxation
from tpjb.bearing.equilibrium import Equilibrium, FilmConditions, solve_equilibrium
from tpjb.bearing.model import BearingModel
from tpjb.bearing.point import (
    OperatingPoint,
    StartState,
    bearing_model,
    mirrored,
    result_from_equilibrium,
    start_coordinates,
    two_level_equilibrium,
)
from tpjb.bearing.walls import WallModel
from tpjb.config.bearing import INFLOW_STREAMS
from tpjb.film.energy import EnergySolution, FilmEnergy, OilThermal
from tpjb.film.mixing import MixingResult, StarvationWarning, iterate_mixing
from tpjb.film.viscosity import ViscosityLaw, viscosity_law

log = logging.getLogger(__name__)

#: initial relaxation factor ω of the adiabatic film's temperature update (wall models set their own)
ADIABATIC_RELAXATION = 0.8


@dataclass
class ThermalState:
    """Result of the THD loop at one operating point.

    Attributes
    ----------
    equilibrium : last static equilibrium (position, pressure, coefficients).
    T : (P, n) nodal film temperature per pad [°C].
    T_mix : (P,) leading-edge (groove) temperature of each pad [°C].
    energies : per-pad :class:`EnergySolution` of the last energy solve.
    mixing : last :class:`MixingResult`.
    mu_g : (P, ne, nq) viscosity at the Reynolds Gauss points used for the last equilibrium [Pa s].
    converged, iterations, message : outcome of the outer loop.
    history : one dict per outer iteration (``dT_k``, ``dX``, ``T_max_c``, ``newton``, ``mixing``).
    """

    equilibrium: Equilibrium
    T: np.ndarray
    T_mix: np.ndarray
    energies: list[EnergySolution]
    mixing: MixingResult
    mu_g: np.ndarray
    converged: bool
    iterations: int
    message: str
    history: list[dict[str, float]] = field(default_factory=list)
    walls: dict[str, Any] = field(default_factory=dict)
    convergence: dict[str, Any] = field(default_factory=dict)   # ConvergenceMonitor.summary()

    @property
    def T_max_c(self) -> float:
        """Maximum film temperature over all pads [°C] (across the film too, for the cross-film
        model, whose ``T`` holds the thickness-averaged field)."""
        return float(max(self.T.max(), max(e.T_max_c for e in self.energies)))

    @property
    def T_mean_c(self) -> float:
        """Area-mean film temperature over all pads [°C] (= the shaft temperature)."""
        return float(np.mean([e.T_mean_c for e in self.energies]))

    def summary(self) -> dict[str, Any]:
        """Per-pad temperatures, flows and powers for the JSON result (SI, °C)."""
        e = self.energies
        return {
            "T_leading_edge_c": [float(t) for t in self.T_mix],
            "T_trailing_edge_c": [float(s.trailing.T_out_c) for s in e],
            "T_pad_max_c": [float(s.T_max_c) for s in e],
            "T_shaft_c": self.T_mean_c,
            "dissipation_w": [float(s.dissipation) for s in e],
            "shaft_power_w": [float(s.shaft_power) for s in e],
            "flow_leading_m3_s": [float(s.leading.inflow) for s in e],
            "flow_trailing_m3_s": [float(s.trailing.outflow) for s in e],
            "flow_side_m3_s": [float(s.side.outflow) for s in e],
            "flow_injected_m3_s": [float(s.injected_flow) for s in e],
            "flow_drained_m3_s": [float(s.drained_flow) for s in e],
            "flow_supplied_m3_s": [float(g.Q_supply_used) for g in self.mixing.grooves],
            "groove_starved": [bool(g.starved) for g in self.mixing.grooves],
            "energy_residual": [float(s.energy_residual()) for s in e],
            # net outflow − net injection of the pressure field: nonzero where Gumbel clipping or
            # Swift–Stieber cavitation breaks continuity; it leaves ρc_p × (this) × ΔT in the balance
            "mass_residual_m3_s": [float(s.mass_residual()) for s in e],
            "outer_iterations": self.iterations,
            "mixing_sweeps": self.mixing.iterations,
            "converged": self.converged,
            "message": self.message,
            # what convergence means here and where the last iteration stood (largest and RMS
            # temperature change, scaled coordinate change, wall-state change)
            "convergence": self.convergence,
            **self.walls,
        }


def oil_thermal(model: BearingModel) -> OilThermal:
    """The bearing file's oil as :class:`OilThermal`."""
    o = model.bearing.oil
    return OilThermal(o.density, o.specific_heat, o.conductivity)


def injection_temperature(model: BearingModel) -> float:
    """T_inj [°C]: the file's ``injection.temperature_c`` or the supply temperature."""
    b = model.bearing
    T = b.injection.temperature_c if b.injection is not None else None
    return float(b.oil.supply_temperature_c if T is None else T)


def thermal_equilibrium(model: BearingModel, *, surface_speed: float, load: float, load_angle: float,
                        injection_pressure: float = 0.0, cavitation: str = "gumbel",
                        X0: np.ndarray | None = None, first_equilibrium: Equilibrium | None = None,
                        relaxation: float | None = None, min_relaxation: float = 0.2,
                        tol_temperature: float = 0.05, tol_temperature_max: float = 1.0,
                        tol_position: float = 1e-4, tol_equilibrium: float = 1e-6,
                        max_iter: int = 60,
                        extra_thickness: np.ndarray | None = None,
                        energy_options: dict[str, Any] | None = None,
                        growth: Callable[[np.ndarray, np.ndarray, float], np.ndarray] | None = None,
                        walls: WallModel | None = None,
                        pseudo_time_transits: float | None = 2.0, pseudo_time_after: int = 6,
                        T0: tuple[np.ndarray, np.ndarray] | None = None,
                        anderson: int = ANDERSON_DEPTH, anderson_after: int = 2,
                        ) -> ThermalState:
    """THD equilibrium of one operating point (module docstring; the options' measured effects on
    the paper bearing are in docs/theory/energy.md §9).

    Parameters
    ----------
    model : discrete bearing (mesh, Reynolds system, pad modes).
    surface_speed : U = ΩR [m/s]. load : W [N] acting in direction ``load_angle`` [rad from +x].
    injection_pressure : P_inj [Pa] (ignored without holes).
    cavitation : ``gumbel`` or ``reynolds`` (passed to the Reynolds solver).
    X0 : start coordinates (default: the equilibrium at μ(T_s), tilts bracketed).
    first_equilibrium : an already solved equilibrium at μ(T_s) to start from (e.g. the lead's
        two-level solve); skips step 2 of the first iteration.
    relaxation : initial ω of the temperature update (default: the wall model's ``relaxation``,
        :data:`ADIABATIC_RELAXATION` for the adiabatic film), adapted on the RMS update down to
        ``min_relaxation`` (:class:`~tpjb.bearing.accelerator.Relaxation`).
    tol_temperature : [K], bound on the RMS (over all film nodes) of the temperature update.
    tol_temperature_max : [K], bound on its largest nodal value (and on the wall-state update): a
        stagnation-zone node may wobble by tenths of a kelvin while everything else is settled; the
        largest change left is reported in ``message`` and in ``history``.
    tol_position : relative to the natural scale of each coordinate (module docstring).
    tol_equilibrium : residual tolerance of the inner equilibria (scaled as in
        :func:`~tpjb.bearing.equilibrium.solve_equilibrium`); the converged state is polished to
        1e-9 once at the end.
    max_iter : outer iterations.
    extra_thickness : (P, n) fixed thermal distortion/growth added to h [m] (ETHD hook).
    energy_options : keywords for :class:`FilmEnergy` (e.g. ``discontinuity_capturing``,
        ``backflow_tolerance``); each pad's previous inflow nodes are passed as ``leading_hint``,
        so a ``backflow_tolerance`` acts with hysteresis.
    growth : ETHD hook, ``growth(T, T_mix, T_shaft) -> extra_thickness`` (P, n) [m], called after
        every temperature update (nodal film, groove and shaft temperatures [°C]); its result
        replaces ``extra_thickness`` for the next equilibrium (:mod:`tpjb.bearing.thermoelastic`).
    pseudo_time_transits : from iteration ``pseudo_time_after`` + 1 on, each averaged energy solve
        is one implicit-Euler step of Δt = this many transit times R α0/U from the current
        temperature (the steady solution is unchanged; it damps slow stagnation zones); None =
        steady solves.
    pseudo_time_after : outer iterations solved steady before the pseudo-time steps start.
    T0 : start temperatures (film (P, n), grooves (P,)) [°C] (default: the supply temperature).
    anderson : depth of the Anderson mixing of the loop's state (film, groove and shaft
        temperatures, and the wall state where the wall model's ``anderson`` is true; otherwise the
        loop runs relaxed); 0 = plain relaxation (:class:`_OuterUpdate`).
    anderson_after : outer iterations with the plain relaxed update before the mixing starts.
    walls : two-way wall model (:class:`~tpjb.bearing.walls.WallModel`: conductive or cross-film)
        or None for the adiabatic film; convergence then also needs its state to settle.
    """
    b = model.bearing
    P, mesh, rs = model.n_pads, model.mesh, model.reynolds
    law: ViscosityLaw = viscosity_law(b.oil.viscosity_points)
    Ts = float(b.oil.supply_temperature_c)
    inj = b.pad_injection(injection_pressure)           # holes, orifice state (μ_inj) and T_inj
    scale_x = model.coordinate_scales()
    opts = dict(energy_options or {})
    hints: list[np.ndarray | None] = [None] * P
    T = np.full((P, mesh.n_nodes), Ts) if T0 is None else np.array(T0[0], dtype=float)
    T_mix = np.full(P, Ts) if T0 is None else np.array(T0[1], dtype=float)
    X = None if X0 is None else np.array(X0, dtype=float)
    history: list[dict[str, float]] = []
    converged, message = False, f"THD loop did not converge in {max_iter} outer iterations"
    eq, energies, mix, place, it = first_equilibrium, [], None, "", 0
    mu_g = law(rs.at_gauss(T))
    if relaxation is None:
        relaxation = walls.relaxation if walls is not None else ADIABATIC_RELAXATION
    update = _OuterUpdate(Anderson(anderson) if anderson and (walls is None or walls.anderson) else None,
                          Relaxation(relaxation, min_relaxation), walls, anderson_after, T_mix,
                          float(np.mean(T)))
    monitor = ConvergenceMonitor(float(tol_temperature), float(tol_temperature_max), float(tol_position),
                                 float(tol_equilibrium), int(max_iter))
    dt_pseudo = (None if not pseudo_time_transits
                 else float(pseudo_time_transits) * mesh.arc_length / abs(surface_speed))
    for it in range(1, max_iter + 1):
        mu_g = law(rs.at_gauss(T))
        cond = FilmConditions(surface_speed=surface_speed, viscosity=mu_g,
                              injection=None if inj is None else inj.state, cavitation=cavitation,
                              extra_thickness=extra_thickness)
        if not (it == 1 and first_equilibrium is not None):
            eq = solve_equilibrium(model, cond, load=load, load_angle=load_angle, X0=X,
                                   scan_tilts=X is None, coefficients=False, tol=tol_equilibrium,
                                   jacobian=eq.K_film if (eq is not None and X is not None) else None)
        assert eq is not None
        if not eq.converged:
            message = f"equilibrium failed at outer iteration {it}: {eq.message}"
            break
        dX = math.inf if X is None else float(np.max(np.abs((eq.X - X) / scale_x)))
        X = eq.X.copy()
        last = history[-1] if (history and update.plain) else None
        if last is not None and monitor.met(dT=last["dT_k"], dT_rms=last["dT_rms_k"], dX=dX,
                                            dW=last["dT_walls_k"]):
            # this equilibrium barely moved from the one the last temperatures were solved on, and
            # those temperatures — taken as solved (a plain update, ω = 1 and no mixing: the cross-
            # film model's) — had settled: it agrees with the state it was solved for (T, and the
            # distortion made from it), so no energy solve is needed
            monitor.check(it, dT=last["dT_k"], dT_rms=last["dT_rms_k"], dX=dX, dW=last["dT_walls_k"])
            converged, message = True, _converged_message(last["dT_k"], last["dT_rms_k"],
                                                          tol_temperature, place)
            eq = _polished(model, eq, cond, load, load_angle)
            break
        steps = dt_pseudo is not None and it > pseudo_time_after
        if steps and it == pseudo_time_after + 1:
            update.restart()         # the map changes (steady → pseudo-time): old secants are stale
        pads = _energy_problems(model, walls, eq.state, law(T), T, hints, opts, it,
                                dt_pseudo if steps else None, surface_speed, inj)
        hints = [getattr(fe, "dirichlet_leading", None) for fe in pads]
        mix = _mixed(pads, b, T_mix)
        energies = mix.solutions
        T_new = np.stack([s.T_c for s in energies])
        dT, dT_rms, place = _largest_change(mesh, T_new, T)
        T_mix = mix.T_mix_c.copy()
        T, T_mix, T_shaft, dW = update.advance(it, T, T_new, T_mix, dT_rms, pads, energies)
        if growth is not None:
            extra_thickness = growth(T, T_mix, T_shaft)
        history.append({"dT_k": dT, "dX": dX, "T_max_c": float(T_new.max()), "omega": update.omega,
                        "newton": float(eq.iterations), "mixing": float(mix.iterations),
                        "dT_walls_k": dW, "dT_rms_k": dT_rms})
        log.info("THD iteration %d: max|dT| = %.3g K (rms %.3g K), dX = %.3g, T_max = %.2f C, ω = %.2g",
                 it, dT, dT_rms, dX, T_new.max(), update.omega)
        if monitor.check(it, dT=dT, dT_rms=dT_rms, dX=dX, dW=dW):
            converged, message = True, _converged_message(dT, dT_rms, tol_temperature, place)
            T = T_new
            eq = _polished(model, eq, cond, load, load_angle)
            break
        if not np.all(np.isfinite(T)):
            message = f"non-finite temperature at outer iteration {it}"
            break
    if mix is None or eq is None:
        raise RuntimeError(message)
    if not converged and history and message.startswith("THD loop did not converge"):
        message += (f" (last max |dT| = {history[-1]['dT_k']:.3g} K at {place}; "
                    f"relaxation {update.omega:.2g})")
    monitor.reason = message
    if not mix.converged:
        message += "; groove mixing not converged"
    _warn_starved(mix)
    wall_info = walls.summary(energies) if walls is not None else {"film_walls": "adiabatic"}
    return ThermalState(equilibrium=eq, T=T, T_mix=T_mix, energies=energies, mixing=mix, mu_g=mu_g,
                        converged=converged, iterations=it, message=message, history=history,
                        walls=wall_info, convergence=monitor.summary())


class _OuterUpdate:
    """The outer loop's state update (:mod:`tpjb.bearing.accelerator`): relaxed, or — from iteration
    ``after`` + 1 on, with an ``acc`` — Anderson-mixed over everything the next iteration depends
    on: film, groove and shaft temperatures, and the wall state where the wall model is mixed along.
    Each Anderson step is bounded by three relaxed steps (at least 1 K); the history restarts when
    the residual grows by half or the pseudo-time steps begin."""

    def __init__(self, acc: Anderson | None, relax: Relaxation, walls: WallModel | None, after: int,
                 T_mix: np.ndarray, T_shaft: float) -> None:
        self.acc, self.relax, self.walls, self.after = acc, relax, walls, int(after)
        self.x_mix, self.x_shaft = T_mix.copy(), float(T_shaft)
        self.omega = relax.omega
        self.plain = False       # whether the last update took the new solution as it was (ω = 1)

    def restart(self) -> None:
        if self.acc is not None:
            self.acc.reset()

    def advance(self, it: int, T: np.ndarray, T_new: np.ndarray, T_mix: np.ndarray, dT_rms: float,
                pads: list, energies: list) -> tuple[np.ndarray, np.ndarray, float, float]:
        """The next (T, T_mix, T_shaft) from the new film solution and the largest change of the
        wall state [K] (its update runs first, from the new film state)."""
        walls = self.walls
        dW = 0.0
        if walls is not None:
            x_walls = walls.state()
            dW = walls.update(T_new, T_mix, pads, solutions=energies)
            g_walls = walls.state()
        omega = self.omega = self.relax.update(dT_rms)      # adaptive, on the RMS update
        T_shaft = walls.T_journal if walls is not None else float(np.mean([e.T_mean_c for e in energies]))
        self.plain = not (self.acc is not None and it > self.after) and omega == 1.0
        if self.acc is not None and it > self.after:
            n_ws = x_walls.size if walls is not None else 0
            x = np.concatenate([T.ravel(), self.x_mix, [self.x_shaft], x_walls if n_ws else []])
            f = np.concatenate([(T_new - T).ravel(), T_mix - self.x_mix, [T_shaft - self.x_shaft],
                                g_walls - x_walls if n_ws else []])
            s = self.acc.step(x, f, omega, bound=max(3.0 * omega * float(np.abs(f).max()), 1.0))
            P = T_mix.size
            T = T + s[:T.size].reshape(T.shape)
            self.x_mix = self.x_mix + s[T.size:T.size + P]
            self.x_shaft = self.x_shaft + float(s[T.size + P])
            T_mix, T_shaft = self.x_mix.copy(), self.x_shaft
            if n_ws:
                walls.set_state(x_walls + s[T.size + P + 1:])
        else:
            T = T + omega * (T_new - T)
            self.x_mix, self.x_shaft = T_mix.copy(), T_shaft
            if walls is not None:
                walls.set_state(x_walls + omega * (g_walls - x_walls))
        return T, T_mix, T_shaft, dW


def _energy_problems(model: BearingModel, walls: WallModel | None, st: Any, mu_nodal: np.ndarray,
                     T: np.ndarray, hints: list, opts: dict[str, Any], it: int, step: float | None,
                     surface_speed: float, inj: Any) -> list:
    """Each pad's energy problem for the frozen film state ``st``: the wall model's (its own wall
    conditions) or the adiabatic averaged film; ``step`` the pseudo-time step [s] or None."""
    mesh, oil = model.mesh, oil_thermal(model)
    opts_it = opts if it > 1 else {**opts, "backflow_tolerance": 0.0}   # strict at first
    film_kw = [dict(T_guess=T[k] if it > 1 else None, leading_hint=hints[k], **opts_it,
                    **({"time_step": step, "T_previous_c": T[k]} if step is not None else {}))
               for k in range(model.n_pads)]
    if walls is not None:
        return [walls.make_energy(k, mesh, st.h[k], st.p[k], mu_nodal[k], surface_speed, oil, inj,
                                  p_injection=st.p_raw[k], film_options=film_kw[k])
                for k in range(model.n_pads)]
    return [FilmEnergy.from_keywords(mesh, st.h[k], st.p[k], mu_nodal[k], surface_speed, oil, inj,
                                     p_injection=st.p_raw[k], **film_kw[k]) for k in range(model.n_pads)]


def _mixed(pads: list, bearing: Any, T_mix: np.ndarray) -> MixingResult:
    """The pads' energy solutions iterated with the groove mixing balance (starvation is reported
    once, at the end of the loop)."""
    P, oil = len(pads), bearing.oil
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", StarvationWarning)
        return iterate_mixing(lambda k, Tle: pads[k].solve(Tle), P, float(oil.supply_temperature_c),
                              oil.supply_flow / P, model=bearing.thermal.mixing,
                              carry_over=bearing.thermal.hot_oil_carry_over, T_start_c=T_mix)


def _converged_message(dT: float, dT_rms: float, tol_temperature: float, place: str) -> str:
    """``converged``, with the largest temperature change where it is above the RMS tolerance."""
    if dT < tol_temperature:
        return "converged"
    return f"converged (RMS temperature change {dT_rms:.2g} K; the largest, {dT:.2g} K, at {place})"


def _largest_change(mesh: Any, T_new: np.ndarray, T: np.ndarray) -> tuple[float, float, str]:
    """Largest and RMS nodal change of the film temperature [K] and where the largest is."""
    d = np.abs(T_new - T)
    k, n = np.unravel_index(int(np.argmax(d)), d.shape)
    y, z = mesh.nodes[n]
    return (float(d[k, n]), float(np.sqrt(np.mean(d**2))),
            f"pad {k + 1}, y = {y * 1e3:.2f} mm, z = {z * 1e3:.2f} mm")


def _polished(model: BearingModel, eq: Equilibrium, cond: FilmConditions, load: float,
              load_angle: float) -> Equilibrium:
    """The converged equilibrium polished to the solver's own tolerance (1e-9) where the loop's
    looser one left it."""
    if eq.residual <= 1e-9:
        return eq
    polished = solve_equilibrium(model, cond, load=load, load_angle=load_angle, X0=eq.X,
                                 scan_tilts=False, coefficients=False)
    return polished if polished.converged else eq


def _warn_starved(mix: MixingResult) -> None:
    starved = [k + 1 for k, g in enumerate(mix.grooves) if g.starved]
    if starved:
        warnings.warn(f"groove(s) feeding pad(s) {starved} starved: the pads draw more oil than "
                      "the upstream pad and the supply provide", StarvationWarning, stacklevel=3)


def solve_point_thd(bearing, *, speed_rpm: float, load_n: float, load_angle_deg: float = 270.0,
                    p_inj_bar: float = 0.0, cavitation: str = "gumbel", modes=None,
                    thermal_growth=None, physics: str = "thd", start: StartState | None = None,
                    **options: Any):
    """``solve_point`` for ``physics="thd"``: a :class:`tpjb.bearing.point.BearingResult` with the
    temperature outputs filled in (``T_max_c``, ``T_mean_c``, ``thermal``, ``fields["temperature"]``).

    The first equilibrium is the lead's two-level isothermal solve at μ(T_s); the loop then runs on
    the bearing's own mesh. ``options`` go to :func:`thermal_equilibrium`. ETHD
    (:func:`tpjb.bearing.ethd.solve_point_ethd`) passes flexible pad ``modes`` and a
    ``thermal_growth`` model (:class:`tpjb.bearing.thermoelastic.BearingThermalGrowth`), whose
    conduction/distortion is re-evaluated at every temperature update.

    ``start`` (a neighbour's ``result.start_state``): the loop starts from its coordinates and
    temperatures (film, grooves, wall state, thermal distortion) instead of the isothermal
    two-level equilibrium; the result's ``start_state`` carries this point's for the next one.
    """
    op = OperatingPoint.from_user(speed_rpm, load_n, load_angle_deg, p_inj_bar)
    solved, sign, load_angle = bearing, 1.0, op.load_angle
    if bearing.rotation == "cw":
        solved, sign, load_angle = mirrored(bearing), -1.0, -op.load_angle
    model = bearing_model(solved, "fine", modes)
    bearing_model(solved, "coarse")
    t0 = time.perf_counter()
    last_growth: list[Any] = []
    last_args: list[Any] = []
    walls = thermal_growth if isinstance(thermal_growth, WallModel) else None   # two-way wall models
    if walls:
        options["walls"] = walls
    if thermal_growth is not None:
        def growth(T: np.ndarray, T_mix: np.ndarray, T_shaft: float) -> np.ndarray:
            # inside the loop only the distortion is needed; the pad outputs follow at the end
            g = thermal_growth.growth(T, T_mix, T_shaft, outputs=False)
            last_growth[:] = [g]
            last_args[:] = [(T.copy(), T_mix.copy(), T_shaft)]
            return g.extra_thickness

        options["growth"] = growth
    law = viscosity_law(bearing.oil.viscosity_points)
    Ts = bearing.oil.supply_temperature_c
    inj = bearing.injection_state(op.injection_pressure)
    U = op.speed * bearing.journal_radius
    cond0 = FilmConditions(surface_speed=U, viscosity=float(law(Ts)), injection=inj,
                           cavitation=cavitation)
    restart: dict[str, Any] = {}
    if start is not None:
        eq0 = None
        th0 = start.thermal or {}
        restart["X0"] = start_coordinates(model, np.asarray(start.X, dtype=float))
        if th0.get("T") is not None:
            restart["T0"] = (np.array(th0["T"], dtype=float), np.array(th0["T_mix"], dtype=float))
        if th0.get("extra_thickness") is not None and thermal_growth is not None:
            restart["extra_thickness"] = np.array(th0["extra_thickness"], dtype=float)
        if walls and th0.get("walls") is not None:
            walls.set_state(np.array(th0["walls"], dtype=float))
    else:
        eq0 = two_level_equilibrium(solved, cond0, op.load, load_angle, modes)
        restart["X0"] = eq0.X if eq0.converged else None
        if eq0.converged:      # the loop's first equilibrium (at μ(T_s), no distortion yet) is this one
            restart["first_equilibrium"] = eq0
    base_X = restart["X0"]
    # the bearing file's leading-edge inflow (thermal.inflow_streams) unless the caller sets one
    energy_opts = {"two_stream": INFLOW_STREAMS[bearing.thermal.inflow_streams],
                   **(options.get("energy_options") or {})}
    options["energy_options"] = energy_opts
    strong = energy_opts.get("inflow", "weak") == "strong"
    may_retry = (inj is not None and op.injection_pressure > 0
                 and not (strong and "backflow_tolerance" in energy_opts)
                 and "pseudo_time_transits" not in options)
    first = dict(options)
    if may_retry:     # converging points settle in 7-25 iterations; do not spend 60 on a wobble
        first["max_iter"] = min(int(options.get("max_iter", 60)), 30)
    th = thermal_equilibrium(model, surface_speed=U, load=op.load, load_angle=load_angle,
                             injection_pressure=op.injection_pressure, cavitation=cavitation,
                             **restart, **first)
    if not th.converged and may_retry and base_X is not None:
        # where injected oil meets the leading-edge inflow the slow, hot stagnation zone can keep
        # the loop from settling; go on from where the first attempt stopped (everything else is
        # settled by then) with pseudo-time steps of one transit and half the relaxation (strong
        # inflow: also hold weak leading-edge backflow at the groove temperature, with hysteresis)
        retry = {**options, "pseudo_time_transits": 1.0, "pseudo_time_after": 0,
                 "relaxation": 0.5, "max_iter": max(int(options.get("max_iter", 60)), 100)}
        how = "pseudo-time steps of one transit, relaxation 0.5"
        if strong:
            retry["energy_options"] = {**energy_opts, "backflow_tolerance": 1.0}
            how += ", leading-edge backflow weaker than Uh/2 held at the groove temperature"
        # Anderson-mixed first; where that wobbles too (its secants straddle a stagnation node
        # that keeps switching), the relaxed continuation of session 4, from where it stopped
        attempts = [(retry, how)]
        if int(retry.get("anderson", ANDERSON_DEPTH)) > 0:
            attempts.append(({**retry, "anderson": 0}, how + ", without Anderson mixing"))
        for opts_k, how_k in attempts:
            X_from = th.equilibrium.X if th.equilibrium.converged else base_X
            if last_growth:
                opts_k["extra_thickness"] = last_growth[0].extra_thickness
            th2 = thermal_equilibrium(model, surface_speed=U, load=op.load, load_angle=load_angle,
                                      injection_pressure=op.injection_pressure, cavitation=cavitation,
                                      X0=X_from, T0=(th.T, th.T_mix), **opts_k)
            th2.iterations += th.iterations
            th2.message = (f"{th2.message} after {th.iterations} iterations continued with {how_k} "
                           f"(the first {th.iterations} did not settle: {th.message})")
            th = th2
            if th.converged:
                break
    eq = th.equilibrium
    if eq.C_film is None:      # coefficients at the final state (viscosity frozen)
        eq.K_film, eq.C_film = model.film_coefficients(eq.state)
    result = result_from_equilibrium(solved, model, eq, op, physics, cavitation, sign)
    result.bearing = bearing
    result.converged = bool(th.converged and eq.converged)
    result.message = th.message if (not th.converged or th.message != "converged") else eq.message
    result.iterations = th.iterations
    result.T_max_c = th.T_max_c
    result.T_mean_c = th.T_mean_c
    result.thermal = th.summary()
    if last_growth:
        g = last_growth[0]
        if np.isnan(g.pad_max_temperature_c).any():      # skipped in the loop: the same state, in full
            g = thermal_growth.growth(*last_args[0])
        result.thermal.update({
            "shaft_growth_m": g.shaft_growth,
            "pad_solid_max_temperature_c": [float(t) for t in g.pad_max_temperature_c],
            "heat_into_pads_w": [float(q) for q in g.heat_into_pads_w],
            "pad_thermal_radial_m": [[float(g.pad_radial[k].min()), float(g.pad_radial[k].max())]
                                     for k in range(g.pad_radial.shape[0])],
        })
        result.fields["thermal_distortion"] = g.pad_radial.copy()
        result.T_pad_max_per_pad_c = np.asarray(g.pad_max_temperature_c, dtype=float).copy()
    result.fields["temperature"] = th.T.copy()
    if getattr(th.energies[0], "T_levels", None) is not None:     # cross-film model
        result.fields["temperature_levels"] = np.stack([e.T_levels for e in th.energies])
        result.fields["temperature_pad_face"] = np.stack([e.T_wall_c for e in th.energies])
    result.start_state = StartState(X=eq.X.copy(), thermal={
        "T": th.T.copy(), "T_mix": th.T_mix.copy(),
        "walls": walls.state().copy() if walls else None,
        "extra_thickness": last_growth[0].extra_thickness.copy() if last_growth else None})
    result.wall_time = time.perf_counter() - t0
    return result

