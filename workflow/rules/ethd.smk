def bearing_film_walls(bearing):
    """The configured bearing file's ``thermal.film_walls`` (also recorded in its database)."""
    from tpjb.config import load_bearing

    return load_bearing(repo_file(config["bearings"][bearing]["file"])).thermal.film_walls


def needs_thermal_influence(bearing):
    """True where the bearing's ETHD points use the pad's thermal influence map: ETHD physics with
    the paper's thickness-averaged adiabatic film (``thermal.film_walls: adiabatic``)."""
    return config["solver"]["physics"] == "ethd" and bearing_film_walls(bearing) == "adiabatic"


rule start_states:
    """Isothermal continuation over all of a bearing's operating points (speed sweeps per injection
    pressure), one cheap job: every ETHD point then starts from its state on one branch."""
    input:
        bearing=lambda wc: repo_file(config["bearings"][wc.bearing]["file"]),
        loads=f"{RESULTS}/rotor/static_loads.json",
    output:
        f"{RESULTS}/start/{{bearing}}.json",
    params:
        settings=lambda wc: bearing_params(wc.bearing),
        points=lambda wc: sorted(POINTS),
    priority: PRIORITY_SETUP
    log:
        f"{LOGS}/start/{{bearing}}.log",
    benchmark:
        f"{BENCH}/start/{{bearing}}.tsv"
    threads: 1
    conda:
        "../envs/tpjb.yaml"
    script:
        "../scripts/start_states.py"


# grid.jobs: point — one job per point (clusters: the grid fans out point by point); grid.jobs:
# chain (the default) solves the same files in chains instead (workflow/rules/chains.smk).
if GRID_JOBS == "point":

    rule ethd_point:
        """One bearing solve (static equilibrium, THD/ETHD loop, coefficients) at one speed and pressure,
        started from the point's state of the isothermal continuation pass (rule start_states), in a
        job of its own (grid.jobs: point).

        A point that fails still writes its file (converged = 0, the error as an attribute), so the
        grid completes; finished points are never recomputed on resumption (the start states are an
        ``ancient`` input: a new continuation pass does not invalidate finished points).
        """
        input:
            start=lambda wc: ancient(f"{RESULTS}/start/{wc.bearing}.json"),
            bearing=lambda wc: repo_file(config["bearings"][wc.bearing]["file"]),
            loads=f"{RESULTS}/rotor/static_loads.json",
            # the pad basis only matters (and is only waited for) with flexible pads
            modal=lambda wc: [f"{RESULTS}/modal/{wc.bearing}.nc"] if config["solver"]["modes_per_pad"] > 1 else [],
            # ETHD with the paper's adiabatic film: the pad's thermal influence map spares every point
            # the elastic factorisation (the cross-film and conductive models solve their own pads)
            influence=lambda wc: [f"{RESULTS}/thermal/{wc.bearing}.nc"] if needs_thermal_influence(wc.bearing) else [],
        output:
            f"{RESULTS}/ethd/{{bearing}}/rpm~{{rpm}}/pinj~{{kpa}}.nc",
        params:
            settings=lambda wc: bearing_params(wc.bearing),
            speed_rpm=lambda wc: float(wc.rpm),
            p_inj_bar=lambda wc: int(wc.kpa) / 100.0,
            force_failure=lambda wc: (int(wc.rpm), int(wc.kpa)) in FAIL_POINTS,
        log:
            f"{LOGS}/ethd/{{bearing}}/rpm~{{rpm}}/pinj~{{kpa}}.log",
        benchmark:
            f"{BENCH}/ethd/{{bearing}}/rpm~{{rpm}}/pinj~{{kpa}}.tsv"
        threads: 1
        resources:
            mem_mb=config["resources"]["ethd_point_mem_mb"],
            runtime=config["resources"]["ethd_point_runtime_min"],
        conda:
            "../envs/tpjb.yaml"
        script:
            "../scripts/ethd_point.py"
