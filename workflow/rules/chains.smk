# ----------------------------------------------------------------------------------------------
# The grid as continuation chains (grid.jobs: chain, the default): one job per bearing variant
# (the configured bearing, its passive baseline, the comparison film model) and grid injection
# pressure solves the chain's speeds from the fastest down, each point from its neighbour's
# converged state, then the design and held-out points nearest its pressure
# (tpjb.database.chain). It writes the same point files as the point jobs of grid.jobs: point
# (rule ethd_point and its copies), which are defined instead of these rules in that mode.
# Finished points are also kept in {RESULTS}/store/points, keyed by a fingerprint of their
# settings, so that a killed or failed chain job does not solve them again (docs/pipeline.md).

STORE = f"{RESULTS}/store/points"


def chain_variants():
    """{variant: its points, files and inputs}: "ethd" (the configured bearings), "passive" and
    "compare" where the config asks for them."""
    modal = config["solver"]["modes_per_pad"] > 1
    out = {"ethd": dict(
        root=f"{RESULTS}/ethd", points=sorted(POINTS), chains=PRESSURES_KPA, fail=FAIL_POINTS,
        bearing=lambda wc: repo_file(config["bearings"][wc.bearing]["file"]),
        start=lambda wc: ancient(f"{RESULTS}/start/{wc.bearing}.json"),
        modal=lambda wc: [f"{RESULTS}/modal/{wc.bearing}.nc"] if modal else [],
        influence=lambda wc: [f"{RESULTS}/thermal/{wc.bearing}.nc"] if needs_thermal_influence(wc.bearing) else [],
        settings=bearing_params)}
    if PASSIVE_GRID:
        out["passive"] = dict(
            root=f"{RESULTS}/passive/ethd", points=[(s, 0) for s in grid_speeds()], chains=[0], fail=set(),
            bearing=lambda wc: passive_file(wc.bearing),
            start=lambda wc: ancient(f"{RESULTS}/passive/start/{wc.bearing}.json"),
            modal=lambda wc: [f"{RESULTS}/passive/modal/{wc.bearing}.nc"] if modal else [],
            influence=lambda wc: ([f"{RESULTS}/passive/thermal/{wc.bearing}.nc"]
                                  if needs_thermal_influence(wc.bearing) else []),
            settings=passive_params)
    if COMPARE_WALLS:
        out["compare"] = dict(
            root=f"{RESULTS}/compare/ethd", points=[(s, p) for s in grid_speeds() for p in PRESSURES_KPA],
            chains=PRESSURES_KPA, fail=set(),
            bearing=lambda wc: compare_file(wc.bearing),
            start=lambda wc: ancient(f"{RESULTS}/start/{wc.bearing}.json"),
            modal=lambda wc: [f"{RESULTS}/modal/{wc.bearing}.nc"] if modal else [],
            influence=lambda wc: [f"{RESULTS}/compare/thermal/{wc.bearing}.nc"] if COMPARE_WALLS == "adiabatic" else [],
            settings=compare_params)
    return out


def chain_point_rows(variant, chain):
    """A chain's points in solve order as [rpm, kPa, on_chain, force_failure, file pattern]."""
    v = chain_variants()[variant]
    return [[s, p, on, (s, p) in v["fail"], f"{v['root']}/{{bearing}}/rpm~{s}/pinj~{p}.nc"]
            for s, p, on in plan_chains(v["points"], v["chains"])[chain]]


def chain_params(variant, chain):
    """The params of a chain job: its points with the bearing's files, and the bearing's settings."""
    rows = chain_point_rows(variant, chain)
    settings = chain_variants()[variant]["settings"]
    return {"points": lambda wc: [[*r[:4], r[4].format(bearing=wc.bearing)] for r in rows],
            "settings": lambda wc: settings(wc.bearing)}


def chain_priority(variant, chain):
    """Longest first (common.smk, PRIORITY_*): the comparison film model's chain at the highest
    injection pressure before all (the averaged adiabatic film's stagnation points take tens of
    iterations there: the run's longest job, which then runs beside the rest), then the configured
    bearing's chains by their number of points (its database, surrogate and rotor studies wait for
    them), the comparison's other injected chains (its stagnation points cycle there too), the
    passive chain (the passive rotor studies, onset map, modes compared and sensitivity wait for
    it) and last the comparison's 0 bar chain (a few iterations a point, only Fig. 8 waits for it)."""
    n = len(chain_point_rows(variant, chain))
    if variant == "compare" and COMPARE_WALLS == "adiabatic" and chain > 0:
        return (PRIORITY_SETUP - 100 if chain == max(PRESSURES_KPA) else PRIORITY_PASSIVE_SETUP + 20) + n
    return {"ethd": 100, "passive": PRIORITY_PASSIVE_SETUP}.get(variant, 0) + n


if GRID_JOBS == "chain":
    from tpjb.database.chain import plan_chains

    for _variant, _v in chain_variants().items():
        for _kpa in _v["chains"]:

            rule:
                name:
                    f"{_variant}_chain_pinj{_kpa}"
                input:
                    start=_v["start"],
                    bearing=_v["bearing"],
                    loads=f"{RESULTS}/rotor/static_loads.json",
                    # the pad basis and influence map where the point jobs would use them
                    modal=_v["modal"],
                    influence=_v["influence"],
                output:
                    [r[4] for r in chain_point_rows(_variant, _kpa)],
                params:
                    **chain_params(_variant, _kpa),
                    p_inj_bar=_kpa / 100.0,
                    store=STORE,
                    stop_after=config["debug"]["stop_chains_after"],
                log:
                    f"{LOGS}/chains/{_variant}/{{bearing}}/pinj~{_kpa}.log",
                benchmark:
                    f"{BENCH}/chains/{_variant}/{{bearing}}/pinj~{_kpa}.tsv"
                threads: 1
                priority: chain_priority(_variant, _kpa)
                resources:
                    mem_mb=config["resources"]["ethd_point_mem_mb"],
                    runtime=config["resources"]["ethd_point_runtime_min"] * len(chain_point_rows(_variant, _kpa)),
                conda:
                    "../envs/tpjb.yaml"
                script:
                    "../scripts/ethd_chain.py"
