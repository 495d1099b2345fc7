"""The paper's bearing against an independent implementation.

Reference: the second-order finite-difference prototype of docs/theory/coefficients.md (same bearing, passive,
isothermal μ = 0.014 Pa s, 9000 rpm, 1918 N on the pad next to the bottom): reduced K_yy = 8.8·10⁷ N/m;
with zero pad inertia K_xy = K_yx = −9.69·10⁵ N/m; with pad inertia −1.30·10⁶ and −6.46·10⁵ N/m.
The prototype prints 2–3 digits, so the tolerances are 1 % on K_yy and 2 % on the cross terms.
"""

from dataclasses import replace

import numpy as np

from tpjb.bearing.solve import solve_point
from tpjb.coefficients import BearingCoefficients
from tpjb.config import load_bearing


def test_passive_paper_bearing_matches_the_fd_prototype():
    b = replace(load_bearing("config/bearings/cerda-varela-santos-2012.yaml"), injection=None)
    r = solve_point(b, speed_rpm=9000, load_n=1918, viscosity_pa_s=0.014)
    assert r.converged
    omega = 9000 * np.pi / 30
    c = r.coefficients
    K0, _ = BearingCoefficients(c.dofs, c.K, c.C, np.zeros_like(c.M)).reduced(omega)
    K, _ = r.reduced()
    assert abs(K[1, 1] / 8.8e7 - 1) < 0.01
    assert abs(K0[0, 1] / -9.69e5 - 1) < 0.02 and abs(K0[1, 0] / -9.69e5 - 1) < 0.02
    assert abs(K[0, 1] / -1.30e6 - 1) < 0.02
    assert abs(K[1, 0] / -6.46e5 - 1) < 0.02
