import os as _os
import re

from snakemake.logging import logger as _logger


def drop_unusable_points():
    """Before any job is planned: every existing point file of every bearing that cannot be used
    (truncated, empty, not NetCDF, not a point file) is named, removed and so recomputed. Its
    bearing's database, points file and CSV are kept but marked out of date (modification time
    set back), so that the database job reruns (and asks for the point again) without losing the
    last good files before a new one is written."""
    from tpjb.database import unreadable_reason

    for bearing in BEARINGS:
        dropped = False
        for s, p in sorted(POINTS):
            f = point_file(bearing, s, p)
            if not _os.path.exists(f):
                continue
            why = unreadable_reason(f)
            if why is not None:
                _logger.warning(f"point file {f}: {why}; removed, it will be recomputed")
                _os.remove(f)
                dropped = True
        if dropped:
            for out in (f"{RESULTS}/database/{bearing}.nc", f"{RESULTS}/database/{bearing}_points.nc",
                        f"{RESULTS}/database/{bearing}_coefficients.csv"):
                if _os.path.exists(out):
                    _os.utime(out, (0, 0))


drop_unusable_points()


rule database:
    """Coefficient database over (speed, pressure) on the grid; all points (design, held-out) beside it.

    Outputs flagged ``update``: Snakemake keeps the previous files while the job runs and puts them
    back if it fails, so the last good database survives until a new one is written.
    """
    input:
        point_files,
    # the configured bearings only: {bearing}_passive.nc is the passive baseline's (database_passive)
    wildcard_constraints:
        bearing="|".join(re.escape(b) for b in BEARINGS),
    output:
        grid=update(f"{RESULTS}/database/{{bearing}}.nc"),
        points=update(f"{RESULTS}/database/{{bearing}}_points.nc"),
        table=report(update(f"{RESULTS}/database/{{bearing}}_coefficients.csv"),
                     caption="../report/database_table.rst", category="1 Bearing database",
                     labels={"bearing": "{bearing}", "table": "coefficients"}),
    params:
        roles=point_roles(),
        settings=lambda wc: bearing_params(wc.bearing),
        extra_attrs=lambda wc: {"film_walls": bearing_film_walls(wc.bearing)},
    priority: PRIORITY_DATABASE
    log:
        f"{LOGS}/database/{{bearing}}.log",
    benchmark:
        f"{BENCH}/database/{{bearing}}.tsv"
    conda:
        "../envs/tpjb.yaml"
    script:
        "../scripts/database.py"


# ----------------------------------------------------------------------------------------------
# The passive baseline (grid.passive): the bearing without injection holes, on the grid's speeds,
# with the same physics, solved by the same rules as the bearing itself (docs/pipeline.md).

PASSIVE_GRID = bool(config["grid"].get("passive", True))


def passive_file(bearing):
    return f"{RESULTS}/passive/{bearing}.yaml"


def passive_point_file(bearing, rpm):
    return f"{RESULTS}/passive/ethd/{bearing}/rpm~{rpm}/pinj~0.nc"


def passive_point_files(wildcards):
    return [passive_point_file(wildcards.bearing, s) for s in grid_speeds()]


def passive_params(name):
    return {**bearing_params(name), "bearing_file": passive_file(name)}


def drop_unusable_passive_points():
    """As drop_unusable_points, for the passive baseline's point files."""
    from tpjb.database import unreadable_reason

    for bearing in BEARINGS:
        for s in grid_speeds():
            f = passive_point_file(bearing, s)
            if _os.path.exists(f) and unreadable_reason(f) is not None:
                _logger.warning(f"point file {f}: {unreadable_reason(f)}; removed, it will be recomputed")
                _os.remove(f)
                out = f"{RESULTS}/database/{bearing}_passive.nc"
                if _os.path.exists(out):
                    _os.utime(out, (0, 0))


if PASSIVE_GRID:
    drop_unusable_passive_points()


rule passive_bearing:
    """The bearing file without its injection block: the conventional bearing of the same geometry."""
    input:
        bearing=lambda wc: repo_file(config["bearings"][wc.bearing]["file"]),
    output:
        f"{RESULTS}/passive/{{bearing}}.yaml",
    priority: PRIORITY_PASSIVE_SETUP
    log:
        f"{LOGS}/passive/{{bearing}}.log",
    localrule: True
    conda:
        "../envs/tpjb.yaml"
    script:
        "../scripts/passive_bearing.py"


use rule mesh as passive_mesh with:
    input:
        bearing=f"{RESULTS}/passive/{{bearing}}.yaml",
    output:
        f"{RESULTS}/passive/mesh/{{bearing}}.nc",
    priority: PRIORITY_PASSIVE_SETUP
    log:
        f"{LOGS}/passive/mesh/{{bearing}}.log",
    benchmark:
        f"{BENCH}/passive/mesh/{{bearing}}.tsv"


use rule modal_basis as passive_modal_basis with:
    input:
        bearing=f"{RESULTS}/passive/{{bearing}}.yaml",
        mesh=f"{RESULTS}/passive/mesh/{{bearing}}.nc",
    output:
        f"{RESULTS}/passive/modal/{{bearing}}.nc",
    priority: PRIORITY_PASSIVE_SETUP
    log:
        f"{LOGS}/passive/modal/{{bearing}}.log",
    benchmark:
        f"{BENCH}/passive/modal/{{bearing}}.tsv"


use rule thermal_influence as passive_thermal_influence with:
    input:
        bearing=f"{RESULTS}/passive/{{bearing}}.yaml",
    output:
        f"{RESULTS}/passive/thermal/{{bearing}}.nc",
    priority: PRIORITY_PASSIVE_SETUP
    log:
        f"{LOGS}/passive/thermal/{{bearing}}.log",
    benchmark:
        f"{BENCH}/passive/thermal/{{bearing}}.tsv"


use rule start_states as passive_start_states with:
    input:
        bearing=f"{RESULTS}/passive/{{bearing}}.yaml",
        loads=f"{RESULTS}/rotor/static_loads.json",
    output:
        f"{RESULTS}/passive/start/{{bearing}}.json",
    params:
        settings=lambda wc: passive_params(wc.bearing),
        points=[(s, 0) for s in grid_speeds()],
    priority: PRIORITY_PASSIVE_SETUP
    log:
        f"{LOGS}/passive/start/{{bearing}}.log",
    benchmark:
        f"{BENCH}/passive/start/{{bearing}}.tsv"


if GRID_JOBS == "point":

    use rule ethd_point as passive_point with:
        input:
            start=lambda wc: ancient(f"{RESULTS}/passive/start/{wc.bearing}.json"),
            bearing=f"{RESULTS}/passive/{{bearing}}.yaml",
            loads=f"{RESULTS}/rotor/static_loads.json",
            modal=lambda wc: [f"{RESULTS}/passive/modal/{wc.bearing}.nc"] if config["solver"]["modes_per_pad"] > 1 else [],
            influence=lambda wc: ([f"{RESULTS}/passive/thermal/{wc.bearing}.nc"]
                                  if needs_thermal_influence(wc.bearing) else []),
        output:
            f"{RESULTS}/passive/ethd/{{bearing}}/rpm~{{rpm}}/pinj~{{kpa}}.nc",
        params:
            settings=lambda wc: passive_params(wc.bearing),
            speed_rpm=lambda wc: float(wc.rpm),
            p_inj_bar=0.0,
            force_failure=False,
        log:
            f"{LOGS}/passive/ethd/{{bearing}}/rpm~{{rpm}}/pinj~{{kpa}}.log",
        benchmark:
            f"{BENCH}/passive/ethd/{{bearing}}/rpm~{{rpm}}/pinj~{{kpa}}.tsv"


use rule database as database_passive with:
    input:
        passive_point_files,
    output:
        grid=update(f"{RESULTS}/database/{{bearing}}_passive.nc"),
        points=update(f"{RESULTS}/database/{{bearing}}_passive_points.nc"),
        table=report(update(f"{RESULTS}/database/{{bearing}}_passive_coefficients.csv"),
                     caption="../report/database_table.rst", category="1 Bearing database",
                     labels={"bearing": "{bearing} (no holes)", "table": "coefficients"}),
    params:
        roles={f"{s}/0": "grid" for s in grid_speeds()},
        settings=lambda wc: passive_params(wc.bearing),
        extra_attrs={"bearing_case": "passive", "injection": "none (the bearing without holes)"},
    priority: 0
    log:
        f"{LOGS}/database/{{bearing}}_passive.log",
    benchmark:
        f"{BENCH}/database/{{bearing}}_passive.tsv"


def passive_targets():
    if not PASSIVE_GRID:
        return []
    return [f"{RESULTS}/database/{b}_passive.nc" for b in BEARINGS]
