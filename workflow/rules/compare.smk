# ----------------------------------------------------------------------------------------------
# Another film wall model on the grid (grid.compare_film_walls, ETHD only): the same bearing with,
# by default, the paper's thickness-averaged adiabatic film, solved on the grid's speeds and
# pressures into database/{bearing}_{model}.nc, so that Fig. 8's counterpart draws both models.
# The pad basis and the isothermal start states are the configured bearing's (they do not depend
# on the film's walls); the averaged adiabatic film gets its own thermal influence map.

COMPARE_WALLS = config["grid"].get("compare_film_walls") if config["solver"]["physics"] == "ethd" else None


def compare_file(bearing):
    return f"{RESULTS}/compare/{bearing}.yaml"


def compare_point_file(bearing, rpm, kpa_):
    return f"{RESULTS}/compare/ethd/{bearing}/rpm~{rpm}/pinj~{kpa_}.nc"


def compare_point_files(wildcards):
    return [compare_point_file(wildcards.bearing, s, p) for s in grid_speeds() for p in PRESSURES_KPA]


def compare_params(name):
    return {**bearing_params(name), "bearing_file": compare_file(name)}


def compare_database(bearing):
    """The comparison model's database of ``bearing``, or None when grid.compare_film_walls is off."""
    return f"{RESULTS}/database/{bearing}_{COMPARE_WALLS}.nc" if COMPARE_WALLS else None


rule compare_bearing:
    """The bearing file with the comparison film wall model."""
    input:
        bearing=lambda wc: repo_file(config["bearings"][wc.bearing]["file"]),
    output:
        f"{RESULTS}/compare/{{bearing}}.yaml",
    params:
        film_walls=COMPARE_WALLS,
    priority: PRIORITY_SETUP + 10      # the head of the longest path (its map, then its 40 bar chain)
    log:
        f"{LOGS}/compare/{{bearing}}.log",
    localrule: True
    conda:
        "../envs/tpjb.yaml"
    script:
        "../scripts/film_walls_bearing.py"


use rule thermal_influence as compare_thermal_influence with:
    input:
        bearing=f"{RESULTS}/compare/{{bearing}}.yaml",
    priority: PRIORITY_SETUP + 10
    output:
        f"{RESULTS}/compare/thermal/{{bearing}}.nc",
    log:
        f"{LOGS}/compare/thermal/{{bearing}}.log",
    benchmark:
        f"{BENCH}/compare/thermal/{{bearing}}.tsv"


if GRID_JOBS == "point":

    use rule ethd_point as compare_point with:
        input:
            start=lambda wc: ancient(f"{RESULTS}/start/{wc.bearing}.json"),
            bearing=f"{RESULTS}/compare/{{bearing}}.yaml",
            loads=f"{RESULTS}/rotor/static_loads.json",
            modal=lambda wc: [f"{RESULTS}/modal/{wc.bearing}.nc"] if config["solver"]["modes_per_pad"] > 1 else [],
            influence=lambda wc: [f"{RESULTS}/compare/thermal/{wc.bearing}.nc"] if COMPARE_WALLS == "adiabatic" else [],
        output:
            f"{RESULTS}/compare/ethd/{{bearing}}/rpm~{{rpm}}/pinj~{{kpa}}.nc",
        params:
            settings=lambda wc: compare_params(wc.bearing),
            speed_rpm=lambda wc: float(wc.rpm),
            p_inj_bar=lambda wc: int(wc.kpa) / 100.0,
            force_failure=False,
        log:
            f"{LOGS}/compare/ethd/{{bearing}}/rpm~{{rpm}}/pinj~{{kpa}}.log",
        benchmark:
            f"{BENCH}/compare/ethd/{{bearing}}/rpm~{{rpm}}/pinj~{{kpa}}.tsv"


if COMPARE_WALLS:

    use rule database as database_compare with:
        input:
            compare_point_files,
        output:
            grid=update(f"{RESULTS}/database/{{bearing}}_{COMPARE_WALLS}.nc"),
            points=update(f"{RESULTS}/database/{{bearing}}_{COMPARE_WALLS}_points.nc"),
            table=update(f"{RESULTS}/database/{{bearing}}_{COMPARE_WALLS}_coefficients.csv"),
        params:
            roles={f"{s}/{p}": "grid" for s in grid_speeds() for p in PRESSURES_KPA},
            settings=lambda wc: compare_params(wc.bearing),
            extra_attrs={"bearing_case": f"film_walls {COMPARE_WALLS}", "film_walls": COMPARE_WALLS},
        priority: 0
        log:
            f"{LOGS}/database/{{bearing}}_{COMPARE_WALLS}.log",
        benchmark:
            f"{BENCH}/database/{{bearing}}_{COMPARE_WALLS}.tsv"
