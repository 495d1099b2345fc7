"""validation: every literature dataset against tpjb (tpjb.validation), figures and error tables."""
import csv
from pathlib import Path

from tpjb.pipeline_job import start_job

snakemake = globals()["snakemake"]  # injected by the script: directive
log = start_job(snakemake, "validation", threads=False)

from tpjb.plots import validation as vplots  # noqa: E402

try:
    from tpjb import validation as tv
except ImportError as err:
    tv = None
    log.warning("tpjb.validation not available (%s): reference data plotted without comparison", err)

# eps absolute, attitude in degrees, coefficients relative to the row's largest direct term
TOLERANCES = {
    "lund": {"eps": 0.01, "phi_deg": 0.5, "coefficient": 0.03, "source": "tpjb.validation"},
    "someya": {"eps": 0.01, "phi_deg": 0.5, "coefficient": 0.06,
               "source": "ROSS's rtol 0.06 for these tables; groove width assumed 10 deg"},
}
figdir = Path(snakemake.output.figdir)
figdir.mkdir(parents=True, exist_ok=True)
cols = ["dataset", "quantity", "x", "reference", "computed", "abs_error", "rel_error", "tolerance", "passes"]
summary = []
md = ["# Validation against the literature", ""]
for path in snakemake.input.datasets:
    name = Path(path).stem
    rows, status = [], "comparison not computed (no tpjb.validation function for this dataset yet)"
    if tv is not None and hasattr(tv, "compare"):  # generic hook: rows as in tpjb.plots.validation
        try:
            rows = [dict(r) for r in tv.compare(name, data_dir=Path(path).parent)]
            status = f"{sum(bool(r.get('passes')) for r in rows)}/{len(rows)} values within tolerance"
        except NotImplementedError:
            rows = []
        except Exception as exc:  # noqa: BLE001 - reported, the other datasets still run
            status = f"comparison failed: {type(exc).__name__}: {exc}"
            log.exception("dataset %s", name)
    if not rows and tv is not None and "two_axial_groove" in name and hasattr(tv, "two_axial_groove_table"):
        try:
            tol = TOLERANCES["someya" if "someya" in name else "lund"]
            rows = [dict(r) for r in vplots.two_axial_groove_rows(
                tv.two_axial_groove_table(name, data_dir=Path(path).parent), tol)]
            status = (f"{sum(bool(r['passes']) for r in rows)}/{len(rows)} values within tolerance "
                      f"({tol['source']})")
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
        md += ["| quantity | n | max abs. error | max rel. error | tolerance | within |",
               "|---|---|---|---|---|---|"]
        for q in dict.fromkeys(r["quantity"] for r in rows):
            sel = [r for r in rows if r["quantity"] == q]
            md.append(f"| {q} | {len(sel)} | {max(abs(r['abs_error']) for r in sel):.3g} | "
                      f"{max(abs(r['rel_error']) for r in sel):.3g} | {sel[0]['tolerance']:g} | "
                      f"{sum(bool(r['passes']) for r in sel)}/{len(sel)} |")
        md += ["", "Errors: eps and attitude absolute, coefficients relative to the row's largest direct "
               "term; every row in summary.csv.", ""]
if not snakemake.input.datasets:
    md.append("No dataset in the literature directory.")
with open(snakemake.output.table, "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=cols, lineterminator="\n")
    w.writeheader()
    w.writerows(summary)
Path(snakemake.output.markdown).write_text("\n".join(md) + "\n")
