"""The pipeline's rotor stages: static loads, the studies of one bearing case (Campbell diagram,
stability map, unbalance response), onset map, physical modes compared, sensitivity.

Each function takes the stage's files and settings (as the rule passes them) and returns what the
stage writes; the workflow script only unpacks Snakemake's objects, calls one, and writes.
"""

from __future__ import annotations

import logging
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr

from tpjb.baseline import PASSIVE, case_label
from tpjb.rotor.sources import load_sources, rotor_system

log = logging.getLogger(__name__)


def speed_grid(spec: Mapping[str, Any]) -> np.ndarray:
    """The speeds [rpm] of a ``{start, stop, num}`` block of the configuration."""
    return np.linspace(spec["start"], spec["stop"], spec["num"])


def case_systems(rotor: Any, passive: Mapping[str, str] | None, files: Mapping[str, str],
                 bearing_nodes: Mapping[str, Sequence[int]], pressures_bar: Sequence[float], *,
                 reduced: bool = False) -> tuple[Any, dict[str, tuple[Any, float]]]:
    """(rotor file, case → (rotor system, p_inj [bar])) of the studied cases: the passive baseline
    (``passive``: bearing → coefficient file of the bearing without holes; None: no baseline) and
    each injection pressure on ``files`` (bearing → database or surrogate file)."""
    cases: dict[str, tuple[Any, float]] = {}
    rf = None
    if passive:
        rf, s0 = rotor_system(rotor, load_sources(passive), bearing_nodes, 0.0, reduced=reduced)
        cases[PASSIVE] = (s0, 0.0)
    main = load_sources(files)
    for pb in pressures_bar:
        rf, system = rotor_system(rotor, main, bearing_nodes, pb, reduced=reduced)
        cases[case_label(pb)] = (system, pb)
    return rf, cases


@dataclass(frozen=True)
class CaseStudies:
    """The three studies of one bearing case (:func:`case_studies_stage`): the rotor file, the
    Campbell diagram and stability map (for their figures) and the datasets ``campbell``,
    ``stability``, ``unbalance`` the pipeline writes."""

    rotor_file: Any
    campbell: Any
    stability: Any
    datasets: dict[str, xr.Dataset]


def case_studies_stage(rotor: str, files: Mapping[str, str], bearing_nodes: Mapping[str, Sequence[int]],
                       p_inj_bar: float, *, case: str, campbell_speeds: Mapping[str, Any],
                       unbalance_speeds: Mapping[str, Any], unbalance_cases: Sequence[str] | None,
                       probe_node: int, n_modes: int, reduced: bool, coefficients: str) -> CaseStudies:
    """Campbell diagram, stability map and unbalance response (with the API 617 figures) of one bearing
    case (``files``: bearing → coefficient file; ``case``: its label) in one process: the Campbell
    diagram and the stability map share their eigenproblems (:func:`tpjb.rotor.modal.
    campbell_and_stability`), the unbalance cases share the rotor system."""
    from tpjb import export
    from tpjb.rotor import api617, unbalance_response
    from tpjb.rotor.modal import campbell_and_stability

    rf, system = rotor_system(rotor, load_sources(files), bearing_nodes, p_inj_bar, reduced=reduced)
    attrs = {"rotor_file": rotor, "coefficients": coefficients, "bearing_case": case}
    camp, smap = campbell_and_stability(system, speed_grid(campbell_speeds), p_inj_bar, n_modes,
                                        reduced=reduced)
    speeds = speed_grid(unbalance_speeds)
    names = unbalance_cases or sorted({u.name for u in rf.unbalance})
    responses = {c: unbalance_response(system, speeds, rf.case(c), probe_node, p_inj_bar, reduced=reduced)
                 for c in names}
    reports = {c: api617(r, rf.speed_range_rpm) for c, r in responses.items()}
    for c, r in reports.items():
        log.info("%s: criticals %s rpm, AF %s, max amplitude %.2f um (limit %.2f), passes %s", c,
                 r.critical_speeds_rpm, r.amplification_factors, r.max_amplitude_um_pkpk, r.limit_um_pkpk,
                 r.passes)
    datasets = {"campbell": export.campbell_dataset(camp, p_inj_bar, attrs),
                "stability": export.stability_dataset(smap, attrs),
                "unbalance": export.unbalance_dataset(responses, reports, p_inj_bar, attrs)}
    return CaseStudies(rotor_file=rf, campbell=camp, stability=smap, datasets=datasets)


def static_loads(bearings: Mapping[str, Mapping[str, Any]], rotor_file: str | None) -> dict[str, Any]:
    """The static load of each bearing database: the configured ``load_n``, else the mean of the
    rotor statics' reactions at the bearing's ``rotor_nodes`` [N] (warned when they differ by more
    than 5 %)."""
    need_rotor = [b for b, v in bearings.items() if v["load_n"] is None]
    node_loads: dict[int, float] = {}
    if need_rotor:
        if not rotor_file:
            raise ValueError(f"bearings.{need_rotor[0]}.load_n is null but no rotor.file is configured: "
                             "give load_n or a rotor file")
        from tpjb.config.rotor import load_rotor
        from tpjb.rotor import bearing_reactions

        rf = load_rotor(rotor_file)
        st = bearing_reactions(rf.rotor, sorted({b.node for b in rf.bearings if b.kind == "bearing"}))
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
                     "rotor_nodes": v["rotor_nodes"],
                     "node_loads_n": {str(n): node_loads.get(n) for n in v["rotor_nodes"]}}
    return out


def _wachel_q(stages: Mapping[str, Any], n_max: float) -> float:
    """Total Wachel cross-coupling of the configured stages at ``n_max`` [N/m]."""
    from tpjb.rotor.onset import wachel_cross_coupling

    return float(np.sum(wachel_cross_coupling(np.asarray(stages["power_kw"], float) * 1e3,
                                              np.asarray(stages["impeller_diameter_mm"], float) * 1e-3,
                                              np.asarray(stages["discharge_width_mm"], float) * 1e-3, n_max,
                                              stages.get("density_ratio"))))


def onset_stage(rotor: str, passive: Mapping[str, str] | None, files: Mapping[str, str],
                bearing_nodes: Mapping[str, Sequence[int]], pressures_bar: Sequence[float],
                onset: Mapping[str, Any], *, n_modes: int, reduced: bool, coefficients: str
                ) -> tuple[xr.Dataset, Any]:
    """(onset map dataset, rotor file): the onset speed against the destabilising cross-coupling
    at ``onset["nodes"]`` for every case (:func:`case_systems`), with the Level I Q0 at the maximum
    continuous speed and, when stages are configured, Wachel's Q_A and 10 Q_A among the Q swept."""
    from tpjb.export import onset_dataset
    from tpjb.rotor.onset import onset_cross_coupling, onset_map, system_modes

    speeds = speed_grid(onset["speeds_rpm"])
    rf, cases = case_systems(rotor, passive, files, bearing_nodes, pressures_bar, reduced=reduced)
    n_max = float(rf.speed_range_rpm[1])
    q_a = _wachel_q(onset["stages"], n_max) if onset["stages"] else float("nan")
    qs = np.asarray(onset["cross_coupling_n_m"], float)
    if np.isfinite(q_a):
        qs = np.concatenate([qs, [q_a, 10 * q_a]])
    qs = np.unique(qs)
    maps, q0 = {}, {}
    for name, (system, pb) in cases.items():
        modes = system_modes(system, onset["nodes"], pb, n_modes=n_modes, reduced=reduced)
        maps[name] = onset_map(modes, speeds, qs, refine=False, check=False)
        q0[name] = onset_cross_coupling(modes, n_max, qs)
        log.info("%s: onset speeds %s rpm at Q %s N/m; Q0 at %g rpm = %.4g N/m", name,
                 np.round(maps[name].onset_speed_rpm, 1), qs, n_max, q0[name])
    ds = onset_dataset(maps, q0, {"rotor_file": rotor, "coefficients": coefficients,
                                  "cross_coupling_nodes": ", ".join(str(n) for n in onset["nodes"]),
                                  "max_continuous_speed_rpm": n_max, "wachel_q_a_n_m": q_a,
                                  "refinement": "log decrement interpolated linearly between speeds"})
    for c, m in zip(ds["case"].values, ds["monotone"].values, strict=True):
        if not m:
            log.warning("%s: the onset speed rises with cross-coupling somewhere (see onset_speed_rpm)", c)
    return ds, rf


def reference_onset(onset_file: str, reference: str) -> tuple[float, float]:
    """(Q_ref [N/m], onset speed [rpm]) of the reference case in an onset map file: the least Q with
    an onset in range (else the largest Q swept, at the top speed)."""
    with xr.open_dataset(onset_file) as om:
        row = om["onset_speed_rpm"].sel(case=reference).values
        q = om["cross_coupling_n_m"].values
        finite = np.flatnonzero(np.isfinite(row) & (q > 0))
        q_ref = float(q[finite[0]] if finite.size else q.max())
        s_on = float(row[finite[0]]) if finite.size else float(om["speed_rpm"].values[-1])
    return q_ref, s_on


def modes_compared_stage(rotor: str, passive: Mapping[str, str] | None, files: Mapping[str, str],
                         bearing_nodes: Mapping[str, Sequence[int]], pressures_bar: Sequence[float],
                         onset_file: str, *, case: str | None, speeds: Mapping[str, Any],
                         nodes: Sequence[int], n_modes: int, reduced: bool, coefficients: str
                         ) -> tuple[xr.Dataset, Any]:
    """(dataset, rotor file) of :func:`tpjb.rotor.studies.compare_modes` over every case, referred to
    the first case (the passive baseline when there is one) at its onset (:func:`reference_onset`)."""
    from tpjb.rotor.studies import compare_modes

    rf, cases = case_systems(rotor, passive, files, bearing_nodes, pressures_bar, reduced=reduced)
    reference = next(iter(cases))
    q_ref, s_on = reference_onset(onset_file, reference)
    case = case or rf.unbalance[0].name
    ds = compare_modes(cases, reference, speed_grid(speeds), unbalances=rf.case(case), nodes=nodes,
                       q_ref_n_m=q_ref, onset_speed_rpm=s_on, n_modes=n_modes)
    ds.attrs.update({"operating_speed_min_rpm": float(rf.speed_range_rpm[0]),
                     "operating_speed_max_rpm": float(rf.speed_range_rpm[1]), "unbalance_case": case,
                     "rotor_file": rotor, "coefficients": coefficients})
    for kind in ds["kind"].values:
        for c in ds["case"].values:
            r = ds.sel(kind=kind, case=c)
            mac = float(np.nanmin(r["mac"].values)) if np.isfinite(r["mac"].values).any() else float("nan")
            log.info("%s, %s: damping ratio %s, MAC min %.3f", kind, c,
                     np.round(r["damping_ratio"].values, 4), mac)
    return ds, rf


def sensitivity_stage(rotor: str, passive: Mapping[str, str], files: Mapping[str, str],
                      bearing_nodes: Mapping[str, Sequence[int]], pressures_bar: Sequence[float], *,
                      case: str | None, speeds: Mapping[str, Any], probe_node: int, nodes: Sequence[int],
                      q_grid: Sequence[float], n_modes: int) -> xr.Dataset:
    """Do the rotor conclusions hold for the rotor's plausible variants
    (:data:`tpjb.rotor.sensitivity.DEFAULT_FACTORS`)? The dataset of
    :func:`tpjb.rotor.sensitivity.sensitivity_dataset`, nominal first."""
    from tpjb.config.rotor import rotor_from_dict
    from tpjb.config.yamlfile import read_yaml
    from tpjb.rotor.sensitivity import DEFAULT_FACTORS, conclusions, rotor_variant, sensitivity_dataset

    path = Path(rotor)
    data = read_yaml(path, "rotor")
    stations = sorted({n for v in bearing_nodes.values() for n in v})
    rows = []
    for assumption, factor in (("nominal", 1.0), *DEFAULT_FACTORS):
        d = data if assumption == "nominal" else rotor_variant(data, assumption, factor, stations)
        rf = rotor_from_dict(d, base=path.parent, source=str(path))
        _, cases = case_systems(rf, passive, files, bearing_nodes, pressures_bar)
        case = case or rf.unbalance[0].name
        res = conclusions(cases, rf.speed_range_rpm, speed_grid(speeds), rf.case(case), probe_node, nodes,
                          q_grid, n_modes)
        label = "nominal" if assumption == "nominal" else f"{assumption} x{factor:g}"
        log.info("%s: %s; %s", label, res["holds"],
                 {k: np.round(v, 3).tolist() for k, v in res["values"].items()})
        rows.append((label, res))
    return sensitivity_dataset(rows, {"rotor_file": str(path), "unbalance_case": case,
                                      "probe_node": int(probe_node),
                                      "bounds": "shaft diameters +-5 %, disk inertias +-20 %, "
                                                "bearing span +-5 %"})
