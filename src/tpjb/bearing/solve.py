"""``solve_point``: one operating point of a bearing, from validated input to results (docs/contracts.md).

Isothermal points use a constant viscosity (``viscosity_pa_s``; default: the oil's viscosity at its
supply temperature); ``thd`` and ``ethd`` dispatch to :mod:`tpjb.bearing.thermal` and
:mod:`tpjb.bearing.ethd`. The operating point, the result object and the two-level equilibrium live
in :mod:`tpjb.bearing.point` (re-exported here).
"""

from __future__ import annotations

import math
import time
from dataclasses import replace
from typing import TYPE_CHECKING

import numpy as np

from tpjb.bearing.equilibrium import FilmConditions, solve_equilibrium, tangent, unloaded_tilt
from tpjb.bearing.limits import limit_warnings, result_beyond_capacity
from tpjb.bearing.point import (
    _MODELS,
    BAR,
    CAPACITY_MESSAGE,
    PHYSICS_MODELS,
    BearingResult,
    OperatingPoint,
    StartState,
    bearing_model,
    mirrored,
    result_from_equilibrium,
    start_coordinates,
    two_level_equilibrium,
)
from tpjb.config.bearing import Bearing
from tpjb.config.errors import ConfigError, check_number, one_line
from tpjb.film.reynolds import CAVITATION_MODELS

if TYPE_CHECKING:
    from tpjb.pad.basis import PadBasis

__all__ = ["BAR", "PHYSICS_MODELS", "BearingResult", "OperatingPoint", "StartState", "bearing_model",
           "mirrored", "solve_point", "_MODELS"]


def solve_point(bearing: Bearing, *, speed_rpm: float, load_n: float, load_angle_deg: float = 270.0,
                p_inj_bar: float = 0.0, physics: str = "isothermal", viscosity_pa_s: float | None = None,
                modes_per_pad: int = 1, cavitation: str = "gumbel",
                basis: PadBasis | None = None, thermal_influence=None,
                start: StartState | None = None, fallback: bool = True) -> BearingResult:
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
    start : converged state of a neighbouring point (``result.start_state``): isothermal Newton
        starts from it (no coarse level, no tilt scan; if it fails, the default start is used and a
        warning says so — unless ``fallback=False``, as continuation asks); passed on to the THD/ETHD
        drivers.

    A load beyond the film's capacity gives ``converged = False`` and the message
    ``no equilibrium: the load exceeds the film's capacity at this speed``; ``warnings`` lists the
    design limits (``limits:`` of the bearing file) the result crosses.
    """
    op = OperatingPoint.from_user(speed_rpm, load_n, load_angle_deg, p_inj_bar)
    if physics not in PHYSICS_MODELS:
        raise ConfigError("physics", physics, f"must be one of {list(PHYSICS_MODELS)}")
    if cavitation not in CAVITATION_MODELS:
        raise ConfigError("cavitation", cavitation, f"must be one of {list(CAVITATION_MODELS)}")
    if thermal_influence is not None and physics != "ethd":
        raise ConfigError("thermal_influence", "given", "only used by physics 'ethd'")
    if physics in ("thd", "ethd"):
        if physics == "thd" and modes_per_pad != 1:
            raise ConfigError("modes_per_pad", modes_per_pad, "thd physics has rigid pads; use 1 "
                              "(or physics 'ethd' for flexible, conducting pads)")
        # the thermal drivers (and the pad models they pull in) are imported only when asked for
        if physics == "thd":
            from tpjb.bearing.thermal import solve_point_thd as driver
        else:
            from tpjb.bearing.ethd import solve_point_ethd as driver
        extra = {"start": start} if start is not None else {}
        if physics == "ethd":
            extra.update(modes_per_pad=modes_per_pad, basis=basis, thermal_influence=thermal_influence)

        def run(options: dict) -> BearingResult:
            try:
                return driver(bearing, speed_rpm=speed_rpm, load_n=load_n, load_angle_deg=load_angle_deg,
                              p_inj_bar=p_inj_bar, cavitation=cavitation, **options)
            except (FloatingPointError, np.linalg.LinAlgError, RuntimeError) as err:
                return _failed_thermal(bearing, op, physics, cavitation, err)

        result = run(extra)
        notes = list(getattr(result, "warnings", []))
        if "start" in extra and fallback and not result.converged:
            # a neighbour's state can lie on a tilt branch that the temperatures make unstable:
            # solve from the default start, as the isothermal path does
            retry = run({k: v for k, v in extra.items() if k != "start"})
            if retry.converged:
                notes = list(getattr(retry, "warnings", [])) + [
                    f"the start state did not converge ({one_line(result.message, 200)}); solved from the "
                    "default start"]
                result = retry
        if "start" in extra and result.converged:
            notes += _branch_notes(bearing, start, result)
        if not result.converged and result.message != CAPACITY_MESSAGE and result_beyond_capacity(result):
            notes.append(f"film capacity: the {physics} solve ended with: {result.message}")
            result.message = CAPACITY_MESSAGE
        result.warnings = notes + limit_warnings(result)
        return result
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
    inj = bearing.injection_state(op.injection_pressure)
    U = op.speed * bearing.journal_radius
    cond = FilmConditions(surface_speed=U, viscosity=mu, injection=inj, cavitation=cavitation)
    model = bearing_model(solved, "fine", modes)
    notes = []
    eq = None
    closed = False
    if start is not None:
        X0 = start_coordinates(model, start.X)
        # Newton evaluates the stiffness at the start: from continuation's Hermite predictor one
        # exact step usually converges, where a step with the neighbour's stiffness (start.K) did not
        eq = solve_equilibrium(model, cond, load=op.load, load_angle=load_angle, X0=X0, scan_tilts=False,
                               trust=start.trust)
        if eq.state is None or (not eq.converged and fallback):
            # a start whose film closes has no state to report: always solve from the default start
            notes.append(f"the start state did not converge ({eq.message}); solved from the default start")
            closed, eq = eq.state is None, None
    if eq is None:
        eq = two_level_equilibrium(solved, cond, op.load, load_angle, modes)
    result = result_from_equilibrium(solved, model, eq, op, physics, cavitation, sign)
    if result.start_state is not None:
        d = tangent(model, eq, load_angle)
        result.start_state = replace(result.start_state, dX={
            "speed_rpm": d["speed"] * bearing.journal_radius * math.pi / 30.0,
            "p_inj_bar": d["injection"] * BAR, "load_n": d["load"]})
    if closed and not fallback:              # continuation asked for the start's own answer
        result.converged, result.start_state = False, None
        if result.message != CAPACITY_MESSAGE:
            result.message = f"the start state closes the film; {result.message}"
    result.bearing = bearing
    result.warnings = notes + result.warnings + limit_warnings(result)
    result.wall_time = time.perf_counter() - t0
    return result


def _branch_notes(bearing: Bearing, start: StartState, result: BearingResult) -> list[str]:
    """[] or one warning when a THD/ETHD result's unloaded pads differ from its start state's (e.g.
    the pipeline's isothermal start states, whose tilt branch need not continue to the thermal
    state): the start's pads at their unloaded tilt δ₀ (to 1e-6 of the tilt scale) are unloaded."""
    if bearing.pads.type != "tilting":
        return []
    solved = mirrored(bearing) if bearing.rotation == "cw" else bearing
    model = bearing_model(solved, "fine")
    X = np.asarray(start.X, dtype=float)
    per_pad = (X.size - 2) // model.n_pads
    tilts = X[2 + per_pad * np.arange(model.n_pads)]
    d0, _ = unloaded_tilt(model, X)
    was = [int(k) + 1 for k in np.nonzero(tilts <= d0 + 1e-6 * model.coordinate_scales()[2])[0]]
    if was == list(result.unloaded_pads):
        return []
    return [f"tilt branch: unloaded pad(s) {list(result.unloaded_pads) or 'none'} where the start state has "
            f"{was or 'none'} (its branch does not continue to the {result.physics} state here)"]


def _failed_thermal(bearing: Bearing, op: OperatingPoint, physics: str, cavitation: str,
                    err: Exception) -> BearingResult:
    """A THD/ETHD driver raised: report the isothermal state at μ(T_supply), not converged.

    When that state is itself beyond the film's capacity the message is the capacity message;
    otherwise it names the driver's error.
    """
    iso = solve_point(bearing, speed_rpm=op.speed_rpm, load_n=op.load,
                      load_angle_deg=math.degrees(op.load_angle), p_inj_bar=op.injection_pressure / BAR,
                      cavitation=cavitation)
    iso.physics = physics
    iso.converged = False
    note = f"{physics} solve failed ({type(err).__name__}: {err})"
    if iso.message != CAPACITY_MESSAGE:
        iso.message = f"{note}; the result is the isothermal state at the supply viscosity"
    iso.warnings = [note] + iso.warnings
    iso.start_state = None
    return iso
