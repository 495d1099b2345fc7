# Active lubrication: scheduled injection pressure (from the surrogate) and closed-loop control
# (controller files) of the rotor on its bearings. See docs/active.md.


def active_schedule_inputs(wildcards):
    name = next(b for b in BEARINGS if config["bearings"][b]["rotor_nodes"])
    out = {"rotor": repo_file(config["rotor"]["file"]), "loads": f"{RESULTS}/rotor/static_loads.json",
           "bearing": repo_file(config["bearings"][name]["file"]),
           "modal": [f"{RESULTS}/modal/{name}.nc"] if config["solver"]["modes_per_pad"] > 1 else [],
           "influence": [f"{RESULTS}/thermal/{name}.nc"] if needs_thermal_influence(name) else []}
    out.update({f"surrogate_{b}": f"{RESULTS}/surrogate/{b}.nc" for b in BEARINGS
                if config["bearings"][b]["rotor_nodes"]})
    out["grid_points"] = list(schedule_grid_points().values())
    return out


def schedule_grid_points():
    """{"rpm/kPa": point file} of the schedule's bearing: where the optimum lies on one of these
    points, the direct check reads its file instead of solving it again (tpjb.stages.active)."""
    name = next(b for b in BEARINGS if config["bearings"][b]["rotor_nodes"])
    return {f"{s}/{p}": point_file(name, s, p) for (s, p) in sorted(POINTS)}


rule active_schedule:
    """Injection pressure against speed minimising the unbalance amplitude, film limits honoured."""
    input:
        unpack(active_schedule_inputs),
    output:
        nc=f"{RESULTS}/active/schedule.nc",
        fig=report(f"{RESULTS}/active/schedule.{FMT}", caption="../report/active.rst",
                   category="6 Active lubrication", labels={"study": "pressure schedule"}),
    params:
        bearing_nodes=ROTOR_PARAMS["bearing_nodes"],
        schedule=config["schedule"],
        pressures_bar=[k / 100.0 for k in PRESSURES_KPA],
        probe_node=config["rotor"]["probe_node"],
        settings=lambda wc: bearing_params(next(b for b in BEARINGS if config["bearings"][b]["rotor_nodes"])),
        grid_points=lambda wc: schedule_grid_points(),
    priority: PRIORITY_DATABASE
    log:
        f"{LOGS}/active/schedule.log",
    benchmark:
        f"{BENCH}/active/schedule.tsv"
    threads: 1
    conda:
        "../envs/tpjb.yaml"
    script:
        "../scripts/active_schedule.py"


def active_targets():
    if not ROTOR:
        return []
    out = [f"{RESULTS}/active/schedule.nc"]
    if config["active"]["controllers"]:
        out.append(f"{RESULTS}/active/closed_loop.nc")
    return out


rule active_closed_loop:
    """Closed-loop active lubrication: least log decrement, unbalance amplitude and Level I Q0, per
    controller file, against the fixed bias pressure."""
    input:
        rotor=repo_file(config["rotor"]["file"]) if ROTOR else [],
        controllers=[repo_file(f) for f in config["active"]["controllers"]],
    output:
        nc=f"{RESULTS}/active/closed_loop.nc",
        fig=report(f"{RESULTS}/active/closed_loop.{FMT}", caption="../report/active.rst",
                   category="6 Active lubrication", labels={"study": "closed loop"}),
    params:
        speeds=config["active"]["speeds_rpm"],
        mesh=config["solver"]["mesh"],
        cavitation=config["solver"]["cavitation"],
        case=config["schedule"]["case"],
        probe_node=config["rotor"]["probe_node"],
        nodes=config["onset"]["nodes"],
        q_grid=config["onset"]["cross_coupling_n_m"],
        n_modes=config["rotor"]["n_modes"],
    log:
        f"{LOGS}/active/closed_loop.log",
    benchmark:
        f"{BENCH}/active/closed_loop.tsv"
    threads: 1
    conda:
        "../envs/tpjb.yaml"
    script:
        "../scripts/active_closed_loop.py"
