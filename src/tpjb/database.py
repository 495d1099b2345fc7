"""Coefficient database: bearing solutions over (speed, injection pressure) as xarray/NetCDF.

The database is built from the JSON dictionaries of docs/contracts.md (``result.to_json_dict()`` or a
``tpjb solve --out`` file), so it does not depend on the solver's internals. Three layers:

``point_dataset``
    one operating point (one ``tpjb solve``) as a Dataset with scalar coordinates ``speed_rpm`` and
    ``p_inj_bar``; a failed point (not converged, or an exception) keeps its place with
    ``converged = 0`` and the message in the ``error`` attribute.
``combine_points``
    many points along a ``point`` dimension (scattered designs, e.g. for the surrogate).
``to_grid``
    the points that lie on a full speed × pressure grid, as dims ``(speed_rpm, p_inj_bar)``.

Naming: the JSON key without its unit suffix (``h_min_m`` → ``h_min``); the unit goes into the
``units`` attribute (UDUNITS spelling), a ``long_name`` beside it. ``K_reduced`` and ``C_reduced``
have dims ``(row, col)`` with coordinates ``x``, ``y``; the full matrices have dims
``(dof_row, dof_col)`` labelled by the ``dofs`` names. Where ``converged`` is 0 every physical
variable is NaN (masked); the raw values of a non-converged solve are kept with the prefix
``raw_`` only in the point file, for diagnosis.

Global attributes carry what reproduces any point with ``tpjb solve``: ``bearing_file``,
``load_n``, ``load_angle_deg``, ``physics``, ``modes_per_pad``, ``cavitation``, ``mesh`` (JSON),
``viscosity_pa_s`` (JSON, ``null`` for temperature-dependent viscosity), plus the CF attributes
``Conventions``, ``title``, ``source``, ``history`` (no wall-clock time: files are compared by
tests), ``config_hash`` and ``tpjb_version``. A grid database (:func:`to_grid`) carries
``kind = "database"`` (a surrogate file carries ``kind = "surrogate"``).
"""

from __future__ import annotations

import hashlib
import json
import logging
import math
import time
import traceback
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr

from tpjb import __version__

log = logging.getLogger(__name__)

CONVENTIONS = "CF-1.10"
#: The ``kind`` attribute of a grid database.
KIND = "database"


@dataclass(frozen=True)
class Variable:
    """How one JSON key of the solver result becomes a database variable."""

    key: str  # JSON key (docs/contracts.md)
    name: str  # database variable name
    units: str  # UDUNITS string
    long_name: str
    kind: str = "scalar"  # scalar | axis | pad | matrix2 | full


VARIABLES: tuple[Variable, ...] = (
    Variable("journal_position_m", "journal_position", "m",
             "journal centre position in the bearing frame (x horizontal, y up)", "axis"),
    Variable("eccentricity_ratio", "eccentricity_ratio", "1",
             "eccentricity ratio e/C_b (assembled clearance)"),
    Variable("attitude_angle_deg", "attitude_angle", "degree",
             "attitude angle from the load direction to the journal displacement, positive with rotation"),
    Variable("h_min_m", "h_min", "m", "minimum film thickness"),
    Variable("p_max_pa", "p_max", "Pa", "maximum film pressure"),
    Variable("T_max_c", "T_max", "degree_Celsius", "maximum film temperature"),
    Variable("T_mean_c", "T_mean", "degree_Celsius", "mean film temperature"),
    Variable("T_pad_max_c", "T_pad_max", "degree_Celsius", "peak pad metal temperature (ETHD)"),
    Variable("power_loss_w", "power_loss", "W", "friction power loss"),
    Variable("flow_side_m3_s", "flow_side", "m3 s-1", "side leakage flow"),
    Variable("flow_injected_m3_s", "flow_injected", "m3 s-1", "flow injected through the pad holes"),
    Variable("pad_tilt_rad", "pad_tilt", "rad", "pad tilt angle about the pivot line", "pad"),
    Variable("K_reduced_n_m", "K_reduced", "N m-1",
             "synchronously reduced stiffness coefficients (f = f0 - K q - C dq/dt)", "matrix2"),
    Variable("C_reduced_n_s_m", "C_reduced", "N s m-1",
             "synchronously reduced damping coefficients (f = f0 - K q - C dq/dt)", "matrix2"),
    Variable("K_full", "K_full", "1",
             "full stiffness matrix over journal and pad coordinates (SI, per dof: N/m, N, N m/rad, ...)",
             "full"),
    Variable("C_full", "C_full", "1",
             "full damping matrix over journal and pad coordinates (SI, per dof: N s/m, ...)", "full"),
    Variable("M_full", "M_full", "1",
             "full mass matrix over journal and pad coordinates (pad modal masses; tilt: kg m2)", "full"),
)
VARIABLE_BY_NAME = {v.name: v for v in VARIABLES}

#: Attributes that, with speed and injection pressure, reproduce a point with ``tpjb solve``.
REPRO_ATTRS = ("bearing_file", "load_n", "load_angle_deg", "physics", "modes_per_pad", "cavitation",
               "mesh", "viscosity_pa_s")

AXES = ["x", "y"]


# ----------------------------------------------------------------------------------------------
# attributes


def config_hash(settings: Mapping[str, Any]) -> str:
    """Short SHA-256 of a settings mapping (sorted-key JSON), to tell databases apart."""
    text = json.dumps(settings, sort_keys=True, default=str)
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def global_attrs(*, bearing_file: str, load_n: float, load_angle_deg: float = 270.0,
                 physics: str = "ethd", modes_per_pad: int = 1, cavitation: str = "gumbel",
                 mesh: Mapping[str, Any] | None = None, viscosity_pa_s: float | None = None,
                 title: str = "tpjb bearing coefficient database",
                 extra: Mapping[str, Any] | None = None) -> dict[str, Any]:
    """Global attributes of a point file or database (CF + what reproduces a point).

    Parameters
    ----------
    bearing_file : path of the bearing YAML, as passed to ``tpjb solve``.
    load_n : static load on the bearing [N].
    load_angle_deg : direction the load acts in [deg from +x], 270 = −y.
    physics, modes_per_pad, cavitation : solver options (docs/contracts.md).
    mesh : film/pad mesh override (``None``: the bearing file's ``mesh:`` block).
    viscosity_pa_s : constant viscosity for isothermal runs [Pa s], ``None`` otherwise.
    extra : further attributes (must be NetCDF-compatible: str, int, float).
    """
    repro = {"bearing_file": str(bearing_file), "load_n": float(load_n),
             "load_angle_deg": float(load_angle_deg), "physics": str(physics),
             "modes_per_pad": int(modes_per_pad), "cavitation": str(cavitation),
             "mesh": json.dumps(dict(mesh) if mesh else None, sort_keys=True),
             "viscosity_pa_s": json.dumps(viscosity_pa_s)}
    attrs: dict[str, Any] = {
        "Conventions": CONVENTIONS,
        "title": title,
        "source": f"tpjb {__version__} (tpjb.bearing.solve_point)",
        "history": f"created by tpjb {__version__} tpjb.database",
        "references": "Cerda Varela & Santos (2012), Mechanics & Industry 13, 17-30",
        "tpjb_version": __version__,
        **repro,
        "config_hash": config_hash(repro),
    }
    if extra:
        attrs.update(extra)
    return attrs


def solve_command(attrs: Mapping[str, Any], speed_rpm: float, p_inj_bar: float) -> str:
    """The ``tpjb solve`` command line that reproduces one point of a database with ``attrs``."""
    cmd = (f"tpjb solve {attrs['bearing_file']} --speed-rpm {speed_rpm:g} --load-n {attrs['load_n']:.12g} "
           f"--load-angle-deg {attrs['load_angle_deg']:g} --p-inj-bar {p_inj_bar:g} "
           f"--physics {attrs['physics']} --modes-per-pad {attrs['modes_per_pad']} "
           f"--cavitation {attrs['cavitation']}")
    visc = json.loads(attrs.get("viscosity_pa_s", "null"))
    if visc is not None and attrs["physics"] == "isothermal":      # thd/ethd compute μ(T)
        cmd += f" --viscosity-pa-s {visc:g}"
    mesh = json.loads(attrs.get("mesh", "null"))
    if mesh:
        cmd += f"  # mesh override {mesh} (tpjb.config.load_bearing(..., mesh=...))"
    return cmd


# ----------------------------------------------------------------------------------------------
# one point


def _as_float(value: Any) -> float:
    return float("nan") if value is None else float(value)


def point_dataset(result: Mapping[str, Any] | None, *, speed_rpm: float, p_inj_bar: float,
                  attrs: Mapping[str, Any] | None = None, error: str | None = None,
                  fields: Mapping[str, Any] | None = None) -> xr.Dataset:
    """One solved operating point as a Dataset.

    Parameters
    ----------
    result : the solver's JSON dictionary (docs/contracts.md); ``None`` when the solve raised.
    speed_rpm : journal speed [rpm].
    p_inj_bar : injection pressure [bar].
    attrs : global attributes (see :func:`global_attrs`).
    error : message of the exception that stopped the solve; forces ``converged = 0``.
    fields : optional nodal fields for plots, name → ``xarray.DataArray`` (stored as given, with
        the prefix ``field_``).

    Returns
    -------
    Dataset with scalar coordinates ``speed_rpm``, ``p_inj_bar``; variables as in
    :data:`VARIABLES` plus ``converged`` (int8), ``iterations`` and ``wall_time``. Physical
    variables are NaN when the point did not converge; their raw values stay as ``raw_<name>``.
    """
    result = dict(result or {})
    converged = bool(result.get("converged", False)) and error is None
    data_vars: dict[str, xr.DataArray] = {}
    dofs = [str(d) for d in result.get("dofs") or []]
    for var in VARIABLES:
        value = result.get(var.key)
        if var.kind == "scalar":
            da = xr.DataArray(_as_float(value))
        elif var.kind == "axis":
            arr = np.full(2, np.nan) if value is None else np.asarray(value, dtype=float).reshape(2)
            da = xr.DataArray(arr, dims=["axis"], coords={"axis": AXES})
        elif var.kind == "pad":
            if value is None:
                continue
            arr = np.asarray(value, dtype=float).reshape(-1)
            da = xr.DataArray(arr, dims=["pad"], coords={"pad": np.arange(1, arr.size + 1)})
        elif var.kind == "matrix2":
            arr = np.full((2, 2), np.nan) if value is None else np.asarray(value, dtype=float).reshape(2, 2)
            da = xr.DataArray(arr, dims=["row", "col"], coords={"row": AXES, "col": AXES})
        else:  # full
            if value is None or not dofs:
                continue
            arr = np.asarray(value, dtype=float).reshape(len(dofs), len(dofs))
            da = xr.DataArray(arr, dims=["dof_row", "dof_col"], coords={"dof_row": dofs, "dof_col": dofs})
        da.attrs = {"units": var.units, "long_name": var.long_name}
        data_vars[var.name] = da if converged else xr.full_like(da, np.nan)
        if not converged and value is not None:
            data_vars["raw_" + var.name] = da.assign_attrs(
                long_name=var.long_name + " (raw value of a non-converged solve)")
    data_vars["converged"] = xr.DataArray(
        np.int8(converged), attrs={"units": "1", "long_name": "solver converged (1) or not (0)",
                                   "flag_values": np.array([0, 1], dtype=np.int8),
                                   "flag_meanings": "not_converged converged"})
    data_vars["iterations"] = xr.DataArray(
        np.int32(result.get("iterations") or 0), attrs={"units": "1", "long_name": "solver iterations"})
    data_vars["wall_time"] = xr.DataArray(
        _as_float(result.get("wall_time_s")), attrs={"units": "s", "long_name": "solver wall time"})
    for name, field in (fields or {}).items():
        data_vars["field_" + name] = field
    ds = xr.Dataset(data_vars)
    ds = ds.assign_coords(
        speed_rpm=xr.DataArray(float(speed_rpm), attrs={"units": "1/min", "long_name": "journal speed"}),
        p_inj_bar=xr.DataArray(float(p_inj_bar), attrs={"units": "bar", "long_name": "injection pressure"}),
    )
    ds.attrs = dict(attrs or {})
    ds.attrs["converged"] = int(converged)
    if error is not None:
        ds.attrs["error"] = str(error)
    elif not converged:
        why = (result or {}).get("message") if isinstance(result, Mapping) else None
        ds.attrs["error"] = f"solver did not converge: {why}" if why else "solver did not converge"
    if isinstance(result, Mapping) and result.get("message"):
        ds.attrs["solver_message"] = str(result["message"])
    return ds


def solve_point_dataset(bearing_file: str | Path, *, speed_rpm: float, p_inj_bar: float, load_n: float,
                        load_angle_deg: float = 270.0, physics: str = "ethd", modes_per_pad: int = 1,
                        cavitation: str = "gumbel", mesh: Mapping[str, Any] | None = None,
                        viscosity_pa_s: float | None = None, force_failure: bool = False,
                        basis_file: str | Path | None = None,
                        influence_file: str | Path | None = None,
                        solver: Callable[..., Any] | None = None, start: Any = None) -> xr.Dataset:
    """Solve one point with ``tpjb.bearing.solve_point`` and return :func:`point_dataset`.

    Never raises for a solver failure: an exception becomes a point with ``converged = 0`` and the
    message (with the last traceback line) in the ``error`` attribute, so that a pipeline grid
    completes and the database masks the point.

    Parameters
    ----------
    bearing_file : bearing YAML path.
    speed_rpm, p_inj_bar, load_n, load_angle_deg, physics, modes_per_pad, cavitation, mesh,
    viscosity_pa_s : as in :func:`global_attrs` and ``tpjb.bearing.solve_point``.
    force_failure : record the point as failed without solving (tests of failure handling).
    basis_file : pad modal basis (:func:`modal_dataset` file), used when ``modes_per_pad > 1``.
    influence_file : pad thermal influence map (:func:`thermal_influence_dataset` file), used by
        ``physics = "ethd"``.
    solver : replacement for ``tpjb.bearing.solve_point`` (same keywords), for tests.
    start : a :class:`tpjb.bearing.point.StartState` to start the solve from (the pipeline's
        isothermal continuation pass); the result's ``warnings`` become the ``warnings`` attribute.
    """
    attrs = global_attrs(bearing_file=str(bearing_file), load_n=load_n, load_angle_deg=load_angle_deg,
                         physics=physics, modes_per_pad=modes_per_pad, cavitation=cavitation, mesh=mesh,
                         viscosity_pa_s=viscosity_pa_s, title="tpjb bearing operating point")
    attrs["command"] = solve_command(attrs, speed_rpm, p_inj_bar)
    if force_failure:
        log.warning("point %g rpm / %g bar: failure forced by configuration", speed_rpm, p_inj_bar)
        return point_dataset(None, speed_rpm=speed_rpm, p_inj_bar=p_inj_bar, attrs=attrs,
                             error="failure forced by configuration (debug.fail_points)")
    t0 = time.perf_counter()
    try:
        if solver is None:
            solver = _solver()
        from tpjb.config import load_bearing

        bearing = load_bearing(bearing_file, mesh=dict(mesh) if mesh else None)
        extra = {}
        if basis_file is not None and int(modes_per_pad) > 1:
            extra["basis"] = pad_basis(basis_file)
        if influence_file is not None and physics == "ethd":
            extra["thermal_influence"] = thermal_influence(influence_file)
        if start is not None:
            extra["start"] = start
        log.info("solving %s at %g rpm, %g bar, %g N (%s)", bearing_file, speed_rpm, p_inj_bar, load_n,
                 physics)
        res = solver(bearing, speed_rpm=float(speed_rpm), load_n=float(load_n),
                     load_angle_deg=float(load_angle_deg), p_inj_bar=float(p_inj_bar), physics=physics,
                     viscosity_pa_s=viscosity_pa_s, modes_per_pad=int(modes_per_pad), cavitation=cavitation,
                     **extra)
    except Exception as exc:  # noqa: BLE001 - recorded, never silent
        tb = traceback.format_exc().strip().splitlines()
        msg = f"{type(exc).__name__}: {exc}"
        log.error("point %g rpm / %g bar raised %s\n%s", speed_rpm, p_inj_bar, msg, "\n".join(tb))
        return point_dataset(None, speed_rpm=speed_rpm, p_inj_bar=p_inj_bar, attrs=attrs, error=msg)
    result = res.to_json_dict()
    log.info("point %g rpm / %g bar: converged=%s iterations=%s eps=%s (%.2f s)", speed_rpm, p_inj_bar,
             result.get("converged"), result.get("iterations"), result.get("eccentricity_ratio"),
             time.perf_counter() - t0)
    fields = fields_dataarrays(getattr(res, "fields", None))
    ds = point_dataset(result, speed_rpm=speed_rpm, p_inj_bar=p_inj_bar, attrs=attrs, fields=fields)
    if bool(ds.attrs["converged"]) and physics == "isothermal" and bearing.injection is not None:
        ds["B_inj_full"] = control_dataarray(res, viscosity_pa_s, extra.get("basis"))
    if result.get("warnings"):
        ds.attrs["warnings"] = "; ".join(str(w) for w in result["warnings"])
    return ds


def control_dataarray(result: Any, viscosity_pa_s: float | None, basis: Any = None) -> xr.DataArray:
    """``B_inj_full`` (dof_row, pad) of an isothermal result: ∂Q_i/∂P_inj,k at fixed coordinates
    [N/Pa; N m/Pa for the tilt rows] (:func:`tpjb.bearing.control.control_coefficients`)."""
    from tpjb.bearing.control import control_coefficients

    cc = control_coefficients(result, viscosity_pa_s=viscosity_pa_s, basis=basis)
    return xr.DataArray(cc.B, dims=["dof_row", "pad"],
                        coords={"dof_row": list(cc.dofs), "pad": np.arange(1, cc.n_pads + 1)},
                        attrs={"units": "N Pa-1",
                               "long_name": "film force (or pad moment, N m Pa-1) per unit injection "
                                            "pressure of each pad, at fixed coordinates"})


def _solver() -> Callable[..., Any]:
    try:
        from tpjb.bearing import solve_point
    except ImportError:  # tpjb.bearing without its package __init__ re-export
        from tpjb.bearing.solve import solve_point
    return solve_point


def fields_dataarrays(fields: Any) -> dict[str, xr.DataArray]:
    """Per-pad nodal fields of a solver result as DataArrays with dims ``(pad, node)``.

    Accepts a sequence (one entry per pad) of mappings, or a mapping name → (n_pad, n_node)
    array, where a 1-D (n_node,) array is shared by all pads. Recognised names: ``theta`` [rad],
    ``z`` [m], ``pressure`` [Pa], ``film_thickness`` [m], ``temperature`` [degC]; others are kept
    with unit ``1``. Pads with different node counts are padded with NaN. Unknown shapes are
    skipped (with a log message), never fatal.
    """
    if fields is None:
        return {}
    units = {"theta": ("rad", "node angle from +x"), "z": ("m", "node axial coordinate"),
             "y": ("m", "node circumferential coordinate from the leading edge"),
             "pressure": ("Pa", "film pressure"), "film_thickness": ("m", "film thickness"),
             "h": ("m", "film thickness"), "temperature": ("degree_Celsius", "film temperature"),
             "T": ("degree_Celsius", "film temperature"), "p": ("Pa", "film pressure"),
             "temperature_pad_face": ("degree_Celsius", "oil temperature at the pad face")}
    try:
        if isinstance(fields, Mapping):
            arrays = {k: np.asarray(v, dtype=float) for k, v in fields.items() if v is not None}
            n_pad = next((a.shape[0] for a in arrays.values() if a.ndim == 2), 1)
            per_name = {}
            for k, a in arrays.items():
                if a.ndim == 1:  # shared by every pad (e.g. the axial coordinate)
                    a = np.broadcast_to(a, (n_pad, a.size))
                if a.ndim != 2 or a.shape[0] != n_pad:
                    log.info("field %s with shape %s not stored", k, a.shape)
                    continue
                per_name[k] = list(a)
        else:
            pads = [dict(p) if isinstance(p, Mapping) else vars(p) for p in fields]
            names = [k for k in pads[0] if all(k in p for p in pads)]
            per_name = {}
            for k in names:
                try:
                    per_name[k] = [np.asarray(p[k], dtype=float).reshape(-1) for p in pads]
                except (TypeError, ValueError):
                    continue
        out: dict[str, xr.DataArray] = {}
        for name, arrays in per_name.items():
            n = max(a.size for a in arrays)
            mat = np.full((len(arrays), n), np.nan)
            for i, a in enumerate(arrays):
                mat[i, : a.size] = a
            u, ln = units.get(name, ("1", name))
            out[name] = xr.DataArray(mat, dims=["pad", "node"],
                                     coords={"pad": np.arange(1, len(arrays) + 1)},
                                     attrs={"units": u, "long_name": ln})
        return out
    except Exception as exc:  # noqa: BLE001 - plots are optional
        log.warning("could not store result fields (%s); the point is kept without them", exc)
        return {}


# ----------------------------------------------------------------------------------------------
# many points


def _strip_point(ds: xr.Dataset) -> xr.Dataset:
    drop = [v for v in ds.data_vars if str(v).startswith(("raw_", "field_"))]
    return ds.drop_vars(drop)


def combine_points(points: Sequence[xr.Dataset], *, attrs: Mapping[str, Any] | None = None,
                   role: Sequence[str] | None = None) -> xr.Dataset:
    """Stack point datasets along a ``point`` dimension.

    Missing variables (e.g. the full matrices of a point that raised) are filled with NaN; the dof
    labels come from the first point that has them. The per-point ``error`` attributes become a
    string variable ``error`` ("" for a good point).

    Parameters
    ----------
    points : datasets from :func:`point_dataset` (or files read with :func:`read`).
    attrs : global attributes of the result (default: those of the first point, minus per-point
        ones).
    role : optional label per point (e.g. ``"grid"``, ``"design"``, ``"holdout"``).
    """
    if not points:
        raise ValueError("combine_points needs at least one point")
    stripped = [_strip_point(p) for p in points]
    dofs = next((p["K_full"].coords["dof_row"].values for p in stripped if "K_full" in p), None)
    npad = max((p.sizes.get("pad", 0) for p in stripped), default=0)
    template = next((p for p in stripped if "K_full" in p), stripped[0])
    aligned = []
    for p in stripped:
        for name, da in template.data_vars.items():
            if name not in p:
                p = p.assign({name: xr.full_like(da, np.nan)})
        if dofs is not None and "K_full" in p:
            p = p.reindex(dof_row=dofs, dof_col=dofs)
        if npad and "pad_tilt" in p and p.sizes.get("pad", 0) != npad:
            p = p.reindex(pad=np.arange(1, npad + 1))
        p = p.reset_coords(["speed_rpm", "p_inj_bar"]).expand_dims("point")
        aligned.append(p)
    ds = xr.concat(aligned, dim="point", data_vars="all", coords="minimal", compat="override",
                   join="outer", combine_attrs="drop_conflicts")
    ds = ds.set_coords(["speed_rpm", "p_inj_bar"])
    ds["converged"] = ds["converged"].astype(np.int8)
    ds["error"] = xr.DataArray(np.array([p.attrs.get("error", "") for p in points], dtype=object),
                               dims=["point"], attrs={"long_name": "error message of a failed point"})
    if role is not None:
        ds = ds.assign_coords(role=("point", np.array(list(role), dtype=object)))
    for name, da in template.data_vars.items():
        ds[name].attrs = dict(da.attrs)
    base = dict(attrs) if attrs is not None else {k: v for k, v in points[0].attrs.items()
                                                  if k not in ("converged", "error", "command")}
    if attrs is None:
        base["title"] = "tpjb bearing coefficient database"
    ds.attrs = base
    ds.attrs["n_points"] = int(ds.sizes["point"])
    ds.attrs["n_failed"] = int((ds["converged"] == 0).sum())
    return ds


def to_grid(points: xr.Dataset) -> xr.Dataset:
    """Reshape a point dataset on a full tensor grid to dims ``(speed_rpm, p_inj_bar)``.

    Raises ``ValueError`` if the points do not fill the grid exactly once.
    """
    speeds = np.unique(points["speed_rpm"].values)
    pressures = np.unique(points["p_inj_bar"].values)
    if speeds.size * pressures.size != points.sizes["point"]:
        raise ValueError(f"{points.sizes['point']} points do not form a {speeds.size} x {pressures.size} "
                         "speed x pressure grid")
    extra = [c for c in points.coords if c not in ("speed_rpm", "p_inj_bar") and "point" in points[c].dims]
    ds = points.drop_vars(extra).set_index(point=["speed_rpm", "p_inj_bar"]).unstack("point")
    ds = ds.sortby("speed_rpm").sortby("p_inj_bar").transpose("speed_rpm", "p_inj_bar", ...)
    for name in ("speed_rpm", "p_inj_bar"):
        ds[name].attrs = dict(points[name].attrs)
    ds["converged"] = ds["converged"].fillna(0).astype(np.int8)
    for name, da in points.data_vars.items():
        ds[name].attrs = dict(da.attrs)
    ds.attrs = dict(points.attrs)
    ds.attrs["kind"] = KIND
    return ds


def from_json_files(paths: Iterable[str | Path], *, attrs: Mapping[str, Any] | None = None) -> xr.Dataset:
    """A point database from ``tpjb solve --out`` JSON files (docs/contracts.md).

    Speed and pressure come from each file's ``speed_rpm`` and ``p_inj_bar`` keys. Returns the
    grid form when the points fill a speed × pressure grid, else the point form.
    """
    points = []
    for path in paths:
        with open(path) as fh:
            result = json.load(fh)
        points.append(point_dataset(result, speed_rpm=float(result["speed_rpm"]),
                                    p_inj_bar=float(result.get("p_inj_bar", 0.0)), attrs=attrs))
    ds = combine_points(points, attrs=attrs)
    try:
        return to_grid(ds)
    except ValueError:
        return ds


def build(point_files: Iterable[str | Path], *, attrs: Mapping[str, Any] | None = None) -> xr.Dataset:
    """Read point files and return the grid database (:func:`combine_points` + :func:`to_grid`)."""
    points = [read(f) for f in point_files]
    return to_grid(combine_points(points, attrs=attrs))


def failed_points(ds: xr.Dataset) -> list[dict[str, Any]]:
    """The points with ``converged == 0``: speed [rpm], pressure [bar] and the error message."""
    flat = ds if "point" in ds.dims else ds.stack(point=["speed_rpm", "p_inj_bar"])
    out = []
    for i in np.flatnonzero(flat["converged"].values == 0):
        p = flat.isel(point=i)
        err = str(p["error"].values) if "error" in flat else ""
        out.append({"speed_rpm": float(p["speed_rpm"]), "p_inj_bar": float(p["p_inj_bar"]),
                    "error": err if err and err != "nan" else "not converged"})
    return out


# ----------------------------------------------------------------------------------------------
# mesh and modal basis


def film_mesh_dataset(bearing: Any) -> xr.Dataset:
    """The Q8 film mesh of one pad (as ``tpjb.mesh.build_film_mesh`` makes it for the bearing).

    Variables: ``node_y``, ``node_z`` [m] (pad-local circumferential and axial), ``connectivity``
    (element, 8), edge node lists as index variables. Attributes: bearing name, element counts,
    hole centres and diameter.
    """
    from tpjb.mesh import build_film_mesh

    pads, inj = bearing.pads, bearing.injection
    R = bearing.journal_radius
    holes = [(f * R * pads.arc, z) for f, z in inj.positions] if inj is not None else []
    mesh = build_film_mesh(radius=R, arc=pads.arc, width=pads.width, offset=pads.offset,
                           n_circumferential=bearing.mesh.circumferential, n_axial=bearing.mesh.axial,
                           half=bearing.mesh.half_symmetry, holes=holes,
                           hole_diameter=inj.diameter if inj is not None else 0.0)
    ds = xr.Dataset(
        {"node_y": (("node",), mesh.nodes[:, 0], {"units": "m", "long_name": "circumferential coordinate "
                                                  "from the leading edge (R theta)"}),
         "node_z": (("node",), mesh.nodes[:, 1], {"units": "m", "long_name": "axial coordinate from the "
                                                  "pad mid-plane"}),
         "connectivity": (("element", "element_node"), mesh.conn.astype(np.int32),
                          {"long_name": "Q8 element connectivity (0-based node indices)"}),
         **{f"{edge}_nodes": ((f"{edge}_node",), np.asarray(getattr(mesh, edge), dtype=np.int32),
                              {"long_name": f"nodes on the {edge} edge"})
            for edge in ("leading", "trailing", "side", "symmetry")}},
    )
    ds.attrs = {"Conventions": CONVENTIONS, "title": "tpjb film mesh of one pad",
                "source": f"tpjb {__version__} tpjb.mesh.build_film_mesh", "bearing": bearing.name,
                "n_elements": int(mesh.n_elements), "n_nodes": int(mesh.n_nodes),
                "half_symmetry": int(mesh.half), "pad_count": int(pads.count),
                "hole_centres_m": json.dumps([list(h) for h in holes]),
                "hole_diameter_m": float(inj.diameter) if inj is not None else 0.0,
                "tpjb_version": __version__}
    return ds


def modal_dataset(bearing: Any, modes_per_pad: int) -> xr.Dataset:
    """The pad pseudo-modal basis of the bearing (``tpjb.pad.PadBasis.to_dataset``).

    Built by ``tpjb.bearing.flexible.pad_basis_for(bearing, modes_per_pad)`` on the bearing's own
    film mesh (tilt + bending modes, full-pad modal masses and stiffnesses, film-face radial
    shapes), readable back with ``tpjb.pad.PadBasis.from_netcdf``. Where that builder is not
    available, returns the film mesh with ``status = "film mesh only"`` so that the stage's output
    exists.
    """
    try:
        from tpjb.bearing.flexible import pad_basis_for
    except ImportError as err:
        ds = film_mesh_dataset(bearing)
        ds.attrs["title"] = "tpjb pad modal basis (film mesh only)"
        ds.attrs["status"] = f"film mesh only: pad basis builder not available ({err})"
        ds.attrs["modes_per_pad"] = int(modes_per_pad)
        return ds
    ds = pad_basis_for(bearing, int(modes_per_pad)).to_dataset()
    ds.attrs["status"] = f"pseudo-modal basis from tpjb.pad, {int(modes_per_pad)} coordinate(s) per pad"
    ds.attrs["bearing"] = bearing.name
    return ds


def thermal_influence_dataset(bearing: Any) -> xr.Dataset:
    """The pad's thermal influence map (:class:`tpjb.pad.thermal.ThermalInfluence`) as a dataset:
    ``film`` (film_node, film_node_in) [m/K] and the ``leading``, ``back``, ``ambient`` and
    ``uniform`` vectors (film_node) [m/K]; attributes ``reference_temperature_c`` and the pad
    model's ``fingerprint``. Read back with :func:`thermal_influence`."""
    from tpjb.bearing.ethd import thermal_influence_for

    t0 = time.perf_counter()
    inf = thermal_influence_for(bearing)
    dims = ("film_node",)
    ds = xr.Dataset(
        {"film": (("film_node", "film_node_in"), inf.film, {"units": "m K-1",
                  "long_name": "film-face radial distortion per unit film-face temperature"}),
         "leading": (dims, inf.leading, {"units": "m K-1"}),
         "back": (dims, inf.back, {"units": "m K-1"}),
         "ambient": (dims, inf.ambient, {"units": "m K-1"}),
         "uniform": (dims, inf.uniform, {"units": "m K-1",
                     "long_name": "distortion of a uniform unit temperature rise"})},
        attrs={"title": "tpjb pad thermal influence map", "bearing": bearing.name,
               "reference_temperature_c": float(inf.reference_temperature),
               "fingerprint": inf.fingerprint, "tpjb_version": __version__,
               "build_time_s": round(time.perf_counter() - t0, 2)})
    return ds


def thermal_influence(path: str | Path) -> Any:
    """The :class:`tpjb.pad.thermal.ThermalInfluence` of a :func:`thermal_influence_dataset` file, for
    ``solve_point(..., thermal_influence=...)``."""
    from tpjb.pad.thermal import ThermalInfluence

    ds = read(path)
    return ThermalInfluence(film=ds["film"].values, leading=ds["leading"].values,
                            back=ds["back"].values, ambient=ds["ambient"].values,
                            uniform=ds["uniform"].values,
                            reference_temperature=float(ds.attrs["reference_temperature_c"]),
                            fingerprint=str(ds.attrs["fingerprint"]))


def pad_basis(basis_file: str | Path) -> Any:
    """The ``tpjb.pad.PadBasis`` of a :func:`modal_dataset` file, for ``solve_point(..., basis=...)``."""
    from tpjb.pad import PadBasis

    return PadBasis.from_netcdf(basis_file)


# ----------------------------------------------------------------------------------------------
# files


def write(ds: xr.Dataset, path: str | Path) -> None:
    """Write a database or point file as NetCDF4, atomically (``tpjb.io.atomic.atomic_path``: the
    previous file stays whole until the new one is complete)."""
    from tpjb.io.atomic import atomic_path

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    ds = ds.copy()
    encoding: dict[str, dict[str, Any]] = {}
    for name, da in ds.variables.items():
        if da.dtype == object:
            ds[name] = da.astype(str)
        elif np.issubdtype(da.dtype, np.floating):
            encoding[str(name)] = {"_FillValue": np.nan}
    with atomic_path(path) as tmp:
        ds.to_netcdf(tmp, engine="netcdf4", encoding=encoding)


#: What every point file holds (besides the physical variables).
POINT_KEYS = ("converged", "speed_rpm", "p_inj_bar")


class PointFileError(RuntimeError):
    """A point file that cannot be read or is not a point file (one line naming it)."""


def unreadable_reason(path: str | Path, require: Sequence[str] = POINT_KEYS) -> str | None:
    """Why a point file cannot be used (``None`` if it can): unreadable (truncated, empty, not
    NetCDF; every variable is read) or without the variables ``require``."""
    try:
        with xr.open_dataset(path, engine="netcdf4") as ds:
            ds.load()
            missing = [k for k in require if k not in ds.variables]
    except (OSError, ValueError, RuntimeError, KeyError) as err:
        return f"unreadable ({str(err).splitlines()[0] if str(err) else type(err).__name__})"
    return f"not a point file (no {', '.join(missing)})" if missing else None


def read_point(path: str | Path) -> xr.Dataset:
    """:func:`read` for a point file; an unusable one raises :class:`PointFileError` naming it."""
    why = unreadable_reason(path)
    if why is not None:
        raise PointFileError(f"point file {path}: {why}")
    return read(path)


def read(path: str | Path) -> xr.Dataset:
    """Read a file written by :func:`write` fully into memory (the file is closed afterwards)."""
    with xr.open_dataset(path, engine="netcdf4") as ds:
        out = ds.load()
    if "converged" in out:
        out["converged"] = out["converged"].astype(np.int8)
    return out


def is_finite_number(x: Any) -> bool:
    """True for a real finite number."""
    try:
        return math.isfinite(float(x))
    except (TypeError, ValueError):
        return False
