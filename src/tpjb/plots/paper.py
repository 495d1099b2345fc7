"""Counterparts of the paper's Figs 6–11 (Cerda Varela & Santos 2012) and the rotor-stage figures.

* Figs 6, 7 — :func:`fields_figure`: pressure and temperature on the pads at one speed, one row per
  injection pressure;
* Fig 8 — :func:`performance_figure`: h_min, T_max and T_mean against speed per pressure;
* Fig 9 — :func:`unbalance_figure`: unbalance response at the probe node per case (Bode:
  amplitude and unwrapped phase);
* Fig 10 — :func:`stability_figure`: least logarithmic decrement against speed, onset speeds;
* Fig 11 — :func:`damping_figure`: damping ratios of two rotor modes against speed;
* :func:`campbell_figure`, :func:`coefficients_figure` (reduced K, C against speed, with the
  surrogate's mean ± 2σ when given).

Inputs are the Datasets of :mod:`tpjb.database` and :mod:`tpjb.export`; every function returns a
``matplotlib.figure.Figure`` without touching pyplot state. Points that did not converge are drawn
as hollow markers (:func:`mark_failed`).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import xarray as xr
from matplotlib.figure import Figure

from tpjb.plots.active import case_of
from tpjb.plots.fields import plot_field

COLORS = ("tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple", "tab:brown")


def _shade_range(ax: Any, speed_range_rpm: Sequence[float] | None) -> None:
    if speed_range_rpm is not None:
        ax.axvspan(speed_range_rpm[0], speed_range_rpm[1], color="0.9", zorder=0, label="operating range")


def failed(db: xr.Dataset, **sel: Any) -> np.ndarray:
    """Mask of the points that did not converge (``converged == 0``) along the remaining dim."""
    if "converged" not in db:
        return np.zeros(db.sizes.get("speed_rpm", 0), dtype=bool)
    return np.asarray(db["converged"].sel(**sel).values == 0)


def mark_failed(ax: Any, x: np.ndarray, mask: np.ndarray, color: str, raw: np.ndarray | None = None,
                label: bool = True) -> None:
    """Hollow markers at the points that did not converge: at their unconverged value where the
    data keeps one (``raw_*`` variables of point files), else on the panel's bottom edge (a grid
    database holds no value for them; the line through the converged points has a gap there)."""
    if not mask.any():
        return
    kw = {"marker": "o", "ms": 6, "mfc": "none", "mec": color, "ls": "none",
          "label": "not converged (hollow)" if label else None}
    if raw is not None and np.isfinite(raw[mask]).any():
        ax.plot(x[mask], raw[mask], **kw)
    else:
        ax.plot(x[mask], np.full(int(mask.sum()), 0.02), transform=ax.get_xaxis_transform(),
                clip_on=False, **kw)


def _raw(db: xr.Dataset, name: str, **sel: Any) -> np.ndarray | None:
    return db[f"raw_{name}"].sel(**sel).values if f"raw_{name}" in db else None


def fields_figure(points: Mapping[float, xr.Dataset], speed_rpm: float,
                  names: Sequence[str] = ("pressure", "temperature")) -> Figure:
    """Fields on the pads at one speed (paper Figs 6, 7): rows = injection pressure, columns = field.

    Parameters
    ----------
    points : injection pressure [bar] → point dataset at ``speed_rpm``.
    speed_rpm : the speed [rpm] (title only).
    names : fields to show, one column each.
    """
    ps = sorted(points)
    names = [n for n in names if any(f"field_{n}" in points[p] for p in ps)]
    has_h = any("field_film_thickness" in points[p] for p in ps)
    if "temperature" not in names and "film_thickness" not in names and has_h:
        names.append("film_thickness")  # isothermal runs have no temperature field
    names = names or ["pressure"]
    fig = Figure(figsize=(5.2 * len(names), 2.2 * len(ps) + 0.6), layout="constrained")
    axes = np.atleast_2d(fig.subplots(len(ps), len(names), squeeze=False))
    for j, name in enumerate(names):
        # common colour scale per column, across pressures
        vals = []
        for p in ps:
            da = points[p].get(f"field_{name}")
            if da is not None:
                vals.append(da.values[np.isfinite(da.values)])
        lim = (float(np.min(np.concatenate(vals))), float(np.max(np.concatenate(vals)))) \
            if vals and sum(v.size for v in vals) else (None, None)
        for i, p in enumerate(ps):
            ax = axes[i, j]
            from tpjb.plots.fields import SCALE

            sc = SCALE.get(name, (1.0, ""))[0]
            cs = plot_field(ax, points[p], name, vmin=None if lim[0] is None else lim[0] * sc,
                            vmax=None if lim[1] is None else lim[1] * sc,
                            cmap="viridis" if name == "pressure" else "inferno")
            ok = int(points[p].attrs.get("converged", 1))
            ax.set_title(f"{ax.get_title()} — {p:g} bar" + ("" if ok else " (NOT CONVERGED)"), fontsize=9)
            if cs is not None:
                fig.colorbar(cs, ax=ax, shrink=0.9)
    fig.suptitle(f"Film {' and '.join(n.replace('_', ' ') for n in names)} at {speed_rpm:g} rpm")
    return fig


def performance_figure(db: xr.Dataset, compared: xr.Dataset | None = None) -> Figure:
    """h_min, T_max and T_mean against speed, one curve per injection pressure (paper Fig. 8).

    ``compared``: the same grid solved with another film wall model (the pipeline's
    ``database/{bearing}_{model}.nc``, ``grid.compare_film_walls``), drawn dashed in the same
    colours, so that the figure shows what the paper's averaged adiabatic film changes. Without
    temperatures (isothermal physics) the last two panels show the power loss and the injected flow.
    """
    fig = Figure(figsize=(12, 3.6), layout="constrained")
    axes = fig.subplots(1, 3)
    spec = [("h_min", 1e6, "minimum film thickness [µm]"), ("T_max", 1.0, "maximum film temperature [°C]"),
            ("T_mean", 1.0, "mean film temperature [°C]")]
    if "T_max" not in db or not np.isfinite(db["T_max"].values).any():
        # isothermal run: no temperatures; show the power loss and the injected flow instead
        spec[1:] = [("power_loss", 1.0, "power loss [W]"),
                    ("flow_injected", 6e4, "injected flow [L/min]")]
    for ax, (name, sc, label) in zip(axes, spec, strict=True):
        if name not in db or not np.isfinite(db[name].values).any():
            ax.text(0.5, 0.5, f"{name}: not computed\n(physics = {db.attrs.get('physics', '?')})",
                    ha="center", va="center", transform=ax.transAxes)
        else:
            x = db["speed_rpm"].values
            for k, p in enumerate(db["p_inj_bar"].values):
                col = COLORS[k % len(COLORS)]
                ax.plot(x, db[name].sel(p_inj_bar=p).values * sc, "o-", ms=3, color=col, label=f"{p:g} bar")
                raw = _raw(db, name, p_inj_bar=p)
                mark_failed(ax, x, failed(db, p_inj_bar=p), col, None if raw is None else raw * sc,
                            label=not any(failed(db, p_inj_bar=q).any() for q in db["p_inj_bar"].values[:k]))
                if compared is not None and name in compared and p in compared["p_inj_bar"].values:
                    ax.plot(compared["speed_rpm"].values, compared[name].sel(p_inj_bar=p).values * sc,
                            "--", lw=1.2, color=col)
            if compared is not None:       # one legend entry per model for the line styles
                ax.plot([], [], "k-", label=_walls_label(db))
                ax.plot([], [], "k--", label=_walls_label(compared))
            ax.legend(fontsize=8)
        ax.set_xlabel("speed [rpm]")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    fig.suptitle(f"Bearing performance against speed ({db.attrs.get('physics', '')}, "
                 f"W = {db.attrs.get('load_n', float('nan')):.0f} N)")
    return fig


def _walls_label(db: xr.Dataset) -> str:
    """The film model of a database for a legend, from its ``film_walls`` attribute (older files
    without one: "film model not recorded")."""
    walls = str(db.attrs.get("film_walls", "film model not recorded"))
    return {"adiabatic": "averaged adiabatic film (paper)", "cross_film": "film resolved across (default)",
            "conductive": "averaged film, conductive walls"}.get(walls, walls)


def coefficients_figure(db: xr.Dataset, surrogate: Any = None) -> Figure:
    """Reduced stiffness and damping coefficients against speed per pressure (+ surrogate ± 2σ)."""
    fig = Figure(figsize=(12, 6.4), layout="constrained")
    axes = fig.subplots(2, 4)
    pairs = [("x", "x"), ("x", "y"), ("y", "x"), ("y", "y")]
    s = db["speed_rpm"].values
    fine = np.linspace(s.min(), s.max(), 120)
    pred = None
    if surrogate is not None:
        pred = surrogate.predict(speed_rpm=fine, p_inj_bar=db["p_inj_bar"].values, grid=True)
    for r, (name, sc, unit) in enumerate([("K_reduced", 1e-6, "MN/m"), ("C_reduced", 1e-3, "kN s/m")]):
        for c, (a, b) in enumerate(pairs):
            ax = axes[r, c]
            for k, p in enumerate(db["p_inj_bar"].values):
                col = COLORS[k % len(COLORS)]
                ax.plot(s, db[name].sel(p_inj_bar=p, row=a, col=b).values * sc, "o", ms=3, color=col,
                        label=f"{p:g} bar")
                raw = _raw(db, name, p_inj_bar=p, row=a, col=b)
                mark_failed(ax, s, failed(db, p_inj_bar=p), col, None if raw is None else raw * sc,
                            label=not any(failed(db, p_inj_bar=q).any() for q in db["p_inj_bar"].values[:k]))
                if pred is not None and name in pred:
                    m = pred[name].sel(p_inj_bar=p, row=a, col=b).values * sc
                    sd = pred[name + "_std"].sel(p_inj_bar=p, row=a, col=b).values * sc
                    ax.plot(fine, m, "-", color=col, lw=1)
                    ax.fill_between(fine, m - 2 * sd, m + 2 * sd, color=col, alpha=0.2, lw=0)
            ax.set_title(f"{name[0].lower()}{a}{b} [{unit}]", fontsize=9)
            ax.set_xlabel("speed [rpm]")
            ax.grid(alpha=0.3)
    axes[0, 0].legend(fontsize=7)
    fig.suptitle("Synchronously reduced coefficients: database (dots)"
                 + (", surrogate mean ± 2σ (lines, bands)" if surrogate is not None else "")
                 + ("; hollow: not converged" if failed(db).any() else ""))
    return fig


def campbell_figure(ds: xr.Dataset, speed_range_rpm: Sequence[float] | None = None) -> Figure:
    """Damped natural frequencies against speed with the 1× line; colour = log decrement."""
    fig = Figure(figsize=(7, 4.5), layout="constrained")
    ax = fig.subplots()
    _shade_range(ax, speed_range_rpm)
    s = ds["speed_rpm"].values
    from tpjb.rotor.modal import whirl_of

    style = {"forward": "-", "mixed": "-.", "backward": "--"}
    for m in ds["mode"].values:
        f = ds["frequency"].sel(mode=m).values
        whirl = whirl_of(float(np.nanmean(ds["forward_fraction"].sel(mode=m).values)))
        ax.plot(s, f, style[whirl], color="0.4", lw=0.8)
        sc = ax.scatter(s, f, c=ds["log_decrement"].sel(mode=m).values, cmap="RdYlGn", vmin=-0.1, vmax=1.0,
                        s=12, zorder=3)
    ax.plot(s, s / 60.0, "k:", label="1×")
    fig.colorbar(sc, ax=ax, label="log decrement")
    ax.set_xlabel("speed [rpm]")
    ax.set_ylabel("damped natural frequency [Hz]")
    ax.set_title(f"Campbell diagram, {_case_label(ds)} "
                 "(solid forward, dash-dot mixed, dashed backward)")
    ax.set_ylim(0, None)
    ax.legend(fontsize=8)
    return fig


def stability_figure(datasets: Sequence[xr.Dataset], speed_range_rpm: Sequence[float] | None = None
                     ) -> Figure:
    """Least log decrement against speed per injection pressure, onset speeds marked (paper Fig. 10)."""
    fig = Figure(figsize=(7, 4.5), layout="constrained")
    ax = fig.subplots()
    _shade_range(ax, speed_range_rpm)
    k = 0
    for ds in datasets:
        for p in ds["p_inj_bar"].values:
            col = COLORS[k % len(COLORS)]
            k += 1
            ax.plot(ds["speed_rpm"].values, ds["least_log_decrement"].sel(p_inj_bar=p).values, "o-", ms=3,
                    color=col, label=_case_label(ds, p))
            onset = float(ds["onset_speed"].sel(p_inj_bar=p))
            if np.isfinite(onset):
                ax.axvline(onset, color=col, ls=":", lw=1)
    ax.axhline(0.0, color="k", lw=0.8)
    ax.set_xlabel("speed [rpm]")
    ax.set_ylabel("least logarithmic decrement [-]")
    ax.set_title("Stability map (dotted: instability onset)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return fig


def unbalance_figure(datasets: Sequence[xr.Dataset], speed_range_rpm: Sequence[float] | None = None
                     ) -> Figure:
    """Bode plots at the probe (Fig. 9): per unbalance case, the amplitude (top) and the unwrapped
    phase (bottom), one curve per injection pressure."""
    cases = [str(c) for c in datasets[0]["case"].values]
    fig = Figure(figsize=(6 * len(cases), 6.0), layout="constrained")
    axes = fig.subplots(2, len(cases), squeeze=False, sharex="col", height_ratios=[2, 1])
    for c, case in enumerate(cases):
        ax, axp = axes[0, c], axes[1, c]
        _shade_range(ax, speed_range_rpm)
        _shade_range(axp, None)
        for k, ds in enumerate(datasets):
            col = COLORS[k % len(COLORS)]
            amp = ds["amplitude_pkpk"].sel(case=case).values * 1e6
            ax.semilogy(ds["speed_rpm"].values, amp, "-", color=col, label=_case_label(ds))
            if "phase" in ds:
                axp.plot(ds["speed_rpm"].values, unwrapped_deg(ds["phase"].sel(case=case).values), "-",
                         color=col)
        ax.axhline(float(datasets[0]["api_limit"]) * 1e6, color="k", ls="--", lw=0.8, label="API 617 limit")
        ax.set_ylabel(f"amplitude at node {datasets[0].attrs.get('probe_node', '?')} [µm pk-pk]")
        ax.set_title(f"unbalance case {case}")
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=8)
        axp.set_xlabel("speed [rpm]")
        axp.set_ylabel("phase [deg]")
        axp.grid(alpha=0.3)
    return fig


def _case_label(ds: xr.Dataset, p_inj_bar: float | None = None) -> str:
    """A rotor-study file's case (``bearing_case``: "passive" for the bearing without holes, whose
    pressure 0 is no injection, not "0 bar" with open holes); ``p_inj_bar`` labels one pressure of a
    file holding several."""
    if p_inj_bar is not None and ("bearing_case" not in ds.attrs or ds["p_inj_bar"].size > 1):
        return f"{float(p_inj_bar):g} bar"
    return case_of(ds)


def unwrapped_deg(phase_deg: np.ndarray) -> np.ndarray:
    """A phase [deg] without its ±360° jumps (``numpy.unwrap``), NaN kept where it is NaN."""
    out = np.array(phase_deg, dtype=float)
    ok = np.isfinite(out)
    out[ok] = np.degrees(np.unwrap(np.radians(out[ok])))
    return out


def pick_modes(ds: xr.Dataset) -> tuple[int, int]:
    """Two tracked modes for Fig. 11: the least damped one (approaching instability) and the
    lowest-frequency forward or mixed mode other than it (the one unbalance excites first; whirl as
    :func:`tpjb.rotor.modal.whirl_of` classifies it)."""
    dmin = ds["log_decrement"].min("speed_rpm").values
    m1 = int(ds["mode"].values[int(np.nanargmin(dmin))])
    from tpjb.rotor.modal import whirl_of

    fwd = [int(m) for m in ds["mode"].values
           if whirl_of(float(ds["forward_fraction"].sel(mode=m).mean())) != "backward" and int(m) != m1]
    if not fwd:
        fwd = [int(m) for m in ds["mode"].values if int(m) != m1]
    m2 = min(fwd, key=lambda m: float(ds["frequency"].sel(mode=m).mean())) if fwd else m1
    return m1, m2


def damping_figure(datasets: Sequence[xr.Dataset]) -> Figure:
    """Damping ratios of two rotor modes against speed per injection pressure (paper Fig. 11).

    The two modes are chosen in each dataset (pressure) by :func:`pick_modes`; the legend gives the
    tracked mode index, so a change of mode between pressures stays visible.
    """
    fig = Figure(figsize=(11, 4), layout="constrained")
    axes = fig.subplots(1, 2)
    picks = [pick_modes(ds) for ds in datasets]
    panels = ((axes[0], "mode 1 (least damped)"), (axes[1], "mode 2 (first forward)"))
    for i, (ax, label) in enumerate(panels):
        for k, ds in enumerate(datasets):
            m = picks[k][i]
            ax.plot(ds["speed_rpm"].values, ds["damping_ratio"].sel(mode=m).values, "o-", ms=3,
                    color=COLORS[k % len(COLORS)],
                    label=f"{_case_label(ds)} (tracked mode {m})")
        ax.set_xlabel("speed [rpm]")
        ax.set_ylabel("damping ratio [-]")
        ax.set_title(label)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    return fig
