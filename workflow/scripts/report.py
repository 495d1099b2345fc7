"""report: results/report.md linking every figure and table, with a short reading of each."""
import csv
import json
from pathlib import Path

from tpjb.pipeline_job import start_job

snakemake = globals()["snakemake"]  # injected by the script: directive
log = start_job(snakemake, "report", threads=False)

import numpy as np  # noqa: E402

from tpjb import __version__, database  # noqa: E402
from tpjb.io.atomic import write_text_atomic  # noqa: E402
from tpjb.rotor import claims  # noqa: E402

inp, par = snakemake.input, snakemake.params
res = Path(par.results)
cfg = par.config
rel = lambda f: Path(f).relative_to(res).as_posix()  # noqa: E731
sv = cfg["solver"]
L = ["# tpjb pipeline report", "",
     f"tpjb {__version__}; physics `{sv['physics']}`, cavitation `{sv['cavitation']}`, "
     f"{sv['modes_per_pad']} coordinate(s) per pad (1 = rigid tilt), mesh override `{sv['mesh']}`.", ""]

loads = json.loads(Path(inp.loads).read_text())
L += ["## Static loads", "", "| bearing | load [N] | direction [deg] | rotor nodes |", "|---|---|---|---|"]
L += [f"| {b} | {v['load_n']:.1f} | {v['load_angle_deg']:g} | {v['rotor_nodes']} |" for b, v in loads.items()]
L.append("")



def _reuse_hint(name: str) -> str:
    """The pad files of this run that ``tpjb solve`` can read instead of rebuilding them."""
    opts = []
    if sv["modes_per_pad"] > 1 and (res / "modal" / f"{name}.nc").exists():
        opts.append(f"--basis {res.as_posix()}/modal/{name}.nc")
    if sv["physics"] == "ethd" and (res / "thermal" / f"{name}.nc").exists():
        opts.append(f"--thermal-influence {res.as_posix()}/thermal/{name}.nc")
    return f"; add `{' '.join(opts)}` to reuse this run's pad files" if opts else ""


for f in inp.databases:
    db = database.read(f)
    name = Path(f).stem
    pts = database.read(res / "database" / f"{name}_points.nc")
    failed = database.failed_points(pts)
    conv = db["converged"].values.astype(bool)
    L += [f"## Bearing database `{name}`", "",
          f"[{rel(f)}]({rel(f)}) — grid of {db.sizes['speed_rpm']} speeds "
          f"({db['speed_rpm'].values.min():g}–{db['speed_rpm'].values.max():g} rpm) × "
          f"{db.sizes['p_inj_bar']} injection pressures "
          f"({', '.join(f'{p:g}' for p in db['p_inj_bar'].values)} bar); "
          f"{pts.sizes['point']} solved points in all (grid, field-figure, design and held-out points: "
          f"[{name}_points.nc](database/{name}_points.nc)); plain table "
          f"[{name}_coefficients.csv](database/{name}_coefficients.csv).", "",
          f"Reproduce any point with: `{database.solve_command(db.attrs, 9000, 20)}` "
          "(change speed and pressure)" + _reuse_hint(name) + ".", ""]
    if conv.any():
        kxx = db["K_reduced"].sel(row="x", col="x").values[conv]
        kyy = db["K_reduced"].sel(row="y", col="y").values[conv]
        hmin = db["h_min"].values * 1e6
        L += [f"Reading: over the converged grid, k_xx spans {np.nanmin(kxx) / 1e6:.1f}–"
              f"{np.nanmax(kxx) / 1e6:.1f} MN/m and k_yy {np.nanmin(kyy) / 1e6:.1f}–"
              f"{np.nanmax(kyy) / 1e6:.1f} "
              f"MN/m; h_min spans {np.nanmin(hmin):.1f}–{np.nanmax(hmin):.1f} µm.", ""]
    if failed:
        L += [f"**{len(failed)} point(s) failed** (masked in the database, left out of the surrogate):", "",
              "| speed [rpm] | p_inj [bar] | error |", "|---|---|---|"]
        L += [f"| {x['speed_rpm']:g} | {x['p_inj_bar']:g} | {x['error']} |" for x in failed]
    else:
        L.append("Every point converged.")
    L.append("")

for f in inp.validations:
    name = Path(f).stem.replace("_validation", "")
    with open(f) as fh:
        rows = list(csv.DictReader(fh))
    L += [f"## Surrogate `{name}`", "",
          f"Gaussian process per output ([surrogate/{name}.nc](surrogate/{name}.nc)); held-out error table "
          f"[{rel(f)}]({rel(f)}).", ""]
    if rows:
        L += ["| output | units | n_test | rmse | max rel. error | nrmse | 2σ coverage |",
              "|---|---|---|---|---|---|---|"]
        L += [f"| {r['output']} | {r['units']} | {r['n_test']} | {r['rmse']} | {r['max_rel_error']} | "
              f"{r['nrmse']} | {r['coverage_2sigma']} |" for r in rows]
        worst = max(rows, key=lambda r: float(r["nrmse"]) if r["nrmse"] not in ("", "nan") else -1)
        L += ["", f"Reading: the largest normalised error (rmse / training range) is {worst['output']} at "
              f"{worst['nrmse']}; coverage is the share of held-out points within two predicted "
              "standard deviations.", ""]
    else:
        L += ["No held-out point converged: the surrogate is not validated.", ""]

figs = sorted(f for f in Path(inp.figures).glob("*") if f.suffix in (".png", ".pdf", ".svg"))
notes = {
    "fig06": "Fig. 6 counterpart: pressure and temperature on the pads at the lower field speed.",
    "fig07": "Fig. 7 counterpart: the same at the higher field speed.",
    "fig08": "Fig. 8 counterpart: h_min, T_max and T_mean against speed per injection pressure.",
    "fig09": "Fig. 9 counterpart: unbalance response at the probe node per unbalance case and pressure.",
    "fig10": "Fig. 10 counterpart: least log decrement against speed; where it crosses zero is the onset.",
    "fig11": "Fig. 11 counterpart: damping ratios of the least damped and of the first forward mode.",
    "coefficients": "Reduced K and C against speed: database points, surrogate mean ± 2σ.",
}
L += ["## Figures", ""]
for f in figs:
    note = next((v for k, v in notes.items() if f.name.startswith(k)), "")
    L += [f"### {f.stem}", "", note, "", f"![{f.stem}]({rel(f)})", ""]

if inp.rotor:
    L += ["## Rotor studies", "", "| file | summary |", "|---|---|"]
    for f in inp.rotor:
        ds = database.read(f)
        a = ds.attrs
        if "onset_speed" in ds:
            s = ", ".join(f"{p:g} bar: {v:.0f} rpm" if np.isfinite(v) else f"{p:g} bar: stable in range"
                          for p, v in zip(ds["p_inj_bar"].values, ds["onset_speed"].values, strict=True))
        elif "amplitude_pkpk" in ds:
            parts = []
            for c in ds["case"].values.astype(str):
                ok = "pass" if a.get(f"{c}_api_passes") else "FAIL"
                parts.append(f"{c}: criticals {a.get(f'{c}_critical_speeds_rpm')} rpm, "
                             f"AF {a.get(f'{c}_amplification_factors')}, "
                             f"max {a.get(f'{c}_max_amplitude_um_pkpk', float('nan')):.1f} µm, API {ok}")
            s = "; ".join(parts)
        else:
            crit = np.atleast_1d(a.get("critical_speeds_rpm", []))
            dec = np.atleast_1d(a.get("critical_log_decrements", [np.nan] * crit.size))
            damped = np.atleast_1d(a.get("damped_crossing_speeds_rpm", []))
            listed = ", ".join(f"{c:.0f} rpm (δ {d:.2f})" for c, d in zip(crit, dec, strict=True))
            s = f"critical speeds {listed or 'none in range'}"
            if damped.size:
                s += f"; critically damped 1× crossings (AF < 2.5): {', '.join(f'{c:.0f}' for c in damped)}"
        logf = res / "logs" / "rotor" / (Path(f).stem + ".log")
        text = logf.read_text() if logf.exists() else ""
        n_sur = text.count("SurrogateExtrapolationWarning")
        n_extra = text.count("ExtrapolationWarning") - n_sur
        if n_sur:
            s += (f" — **{n_sur} surrogate prediction(s) outside its training box** (extrapolated; see the "
                  "rule log)")
        if n_extra:
            s += (f" — **{n_extra} speed(s) outside the bearing table: coefficients held at the nearest "
                  "converged speed** (see the rule log)")
        fig = Path(f).with_suffix("." + cfg["figures"]["format"])
        L.append(f"| [{rel(f)}]({rel(f)}) ([figure]({rel(fig)})) | {s} |")
    L.append("")
else:
    L += ["## Rotor studies", "", "Not run: `rotor.file` is not configured.", ""]

L += claims.cases_markdown([*inp.passive, *inp.active, *inp.rotor], inp.databases,
                           fmt=cfg["figures"]["format"], case=cfg["schedule"]["case"], rel=rel)

L += ["## Validation against the literature", "", f"See [validation/summary.md]({rel(inp.literature)}) "
      "and [validation/summary.csv](validation/summary.csv).", ""]
by_rule: dict[str, list[tuple[float, float]]] = {}
current = {f"rpm~{int(round(float(s_)))}/pinj~{int(round(float(p_) * 100))}"
           for f in inp.databases
           for s_, p_ in zip(*(database.read(Path(f).with_name(Path(f).stem + "_points.nc"))[c].values
                               for c in ("speed_rpm", "p_inj_bar")), strict=True)}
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
if by_rule:
    L += ["## Cost", "", "Wall time and peak memory per job, from the Snakemake benchmark files "
          "(on 2 cores two jobs run at once; the report's own is from its previous run).", "",
          "| rule | jobs | total [s] | max per job [s] | max RSS [MB] |", "|---|---|---|---|---|"]
    for rule, v in sorted(by_rule.items()):
        t = [x for x, _ in v]
        m = [y for _, y in v]
        L.append(f"| {rule} | {len(v)} | {sum(t):.1f} | {max(t):.1f} | {np.nanmax(m):.0f} |")
    L.append("")
write_text_atomic(snakemake.output[0], "\n".join(L) + "\n")
