LITERATURE = sorted(Path(repo_file(config["validation"]["literature_dir"])).glob("*.csv"))


rule validation:
    """Every dataset in data/literature/ against tpjb: plots and error tables (CSV + markdown)."""
    input:
        datasets=[str(p) for p in LITERATURE],
        provenance=[str(p.with_suffix(".yaml")) for p in LITERATURE if p.with_suffix(".yaml").exists()],
    output:
        table=report(f"{RESULTS}/validation/summary.csv", caption="../report/validation_table.rst",
                     category="5 Validation", subcategory="Summary", labels={"table": "summary"}),
        markdown=f"{RESULTS}/validation/summary.md",
        figdir=report(directory(f"{RESULTS}/validation/figures"), patterns=[f"{{name}}.{FMT}"],
                      caption="../report/validation_figures.rst", category="5 Validation",
                      subcategory="Datasets", labels={"dataset": "{name}"}),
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
