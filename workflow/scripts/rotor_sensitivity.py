"""rotor_sensitivity: do the rotor conclusions hold when the assumed rotor changes within its bounds?"""
from pathlib import Path

from tpjb.pipeline_job import start_job

snakemake = globals()["snakemake"]  # injected by the script: directive
log = start_job(snakemake, "rotor_sensitivity", threads=False)

import numpy as np  # noqa: E402

from tpjb import export  # noqa: E402
from tpjb.baseline import PASSIVE, case_label  # noqa: E402
from tpjb.config.rotor import rotor_from_dict  # noqa: E402
from tpjb.config.yamlfile import read_yaml  # noqa: E402
from tpjb.rotor.sensitivity import DEFAULT_FACTORS, conclusions, rotor_variant, sensitivity_dataset  # noqa: E402

p = snakemake.params
path = Path(snakemake.input.rotor)
data = read_yaml(path, "rotor")
nodes = sorted({n for v in p.bearing_nodes.values() for n in v})
passive = export.load_sources({b: snakemake.input[f"passive_{b}"] for b in p.bearing_nodes})
main = export.load_sources({b: snakemake.input[b] for b in p.bearing_nodes})
sp = p.speeds
speeds = np.linspace(sp["start"], sp["stop"], sp["num"])
rows = []
for assumption, factor in (("nominal", 1.0), *DEFAULT_FACTORS):
    d = data if assumption == "nominal" else rotor_variant(data, assumption, factor, nodes)
    rf = rotor_from_dict(d, base=path.parent, source=str(path))
    cases = {PASSIVE: (export.rotor_system(rf, passive, p.bearing_nodes, 0.0)[1], 0.0)}
    for pb in p.pressures_bar:
        cases[case_label(pb)] = (export.rotor_system(rf, main, p.bearing_nodes, pb)[1], pb)
    case = p.case or rf.unbalance[0].name
    res = conclusions(cases, rf.speed_range_rpm, speeds, rf.case(case), p.probe_node, p.nodes, p.q_grid,
                      p.n_modes)
    label = "nominal" if assumption == "nominal" else f"{assumption} x{factor:g}"
    log.info("%s: %s; %s", label, res["holds"],
             {k: np.round(v, 3).tolist() for k, v in res["values"].items()})
    rows.append((label, res))
ds = sensitivity_dataset(rows, {"rotor_file": str(path), "unbalance_case": case,
                                "probe_node": int(p.probe_node),
                                "bounds": "shaft diameters +-5 %, disk inertias +-20 %, bearing span +-5 %"})
export.write_dataset(ds, snakemake.output.nc)
