"""Injection terms (paper eqs. 1, 2, 4; docs/theory/reynolds.md, docs/verification.md).

References: Hagen–Poiseuille flow through the orifice for a uniform film pressure over the hole,
Q = π d0⁴ (P_inj − p)/(128 μ l0); the discrete mass balance of the pad (injected flow = the flows
out through its edges) for a hydrostatic pad (U = 0); convergence of the injected flow with mesh
refinement; and what eq. (1) implies for P_inj = 0 (the hole vents the film) versus no holes.
"""

import numpy as np
import pytest

from tpjb.bearing.equilibrium import FilmConditions, film_state
from tpjb.bearing.model import BearingModel, film_mesh_for
from tpjb.bearing.solve import solve_point
from tpjb.config import load_bearing
from tpjb.film.injection import hagen_poiseuille_flow
from tpjb.film.reynolds import InjectionState

PAPER = "config/bearings/cerda-varela-santos-2012.yaml"


def _state(b, X, U, p_inj, cav="gumbel"):
    m = BearingModel(b)
    inj = InjectionState(p_inj, 0.0198, b.injection.length)
    return m, film_state(m, X, FilmConditions(U, 0.014, inj, cav)), inj


def test_uniform_pressure_hole_gives_hagen_poiseuille():
    b = load_bearing(PAPER)
    m = BearingModel(b)
    inj = InjectionState(40e5, 0.0198, b.injection.length)
    st = film_state(m, np.zeros(7), FilmConditions(10.0, 0.014, inj))
    st.p_raw = np.full_like(st.p_raw, 12e5)         # impose a uniform film pressure
    Q = m.mesh.area_factor * m.reynolds.injected_flow(st)
    Q_hp = hagen_poiseuille_flow(b.injection.diameter, b.injection.length, 0.0198, 28e5)
    assert np.allclose(Q, Q_hp, rtol=1e-5)


def test_hydrostatic_pad_mass_balance():
    """U = 0, injection only: what the holes inject leaves through the pad edges (exact discretely)."""
    b = load_bearing(PAPER)
    m, st, _ = _state(b, np.array([0.0, -30e-6, 0, 0, 0, 0, 0]), 0.0, 20e5, "none")
    flows = m.reynolds.boundary_outflows(st)
    out = flows["leading"] + flows["trailing"] + flows["side"]
    q_inj = m.reynolds.injected_flow(st)
    assert np.all(q_inj > 0)
    assert np.allclose(out, q_inj, rtol=1e-9)
    assert np.all(flows["leading"] > 0)    # no rotation: oil leaves through every edge


def test_running_pad_mass_balance_with_injection():
    b = load_bearing(PAPER)
    U = 9000 * np.pi / 30 * b.journal_radius
    m, st, _ = _state(b, np.array([0.0, -30e-6, 8e-4, 3e-4, 2e-4, 8e-4, 1.4e-3]), U, 40e5, "none")
    flows = m.reynolds.boundary_outflows(st)
    out = flows["leading"] + flows["trailing"] + flows["side"]
    assert np.allclose(out, m.reynolds.injected_flow(st), rtol=1e-9, atol=1e-12)


def test_injected_flow_converges_with_the_mesh():
    """Uniform refinement (hole and pad together): the injected flow converges — slowly, since the
    pressure has a kink on the hole's rim that a structured mesh cannot align with — and the
    paper-size mesh (50 × 16, 6 elements across d0) is within 3 % of the finest."""
    b = load_bearing(PAPER)
    X = np.array([0.0, -30e-6, 0, 0, 0, 0, 0])
    Q = []
    for n, a, k in ((25, 8, 3), (50, 16, 6), (100, 32, 12), (200, 64, 24)):
        m = BearingModel(b, mesh=film_mesh_for(b, circumferential=n, axial=a, min_hole_elements=k))
        inj = InjectionState(20e5, 0.0198, b.injection.length)
        st = film_state(m, X, FilmConditions(0.0, 0.014, inj, "none"))
        Q.append(m.reynolds.injected_flow(st)[3])
    d = np.abs(np.diff(Q))
    assert np.all(d[:-1] / d[1:] > 1.5), d
    assert abs(Q[1] / Q[-1] - 1) < 0.03


def test_hole_pressure_tends_to_the_injection_pressure():
    """The orifice conductance is huge next to the film's: p ≈ P_inj over the hole."""
    b = load_bearing(PAPER)
    m, st, inj = _state(b, np.array([0.0, -30e-6, 0, 0, 0, 0, 0]), 0.0, 40e5, "none")
    yc, zc = b.hole_centres()[0]
    centre = np.argmin(np.hypot(m.mesh.nodes[:, 0] - yc, m.mesh.nodes[:, 1] - zc))
    assert np.all(np.abs(st.p_raw[:, centre] / 40e5 - 1) < 0.05)


@pytest.mark.parametrize("rpm", [4500, 9000])
def test_vented_hole_versus_passive_bearing_and_injection_trends(rpm):
    """P_inj = 0 in eq. (1) connects the film to ambient pressure through the hole: oil drains
    (Q_inj < 0) and the vented bearing runs at a larger eccentricity with a thinner film than the
    passive bearing without holes. Raising P_inj feeds oil in, raises the film pressure, tilts the
    pads further and thins the minimum film (the paper's §5.2 trends)."""
    from dataclasses import replace

    b = load_bearing(PAPER, mesh={"circumferential": 24, "axial": 8})
    kw = dict(speed_rpm=rpm, load_n=1918, viscosity_pa_s=0.014)
    r_pas = solve_point(replace(b, injection=None), **kw)
    r = [solve_point(b, p_inj_bar=p, **kw) for p in (0.0, 20.0, 40.0)]
    assert all(x.converged for x in [r_pas, *r])
    assert r_pas.flow_injected == 0.0
    assert r[0].flow_injected < 0.0 < r[1].flow_injected < r[2].flow_injected
    assert r[0].eccentricity_ratio > r_pas.eccentricity_ratio
    assert r[0].h_min < r_pas.h_min
    assert r[0].p_max < r[1].p_max < r[2].p_max
    assert r[1].h_min < r_pas.h_min and r[2].h_min < r[1].h_min
    loaded = 3                      # pad 4, next to the load line
    assert r[0].pad_tilts[loaded] < r[1].pad_tilts[loaded] < r[2].pad_tilts[loaded]
