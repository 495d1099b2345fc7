# Helpers shared by the rules: the list of operating points, paths, and parameter bundles.
# Only the config check imports tpjb (its config package), so that a dry run stays fast.
import math
from pathlib import Path

BASEDIR = Path(workflow.basedir)


# semantic checks of the config (after the schema, before any job): one line per problem
from tpjb.config.pipeline import check_pipeline_config, exit_on_config_error

exit_on_config_error(check_pipeline_config, config, base=BASEDIR)
RESULTS = config["results_dir"].rstrip("/")
LOGS = f"{RESULTS}/logs"
BENCH = f"{RESULTS}/benchmarks"


def repo_file(path):
    """A configured file: as given when it exists from the working directory, else from the repo."""
    p = Path(path)
    if p.is_absolute() or p.exists():
        return str(p)
    return str(BASEDIR / p)


def kpa(p_bar):
    """Injection pressure [bar] as the integer kPa of the {kpa} wildcard."""
    return int(round(float(p_bar) * 100.0))


def rpm_key(speed):
    return int(round(float(speed)))


def grid_speeds():
    spec = config["grid"]["speeds_rpm"]
    if isinstance(spec, dict):
        n = int(math.floor((spec["stop"] - spec["start"]) / spec["step"] + 1e-9)) + 1
        return [rpm_key(spec["start"] + i * spec["step"]) for i in range(n)]
    return sorted({rpm_key(s) for s in spec})


def grid_pressures_kpa():
    return sorted({kpa(p) for p in config["grid"]["p_inj_bar"]})


def _radical_inverse(i, base):
    f, r = 1.0, 0.0
    while i > 0:
        f /= base
        r += f * (i % base)
        i //= base
    return r


def halton(n, seed, skip=0):
    """n points of the 2-D Halton sequence (bases 2, 3), shifted by a seed-dependent offset mod 1
    (Cranley-Patterson rotation), after `skip` points. Deterministic, no imports."""
    off = (_radical_inverse(seed + 1, 5), _radical_inverse(seed + 1, 7))
    return [((_radical_inverse(i, 2) + off[0]) % 1.0, (_radical_inverse(i, 3) + off[1]) % 1.0)
            for i in range(1 + skip, 1 + skip + n)]


def design_points(n, skip):
    d = config["design"]
    s0, s1 = d["speed_range_rpm"]
    p0, p1 = d["p_inj_range_bar"]
    return [(rpm_key(s0 + u * (s1 - s0)), kpa(p0 + v * (p1 - p0))) for u, v in halton(n, d["seed"], skip)]


def operating_points():
    """{(rpm, kpa): role}: grid, field-figure points, surrogate design and held-out points."""
    points = {}
    for s in grid_speeds():
        for p in grid_pressures_kpa():
            points[(s, p)] = "grid"
    for s in config["figures"]["field_speeds_rpm"]:
        for p in grid_pressures_kpa():
            points.setdefault((rpm_key(s), p), "extra")
    n, h = config["design"]["n_points"], config["design"]["n_holdout"]
    for pt in design_points(n, 0):
        points.setdefault(pt, "design")
    for pt in design_points(h, n + 7):
        if pt not in points:  # held out means never trained on
            points[pt] = "holdout"
    return points


POINTS = operating_points()
BEARINGS = list(config["bearings"])
PRESSURES_KPA = grid_pressures_kpa()
FAIL_POINTS = {(rpm_key(s), kpa(p)) for s, p in config["debug"]["fail_points"]}
ROTOR = config["rotor"]["file"] is not None
GRID_JOBS = config["grid"]["jobs"]           # chain (workflow/rules/chains.smk) | point (ethd.smk)
FMT = config["figures"]["format"]


def point_file(bearing, rpm, kpa_):
    return f"{RESULTS}/ethd/{bearing}/rpm~{rpm}/pinj~{kpa_}.nc"


def point_files(wildcards):
    return [point_file(wildcards.bearing, s, p) for (s, p) in sorted(POINTS)]


def point_roles():
    return {f"{s}/{p}": r for (s, p), r in sorted(POINTS.items())}


def bearing_params(name):
    """Settings that reproduce a point with `tpjb solve` (also the database's global attributes)."""
    b = config["bearings"][name]
    sv = config["solver"]
    return {"bearing_file": b["file"], "load_angle_deg": b["load_angle_deg"], "physics": sv["physics"],
            "modes_per_pad": sv["modes_per_pad"], "cavitation": sv["cavitation"],
            "viscosity_pa_s": sv["viscosity_pa_s"], "mesh": sv["mesh"]}


def rotor_source_files(wildcards=None):
    """Coefficient files feeding the rotor studies (database or surrogate, config switch)."""
    kind = config["rotor"]["coefficients"]
    return {b: (f"{RESULTS}/database/{b}.nc" if kind == "database" else f"{RESULTS}/surrogate/{b}.nc")
            for b in BEARINGS if config["bearings"][b]["rotor_nodes"]}


def rotor_targets():
    if not ROTOR:
        return []
    out = []
    for p in PRESSURES_KPA:
        out += [f"{RESULTS}/rotor/campbell_pinj~{p}.nc", f"{RESULTS}/rotor/stability_pinj~{p}.nc",
                f"{RESULTS}/rotor/unbalance_pinj~{p}.nc"]
    return out


def all_targets():
    out = [f"{RESULTS}/report.md"]
    for b in BEARINGS:
        out += [f"{RESULTS}/mesh/{b}.nc", f"{RESULTS}/modal/{b}.nc", f"{RESULTS}/database/{b}.nc",
                f"{RESULTS}/surrogate/{b}.nc", f"{RESULTS}/surrogate/{b}_validation.csv"]
    return out + rotor_targets()


def rotor_inputs(wildcards):
    return {"rotor": repo_file(config["rotor"]["file"]), "loads": f"{RESULTS}/rotor/static_loads.json",
            **rotor_source_files()}


ROTOR_PARAMS = {
    "bearing_nodes": {b: v["rotor_nodes"] for b, v in config["bearings"].items() if v["rotor_nodes"]},
    "coefficients": config["rotor"]["coefficients"],
    "reduced": config["rotor"]["reduced"],
    "n_modes": config["rotor"]["n_modes"],
}


def paper_figure_inputs(wildcards):
    b = config["bearings"]
    name = next((k for k, v in b.items() if v["rotor_nodes"]), BEARINGS[-1])
    fields = [point_file(name, rpm_key(s), p) for s in config["figures"]["field_speeds_rpm"]
              for p in PRESSURES_KPA]
    rotor = rotor_targets()
    compared = compare_database(name)      # grid.compare_film_walls (workflow/rules/compare.smk)
    return {"database": f"{RESULTS}/database/{name}.nc", "surrogate": f"{RESULTS}/surrogate/{name}.nc",
            "fields": fields, "rotor": rotor, **({"compared": compared} if compared else {})}


# Scheduling on few cores (docs/pipeline.md, "Scheduling"): of the jobs that are ready, Snakemake
# starts those of highest priority first. The jobs the grid's chains wait for come first (meshes,
# pad bases, influence maps, static loads, start states), then the chains, longest first (see
# chains.smk), then the configured bearing's database, surrogate and schedule, which the rotor
# studies, figures and report wait for; everything else (default 0) fills the free cores.
PRIORITY_SETUP = 300            # what the chains wait for
PRIORITY_DATABASE = 150         # the configured bearing's database -> surrogate -> active schedule
PRIORITY_PASSIVE_SETUP = 50     # the passive baseline's mesh, basis and start states (a short chain)


# Cheap bookkeeping rules run in the main Snakemake process on a cluster, not as SLURM jobs.
localrules:
    all,
    rotor_static,
    report,


wildcard_constraints:
    bearing="[A-Za-z0-9_-]+",
    rpm=r"\d+",
    kpa=r"\d+",
