"""The fast eigen paths against the methods they replace.

References (independent of the fast paths):

* the full dense eigenproblem (LAPACK ``geev`` of the first-order system, ``method="dense"``): the
  modes :func:`tpjb.rotor.damped_modes` keeps by default (ARPACK shift-invert for a big model, the
  disc of eigenvalues grown to ``COMPLETE_RADIUS`` times the highest damped frequency kept) are the
  same modes, eigenvalues to ARPACK's tolerance (10⁻¹³, asserted 10⁻⁹), the same whirl;
* the same for the closed loop of an active bearing (descriptor form, :func:`descriptor_eig`);
* SciPy's Riccati solver (QZ of the extended pencil, :func:`scipy.linalg.solve_continuous_are`) for
  the Schur-method solver :func:`tpjb.rotor.riccati.riccati`, and the Riccati residual itself;
* :func:`tpjb.rotor.campbell` and :func:`tpjb.rotor.stability_map`, each with its own eigenproblems,
  for :func:`tpjb.rotor.modal.campbell_and_stability`, which shares them.
"""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg as sla

from tpjb.bearing.control import ControlCoefficients
from tpjb.rotor import (
    ConstantBearing,
    Disk,
    FullSetBearing,
    Rotor,
    RotorSystem,
    ShaftLayer,
    Support,
    damped_modes,
    tilting_pad_set,
)
from tpjb.rotor.active import (
    ClosedLoop,
    ServoValve,
    active_bearing,
    active_plant,
    pd_gain,
)
from tpjb.rotor.modal import (
    NEAREST_FROM,
    campbell,
    campbell_and_stability,
    cross_coupling,
    stability_map,
)
from tpjb.rotor.riccati import riccati

E, G, RHO = 2.1e11, 8.1e10, 7850.0
PIVOTS = np.radians([60, 132, 204, 276, 348])


def _pad_rotor(damping_scale: float = 1.0) -> RotorSystem:
    """A 40-element shaft (164 rotor coordinates) with two disks on two five-pad tilting-pad bearings
    (174 coordinates with the pads' tilts: first-order size 348 ≥ NEAREST_FROM)."""
    kr = np.array([2e7, 1e7, 2e7, 9e7, 3e7])
    pads = FullSetBearing((tilting_pad_set(PIVOTS, kr, kr * 2e-4 * damping_scale, 1e6, 50.0),))
    layers = tuple(ShaftLayer(i + 1, 0.05, 0.1, 0.0, E, G, RHO) for i in range(40))
    rot = Rotor(layers=layers, disks=(Disk(15, 60.0, 1.2, 0.6), Disk(27, 40.0, 0.8, 0.4)))
    return RotorSystem(rot, [Support(4, pads), Support(38, pads)])


def _same_modes(fast, dense) -> None:
    assert len(fast) == len(dense)
    np.testing.assert_allclose(fast.eigenvalues, dense.eigenvalues, rtol=1e-9)
    assert fast.whirl == dense.whirl
    np.testing.assert_allclose(fast.forward_fraction, dense.forward_fraction, atol=1e-8)


@pytest.mark.parametrize("damping_scale", [1.0, 30.0])
@pytest.mark.parametrize("rpm,q", [(1500.0, 0.0), (4000.0, 0.0), (9000.0, 0.0), (9000.0, 4e7)])
def test_default_modes_are_the_dense_eigenproblems(damping_scale, rpm, q):
    """Also with the pads' damping 30 times larger (heavily damped modes, ζ up to ~0.9, among the
    lowest: the disc must grow past them for the same modes to be kept). Not at standstill: there the
    modes of the two planes have forward fraction 0.5 exactly and their order within a cluster is a
    tie that round-off breaks, differently in each method."""
    system = _pad_rotor(damping_scale)
    sm = system.matrices(rpm, extra=[(n, cross_coupling(q / 3)) for n in (15, 21, 27)])
    assert 2 * sm.M.shape[0] >= NEAREST_FROM
    for n_modes in (4, 8, 12):
        _same_modes(damped_modes(sm, n_modes), damped_modes(sm, n_modes, method="dense"))
    ceiling = 2 * damped_modes(sm, 6, method="dense").frequencies_hz.max()
    _same_modes(damped_modes(sm, None, max_frequency_hz=ceiling),
                damped_modes(sm, None, max_frequency_hz=ceiling, method="dense"))


def test_a_free_rotor_falls_back_to_the_dense_eigenproblem():
    """K singular (no supports): no shift-invert at 0; the default method gives the dense modes."""
    rot = _pad_rotor().rotor
    free = ConstantBearing(np.zeros((2, 2)), np.zeros((2, 2)))
    system = RotorSystem(rot, [Support(4, free), Support(38, free)])
    sm = system.matrices(3000.0)
    _same_modes(damped_modes(sm, 8, min_frequency_hz=1.0),
                damped_modes(sm, 8, min_frequency_hz=1.0, method="dense"))


def test_campbell_and_stability_share_the_eigenproblems_of_the_separate_studies():
    system = _pad_rotor()
    speeds = np.linspace(2000.0, 12000.0, 6)
    cm, st = campbell_and_stability(system, speeds, n_modes=6)
    cm0 = campbell(system, speeds, n_modes=6, method="dense")
    st0 = stability_map(system, speeds, [0.0], n_modes=6)
    np.testing.assert_allclose(cm.frequencies_hz, cm0.frequencies_hz, rtol=1e-9)
    np.testing.assert_allclose(cm.log_decrements, cm0.log_decrements, rtol=1e-8, atol=1e-12)
    assert (cm.whirl == cm0.whirl).all()
    np.testing.assert_allclose(st.least_log_decrement, st0.least_log_decrement, rtol=1e-8)
    np.testing.assert_allclose(st.least_mode_hz, st0.least_mode_hz, rtol=1e-9)


def test_closed_loop_modes_are_the_dense_descriptor_eigenproblems():
    """A PD loop through first-order valves on the journal of each bearing (2×2 supports, 164 rotor
    coordinates, 10 valve states: first-order size 338)."""
    rot = _pad_rotor().rotor
    b = ConstantBearing(np.array([[4e7, 1e6], [-1e6, 6e7]]), np.diag([4e4, 5e4]))
    system = RotorSystem(rot, [Support(4, b), Support(38, b)])
    sm = system.matrices(7000.0)
    B = -2e-4 * np.vstack([np.cos(PIVOTS), np.sin(PIVOTS)])
    valve = ServoValve(bandwidth_hz=150.0)
    abs_ = [active_bearing(system, sm, i, ControlCoefficients(("x", "y"), B, b.K), valve, 20e5)
            for i in (0, 1)]
    plant = active_plant(sm, abs_)
    loop = ClosedLoop(plant, pd_gain(plant, 0.0, 5e4))
    assert plant.A.shape[0] >= NEAREST_FROM
    for n_modes in (4, 8):
        _same_modes(loop.modes(n_modes), loop.modes(n_modes, method="dense"))


def test_riccati_matches_scipy_on_badly_scaled_states():
    """States scaled over ten decades (metres against pascals): the balanced Schur method's P is
    SciPy's to 10⁻⁸ of its largest entry and its residual is at round-off of the equation's terms."""
    rng = np.random.default_rng(7)
    n, m = 60, 6
    A0 = rng.standard_normal((n, n)) - 4.0 * np.eye(n)
    B0 = rng.standard_normal((n, m))
    d = 10.0 ** rng.uniform(-5, 5, n)
    A = A0 * d[:, None] / d[None, :]                 # the same system in scaled states x = D x0
    B = B0 * d[:, None]
    Q = np.diag(1.0 / d**2)
    R = np.eye(m) * 0.3
    P = riccati(A, B, Q, R)
    P0 = sla.solve_continuous_are(A, B, Q, R)
    Pn, P0n = P * np.outer(d, d), P0 * np.outer(d, d)      # back in the unit-scaled states
    assert np.abs(Pn - P0n).max() < 1e-8 * np.abs(P0n).max()
    G = B @ np.linalg.solve(R, B.T)
    res = (A.T @ P + P @ A - P @ G @ P + Q) * np.outer(d, d)
    assert np.abs(res).max() < 1e-10 * np.abs(Q * np.outer(d, d)).max()
    assert np.all(np.linalg.eigvals(A - G @ P).real < 0)
