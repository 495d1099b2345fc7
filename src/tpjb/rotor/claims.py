"""The paper's rotor and bearing claims checked against the pipeline's outputs, as report tables.

Each claim of the paper's §5.2–5.4 and conclusion is stated, the pipeline's numbers for it are read
from the result files (passive baseline, 0 bar with open holes, each grid pressure), and the verdict
(agree / disagree / not computed) follows from a stated rule, with the file and command that reproduce
it. Where tpjb disagrees, the table says which modelling choices the conclusion depends on; that is a
reading, not a proof.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import xarray as xr


@dataclass(frozen=True)
class Claim:
    """One row: what the paper says, what tpjb computes, the verdict and how to reproduce it."""

    section: str
    paper: str
    tpjb: str
    verdict: str
    source: str
    note: str = ""


def read_result(path: str | Path | None) -> xr.Dataset | None:
    if path is None or not Path(path).exists():
        return None
    with xr.open_dataset(path) as ds:
        return ds.load()


def _verdict(ok: bool | None) -> str:
    return "not computed" if ok is None else ("agree" if ok else "disagree")


def peak(ds: xr.Dataset, case: str) -> tuple[float, float]:
    """(speed [rpm], amplitude [µm pk-pk]) of the largest response of an unbalance case."""
    a = ds["amplitude_pkpk"].sel(case=case).values * 1e6
    k = int(np.nanargmax(a))
    return float(ds["speed_rpm"].values[k]), float(a[k])


def unbalance_claims(unb: Mapping[str, xr.Dataset], case: str) -> list[Claim]:
    """Fig. 9: the impeller case's peak moves to a lower speed and drops with injection; API 617 at 20 bar."""
    rows = []
    if "passive" not in unb or not any(k != "passive" for k in unb):
        return [Claim("5.4, Fig. 9", "peak shifts down and drops with injection", "", _verdict(None), "")]
    pk = {k: peak(ds, case) for k, ds in unb.items()}
    s0, a0 = pk["passive"]
    inj = [k for k in pk if k not in ("passive", "0 bar")]
    ok = all(pk[k][0] < s0 and pk[k][1] < a0 for k in inj) if inj else None
    text = "; ".join(f"{k}: {s:.0f} rpm, {a:.1f} µm" for k, (s, a) in pk.items())
    rows.append(Claim("5.4, Fig. 9", f"the '{case}' resonance peak moves to a lower speed and drops with "
                      "injection (against the bearing without holes)", text, _verdict(ok),
                      "results/rotor/unbalance_{passive,pinj~*}.nc",
                      "" if ok else "the peak is the first forward bending critical; its speed and height "
                      "follow the bearings' stiffness and damping against the assumed shaft's (see the "
                      "sensitivity caveat in docs/active.md)"))
    passes = {k: bool(ds.attrs.get(f"{case}_api_passes", 0)) for k, ds in unb.items()}
    p20 = next((k for k in passes if k.startswith("20")), None)
    ok2 = None if p20 is None else (passes[p20] and not passes["passive"])
    rows.append(Claim("5.4", "without injection the rotor misses API 617; 20 bar makes it comply",
                      ", ".join(f"{k}: {'pass' if v else 'fail'}" for k, v in passes.items()), _verdict(ok2),
                      "results/rotor/unbalance_*.nc (attributes *_api_passes)",
                      "" if ok2 else "API 617 amplification factor and separation margin at the peaks; "
                      "the verdict follows from the peak's damping"))
    return rows


def onset_claim(om: xr.Dataset | None) -> Claim:
    """Fig. 10: the onset speed rises with injection (at each swept cross-coupling)."""
    if om is None or "passive" not in om["case"].values:
        return Claim("5.4, Fig. 10", "instability onset speed rises with injection", "", _verdict(None), "")
    q = om["cross_coupling_n_m"].values
    on = om["onset_speed_rpm"]
    top = float(om["speed_rpm"].values[-1])
    parts, ok = [], True
    for qq in q[q > 0]:
        row = {str(c): float(on.sel(case=c, cross_coupling_n_m=qq)) for c in om["case"].values}
        parts.append(f"Q {qq / 1e6:g} MN/m: " + ", ".join(
            f"{c} {v:.0f}" if np.isfinite(v) else f"{c} >{top:.0f}" for c, v in row.items()))
        base = row["passive"] if np.isfinite(row["passive"]) else np.inf
        for c, v in row.items():
            if c not in ("passive", "0 bar") and (v if np.isfinite(v) else np.inf) < base:
                ok = False
    q0 = ", ".join(f"{c} {float(v) / 1e6:.2f}" for c, v in zip(om["case"].values, om["q0_n_m"].values,
                                                                strict=True))
    return Claim("5.4, Fig. 10", "the instability onset speed rises with injection pressure",
                 "onset speed [rpm] " + "; ".join(parts)
                 + f"; Level I Q0 at max. continuous speed [MN/m]: {q0}",
                 _verdict(ok), "results/rotor/onset_map.nc",
                 "" if ok else "the onset follows the damping of the first forward mode, set by the "
                 "bearings' direct damping against the cross-coupling")


def damping_claims(mc: xr.Dataset | None, speed_range_rpm: tuple[float, float]) -> list[Claim]:
    """Fig. 11: both physical modes' damping ratios rise with injection (mean over the operating range)."""
    if mc is None:
        return [Claim("5.4, Fig. 11", "damping ratios rise with injection", "", _verdict(None), "")]
    s = mc["speed_rpm"].values
    sel = (s >= speed_range_rpm[0]) & (s <= speed_range_rpm[1])
    sel = sel if sel.any() else np.ones_like(sel)
    rows = []
    for kind in mc["kind"].values:
        z = {str(c): float(np.nanmean(mc["damping_ratio"].sel(kind=kind, case=c).values[sel]))
             for c in mc["case"].values}
        ref = mc.attrs.get("reference_case", "passive")
        inj = [c for c in z if c not in (ref, "0 bar")]
        ok = all(z[c] > z[ref] for c in inj) if inj and np.isfinite(z[ref]) else None
        rows.append(Claim("5.4, Fig. 11", f"the damping ratio of the mode {str(kind).replace('_', ' ')} "
                          "rises with injection", "mean damping ratio over the operating range: "
                          + ", ".join(f"{c} {v:.4f}" for c, v in z.items()), _verdict(ok),
                          "results/rotor/modes_compared.nc (modes matched by MAC)",
                          "" if ok else "the mode is identified by shape in the bearing without holes; "
                          "injection changes the pads' tilt stiffness and the film's damping together"))
    return rows


def bearing_claims(passive: xr.Dataset | None, db: xr.Dataset | None, speed_rpm: float) -> list[Claim]:
    """§5.2–5.3 at one speed: injection cools the film and lowers h_min (against the passive bearing)."""
    if passive is None or db is None:
        return [Claim("5.2-5.3", "injection cools the bearing", "", _verdict(None), "")]
    s = float(db["speed_rpm"].sel(speed_rpm=speed_rpm, method="nearest"))
    pv = passive.sel(speed_rpm=s, method="nearest").isel(p_inj_bar=0)
    rows = []
    for var, unit, scale, claim, better in (
            ("T_mean", "°C", 1.0, "injection lowers the film's mean temperature", np.less),
            ("h_min", "µm", 1e6, "injection lowers the minimum film thickness (the journal is pushed)",
             np.less)):
        if var not in db or not np.isfinite(float(pv[var])):
            rows.append(Claim("5.2-5.3", claim, f"{var} not computed by this physics", _verdict(None), ""))
            continue
        vals = {f"{p:g} bar": float(db[var].sel(speed_rpm=s, p_inj_bar=p)) * scale
                for p in db["p_inj_bar"].values}
        inj = {k: v for k, v in vals.items() if k != "0 bar" and np.isfinite(v)}
        ok = all(better(v, float(pv[var]) * scale) for v in inj.values()) if inj else None
        rows.append(Claim("5.2-5.3", claim, f"at {s:.0f} rpm: passive {float(pv[var]) * scale:.1f} {unit}, "
                          + ", ".join(f"{k} {v:.1f}" for k, v in vals.items()), _verdict(ok),
                          "results/database/{bearing}{,_passive}.nc"))
    return rows


def active_claim(cl: xr.Dataset | None) -> Claim:
    """§6: a pressure set by a control loop adds damping (the closed loop's least log decrement gain)."""
    if cl is None:
        return Claim("6", "a control loop on the injection pressure is the next step", "", _verdict(None), "")
    loops = [str(v) for v in cl["loop"].values if not str(v).startswith("fixed")]
    s = cl["speed_rpm"].values
    op = (s >= float(cl.attrs.get("operating_speed_min_rpm", -np.inf))) & \
        (s <= float(cl.attrs.get("operating_speed_max_rpm", np.inf)))
    op = op if op.any() else np.ones_like(op)
    g = {lp: float(np.nanmin(cl["log_decrement_gain"].sel(loop=lp).values[op])) for lp in loops}
    gm = {lp: float(np.nanmax(cl["log_decrement_gain"].sel(loop=lp).values[op])) for lp in loops}
    ok = any(v > 0 for v in g.values()) if g else None
    return Claim("6", "active lubrication (injection pressure from a control loop) adds damping over the "
                 "operating range (at least one of the controllers)",
                 "; ".join(f"{lp}: least log decrement gain {g[lp]:+.4f} to {gm[lp]:+.4f} over the operating "
                           "speeds" for lp in loops), _verdict(ok), "results/active/closed_loop.nc",
                 "closed loop computed on isothermal bearings at μ(T_supply), against the fixed bias on the "
                 "same bearings")


def claims_markdown(claims: list[Claim]) -> list[str]:
    """The claims as a Markdown table."""
    out = ["| § | the paper | tpjb | verdict | reproduce | where they differ |", "|---|---|---|---|---|---|"]
    for c in claims:
        cell = [c.section, c.paper, c.tpjb or "—", f"**{c.verdict}**", f"`{c.source}`" if c.source else "—",
                c.note or ""]
        out.append("| " + " | ".join(x.replace("|", "/") for x in cell) + " |")
    return out


def _unbalance_by_case(files: Mapping[str, str]) -> dict[str, xr.Dataset]:
    unb = {}
    for name, f in files.items():
        if name.startswith("unbalance_") and name.endswith(".nc"):
            ds = read_result(f)
            unb[ds.attrs.get("bearing_case") or f"{ds.attrs['p_inj_bar']:g} bar"] = ds
    order = sorted(unb, key=lambda k: -1.0 if k == "passive" else float(k.split()[0]))
    return {k: unb[k] for k in order}


def schedule_markdown(sch: xr.Dataset, unb: Mapping[str, xr.Dataset], case: str, fmt: str) -> list[str]:
    """The scheduled pressure against the passive bearing and the best fixed pressure, a few speeds."""
    k = sch.attrs.get("k_sigma", 2)
    limits = f"h_min − {k:g}σ ≥ {sch.attrs.get('h_min_limit_m', np.nan) * 1e6:g} µm"
    if "T_max_limit_c" in sch.attrs:
        limits += f" and T_max + {k:g}σ ≤ {sch.attrs['T_max_limit_c']:g} °C"
    L = [f"Scheduled pressure ([active/schedule.nc](active/schedule.nc)): per speed, the injection pressure "
         f"minimising the '{sch.attrs.get('unbalance_case')}' amplitude at node "
         f"{sch.attrs.get('probe_node')} "
         f"from the surrogate, with {limits}.", "",
         "| speed [rpm] | passive [µm] | best fixed [µm] | scheduled [µm] | p_opt [bar] |",
         "|---|---|---|---|---|"]
    pu = unb.get("passive")
    for s in sch["speed_rpm"].values[:: max(1, sch.sizes["speed_rpm"] // 7)]:
        r = sch.sel(speed_rpm=s)
        a_p = np.nan
        if pu is not None:
            a = pu["amplitude_pkpk"].sel(case=case).values
            a_p = float(np.interp(s, pu["speed_rpm"].values, a)) * 1e6
        L.append(f"| {s:.0f} | {a_p:.2f} | {float(r['amplitude_best_fixed_um']):.2f} | "
                 f"{float(r['amplitude_opt_um']):.2f} | {float(r['p_inj_opt_bar']):.1f} |")
    if "confirm_speed_rpm" in sch.coords:
        checks = zip(sch["confirm_speed_rpm"].values, sch["amplitude_direct_um"].values,
                     sch["amplitude_surrogate_um"].values, strict=True)
        L += ["", "Checked by direct bearing solves at the schedule: " + "; ".join(
            f"{s:.0f} rpm: {d:.2f} µm direct against {m:.2f} µm from the surrogate"
            for s, d, m in checks) + "."]
    return L + ["", f"![schedule](active/schedule.{fmt})", ""]


def closed_loop_markdown(cl: xr.Dataset, fmt: str) -> list[str]:
    """The closed loops against their fixed bias: least log decrement, Q0, amplitude, saturation."""
    L = [f"Closed loop ([active/closed_loop.nc](active/closed_loop.nc); {cl.attrs.get('bearings', '')}):", "",
         "| loop | least log decrement (min over speeds) | Level I Q0 [MN/m] | max probe amplitude [µm] | "
         "valve saturates |", "|---|---|---|---|---|"]
    for lp in cl["loop"].values:
        r = cl.sel(loop=lp)
        L.append(f"| {lp} | {float(r['least_log_decrement'].min()):.4f} | {float(r['q0_n_m']) / 1e6:.2f} | "
                 f"{float(r['amplitude_um'].max()):.2f} | {'yes' if int(r['saturated'].max()) else 'no'} |")
    return L + ["", f"![closed loop](active/closed_loop.{fmt})", ""]


def criticals_markdown(files: Mapping[str, str], case: str) -> list[str]:
    """Campbell critical speeds against the unbalance case's response peaks, per bearing case (gap in %)."""
    L = [f"Campbell critical speeds (forward and mixed 1× crossings, AF ≥ 2.5) against the '{case}' response "
         "peaks:", "", "| case | critical speeds [rpm] | response peaks [rpm] | largest gap [%] |",
         "|---|---|---|---|"]
    for name, f in sorted(files.items()):
        if not (name.startswith("campbell_") and name.endswith(".nc")):
            continue
        cb = read_result(f)
        label = cb.attrs.get("bearing_case") or f"{cb.attrs.get('p_inj_bar', 0):g} bar"
        ub = read_result(files.get(name.replace("campbell_", "unbalance_")))
        crit = np.atleast_1d(cb.attrs.get("critical_speeds_rpm", np.array([]))).astype(float)
        peaks = []
        if ub is not None:
            text = str(ub.attrs.get(f"{case}_critical_speeds_rpm", "none"))
            peaks = [float(v) for v in text.split(",")] if text != "none" else []
        gaps = [100 * min(abs(p - c) for c in crit) / p for p in peaks] if crit.size else []
        cs = ", ".join(f"{c:.0f}" for c in crit) or "none"
        ps = ", ".join(f"{p:.0f}" for p in peaks) or "none"
        L.append(f"| {label} | {cs} | {ps} | {f'{max(gaps):.1f}' if gaps else '—'} |")
    return L + [""]


def sensitivity_markdown(ds: xr.Dataset) -> list[str]:
    """Which conclusion holds for which variant of the assumed rotor."""
    concl = [str(c) for c in ds["conclusion"].values]
    mark = {1: "holds", 0: "**fails**", -1: "—"}
    L = [f"Sensitivity to the assumed rotor ({ds.attrs.get('bounds', '')}; "
         "[rotor/sensitivity.nc](rotor/sensitivity.nc)):", "",
         "| variant | " + " | ".join(c.replace("_", " ") for c in concl) + " |",
         "|---" * (len(concl) + 1) + "|"]
    for v in ds["variant"].values:
        cells = [mark[int(ds["holds"].sel(variant=v, conclusion=c))] for c in concl]
        L.append(f"| {v} | " + " | ".join(cells) + " |")
    return L + [""]


def cases_markdown(paths: list[str], databases: list[str], *, fmt: str, case: str | None,
                   rel: object) -> list[str]:
    """The report's sections on the paper's claims and on active lubrication (empty without their files).

    ``paths``: the rotor-study, passive and active result files; ``databases``: the bearings' grid
    databases (the last one serves the rotor); ``rel``: path → link relative to the report.
    """
    files = {Path(f).name: f for f in paths}
    if "onset_map.nc" not in files and "schedule.nc" not in files:
        return []
    unb = _unbalance_by_case(files)
    om, mc = read_result(files.get("onset_map.nc")), read_result(files.get("modes_compared.nc"))
    sch = read_result(files.get("schedule.nc"))
    case = case or next((str(d.attrs["unbalance_case"]) for d in (mc, sch) if d is not None
                         and "unbalance_case" in d.attrs), "")
    op = (0.0, np.inf)
    if mc is not None:
        op = (float(mc.attrs.get("operating_speed_min_rpm", 0.0)),
              float(mc.attrs.get("operating_speed_max_rpm", np.inf)))
    passive = next((f for f in paths if f.endswith("_passive.nc") and Path(f).parent.name == "database"),
                   None)
    rows = (unbalance_claims(unb, case) if unb else []) + [onset_claim(om)] + damping_claims(mc, op)
    rows += bearing_claims(read_result(passive), read_result(databases[-1]) if databases else None, 9000.0)
    rows.append(active_claim(read_result(files.get("closed_loop.nc"))))
    L = ["## The paper's claims, answered", "",
         "Baseline: the bearing **without holes** (`passive`); `0 bar` is the bearing with its holes open at "
         "zero gauge pressure, which vents the film. Each verdict follows the rule stated in the claim; the "
         "last column names what the conclusion depends on where tpjb differs.", ""]
    L += claims_markdown(rows) + [""]
    L += criticals_markdown(files, case)
    sens = read_result(files.get("sensitivity.nc"))
    if sens is not None:
        L += sensitivity_markdown(sens)
    for name, what in (("unbalance_cases", "Fig. 9 with the passive baseline: unbalance response at the "
                        "probe, every case"),
                       ("stability_cases", "Fig. 10 without cross-coupling: least log decrement, every case"),
                       ("onset_map", "Onset map: onset speed against the cross-coupling at the impellers, "
                        "and each case's onset zone"),
                       ("modes_compared", "The two physical modes (matched by shape to the passive case): "
                        "damping ratio against speed")):
        if f"{name}.nc" in files:
            link = rel(files[name + ".nc"])  # type: ignore[operator]
            L += [f"### {name}", "", f"{what} ([{name}.nc]({link})).", "",
                  f"![{name}](rotor/{name}.{fmt})", ""]
        elif f"{name}.{fmt}" in files:
            L += [f"### {name}", "", f"{what}.", "", f"![{name}](rotor/{name}.{fmt})", ""]
    cl = read_result(files.get("closed_loop.nc"))
    if sch is not None or cl is not None:
        L += ["## Active lubrication: passive, fixed, scheduled, closed loop", ""]
    if sch is not None:
        L += schedule_markdown(sch, unb, case, fmt)
    if cl is not None:
        L += closed_loop_markdown(cl, fmt)
    return L


__all__ = ["sensitivity_markdown", "criticals_markdown", "cases_markdown", "schedule_markdown",
           "closed_loop_markdown", "Claim", "peak", "unbalance_claims", "onset_claim", "damping_claims",
           "bearing_claims", "active_claim", "claims_markdown", "read_result"]
