"""Figures: failed points drawn hollow, the Bode phase unwrapped, mode shapes at the critical speeds.

References: a phase that is linear in speed and wrapped into (−180°, 180°] (unwrapping must give
the line back); a rigid-shaft Jeffcott rotor on orthotropic supports, whose two lowest modes are
straight-line translations in x and y at ω_d,i = √(k_i/m − (c/2m)²), speed-independent, so their
1× crossings are N_i = 60 ω_d,i / 2π and their shapes a uniform deflection in one direction.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from tpjb.plots import paper
from tpjb.plots.rotor import critical_mode_shapes_figure, critical_modes, display_shape

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "rotor"))
from test_rotor_modes import orthotropic_jeffcott  # noqa: E402


def _grid(failed_at: tuple[int, int] | None = None) -> xr.Dataset:
    s, p = np.array([3000.0, 4500.0, 6000.0, 7500.0]), np.array([0.0, 20.0])
    shape = (s.size, p.size)
    h = np.linspace(30e-6, 45e-6, s.size)[:, None] * np.ones(shape)
    conv = np.ones(shape, dtype=np.int8)
    K = np.ones(shape + (2, 2)) * 5e7
    if failed_at is not None:
        h[failed_at], conv[failed_at], K[failed_at] = np.nan, 0, np.nan
    sp = ("speed_rpm", "p_inj_bar")
    return xr.Dataset(
        {"h_min": (sp, h), "power_loss": (sp, h * 1e7), "flow_injected": (sp, h * 1e-2),
         "converged": (sp, conv),
         "K_reduced": (("speed_rpm", "p_inj_bar", "row", "col"), K),
         "C_reduced": (("speed_rpm", "p_inj_bar", "row", "col"), K * 1e-3)},
        coords={"speed_rpm": s, "p_inj_bar": p, "row": ["x", "y"], "col": ["x", "y"]},
        attrs={"physics": "isothermal", "load_n": 1918.0})


def _hollow(ax) -> list:
    return [ln for ln in ax.get_lines() if ln.get_markerfacecolor() == "none"]


def test_a_failed_point_is_hollow_and_a_gap_in_the_line():
    fig = paper.performance_figure(_grid(failed_at=(2, 1)))
    ax = fig.axes[0]
    hollow = _hollow(ax)
    assert len(hollow) == 1 and list(hollow[0].get_xdata()) == [6000.0]
    assert hollow[0].get_label() == "not converged (hollow)"
    line = [ln for ln in ax.get_lines() if ln.get_label() == "20 bar"][0]
    assert np.isnan(line.get_ydata()[2])
    assert not _hollow(paper.performance_figure(_grid()).axes[0])
    coef = paper.coefficients_figure(_grid(failed_at=(0, 0)))
    assert all(len(_hollow(ax)) == 1 for ax in coef.axes)
    assert "hollow: not converged" in coef.get_suptitle()


def test_raw_values_place_the_hollow_marker():
    db = _grid(failed_at=(1, 0))
    db["raw_h_min"] = db["h_min"].fillna(33e-6)
    hollow = _hollow(paper.performance_figure(db).axes[0])
    assert list(hollow[0].get_ydata()) == pytest.approx([33.0])


def test_unwrapped_phase_gives_the_line_back():
    true = np.linspace(0.0, -700.0, 50)
    wrapped = (true + 180.0) % 360.0 - 180.0
    assert paper.unwrapped_deg(wrapped) == pytest.approx(true, abs=1e-9)
    with_gap = wrapped.copy()
    with_gap[10] = np.nan
    out = paper.unwrapped_deg(with_gap)
    assert np.isnan(out[10]) and np.delete(out, 10) == pytest.approx(np.delete(true, 10), abs=1e-9)


def test_bode_figure_has_the_unwrapped_phase_under_the_amplitude():
    s = np.linspace(1000, 9000, 40)
    phase = (np.linspace(0, -400, s.size) + 180) % 360 - 180
    ds = xr.Dataset({"amplitude_pkpk": (("case", "speed_rpm"), np.ones((1, s.size)) * 1e-5),
                     "phase": (("case", "speed_rpm"), phase[None]), "api_limit": ((), 5e-5)},
                    coords={"case": ["u1"], "speed_rpm": s}, attrs={"p_inj_bar": 0.0, "probe_node": 3})
    fig = paper.unbalance_figure([ds])
    assert len(fig.axes) == 2 and fig.axes[1].get_ylabel() == "phase [deg]"
    y = fig.axes[1].get_lines()[0].get_ydata()
    assert y == pytest.approx(np.linspace(0, -400, s.size), abs=1e-9)


def test_display_shape_undoes_phase_and_scale():
    real = np.zeros(4 * 5)
    real[0::4] = [0.1, 0.5, 1.0, 0.5, 0.1]
    real[1::4] = [0.0, -0.2, -0.4, -0.2, 0.0]
    shape = real * 3.7 * np.exp(1j * 2.1)
    x, y = display_shape(shape)
    assert x == pytest.approx(real[0::4], abs=1e-12) and y == pytest.approx(real[1::4], abs=1e-12)


def test_mode_shapes_at_the_critical_speeds_of_an_orthotropic_jeffcott(tmp_path):
    from tpjb.rotor.modal import campbell

    sysm, (kx, ky, c, m) = orthotropic_jeffcott()
    wd = np.sqrt(np.array([kx, ky]) / m - (c / (2 * m)) ** 2)
    cm = campbell(sysm, np.linspace(1000.0, 15000.0, 57), n_modes=2)
    found = critical_modes(sysm, cm)
    assert [crit.speed_rpm for crit, _, _ in found] == pytest.approx(60 * wd / (2 * np.pi), rel=1e-4)
    for axis, (crit, md, i) in enumerate(found):
        assert md.frequencies_hz[i] * 60 == pytest.approx(crit.speed_rpm, rel=1e-4)
        x, y = display_shape(md.shapes[i])
        moving, still = (x, y) if axis == 0 else (y, x)
        assert moving == pytest.approx(1.0, abs=1e-3)         # rigid shaft: uniform translation
        assert np.abs(still).max() < 1e-4                       # measured 6e-6
    fig = critical_mode_shapes_figure(sysm, cm, path=tmp_path / "modes.png")
    assert len(fig.axes) == 2 and (tmp_path / "modes.png").stat().st_size > 0


def test_validation_figure_draws_an_unconverged_row_hollow():
    from tpjb.plots.validation import dataset_figure

    table = {"S": np.array([0.1, 0.2, 0.4]), "eps": np.array([0.8, 0.6, 0.4])}
    rows = [{"quantity": "eps", "x": s, "computed": e, "converged": s != 0.2}
            for s, e in zip(table["S"], [0.79, 0.9, 0.41], strict=True)]
    ax = dataset_figure("demo", table, rows).axes[0]
    hollow = _hollow(ax)
    assert len(hollow) == 1 and list(hollow[0].get_xdata()) == [0.2] and list(hollow[0].get_ydata()) == [0.9]
    line = [ln for ln in ax.get_lines() if ln.get_label() == "tpjb"][0]
    assert np.isnan(line.get_ydata()[1]) and line.get_ydata()[0] == 0.79


def test_fig11_second_mode_is_the_first_forward_or_mixed_one():
    """Whirl by the project's bands (forward > 0.55, backward < 0.45, mixed between): a mixed mode
    (forward fraction 0.48) below the forward ones is the one unbalance excites first."""
    s = np.array([3000.0, 6000.0])
    ff = np.array([0.9, 0.48, 0.95, 0.1])[None, :] * np.ones((2, 1))
    freq = np.array([50.0, 20.0, 60.0, 10.0])[None, :] * np.ones((2, 1))
    dec = np.array([0.05, 0.4, 0.3, 0.5])[None, :] * np.ones((2, 1))
    sm = ("speed_rpm", "mode")
    ds = xr.Dataset({"forward_fraction": (sm, ff), "frequency": (sm, freq), "log_decrement": (sm, dec)},
                    coords={"speed_rpm": s, "mode": [1, 2, 3, 4]})
    assert paper.pick_modes(ds) == (1, 2)
