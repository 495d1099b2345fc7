LITERATURE = sorted(Path(repo_file(config["validation"]["literature_dir"])).glob("*.csv"))


rule validation:
    """Every dataset in data/literature/ against tpjb: plots and error tables (CSV + markdown)."""
    input:
        datasets=[str(p) for p in LITERATURE],
        provenance=[str(p.with_suffix(".yaml")) for p in LITERATURE if p.with_suffix(".yaml").exists()],
    output:
        table=f"{RESULTS}/validation/summary.csv",
        markdown=f"{RESULTS}/validation/summary.md",
        figdir=directory(f"{RESULTS}/validation/figures"),
    params:
        solver=config["solver"],
        fmt=FMT,
    log:
        f"{LOGS}/validation.log",
    benchmark:
        f"{BENCH}/validation.tsv"
    conda:
        "../envs/tpjb.yaml"
    script:
        "../scripts/validation.py"
