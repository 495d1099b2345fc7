"""Rotor figures: Campbell diagram with the 1× line, stability map, Level-I map, unbalance Bode plot,
mode shapes at the critical speeds.

Each function takes result objects of :mod:`tpjb.rotor` and returns a matplotlib Figure; with
``path`` the figure is also saved there (format from the suffix). The Agg backend is used, so no
display is needed.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

from tpjb.rotor.modal import Campbell, LevelOneMap, StabilityMap  # noqa: E402
from tpjb.rotor.unbalance import ApiReport, UnbalanceResponse  # noqa: E402


def _finish(fig: Figure, path: str | Path | None) -> Figure:
    fig.tight_layout()
    if path is not None:
        from tpjb.io.atomic import atomic_path

        with atomic_path(path) as tmp:
            fig.savefig(tmp, dpi=150)
    return fig


def _shade(ax, speed_range_rpm):
    if speed_range_rpm is not None:
        ax.axvspan(*speed_range_rpm, color="0.9", zorder=0, label="operating range")


def campbell_figure(cm: Campbell, path: str | Path | None = None,
                    speed_range_rpm: tuple[float, float] | None = None, title: str = "") -> Figure:
    """Damped natural frequencies against speed (forward solid, mixed dash-dotted, backward
    dashed), 1× line, and log decrement (lower panel); critical speeds (forward and mixed 1×
    crossings) marked."""
    fig, (ax, ax2) = plt.subplots(2, 1, figsize=(7, 7), sharex=True, height_ratios=[2, 1])
    s = cm.speeds_rpm
    for j in range(cm.frequencies_hz.shape[1]):
        w = cm.whirl[:, j]
        f = cm.frequencies_hz[:, j] * 60.0
        ax.plot(s, np.where(w == "forward", f, np.nan), "-", color=f"C{j % 10}", label=f"mode {j + 1}")
        ax.plot(s, np.where(w == "mixed", f, np.nan), "-.", color=f"C{j % 10}")
        ax.plot(s, np.where(w == "backward", f, np.nan), "--", color=f"C{j % 10}")
        ax2.plot(s, cm.log_decrements[:, j], "-", color=f"C{j % 10}")
    ax.plot(s, s, "k-", lw=0.8, label="1×")
    from tpjb.rotor.modal import API_MAX_DAMPING_RATIO

    for _, n in cm.critical_speeds_rpm(max_damping_ratio=API_MAX_DAMPING_RATIO):
        ax.plot([n], [n], "ko", mfc="none")
    _shade(ax, speed_range_rpm)
    _shade(ax2, speed_range_rpm)
    ax.set_ylabel("damped natural frequency [cpm]")
    ax.set_ylim(0, np.nanmax(cm.frequencies_hz) * 60 * 1.05)
    ax.legend(fontsize=7, ncol=2)
    ax.set_title(title or "Campbell diagram (solid forward, dash-dot mixed, dashed backward)")
    ax2.axhline(0.0, color="k", lw=0.8)
    ax2.set_ylabel("log decrement [-]")
    ax2.set_xlabel("speed [rpm]")
    return _finish(fig, path)


def stability_figure(st: StabilityMap, path: str | Path | None = None,
                     speed_range_rpm: tuple[float, float] | None = None) -> Figure:
    """Least log decrement against speed for each injection pressure, onset speeds marked."""
    fig, ax = plt.subplots(figsize=(7, 4))
    for a, p in enumerate(st.p_inj_bar):
        ax.plot(st.speeds_rpm, st.least_log_decrement[a], "-o", ms=3, label=f"{p:g} bar")
        if np.isfinite(st.onset_speed_rpm[a]):
            ax.axvline(st.onset_speed_rpm[a], color=f"C{a}", ls=":")
    ax.axhline(0.0, color="k", lw=0.8)
    _shade(ax, speed_range_rpm)
    ax.set_xlabel("speed [rpm]")
    ax.set_ylabel("least log decrement [-]")
    ax.set_title("Stability map (dotted: onset speed)")
    ax.legend()
    return _finish(fig, path)


def level_one_figure(lv: LevelOneMap, path: str | Path | None = None) -> Figure:
    """API 617 Level-I style map: log decrement against cross-coupled stiffness."""
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(lv.q_n_m / 1e6, lv.log_decrement, "-o", ms=3)
    ax.axhline(0.0, color="k", lw=0.8)
    ax.axhline(0.1, color="r", lw=0.8, ls="--", label="δ = 0.1 (API 617 Level I)")
    if np.isfinite(lv.q0_n_m):
        ax.axvline(lv.q0_n_m / 1e6, color="k", ls=":", label=f"Q0 = {lv.q0_n_m / 1e6:.3g} MN/m")
    ax.set_xlabel(f"cross-coupled stiffness at node {lv.node} [MN/m]")
    ax.set_ylabel("log decrement, first forward mode [-]")
    ax.set_title(f"Level-I map at {lv.speed_rpm:g} rpm")
    ax.legend()
    return _finish(fig, path)


def unbalance_figure(resp: UnbalanceResponse, report: ApiReport | None = None,
                     path: str | Path | None = None,
                     speed_range_rpm: tuple[float, float] | None = None, title: str = "") -> Figure:
    """Bode plot at the probe: major-axis pk-pk amplitude (µm) and phase; API limit, criticals."""
    fig, (ax, ax2) = plt.subplots(2, 1, figsize=(7, 6), sharex=True, height_ratios=[2, 1])
    s = resp.speeds_rpm
    ax.plot(s, resp.amplitude_pkpk * 1e6, "-", label=f"node {resp.probe_node}")
    if report is not None:
        ax.axhline(report.limit_um_pkpk, color="r", ls="--", label=f"API A1 = {report.limit_um_pkpk:.1f} µm")
        for n, af in zip(report.critical_speeds_rpm, report.amplification_factors, strict=True):
            ax.axvline(n, color="k", ls=":", lw=0.8)
            ax.annotate(f"{n:.0f} rpm\nAF {af:.2g}", (n, ax.get_ylim()[1] * 0.85), fontsize=7)
    _shade(ax, speed_range_rpm)
    ax.set_ylabel("amplitude, major axis [µm pk-pk]")
    ax.set_title(title or "Unbalance response")
    ax.legend(fontsize=8)
    from tpjb.plots.paper import unwrapped_deg

    ax2.plot(s, unwrapped_deg(resp.phase_deg), "-")
    ax2.set_ylabel("phase, unwrapped [deg]")
    ax2.set_xlabel("speed [rpm]")
    return _finish(fig, path)


def display_shape(shape: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The x and y deflections along the shaft of a complex rotor mode shape (DOFs x, y, α, β per
    node), rotated in phase so that the largest translation is real and positive, then scaled to a
    largest |translation| of 1: the shape at the instant of its largest deflection."""
    X, Y = shape[0::4], shape[1::4]
    both = np.concatenate([X, Y])
    k = int(np.argmax(np.abs(both)))
    rot = np.exp(-1j * np.angle(both[k])) / max(float(np.abs(both[k])), np.finfo(float).tiny)
    return (X * rot).real, (Y * rot).real


def modes_at_speeds(system, speeds_rpm, p_inj_bar: float = 0.0, *, reduced: bool = False,
                    n_modes: int = 8) -> list[tuple[float, object, int]]:
    """For each speed (a critical speed, a 1× crossing): the damped modes of ``system`` solved at
    that speed and the index of the forward or mixed mode whose damped frequency is nearest to the
    speed (any mode if all are backward). Returns ``[(speed_rpm, Modes, index)]``."""
    from tpjb.rotor.modal import damped_modes

    out = []
    for speed in speeds_rpm:
        md = damped_modes(system.matrices(float(speed), p_inj_bar, reduced=reduced), n_modes)
        same = [i for i in range(len(md)) if md.whirl[i] != "backward"] or list(range(len(md)))
        i = min(same, key=lambda j: abs(md.frequencies_hz[j] * 60.0 - float(speed)))
        out.append((float(speed), md, i))
    return out


def critical_modes(system, cm: Campbell, p_inj_bar: float = 0.0, *, reduced: bool = False,
                   max_damping_ratio: float | None = None) -> list[tuple[object, object, int]]:
    """:func:`modes_at_speeds` at the critical speeds of ``cm`` (forward and mixed 1× crossings,
    up to ``max_damping_ratio``). Returns ``[(Critical, Modes, index)]``."""
    crit = [c for c in cm.criticals() if c.whirl != "backward"
            and (max_damping_ratio is None or c.damping_ratio <= max_damping_ratio)]
    found = modes_at_speeds(system, [c.speed_rpm for c in crit], p_inj_bar, reduced=reduced,
                            n_modes=cm.frequencies_hz.shape[1] + 4)
    return [(c, md, i) for c, (_, md, i) in zip(crit, found, strict=True)]


def mode_shapes_figure(rotor, shapes: list[tuple[str, np.ndarray]], path: str | Path | None = None,
                       bearing_nodes: tuple[int, ...] = (), title: str = "") -> Figure:
    """Mode shapes along the shaft, one panel each: x (solid) and y (dashed) deflection from
    :func:`display_shape` against the axial position, bearings (triangles) and disks (squares)
    marked at their nodes.

    Parameters
    ----------
    rotor : :class:`tpjb.rotor.model.Rotor` (node positions, disks).
    shapes : ``(label, complex shape over rotor.n_dofs)`` per panel, e.g. from :func:`critical_modes`.
    bearing_nodes : nodes of the supports to mark.
    """
    z = rotor.positions
    n = max(1, len(shapes))
    fig, axes = plt.subplots(n, 1, figsize=(7, 1.9 * n + 0.8), sharex=True, squeeze=False)
    for ax, (label, shape) in zip(axes[:, 0], shapes, strict=False):
        x, y = display_shape(np.asarray(shape))
        ax.axhline(0.0, color="0.6", lw=0.6)
        ax.plot(z, x, "-", color="C0", label="x")
        ax.plot(z, y, "--", color="C1", label="y")
        for node in bearing_nodes:
            ax.plot([z[rotor.index(node)]], [-1.15], "k^", ms=7, clip_on=False)
        for d in rotor.disks:
            ax.plot([z[rotor.index(d.node)]], [0.0], "s", color="0.3", ms=5, mfc="none")
        ax.set_ylim(-1.25, 1.25)
        ax.set_ylabel("deflection [-]")
        ax.set_title(label, fontsize=9)
        ax.grid(alpha=0.3)
    axes[0, 0].legend(fontsize=7, loc="upper right")
    axes[-1, 0].set_xlabel("axial position z [m] (triangles: bearings, squares: disks)")
    if title:
        fig.suptitle(title)
    return _finish(fig, path)


def critical_mode_shapes_figure(system, cm: Campbell, p_inj_bar: float = 0.0, path: str | Path | None = None,
                                *, reduced: bool = False, title: str = "") -> Figure:
    """:func:`mode_shapes_figure` of the modes at the critical speeds of ``cm`` (forward and mixed
    1× crossings with ζ up to the API 617 bound; :func:`critical_modes`)."""
    from tpjb.rotor.modal import API_MAX_DAMPING_RATIO

    crit = [c.speed_rpm for c in cm.criticals() if c.whirl != "backward"
            and c.damping_ratio <= API_MAX_DAMPING_RATIO]
    return speeds_mode_shapes_figure(system, crit, p_inj_bar, path, reduced=reduced, title=title,
                                     n_modes=cm.frequencies_hz.shape[1] + 4)


def speeds_mode_shapes_figure(system, speeds_rpm, p_inj_bar: float = 0.0, path: str | Path | None = None,
                              *, reduced: bool = False, title: str = "", n_modes: int = 8) -> Figure:
    """:func:`mode_shapes_figure` of the modes at the given critical speeds (:func:`modes_at_speeds`);
    no speed gives one panel saying that there is no critical speed in the range."""
    from tpjb.rotor.modal import API_MAX_DAMPING_RATIO

    found = modes_at_speeds(system, speeds_rpm, p_inj_bar, reduced=reduced, n_modes=n_modes)
    shapes = [(f"critical {n:.0f} rpm: {md.frequencies_hz[i] * 60:.0f} cpm, {md.whirl[i]}, "
               f"ζ = {md.damping_ratios[i]:.3f}", md.shapes[i]) for n, md, i in found]
    if not shapes:
        fig, ax = plt.subplots(figsize=(7, 2))
        ax.text(0.5, 0.5, "no critical speed in the speed range (no forward 1x crossing with "
                f"ζ ≤ {API_MAX_DAMPING_RATIO:g})", ha="center", va="center", transform=ax.transAxes)
        ax.set_axis_off()
        return _finish(fig, path)
    nodes = tuple(s.node for s in system.supports)
    return mode_shapes_figure(system.rotor, shapes, path, nodes,
                              title or "Mode shapes at the critical speeds")
