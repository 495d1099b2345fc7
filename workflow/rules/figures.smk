rule paper_figures:
    """Counterparts of the paper's Figs 6-11 (fields, h_min/T vs speed, unbalance, stability, damping)."""
    input:
        unpack(paper_figure_inputs),
        # the mode-shape figures (rule rotor_mode_shapes) are built with the paper figures
        shapes=[f"{RESULTS}/rotor/mode_shapes_pinj~{p}.{FMT}" for p in PRESSURES_KPA] if ROTOR else [],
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


rule rotor_mode_shapes:
    """The rotor's mode shapes at the critical speeds of the Campbell diagram, at one pressure."""
    input:
        unpack(rotor_inputs),
        campbell=f"{RESULTS}/rotor/campbell_pinj~{{kpa}}.nc",
    output:
        report(f"{RESULTS}/rotor/mode_shapes_pinj~{{kpa}}.{FMT}", caption="../report/mode_shapes.rst",
               category="3 Rotor", subcategory="mode shapes",
               labels={"study": "mode shapes", "P_inj [kPa]": "{kpa}"}),
    params:
        **ROTOR_PARAMS,
        p_inj_bar=lambda wc: int(wc.kpa) / 100.0,
    log:
        f"{LOGS}/rotor/mode_shapes_pinj~{{kpa}}.log",
    benchmark:
        f"{BENCH}/rotor/mode_shapes_pinj~{{kpa}}.tsv"
    conda:
        "../envs/tpjb.yaml"
    script:
        "../scripts/rotor_mode_shapes.py"
