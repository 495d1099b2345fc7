# Rotor studies on the bearings' coefficients: one job per injection pressure {kpa} (and the passive
# baseline) writes its Campbell diagram, stability map and unbalance response.


def case_outputs(case):
    """The three studies' files of one bearing case (``pinj~{kpa}`` or ``passive``), NetCDF and figure."""
    caption = "../report/rotor.rst" if case != "passive" else "../report/rotor_cases.rst"
    label = "{kpa}" if case != "passive" else "no holes"
    out = {}
    for kind, sub in (("campbell", "Campbell diagram"), ("stability", "stability map"),
                      ("unbalance", "unbalance response")):
        out[f"{kind}_nc"] = f"{RESULTS}/rotor/{kind}_{case}.nc"
        out[f"{kind}_fig"] = report(f"{RESULTS}/rotor/{kind}_{case}.{FMT}", caption=caption,
                                    category="3 Rotor", subcategory=sub,
                                    labels={"study": sub, "P_inj [kPa]": label})
    return out


CASE_STUDY_PARAMS = {
    "campbell_speeds": config["rotor"]["campbell_speeds_rpm"],
    "unbalance_speeds": config["rotor"]["unbalance_speeds_rpm"],
    "cases": config["rotor"]["unbalance_cases"],
    "probe_node": config["rotor"]["probe_node"],
}


rule rotor_case_studies:
    """One bearing case's Campbell diagram (damped natural frequencies and log decrements against
    speed), stability map (least log decrement, onset speed) and synchronous unbalance response at the
    probe node for each unbalance case with the API 617 figures: one process, the Campbell diagram and
    the stability map from the same eigenproblems."""
    input:
        unpack(rotor_inputs),
    output:
        **case_outputs("pinj~{kpa}"),
    params:
        **ROTOR_PARAMS,
        **CASE_STUDY_PARAMS,
        p_inj_bar=lambda wc: int(wc.kpa) / 100.0,
    log:
        f"{LOGS}/rotor/case_studies_pinj~{{kpa}}.log",
    benchmark:
        f"{BENCH}/rotor/case_studies_pinj~{{kpa}}.tsv"
    conda:
        "../envs/tpjb.yaml"
    script:
        "../scripts/rotor_case_studies.py"


# The same studies on the passive baseline (the bearing without holes, grid.passive): always from the
# passive database (no surrogate is trained on it), at its one pressure column (0 bar, no holes).


def rotor_inputs_passive(wildcards):
    return {"rotor": repo_file(config["rotor"]["file"]), "loads": f"{RESULTS}/rotor/static_loads.json",
            **{b: f"{RESULTS}/database/{b}_passive.nc" for b in BEARINGS if config["bearings"][b]["rotor_nodes"]}}


PASSIVE_ROTOR_PARAMS = {**ROTOR_PARAMS, "coefficients": "database (passive)", "p_inj_bar": 0.0, "case": "passive"}


use rule rotor_case_studies as rotor_case_studies_passive with:
    input:
        unpack(rotor_inputs_passive),
    output:
        **case_outputs("passive"),
    params:
        **PASSIVE_ROTOR_PARAMS,
        **CASE_STUDY_PARAMS,
    log:
        f"{LOGS}/rotor/case_studies_passive.log",
    benchmark:
        f"{BENCH}/rotor/case_studies_passive.tsv"


def rotor_passive_targets():
    if not (ROTOR and PASSIVE_GRID):
        return []
    return [f"{RESULTS}/rotor/{k}_passive.nc" for k in ("campbell", "stability", "unbalance")]


def rotor_extra_targets():
    """The rotor outputs beyond the per-pressure studies: passive baseline, onset map."""
    if not ROTOR:
        return []
    out = [f"{RESULTS}/rotor/onset_map.nc", f"{RESULTS}/rotor/unbalance_cases.{FMT}",
           f"{RESULTS}/rotor/stability_cases.{FMT}"]
    if PASSIVE_GRID:
        out += [f"{RESULTS}/rotor/modes_compared.nc"]
        if config["sensitivity"]["enabled"]:
            out.append(f"{RESULTS}/rotor/sensitivity.nc")
    return rotor_passive_targets() + out


def rotor_onset_inputs(wildcards):
    out = rotor_inputs(wildcards)
    if PASSIVE_GRID:
        out.update({f"passive_{b}": f for b, f in rotor_inputs_passive(wildcards).items()
                    if b not in ("rotor", "loads")})
    return out


rule rotor_onset:
    """Onset map: instability onset speed against the cross-coupling at the impellers, every case."""
    input:
        unpack(rotor_onset_inputs),
    output:
        nc=f"{RESULTS}/rotor/onset_map.nc",
        fig=report(f"{RESULTS}/rotor/onset_map.{FMT}", caption="../report/rotor_cases.rst",
                   category="3 Rotor", subcategory="onset map", labels={"study": "onset map"}),
    params:
        **ROTOR_PARAMS,
        onset=config["onset"],
        passive=PASSIVE_GRID,
        pressures_bar=[k / 100.0 for k in PRESSURES_KPA],
    log:
        f"{LOGS}/rotor/onset_map.log",
    benchmark:
        f"{BENCH}/rotor/onset_map.tsv"
    conda:
        "../envs/tpjb.yaml"
    script:
        "../scripts/rotor_onset.py"


rule rotor_modes_compared:
    """Fig. 11 as physical modes: damping ratio of the mode approaching instability and of the mode the
    unbalance excites, identified by shape against the passive baseline, for every case."""
    input:
        unpack(rotor_onset_inputs),
        onset=f"{RESULTS}/rotor/onset_map.nc",
    output:
        nc=f"{RESULTS}/rotor/modes_compared.nc",
        fig=report(f"{RESULTS}/rotor/modes_compared.{FMT}", caption="../report/rotor_cases.rst",
                   category="3 Rotor", subcategory="modes compared", labels={"study": "modes compared"}),
    params:
        **ROTOR_PARAMS,
        passive=PASSIVE_GRID,
        pressures_bar=[k / 100.0 for k in PRESSURES_KPA],
        nodes=config["onset"]["nodes"],
        case=config["schedule"]["case"],
        speeds=config["rotor"]["campbell_speeds_rpm"],
    log:
        f"{LOGS}/rotor/modes_compared.log",
    benchmark:
        f"{BENCH}/rotor/modes_compared.tsv"
    conda:
        "../envs/tpjb.yaml"
    script:
        "../scripts/rotor_modes_compared.py"


rule rotor_sensitivity:
    """Do the rotor conclusions hold for the assumed rotor's plausible variants (diameters, inertias, span)?"""
    input:
        unpack(rotor_onset_inputs),
    output:
        nc=f"{RESULTS}/rotor/sensitivity.nc",
    params:
        **ROTOR_PARAMS,
        pressures_bar=[k / 100.0 for k in PRESSURES_KPA],
        nodes=config["onset"]["nodes"],
        q_grid=config["onset"]["cross_coupling_n_m"],
        case=config["schedule"]["case"],
        probe_node=config["rotor"]["probe_node"],
        speeds=config["sensitivity"]["unbalance_speeds_rpm"],
    log:
        f"{LOGS}/rotor/sensitivity.log",
    benchmark:
        f"{BENCH}/rotor/sensitivity.tsv"
    conda:
        "../envs/tpjb.yaml"
    script:
        "../scripts/rotor_sensitivity.py"


rule rotor_case_figures:
    """Figs 9 and 10 with the passive baseline beside 0 bar (open holes) and each pressure."""
    input:
        rotor=repo_file(config["rotor"]["file"]) if ROTOR else [],
        unbalance=[f"{RESULTS}/rotor/unbalance_passive.nc"] * PASSIVE_GRID
        + [f"{RESULTS}/rotor/unbalance_pinj~{p}.nc" for p in PRESSURES_KPA],
        stability=[f"{RESULTS}/rotor/stability_passive.nc"] * PASSIVE_GRID
        + [f"{RESULTS}/rotor/stability_pinj~{p}.nc" for p in PRESSURES_KPA],
    output:
        unbalance=report(f"{RESULTS}/rotor/unbalance_cases.{FMT}", caption="../report/rotor_cases.rst",
                         category="3 Rotor", subcategory="unbalance, all cases", labels={"study": "unbalance, all cases"}),
        stability=report(f"{RESULTS}/rotor/stability_cases.{FMT}", caption="../report/rotor_cases.rst",
                         category="3 Rotor", subcategory="stability, all cases", labels={"study": "stability, all cases"}),
    log:
        f"{LOGS}/rotor/case_figures.log",
    localrule: True
    conda:
        "../envs/tpjb.yaml"
    script:
        "../scripts/rotor_case_figures.py"
