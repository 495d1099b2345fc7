"""The validation stage's outputs: every literature dataset plotted, compared where a comparison
exists (:mod:`tpjb.validation.compare`), and summarised as a CSV table and a markdown page."""

from __future__ import annotations

import csv
import io
import logging
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from tpjb.io.atomic import write_text_atomic

log = logging.getLogger(__name__)


def _compared(path: str | Path) -> tuple[list[dict[str, Any]], str]:
    """:func:`tpjb.validation.compare.compare_dataset`; a failed comparison is reported in the status
    (the other datasets still run)."""
    from tpjb.validation.compare import compare_dataset

    try:
        return compare_dataset(path)
    except Exception as exc:  # noqa: BLE001 - reported, the other datasets still run
        log.exception("dataset %s", Path(path).stem)
        return [], f"comparison failed: {type(exc).__name__}: {exc}"


def literature_summary(datasets: Sequence[str | Path], figdir: str | Path, fmt: str, table: str | Path,
                       markdown: str | Path) -> None:
    """Write one figure per dataset into ``figdir`` (format ``fmt``), the comparison rows of all into
    ``table`` (CSV, :data:`~tpjb.validation.compare.COLUMNS`) and the summary page ``markdown``."""
    from tpjb.plots import validation as vplots
    from tpjb.validation.compare import COLUMNS, dataset_markdown, summary_rows

    figdir = Path(figdir)
    figdir.mkdir(parents=True, exist_ok=True)
    summary: list[dict[str, Any]] = []
    md = ["# Validation against the literature", ""]
    for path in datasets:
        name = Path(path).stem
        rows, status = _compared(path)
        log.info("%s: %s", name, status)
        fname = f"{name}.{fmt}"
        vplots.dataset_figure(name, vplots.read_csv_columns(str(path)), rows).savefig(figdir / fname)
        summary += summary_rows(name, rows)
        md += dataset_markdown(name, status, rows, f"figures/{fname}")
    if not datasets:
        md.append("No dataset in the literature directory.")
    buf = io.StringIO(newline="")
    w = csv.DictWriter(buf, fieldnames=list(COLUMNS), lineterminator="\n")
    w.writeheader()
    w.writerows(summary)
    write_text_atomic(table, buf.getvalue())
    write_text_atomic(markdown, "\n".join(md) + "\n")
