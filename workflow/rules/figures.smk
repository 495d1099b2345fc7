def mode_shape_inputs(wildcards):
    """The rotor file and its bearings' coefficient files: the mode shapes at the critical speeds."""
    if not ROTOR:
        return {}
    return {"rotor_file": repo_file(config["rotor"]["file"]),
            **{f"source_{b}": f for b, f in rotor_source_files().items()}}


rule paper_figures:
    """Counterparts of the paper's Figs 6-11 (fields, h_min/T vs speed, unbalance, stability, damping)."""
    input:
        unpack(paper_figure_inputs),
        unpack(mode_shape_inputs),
    output:
        report(directory(f"{RESULTS}/figures"), patterns=[f"{{name}}.{FMT}"],
               caption="../report/paper_figures.rst", category="4 Paper figures",
               labels={"figure": "{name}"}),
    params:
        field_speeds_rpm=config["figures"]["field_speeds_rpm"],
        p_inj_bar=[p / 100.0 for p in PRESSURES_KPA],
        probe_node=config["rotor"]["probe_node"],
        bearing_nodes=ROTOR_PARAMS["bearing_nodes"],
        reduced=ROTOR_PARAMS["reduced"],
        n_modes=ROTOR_PARAMS["n_modes"],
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

