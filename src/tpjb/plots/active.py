"""Figures of the rotor cases compared: passive baseline, fixed pressures, scheduled pressure, closed loop.

Each function takes the pipeline's rotor Datasets (:mod:`tpjb.export`) and returns a matplotlib Figure
(Agg backend). Cases are labelled by the files' ``bearing_case`` attribute ("passive" for the bearing
without holes, "0 bar" for open holes at zero gauge pressure, ...).
"""

from __future__ import annotations

from collections.abc import Sequence

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import xarray as xr  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402


def case_of(ds: xr.Dataset) -> str:
    """The case label of a rotor-study file (``bearing_case``; older files: their pressure)."""
    return str(ds.attrs.get("bearing_case") or f"{float(ds.attrs.get('p_inj_bar', 0.0)):g} bar")


def case_style(case: str, k: int) -> dict:
    """Line style of a case: the passive baseline black dashed, the others in colour order."""
    if case == "passive":
        return {"color": "k", "ls": "--"}
    return {"color": f"C{k}", "ls": "-"}


def _speed_axis(ax, speed_range_rpm: Sequence[float] | None) -> None:
    """Operating range shaded, speed on the x axis."""
    if speed_range_rpm is not None:
        ax.axvspan(*speed_range_rpm, color="0.92", zorder=0)
    ax.set_xlabel("speed [rpm]")


def onset_figure(ds: xr.Dataset, speed_range_rpm: Sequence[float] | None = None) -> Figure:
    """Onset map: onset speed against cross-coupling per case (left) and the onset zones (right)."""
    fig, (ax, az) = plt.subplots(1, 2, figsize=(10, 4), gridspec_kw={"width_ratios": [3, 2]})
    q = ds["cross_coupling_n_m"].values
    cases = [str(c) for c in ds["case"].values]
    for k, c in enumerate(cases):
        ax.plot(q / 1e6, ds["onset_speed_rpm"].sel(case=c).values, "o", ms=4, label=c,
                **case_style(c, k))
    qa = float(ds.attrs.get("wachel_q_a_n_m", np.nan))
    if np.isfinite(qa):
        ax.axvspan(qa / 1e6, 10 * qa / 1e6, color="0.85", zorder=0, label="Level I: q_A to 10 q_A")
    if speed_range_rpm is not None:
        ax.axhspan(*speed_range_rpm, color="C2", alpha=0.08, zorder=0, label="operating range")
    ax.set_xlabel("cross-coupling at the impellers Q [MN/m]")
    ax.set_ylabel("onset speed [rpm]")
    ax.set_title("Instability onset (no marker: stable over the range)")
    ax.legend(fontsize=8)
    lo, hi = ds["onset_zone_low_rpm"].values, ds["onset_zone_high_rpm"].values
    for k, c in enumerate(cases):
        if np.isfinite(lo[k]):
            az.barh(k, max(hi[k] - lo[k], 50.0), left=lo[k], color=case_style(c, k)["color"], alpha=0.6)
        else:
            az.text(float(ds["speed_rpm"].values[0]), k, "stable", va="center", fontsize=8)
    az.set_yticks(range(len(cases)), cases)
    az.set_xlim(float(ds["speed_rpm"].values[0]), float(ds["speed_rpm"].values[-1]))
    az.set_xlabel("speed [rpm]")
    az.set_title("Onset zone over the swept Q")
    fig.tight_layout()
    return fig


def closed_loop_figure(ds: xr.Dataset, speed_range_rpm: Sequence[float] | None = None) -> Figure:
    """Closed loops against their fixed bias: least log decrement (left), probe amplitude (right)."""
    fig, (ax, au) = plt.subplots(1, 2, figsize=(10, 4))
    s = ds["speed_rpm"].values
    for k, loop in enumerate(str(v) for v in ds["loop"].values):
        style = {"color": "k", "ls": "--"} if loop.startswith("fixed") else {"color": f"C{k}", "ls": "-"}
        r = ds.sel(loop=loop)
        ax.plot(s, r["least_log_decrement"].values, marker="o", ms=3, label=loop, **style)
        au.plot(s, r["amplitude_um"].values, marker="o", ms=3, label=loop, **style)
        sat = r["saturated"].values.astype(bool)
        if sat.any():
            au.plot(s[sat], r["amplitude_um"].values[sat], "x", color="r", ms=8)
    for a in (ax, au):
        _speed_axis(a, speed_range_rpm)
    ax.axhline(0.0, color="k", lw=0.8)
    ax.set_ylabel("least log decrement [-]")
    ax.set_title("Damping of the least damped mode")
    au.set_ylabel(f"amplitude at node {ds.attrs.get('probe_node', '?')} [um pk-pk]")
    au.set_title(f"Unbalance '{ds.attrs.get('unbalance_case', '')}' (x: a valve saturates)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    return fig


def schedule_figure(ds: xr.Dataset, speed_range_rpm: Sequence[float] | None = None) -> Figure:
    """Scheduled pressure (left) and the probe amplitude at it against every fixed grid pressure (right)."""
    fig, (ap, au) = plt.subplots(1, 2, figsize=(10, 4))
    s = ds["speed_rpm"].values
    ap.plot(s, ds["p_inj_opt_bar"].values, "o-", ms=3, color="C3")
    ap.set_ylabel("scheduled injection pressure [bar]")
    for k, p in enumerate(ds["p_inj_bar"].values):
        ok = ds["feasible_fixed"].sel(p_inj_bar=p).values.astype(bool)
        y = np.where(ok, ds["amplitude_fixed_um"].sel(p_inj_bar=p).values, np.nan)
        au.plot(s, y, color=f"C{k}", label=f"fixed {p:g} bar (where within the limits)")
    au.plot(s, ds["amplitude_opt_um"].values, "k--", lw=2, label="scheduled")
    if "confirm_speed_rpm" in ds.coords:
        au.plot(ds["confirm_speed_rpm"].values, ds["amplitude_direct_um"].values, "s", color="k", mfc="none",
                label="direct bearing solve at the schedule")
    for a in (ap, au):
        _speed_axis(a, speed_range_rpm)
    au.set_ylabel("amplitude at the probe [um pk-pk]")
    au.legend(fontsize=7)
    ap.set_title(f"h_min >= {ds.attrs.get('h_min_limit_m', float('nan')) * 1e6:g} um less "
                 f"{ds.attrs.get('k_sigma', 2):g} sigma")
    fig.tight_layout()
    return fig


def unbalance_cases_figure(datasets: Sequence[xr.Dataset], speed_range_rpm: Sequence[float] | None = None
                           ) -> Figure:
    """Fig. 9 with the passive baseline: amplitude at the probe per unbalance case, one curve per case."""
    cases = [str(c) for c in datasets[0]["case"].values]
    fig, axes = plt.subplots(1, len(cases), figsize=(6 * len(cases), 4.2), squeeze=False)
    for ax, case in zip(axes[0], cases, strict=True):
        _speed_axis(ax, speed_range_rpm)
        for k, ds in enumerate(datasets):
            label = case_of(ds)
            note = {"0 bar": " (holes open)", "passive": " (no holes)"}.get(label, "")
            ax.semilogy(ds["speed_rpm"].values, ds["amplitude_pkpk"].sel(case=case).values * 1e6,
                        label=label + note, **case_style(label, k))
        ax.axhline(float(datasets[0]["api_limit"]) * 1e6, color="0.4", ls=":", lw=1, label="API 617 limit")
        ax.set_ylabel(f"amplitude at node {datasets[0].attrs.get('probe_node', '?')} [um pk-pk]")
        ax.set_title(f"unbalance case {case}")
        ax.legend(fontsize=8)
    fig.tight_layout()
    return fig


def stability_cases_figure(datasets: Sequence[xr.Dataset], speed_range_rpm: Sequence[float] | None = None
                           ) -> Figure:
    """Fig. 10 without cross-coupling, with the passive baseline: least log decrement per case."""
    fig, ax = plt.subplots(figsize=(7, 4))
    _speed_axis(ax, speed_range_rpm)
    for k, ds in enumerate(datasets):
        label = case_of(ds)
        ax.plot(ds["speed_rpm"].values, ds["least_log_decrement"].isel(p_inj_bar=0).values, marker="o", ms=3,
                label=label, **case_style(label, k))
    ax.axhline(0.0, color="k", lw=0.8)
    ax.set_ylabel("least log decrement [-]")
    ax.set_title("Least log decrement, no cross-coupling (the onset map adds it)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    return fig


def modes_compared_figure(ds: xr.Dataset, speed_range_rpm: Sequence[float] | None = None) -> Figure:
    """Damping ratio against speed of the two physical modes (one panel each), every case."""
    kinds = [str(k) for k in ds["kind"].values]
    fig, axes = plt.subplots(1, len(kinds), figsize=(5 * len(kinds), 4), squeeze=False)
    s = ds["speed_rpm"].values
    for ax, kind in zip(axes[0], kinds, strict=True):
        for k, c in enumerate(str(v) for v in ds["case"].values):
            ax.plot(s, ds["damping_ratio"].sel(kind=kind, case=c).values, marker="o", ms=3, label=c,
                    **case_style(c, k))
        _speed_axis(ax, speed_range_rpm)
        ax.set_ylabel("damping ratio [-]")
        ax.set_title(kind.replace("_", " ") + f" (by MAC vs {ds.attrs.get('reference_case', '')})")
        ax.legend(fontsize=8)
    fig.tight_layout()
    return fig


__all__ = ["unbalance_cases_figure", "stability_cases_figure", "modes_compared_figure", "case_of",
           "case_style", "onset_figure", "closed_loop_figure", "schedule_figure"]
