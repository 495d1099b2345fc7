"""database: all point files of a bearing -> grid database, point table, CSV coefficient table."""
import logging

snakemake = globals()["snakemake"]  # injected by the script: directive

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, force=True,
                    format="%(asctime)s %(levelname)s %(name)s: %(message)s")
logging.captureWarnings(True)  # warnings (extrapolation, starvation...) into the rule log

from tpjb import database, export  # noqa: E402

roles = snakemake.params.roles
points = [database.read(f) for f in snakemake.input]
keys = [f"{int(round(float(p['speed_rpm'])))}/{int(round(float(p['p_inj_bar']) * 100))}" for p in points]
attrs = {k: v for k, v in points[0].attrs.items() if k not in ("converged", "error", "command")}
attrs["title"] = "tpjb bearing coefficient database"
allpts = database.combine_points(points, attrs=attrs, role=[roles[k] for k in keys])
grid = database.to_grid(allpts.isel(point=[i for i, k in enumerate(keys) if roles[k] == "grid"]))
for f in database.failed_points(allpts):
    logging.warning("failed point %g rpm / %g bar: %s", f["speed_rpm"], f["p_inj_bar"], f["error"])
database.write(allpts, snakemake.output.points)
database.write(grid, snakemake.output.grid)
with open(snakemake.output.table, "w") as f:
    f.write(export.coefficient_table(grid))
