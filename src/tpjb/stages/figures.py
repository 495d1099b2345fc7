"""The pipeline's paper figures: the counterparts of the paper's Figs 6-11 and the mode shapes at
the critical speeds, into one directory. Rotor result files are told apart by their ``kind``
attribute (``campbell``, ``stability``, ``unbalance``; :mod:`tpjb.export`)."""

from __future__ import annotations

import logging
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

log = logging.getLogger(__name__)


def _saver(out: Path, fmt: str, dpi: int) -> Any:
    def save(fig: Any, name: str) -> None:
        from matplotlib import pyplot as plt

        fig.savefig(out / f"{name}.{fmt}", dpi=dpi)
        plt.close(fig)
        log.info("wrote %s", name)

    return save


def mode_shape_figures(save: Any, campbell: Sequence[Any], rotor_file: str, sources: Mapping[str, str],
                       bearing_nodes: Mapping[str, Sequence[int]], *, reduced: bool, n_modes: int) -> None:
    """The mode shapes at each pressure's critical speeds (the Campbell files' ``critical_speeds_rpm``)."""
    from tpjb.plots.rotor import speeds_mode_shapes_figure
    from tpjb.rotor.sources import load_sources, rotor_system

    loaded = load_sources(dict(sources))
    for ds in campbell:
        bar = float(ds.attrs.get("p_inj_bar", 0.0))
        _, system = rotor_system(rotor_file, loaded, bearing_nodes, bar, reduced=reduced)
        speeds = [float(n) for n in np.atleast_1d(ds.attrs.get("critical_speeds_rpm", []))]
        save(speeds_mode_shapes_figure(system, speeds, bar, reduced=reduced, n_modes=n_modes + 4,
                                       title=f"Mode shapes at the critical speeds, {bar:g} bar"),
             f"mode_shapes_pinj~{int(round(bar * 100))}")


def paper_figures(out: str | Path, *, fields: Sequence[str], database_file: str, surrogate_file: str,
                  rotor: Sequence[str], field_speeds_rpm: Sequence[float], fmt: str, dpi: int,
                  rotor_file: str | None = None, sources: Mapping[str, str] | None = None,
                  bearing_nodes: Mapping[str, Sequence[int]] | None = None, reduced: bool = False,
                  n_modes: int = 4, compared_file: str | None = None) -> None:
    """Write Figs 6-8 (fields, performance), the coefficients against speed, Figs 9-11 from the rotor
    files and, given ``rotor_file`` and ``sources``, the mode shapes at the critical speeds;
    ``compared_file``: the grid with another film wall model (``grid.compare_film_walls``), drawn
    dashed in Fig. 8."""
    from tpjb import database, surrogate
    from tpjb.plots import paper

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    save = _saver(out, fmt, dpi)
    points = [database.read(f) for f in fields]
    for k, speed in enumerate(field_speeds_rpm):
        by_p = {float(ds["p_inj_bar"]): ds for ds in points if abs(float(ds["speed_rpm"]) - speed) < 0.5}
        save(paper.fields_figure(by_p, speed), f"fig{6 + k:02d}_fields_{int(speed)}rpm")
    db = database.read(database_file)
    compared = database.read(compared_file) if compared_file else None
    save(paper.performance_figure(db, compared), "fig08_performance")
    save(paper.coefficients_figure(db, surrogate.load(surrogate_file)), "coefficients_vs_speed")
    results = [database.read(f) for f in rotor]
    by_kind = {k: [ds for ds in results if ds.attrs.get("kind") == k]
               for k in ("campbell", "stability", "unbalance")}
    if by_kind["unbalance"]:
        save(paper.unbalance_figure(by_kind["unbalance"]), "fig09_unbalance")
    if by_kind["stability"]:
        save(paper.stability_figure(by_kind["stability"]), "fig10_stability")
    if by_kind["campbell"]:
        save(paper.damping_figure(by_kind["campbell"]), "fig11_damping_ratios")
    if not results:
        log.warning("no rotor results (rotor.file not configured): Figs 9-11 not drawn")
    if by_kind["campbell"] and rotor_file is not None and sources is not None:
        mode_shape_figures(save, by_kind["campbell"], rotor_file, sources, bearing_nodes or {},
                           reduced=reduced, n_modes=n_modes)
