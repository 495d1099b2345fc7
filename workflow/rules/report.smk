rule report:
    """results/report.md: every figure and table linked, with a short reading of each."""
    input:
        databases=expand(f"{RESULTS}/database/{{bearing}}.nc", bearing=BEARINGS),
        validations=expand(f"{RESULTS}/surrogate/{{bearing}}_validation.csv", bearing=BEARINGS),
        figures=f"{RESULTS}/figures",
        literature=f"{RESULTS}/validation/summary.md",
        rotor=rotor_targets(),
        passive=passive_targets() + rotor_extra_targets(),
        active=active_targets(),
        loads=f"{RESULTS}/rotor/static_loads.json",
    output:
        f"{RESULTS}/report.md",
    params:
        config=config,
        results=lambda wildcards, output: str(Path(output[0]).parent),
    log:
        f"{LOGS}/report.log",
    benchmark:
        f"{BENCH}/report.tsv"
    conda:
        "../envs/tpjb.yaml"
    script:
        "../scripts/report.py"
