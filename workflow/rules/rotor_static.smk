rule rotor_static:
    """Static load of each bearing: from the config's load_n, else from the rotor's static solution."""
    input:
        rotor=[repo_file(config["rotor"]["file"])] if ROTOR else [],
    output:
        f"{RESULTS}/rotor/static_loads.json",
    params:
        bearings={b: {"load_n": v["load_n"], "load_angle_deg": v["load_angle_deg"],
                      "rotor_nodes": v["rotor_nodes"]} for b, v in config["bearings"].items()},
    priority: PRIORITY_SETUP
    log:
        f"{LOGS}/rotor_static.log",
    benchmark:
        f"{BENCH}/rotor_static.tsv"
    conda:
        "../envs/tpjb.yaml"
    script:
        "../scripts/rotor_static.py"
