"""database: all point files of a bearing -> grid database, point table, CSV coefficient table.

An unusable point file (unreadable, or not a point file) is named in the log and removed, and the
job fails: the next run recomputes that point. The outputs are written atomically and flagged
``update`` in the rule, so the previous good database, points file and CSV survive a failed job.
"""
import logging
from pathlib import Path

from tpjb.pipeline_job import start_job

snakemake = globals()["snakemake"]  # injected by the script: directive
log = start_job(snakemake, "database", threads=False)

from tpjb import database, export  # noqa: E402
from tpjb.io.atomic import write_text_atomic  # noqa: E402

roles = snakemake.params.roles
points = []
for f in snakemake.input:
    try:
        points.append(database.read_point(f))
    except database.PointFileError as err:
        logging.error("%s; removed, rerun the workflow to recompute it", err)
        Path(f).unlink(missing_ok=True)
        raise SystemExit(f"{err}; removed, rerun the workflow to recompute it") from None
keys = [f"{int(round(float(p['speed_rpm'])))}/{int(round(float(p['p_inj_bar']) * 100))}" for p in points]
attrs = {k: v for k, v in points[0].attrs.items() if k not in ("converged", "error", "command")}
attrs["title"] = "tpjb bearing coefficient database"
attrs.update(getattr(snakemake.params, "extra_attrs", None) or {})  # e.g. case = "passive"
allpts = database.combine_points(points, attrs=attrs, role=[roles[k] for k in keys])
grid = database.to_grid(allpts.isel(point=[i for i, k in enumerate(keys) if roles[k] == "grid"]))
for f in database.failed_points(allpts):
    logging.warning("failed point %g rpm / %g bar: %s", f["speed_rpm"], f["p_inj_bar"], f["error"])
database.write(allpts, snakemake.output.points)
database.write(grid, snakemake.output.grid)
write_text_atomic(snakemake.output.table, export.coefficient_table(grid))
