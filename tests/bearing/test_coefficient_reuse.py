"""Film coefficients reused instead of re-evaluated: once per film state, and the Newton stiffness of
the THD loop's inner equilibria (``coefficients=False``).

References: central finite differences of the film forces (the ``film_stiffness_fd`` fixture, steps
of 1e-5 of the coordinates' scales: truncation ~1e-8, round-off ~1e-6 of the largest entry of a
row); a state solved afresh at the same coordinates (its own factorisation and perturbation solves).
"""

from types import SimpleNamespace

import numpy as np
import pytest

from tpjb.bearing.equilibrium import (
    JACOBIAN_REACH,
    FilmConditions,
    _verdict_margin,
    film_state,
    solve_equilibrium,
)
from tpjb.bearing.model import BearingModel, PadCoordinates, rigid_pad_modes
from tpjb.config import load_bearing
from tpjb.film.reynolds import InjectionState

PAPER = "config/bearings/cerda-varela-santos-2012.yaml"
MU, RPM, P_INJ = 0.014, 9000.0, 20.0


@pytest.fixture(scope="module")
def coarse():
    return load_bearing(PAPER, mesh={"circumferential": 16, "axial": 6, "radial": 2})


@pytest.fixture(scope="module")
def model(coarse):
    return BearingModel(coarse)


def _conditions(b) -> FilmConditions:
    inj = InjectionState(P_INJ * 1e5, float(b.oil.viscosity(50.0)), b.injection.length)
    return FilmConditions(RPM * np.pi / 30 * b.journal_radius, MU, inj)


def _row_error(K: np.ndarray, ref: np.ndarray) -> float:
    """Largest entry error relative to the largest entry of its row of ``ref``."""
    return float(np.max(np.abs(K - ref) / np.abs(ref).max(axis=1, keepdims=True)))


def test_coefficients_are_evaluated_once_per_state_and_returned_as_copies(coarse, model):
    cond = _conditions(coarse)
    X = np.zeros(model.n_coords)
    X[1] = -0.4 * coarse.assembled_clearance
    st = film_state(model, X, cond)
    K, C = model.film_coefficients(st)
    assert "K_film" in st.cache and "C_film" in st.cache
    K[:] = 0.0                                       # the caller's copy, not the state's
    again = film_state(model, X, cond)               # solved and perturbed afresh
    for kept, fresh in zip(model.film_coefficients(st), model.film_coefficients(again), strict=True):
        np.testing.assert_allclose(kept, fresh, rtol=1e-12, atol=1e-12 * np.abs(fresh).max())
    np.testing.assert_allclose(C, model.film_damping(again), rtol=1e-12, atol=1e-12 * np.abs(C).max())


def test_another_model_on_the_same_mesh_does_not_take_the_kept_coefficients(coarse, model):
    """A model with other pad coordinates on the same film mesh (tilt field doubled): the stiffness
    of a state is that model's own, not the one kept on the state for the first model."""
    rigid = rigid_pad_modes(coarse, model.mesh)
    doubled = BearingModel(coarse, mesh=model.mesh,
                           modes=PadCoordinates(rigid.names, 2.0 * rigid.fields, rigid.stiffness, rigid.mass))
    cond = _conditions(coarse)
    X = np.zeros(model.n_coords)
    X[1] = -0.4 * coarse.assembled_clearance
    st = film_state(model, X, cond)
    K1 = model.film_stiffness(st)
    K2 = doubled.film_stiffness(st)
    # journal rows and columns alike, the tilt columns twice, the tilt–tilt block four times
    np.testing.assert_allclose(K2[:2, :2], K1[:2, :2], rtol=1e-12)
    np.testing.assert_allclose(K2[:2, 2:], 2.0 * K1[:2, 2:], rtol=1e-12, atol=1e-12 * np.abs(K1).max())
    np.testing.assert_allclose(K2[2:, 2:], 4.0 * K1[2:, 2:], rtol=1e-12, atol=1e-12 * np.abs(K1).max())
    np.testing.assert_allclose(model.film_stiffness(st), K1, rtol=0, atol=0)


@pytest.mark.parametrize("coefficients", [True, False])
def test_equilibrium_stiffness_matches_finite_differences(coarse, model, film_stiffness_fd, coefficients):
    """With the coefficients the stiffness is the film's at X (finite differences to their own
    accuracy); without them (inner THD solves) the last Newton stiffness is kept when it was
    evaluated within JACOBIAN_REACH of X: it differs from the film's at X by at most about the
    stiffness' relative change over that distance (the film force is smooth: ~JACOBIAN_REACH)."""
    cond = _conditions(coarse)
    eq = solve_equilibrium(model, cond, load=1918.0, load_angle=-np.pi / 2, coefficients=coefficients,
                           tol=1e-6)
    assert eq.converged
    assert (eq.C_film is not None) == coefficients
    at = SimpleNamespace(journal_position=eq.X[:2], pad_coordinates=eq.X[2:])
    _, _, _, K_fd = film_stiffness_fd(model, coarse, at, P_INJ, MU, RPM)
    err = _row_error(eq.K_film, K_fd)
    assert err < (1e-6 if coefficients else 2.0 * JACOBIAN_REACH)


@pytest.mark.parametrize("a, b, c, d", [(4.0, 1.0, 1.0, 2.0), (1.0, 3.0, -2.0, 0.5), (2.0, 2.0, 0.0, -1.0)])
def test_verdict_margin_of_a_journal_and_one_tilting_pad(a, b, c, d):
    """K = [[a, 0, c], [0, b, 0], [c, 0, d]] (unit scales): the tilt row's margin is |d|/max(|c|, |d|);
    the pad condensed out leaves diag(a − c²/d, b), whose singular values and eigenvalues are its
    diagonal entries' magnitudes and values (closed form)."""
    K = np.array([[a, 0.0, c], [0.0, b, 0.0], [c, 0.0, d]])
    nw = SimpleNamespace(scale_x=np.ones(3), scale_r=np.ones(3))
    condensed = np.abs([a - c * c / d, b])
    expected = min(abs(d) / max(abs(c), abs(d)), condensed.min() / condensed.max())
    got = _verdict_margin(nw, K, np.array([False]), np.array([2]))
    assert got == pytest.approx(expected, rel=1e-12)
    # the unloaded pad's tilt row is its rule's, not a stiffness: only the journal counts
    got_unloaded = _verdict_margin(nw, K, np.array([True]), np.array([2]))
    assert got_unloaded == pytest.approx(condensed.min() / condensed.max(), rel=1e-12)
