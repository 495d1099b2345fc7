"""Viscosity law μ = μ* exp(−β(T − T*)) (paper eq. 5, docs/theory/energy.md).

Reference values: the paper's Table 1 (its two points give β = ln 4 / 40 K⁻¹, μ(50 °C) = 0.0198 and
μ(60 °C) = 0.0140 Pa s); a two-point exponential is exact, so the tolerance is round-off.
"""

import numpy as np
import pytest

from tpjb.config.errors import ConfigError
from tpjb.film.viscosity import viscosity_law

PAPER = [[40.0, 0.028], [80.0, 0.007]]


def test_two_points_exact():
    law = viscosity_law(PAPER)
    assert law.beta == pytest.approx(np.log(4.0) / 40.0, rel=1e-13)
    np.testing.assert_allclose(law([40.0, 80.0]), [0.028, 0.007], rtol=1e-13)
    np.testing.assert_allclose(law(50.0), 0.028 * 4 ** -0.25, rtol=1e-13)
    assert float(law(50.0)) == pytest.approx(0.0198, abs=5e-5)
    assert float(law(60.0)) == pytest.approx(0.0140, abs=5e-5)


def test_vectorised_and_inverse():
    law = viscosity_law(PAPER)
    T = np.linspace(20.0, 120.0, 24).reshape(4, 6)
    mu = law(T)
    assert mu.shape == T.shape
    assert np.all(np.diff(mu.ravel()) < 0)
    np.testing.assert_allclose(law.temperature(mu), T, rtol=1e-12)
    np.testing.assert_allclose(np.exp(law.log(T)), mu, rtol=1e-12)


def test_reference_temperature_does_not_change_law():
    a = viscosity_law(PAPER)
    b = viscosity_law(PAPER, T_ref_c=50.0)
    T = np.array([30.0, 55.0, 97.0])
    np.testing.assert_allclose(a(T), b(T), rtol=1e-13)
    assert b.T_ref_c == 50.0


def test_least_squares_through_exponential_data():
    T = np.array([30.0, 40.0, 60.0, 90.0])
    mu = 0.05 * np.exp(-0.03 * (T - 30.0))
    law = viscosity_law(np.column_stack([T, mu]).tolist())
    assert law.beta == pytest.approx(0.03, rel=1e-12)
    np.testing.assert_allclose(law(T), mu, rtol=1e-12)


def test_least_squares_noisy_data_fits_log():
    T = np.array([30.0, 40.0, 60.0, 90.0])
    mu = 0.05 * np.exp(-0.03 * (T - 30.0)) * np.array([1.02, 0.99, 1.01, 0.98])
    law = viscosity_law(np.column_stack([T, mu]).tolist())
    beta_ref = -np.polyfit(T, np.log(mu), 1)[0]
    assert law.beta == pytest.approx(beta_ref, rel=1e-12)


@pytest.mark.parametrize("points, msg", [
    ([[40.0, 0.028]], "at least two"),
    ([[40.0, 0.028], [80.0, 0.0]], "positive"),
    ([[40.0, 0.028], [80.0, -0.01]], "positive"),
    ([[40.0, 0.007], [80.0, 0.028]], "fall with rising temperature"),
    ([[40.0, 0.028], [40.0, 0.02]], "distinct"),
    ([[40.0, "a"], [80.0, 0.007]], "pairs"),
    ([[40.0, float("nan")], [80.0, 0.007]], "finite"),
])
def test_errors_name_the_field(points, msg):
    with pytest.raises(ConfigError, match=msg) as info:
        viscosity_law(points)
    assert info.value.field == "oil.viscosity_points"


def test_bearing_oil_delegates_to_the_law():
    """Oil.viscosity and Oil.beta are the law's; with three points the least-squares β is the
    closed-form slope of ln μ against T (normal equations written out here)."""
    from tpjb.config.bearing import Oil

    pts = ((30.0, 0.045), (60.0, 0.014), (90.0, 0.0062))
    oil = Oil(viscosity_points=pts, density=860.0, specific_heat=1950.0, conductivity=0.13,
              supply_temperature_c=50.0, supply_flow=0.0)
    T = np.array([t for t, _ in pts])
    y = np.log([m for _, m in pts])
    slope = np.sum((T - T.mean()) * (y - y.mean())) / np.sum((T - T.mean()) ** 2)
    assert abs(oil.beta + slope) < 1e-14 * abs(slope)
    Ts = np.array([20.0, 55.0, 100.0])
    expected = np.exp(y.mean() + slope * (Ts - T.mean()))
    np.testing.assert_allclose(oil.viscosity(Ts), expected, rtol=1e-13)
    assert oil.law == viscosity_law(pts)
