"""Export of bearing coefficients and rotor results: ROSS, CSV, rotor models, NetCDF.

* :func:`to_ross_bearing` — a ROSS ``BearingElement`` (speed-dependent 2×2 reduced K, C) from a
  database at one injection pressure (ROSS is optional, imported here only);
* :func:`coefficient_table` — the reduced coefficients of a database as plain CSV;
* :func:`rotor_bearing_model`, :func:`rotor_system`, :func:`load_sources` — rotor bearing models
  from databases and surrogates (defined in :mod:`tpjb.rotor.sources`, importable from here);
* :func:`campbell_dataset`, :func:`stability_dataset`, :func:`unbalance_dataset` — rotor results
  as CF-style xarray Datasets for NetCDF.

Frames: the database's x horizontal, y up (docs/conventions.md); ROSS's bearing element uses the same
x/y naming and the same sign convention ``f = −K q − C q'``.
"""

from __future__ import annotations

import csv
import io
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import xarray as xr

from tpjb import __version__
from tpjb.io.netcdf import CONVENTIONS
from tpjb.rotor.sources import at_pressure as _at_pressure
from tpjb.rotor.sources import load_sources, rotor_bearing_model, rotor_system
from tpjb.units import RPM

__all__ = ["campbell_dataset", "coefficient_table", "load_sources", "rotor_bearing_model", "rotor_system",
           "ross_tag", "sequence_str", "stability_dataset", "to_ross_bearing", "unbalance_dataset",
           "write_dataset"]


def ross_tag(dataset: xr.Dataset, node: int, p_inj_bar: float) -> str:
    """Default ROSS tag of a bearing exported from ``dataset``: unique per node and pressure."""
    name = str(dataset.attrs.get("bearing_file", "")).rsplit("/", 1)[-1] or "bearing"
    return f"tpjb {name} node {int(node)} {p_inj_bar:g} bar"


def to_ross_bearing(dataset: xr.Dataset, node: int, p_inj_bar: float, **kwargs: Any) -> Any:
    """A ROSS ``BearingElement`` with the synchronously reduced coefficients against speed.

    Parameters
    ----------
    dataset : grid database (:mod:`tpjb.database`), dims ``(speed_rpm, p_inj_bar, row, col)``.
    node : ROSS shaft node number (ROSS numbers nodes from 0).
    p_inj_bar : injection pressure [bar], one of the database's.
    kwargs : passed to ``ross.BearingElement`` (e.g. ``tag``, ``scale_factor``); the default tag
        (:func:`ross_tag`) names the bearing file, the node and the pressure, so that bearings
        exported from one database at different nodes get different tags (ROSS requires it).

    Returns
    -------
    ``ross.BearingElement`` with ``frequency`` in rad/s and K [N/m], C [N s/m] at each converged
    speed of the pressure (non-converged points are left out).
    """
    import ross

    sub = _at_pressure(dataset, p_inj_bar)
    K = sub["K_reduced"].transpose("speed_rpm", "row", "col").values
    C = sub["C_reduced"].transpose("speed_rpm", "row", "col").values
    freq = sub["speed_rpm"].values * RPM
    kwargs.setdefault("tag", ross_tag(dataset, node, p_inj_bar))
    return ross.BearingElement(
        n=int(node), frequency=freq,
        kxx=K[:, 0, 0], kxy=K[:, 0, 1], kyx=K[:, 1, 0], kyy=K[:, 1, 1],
        cxx=C[:, 0, 0], cxy=C[:, 0, 1], cyx=C[:, 1, 0], cyy=C[:, 1, 1], **kwargs)


def coefficient_table(dataset: xr.Dataset) -> str:
    """Plain CSV of the reduced coefficients: one row per (speed, pressure).

    Columns ``speed_rpm, p_inj_bar, converged, kxx, kxy, kyx, kyy`` [N/m], ``cxx, cxy, cyx, cyy``
    [N s/m], ``eccentricity_ratio, h_min_m, T_max_c, power_loss_w, T_pad_max_c``; empty cells where
    a point did not converge or the physics has no such output.
    """
    flat = dataset.stack(point=["speed_rpm", "p_inj_bar"]) if "point" not in dataset.dims else dataset
    cols = ["speed_rpm", "p_inj_bar", "converged", "kxx", "kxy", "kyx", "kyy", "cxx", "cxy", "cyx", "cyy",
            "eccentricity_ratio", "h_min_m", "T_max_c", "power_loss_w", "T_pad_max_c"]
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(cols)

    def fmt(x: float) -> str:
        return "" if not np.isfinite(x) else f"{x:.8g}"

    K = flat["K_reduced"].transpose("point", "row", "col").values
    C = flat["C_reduced"].transpose("point", "row", "col").values
    for i in range(flat.sizes["point"]):
        row = [fmt(float(flat["speed_rpm"].values[i])), fmt(float(flat["p_inj_bar"].values[i])),
               str(int(flat["converged"].values[i]))]
        row += [fmt(v) for v in K[i].ravel()] + [fmt(v) for v in C[i].ravel()]
        for name in ("eccentricity_ratio", "h_min", "T_max", "power_loss", "T_pad_max"):
            row.append(fmt(float(flat[name].values[i])) if name in flat else "")
        w.writerow(row)
    return buf.getvalue()


# ----------------------------------------------------------------------------------------------
# rotor results as Datasets


def _attrs(title: str, extra: Mapping[str, Any] | None, kind: str) -> dict[str, Any]:
    a = {"Conventions": CONVENTIONS, "title": title, "source": f"tpjb {__version__} tpjb.rotor",
         "history": f"created by tpjb {__version__} tpjb.export", "tpjb_version": __version__}
    a.update({k: v for k, v in (extra or {}).items() if isinstance(v, (str, int, float))})
    a["kind"] = kind
    return a


def campbell_dataset(camp: Any, p_inj_bar: float, attrs: Mapping[str, Any] | None = None) -> xr.Dataset:
    """A :class:`tpjb.rotor.Campbell` as a Dataset over (speed_rpm, mode).

    The 1× crossings of the forward and mixed branches are attributes holding numbers (a float
    array; read with ``numpy.atleast_1d``, a single value comes back as a scalar):
    ``critical_speeds_rpm`` [rpm], those with a damping ratio up to
    ``tpjb.rotor.modal.API_MAX_DAMPING_RATIO`` (amplification factor ≥ 2.5), with
    ``critical_log_decrements``, ``critical_forward_fractions`` and ``critical_modes`` beside it;
    ``damped_crossing_speeds_rpm`` the critically damped rest.
    """
    from tpjb.rotor.modal import API_MAX_DAMPING_RATIO

    s = np.asarray(camp.speeds_rpm, float)
    m = np.arange(1, camp.frequencies_hz.shape[1] + 1)
    cross = [c for c in camp.criticals() if c.whirl != "backward"]
    crit = [c for c in cross if c.damping_ratio <= API_MAX_DAMPING_RATIO]
    ds = xr.Dataset(
        {"frequency": (("speed_rpm", "mode"), camp.frequencies_hz,
                       {"units": "Hz", "long_name": "damped natural frequency (tracked mode)"}),
         "log_decrement": (("speed_rpm", "mode"), camp.log_decrements,
                           {"units": "1", "long_name": "logarithmic decrement"}),
         "damping_ratio": (("speed_rpm", "mode"), camp.damping_ratios,
                           {"units": "1", "long_name": "modal damping ratio"}),
         "forward_fraction": (("speed_rpm", "mode"), camp.forward_fraction,
                              {"units": "1", "long_name": "forward-whirl share of the mode"})},
        coords={"speed_rpm": ("speed_rpm", s, {"units": "1/min", "long_name": "rotor speed"}),
                "mode": ("mode", m, {"long_name": "tracked mode number"})})
    ds.attrs = _attrs("tpjb Campbell diagram", {**(attrs or {}), "p_inj_bar": float(p_inj_bar),
                      "critical_max_damping_ratio": API_MAX_DAMPING_RATIO}, "campbell")
    ds.attrs.update({
        "critical_speeds_rpm": np.array([c.speed_rpm for c in crit], float),
        "critical_log_decrements": np.array([c.log_decrement for c in crit], float),
        "critical_forward_fractions": np.array([c.forward_fraction for c in crit], float),
        "critical_modes": np.array([c.mode + 1 for c in crit], np.int32),
        "damped_crossing_speeds_rpm": np.array([c.speed_rpm for c in cross if c not in crit], float)})
    return ds


def stability_dataset(smap: Any, attrs: Mapping[str, Any] | None = None) -> xr.Dataset:
    """A :class:`tpjb.rotor.StabilityMap` as a Dataset over (p_inj_bar, speed_rpm)."""
    ds = xr.Dataset(
        {"least_log_decrement": (("p_inj_bar", "speed_rpm"), smap.least_log_decrement,
                                 {"units": "1", "long_name": "smallest log decrement of the rotor modes"}),
         "least_mode_frequency": (("p_inj_bar", "speed_rpm"), smap.least_mode_hz,
                                  {"units": "Hz", "long_name": "damped frequency of the least damped mode"}),
         "onset_speed": (("p_inj_bar",), smap.onset_speed_rpm,
                         {"units": "1/min", "long_name": "instability onset speed (NaN: stable in range)"})},
        coords={"p_inj_bar": ("p_inj_bar", np.asarray(smap.p_inj_bar, float),
                              {"units": "bar", "long_name": "injection pressure"}),
                "speed_rpm": ("speed_rpm", np.asarray(smap.speeds_rpm, float),
                              {"units": "1/min", "long_name": "rotor speed"})})
    ds.attrs = _attrs("tpjb stability map", attrs, "stability")
    return ds


def unbalance_dataset(responses: Mapping[str, Any], reports: Mapping[str, Any], p_inj_bar: float,
                      attrs: Mapping[str, Any] | None = None) -> xr.Dataset:
    """Unbalance responses per case (dims ``case, speed_rpm``) with the API 617 figures as attributes."""
    cases = list(responses)
    s = np.asarray(responses[cases[0]].speeds_rpm, float)
    amp = np.stack([responses[c].amplitude_pkpk for c in cases])
    ph = np.stack([responses[c].phase_deg for c in cases])
    ds = xr.Dataset(
        {"amplitude_pkpk": (("case", "speed_rpm"), amp,
                            {"units": "m", "long_name": "peak-to-peak major-axis amplitude at the probe"}),
         "phase": (("case", "speed_rpm"), ph,
                   {"units": "degree", "long_name": "phase of the forward component"}),
         "api_limit": ((), reports[cases[0]].limit_um_pkpk * 1e-6,
                       {"units": "m", "long_name": "API 617 amplitude limit A1 (peak-to-peak)"})},
        coords={"case": ("case", np.array(cases, dtype=str)),
                "speed_rpm": ("speed_rpm", s, {"units": "1/min", "long_name": "rotor speed"})})
    extra: dict[str, Any] = {"p_inj_bar": float(p_inj_bar),
                             "probe_node": int(responses[cases[0]].probe_node)}
    for c in cases:
        r = reports[c]
        extra[f"{c}_critical_speeds_rpm"] = ", ".join(f"{v:.1f}" for v in r.critical_speeds_rpm) or "none"
        extra[f"{c}_amplification_factors"] = ", ".join(f"{v:.2f}" for v in r.amplification_factors) or "none"
        extra[f"{c}_separation_margins_percent"] = ", ".join(
            f"{v:.1f}" for v in r.separation_margins_percent) or "none"
        extra[f"{c}_max_amplitude_um_pkpk"] = float(r.max_amplitude_um_pkpk)
        extra[f"{c}_api_passes"] = int(r.passes)
    ds.attrs = _attrs("tpjb unbalance response", {**(attrs or {}), **extra}, "unbalance")
    return ds


def write_dataset(ds: xr.Dataset, path: str, *, fill_nan: bool = True) -> None:
    """Write a rotor result Dataset (:func:`tpjb.io.netcdf.write_netcdf`: NetCDF4, NaN as the fill
    value of float variables, atomically; ``kind`` from the dataset's attribute). ``fill_nan`` is
    kept for callers; the one writer always uses NaN."""
    from tpjb.io.netcdf import write_netcdf

    write_netcdf(ds, path)


def sequence_str(values: Sequence[float]) -> str:
    """Comma-separated numbers for a NetCDF attribute."""
    return ", ".join(f"{v:g}" for v in values)


def onset_dataset(maps: Mapping[str, Any], q0_n_m: Mapping[str, float],
                  attrs: Mapping[str, Any] | None = None) -> xr.Dataset:
    """Onset maps (:class:`tpjb.rotor.onset.OnsetMap`, one per case, same Q and speed grids) as a Dataset.

    Variables: ``onset_speed_rpm(case, cross_coupling_n_m)`` (NaN: stable over the speed range),
    ``least_log_decrement(case, cross_coupling_n_m, speed_rpm)``, the onset zone of each case
    ``onset_zone_low_rpm``/``onset_zone_high_rpm(case)`` (the lowest and highest finite onset speed
    over the swept Q, NaN when none), ``q0_n_m(case)`` (the Level I cross-coupling that zeroes the
    least log decrement at the maximum continuous speed, NaN beyond the swept range) and
    ``monotone(case)`` (1 when the onset speed never rises with Q).
    """
    cases = list(maps)
    first = maps[cases[0]]
    q = np.asarray(first.cross_coupling_n_m, float)
    onset = np.stack([np.asarray(maps[c].onset_speed_rpm, float) for c in cases])
    delta = np.stack([np.asarray(maps[c].least_log_decrement, float) for c in cases])
    low = np.array([np.nanmin(o) if np.isfinite(o).any() else np.nan for o in onset])
    high = np.array([np.nanmax(o) if np.isfinite(o).any() else np.nan for o in onset])
    mono = np.array([_monotone(o) for o in onset], np.int8)
    rpm = {"units": "1/min"}
    ds = xr.Dataset(
        {"onset_speed_rpm": (("case", "cross_coupling_n_m"), onset,
                             {**rpm, "long_name": "instability onset speed (NaN: stable over the range)"}),
         "least_log_decrement": (("case", "cross_coupling_n_m", "speed_rpm"), delta,
                                 {"units": "1", "long_name": "least log decrement of the rotor modes"}),
         "onset_zone_low_rpm": (("case",), low, {**rpm, "long_name": "lowest onset speed over the swept Q"}),
         "onset_zone_high_rpm": (("case",), high,
                                 {**rpm, "long_name": "highest onset speed over the swept Q"}),
         "q0_n_m": (("case",), np.array([q0_n_m.get(c, np.nan) for c in cases], float),
                    {"units": "N m-1", "long_name": "cross-coupling zeroing the least log decrement at the "
                                                    "maximum continuous speed (API 617 Level I Q0)"}),
         "monotone": (("case",), mono, {"units": "1", "long_name": "onset speed never rises with Q (1)"})},
        coords={"case": ("case", np.array(cases, dtype=str)),
                "cross_coupling_n_m": ("cross_coupling_n_m", q,
                                       {"units": "N m-1", "long_name": "total destabilising cross-coupling"}),
                "speed_rpm": ("speed_rpm", np.asarray(first.speeds_rpm, float),
                              {**rpm, "long_name": "rotor speed"})})
    ds.attrs = _attrs("tpjb instability onset map", attrs, "onset")
    return ds


def _monotone(onset: np.ndarray, rel_tol: float = 1e-6) -> bool:
    """Once finite the onset speed stays finite and never rises (:func:`tpjb.rotor.onset.check_monotone`)."""
    from tpjb.rotor.onset import OnsetError, OnsetMap, check_monotone

    z = np.zeros(onset.size)
    try:
        check_monotone(OnsetMap(z, onset, z[:1], z[:, None]), rel_tol)
    except OnsetError:
        return False
    return True
