"""Anderson mixing of the THD outer loop (:class:`tpjb.bearing.accelerator.Anderson`).

Reference: a linear fixed-point map G(x) = A x + b, whose fixed point x* = (I − A)⁻¹ b is known in
closed form. With an eigenvalue of A above 1 the relaxed iteration x ← x + ω (G(x) − x) diverges
for every ω in (0, 1] (its amplification on that mode is 1 + ω (λ − 1) > 1); Anderson mixing of
depth ≥ n is, on a linear map, a Krylov method (GMRES-equivalent, Walker & Ni 2011) and reaches x*
in at most n + 1 steps in exact arithmetic: asserted to 1e-9 after n + 3 steps.
"""

import numpy as np

from tpjb.bearing.accelerator import Anderson as _Anderson


def _linear_map(n: int = 6, seed: int = 3):
    rng = np.random.default_rng(seed)
    Q, _ = np.linalg.qr(rng.standard_normal((n, n)))
    lam = np.array([1.5, 0.9, -0.5, 0.3, -0.9, 0.0])[:n]          # one unstable, one slow mode
    A = Q @ np.diag(lam) @ Q.T
    b = rng.standard_normal(n)
    return A, b, np.linalg.solve(np.eye(n) - A, b)


def test_relaxation_diverges_on_the_unstable_mode():
    A, b, x_star = _linear_map()
    x = np.zeros_like(b)
    for _ in range(40):
        x = x + 0.8 * (A @ x + b - x)
    assert np.linalg.norm(x - x_star) > 1e3 * np.linalg.norm(x_star)


def test_anderson_reaches_the_fixed_point_of_a_linear_map():
    A, b, x_star = _linear_map()
    n = b.size
    acc = _Anderson(depth=n)
    x = np.zeros_like(b)
    for _ in range(n + 3):
        f = A @ x + b - x
        x = x + acc.step(x, f, omega=0.8, bound=1e6)
    np.testing.assert_allclose(x, x_star, atol=1e-9 * np.linalg.norm(x_star))


def test_a_step_beyond_the_bound_falls_back_to_relaxation():
    A, b, _ = _linear_map()
    acc = _Anderson(depth=3)
    x = np.zeros_like(b)
    f = A @ x + b - x
    s0 = acc.step(x, f, omega=0.5, bound=1e6)
    np.testing.assert_array_equal(s0, 0.5 * f)                      # no history yet: relaxed
    x1 = x + s0
    f1 = A @ x1 + b - x1
    s1 = acc.step(x1, f1, omega=0.5, bound=1e-12)                    # any mixed step is too long
    np.testing.assert_array_equal(s1, 0.5 * f1)
    assert not acc.dF                                                # and the history restarted


def test_growing_residual_restarts_the_history():
    acc = _Anderson(depth=3)
    x = np.zeros(4)
    acc.step(x, np.ones(4), omega=1.0, bound=1e6)
    acc.step(x + 1.0, 0.5 * np.ones(4), omega=1.0, bound=1e6)
    assert len(acc.dF) == 1
    s = acc.step(x + 1.5, 3.0 * np.ones(4), omega=1.0, bound=1e6)     # residual grew by 6x
    np.testing.assert_array_equal(s, 3.0 * np.ones(4))
    assert not acc.dF
