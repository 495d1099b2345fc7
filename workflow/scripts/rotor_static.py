"""rotor_static: the static load of each bearing database (config load_n, else the rotor statics)."""

from tpjb.pipeline_job import start_job

snakemake = globals()["snakemake"]  # injected by the script: directive
log = start_job(snakemake, "rotor_static", threads=False)

from tpjb.io.atomic import write_json_atomic  # noqa: E402

bearings = snakemake.params.bearings
need_rotor = [b for b, v in bearings.items() if v["load_n"] is None]
node_loads = {}
if need_rotor:
    if not snakemake.input.rotor:
        raise ValueError(f"bearings.{need_rotor[0]}.load_n is null but no rotor.file is configured: "
                         "give load_n or a rotor file")
    from tpjb.config.rotor import load_rotor
    from tpjb.rotor import bearing_reactions

    rf = load_rotor(snakemake.input.rotor[0])
    nodes = sorted({b.node for b in rf.bearings if b.kind == "bearing"})
    st = bearing_reactions(rf.rotor, nodes)
    node_loads = dict(zip(st.nodes, [float(v) for v in st.loads_n], strict=True))
    log.info("rotor %s: weight %.1f N, bearing loads %s", rf.name, st.weight_n, node_loads)

out = {}
for name, v in bearings.items():
    if v["load_n"] is not None:
        load = float(v["load_n"])
        log.info("%s: load %.1f N from the config", name, load)
    else:
        if not v["rotor_nodes"]:
            raise ValueError(f"bearings.{name}.load_n is null and bearings.{name}.rotor_nodes is empty")
        loads = [node_loads[n] for n in v["rotor_nodes"]]
        load = sum(loads) / len(loads)
        if max(loads) - min(loads) > 0.05 * abs(load):
            log.warning("%s serves nodes %s with loads %s N: the database uses their mean %.1f N",
                        name, v["rotor_nodes"], loads, load)
        log.info("%s: load %.1f N from the rotor statics (nodes %s)", name, load, v["rotor_nodes"])
    out[name] = {"load_n": load, "load_angle_deg": float(v["load_angle_deg"]),
                 "rotor_nodes": v["rotor_nodes"], "node_loads_n": {str(n): node_loads.get(n) for n in
                                                                   v["rotor_nodes"]}}
write_json_atomic(snakemake.output[0], out, indent=2, sort_keys=True)
