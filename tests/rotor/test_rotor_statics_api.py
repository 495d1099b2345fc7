"""Statics (bearing reactions) and API 617 figures.

References:
* Two supports: reactions sum to the weight (equilibrium, exact); a symmetric rotor splits it
  equally; an overhung mass m at distance a beyond a support of a span l moves
  ``m g a / l`` from the far bearing to the near one (lever rule).
* Statically indeterminate: a uniform beam on three equally spaced rigid supports (two equal spans
  l) under its weight w per length carries ``3wl/8`` at each end and ``10wl/8`` in the middle
  (three-moment equation). Slender beam (L/d = 200), so shear flexibility changes it < 10⁻⁴.
* API: A1 = 25.4 √(12000/N); for a lightly damped single mode the half-power AF ≈ 1/(2ζ)
  (the unbalance response ∝ Ω²/|k − mΩ² + icΩ| shifts it by O(ζ), here < 2 %).
"""

from __future__ import annotations

import numpy as np
import pytest

from tpjb.rotor import (
    ConstantBearing,
    Disk,
    Rotor,
    RotorSystem,
    ShaftLayer,
    Support,
    Unbalance,
    api617,
    api_limit_um,
    bearing_reactions,
    unbalance_response,
)
from tpjb.rotor.model import GRAVITY
from tpjb.rotor.unbalance import required_margin_percent

E, G, RHO = 2.1e11, 8.1e10, 7850.0


def beam(ne=20, L=2.0, d=0.1, disks=()):
    return Rotor(layers=tuple(ShaftLayer(i + 1, L / ne, d, 0.0, E, G, RHO) for i in range(ne)),
                 disks=tuple(disks))


def test_symmetric_rotor_splits_weight_equally():
    r = beam(disks=[Disk(11, 50.0, 1.0, 0.5), Disk(6, 10.0, 0.1, 0.1), Disk(16, 10.0, 0.1, 0.1)])
    st = bearing_reactions(r, [3, 19])
    assert st.loads_n.sum() == pytest.approx(r.mass * GRAVITY, rel=1e-12)
    assert st.loads_n[0] == pytest.approx(st.loads_n[1], rel=1e-10)
    assert np.allclose(st.reaction_n[:, 0], 0.0, atol=1e-9)
    assert st.weight_n == pytest.approx(r.mass * GRAVITY)


def test_overhung_mass_lever_rule():
    r = beam(disks=[Disk(21, 30.0, 0.0, 0.0)])          # at the end, 0.2 m beyond node 19
    st = bearing_reactions(r, [3, 19])
    r0 = bearing_reactions(beam(), [3, 19])
    dW = 30.0 * GRAVITY
    a, span = 0.2, 1.6
    assert st.loads_n - r0.loads_n == pytest.approx([-dW * a / span, dW * (1 + a / span)], rel=1e-10)


def test_three_supports_indeterminate():
    d, L = 0.02, 4.0
    r = beam(ne=40, L=L, d=d)
    st = bearing_reactions(r, [1, 21, 41])
    w = RHO * np.pi * d**2 / 4 * GRAVITY
    span = L / 2
    assert st.loads_n == pytest.approx(np.array([3, 10, 3]) * w * span / 8, rel=1e-4)
    assert st.loads_n.sum() == pytest.approx(w * L, rel=1e-12)


def test_rotor_system_loads_and_seal_takes_none():
    r = beam(disks=[Disk(11, 50.0, 1.0, 0.5)])
    b = ConstantBearing(np.eye(2) * 1e8, np.eye(2) * 1e4)
    seal = ConstantBearing(np.eye(2) * 1e6, np.eye(2) * 1e2)
    sysm = RotorSystem(r, [Support(3, b), Support(8, seal, carries_load=False), Support(19, b)])
    assert sysm.loads_n[1] == 0.0
    assert sysm.loads_n.sum() == pytest.approx(r.mass * GRAVITY, rel=1e-12)


def test_api_limit():
    assert api_limit_um(10170.0, cap=False) == pytest.approx(27.59, abs=0.01)
    assert api_limit_um(10170.0) == 25.4            # capped (API 617 as commonly quoted)
    assert api_limit_um(20000.0) == pytest.approx(25.4 * np.sqrt(0.6))


@pytest.mark.parametrize(("af", "below", "expected"), [
    (2.0, True, 0.0), (5.0, True, 17 * (1 - 1 / 3.5)), (5.0, False, 10 + 17 * (1 - 1 / 3.5)),
    (50.0, True, 16.0), (50.0, False, 26.0)])
def test_required_separation_margin(af, below, expected):
    assert required_margin_percent(af, below) == pytest.approx(expected)


def test_amplification_factor_half_power_and_margins():
    k, m, zeta = 1.0e6, 20.0, 0.02
    c = 2 * zeta * np.sqrt(k * m)
    L, ne = 0.5, 4
    layers = tuple(ShaftLayer(i + 1, L / ne, 0.05, 0.0, E * 1e3, G * 1e3, RHO * 1e-6) for i in range(ne))
    half = ConstantBearing(np.eye(2) * k / 2, np.eye(2) * c / 2)
    sysm = RotorSystem(Rotor(layers=layers, disks=(Disk(3, m, 0.2, 0.1),)),
                       [Support(1, half), Support(5, half)], zeta=0.0)
    n_c = np.sqrt(k / m) * 60 / (2 * np.pi)
    speeds = np.arange(1000.0, 4000.0, 5.0)
    resp = unbalance_response(sysm, speeds, [Unbalance(3, 1e-4)], 3)
    rep = api617(resp, (3000.0, 3500.0))
    assert len(rep.critical_speeds_rpm) == 1
    # peak of Ω²/|k − mΩ² + icΩ| is at ω_n/√(1 − 2ζ²)
    assert rep.critical_speeds_rpm[0] == pytest.approx(n_c / np.sqrt(1 - 2 * zeta**2), rel=1e-4)
    assert rep.amplification_factors[0] == pytest.approx(1 / (2 * zeta), rel=0.02)
    sm = 100 * (3000.0 - rep.critical_speeds_rpm[0]) / 3000.0
    assert rep.separation_margins_percent[0] == pytest.approx(sm)
    assert rep.required_margins_percent[0] == pytest.approx(required_margin_percent(
        rep.amplification_factors[0], True))
    assert rep.margins_ok[0]
    amp_in = resp.amplitude_pkpk[(speeds >= 3000) & (speeds <= 3500)].max() * 1e6
    assert rep.max_amplitude_um_pkpk == pytest.approx(amp_in)
    assert rep.amplitude_ok == (amp_in <= 25.4)
