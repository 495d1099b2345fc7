"""The paper's thermal trends on its own bearing (Cerda Varela & Santos 2012, §5.2–5.3, Fig. 8).

Bearing ``config/bearings/cerda-varela-santos-2012.yaml`` (paper Table 1), W = 1918 N along −y, 4500 and
9000 rpm, injection of oil at the supply temperature at 0, 20 and 40 bar through one hole per pad towards
the leading edge; ``physics="ethd"`` with 2 modes per pad (tilt and first bending mode, as the paper).
The paper's baseline is the *passive* bearing without holes (§5.1); it is solved too (``"passive"``):
with holes at 0 bar the film drains into the holes (the hole is vented to 0 bar gauge), which unloads
the front of every pad and cuts the tilt, so "0 bar" and "no holes" are different bearings.

What the physics implies, and is asserted (paper §5.2–5.3):

* injecting oil at the supply temperature lowers the mean film temperature (Fig. 8C) — cold oil
  replaces hot oil in the film; asserted against both 0 bar and the passive bearing. Not asserted:
  monotone in pressure (40 bar also raises the Poiseuille dissipation around the hole);
* injection towards the leading edge lifts the front of the pad, so every pad tilts more (§5.2, [12]);
* the larger tilt thins the film at the trailing edge: h_min falls with injection pressure (Fig. 8A);
* higher speed raises the maximum and mean film temperatures (Fig. 8B–C).

Not asserted: the rise of the *maximum* temperature with injection (Fig. 8B) — the paper attributes it
to its adiabatic film assumption itself (§5.3); tpjb reports it in ``docs/validation.md``.

Energy balance: at 4500 rpm, 20 bar, the dissipated power equals the enthalpy carried out by
the flows (edges, drains, minus the injected oil at T_inj) plus the heat into the pads, within 1 %, per
pad and for the bearing, from ``BearingResult.thermal`` (``energy_residual`` is that relative balance,
``dissipation_w`` the weights). On a 30 × 9 mesh: on the 20 × 6 trend mesh the residual is 1–3 % with
injection (discretisation of the edge flows next to the hole), hence the finer mesh here.
For ETHD the film equation stays adiabatic (paper §2.4) while the pad conduction, driven by the film
temperature on the pad face, conducts ``heat_into_pads_w`` (≈ 4.5 % of the dissipation at this point)
that the film never loses: "dissipation = enthalpy out + heat into pads" then misses by that amount
(xfail, reported); the film's own balance closes.

Coarse mesh (20 × 6 × 2) by default: the trends' margins (≥ 4 µm in h_min, ≥ 0.9 K in T_mean) are far
above its mesh effect (≤ 0.6 µm, ≤ 0.1 K against the 50 × 16 × 4 paper mesh, measured); the paper mesh
runs the same assertions under ``-m slow``.
"""

from __future__ import annotations

import warnings
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from tpjb.bearing.solve import solve_point
from tpjb.config import load_bearing
from tpjb.film.mixing import StarvationWarning

ROOT = Path(__file__).resolve().parents[2]
BEARING = ROOT / "config/bearings/cerda-varela-santos-2012.yaml"
LOAD_N = 1918.0
SPEEDS = (4500.0, 9000.0)
PRESSURES = (0.0, 20.0, 40.0)
MESHES = {"coarse": {"circumferential": 20, "axial": 6, "radial": 2},
          "medium": {"circumferential": 30, "axial": 9, "radial": 3},
          "paper": None}
LOADED_PAD = 3           # pad 4 (276°), the most heavily loaded (paper §5.1)
BALANCE_TOL = 0.01


def _solve(bearing, rpm: float, p_bar: float, physics: str = "ethd", cavitation: str = "gumbel"):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", StarvationWarning)
        return solve_point(bearing, speed_rpm=rpm, load_n=LOAD_N, p_inj_bar=p_bar, physics=physics,
                           modes_per_pad=2 if physics == "ethd" else 1, cavitation=cavitation)


def _paper_film(bearing):
    """The paper's thickness-averaged adiabatic film (``thermal.film_walls: adiabatic``)."""
    return replace(bearing, thermal=replace(bearing.thermal, film_walls="adiabatic"))


def solve_grid(mesh: dict | None, physics: str = "ethd") -> dict:
    """{(rpm, p_bar | "passive"): BearingResult} on the paper bearing with the paper's film model."""
    b = _paper_film(load_bearing(BEARING, mesh=mesh))
    passive = replace(b, injection=None)
    out = {}
    for rpm in SPEEDS:
        out[(rpm, "passive")] = _solve(passive, rpm, 0.0, physics)
        for p in PRESSURES:
            out[(rpm, p)] = _solve(b, rpm, p, physics)
    return out


@pytest.fixture(scope="module", params=["coarse", pytest.param("paper", marks=pytest.mark.slow)])
def grid(request):
    return solve_grid(MESHES[request.param])


def test_grid_converges(grid):
    for key, r in grid.items():
        assert r.converged, (key, r.message)


@pytest.mark.parametrize("rpm", SPEEDS)
def test_flow_through_the_holes(grid, rpm):
    """Holes open at 0 bar drain the film (net Q_inj < 0); 20 and 40 bar inject, more at 40."""
    q = {p: grid[(rpm, p)].flow_injected for p in PRESSURES}
    assert q[0.0] < 0.0 < q[20.0] < q[40.0], q
    assert grid[(rpm, "passive")].flow_injected == 0.0


@pytest.mark.parametrize("rpm", SPEEDS)
def test_injection_lowers_mean_film_temperature(grid, rpm):
    T0, Tpassive = grid[(rpm, 0.0)].T_mean_c, grid[(rpm, "passive")].T_mean_c
    for p in (20.0, 40.0):
        T = grid[(rpm, p)].T_mean_c
        assert T < T0 - 0.3 and T < Tpassive - 0.3, (rpm, p, T, T0, Tpassive)


@pytest.mark.parametrize("rpm", SPEEDS)
def test_injection_increases_pad_tilt(grid, rpm):
    tilts = {p: np.abs(grid[(rpm, p)].pad_tilts) for p in (*PRESSURES, "passive")}
    assert np.all(tilts[20.0] > tilts[0.0]) and np.all(tilts[40.0] > tilts[20.0]), tilts
    assert np.all(tilts[20.0] > tilts["passive"]), tilts
    assert tilts[40.0][LOADED_PAD] > 1.2 * tilts["passive"][LOADED_PAD]


@pytest.mark.parametrize("rpm", SPEEDS)
def test_injection_lowers_minimum_film_thickness(grid, rpm):
    h = {p: grid[(rpm, p)].h_min for p in (*PRESSURES, "passive")}
    assert h[0.0] > h[20.0] > h[40.0], h
    assert h["passive"] > h[20.0], h
    assert h["passive"] - h[40.0] > 0.1 * h["passive"], h


@pytest.mark.parametrize("p", [*PRESSURES, "passive"])
def test_higher_speed_raises_temperatures(grid, p):
    lo, hi = grid[(SPEEDS[0], p)], grid[(SPEEDS[1], p)]
    assert hi.T_mean_c > lo.T_mean_c + 1.0, (p, lo.T_mean_c, hi.T_mean_c)
    assert hi.T_max_c > lo.T_max_c + 1.0, (p, lo.T_max_c, hi.T_max_c)


def _balance(result) -> tuple[np.ndarray, float]:
    """Per-pad relative residuals and the bearing's: (Φ − enthalpy out − heat into pads)/Φ.

    Adiabatic film (the paper's): the pads' heat is not taken from the film, so it is subtracted
    here. Conductive walls: the film's own residual already counts what it loses to pads and journal.
    """
    th = result.thermal
    diss = np.asarray(th["dissipation_w"])
    film = np.asarray(th["energy_residual"])            # (Φ − convected − holes − film-to-walls)/Φ per pad
    pads = np.asarray(th.get("heat_into_pads_w") or np.zeros_like(diss))
    per_pad = film if th.get("film_walls") == "conductive" else film - pads / diss
    return per_pad, float((per_pad * diss).sum() / diss.sum())


@pytest.fixture(scope="module")
def balance_thd():
    return _solve(load_bearing(BEARING, mesh=MESHES["medium"]), 4500.0, 20.0, "thd")


def test_energy_balance_thd_with_injection(balance_thd):
    r = balance_thd
    assert r.converged, r.message
    assert r.flow_injected > 0.0
    per_pad, total = _balance(r)
    # 30 x 9 test mesh: the bearing within 1 %; single pads within 1.5 % (measured ≤ 1.09 %, pad 3,
    # where the weak inflow's counter-flow at the leading edge meets the Reynolds solution's mass
    # defect; ≤ 0.84 % on the paper mesh, benchmarks/bench_thermal.py)
    assert np.all(np.abs(per_pad) < 1.5 * BALANCE_TOL), per_pad
    assert abs(total) < BALANCE_TOL, total


@pytest.fixture(scope="module")
def balance_thd_without_injection():
    b = load_bearing(BEARING, mesh=MESHES["medium"])
    return {"passive": _solve(replace(b, injection=None), 4500.0, 0.0, "thd"),
            "open holes": _solve(b, 4500.0, 0.0, "thd"),
            "open holes, full film": _solve(b, 4500.0, 0.0, "thd", cavitation="none")}


def test_energy_balance_thd_without_injection(balance_thd_without_injection):
    """4500 rpm, no injection, 30 x 9 mesh (measured residuals in the comments).

    The passive bearing (no holes; nothing cavitates) closes within 1 % on every pad (0.15-0.19 %).
    With the holes open at 0 bar the film drains into them and the unloaded pads 1-2 partly
    cavitate. Gumbel's clipped pressure field is then not conservative (``mass_residual_m3_s``: 4.9
    and 3.4 % of those pads' inflow) and their balances miss by the enthalpy that unbalanced flow
    carries (−1.44, −0.96 %), bounded by ρc_p |ΔQ| (T_max − T_leading) of the pad; the full-film
    (conservative) pressure field on the same bearing closes every pad (≤ 0.11 %), so the miss is
    the cavitation model's, not the energy equation's. The bearing closes within 1 % either way."""
    res = balance_thd_without_injection
    for key, r in res.items():
        assert r.converged, (key, r.message)
        per_pad, total = _balance(r)
        assert abs(total) < BALANCE_TOL, (key, total)
        th = r.thermal
        # edge flows recovered from the Q8 pressure gradients leave 0.1-0.3 % of the inflow
        defect = np.abs(th["mass_residual_m3_s"]) / np.asarray(th["flow_leading_m3_s"])
        if key != "open holes":
            assert np.all(np.abs(per_pad) < BALANCE_TOL), (key, per_pad)
            assert np.all(defect < 5e-3), (key, defect)
    r = res["open holes"]
    th = r.thermal
    per_pad, _ = _balance(r)
    assert r.flow_injected < 0.0                                     # the holes drain
    assert max(np.abs(th["mass_residual_m3_s"]) / np.asarray(th["flow_leading_m3_s"])) > 0.02
    diss = np.asarray(th["dissipation_w"])
    rho_cp = r.bearing.oil.density * r.bearing.oil.specific_heat
    rise = np.asarray(th["T_pad_max_c"]) - np.asarray(th["T_leading_edge_c"])
    bound = rho_cp * np.abs(th["mass_residual_m3_s"]) * rise + BALANCE_TOL * diss
    assert np.all(np.abs(per_pad) * diss <= bound), (per_pad, bound / diss)


@pytest.fixture(scope="module")
def balance_ethd():
    return _solve(_paper_film(load_bearing(BEARING, mesh=MESHES["medium"])), 4500.0, 20.0, "ethd")


@pytest.mark.slow
def test_energy_balance_ethd_film_closes(balance_ethd):
    r = balance_ethd
    assert r.converged, r.message
    film = np.asarray(r.thermal["energy_residual"])
    diss = np.asarray(r.thermal["dissipation_w"])
    # as the THD balance: pads within 1.5 % on the 30 x 9 mesh (measured ≤ 1.06 %, pad 3), bearing 1 %
    assert np.all(np.abs(film) < 1.5 * BALANCE_TOL), film
    assert abs((film * diss).sum() / diss.sum()) < BALANCE_TOL
    assert sum(r.thermal["heat_into_pads_w"]) > 0.0


@pytest.mark.slow
@pytest.mark.xfail(strict=False, reason="ETHD film equation is adiabatic (paper §2.4): the heat conducted "
                   "into the pads (~4.5 % of the dissipation) is not taken from the film, so dissipation "
                   "= enthalpy out + heat into pads misses by that amount")
def test_energy_balance_ethd_with_heat_into_pads(balance_ethd):
    per_pad, total = _balance(balance_ethd)
    assert np.all(np.abs(per_pad) < BALANCE_TOL), per_pad
    assert abs(total) < BALANCE_TOL, total


@pytest.fixture(scope="module")
def balance_conductive():
    b = load_bearing(BEARING, mesh=MESHES["medium"])
    b = replace(b, thermal=replace(b.thermal, film_walls="conductive"))
    return _solve(b, 4500.0, 40.0, "ethd")


@pytest.mark.slow
def test_energy_balance_ethd_conductive_walls(balance_conductive):
    """Conductive walls: Φ = enthalpy out + heat to pads and journal, per pad and for the bearing;
    what the film loses to the pads is what the pads conduct out, and the journal takes no net heat."""
    r = balance_conductive
    assert r.converged, r.message
    th = r.thermal
    per_pad, total = _balance(r)
    assert np.all(np.abs(per_pad) < 1.5 * BALANCE_TOL), per_pad
    assert abs(total) < BALANCE_TOL, total
    lost = sum(th["heat_film_to_pads_w"]) + sum(th["heat_film_to_journal_w"])
    assert lost == pytest.approx(sum(th["heat_into_pads_w"]), rel=0.02)
    out = sum(th["heat_out_pad_backs_w"]) + sum(th["heat_out_pad_leading_faces_w"])
    assert out == pytest.approx(sum(th["heat_into_pads_w"]), rel=1e-6)


@pytest.fixture(scope="module")
def thd_grid():
    return solve_grid(MESHES["coarse"], physics="thd")


@pytest.mark.parametrize("key", [(rpm, p) for rpm in SPEEDS for p in (*PRESSURES, "passive")], ids=str)
def test_thd_grid_converges(thd_grid, key):
    # 9000 rpm / 40 bar on this coarse mesh did not converge with session 2's loop (the stagnation
    # zone where the injected oil meets the leading-edge inflow, docs/theory/energy.md §9); it does
    # since session 3 (relaxation on the RMS update, continuation instead of restart)
    r = thd_grid[key]
    assert r.converged, (key, r.message)


def trends_table(grid: dict) -> str:
    """Markdown: h_min, T_max, T_mean, Kyy, Cyy, loaded-pad tilt for each speed and pressure."""
    lines = ["| rpm | p_inj [bar] | h_min [µm] | T_max [°C] | T_mean [°C] | Kyy [MN/m] | Cyy [kN s/m] "
             "| tilt pad 4 [mrad] | converged |", "|---|---|---|---|---|---|---|---|---|"]
    for rpm in SPEEDS:
        for p in ("passive", *PRESSURES):
            r = grid[(rpm, p)]
            K, C = r.reduced()
            lines.append(f"| {rpm:.0f} | {p if p == 'passive' else f'{p:.0f}'} | {r.h_min * 1e6:.2f} | "
                         f"{r.T_max_c:.2f} | {r.T_mean_c:.2f} | {K[1, 1] / 1e6:.2f} | {C[1, 1] / 1e3:.2f} | "
                         f"{r.pad_tilts[LOADED_PAD] * 1e3:.3f} | {r.converged} |")
    return "\n".join(lines)


if __name__ == "__main__":      # the tables of docs/validation.md
    import sys

    name = sys.argv[1] if len(sys.argv) > 1 else "coarse"
    physics = sys.argv[2] if len(sys.argv) > 2 else "ethd"
    g = solve_grid(MESHES[name], physics)
    print(f"{physics}, mesh {name} ({MESHES[name] or 'bearing file'})")
    print(trends_table(g))
    for label, r in (("thd", _solve(load_bearing(BEARING, mesh=MESHES["medium"]), 4500.0, 20.0, "thd")),
                     ("ethd", _solve(_paper_film(load_bearing(BEARING, mesh=MESHES["medium"])), 4500.0, 20.0,
                                     "ethd"))):
        per_pad, total = _balance(r)
        print(f"energy balance {label} 4500 rpm 20 bar (30 x 9): film residuals "
              f"{np.round(r.thermal['energy_residual'], 4).tolist()}, with heat into pads "
              f"{np.round(per_pad, 4).tolist()}, bearing {total:.4f}; dissipation "
              f"{sum(r.thermal['dissipation_w']):.1f} W, heat into pads "
              f"{sum(r.thermal.get('heat_into_pads_w') or [0.0]):.1f} W")


@pytest.fixture(scope="module")
def cross_film_9000():
    b = load_bearing(BEARING, mesh=MESHES["coarse"])
    b = replace(b, thermal=replace(b.thermal, film_walls="cross_film"))
    return {p: _solve(b, 9000.0, p, "ethd") for p in (0.0, 40.0)}


def test_cross_film_converges_balances_and_keeps_the_trends(cross_film_9000):
    """Temperature resolved across the film (docs/theory/energy.md §11) at 9000 rpm, 0 and 40 bar,
    coarse 20 x 6 mesh: converges (measured 9 outer iterations each, where the averaged film needs
    the retry at 40 bar); Φ = enthalpy out + heat to pads and journal per pad within 2 % on this mesh
    (measured ≤ 1.34 %; ≤ 0.85 % on the paper mesh, closing note of session 2); and the paper's trends:
    injection lowers T_mean and h_min and tilts the loaded pad more."""
    r0, r40 = cross_film_9000[0.0], cross_film_9000[40.0]
    for r in (r0, r40):
        assert r.converged, r.message
        assert r.thermal["film_walls"] == "cross_film"
        assert np.all(np.abs(r.thermal["energy_residual"]) < 2.0 * BALANCE_TOL), r.thermal["energy_residual"]
        assert min(r.thermal["heat_into_pads_w"]) > 0.0
        lev = r.fields["temperature_levels"]                    # (pads, nodes, layers + 1)
        np.testing.assert_allclose(lev[..., -1], r.fields["temperature_pad_face"])
        assert lev.max() == pytest.approx(r.T_max_c)
    assert r40.T_mean_c < r0.T_mean_c
    assert r40.h_min < r0.h_min
    assert r40.pad_tilts[LOADED_PAD] > r0.pad_tilts[LOADED_PAD]
