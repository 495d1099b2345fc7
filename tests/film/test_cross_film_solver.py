"""The single-precision factorisation with refinement of the coupled cross-film film–pad system.

References: the double-precision direct factorisation of the same system (the solver it replaces),
and a closed-form inverse for the fallback.

* On the loaded, injected test pad (40 bar: the pressure gradient drives the oil at the pad face
  upstream before the hole, ∂p/∂ȳ > 2μU/h², a recirculating profile) coupled to its Hex20 pad,
  the single-precision factorisation (the default), refined, and the double-precision one give the same
  film and pad temperatures to 1e-6 K (far below the discretisation error) and the same journal
  heat.
* On a matrix of nearly singular 2 × 2 blocks (condition ~10⁷ ≈ 1/ε₃₂) the single-precision
  factors are too poor for the refinement to converge: the solver logs it, makes the
  double-precision factorisation and returns the closed-form solution.
"""

import logging

import numpy as np
import pytest
import scipy.sparse as sp
from test_cross_film_system import coupled_case
from test_energy_pad import MU, OIL, U

from tpjb.film.energy3d import CrossFilmEnergy
from tpjb.pad.linalg import SparseFactor


class _DoublePrecision(CrossFilmEnergy):
    SINGLE_PRECISION_LU = False


def test_single_precision_lu_gives_the_double_precision_solution_on_an_injected_pad():
    m, h, p, inj, _, kw = coupled_case()
    single = CrossFilmEnergy(m, h, p, MU, U, OIL, inj, **kw)          # the default
    double = _DoublePrecision(m, h, p, MU, U, OIL, inj, **kw)
    assert single._lu.fallbacks == 0 and single._lu._A is not None     # refined, not replaced
    assert double._lu._A is None
    # recirculation at the pad face: u = (1 − ξ)(U + Gξ) < 0 near ξ = 1 where G < −U
    assert min(pr["G"].min() for _, pr in single._groups) < -U
    a, b = single.solve(55.0), double.solve(55.0)
    np.testing.assert_allclose(a.T_levels, b.T_levels, rtol=0.0, atol=1e-6)
    np.testing.assert_allclose(a.T_pad_c, b.T_pad_c, rtol=0.0, atol=1e-6)
    assert a.heat_to_journal == pytest.approx(b.heat_to_journal, rel=1e-8, abs=1e-9)
    assert a.journal_heat_slope == pytest.approx(b.journal_heat_slope, rel=1e-8)


def test_refinement_falls_back_to_double_precision_when_it_stalls(caplog):
    k, delta = 50, 1.7e-7            # 1 + δ is 1 or 2 ulp above 1 in single precision: ~40 % off
    blk = np.array([[1.0, 1.0], [1.0, 1.0 + delta]])
    A = sp.block_diag([blk] * k, format="csr")
    rng = np.random.default_rng(3)
    b = rng.standard_normal(2 * k)
    exact = np.empty_like(b)          # [[1, 1], [1, 1 + δ]]⁻¹ = [[1 + δ, −1], [−1, 1]] / δ
    exact[0::2] = ((1 + delta) * b[0::2] - b[1::2]) / delta
    exact[1::2] = (b[1::2] - b[0::2]) / delta
    lu = SparseFactor(A, np.arange(2 * k), pivot=0.1, single=True)
    with caplog.at_level(logging.WARNING, logger="tpjb.pad.linalg"):
        x = lu.solve(b)
    assert lu.fallbacks == 1
    assert any("factorising in double precision" in r.message for r in caplog.records)
    # double precision on condition ~10⁷: ~10⁻⁹ of the solution's size
    assert np.max(np.abs(x - exact)) <= 1e-6 * np.max(np.abs(exact))
    # the replacement serves later solves without another fallback
    x2 = lu.solve(2.0 * b)
    assert lu.fallbacks == 1
    np.testing.assert_allclose(x2, 2.0 * x, rtol=1e-9)


def test_single_precision_needs_an_order():
    with pytest.raises(ValueError, match="elimination order"):
        SparseFactor(sp.identity(3, format="csr"), None, single=True)
