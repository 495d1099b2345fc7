"""Point recording: one operating point (one ``tpjb solve``) as a Dataset, solved and recorded.

``point_dataset``
    one solver result (the JSON dictionary of docs/contracts.md: ``result.to_json_dict()`` or a
    ``tpjb solve --out`` file) as a Dataset with scalar coordinates ``speed_rpm`` and
    ``p_inj_bar``; a failed point (not converged, or an exception) keeps its place with
    ``converged = 0`` and the message in the ``error`` attribute. Where ``converged`` is 0 every
    physical variable is NaN (masked); the raw values of a non-converged solve are kept with the
    prefix ``raw_``, for diagnosis.
``solve_point_dataset``
    solve with ``tpjb.bearing.solve_point`` and record, never raising for a solver failure.

The control coefficients ``B_inj_full`` (dims ``dof_row, pad``) come from the result's
``B_inj_full``, ``B_inj_dofs`` and ``B_inj_pads`` keys; an isothermal result without them gets them
reconstructed by :func:`tpjb.bearing.control.control_coefficients`.
"""

from __future__ import annotations

import logging
import time
import traceback
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr

from tpjb.database.artefacts import pad_basis, thermal_influence
from tpjb.database.schema import AXES, VARIABLES, bearing_attrs, global_attrs, solve_command

log = logging.getLogger(__name__)

#: The ``kind`` attribute of a point file.
POINT_KIND = "solved"
#: What every point file holds (besides the physical variables).
POINT_KEYS = ("converged", "speed_rpm", "p_inj_bar")

B_INJ_ATTRS = {"units": "N Pa-1",
               "long_name": "film force (or pad moment, N m Pa-1) per unit injection pressure of each pad, "
                            "at fixed coordinates"}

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
    ds.attrs.setdefault("kind", POINT_KIND)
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
    basis_file : pad modal basis (:func:`~tpjb.database.artefacts.modal_dataset` file; refused when built
        for another bearing), used when ``modes_per_pad > 1``.
    influence_file : pad thermal influence map (:func:`~tpjb.database.artefacts.thermal_influence_dataset`
        file; refused when built for another bearing), used by
        ``physics = "ethd"``.
    solver : replacement for ``tpjb.bearing.solve_point`` (same keywords), for tests.
    start : a :class:`tpjb.bearing.point.StartState` to start the solve from (the pipeline's
        isothermal continuation pass); the result's ``warnings`` become the ``warnings`` attribute.
    """
    inputs = PointInputs(bearing_file, physics=physics, modes_per_pad=modes_per_pad, mesh=mesh,
                         basis_file=basis_file, influence_file=influence_file)
    return solve_point_record(inputs, speed_rpm=speed_rpm, p_inj_bar=p_inj_bar, load_n=load_n,
                              load_angle_deg=load_angle_deg, cavitation=cavitation,
                              viscosity_pa_s=viscosity_pa_s, force_failure=force_failure, solver=solver,
                              start=start)[0]


class PointInputs:
    """What every point of one bearing shares: the bearing file and solver settings, and (loaded on
    first use, once per process) the bearing, its pad basis and thermal influence map.

    Parameters
    ----------
    bearing_file : bearing YAML path; physics, modes_per_pad, mesh, basis_file, influence_file : as
        in :func:`solve_point_dataset`.
    """

    def __init__(self, bearing_file: str | Path, *, physics: str = "ethd", modes_per_pad: int = 1,
                 mesh: Mapping[str, Any] | None = None, basis_file: str | Path | None = None,
                 influence_file: str | Path | None = None) -> None:
        self.bearing_file, self.physics, self.modes_per_pad = bearing_file, physics, modes_per_pad
        self.mesh, self.basis_file, self.influence_file = mesh, basis_file, influence_file
        self._loaded: tuple[Any, dict[str, Any]] | None = None

    def load(self) -> tuple[Any, dict[str, Any]]:
        """(bearing, solver keywords ``basis`` / ``thermal_influence`` where they apply); raises
        what loading raises (a ConfigError, a refused pad file)."""
        if self._loaded is None:
            from tpjb.config import load_bearing

            bearing = load_bearing(self.bearing_file, mesh=dict(self.mesh) if self.mesh else None)
            extra: dict[str, Any] = {}
            if self.basis_file is not None and int(self.modes_per_pad) > 1:
                extra["basis"] = pad_basis(self.basis_file, bearing, int(self.modes_per_pad))
            if self.influence_file is not None and self.physics == "ethd":
                extra["thermal_influence"] = thermal_influence(self.influence_file, bearing)
            self._loaded = (bearing, extra)
        return self._loaded


def solve_point_record(inputs: PointInputs, *, speed_rpm: float, p_inj_bar: float, load_n: float,
                       load_angle_deg: float = 270.0, cavitation: str = "gumbel",
                       viscosity_pa_s: float | None = None, force_failure: bool = False,
                       solver: Callable[..., Any] | None = None,
                       start: Any = None) -> tuple[xr.Dataset, Any]:
    """:func:`solve_point_dataset` for a bearing's shared :class:`PointInputs`: the point's Dataset
    and the solver's result (None where the solve raised or was forced to fail)."""
    physics, modes_per_pad, bearing_file = inputs.physics, inputs.modes_per_pad, inputs.bearing_file
    attrs = global_attrs(bearing_file=str(bearing_file), load_n=load_n, load_angle_deg=load_angle_deg,
                         physics=physics, modes_per_pad=modes_per_pad, cavitation=cavitation,
                         mesh=inputs.mesh, viscosity_pa_s=viscosity_pa_s,
                         title="tpjb bearing operating point")
    attrs["command"] = solve_command(attrs, speed_rpm, p_inj_bar)
    if force_failure:
        from tpjb.config import load_bearing

        known = load_bearing(bearing_file) if Path(bearing_file).is_file() else None
        attrs.update(bearing_attrs(bearing_file, known))
        log.warning("point %g rpm / %g bar: failure forced by configuration", speed_rpm, p_inj_bar)
        return point_dataset(None, speed_rpm=speed_rpm, p_inj_bar=p_inj_bar, attrs=attrs,
                             error="failure forced by configuration (debug.fail_points)"), None
    t0 = time.perf_counter()
    try:
        if solver is None:
            solver = _solver()
        bearing, extra = inputs.load()
        attrs.update(bearing_attrs(bearing_file, bearing))
        if start is not None:
            extra = {**extra, "start": start}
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
        return point_dataset(None, speed_rpm=speed_rpm, p_inj_bar=p_inj_bar, attrs=attrs, error=msg), None
    result = res.to_json_dict()
    log.info("point %g rpm / %g bar: converged=%s iterations=%s eps=%s (%.2f s)", speed_rpm, p_inj_bar,
             result.get("converged"), result.get("iterations"), result.get("eccentricity_ratio"),
             time.perf_counter() - t0)
    fields = fields_dataarrays(getattr(res, "fields", None))
    ds = point_dataset(result, speed_rpm=speed_rpm, p_inj_bar=p_inj_bar, attrs=attrs, fields=fields)
    if bool(ds.attrs["converged"]) and bearing.injection is not None:
        if "B_inj_full" in result:
            ds["B_inj_full"] = control_from_json(result)
        elif physics == "isothermal":
            ds["B_inj_full"] = control_dataarray(res, viscosity_pa_s, extra.get("basis"))
    if result.get("warnings"):
        ds.attrs["warnings"] = "; ".join(str(w) for w in result["warnings"])
    return ds, res


def control_from_json(result: Mapping[str, Any]) -> xr.DataArray:
    """``B_inj_full`` (dof_row, pad) from a result's ``B_inj_full``, ``B_inj_dofs`` and ``B_inj_pads``
    keys (docs/contracts.md) [N/Pa; N m/Pa for the tilt rows]; pads numbered from 1."""
    dofs = [str(d) for d in result.get("B_inj_dofs") or result.get("dofs") or []]
    B = np.asarray(result["B_inj_full"], dtype=float).reshape(len(dofs), -1)
    return xr.DataArray(B, dims=["dof_row", "pad"],
                        coords={"dof_row": dofs, "pad": np.arange(1, B.shape[1] + 1)}, attrs=B_INJ_ATTRS)


def control_dataarray(result: Any, viscosity_pa_s: float | None, basis: Any = None) -> xr.DataArray:
    """``B_inj_full`` (dof_row, pad) of an isothermal result without the ``B_inj_*`` keys,
    reconstructed: ∂Q_i/∂P_inj,k at fixed coordinates [N/Pa; N m/Pa for the tilt rows]
    (:func:`tpjb.bearing.control.control_coefficients`)."""
    from tpjb.bearing.control import control_coefficients

    cc = control_coefficients(result, viscosity_pa_s=viscosity_pa_s, basis=basis)
    return xr.DataArray(cc.B, dims=["dof_row", "pad"],
                        coords={"dof_row": list(cc.dofs), "pad": np.arange(1, cc.n_pads + 1)},
                        attrs=B_INJ_ATTRS)


def _solver() -> Callable[..., Any]:
    """``tpjb.bearing.solve_point`` (imported on first use: the solver is heavy)."""
    from tpjb.bearing import solve_point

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


