"""Mirror symmetry of centrally pivoted tilting-pad bearings (docs/theory/equilibrium.md §2).

Reference (exact, independent of the discretisation): with a frictionless pivot a pad's film force
passes through its pivot and is radial, and for a centre pivot its magnitude depends only on the
radial approach e_rad (reversing the rotation mirrors the pressure field). A pivot layout that is
mirror symmetric about the load line therefore carries a load on that line with the journal on it,
e_x = 0, and its statically condensed stiffness and damping have no cross terms; without pad inertia
the same holds at any frequency (pad inertia couples x and y at the synchronous frequency, which is
physical and not tested here). Load between pads with four pads has a fourfold layout: the
condensed static stiffness is isotropic, K_xx = K_yy at every load; load on pad puts the pad under
the load on the load line, and under heavy loads (S ≤ 0.1) that pad carries nearly all of it: its
radial stiffness, along y, dominates, K_yy > 10 K_xx (under light loads preloaded pads share the
load and the ratio depends on the layout).

A case may also fail cleanly: then the result says why (no unique equilibrium, an unstable pad, a
singular Jacobian of a fully cavitated pad), never converged and asymmetric.
"""

from __future__ import annotations

import numpy as np
import pytest
from symmetric_bearings import MU, RPM, sommerfeld_load, symmetric_bearing

from tpjb.bearing.solve import solve_point
from tpjb.coefficients import BearingCoefficients

CLEAN_FAILURES = ("no unique equilibrium", "no unique linearisation", "reached an unstable tilt",
                  "reached an unstable equilibrium",
                  "singular Jacobian", "no equilibrium: the load exceeds")
SOMMERFELD = (0.005, 0.1, 6.0)


def _cross(A: np.ndarray) -> float:
    """Largest cross term relative to the smaller direct term."""
    return float(max(abs(A[0, 1]), abs(A[1, 0])) / min(abs(A[0, 0]), abs(A[1, 1])))


@pytest.mark.parametrize("preload", [0.0, 0.05])
@pytest.mark.parametrize("layout", ["LBP", "LOP"])
@pytest.mark.parametrize("pads", [3, 4, 5, 6])
def test_mirror_symmetric_bearing(pads: int, layout: str, preload: float) -> None:
    bearing = symmetric_bearing(pads, layout, preload)
    Cb = bearing.assembled_clearance
    for S in SOMMERFELD:
        r = solve_point(bearing, speed_rpm=RPM, load_n=sommerfeld_load(S), viscosity_pa_s=MU)
        if not r.converged:
            assert r.message.startswith(CLEAN_FAILURES), (S, r.message)
            assert r.start_state is None
            continue
        assert abs(r.journal_position[0]) <= 1e-6 * Cb, (S, r.journal_position / Cb)
        K0, C0 = r.coefficients.reduced(0.0)
        assert K0[0, 0] > 0.0 and K0[1, 1] > 0.0, (S, K0)
        assert _cross(K0) <= 1e-5 and _cross(C0) <= 1e-5, (S, K0, C0)
        c = r.coefficients
        Kw, Cw = BearingCoefficients(c.dofs, c.K, c.C, np.zeros_like(c.M)).reduced(r.operating.speed)
        assert _cross(Kw) <= 1e-5 and _cross(Cw) <= 1e-5, (S, Kw, Cw)
        if pads == 4 and layout == "LBP":
            assert abs(K0[0, 0] - K0[1, 1]) <= 1e-6 * K0[1, 1], (S, K0)
        if layout == "LOP" and S <= 0.1:
            assert K0[1, 1] > 10.0 * K0[0, 0], (S, K0)


def test_load_on_pad_four_pads_no_preload_is_clean() -> None:
    """The case of the report: side pads with a continuum of zero-moment tilts; never asymmetric."""
    bearing = symmetric_bearing(4, "LOP", 0.0)
    for S in (0.1, 0.3, 1.0, 3.0, 6.0):
        r = solve_point(bearing, speed_rpm=RPM, load_n=sommerfeld_load(S), viscosity_pa_s=MU)
        assert abs(r.journal_position[0]) <= 1e-6 * bearing.assembled_clearance, (S, r.message)
        if not r.converged:
            assert r.message.startswith(CLEAN_FAILURES), r.message
