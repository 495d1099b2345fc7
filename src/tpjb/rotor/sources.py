"""The rotor's stored coefficient sources: coefficient databases and surrogate files.

A coefficient database (``results/database/{bearing}.nc``, :mod:`tpjb.database`, ``kind =
"database"``) holds the full coefficient sets with pad DOFs (``K_full``, ``C_full``, ``M_full``,
dims ``speed_rpm, p_inj_bar, dof_row, dof_col``) and the synchronously reduced 2×2 sets
(``K_reduced``, ``C_reduced``) on a speed × injection-pressure grid, for one static load. A
surrogate file (:mod:`tpjb.surrogate`, ``kind = "surrogate"``) predicts the reduced sets anywhere.

* :class:`GridBearing` — a bearing model interpolating a database bilinearly in (speed, pressure)
  over its converged points, held and warned (:class:`~tpjb.rotor.bearings.ExtrapolationWarning`,
  once per bearing and side) outside the stored range;
* :func:`database_bearing`, :func:`rotor_bearing_model` — bearing models from a database Dataset
  (the latter at one stored pressure, or from a surrogate);
* :func:`read_source`, :func:`load_sources`, :func:`model_from_file` — files to sources and models,
  told apart by their ``kind`` attribute (``database``, ``surrogate``, ``solved``: one point file,
  whose coefficient set :func:`solved_bearing` uses at every speed; files written before ``kind``
  existed by their layout);
* :func:`rotor_system` — a rotor file's rotor on bearing models from such sources.

The database is computed for one static load (attribute ``load_n``); a rotor that puts a
different load on the bearing gets the stored coefficients, with one warning.
"""

from __future__ import annotations

import logging
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr

from tpjb.coefficients import BearingCoefficients
from tpjb.io.netcdf import read_netcdf
from tpjb.rotor.bearings import FullSetBearing, SurrogateBearing, TabulatedBearing, _interp, held, warn_load

log = logging.getLogger(__name__)

#: ``kind`` attribute of a coefficient database file.
DATABASE_KIND = "database"
#: ``kind`` attribute of a surrogate file.
SURROGATE_KIND = "surrogate"
#: ``kind`` attribute of one solved operating point (a pipeline point file).
SOLVED_KIND = "solved"
@dataclass
class GridBearing:
    """Coefficient sets on a speed × injection-pressure grid, interpolated bilinearly.

    Along each stored pressure the sets are interpolated linearly in speed over that pressure's
    converged points; between the two stored pressures that bracket the one asked, linearly in
    pressure. At a stored point the stored set is returned exactly.

    Attributes
    ----------
    dofs : coordinate names (``x, y`` then pad coordinates)
    speeds_rpm : (n,) ascending [rpm]
    pressures_bar : (m,) ascending [bar]
    K, C, M : (n, m, d, d) [N/m, N s/m, kg] (NaN where a point failed)
    ok : (n, m) converged mask
    load_n : the static load the sets were computed for [N] (None: unknown)
    label : name in messages (the file)
    B : (n, m, d, n_pads) control coefficients ∂Q/∂P_inj per pad [N/Pa] (``B_inj_full`` of an
        isothermal database), or None
    """

    dofs: tuple[str, ...]
    speeds_rpm: np.ndarray
    pressures_bar: np.ndarray
    K: np.ndarray
    C: np.ndarray
    M: np.ndarray
    ok: np.ndarray
    load_n: float | None = None
    label: str = "bearing database"
    B: np.ndarray | None = None
    _warned: set = field(default_factory=set, repr=False)

    def __post_init__(self) -> None:
        empty = [f"{p:g}" for j, p in enumerate(self.pressures_bar) if not self.ok[:, j].any()]
        if empty:
            raise ValueError(f"{self.label}: no converged point at p_inj_bar = {', '.join(empty)} bar")

    def _column(self, j: int, speed: float, tables: tuple[np.ndarray, ...]) -> list[np.ndarray]:
        ok = self.ok[:, j]
        sp = self.speeds_rpm[ok]
        s = min(max(speed, sp[0]), sp[-1])
        return [_interp(sp, a[ok, j], s) for a in tables]

    def _at(self, speed_rpm: float, load_n: float, p_inj_bar: float,
            tables: tuple[np.ndarray, ...]) -> list[np.ndarray]:
        """``tables`` interpolated bilinearly at (speed, pressure), held and warned outside."""
        warn_load(load_n, self.load_n, self.label, self._warned)
        conv = self.speeds_rpm[self.ok.any(axis=1)]
        s = held(float(speed_rpm), float(conv[0]), float(conv[-1]), "speed", "rpm", self.label, self._warned)
        pr = self.pressures_bar
        p = held(float(p_inj_bar), float(pr[0]), float(pr[-1]), "p_inj_bar", "bar", self.label, self._warned)
        j = int(np.clip(np.searchsorted(pr, p) - 1, 0, max(pr.size - 2, 0)))
        lo = self._column(j, s, tables)
        if pr.size == 1 or p == pr[j]:
            return lo
        w = (p - pr[j]) / (pr[j + 1] - pr[j])
        hi = self._column(j + 1, s, tables)
        return [(1 - w) * a + w * b for a, b in zip(lo, hi, strict=True)]

    def coefficients(self, speed_rpm: float, load_n: float, p_inj_bar: float) -> BearingCoefficients:
        """The interpolated set at speed [rpm] and injection pressure [bar] (``load_n`` only checked)."""
        K, C, M = self._at(speed_rpm, load_n, p_inj_bar, (self.K, self.C, self.M))
        return BearingCoefficients(dofs=self.dofs, K=K, C=C, M=M)

    def control(self, speed_rpm: float, load_n: float, p_inj_bar: float) -> Any:
        """The interpolated control coefficients (:class:`tpjb.bearing.control.ControlCoefficients`,
        with K the full stiffness set) at speed [rpm] and injection pressure [bar]."""
        from tpjb.bearing.control import ControlCoefficients

        if self.B is None:
            raise ValueError(f"{self.label}: no control coefficients (B_inj_full; an isothermal database "
                             "of a bearing with holes has them)")
        K, B = self._at(speed_rpm, load_n, p_inj_bar, (self.K, self.B))
        return ControlCoefficients(dofs=self.dofs, B=B, K=K)


@dataclass
class SurrogateControlBearing(SurrogateBearing):
    """A :class:`~tpjb.rotor.bearings.SurrogateBearing` whose surrogate also predicts the control
    coefficients (``B_inj_reduced``: the journal rows with the pad coordinates condensed,
    :func:`tpjb.surrogate.with_control_outputs`), served with the reduced 2×2 sets."""

    @property
    def B(self) -> str:
        """The predicted control variable (not None: the closed loop may use :meth:`control`)."""
        return "B_inj_reduced"

    def control(self, speed_rpm: float, load_n: float, p_inj_bar: float) -> Any:
        """:class:`tpjb.bearing.control.ControlCoefficients` on dofs ``("x", "y")`` at speed [rpm] and
        pressure [bar]: B the predicted ``B_inj_reduced`` [N/Pa], K the predicted ``K_reduced``
        [N/m]; held at the training box like :meth:`coefficients` (which warns)."""
        from tpjb.bearing.control import ControlCoefficients

        x = np.clip([float(speed_rpm), float(p_inj_bar)], self.predictor.x_lo, self.predictor.x_hi)
        ds = self.predictor.predict(speed_rpm=x[0], p_inj_bar=x[1])
        B = np.asarray(ds[self.B].transpose("row", "pad").values, dtype=float)
        K = np.asarray(ds["K_reduced"].transpose("row", "col").values, dtype=float)
        return ControlCoefficients(dofs=("x", "y"), B=B, K=K)


def surrogate_bearing(sur: Any, *, load_n: float | None = None, label: str = "surrogate") -> SurrogateBearing:
    """The rotor's bearing model of a surrogate: with its control coefficients where it learned them."""
    cls = SurrogateControlBearing if "B_inj_reduced" in getattr(sur, "layout", {}) else SurrogateBearing
    return cls(sur, load_n=load_n, label=label)


def _stored_load(ds: Any) -> float | None:
    try:
        return float(ds.attrs["load_n"])
    except (KeyError, TypeError, ValueError):
        return None


def database_bearing(ds: xr.Dataset, *, reduced: bool = False,
                     label: str = "bearing database") -> GridBearing:
    """A :class:`GridBearing` from a grid database (dims ``speed_rpm``, ``p_inj_bar``).

    ``reduced`` (or a database without ``K_full``): the 2×2 reduced sets (no pad DOFs, M = 0)."""
    if "speed_rpm" not in ds.dims or "p_inj_bar" not in ds.dims:
        raise ValueError(f"{label}: expected a grid database with dims speed_rpm and p_inj_bar")
    ds = ds.sortby("speed_rpm").sortby("p_inj_bar")
    ok = ds["converged"].transpose("speed_rpm", "p_inj_bar").values.astype(bool)
    B = None
    if reduced or "K_full" not in ds:
        K = ds["K_reduced"].transpose("speed_rpm", "p_inj_bar", "row", "col").values.astype(float)
        C = ds["C_reduced"].transpose("speed_rpm", "p_inj_bar", "row", "col").values.astype(float)
        M = np.zeros_like(K)
        dofs: tuple[str, ...] = ("x", "y")
    else:
        dims = ("speed_rpm", "p_inj_bar", "dof_row", "dof_col")
        K, C, M = (ds[f"{k}_full"].transpose(*dims).values.astype(float) for k in ("K", "C", "M"))
        dofs = tuple(str(d) for d in ds["dof_row"].values)
        if "B_inj_full" in ds:
            B = ds["B_inj_full"].transpose("speed_rpm", "p_inj_bar", "dof_row", "pad").values.astype(float)
    ok &= np.isfinite(K).all(axis=(2, 3)) & np.isfinite(C).all(axis=(2, 3))
    return GridBearing(dofs=dofs, speeds_rpm=ds["speed_rpm"].values.astype(float),
                       pressures_bar=ds["p_inj_bar"].values.astype(float), K=K, C=C, M=M, ok=ok,
                       load_n=_stored_load(ds), label=label, B=B)


def at_pressure(ds: xr.Dataset, p_inj_bar: float) -> xr.Dataset:
    """The converged points of a grid database at one stored injection pressure [bar]."""
    if "p_inj_bar" not in ds.dims:
        raise ValueError("expected a grid database with a p_inj_bar dimension")
    avail = ds["p_inj_bar"].values
    j = int(np.argmin(np.abs(avail - p_inj_bar)))
    if abs(avail[j] - p_inj_bar) > 1e-9:
        raise ValueError(f"p_inj_bar = {p_inj_bar} is not in the database (has {list(avail)})")
    sub = ds.isel(p_inj_bar=j)
    ok = sub["converged"].values.astype(bool)
    if ok.sum() < 1:
        raise ValueError(f"no converged point at p_inj_bar = {p_inj_bar}")
    return sub.isel(speed_rpm=np.flatnonzero(ok))


def rotor_bearing_model(source: Any, p_inj_bar: float, *, reduced: bool = False) -> Any:
    """A :mod:`tpjb.rotor` bearing model from a database (grid Dataset), a solved point file
    (``kind = "solved"``: its one coefficient set at every speed and pressure, :func:`solved_bearing`)
    or a surrogate.

    Parameters
    ----------
    source : grid database or solved point Dataset, or a :class:`tpjb.surrogate.Surrogate`.
    p_inj_bar : injection pressure [bar] of the database column to use (a surrogate takes the
        pressure at each call instead, from the rotor analysis).
    reduced : with a database, use the 2×2 reduced sets (``TabulatedBearing``) instead of the full
        sets with pad DOFs (``FullSetBearing``). A surrogate always gives reduced 2×2 sets.
    """
    if not isinstance(source, xr.Dataset):
        return surrogate_bearing(source)
    if file_kind(source) == SOLVED_KIND:
        return solved_bearing(source, str(source.attrs.get("source", "solved point")))
    sub = at_pressure(source, p_inj_bar)
    speeds = sub["speed_rpm"].values.astype(float)
    if reduced or "K_full" not in sub:
        return TabulatedBearing(speeds_rpm=speeds,
                                K=sub["K_reduced"].transpose("speed_rpm", "row", "col").values,
                                C=sub["C_reduced"].transpose("speed_rpm", "row", "col").values)
    dofs = tuple(str(d) for d in sub["dof_row"].values)

    def full(k: str, i: int) -> np.ndarray:
        return sub[f"{k}_full"].isel(speed_rpm=i).transpose("dof_row", "dof_col").values

    sets = tuple(BearingCoefficients(dofs=dofs, K=full("K", i), C=full("C", i), M=full("M", i))
                 for i in range(speeds.size))
    return FullSetBearing(sets=sets, speeds_rpm=tuple(speeds))


def solved_bearing(ds: xr.Dataset, label: str = "solved point") -> FullSetBearing:
    """The coefficient set of one solved point file (``kind = "solved"``), used at every speed and
    pressure (``ValueError`` for a point that did not converge)."""
    if not int(ds["converged"]) or "K_full" not in ds:
        raise ValueError(f"{label}: the point did not converge (no coefficient set)")
    dofs = tuple(str(d) for d in ds["dof_row"].values)
    full = {k: ds[f"{k}_full"].transpose("dof_row", "dof_col").values.astype(float) for k in ("K", "C", "M")}
    return FullSetBearing(sets=(BearingCoefficients(dofs=dofs, **full),),
                          speeds_rpm=(float(ds["speed_rpm"]),))


def file_kind(ds: xr.Dataset) -> str:
    """The file's ``kind`` attribute (``"database"``, ``"surrogate"``, ``"solved"``, ...); older
    files without one: ``"surrogate"`` or ``"database"`` by their layout, else ``"unknown"``."""
    kind = str(ds.attrs.get("kind", ""))
    if kind:
        return kind
    if "x_train" in ds and "theta" in ds:
        return SURROGATE_KIND
    return DATABASE_KIND if "speed_rpm" in ds.dims and "p_inj_bar" in ds.dims else "unknown"


def read_source(path: str | Path) -> tuple[str, Any]:
    """(kind, Dataset or :class:`tpjb.surrogate.Surrogate`) of a database, surrogate or solved file."""
    data = read_netcdf(path)
    kind = file_kind(data)
    if kind == SURROGATE_KIND:
        from tpjb.surrogate import from_dataset

        return kind, from_dataset(data, source=path)
    return kind, data


def load_sources(files: Mapping[str, str]) -> dict[str, Any]:
    """Bearing name → Dataset (database or solved point file) or Surrogate (surrogate file), by the
    file's ``kind``."""
    return {name: read_source(path)[1] for name, path in files.items()}


def model_from_source(kind: str, source: Any, label: str, *, reduced: bool = False) -> Any:
    """A bearing model from :func:`read_source`'s result; ``ValueError`` for any other file kind."""
    if kind == SURROGATE_KIND:
        return surrogate_bearing(source, load_n=_stored_load(source), label=label)
    if kind == SOLVED_KIND:
        return solved_bearing(source, label)
    if kind != DATABASE_KIND:
        raise ValueError(f"{label}: kind {kind!r} is not a coefficient database, a surrogate or a solved "
                         "point")
    return database_bearing(source, reduced=reduced, label=label)


def model_from_file(path: str | Path, *, reduced: bool = False, expect: str | None = None) -> Any:
    """The bearing model of a database or surrogate file (``expect``: the kind it must be)."""
    kind, src = read_source(path)
    if expect is not None and kind != expect:
        raise ValueError(f"{path}: kind is {kind!r}, not a {expect} file")
    return model_from_source(kind, src, Path(path).name, reduced=reduced)


def rotor_system(rotor_file: str | Path | Any, sources: Mapping[str, Any],
                 bearing_nodes: Mapping[str, Sequence[int]], p_inj_bar: float, *,
                 reduced: bool = False) -> tuple[Any, Any]:
    """The rotor of ``rotor_file`` on bearing models built from databases, solved points or surrogates.

    Parameters
    ----------
    rotor_file : rotor YAML, or an already loaded ``tpjb.config.rotor.RotorFile``.
    sources : bearing name → grid database or solved point Dataset, or :class:`tpjb.surrogate.Surrogate`
        (:func:`load_sources`).
    bearing_nodes : bearing name → rotor nodes it serves; supports at other nodes keep the rotor
        file's own model (a ``file:`` bearing there is solved on demand).
    p_inj_bar : injection pressure [bar] (database column; surrogates get it per call).
    reduced : 2×2 reduced sets instead of full sets with pad DOFs (databases only).

    Returns
    -------
    (``tpjb.config.rotor.RotorFile``, ``tpjb.rotor.RotorSystem``)
    """
    from tpjb.config.rotor import load_rotor
    from tpjb.rotor import RotorSystem, Support

    rf = load_rotor(rotor_file) if isinstance(rotor_file, (str, Path)) else rotor_file
    models = {b: rotor_bearing_model(src, p_inj_bar, reduced=reduced) for b, src in sources.items()}
    node_to = {int(n): b for b, nodes in bearing_nodes.items() for n in nodes}
    supports = []
    for spec, sup in zip(rf.bearings, rf.supports(), strict=True):
        if spec.node in node_to:
            supports.append(Support(node=sup.node, model=models[node_to[spec.node]], name=sup.name,
                                    carries_load=sup.carries_load))
            log.info("node %d: %s from %s", spec.node, type(supports[-1].model).__name__, node_to[spec.node])
        else:
            supports.append(sup)
            log.info("node %d: rotor file's own model %s", spec.node, type(sup.model).__name__)
    return rf, RotorSystem(rf.rotor, supports, zeta=rf.damping_ratio)
