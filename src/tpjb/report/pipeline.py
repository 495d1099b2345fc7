"""The pipeline's report (``results/report.md``): every figure and table linked, with a short reading.

:func:`pipeline_report` assembles the sections in order: run settings, static loads, each bearing
database (grid, failed points, the ``tpjb solve`` command reproducing a point), each surrogate's
held-out errors, the figures, the rotor studies (critical speeds, API 617 unbalance figures, onset
speeds, extrapolation warnings counted in the rule logs), the cases compared
(:func:`tpjb.rotor.claims.cases_markdown`), the literature validation, and the cost per rule from
the Snakemake benchmark files.
"""

from __future__ import annotations

import csv
import json
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from tpjb import __version__, database
from tpjb.rotor import claims

#: Reading of each figure, by the start of its file name.
FIGURE_NOTES = {
    "fig06": "Fig. 6 counterpart: pressure and temperature on the pads at the lower field speed.",
    "fig07": "Fig. 7 counterpart: the same at the higher field speed.",
    "fig08": "Fig. 8 counterpart: h_min, T_max and T_mean against speed per injection pressure.",
    "fig09": "Fig. 9 counterpart: unbalance response at the probe node per unbalance case and pressure.",
    "fig10": "Fig. 10 counterpart: least log decrement against speed; where it crosses zero is the onset.",
    "fig11": "Fig. 11 counterpart: damping ratios of the least damped and of the first forward mode.",
    "coefficients": "Reduced K and C against speed: database points, surrogate mean ± 2σ.",
}


@dataclass(frozen=True)
class ReportInputs:
    """The report rule's inputs (paths) and settings.

    Attributes
    ----------
    results : the results directory (links are relative to it)
    config : the pipeline configuration (validated, defaults filled)
    loads : static loads JSON (bearing → ``load_n``, ``load_angle_deg``, ``rotor_nodes``)
    databases, validations : grid databases and surrogate held-out tables, one per bearing
    figures : the figure directory
    literature : the validation summary page
    rotor, passive, active : rotor study files
    """

    results: Path
    config: Mapping[str, Any]
    loads: str
    databases: Sequence[str]
    validations: Sequence[str]
    figures: str
    literature: str
    rotor: Sequence[str] = ()
    passive: Sequence[str] = ()
    active: Sequence[str] = ()

    def rel(self, f: str | Path) -> str:
        """``f`` relative to the results directory (for links)."""
        return Path(f).relative_to(self.results).as_posix()


def settings_section(inp: ReportInputs) -> list[str]:
    sv = inp.config["solver"]
    lines = ["# tpjb pipeline report", "",
             f"tpjb {__version__}; physics `{sv['physics']}`, cavitation `{sv['cavitation']}`, "
             f"{sv['modes_per_pad']} coordinate(s) per pad (1 = rigid tilt), "
             f"mesh override `{sv['mesh']}`.", ""]
    loads = json.loads(Path(inp.loads).read_text())
    lines += ["## Static loads", "", "| bearing | load [N] | direction [deg] | rotor nodes |",
              "|---|---|---|---|"]
    lines += [f"| {b} | {v['load_n']:.1f} | {v['load_angle_deg']:g} | {v['rotor_nodes']} |"
              for b, v in loads.items()]
    return lines + [""]


def _reuse_hint(inp: ReportInputs, name: str) -> str:
    """The pad files of this run that ``tpjb solve`` can read instead of rebuilding them."""
    sv, res = inp.config["solver"], inp.results
    opts = []
    if sv["modes_per_pad"] > 1 and (res / "modal" / f"{name}.nc").exists():
        opts.append(f"--basis {res.as_posix()}/modal/{name}.nc")
    if sv["physics"] == "ethd" and (res / "thermal" / f"{name}.nc").exists():
        opts.append(f"--thermal-influence {res.as_posix()}/thermal/{name}.nc")
    return f"; add `{' '.join(opts)}` to reuse this run's pad files" if opts else ""


def database_section(inp: ReportInputs, f: str) -> list[str]:
    """One bearing database: grid, the command reproducing a point, ranges, failed points."""
    rel = inp.rel
    db = database.read(f)
    name = Path(f).stem
    pts = database.read(inp.results / "database" / f"{name}_points.nc")
    failed = database.failed_points(pts)
    conv = db["converged"].values.astype(bool)
    lines = [f"## Bearing database `{name}`", "",
             f"[{rel(f)}]({rel(f)}) — grid of {db.sizes['speed_rpm']} speeds "
             f"({db['speed_rpm'].values.min():g}–{db['speed_rpm'].values.max():g} rpm) × "
             f"{db.sizes['p_inj_bar']} injection pressures "
             f"({', '.join(f'{p:g}' for p in db['p_inj_bar'].values)} bar); "
             f"{pts.sizes['point']} solved points in all (grid, field-figure, design and held-out points: "
             f"[{name}_points.nc](database/{name}_points.nc)); plain table "
             f"[{name}_coefficients.csv](database/{name}_coefficients.csv).", "",
             f"Reproduce any point with: `{database.solve_command(db.attrs, 9000, 20)}` "
             "(change speed and pressure)" + _reuse_hint(inp, name) + ".", ""]
    if conv.any():
        kxx = db["K_reduced"].sel(row="x", col="x").values[conv]
        kyy = db["K_reduced"].sel(row="y", col="y").values[conv]
        hmin = db["h_min"].values * 1e6
        lines += [f"Reading: over the converged grid, k_xx spans {np.nanmin(kxx) / 1e6:.1f}–"
                  f"{np.nanmax(kxx) / 1e6:.1f} MN/m and k_yy {np.nanmin(kyy) / 1e6:.1f}–"
                  f"{np.nanmax(kyy) / 1e6:.1f} "
                  f"MN/m; h_min spans {np.nanmin(hmin):.1f}–{np.nanmax(hmin):.1f} µm.", ""]
    if failed:
        lines += [f"**{len(failed)} point(s) failed** (masked in the database, left out of the surrogate):",
                  "", "| speed [rpm] | p_inj [bar] | error |", "|---|---|---|"]
        lines += [f"| {x['speed_rpm']:g} | {x['p_inj_bar']:g} | {x['error']} |" for x in failed]
    else:
        lines.append("Every point converged.")
    return lines + [""]


def surrogate_section(inp: ReportInputs, f: str) -> list[str]:
    """One surrogate's held-out error table and its worst output."""
    rel = inp.rel
    name = Path(f).stem.replace("_validation", "")
    with open(f) as fh:
        rows = list(csv.DictReader(fh))
    lines = [f"## Surrogate `{name}`", "",
             f"Gaussian process per output ([surrogate/{name}.nc](surrogate/{name}.nc)); "
             f"held-out error table [{rel(f)}]({rel(f)}).", ""]
    if not rows:
        return lines + ["No held-out point converged: the surrogate is not validated.", ""]
    lines += ["| output | units | n_test | rmse | max rel. error | nrmse | 2σ coverage |",
              "|---|---|---|---|---|---|---|"]
    lines += [f"| {r['output']} | {r['units']} | {r['n_test']} | {r['rmse']} | {r['max_rel_error']} | "
              f"{r['nrmse']} | {r['coverage_2sigma']} |" for r in rows]
    worst = max(rows, key=lambda r: float(r["nrmse"]) if r["nrmse"] not in ("", "nan") else -1)
    return lines + ["", "Reading: the largest normalised error (rmse / training range) is "
                    f"{worst['output']} at {worst['nrmse']}; coverage is the share of held-out points "
                    "within two predicted standard deviations.", ""]


def figures_section(inp: ReportInputs) -> list[str]:
    figs = sorted(f for f in Path(inp.figures).glob("*") if f.suffix in (".png", ".pdf", ".svg"))
    lines = ["## Figures", ""]
    for f in figs:
        note = next((v for k, v in FIGURE_NOTES.items() if f.name.startswith(k)), "")
        lines += [f"### {f.stem}", "", note, "", f"![{f.stem}]({inp.rel(f)})", ""]
    return lines


def rotor_summary(ds: Any) -> str:
    """One line on a rotor study file: onset speeds, unbalance figures, or critical speeds."""
    a = ds.attrs
    if "onset_speed" in ds:
        return ", ".join(f"{p:g} bar: {v:.0f} rpm" if np.isfinite(v) else f"{p:g} bar: stable in range"
                         for p, v in zip(ds["p_inj_bar"].values, ds["onset_speed"].values, strict=True))
    if "amplitude_pkpk" in ds:
        parts = []
        for c in ds["case"].values.astype(str):
            ok = "pass" if a.get(f"{c}_api_passes") else "FAIL"
            parts.append(f"{c}: criticals {a.get(f'{c}_critical_speeds_rpm')} rpm, "
                         f"AF {a.get(f'{c}_amplification_factors')}, "
                         f"max {a.get(f'{c}_max_amplitude_um_pkpk', float('nan')):.1f} µm, API {ok}")
        return "; ".join(parts)
    crit = np.atleast_1d(a.get("critical_speeds_rpm", []))
    dec = np.atleast_1d(a.get("critical_log_decrements", [np.nan] * crit.size))
    damped = np.atleast_1d(a.get("damped_crossing_speeds_rpm", []))
    listed = ", ".join(f"{c:.0f} rpm (δ {d:.2f})" for c, d in zip(crit, dec, strict=True))
    s = f"critical speeds {listed or 'none in range'}"
    if damped.size:
        s += f"; critically damped 1× crossings (AF < 2.5): {', '.join(f'{c:.0f}' for c in damped)}"
    return s


def _extrapolation_note(log_text: str) -> str:
    n_sur = log_text.count("SurrogateExtrapolationWarning")
    n_extra = log_text.count("ExtrapolationWarning") - n_sur
    s = ""
    if n_sur:
        s += (f" — **{n_sur} surrogate prediction(s) outside its training box** (extrapolated; see the "
              "rule log)")
    if n_extra:
        s += (f" — **{n_extra} speed(s) outside the bearing table: coefficients held at the nearest "
              "converged speed** (see the rule log)")
    return s


def rotor_section(inp: ReportInputs) -> list[str]:
    if not inp.rotor:
        return ["## Rotor studies", "", "Not run: `rotor.file` is not configured.", ""]
    lines = ["## Rotor studies", "", "| file | summary |", "|---|---|"]
    for f in inp.rotor:
        s = rotor_summary(database.read(f))
        logf = inp.results / "logs" / "rotor" / (Path(f).stem + ".log")
        s += _extrapolation_note(logf.read_text() if logf.exists() else "")
        fig = Path(f).with_suffix("." + inp.config["figures"]["format"])
        lines.append(f"| [{inp.rel(f)}]({inp.rel(f)}) ([figure]({inp.rel(fig)})) | {s} |")
    return lines + [""]


def _current_points(databases: Sequence[str]) -> set[str]:
    """The ``rpm~…/pinj~…`` keys of the points of this configuration's databases."""
    keys = set()
    for f in databases:
        pts = database.read(Path(f).with_name(Path(f).stem + "_points.nc"))
        for s_, p_ in zip(pts["speed_rpm"].values, pts["p_inj_bar"].values, strict=True):
            keys.add(f"rpm~{int(round(float(s_)))}/pinj~{int(round(float(p_) * 100))}")
    return keys


def cost_section(inp: ReportInputs) -> list[str]:
    """Wall time and peak memory per rule from the benchmark files (points of this configuration)."""
    res = inp.results
    by_rule: dict[str, list[tuple[float, float]]] = {}
    current = _current_points(inp.databases)
    names = {"ethd": "ethd_point", "modal": "modal_basis"}
    for b in sorted((res / "benchmarks").rglob("*.tsv")):
        parts = b.relative_to(res / "benchmarks").parts
        rule = names.get(parts[0], parts[0].removesuffix(".tsv"))
        if rule == "rotor":
            rule = "rotor_" + b.stem.split("_pinj")[0]
        if rule == "ethd_point" and "/".join(parts[-2:]).removesuffix(".tsv") not in current:
            continue  # a point of an earlier configuration
        with open(b) as fh:
            row = next(csv.DictReader(fh, delimiter="\t"), None)
        if row:
            by_rule.setdefault("ethd_point" if rule == "ethd" else rule, []).append(
                (float(row["s"]), float(row["max_rss"]) if row["max_rss"] not in ("", "-") else float("nan")))
    if not by_rule:
        return []
    lines = ["## Cost", "", "Wall time and peak memory per job, from the Snakemake benchmark files "
             "(on 2 cores two jobs run at once; the report's own is from its previous run).", "",
             "| rule | jobs | total [s] | max per job [s] | max RSS [MB] |", "|---|---|---|---|---|"]
    for rule, v in sorted(by_rule.items()):
        t = [x for x, _ in v]
        m = [y for _, y in v]
        lines.append(f"| {rule} | {len(v)} | {sum(t):.1f} | {max(t):.1f} | {np.nanmax(m):.0f} |")
    return lines + [""]


def pipeline_report(inp: ReportInputs) -> str:
    """The report's markdown text (sections in the order of the module docstring)."""
    lines = settings_section(inp)
    for f in inp.databases:
        lines += database_section(inp, f)
    for f in inp.validations:
        lines += surrogate_section(inp, f)
    lines += figures_section(inp)
    lines += rotor_section(inp)
    lines += claims.cases_markdown([*inp.passive, *inp.active, *inp.rotor], inp.databases,
                            fmt=inp.config["figures"]["format"], case=inp.config["schedule"]["case"],
                            rel=inp.rel)
    lines += ["## Validation against the literature", "",
              f"See [validation/summary.md]({inp.rel(inp.literature)}) "
              "and [validation/summary.csv](validation/summary.csv).", ""]
    lines += cost_section(inp)
    return "\n".join(lines) + "\n"
