"""paper_figures: the counterparts of the paper's Figs 6-11 in results/figures/."""
from pathlib import Path

from tpjb.pipeline_job import start_job

snakemake = globals()["snakemake"]  # injected by the script: directive
log = start_job(snakemake, "paper_figures", threads=False)

from tpjb import database, surrogate  # noqa: E402
from tpjb.plots import paper  # noqa: E402

p = snakemake.params
out = Path(snakemake.output[0])
out.mkdir(parents=True, exist_ok=True)


def save(fig, name):
    fig.savefig(out / f"{name}.{p.fmt}", dpi=p.dpi)
    log.info("wrote %s", name)


points = [database.read(f) for f in snakemake.input.fields]
for k, speed in enumerate(p.field_speeds_rpm):
    by_p = {float(ds["p_inj_bar"]): ds for ds in points if abs(float(ds["speed_rpm"]) - speed) < 0.5}
    save(paper.fields_figure(by_p, speed), f"fig{6 + k:02d}_fields_{int(speed)}rpm")
db = database.read(snakemake.input.database)
compared = database.read(snakemake.input.compared) if "compared" in snakemake.input.keys() else None
save(paper.performance_figure(db, compared), "fig08_performance")
save(paper.coefficients_figure(db, surrogate.load(snakemake.input.surrogate)), "coefficients_vs_speed")
rotor = [database.read(f) for f in snakemake.input.rotor]
camp = [ds for ds, f in zip(rotor, snakemake.input.rotor, strict=True) if "campbell" in Path(f).name]
stab = [ds for ds, f in zip(rotor, snakemake.input.rotor, strict=True) if "stability" in Path(f).name]
unb = [ds for ds, f in zip(rotor, snakemake.input.rotor, strict=True) if "unbalance" in Path(f).name]
if unb:
    save(paper.unbalance_figure(unb), "fig09_unbalance")
if stab:
    save(paper.stability_figure(stab), "fig10_stability")
if camp:
    save(paper.damping_figure(camp), "fig11_damping_ratios")
if not rotor:
    log.warning("no rotor results (rotor.file not configured): Figs 9-11 not drawn")
if camp and "rotor_file" in snakemake.input.keys():
    # the mode shapes at each pressure's critical speeds (the Campbell files' critical_speeds_rpm)
    import numpy as np
    from matplotlib import pyplot as plt

    from tpjb import export
    from tpjb.plots.rotor import speeds_mode_shapes_figure

    sources = export.load_sources({b: snakemake.input[f"source_{b}"] for b in p.bearing_nodes})
    for ds in camp:
        bar = float(ds.attrs.get("p_inj_bar", 0.0))
        _, system = export.rotor_system(snakemake.input.rotor_file, sources, p.bearing_nodes, bar,
                                        reduced=p.reduced)
        speeds = [float(n) for n in np.atleast_1d(ds.attrs.get("critical_speeds_rpm", []))]
        fig = speeds_mode_shapes_figure(system, speeds, bar, reduced=p.reduced, n_modes=p.n_modes + 4,
                                        title=f"Mode shapes at the critical speeds, {bar:g} bar")
        save(fig, f"mode_shapes_pinj~{int(round(bar * 100))}")
        plt.close(fig)
