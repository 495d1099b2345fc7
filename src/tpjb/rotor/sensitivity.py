"""Sensitivity of the rotor conclusions to the assumed rotor.

The paper's rotor is known from a figure and a mass: shaft diameters, disk inertias and the bearing
span had to be assumed. :func:`rotor_variants` perturbs a rotor file's mapping one assumption at a time
within stated bounds; :func:`conclusions` evaluates, for one rotor and every bearing case (passive
baseline first), the quantities the paper's rotor conclusions rest on and whether each conclusion holds:

* ``peak_lower_and_smaller``: the unbalance case's largest response occurs at a lower speed and is
  smaller with every injected pressure (> 0 bar) than without holes;
* ``api_20_bar``: without holes the rotor misses API 617, at 20 bar it complies;
* ``q0_rises``: the Level I cross-coupling Q₀ at the maximum continuous speed is larger with every
  injected pressure than without holes;
* ``damping_rises``: the least log decrement at the maximum continuous speed (no cross-coupling) is
  larger with every injected pressure.
"""

from __future__ import annotations

import copy
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import xarray as xr

#: conclusions evaluated by :func:`conclusions`
CONCLUSIONS = ("peak_lower_and_smaller", "api_20_bar", "q0_rises", "damping_rises")
#: default bounds: (assumption, factor) pairs
DEFAULT_FACTORS = (("shaft_diameter", 0.95), ("shaft_diameter", 1.05), ("disk_inertia", 0.8),
                   ("disk_inertia", 1.2), ("bearing_span", 0.95), ("bearing_span", 1.05))


def rotor_variant(data: Mapping[str, Any], assumption: str, factor: float, bearing_nodes: Sequence[int]
                  ) -> dict[str, Any]:
    """A copy of a rotor file's mapping with one assumption scaled by ``factor``.

    ``shaft_diameter``: every element's outer and inner diameter; ``disk_inertia``: every disk's polar
    and diametral inertia; ``bearing_span``: the length of every element between the outermost
    ``bearing_nodes`` (overhangs unchanged).
    """
    d = copy.deepcopy(dict(data))
    if assumption == "shaft_diameter":
        for e in d["shaft"]:
            e["outer_diameter_mm"] = float(e["outer_diameter_mm"]) * factor
            e["inner_diameter_mm"] = float(e.get("inner_diameter_mm", 0.0)) * factor
    elif assumption == "disk_inertia":
        for k in d.get("disks", []):
            k["polar_inertia_kg_m2"] = float(k["polar_inertia_kg_m2"]) * factor
            k["diametral_inertia_kg_m2"] = float(k["diametral_inertia_kg_m2"]) * factor
    elif assumption == "bearing_span":
        lo, hi = min(bearing_nodes), max(bearing_nodes)
        for e in d["shaft"]:
            if lo <= int(e["node"]) < hi:
                e["length_mm"] = float(e["length_mm"]) * factor
    else:
        raise ValueError("assumption must be shaft_diameter, disk_inertia or bearing_span, "
                         f"got {assumption!r}")
    return d


def q0_linear(modes: Any, speed_rpm: float, q_grid_n_m: Sequence[float]) -> float:
    """Level I Q₀ [N/m]: the least log decrement's first zero over ``q_grid`` by linear interpolation
    (NaN if it stays positive; the first value if already ≤ 0)."""
    from tpjb.rotor.onset import least_log_decrement

    q = np.asarray(q_grid_n_m, float)
    d = np.array([least_log_decrement(modes(speed_rpm, x)) for x in q])
    if d[0] <= 0:
        return float(q[0])
    k = np.flatnonzero((d[:-1] > 0) & (d[1:] <= 0))
    if k.size == 0:
        return float("nan")
    i = int(k[0])
    return float(q[i] + d[i] / (d[i] - d[i + 1]) * (q[i + 1] - q[i]))


def conclusions(cases: Mapping[str, tuple[Any, float]], speed_range_rpm: tuple[float, float],
                speeds_rpm: Sequence[float], unbalances: Sequence[Any], probe_node: int,
                nodes: Sequence[int], q_grid_n_m: Sequence[float], n_modes: int = 8) -> dict[str, Any]:
    """Per-case quantities and the verdict of each conclusion (module docstring) for one rotor.

    ``cases``: name → (rotor system, pressure [bar]), the passive baseline first (named ``"passive"``).
    """
    from tpjb.rotor.modal import damped_modes
    from tpjb.rotor.onset import least_log_decrement, system_modes
    from tpjb.rotor.unbalance import api617, unbalance_response

    names = list(cases)
    n_max = float(speed_range_rpm[1])
    out: dict[str, Any] = {k: [] for k in ("peak_speed_rpm", "peak_amplitude_um", "api_passes", "q0_n_m",
                                           "least_log_decrement")}
    for name in names:
        system, p = cases[name]
        r = unbalance_response(system, speeds_rpm, unbalances, probe_node, p)
        a = r.amplitude_pkpk * 1e6
        k = int(np.argmax(a))
        out["peak_speed_rpm"].append(float(r.speeds_rpm[k]))
        out["peak_amplitude_um"].append(float(a[k]))
        out["api_passes"].append(int(api617(r, speed_range_rpm).passes))
        out["q0_n_m"].append(q0_linear(system_modes(system, nodes, p, n_modes=n_modes), n_max, q_grid_n_m))
        md = damped_modes(system.matrices(n_max, p), n_modes)
        out["least_log_decrement"].append(least_log_decrement(md))
    v = {k: np.asarray(x, float) for k, x in out.items()}
    inj = [i for i, n in enumerate(names) if n != "passive" and not n.startswith("0 ")]
    q0 = np.where(np.isfinite(v["q0_n_m"]), v["q0_n_m"], np.inf)      # stable over the grid: above it
    i20 = next((i for i, n in enumerate(names) if n.startswith("20 ")), None)
    sp, amp = v["peak_speed_rpm"], v["peak_amplitude_um"]
    holds = {"peak_lower_and_smaller": all(sp[i] < sp[0] and amp[i] < amp[0] for i in inj),
             "api_20_bar": None if i20 is None else bool(v["api_passes"][i20] and not v["api_passes"][0]),
             "q0_rises": all(q0[i] > q0[0] for i in inj),
             "damping_rises": all(v["least_log_decrement"][i] > v["least_log_decrement"][0] for i in inj)}
    return {"values": v, "holds": holds, "cases": names}


def sensitivity_dataset(rows: Sequence[tuple[str, dict[str, Any]]], attrs: Mapping[str, Any] | None = None
                        ) -> xr.Dataset:
    """(variant label, :func:`conclusions` result) rows → Dataset over (variant, case) and (variant,
    conclusion); ``holds`` is 1 / 0, or −1 where the conclusion cannot be evaluated."""
    variants = [r[0] for r in rows]
    cases = rows[0][1]["cases"]
    units = {"peak_speed_rpm": "1/min", "peak_amplitude_um": "um", "api_passes": "1", "q0_n_m": "N m-1",
             "least_log_decrement": "1"}
    data = {k: (("variant", "case"), np.stack([r[1]["values"][k] for r in rows]), {"units": u})
            for k, u in units.items()}
    h = np.array([[(-1 if r[1]["holds"][c] is None else int(r[1]["holds"][c])) for c in CONCLUSIONS]
                  for r in rows], np.int8)
    data["holds"] = (("variant", "conclusion"), h, {"units": "1", "long_name": "the conclusion holds (1)"})
    ds = xr.Dataset(data, coords={"variant": ("variant", np.array(variants, dtype=str)),
                                  "case": ("case", np.array(cases, dtype=str)),
                                  "conclusion": ("conclusion", np.array(CONCLUSIONS, dtype=str))})
    ds.attrs = {"title": "tpjb sensitivity of the rotor conclusions to the assumed rotor", **(attrs or {}),
                "kind": "sensitivity"}
    return ds


__all__ = ["CONCLUSIONS", "DEFAULT_FACTORS", "rotor_variant", "q0_linear", "conclusions",
           "sensitivity_dataset"]
