"""Rotor studies across bearing cases, as the pipeline and the command line run them.

* :func:`schedule_predictor` — the ``predict(speed_rpm, p_inj_bar)`` of :func:`tpjb.rotor.schedule.
  optimal_schedule` from a surrogate: the unbalance amplitude at the probe of the rotor on the
  surrogate's reduced coefficients (mean only) and the surrogate's film quantities with their
  standard deviations;
* :func:`schedule_dataset` — a :class:`~tpjb.rotor.schedule.Schedule` as the pipeline's
  ``active/schedule.nc``;
* :func:`amplitude_with_coefficients` — the probe amplitude at one speed of the rotor on given 2×2
  coefficients at its bearing nodes (the check of a schedule by direct bearing solves).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import xarray as xr

from tpjb.rotor.bearings import ConstantBearing, Support
from tpjb.rotor.schedule import Prediction, Predictor, Schedule
from tpjb.rotor.system import RotorSystem
from tpjb.rotor.unbalance import Unbalance, unbalance_response, unbalance_shape

#: Name of the objective quantity of :func:`schedule_predictor` [µm peak-to-peak].
AMPLITUDE = "amplitude_um"


def _var(dims: tuple[str, ...], values: np.ndarray, units: str, long_name: str) -> tuple:
    return dims, values, {"units": units, "long_name": long_name}


class CachedSurrogate:
    """A surrogate's scalar predictions memoised per (speed, pressure), filled a speed at a time.

    On the first request at a speed, the surrogate is evaluated at once (one vectorised call) at
    every pressure of ``prefetch_bar`` as well; later requests at those points cost a lookup. Carries
    the training box (``x_lo``, ``x_hi``) so that :class:`~tpjb.rotor.bearings.SurrogateBearing`
    holds it at its edges as it does the surrogate.
    """

    def __init__(self, surrogate: Any, prefetch_bar: Sequence[float] = ()) -> None:
        self.surrogate = surrogate
        self.prefetch = np.asarray(prefetch_bar, float)
        self.x_lo = getattr(surrogate, "x_lo", None)
        self.x_hi = getattr(surrogate, "x_hi", None)
        self._memo: dict[tuple[float, float], xr.Dataset] = {}
        self._speeds: set[float] = set()

    def predict(self, *, speed_rpm: float, p_inj_bar: float) -> Mapping[str, xr.DataArray]:
        key = (float(speed_rpm), float(p_inj_bar))
        if key not in self._memo:
            ps = [key[1]]
            if key[0] not in self._speeds and self.prefetch.size:
                ps = sorted({key[1], *self.prefetch.tolist()})
                self._speeds.add(key[0])
            pr = self.surrogate.predict(speed_rpm=np.full(len(ps), key[0]), p_inj_bar=np.asarray(ps))
            for i, p in enumerate(ps):
                self._memo[(key[0], float(p))] = _Point(pr, i)
        return self._memo[key]


class _Point(Mapping):
    """One point of a vectorised prediction (dim ``point``): a variable is taken out of it when first
    read (most of a surrogate's outputs never are)."""

    def __init__(self, prediction: xr.Dataset, i: int) -> None:
        self._prediction, self._i = prediction, i
        self._vars: dict[str, xr.DataArray] = {}

    def __getitem__(self, name: str) -> xr.DataArray:
        if name not in self._vars:
            self._vars[name] = self._prediction[name].isel(point=self._i)
        return self._vars[name]

    def __iter__(self):
        return iter(self._prediction.data_vars)

    def __len__(self) -> int:
        return len(self._prediction.data_vars)


def schedule_predictor(system: RotorSystem, unbalances: Sequence[Unbalance], probe_node: int, surrogate: Any,
                       quantities: Sequence[str] = ("h_min", "T_max")) -> Predictor:
    """``predict(speed_rpm, p_inj_bar) -> {quantity: (mean, std)}`` from a surrogate (memoised).

    Parameters
    ----------
    system : the rotor on surrogate bearings (:class:`~tpjb.rotor.bearings.SurrogateBearing`, which take
        the pressure per call; give them a :class:`CachedSurrogate` to share its predictions)
    unbalances, probe_node : the unbalance case and the node whose major-axis amplitude is the objective
    surrogate : a surrogate (or :class:`CachedSurrogate`) predicting ``quantities`` with ``<name>_std``
    quantities : film quantities returned beside the amplitude (those the surrogate does not predict,
        or predicts as NaN — e.g. temperatures of an isothermal database — are left out)

    Returns
    -------
    predictor; ``AMPLITUDE`` [µm pk-pk] has std 0 (the schedule minimises its mean).
    """
    memo: dict[tuple[float, float], Prediction] = {}

    def predict(speed_rpm: float, p_inj_bar: float) -> Prediction:
        key = (float(speed_rpm), float(p_inj_bar))
        if key not in memo:
            resp = unbalance_response(system, [key[0]], unbalances, probe_node, key[1])
            out = {AMPLITUDE: (float(resp.amplitude_pkpk[0]) * 1e6, 0.0)}
            pr = surrogate.predict(speed_rpm=key[0], p_inj_bar=key[1])
            for q in quantities:
                if q in pr and np.isfinite(float(pr[q])):
                    out[q] = (float(pr[q]), float(pr[q + "_std"]))
            memo[key] = out
        return memo[key]

    return predict


def amplitude_with_coefficients(system: RotorSystem, nodes: Sequence[int], K: np.ndarray, C: np.ndarray,
                                speed_rpm: float, unbalances: Sequence[Unbalance], probe_node: int) -> float:
    """Probe amplitude [µm pk-pk] at one speed with the 2×2 set ``K, C`` [N/m, N s/m] at ``nodes``."""
    at = {int(n) for n in nodes}
    sups = [Support(node=s.node, model=ConstantBearing(np.asarray(K, float), np.asarray(C, float)),
                    name=s.name, carries_load=s.carries_load) if s.node in at else s for s in system.supports]
    sys2 = RotorSystem(system.rotor, sups, zeta=system.damping.zeta)
    return float(unbalance_response(sys2, [speed_rpm], unbalances, probe_node).amplitude_pkpk[0]) * 1e6


def schedule_dataset(sch: Schedule, attrs: Mapping[str, Any] | None = None,
                     confirm: Mapping[str, Sequence[float]] | None = None) -> xr.Dataset:
    """The pipeline's ``active/schedule.nc``.

    Variables: ``p_inj_opt_bar(speed_rpm)`` (NaN where no pressure honours the limits),
    ``amplitude_opt_um(speed_rpm)``, ``amplitude_fixed_um(speed_rpm, p_inj_bar)`` at the grid
    pressures, ``feasible_fixed(speed_rpm, p_inj_bar)``, ``amplitude_best_fixed_um(speed_rpm)``,
    ``h_min_opt_m(speed_rpm)`` and the other predicted quantities at the optimum (``<name>_opt``);
    attributes ``p_inj_max_bar`` and each constraint's limit (``h_min_limit_m``, ``T_max_limit_c``)
    and ``k_sigma``. ``confirm``: columns over ``confirm_speed_rpm`` (direct solves at the optimum).
    """
    s = ("speed_rpm",)
    sp = ("speed_rpm", "p_inj_bar")
    data = {
        "p_inj_opt_bar": _var(s, sch.p_inj_opt_bar, "bar", "scheduled injection pressure"),
        "amplitude_opt_um": _var(s, sch.objective_opt, "um", "probe amplitude at the schedule"),
        "amplitude_fixed_um": _var(sp, sch.objective_fixed, "um", "probe amplitude at a fixed grid pressure"),
        "feasible_fixed": _var(sp, sch.feasible_fixed.astype(np.int8), "1",
                               "the fixed pressure honours the limits (1)"),
        "amplitude_best_fixed_um": _var(s, sch.best_fixed(), "um",
                                        "probe amplitude of the best feasible fixed pressure"),
    }
    units = {"h_min": "m", "T_max": "degC", "T_pad_max": "degC"}
    for name, values in sch.quantities_opt.items():
        if name == AMPLITUDE:
            continue
        key = "h_min_opt_m" if name == "h_min" else f"{name}_opt"
        data[key] = _var(s, values, units.get(name, "1"), f"{name} at the schedule (mean)")
    coords = {"speed_rpm": ("speed_rpm", sch.speeds_rpm, {"units": "1/min", "long_name": "rotor speed"}),
              "p_inj_bar": _var(("p_inj_bar",), sch.p_grid_bar, "bar", "fixed grid pressure")}
    if confirm:
        cs = np.asarray(confirm["speed_rpm"], float)
        coords["confirm_speed_rpm"] = ("confirm_speed_rpm", cs, {"units": "1/min"})
        for k, v in confirm.items():
            if k != "speed_rpm":
                data[k] = _var(("confirm_speed_rpm",), np.asarray(v, float), "1", f"{k} (direct solve)")
    ds = xr.Dataset(data, coords=coords)
    a = {"title": "tpjb scheduled injection pressure", "kind": "schedule",
         "p_inj_max_bar": float(sch.p_inj_max_bar),
         "objective": AMPLITUDE}
    for c in sch.constraints:
        suffix = "m" if c.quantity == "h_min" else "c" if c.quantity.startswith("T") else ""
        a[f"{c.quantity}_limit_{suffix}".rstrip("_")] = float(c.limit)
        a["k_sigma"] = float(c.k_sigma)
    a.update({k: v for k, v in (attrs or {}).items() if isinstance(v, (str, int, float))})
    ds.attrs = a
    return ds





def closed_loop_study(system: RotorSystem, controllers: Sequence[Any], speeds_rpm: Sequence[float], *,
                      unbalances: Sequence[Unbalance], probe_node: int, nodes: Sequence[int],
                      q0_speed_rpm: float, q_grid_n_m: Sequence[float], n_modes: int = 8,
                      control_for: Any = None) -> xr.Dataset:
    """Fixed bias pressure against closed loops, per speed: least log decrement, unbalance amplitude at the
    probe with the valves' pressure amplitudes, and the Level I cross-coupling Q0 at one speed.

    Parameters
    ----------
    system : the rotor on bearings whose control coefficients ``control_for`` gives (default
        :func:`tpjb.rotor.active.solved_control`: supports solved by the bearing solver)
    controllers : :class:`tpjb.config.controller.Controller` objects; each is compared with its own
        bias pressure held fixed (``"fixed <p> bar"`` rows, one per distinct bias)
    speeds_rpm : speeds [rpm]
    unbalances, probe_node : the unbalance case and the probe node
    nodes : nodes sharing the destabilising cross-coupling (impellers) for Q0
    q0_speed_rpm : speed of the Q0 evaluation [rpm] (the maximum continuous speed)
    q_grid_n_m : ascending cross-coupling grid of the Q0 search [N/m]

    Returns
    -------
    Dataset over (``loop``, ``speed_rpm``): ``least_log_decrement``, ``least_mode_frequency_hz``,
    ``amplitude_um`` [µm pk-pk], ``valve_pressure_max_bar`` (largest pad pressure amplitude of the
    loop's valves in the unbalance response), ``saturated`` (a valve leaves its limits: the linear
    result does not hold); ``q0_n_m(loop)``, ``log_decrement_gain(loop, speed_rpm)`` against the
    fixed bias of that loop.
    """
    from tpjb.rotor.active import closed_loop, closed_loop_modes, closed_loop_unbalance, solved_control
    from tpjb.rotor.modal import damped_modes
    from tpjb.rotor.onset import onset_cross_coupling, system_modes

    control_for = control_for or solved_control(system)
    biases = sorted({float(c.p_bias_bar) for c in controllers})
    rows = [f"fixed {b:g} bar" for b in biases] + [c.name for c in controllers]
    if len(set(rows)) != len(rows):
        raise ValueError(f"controller names must be distinct and differ from the fixed rows: {rows}")
    sp = np.asarray(speeds_rpm, float)
    shape = (len(rows), sp.size)
    delta, freq, amp = np.full(shape, np.nan), np.full(shape, np.nan), np.full(shape, np.nan)
    pmax, sat = np.zeros(shape), np.zeros(shape, np.int8)
    designs: dict = {}
    for j, s in enumerate(sp):
        for i, b in enumerate(biases):
            md = damped_modes(system.matrices(float(s), b), n_modes)
            k = int(np.argmin(md.log_decrements))
            delta[i, j], freq[i, j] = md.log_decrements[k], md.frequencies_hz[k]
            r0 = unbalance_response(system, [float(s)], unbalances, probe_node, b)
            amp[i, j] = r0.amplitude_pkpk[0] * 1e6
        for i, c in enumerate(controllers, start=len(biases)):
            loop = closed_loop(system, float(s), c, control_for, designs=designs)
            md = loop.modes(n_modes)
            k = int(np.argmin(md.log_decrements))
            delta[i, j], freq[i, j] = md.log_decrements[k], md.frequencies_hz[k]
            r = closed_loop_unbalance(loop, system, unbalances, probe_node)
            amp[i, j], sat[i, j] = r.amplitude_pkpk * 1e6, r.saturated
            pmax[i, j] = np.abs(r.pressure).max() / 1e5
    q0 = [onset_cross_coupling(system_modes(system, nodes, b, n_modes=n_modes), q0_speed_rpm, q_grid_n_m)
          for b in biases]
    q0 += [onset_cross_coupling(closed_loop_modes(system, c, control_for, nodes, n_modes), q0_speed_rpm,
                                q_grid_n_m) for c in controllers]
    ref = np.array([biases.index(float(c.p_bias_bar)) for c in controllers])
    gain = np.zeros(shape)
    gain[len(biases):] = delta[len(biases):] - delta[ref]
    dims, one = ("loop", "speed_rpm"), ("loop",)
    ds = xr.Dataset(
        {"least_log_decrement": _var(dims, delta, "1", "least log decrement of the rotor modes"),
         "least_mode_frequency_hz": _var(dims, freq, "Hz", "frequency of the least damped mode"),
         "log_decrement_gain": _var(dims, gain, "1", "least log decrement less the fixed bias's"),
         "amplitude_um": _var(dims, amp, "um", "unbalance amplitude at the probe (pk-pk)"),
         "valve_pressure_max_bar": _var(dims, pmax, "bar", "largest pad pressure amplitude of the valves"),
         "saturated": _var(dims, sat, "1", "a valve leaves its pressure limits (1)"),
         "q0_n_m": _var(one, np.asarray(q0, float), "N m-1",
                        "Level I cross-coupling zeroing the least log decrement"),
         "p_bias_bar": _var(one, np.array(biases + [float(c.p_bias_bar) for c in controllers]), "bar",
                            "bias injection pressure")},
        coords={"loop": ("loop", np.array(rows, dtype=str)),
                "speed_rpm": ("speed_rpm", sp, {"units": "1/min", "long_name": "rotor speed"})})
    ds.attrs = {"title": "tpjb closed-loop active lubrication", "kind": "closed_loop",
                "q0_speed_rpm": float(q0_speed_rpm),
                "cross_coupling_nodes": ", ".join(str(n) for n in nodes), "probe_node": int(probe_node)}
    return ds
#: The two physical modes compared across cases by :func:`compare_modes`.
MODE_KINDS = ("approaching_instability", "unbalance_excited")


def reference_shapes(system: RotorSystem, p_inj_bar: float, speeds_rpm: Sequence[float], *,
                     unbalances: Sequence[Unbalance], nodes: Sequence[int], q_ref_n_m: float,
                     onset_speed_rpm: float, n_modes: int = 8) -> np.ndarray:
    """The two physical modes' shapes (2, n_dofs) in the reference case, each fixed once:

    * approaching instability: the least damped forward (or mixed) mode at ``onset_speed_rpm`` with the
      destabilising cross-coupling ``q_ref_n_m`` shared by ``nodes`` (the mode that goes unstable);
    * unbalance excited: the operating deflection shape of the steady response to ``unbalances`` at
      the speed of its largest probe-independent amplitude (the norm of the translations) on the grid.
    """
    from tpjb.rotor.identify import shape_coordinates
    from tpjb.rotor.onset import system_modes

    mq = system_modes(system, nodes, p_inj_bar, n_modes=n_modes)(float(onset_speed_rpm), q_ref_n_m)
    fq = np.flatnonzero(np.array(mq.whirl) != "backward")
    j = fq[int(np.argmin(mq.log_decrements[fq]))] if fq.size else int(np.argmin(mq.log_decrements))
    ods = [unbalance_shape(system, float(s), unbalances, p_inj_bar) for s in speeds_rpm]
    idx = shape_coordinates(ods[0].size)
    k = int(np.argmax([np.linalg.norm(q[idx]) for q in ods]))
    u = ods[k] / np.linalg.norm(ods[k])
    return np.vstack([mq.shapes[j], u])


def pick_modes(md: Any, shapes: np.ndarray) -> list[int]:
    """Index in ``md`` of the forward (or mixed) mode of largest MAC with each reference shape."""
    from tpjb.rotor.identify import mac_matrix, shape_coordinates

    fw = np.flatnonzero(np.array(md.whirl) != "backward")
    if fw.size == 0:
        raise ValueError(f"no forward mode among the {len(md)} lowest modes at {md.speed_rpm:g} rpm")
    idx = shape_coordinates(md.shapes.shape[1])
    mac = mac_matrix(shapes[:, idx], md.shapes[fw][:, idx])
    return [int(fw[int(np.argmax(row))]) for row in mac]


def compare_modes(cases: Mapping[str, tuple[RotorSystem, float]], reference: str,
                  speeds_rpm: Sequence[float], *, unbalances: Sequence[Unbalance], nodes: Sequence[int],
                  q_ref_n_m: float, onset_speed_rpm: float, n_modes: int = 8) -> xr.Dataset:
    """Damping ratio and frequency of the two physical modes (:data:`MODE_KINDS`) in every case, each
    identified by shape (MAC): in the reference case, at each speed, the mode closest to the fixed shape
    of :func:`reference_shapes`; in every other case, the mode closest to that reference mode at the
    same speed (:func:`tpjb.rotor.identify.match_modes`).

    Parameters
    ----------
    cases : case name → (rotor system, injection pressure [bar] for its bearings)
    reference : the case the modes are defined in (the passive baseline)

    Returns
    -------
    Dataset over (``kind``, ``case``, ``speed_rpm``): ``damping_ratio``, ``frequency_hz``, ``mac``
    (NaN where no mode of the case matches with MAC ≥ 0.5).
    """
    from tpjb.rotor.identify import match_modes, subset
    from tpjb.rotor.modal import damped_modes

    names = list(cases)
    sp = np.asarray(speeds_rpm, float)
    shape = (len(MODE_KINDS), len(names), sp.size)
    zeta, freq, mac = (np.full(shape, np.nan) for _ in range(3))
    rs, rp = cases[reference]
    shapes = reference_shapes(rs, rp, sp, unbalances=unbalances, nodes=nodes, q_ref_n_m=q_ref_n_m,
                              onset_speed_rpm=onset_speed_rpm, n_modes=n_modes)
    for k, s in enumerate(sp):
        md0 = damped_modes(rs.matrices(float(s), rp), n_modes)
        picks = pick_modes(md0, shapes)
        for c, name in enumerate(names):
            sys_c, p_c = cases[name]
            md = md0 if name == reference else damped_modes(sys_c.matrices(float(s), p_c), n_modes + 4)
            for i, pick in enumerate(picks):
                m = match_modes(subset(md0, [pick]), md)
                zeta[i, c, k] = m.select(md, "damping_ratios")[0]
                freq[i, c, k] = m.select(md, "frequencies_hz")[0]
                mac[i, c, k] = m.mac[0]
    dims = ("kind", "case", "speed_rpm")
    ds = xr.Dataset({"damping_ratio": _var(dims, zeta, "1", "modal damping ratio"),
                     "frequency_hz": _var(dims, freq, "Hz", "damped natural frequency"),
                     "mac": _var(dims, mac, "1", "MAC against the reference case's mode")},
                    coords={"kind": ("kind", np.array(MODE_KINDS, dtype=str)),
                            "case": ("case", np.array(names, dtype=str)),
                            "speed_rpm": ("speed_rpm", sp, {"units": "1/min", "long_name": "rotor speed"})})
    ds.attrs = {"title": "tpjb physical modes compared across cases", "kind": "modes_compared",
                "reference_case": reference,
                "q_ref_n_m": float(q_ref_n_m), "reference_onset_speed_rpm": float(onset_speed_rpm),
                "cross_coupling_nodes": ", ".join(str(n) for n in nodes)}
    return ds


__all__ = ["AMPLITUDE", "MODE_KINDS", "reference_shapes", "pick_modes", "compare_modes", "CachedSurrogate",
           "schedule_predictor", "amplitude_with_coefficients",
           "schedule_dataset",
           "closed_loop_study"]
