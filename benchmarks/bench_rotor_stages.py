"""Benchmark: CPU seconds of each rotor and active-lubrication stage of the pipeline, in one process.

Runs the stage functions the workflow scripts call (``tpjb.stages.rotor``, ``tpjb.stages.active``) on
the inputs a pipeline run left in a results directory: ``database/{bearing}.nc``, ``{bearing}_passive.nc``,
``surrogate/{bearing}.nc``, ``rotor/static_loads.json`` and ``modal/{bearing}.nc`` (e.g. the default
configuration with isothermal physics: ``snakemake --config solver='{physics: isothermal}'`` with the
targets ``results/surrogate/bearing2.nc results/database/bearing2_passive.nc``). The settings are
``config/config.yaml``'s with the schema's defaults, the solver's physics read from the database.
Nothing is written to the results directory. Process start-up and imports are not timed (the
pipeline's benchmark files, ``results/benchmarks/rotor/*.tsv``, have them).

``--reference`` runs the stages with the methods this benchmark's figures replaced: every damped-mode
eigenproblem dense (LAPACK, all eigenvalues) and the LQR Riccati equation by SciPy's QZ solver.

Run: ``.venv/bin/python benchmarks/bench_rotor_stages.py results [--reference] [--only onset,...]``
"""

from __future__ import annotations

import argparse
import logging
import os
import tempfile
import time
import warnings
from pathlib import Path
from typing import Any

import numpy as np
import yaml

ROOT = Path(__file__).resolve().parents[1]
STAGES = ("case_studies", "onset", "modes_compared", "sensitivity", "closed_loop", "schedule")


def defaults(schema: dict[str, Any]) -> dict[str, Any]:
    """The schema's defaults, nested as the configuration."""
    out = {}
    for key, sub in schema.get("properties", {}).items():
        if sub.get("type") == "object" and "properties" in sub:
            out[key] = {**defaults(sub), **(sub.get("default") or {})}
        elif "default" in sub:
            out[key] = sub["default"]
    return out


def settings() -> dict[str, Any]:
    """``config/config.yaml`` over the schema's defaults (one level of blocks merged)."""
    cfg = defaults(yaml.safe_load((ROOT / "config/schema.yaml").read_text()))
    for block, values in yaml.safe_load((ROOT / "config/config.yaml").read_text()).items():
        cfg[block] = {**cfg.get(block, {}), **values} if isinstance(values, dict) else values
    return cfg


def reference_methods() -> None:
    """Dense eigenproblems everywhere and SciPy's Riccati solver (the methods before the fast paths)."""
    import scipy.linalg as sla

    import tpjb.rotor.active as active
    import tpjb.rotor.modal as modal

    modal.NEAREST_FROM = active.NEAREST_FROM = np.iinfo(np.int64).max
    active.riccati = sla.solve_continuous_are


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("results", type=Path)
    ap.add_argument("--reference", action="store_true")
    ap.add_argument("--only", default=",".join(STAGES))
    args = ap.parse_args()
    warnings.simplefilter("ignore")
    logging.basicConfig(level=logging.ERROR)
    from tpjb.stages.active import closed_loop_stage, schedule_stage
    from tpjb.stages.rotor import (
        case_studies_stage,
        modes_compared_stage,
        onset_stage,
        sensitivity_stage,
    )

    if args.reference:
        reference_methods()
    os.chdir(ROOT)
    cfg = settings()
    res = args.results.resolve()
    name, b = next((k, v) for k, v in cfg["bearings"].items() if v["rotor_nodes"])
    nodes = {name: b["rotor_nodes"]}
    main_db = {name: str(res / f"database/{name}.nc")}
    passive = {name: str(res / f"database/{name}_passive.nc")}
    rc, rotor = cfg["rotor"], str(ROOT / cfg["rotor"]["file"])
    pressures = [float(p) for p in cfg["grid"]["p_inj_bar"]]
    common = {"n_modes": rc["n_modes"]}
    onset_file = Path(tempfile.mkdtemp()) / "onset_map.nc"
    import xarray as xr

    with xr.open_dataset(main_db[name]) as db:
        physics = str(db.attrs.get("physics", cfg["solver"]["physics"]))
    sv = {**cfg["solver"], "physics": physics}
    settings_ = {"bearing_file": b["file"], "load_angle_deg": b["load_angle_deg"], "physics": sv["physics"],
                 "modes_per_pad": sv["modes_per_pad"], "cavitation": sv["cavitation"],
                 "viscosity_pa_s": sv["viscosity_pa_s"], "mesh": sv["mesh"]}
    modal = res / f"modal/{name}.nc"
    influence = res / f"thermal/{name}.nc"

    def case_studies() -> None:
        cases = [("passive", passive, 0.0)] + [(f"{p:g} bar", main_db, p) for p in pressures]
        for label, files, p in cases:
            case_studies_stage(rotor, files, nodes, p, case=label,
                               campbell_speeds=rc["campbell_speeds_rpm"],
                               unbalance_speeds=rc["unbalance_speeds_rpm"],
                               unbalance_cases=rc["unbalance_cases"], probe_node=rc["probe_node"],
                               reduced=rc["reduced"], coefficients="database", **common)

    def onset() -> None:
        ds, _ = onset_stage(rotor, passive, main_db, nodes, pressures, cfg["onset"], reduced=rc["reduced"],
                            coefficients="database", **common)
        ds.to_netcdf(onset_file)

    def modes_compared() -> None:
        if not onset_file.exists():
            onset()
        modes_compared_stage(rotor, passive, main_db, nodes, pressures, str(onset_file),
                             case=cfg["schedule"]["case"], speeds=rc["campbell_speeds_rpm"],
                             nodes=cfg["onset"]["nodes"], reduced=rc["reduced"], coefficients="database",
                             **common)

    def sensitivity() -> None:
        sensitivity_stage(rotor, passive, main_db, nodes, pressures, case=cfg["schedule"]["case"],
                          speeds=cfg["sensitivity"]["unbalance_speeds_rpm"], probe_node=rc["probe_node"],
                          nodes=cfg["onset"]["nodes"], q_grid=cfg["onset"]["cross_coupling_n_m"], **common)

    def closed_loop() -> None:
        closed_loop_stage(rotor, [str(ROOT / f) for f in cfg["active"]["controllers"]], mesh=sv["mesh"],
                          cavitation=sv["cavitation"], case=cfg["schedule"]["case"],
                          speeds=cfg["active"]["speeds_rpm"], probe_node=rc["probe_node"],
                          nodes=cfg["onset"]["nodes"], q_grid=cfg["onset"]["cross_coupling_n_m"], **common)

    def schedule() -> None:
        schedule_stage(rotor, {name: str(res / f"surrogate/{name}.nc")}, nodes, pressures, cfg["schedule"],
                       probe_node=rc["probe_node"], bearing_file=str(ROOT / b["file"]),
                       loads_file=str(res / "rotor/static_loads.json"), settings=settings_,
                       modal=str(modal) if sv["modes_per_pad"] > 1 else None,
                       influence=str(influence) if influence.exists() else None)

    run = {"case_studies": case_studies, "onset": onset, "modes_compared": modes_compared,
           "sensitivity": sensitivity, "closed_loop": closed_loop, "schedule": schedule}
    print(f"load average {os.getloadavg()[0]:.2f}; physics {physics}; "
          f"methods: {'reference (dense, QZ Riccati)' if args.reference else 'default'}")
    total = 0.0
    for stage in args.only.split(","):
        t0 = time.process_time()
        run[stage]()
        dt = time.process_time() - t0
        total += dt
        print(f"{stage:16s} {dt:7.2f} s CPU")
    print(f"{'total':16s} {total:7.2f} s CPU (load average {os.getloadavg()[0]:.2f})")


if __name__ == "__main__":
    main()
