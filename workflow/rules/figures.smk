rule paper_figures:
    """Counterparts of the paper's Figs 6-11 (fields, h_min/T vs speed, unbalance, stability, damping)."""
    input:
        unpack(paper_figure_inputs),
    output:
        report(directory(f"{RESULTS}/figures"), patterns=[f"{{name}}.{FMT}"],
               caption="../report/paper_figures.rst", category="4 Paper figures",
               labels={"figure": "{name}"}),
    params:
        field_speeds_rpm=config["figures"]["field_speeds_rpm"],
        p_inj_bar=[p / 100.0 for p in PRESSURES_KPA],
        probe_node=config["rotor"]["probe_node"],
        fmt=FMT,
        dpi=config["figures"]["dpi"],
    log:
        f"{LOGS}/paper_figures.log",
    benchmark:
        f"{BENCH}/paper_figures.tsv"
    conda:
        "../envs/tpjb.yaml"
    script:
        "../scripts/paper_figures.py"
