"""The one orifice law and the operating-state injection types (:mod:`tpjb.film.injection`).

References: the Hagen–Poiseuille paraboloid w = (P_inj − p)(d0²/4 − r²)/(4 μ_inj l0) written out here
at points of a hole; its integral over a full hole is the Hagen–Poiseuille flow π d0⁴ ΔP/(128 μ l0)
(closed form, checked by a fine polar quadrature written here); ``flow`` from the two integrals
equals the integral of ``velocity`` because the law is linear in p.
"""

import numpy as np

from tpjb.film.energy import Injection
from tpjb.film.injection import InjectionState, PadInjection, hole_function
from tpjb.film.reynolds import InjectionState as ReynoldsInjectionState

D0, L0, MU, P_INJ = 5e-3, 5e-3, 0.0198, 20e5


def test_velocity_is_the_paraboloid_written_out():
    st = InjectionState(P_INJ, MU, L0)
    r = np.linspace(0.0, 0.6 * D0, 13)
    p = np.linspace(0.0, 3e5, 13)
    expected = (P_INJ - p) * np.maximum(0.25 * D0**2 - r**2, 0.0) / (4.0 * MU * L0)
    got = st.velocity(p, hole_function(r, np.zeros_like(r), np.array([[0.0, 0.0]]), D0))
    np.testing.assert_allclose(got, expected, rtol=1e-14, atol=0.0)
    assert st.reaction == 3.0 / (MU * L0)


def test_flow_of_a_full_hole_is_hagen_poiseuille():
    st = InjectionState(P_INJ, MU, L0)
    # polar midpoint rule on the disc, p = 0: ∫ w dA
    n = 4000
    r = (np.arange(n) + 0.5) * (0.5 * D0 / n)
    w = st.velocity(0.0, hole_function(r, np.zeros_like(r), np.array([[0.0, 0.0]]), D0))
    q_num = float(np.sum(w * 2 * np.pi * r) * (0.5 * D0 / n))
    q_hp = np.pi * D0**4 * P_INJ / (128.0 * MU * L0)
    assert abs(q_num - q_hp) / q_hp < 1e-6
    # flow from the two integrals: ∫ΣF = π d0⁴/32, ∫ p ΣF = p0 ∫ΣF for a uniform film pressure p0
    F_total, p0 = np.pi * D0**4 / 32.0, 4e5
    assert abs(st.flow(F_total, p0 * F_total) - np.pi * D0**4 * (P_INJ - p0) / (128.0 * MU * L0)) \
        < 1e-12 * q_hp


def test_pad_injection_carries_one_state():
    holes = np.array([[0.01, 0.0]])
    inj = Injection(holes, D0, L0, P_INJ, MU, 50.0)          # the flat constructor
    assert isinstance(inj, PadInjection) and inj.state == InjectionState(P_INJ, MU, L0)
    assert (inj.pressure, inj.viscosity, inj.length, inj.temperature_c) == (P_INJ, MU, L0, 50.0)
    y = np.array([0.01, 0.0105, 0.02])
    z = np.zeros(3)
    p = np.array([1e5, 2e5, 0.0])
    expected = inj.state.velocity(p, hole_function(y, z, holes, D0))
    np.testing.assert_array_equal(inj.velocity(y, z, p), expected)
    np.testing.assert_array_equal(inj.indicator(y, z), [1.0, 1.0, 0.0])
    assert ReynoldsInjectionState is InjectionState          # one type, importable where it was


def test_the_bearing_builds_the_state_once():
    """Paper bearing (Table 1): μ(50 °C) = 0.028 · 4^(−1/4) = 0.019799 Pa s from its two points
    μ(40) = 0.028, μ(80) = 0.007; l0 = d0 = 5 mm; one hole at 25 % of the arc on the centre line."""
    from dataclasses import replace

    from tpjb.config import load_bearing

    b = load_bearing("config/bearings/cerda-varela-santos-2012.yaml")
    st = b.injection_state(20e5)
    assert st.pressure == 20e5 and st.length == 5e-3
    assert abs(st.viscosity - 0.028 * 4.0 ** -0.25) < 1e-15
    pad = b.pad_injection(20e5)
    assert pad.state == st and pad.diameter == 5e-3 and pad.temperature_c == 50.0
    np.testing.assert_allclose(pad.centres, [[0.25 * b.journal_radius * b.pads.arc, 0.0]], rtol=1e-15)
    hot = replace(b, injection=replace(b.injection, temperature_c=None),
                  oil=replace(b.oil, supply_temperature_c=80.0))
    assert hot.injection_temperature_c == 80.0
    assert abs(hot.injection_state(0.0).viscosity - 0.007) < 1e-15
    passive = replace(b, injection=None)
    assert passive.injection_state(20e5) is None and passive.pad_injection(20e5) is None
