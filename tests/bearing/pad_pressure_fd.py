"""Central differences in each pad's injection pressure: the finite-difference reference of the
control-coefficient tests (``test_control.py``, ``test_control_thermal.py``)."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np


def pad_pressure_fd(f: Callable[[np.ndarray], np.ndarray], P0: float, n_pads: int, d: float) -> np.ndarray:
    """(len(f(P)), n_pads) columns (f(P0 + d e_k) − f(P0 − d e_k)) / 2d, one pad k at a time."""
    cols = []
    for k in range(n_pads):
        P = np.full(n_pads, float(P0))
        P[k] += d
        fp = np.asarray(f(P), dtype=float)
        P[k] -= 2 * d
        cols.append((fp - np.asarray(f(P), dtype=float)) / (2 * d))
    return np.stack(cols, axis=1)
