"""validation: every literature dataset against tpjb (tpjb.validation), figures and error tables."""
import csv
import logging
from pathlib import Path

snakemake = globals()["snakemake"]  # injected by the script: directive

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, force=True,
                    format="%(asctime)s %(levelname)s %(name)s: %(message)s")
log = logging.getLogger("validation")

from tpjb.plots import validation as vplots  # noqa: E402

try:
    from tpjb import validation as tv
except ImportError as err:
    tv = None
    log.warning("tpjb.validation not available (%s): reference data plotted without comparison", err)

figdir = Path(snakemake.output.figdir)
figdir.mkdir(parents=True, exist_ok=True)
cols = ["dataset", "quantity", "x", "reference", "computed", "abs_error", "rel_error", "tolerance", "passes"]
summary = []
md = ["# Validation against the literature", ""]
for path in snakemake.input.datasets:
    name = Path(path).stem
    rows, status = [], "comparison not computed (tpjb.validation missing)"
    if tv is not None and hasattr(tv, "compare"):
        try:
            rows = [dict(r) for r in tv.compare(path, **snakemake.params.solver)]
            status = f"{sum(bool(r.get('passes')) for r in rows)}/{len(rows)} within tolerance"
        except Exception as exc:  # noqa: BLE001 - reported, the other datasets still run
            status = f"comparison failed: {type(exc).__name__}: {exc}"
            log.exception("dataset %s", name)
    log.info("%s: %s", name, status)
    fig = vplots.dataset_figure(name, vplots.read_csv_columns(path), rows)
    fname = f"{name}.{snakemake.params.fmt}"
    fig.savefig(figdir / fname)
    for r in rows:
        summary.append({"dataset": name, **{c: r.get(c, "") for c in cols[1:]}})
    md += [f"## {name}", "", f"Status: {status}.", "", f"![{name}](figures/{fname})", ""]
    if rows:
        md += ["| quantity | x | reference | computed | rel. error | tolerance | passes |",
               "|---|---|---|---|---|---|---|"]
        md += [f"| {r.get('quantity')} | {r.get('x')} | {r.get('reference')} | {r.get('computed')} | "
               f"{r.get('rel_error')} | {r.get('tolerance')} | {r.get('passes')} |" for r in rows]
        md.append("")
if not snakemake.input.datasets:
    md.append("No dataset in the literature directory.")
with open(snakemake.output.table, "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=cols, lineterminator="\n")
    w.writeheader()
    w.writerows(summary)
Path(snakemake.output.markdown).write_text("\n".join(md) + "\n")
