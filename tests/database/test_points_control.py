"""Point recording of the control coefficients: ``B_inj_full`` comes from the result's
``B_inj_full``/``B_inj_dofs``/``B_inj_pads`` keys, for every physics, exactly as given (with the
database's pad numbering from 1); a failed point stores none."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from tpjb import database

PAPER = Path(__file__).parents[2] / "config" / "bearings" / "cerda-varela-santos-2012.yaml"
DOFS = ["x", "y"] + [f"pad{k}_tilt" for k in range(1, 6)]


class _Result:
    """A stand-in for a solver result: only its JSON dictionary is read (no film state, so the
    reconstruction from the film would fail)."""

    fields = None

    def __init__(self, converged: bool = True) -> None:
        self.converged = converged

    def to_json_dict(self) -> dict:
        n = len(DOFS)
        K = np.eye(n) * 1e8
        return {"converged": self.converged, "dofs": DOFS, "K_full": K.tolist(), "C_full": K.tolist(),
                "M_full": np.eye(n).tolist(), "K_reduced_n_m": [[1e8, 0], [0, 1e8]],
                "C_reduced_n_s_m": [[1e5, 0], [0, 1e5]], "h_min_m": 2e-5,
                "B_inj_full": (np.arange(n * 5, dtype=float).reshape(n, 5) * 1e-4).tolist(),
                "B_inj_dofs": DOFS, "B_inj_pads": [f"pad{k}" for k in range(1, 6)]}


@pytest.mark.parametrize("physics", ["isothermal", "thd", "ethd"])
def test_b_inj_full_from_the_result_keys(physics):
    ds = database.solve_point_dataset(PAPER, speed_rpm=9000, p_inj_bar=20, load_n=1918, physics=physics,
                                      solver=lambda *a, **k: _Result())
    B = ds["B_inj_full"]
    assert B.dims == ("dof_row", "pad") and list(B["dof_row"].values) == DOFS
    assert list(B["pad"].values) == [1, 2, 3, 4, 5] and B.attrs["units"] == "N Pa-1"
    np.testing.assert_array_equal(B.values, np.arange(35, dtype=float).reshape(7, 5) * 1e-4)


def test_no_control_coefficients_for_a_failed_point():
    ds = database.solve_point_dataset(PAPER, speed_rpm=9000, p_inj_bar=20, load_n=1918, physics="thd",
                                      solver=lambda *a, **k: _Result(converged=False))
    assert "B_inj_full" not in ds and ds.attrs["converged"] == 0
