rule surrogate:
    """Gaussian-process surrogate trained on grid + design points, checked on the held-out points."""
    input:
        f"{RESULTS}/database/{{bearing}}_points.nc",
    output:
        model=f"{RESULTS}/surrogate/{{bearing}}.nc",
        validation=report(f"{RESULTS}/surrogate/{{bearing}}_validation.csv",
                          caption="../report/surrogate_validation.rst", category="2 Surrogate",
                          labels={"bearing": "{bearing}", "table": "held-out errors"}),
    params:
        outputs=config["surrogate"]["outputs"],
        n_restarts=config["surrogate"]["n_restarts"],
        seed=config["surrogate"]["seed"],
    priority: PRIORITY_DATABASE
    log:
        f"{LOGS}/surrogate/{{bearing}}.log",
    benchmark:
        f"{BENCH}/surrogate/{{bearing}}.tsv"
    conda:
        "../envs/tpjb.yaml"
    script:
        "../scripts/surrogate.py"
