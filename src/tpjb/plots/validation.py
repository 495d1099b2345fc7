"""Validation figures: literature datasets (``data/literature/``) and tpjb's values beside them.

:func:`dataset_figure` plots a literature CSV against its natural abscissa (Sommerfeld number for
the plain-bearing tables, speed for the tilting-pad temperatures), with the computed values of
the comparison rows overlaid when given. Rows are mappings with at least ``quantity``, ``x``,
``reference`` and ``computed`` (the form :mod:`tpjb.validation` returns).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
from matplotlib.figure import Figure

ABSCISSAE = ("S", "speed_rpm", "eps")


def read_csv_columns(path: str) -> dict[str, np.ndarray]:
    """A CSV as column name → array (floats where every value parses, else strings)."""
    import csv

    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    out: dict[str, np.ndarray] = {}
    for key in rows[0] if rows else []:
        vals = [r[key] for r in rows]
        try:
            out[key] = np.array([float(v) for v in vals])
        except ValueError:
            out[key] = np.array(vals)
    return out


def dataset_figure(name: str, table: Mapping[str, np.ndarray], rows: Sequence[Mapping[str, Any]] = (),
                   max_panels: int = 12) -> Figure:
    """The compared quantities (else every numeric column) of a literature table against its
    abscissa, tpjb's values overlaid (a row with ``converged`` false: a hollow marker, off the line)."""
    xname = next((a for a in ABSCISSAE if a in table), next(iter(table)))
    x = table[xname]
    compared = [q for q in dict.fromkeys(str(r["quantity"]) for r in rows) if q in table]
    ys = compared or [k for k, v in table.items() if k != xname and v.dtype.kind == "f"
                      and not k.endswith(("_rad", "_K")) and k not in ("speed_rad_s", "load_N")]
    ys = ys[:max_panels]
    n = max(len(ys), 1)
    ncol = min(5, n)
    nrow = int(np.ceil(n / ncol))
    fig = Figure(figsize=(3.2 * ncol, 2.8 * nrow), layout="constrained")
    axes = np.atleast_1d(fig.subplots(nrow, ncol, squeeze=False).ravel())
    by_q: dict[str, list[Mapping[str, Any]]] = {}
    for r in rows:
        by_q.setdefault(str(r["quantity"]), []).append(r)
    for ax, col in zip(axes, ys, strict=False):
        ax.plot(x, table[col], "ko", ms=3, label="reference")
        comp = by_q.get(col, [])
        if comp:
            cx = np.array([float(r["x"]) for r in comp])
            cy = np.array([float(r["computed"]) for r in comp])
            ok = np.array([bool(r.get("converged", True)) for r in comp])
            order = np.argsort(cx)
            ax.plot(cx[order], np.where(ok, cy, np.nan)[order], "r.-", ms=4, label="tpjb")
            if not ok.all():                      # the unconverged solve's value, hollow
                ax.plot(cx[~ok], cy[~ok], "o", ms=6, mfc="none", mec="r", ls="none",
                        label="tpjb, not converged (hollow)")
        if xname == "S":
            ax.set_xscale("log")
        ax.set_xlabel(xname)
        ax.set_title(col, fontsize=9)
        ax.grid(alpha=0.3)
    for ax in axes[len(ys):]:
        ax.set_visible(False)
    axes[0].legend(fontsize=7)
    fig.suptitle(name + ("" if rows else " (reference data only: comparison not computed)"), fontsize=10)
    return fig
