# Rotor studies on the bearings' coefficients, one job per injection pressure {kpa}.


rule rotor_campbell:
    """Damped natural frequencies and log decrements against speed (Campbell diagram)."""
    input:
        unpack(rotor_inputs),
    output:
        nc=f"{RESULTS}/rotor/campbell_pinj~{{kpa}}.nc",
        fig=f"{RESULTS}/rotor/campbell_pinj~{{kpa}}.{FMT}",
    params:
        **ROTOR_PARAMS,
        p_inj_bar=lambda wc: int(wc.kpa) / 100.0,
        speeds=config["rotor"]["campbell_speeds_rpm"],
    log:
        f"{LOGS}/rotor/campbell_pinj~{{kpa}}.log",
    benchmark:
        f"{BENCH}/rotor/campbell_pinj~{{kpa}}.tsv"
    conda:
        "../envs/tpjb.yaml"
    script:
        "../scripts/rotor_campbell.py"


rule rotor_stability:
    """Least log decrement against speed and the instability onset speed."""
    input:
        unpack(rotor_inputs),
    output:
        nc=f"{RESULTS}/rotor/stability_pinj~{{kpa}}.nc",
        fig=f"{RESULTS}/rotor/stability_pinj~{{kpa}}.{FMT}",
    params:
        **ROTOR_PARAMS,
        p_inj_bar=lambda wc: int(wc.kpa) / 100.0,
        speeds=config["rotor"]["campbell_speeds_rpm"],
    log:
        f"{LOGS}/rotor/stability_pinj~{{kpa}}.log",
    benchmark:
        f"{BENCH}/rotor/stability_pinj~{{kpa}}.tsv"
    conda:
        "../envs/tpjb.yaml"
    script:
        "../scripts/rotor_stability.py"


rule rotor_unbalance:
    """Synchronous unbalance response at the probe node for each unbalance case, with API 617 figures."""
    input:
        unpack(rotor_inputs),
    output:
        nc=f"{RESULTS}/rotor/unbalance_pinj~{{kpa}}.nc",
        fig=f"{RESULTS}/rotor/unbalance_pinj~{{kpa}}.{FMT}",
    params:
        **ROTOR_PARAMS,
        p_inj_bar=lambda wc: int(wc.kpa) / 100.0,
        speeds=config["rotor"]["unbalance_speeds_rpm"],
        cases=config["rotor"]["unbalance_cases"],
        probe_node=config["rotor"]["probe_node"],
    log:
        f"{LOGS}/rotor/unbalance_pinj~{{kpa}}.log",
    benchmark:
        f"{BENCH}/rotor/unbalance_pinj~{{kpa}}.tsv"
    conda:
        "../envs/tpjb.yaml"
    script:
        "../scripts/rotor_unbalance.py"
