"""Which published table is compared how, with which tolerances: the pipeline's validation stage.

:data:`COMPARISONS` names every dataset of ``data/literature/`` that tpjb is compared with (by the
dataset's file name, exactly) and its tolerances; the others are plotted without comparison.
Tolerances: ε absolute, attitude angle in degrees, coefficients relative to the row's largest
direct term (:func:`tpjb.validation.two_axial_groove_table`).

- Lund & Thomsen (1978), two-axial-groove L/D = 0.5: ε within 0.01, attitude within 0.5°,
  coefficients within 3 % (the table's printed precision and the mesh of the comparison).
- Someya (1989) p. 14, same geometry, 10° grooves: coefficients within 6 % (ROSS's relative
  tolerance for these tables; the groove width is assumed).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

#: Columns of the summary table (``summary.csv``).
COLUMNS = ("dataset", "quantity", "x", "reference", "computed", "abs_error", "rel_error", "tolerance",
           "passes")
NOT_COMPARED = "comparison not computed (no tpjb.validation function for this dataset yet)"


@dataclass(frozen=True)
class Tolerances:
    """Pass bands of a two-axial-groove comparison, and where they come from."""

    eps: float
    phi_deg: float
    coefficient: float
    source: str

    def get(self, quantity: str, default: float | None = None) -> float:
        """The band of ``quantity`` (``eps``, ``phi_deg``; any coefficient: ``coefficient``)."""
        return float(getattr(self, quantity, self.coefficient if default is None else default))


#: dataset name (file stem in ``data/literature/``) → tolerances of its comparison.
COMPARISONS: dict[str, Tolerances] = {
    "lund_thomsen1978_two_axial_groove_LD0.5": Tolerances(0.01, 0.5, 0.03, "tpjb.validation"),
    "someya1989_p14_two_axial_groove_LD0.5": Tolerances(
        0.01, 0.5, 0.06, "ROSS's rtol 0.06 for these tables; groove width assumed 10 deg"),
}


def two_axial_groove_rows(results: Sequence[Mapping[str, Any]], tolerances: Tolerances | Mapping[str, float]
                          ) -> list[dict[str, Any]]:
    """Comparison rows (``quantity, x, reference, computed, abs_error, rel_error, tolerance,
    passes``) from ``tpjb.validation.two_axial_groove_table`` results.

    ``x`` is the Sommerfeld number; ``eps`` and ``phi_deg`` are judged on their absolute errors
    (``tolerances["eps"]``, ``["phi_deg"]``), the coefficients on the error relative to the row's
    largest direct term (``tolerances["coefficient"]``), as ``tpjb.validation`` defines them.
    """
    rows = []
    for r in results:
        for q, ref in r["reference"].items():
            err = float(r["error"][q])
            tol = float(tolerances.get(q, tolerances.get("coefficient")))
            comp = float(r["tpjb"][q])
            rows.append({"quantity": q, "x": float(r["S"]), "reference": float(ref), "computed": comp,
                         "abs_error": comp - float(ref), "rel_error": err, "tolerance": tol,
                         "passes": bool(abs(err) <= tol and r.get("converged", True)),
                         "converged": bool(r.get("converged", True))})
    return rows


def compare_dataset(path: str | Path) -> tuple[list[dict[str, Any]], str]:
    """(comparison rows, one-line status) of the literature CSV ``path``: no rows and
    :data:`NOT_COMPARED` for a dataset without a comparison."""
    from tpjb.validation import two_axial_groove_table

    name = Path(path).stem
    tol = COMPARISONS.get(name)
    if tol is None:
        return [], NOT_COMPARED
    rows = two_axial_groove_rows(two_axial_groove_table(name, data_dir=Path(path).parent), tol)
    passed = sum(bool(r["passes"]) for r in rows)
    return rows, f"{passed}/{len(rows)} values within tolerance ({tol.source})"


def dataset_markdown(name: str, status: str, rows: Sequence[Mapping[str, Any]], figure: str) -> list[str]:
    """The summary's section of one dataset: status, figure, and the errors per quantity."""
    md = [f"## {name}", "", f"Status: {status}.", "", f"![{name}]({figure})", ""]
    if not rows:
        return md
    md += ["| quantity | n | max abs. error | max rel. error | tolerance | within |",
           "|---|---|---|---|---|---|"]
    for q in dict.fromkeys(r["quantity"] for r in rows):
        sel = [r for r in rows if r["quantity"] == q]
        md.append(f"| {q} | {len(sel)} | {max(abs(r['abs_error']) for r in sel):.3g} | "
                  f"{max(abs(r['rel_error']) for r in sel):.3g} | {sel[0]['tolerance']:g} | "
                  f"{sum(bool(r['passes']) for r in sel)}/{len(sel)} |")
    return md + ["", "Errors: eps and attitude absolute, coefficients relative to the row's largest direct "
                 "term; every row in summary.csv.", ""]


def summary_rows(name: str, rows: Sequence[Mapping[str, Any]]) -> list[dict[str, Any]]:
    """The rows of one dataset in the summary table's columns (:data:`COLUMNS`)."""
    return [{"dataset": name, **{c: r.get(c, "") for c in COLUMNS[1:]}} for r in rows]
