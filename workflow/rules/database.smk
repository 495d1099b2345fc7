rule database:
    """Coefficient database over (speed, pressure) on the grid; all points (design, held-out) beside it."""
    input:
        point_files,
    output:
        grid=f"{RESULTS}/database/{{bearing}}.nc",
        points=f"{RESULTS}/database/{{bearing}}_points.nc",
        table=f"{RESULTS}/database/{{bearing}}_coefficients.csv",
    params:
        roles=point_roles(),
        settings=lambda wc: bearing_params(wc.bearing),
    log:
        f"{LOGS}/database/{{bearing}}.log",
    benchmark:
        f"{BENCH}/database/{{bearing}}.tsv"
    conda:
        "../envs/tpjb.yaml"
    script:
        "../scripts/database.py"
