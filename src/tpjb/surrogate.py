"""Gaussian-process surrogate of the coefficient database over (speed, injection pressure).

One scikit-learn ``GaussianProcessRegressor`` per scalar output (every element of ``K_reduced``,
``C_reduced``, ``pad_tilt``, ...), with the kernel

    k(x, x') = σ² · Matern_ν=2.5(x, x'; ℓ_speed, ℓ_pressure) + σ_n² δ(x, x')

(anisotropic Matern, white noise for the solver's convergence tolerance), on inputs scaled to
[0, 1] by the training range, and outputs standardised (``normalize_y``). A quantity whose
training values are all positive is fitted as its logarithm; its prediction is then the
log-normal median ``exp(μ)`` and its standard deviation the first-order ``exp(μ)·σ``.

A database with control coefficients (``B_inj_full``) also gives ``B_inj_journal`` and
``B_inj_reduced`` (:func:`with_control_outputs`: the journal rows, pads held or statically
condensed) and ``B_inj_pad`` (each pad's own rows), learned and validated like the others.

Storage is NetCDF, without pickle: the training inputs and outputs, the transform of each output,
the input scaling and each GP's optimised hyperparameters (``kernel_.theta``). :func:`load`
rebuilds each regressor by refitting with ``optimizer=None`` on the stored data and
hyperparameters, which repeats exactly the arithmetic of the original fit, so predictions after a
save → load round trip are bit-identical. The file is written atomically, carries ``kind =
"surrogate"`` and the database's attributes that reproduce a training point with ``tpjb solve``
(:data:`tpjb.database.REPRO_ATTRS`); :func:`load` checks it and answers a truncated, empty or
foreign file, a missing variable, a non-finite hyperparameter or an unknown transform with one
:class:`SurrogateFileError` line.

:meth:`Surrogate.predict` outside the training box (speed or pressure beyond the training range)
warns with :class:`SurrogateExtrapolationWarning`, or raises ``ValueError`` with
``extrapolate=False``.

Use::

    sur = tpjb.surrogate.load("results/surrogate/bearing2.nc")
    ds = sur.predict(speed_rpm=[4500, 9000], p_inj_bar=20.0)
    ds["K_reduced"].sel(row="x", col="x"), ds["K_reduced_std"]
"""

from __future__ import annotations

import csv
import io
import json
import logging
import warnings
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr
from sklearn.exceptions import ConvergenceWarning
from sklearn.gaussian_process import GaussianProcessRegressor
from sklearn.gaussian_process.kernels import ConstantKernel, Kernel, Matern, WhiteKernel

from tpjb import __version__
from tpjb.config.errors import ConfigError
from tpjb.io.netcdf import CONVENTIONS, read_netcdf, write_netcdf

log = logging.getLogger(__name__)

INPUTS = ("speed_rpm", "p_inj_bar")
#: The file's ``kind`` attribute.
KIND = "surrogate"
#: Output transforms a file may name.
TRANSFORMS = ("log", "identity")
#: Variables every surrogate file holds.
FILE_VARIABLES = ("x_train", "y_train", "theta", "x_lo", "x_hi", "transform", "variable", "index")
#: Relative slack of the training box (of its span) before a prediction counts as extrapolation.
BOX_RTOL = 1e-9


class SurrogateFileError(ConfigError):
    """A surrogate file that cannot be used: one line naming the file and what is wrong."""

    def __init__(self, path: str | Path, problem: str) -> None:
        super().__init__("surrogate file", str(path), problem)


class SurrogateExtrapolationWarning(UserWarning):
    """A surrogate was asked for a point outside its training box."""

#: Variables fitted by default (when present in the database and not all NaN).
DEFAULT_OUTPUTS = ("K_reduced", "C_reduced", "eccentricity_ratio", "attitude_angle", "journal_position",
                   "h_min", "p_max", "T_max", "T_mean", "power_loss", "flow_side", "flow_injected",
                   "pad_tilt", "B_inj_journal", "B_inj_reduced", "B_inj_pad")
#: Rows of the database's ``B_inj_full`` a surrogate learns (the journal force's).
CONTROL_ROWS = ("x", "y")


@dataclass(frozen=True)
class KernelSpec:
    """Kernel hyperparameter bounds (on the scaled inputs) and Matern smoothness."""

    nu: float = 2.5
    length_scale: float = 0.5
    length_scale_bounds: tuple[float, float] = (1e-2, 1e2)
    constant_bounds: tuple[float, float] = (1e-3, 1e3)
    noise_level: float = 1e-4
    noise_level_bounds: tuple[float, float] = (1e-10, 1e-1)

    def build(self) -> Kernel:
        """The kernel template (hyperparameters at their start values)."""
        return (ConstantKernel(1.0, self.constant_bounds)
                * Matern(length_scale=[self.length_scale] * len(INPUTS),
                         length_scale_bounds=self.length_scale_bounds, nu=self.nu)
                + WhiteKernel(self.noise_level, self.noise_level_bounds))


@dataclass
class Surrogate:
    """A fitted surrogate; build with :func:`fit` or :func:`load`.

    Attributes
    ----------
    x_train : (n, 2) training inputs [rpm, bar].
    y_train : (m, n) training outputs in physical units, NaN where a point is masked.
    outputs : m output labels ``"name[index]"``.
    variables : per output the database variable name.
    indices : per output the index labels within the variable (tuple of str).
    transforms : per output ``"log"`` or ``"identity"``.
    layout : per variable ``{"dims": [...], "coords": {dim: [labels]}, "attrs": {...}}``.
    x_lo, x_hi : input scaling range [rpm, bar].
    thetas : (m, n_theta) optimised log-hyperparameters.
    """

    x_train: np.ndarray
    y_train: np.ndarray
    outputs: list[str]
    variables: list[str]
    indices: list[tuple[str, ...]]
    transforms: list[str]
    layout: dict[str, dict[str, Any]]
    x_lo: np.ndarray
    x_hi: np.ndarray
    thetas: np.ndarray
    kernel_spec: KernelSpec = field(default_factory=KernelSpec)
    attrs: dict[str, Any] = field(default_factory=dict)
    models: list[GaussianProcessRegressor] = field(default_factory=list, repr=False)

    # ------------------------------------------------------------------ scaling
    def scale(self, x: np.ndarray) -> np.ndarray:
        """Map inputs [rpm, bar] to the unit square of the training range."""
        span = np.where(self.x_hi > self.x_lo, self.x_hi - self.x_lo, 1.0)
        return (np.asarray(x, dtype=float) - self.x_lo) / span

    def _targets(self, j: int) -> tuple[np.ndarray, np.ndarray]:
        mask = np.isfinite(self.y_train[j])
        y = self.y_train[j, mask]
        return mask, (np.log(y) if self.transforms[j] == "log" else y)

    def _rebuild(self) -> None:
        """Refit every GP with its stored hyperparameters and ``optimizer=None`` (exact)."""
        template = self.kernel_spec.build()
        xs = self.scale(self.x_train)
        self.models = []
        for j in range(len(self.outputs)):
            mask, y = self._targets(j)
            gp = GaussianProcessRegressor(kernel=template.clone_with_theta(self.thetas[j]), optimizer=None,
                                          normalize_y=True)
            gp.fit(xs[mask], y)
            self.models.append(gp)

    # ------------------------------------------------------------------ prediction
    def check_box(self, x: np.ndarray, extrapolate: bool = True) -> None:
        """Warn (or with ``extrapolate=False`` raise ``ValueError``) for inputs ``x`` (n, 2)
        [rpm, bar] outside the training box."""
        if not np.all(np.isfinite(x)):
            raise ValueError("surrogate prediction: speed_rpm and p_inj_bar must be finite numbers")
        if x.size == 0:
            return
        slack = BOX_RTOL * np.maximum(self.x_hi - self.x_lo, 1.0)
        bad = [f"{name} {v:g} outside the training range [{lo:g}, {hi:g}]"
               for i, name in enumerate(INPUTS)
               for v, lo, hi in [(float(np.nanmin(x[:, i])), self.x_lo[i], self.x_hi[i]),
                                 (float(np.nanmax(x[:, i])), self.x_lo[i], self.x_hi[i])]
               if not lo - slack[i] <= v <= hi + slack[i]]
        if bad:
            msg = "surrogate prediction: " + "; ".join(dict.fromkeys(bad))
            if not extrapolate:
                raise ValueError(msg + " (extrapolation refused)")
            warnings.warn(msg + " (extrapolated: the Gaussian process reverts to its mean)",
                          SurrogateExtrapolationWarning, stacklevel=3)

    def predict(self, *, speed_rpm: Any, p_inj_bar: Any, grid: bool = False,
                extrapolate: bool = True) -> xr.Dataset:
        """Predict every output with its standard deviation.

        Parameters
        ----------
        speed_rpm : journal speed(s) [rpm], scalar or array.
        p_inj_bar : injection pressure(s) [bar], scalar or array; broadcast against ``speed_rpm``.
        grid : if true, predict on the tensor grid of the two 1-D inputs, with dims
            ``(speed_rpm, p_inj_bar)``.
        extrapolate : outside the training box warn (:class:`SurrogateExtrapolationWarning`) if
            true, raise ``ValueError`` if false.

        Returns
        -------
        Dataset with the database's variable names (``K_reduced`` with dims ``row, col`` ...) and
        ``<name>_std`` beside each; dims ``(point, ...)`` for array input (coordinates
        ``speed_rpm``, ``p_inj_bar`` along ``point``), no point dim for scalar input.
        """
        if grid:
            s1 = np.atleast_1d(np.asarray(speed_rpm, dtype=float))
            p1 = np.atleast_1d(np.asarray(p_inj_bar, dtype=float))
            S, P = np.meshgrid(s1, p1, indexing="ij")
            flat = self.predict(speed_rpm=S.ravel(), p_inj_bar=P.ravel(), extrapolate=extrapolate)
            shaped = {}
            for name, da in flat.data_vars.items():
                rest = list(da.dims[1:])
                shaped[name] = xr.DataArray(
                    da.values.reshape(s1.size, p1.size, *da.shape[1:]),
                    dims=["speed_rpm", "p_inj_bar", *rest],
                    coords={d: da[d] for d in rest if d in da.coords}, attrs=da.attrs)
            out = xr.Dataset(shaped, attrs=flat.attrs)
            return out.assign_coords(speed_rpm=("speed_rpm", s1, flat["speed_rpm"].attrs),
                                     p_inj_bar=("p_inj_bar", p1, flat["p_inj_bar"].attrs))
        s, p = np.broadcast_arrays(np.asarray(speed_rpm, dtype=float), np.asarray(p_inj_bar, dtype=float))
        scalar = s.ndim == 0
        x = np.column_stack([s.ravel(), p.ravel()])
        self.check_box(x, extrapolate)
        xs = self.scale(x)
        mean = np.empty((len(self.outputs), x.shape[0]))
        std = np.empty_like(mean)
        for j, gp in enumerate(self.models):
            mu, sd = gp.predict(xs, return_std=True)
            if self.transforms[j] == "log":
                mu = np.exp(mu)
                sd = mu * sd
            mean[j], std[j] = mu, sd
        data_vars: dict[str, xr.DataArray] = {}
        for name, lay in self.layout.items():
            dims = list(lay["dims"])
            shape = [len(lay["coords"][d]) for d in dims]
            m = np.full((x.shape[0], *shape), np.nan)
            sd = np.full_like(m, np.nan)
            for j in (k for k, v in enumerate(self.variables) if v == name):
                pos = tuple(lay["coords"][d].index(lab) for d, lab in zip(dims, self.indices[j], strict=True))
                m[(slice(None), *pos)] = mean[j]
                sd[(slice(None), *pos)] = std[j]
            coords = {d: _coord_values(lay["coords"][d]) for d in dims}
            attrs = dict(lay.get("attrs", {}))
            data_vars[name] = xr.DataArray(m, dims=["point", *dims], coords=coords, attrs=attrs)
            data_vars[name + "_std"] = xr.DataArray(
                sd, dims=["point", *dims], coords=coords,
                attrs={"units": attrs.get("units", "1"),
                       "long_name": "standard deviation of " + attrs.get("long_name", name)})
        ds = xr.Dataset(data_vars).assign_coords(
            speed_rpm=("point", x[:, 0], {"units": "1/min", "long_name": "journal speed"}),
            p_inj_bar=("point", x[:, 1], {"units": "bar", "long_name": "injection pressure"}))
        ds.attrs = {"title": "tpjb surrogate prediction", "source": f"tpjb {__version__} tpjb.surrogate"}
        if scalar:
            ds = ds.isel(point=0)
        return ds

    # ------------------------------------------------------------------ storage
    def to_dataset(self) -> xr.Dataset:
        """Everything needed to rebuild the surrogate, as a NetCDF-ready Dataset."""
        n_theta = self.thetas.shape[1]
        ds = xr.Dataset(
            {
                "x_train": (("train", "input"), self.x_train,
                            {"units": "1", "long_name":
                             "training inputs (speed_rpm [1/min], p_inj_bar [bar])"}),
                "y_train": (("output", "train"), self.y_train,
                            {"units": "1", "long_name": "training outputs in physical units (NaN: masked)"}),
                "theta": (("output", "hyperparameter"), self.thetas,
                          {"units": "1", "long_name": "optimised log-hyperparameters (kernel_.theta)"}),
                "x_lo": (("input",), self.x_lo, {"units": "1", "long_name": "input scaling lower bound"}),
                "x_hi": (("input",), self.x_hi, {"units": "1", "long_name": "input scaling upper bound"}),
                "transform": (("output",), np.array(self.transforms, dtype=str),
                              {"long_name": "output transform (log or identity)"}),
                "variable": (("output",), np.array(self.variables, dtype=str),
                             {"long_name": "database variable of the output"}),
                "index": (("output",), np.array([",".join(i) for i in self.indices], dtype=str),
                          {"long_name": "index labels within the variable"}),
            },
            coords={"input": list(INPUTS), "output": np.array(self.outputs, dtype=str),
                    "hyperparameter": np.arange(n_theta)},
        )
        ds.attrs = {**self.attrs, "kind": KIND, "Conventions": CONVENTIONS,
                    "title": "tpjb Gaussian-process surrogate",
                    "source": f"tpjb {__version__} tpjb.surrogate",
                    "kernel": str(self.kernel_spec.build()),
                    "kernel_spec": json.dumps(self.kernel_spec.__dict__),
                    "layout": json.dumps(self.layout, sort_keys=True), "tpjb_version": __version__}
        return ds

    def save(self, path: str | Path) -> None:
        """Write the surrogate to NetCDF (no pickle), atomically (a temporary file renamed)."""
        write_netcdf(self.to_dataset(), path, kind=KIND)


def _scalar_attrs(attrs: Mapping[str, Any]) -> dict[str, Any]:
    """The string and number attributes (numpy scalars as Python ones, as NetCDF reads them back)."""
    out: dict[str, Any] = {}
    for k, v in attrs.items():
        if isinstance(v, np.generic):
            v = v.item()
        if isinstance(v, (str, int, float)) and not isinstance(v, bool):
            out[k] = v
    from tpjb.database import REPRO_ATTRS

    missing = [k for k in REPRO_ATTRS if k not in out]
    if missing:
        log.warning("surrogate: the database lacks %s; its points cannot be reproduced from the file",
                    missing)
    return out


def _coord_values(labels: list[str]) -> list[Any]:
    try:
        return [int(v) for v in labels]
    except ValueError:
        return list(labels)


# ----------------------------------------------------------------------------------------------
# fitting


def _flat_points(ds: xr.Dataset) -> xr.Dataset:
    flat = ds if "point" in ds.dims else ds.stack(point=list(INPUTS)).reset_index("point")
    return with_control_outputs(flat)


def with_control_outputs(flat: xr.Dataset) -> xr.Dataset:
    """The control coefficients a surrogate learns, from a point-form database with ``B_inj_full``.

    Added: ``B_inj_journal`` (row, pad), the journal rows of ``B_inj_full`` (:data:`CONTROL_ROWS`:
    ∂F_x, ∂F_y per pad pressure at fixed pad coordinates), and ``B_inj_reduced`` (row, pad), the
    same rows with the pad coordinates eliminated at zero frequency,
    B_red = B_u − K_us K_ss⁻¹ B_s (:meth:`tpjb.bearing.control.ControlCoefficients.condensed`,
    from ``K_full``) — the control matrix of the 2×2 reduced coefficients a surrogate serves
    [N/Pa]; and ``B_inj_pad`` (pad_coordinate, pad), the rows of pad k's own coordinates in column
    k (``tilt`` [N m/Pa], ``mode1``… [N/Pa]; a pad's pressure moves no other pad's rows, so this is
    all of ``B_inj_full`` beyond the journal rows). Without ``B_inj_full`` the dataset is returned
    as it is.
    """
    if "B_inj_full" not in flat or "dof_row" not in flat["B_inj_full"].dims:
        return flat
    from tpjb.bearing.control import ControlCoefficients

    B = flat["B_inj_full"].transpose("point", "dof_row", "pad")
    dofs = tuple(str(d) for d in B["dof_row"].values)
    coords = {"row": list(CONTROL_ROWS), "pad": B["pad"].values}

    def rows(values: np.ndarray, what: str) -> xr.DataArray:
        what = f"journal force per unit injection pressure of each pad, {what}"
        return xr.DataArray(values, dims=["point", "row", "pad"], coords=coords,
                            attrs={"units": "N Pa-1", "long_name": what})

    out = flat.assign(B_inj_journal=rows(B.sel(dof_row=list(CONTROL_ROWS)).values.astype(float),
                                         "at fixed pad coordinates"))
    names = list(dict.fromkeys(d.split("_", 1)[1] for d in dofs if d.startswith("pad")))   # tilt, mode1…
    if names:
        own = np.stack([np.stack([B.sel(dof_row=f"pad{k}_{c}", pad=k).values.astype(float)
                                  for k in B["pad"].values], axis=-1) for c in names], axis=1)
        out = out.assign(B_inj_pad=xr.DataArray(
            own, dims=["point", "pad_coordinate", "pad"],
            coords={"pad_coordinate": names, "pad": B["pad"].values},
            attrs={"units": "N Pa-1 (tilt: N m Pa-1)",
                   "long_name": "generalised force on each pad's own coordinates per unit injection "
                                "pressure"}))
    if "K_full" not in flat:
        return out
    K = flat["K_full"].sel(dof_row=list(dofs), dof_col=list(dofs)).transpose("point", "dof_row", "dof_col")
    red = np.full((B.sizes["point"], len(CONTROL_ROWS), B.sizes["pad"]), np.nan)
    for i, (Ki, Bi) in enumerate(zip(K.values.astype(float), B.values.astype(float), strict=True)):
        if np.isfinite(Ki).all() and np.isfinite(Bi).all():
            red[i] = ControlCoefficients(dofs=dofs, B=Bi, K=Ki).condensed()[1]
    return out.assign(B_inj_reduced=rows(red, "pad coordinates statically condensed"))


def training_table(ds: xr.Dataset, outputs: Sequence[str] | None = None) -> tuple[
        np.ndarray, np.ndarray, list[str], list[str], list[tuple[str, ...]], dict[str, dict[str, Any]]]:
    """Flatten a database (grid or point form) into inputs, outputs and their labels.

    Non-converged points are NaN in every output; variables that are all NaN are skipped.
    """
    flat = _flat_points(ds)
    x = np.column_stack([flat[c].values.astype(float) for c in INPUTS])
    ok = flat["converged"].values.astype(bool) if "converged" in flat else np.ones(x.shape[0], bool)
    names = [n for n in (outputs or DEFAULT_OUTPUTS) if n in flat.data_vars]
    rows, labels, variables, indices, layout = [], [], [], [], {}
    for name in names:
        da = flat[name].transpose("point", ...)
        vals = da.values.astype(float)
        if not np.isfinite(vals[ok]).any():
            log.info("surrogate: %s has no finite value, skipped", name)
            continue
        dims = [str(d) for d in da.dims[1:]]
        coords = {d: [str(v) for v in (da[d].values if d in da.coords else range(da.sizes[d]))]
                  for d in dims}
        layout[name] = {"dims": dims, "coords": coords,
                        "attrs": {k: str(v) for k, v in da.attrs.items() if k in ("units", "long_name")}}
        for pos in np.ndindex(*vals.shape[1:]):
            col = vals[(slice(None), *pos)].copy()
            col[~ok] = np.nan
            idx = tuple(coords[d][i] for d, i in zip(dims, pos, strict=True))
            rows.append(col)
            labels.append(f"{name}[{','.join(idx)}]" if idx else name)
            variables.append(name)
            indices.append(idx)
    return x, np.array(rows), labels, variables, indices, layout


def fit(ds: xr.Dataset, outputs: Sequence[str] | None = None, *, kernel: KernelSpec | None = None,
        n_restarts: int = 3, random_state: int = 0, log_positive: bool = True) -> Surrogate:
    """Fit one GP per scalar output of a database.

    Parameters
    ----------
    ds : database from :mod:`tpjb.database` (grid or point form); needs ``speed_rpm``,
        ``p_inj_bar`` and ``converged``.
    outputs : variable names to fit (default :data:`DEFAULT_OUTPUTS` that are present).
    kernel : hyperparameter bounds and start values.
    n_restarts : optimizer restarts from random hyperparameters (reproducible: ``random_state``).
    log_positive : fit the logarithm of outputs whose training values are all > 0.
    """
    spec = kernel or KernelSpec()
    x, y, labels, variables, indices, layout = training_table(ds, outputs)
    keep = [j for j in range(len(labels)) if np.isfinite(y[j]).sum() >= 2]
    for j in set(range(len(labels))) - set(keep):
        log.warning("surrogate output %s: fewer than 2 converged training points, not fitted", labels[j])
    y = y[keep] if keep else np.empty((0, x.shape[0]))
    labels, variables, indices = ([seq[j] for j in keep] for seq in (labels, variables, indices))
    layout = {k: v for k, v in layout.items() if k in variables}
    x_lo, x_hi = x.min(axis=0), x.max(axis=0)
    sur = Surrogate(x_train=x, y_train=y, outputs=labels, variables=variables, indices=indices,
                    transforms=[], layout=layout, x_lo=x_lo, x_hi=x_hi, thetas=np.empty((0, 0)),
                    kernel_spec=spec, attrs=_scalar_attrs(ds.attrs))
    xs = sur.scale(x)
    thetas = []
    for j, label in enumerate(labels):
        valid = y[j][np.isfinite(y[j])]
        sur.transforms.append("log" if log_positive and np.all(valid > 0) else "identity")
        mask, t = sur._targets(j)
        gp = GaussianProcessRegressor(kernel=spec.build(), normalize_y=True, n_restarts_optimizer=n_restarts,
                                      random_state=random_state)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", ConvergenceWarning)
            gp.fit(xs[mask], t)
        thetas.append(gp.kernel_.theta.copy())
        sur.models.append(gp)
        log.info("surrogate %s (%s): %s", label, sur.transforms[-1], gp.kernel_)
    sur.thetas = np.array(thetas) if thetas else np.empty((0, spec.build().n_dims))
    return sur


def from_dataset(ds: xr.Dataset, source: str | Path = "<dataset>") -> Surrogate:
    """Rebuild a surrogate from :meth:`Surrogate.to_dataset` output (checked: :func:`check_dataset`)."""
    spec = check_dataset(ds, source)
    skip = ("kernel", "kernel_spec", "layout", "Conventions", "title", "source", "kind")
    sur = Surrogate(
        x_train=ds["x_train"].values.astype(float), y_train=ds["y_train"].values.astype(float),
        outputs=[str(o) for o in ds["output"].values], variables=[str(v) for v in ds["variable"].values],
        indices=[tuple(str(i).split(",")) if str(i) else () for i in ds["index"].values],
        transforms=[str(t) for t in ds["transform"].values], layout=json.loads(ds.attrs["layout"]),
        x_lo=ds["x_lo"].values.astype(float), x_hi=ds["x_hi"].values.astype(float),
        thetas=ds["theta"].values.astype(float), kernel_spec=spec,
        attrs={k: (v.item() if isinstance(v, np.generic) else v) for k, v in ds.attrs.items()
               if k not in skip})
    sur._rebuild()
    return sur


def check_dataset(ds: xr.Dataset, source: str | Path = "<dataset>") -> KernelSpec:
    """Check a surrogate dataset; return its kernel spec or raise :class:`SurrogateFileError`."""
    kind = ds.attrs.get("kind", KIND)
    if kind != KIND:
        raise SurrogateFileError(source, f"kind is {kind!r}, not a tpjb surrogate file")
    missing = [v for v in FILE_VARIABLES if v not in ds.variables]
    missing += [a for a in ("kernel_spec", "layout") if a not in ds.attrs]
    if missing:
        raise SurrogateFileError(source, f"missing {', '.join(missing)}: not a tpjb surrogate file")
    try:
        spec_d = json.loads(ds.attrs["kernel_spec"])
        spec = KernelSpec(**{k: tuple(v) if isinstance(v, list) else v for k, v in spec_d.items()})
        layout = json.loads(ds.attrs["layout"])
    except (TypeError, ValueError) as err:
        raise SurrogateFileError(source, f"unreadable kernel_spec or layout attribute ({err})") from None
    n_out, n_train = ds["y_train"].shape if ds["y_train"].ndim == 2 else (-1, -1)
    shapes_ok = (ds["x_train"].shape == (n_train, len(INPUTS)) and ds["theta"].ndim == 2
                 and ds["theta"].shape == (n_out, spec.build().n_dims)
                 and all(ds[v].shape == (n_out,) for v in ("transform", "variable", "index"))
                 and ds["x_lo"].shape == ds["x_hi"].shape == (len(INPUTS),))
    if not shapes_ok:
        raise SurrogateFileError(source, "inconsistent array shapes (training data, hyperparameters)")
    for name in ("theta", "x_train", "x_lo", "x_hi"):
        if not np.all(np.isfinite(ds[name].values.astype(float))):
            raise SurrogateFileError(source, f"{name} holds NaN or infinite values")
    unknown = sorted({str(t) for t in ds["transform"].values} - set(TRANSFORMS))
    if unknown:
        raise SurrogateFileError(source, f"unknown transform {unknown[0]!r}; allowed {list(TRANSFORMS)}")
    absent = sorted({str(v) for v in ds["variable"].values} - set(layout))
    if absent:
        raise SurrogateFileError(source, f"variable {absent[0]!r} has no layout entry")
    return spec


def load(path: str | Path) -> Surrogate:
    """Load a surrogate written by :meth:`Surrogate.save`; a file that is missing, empty,
    truncated, foreign or inconsistent raises :class:`SurrogateFileError` (one line)."""
    p = Path(path)
    if not p.is_file():
        raise SurrogateFileError(path, "no such file")
    if p.stat().st_size == 0:
        raise SurrogateFileError(path, "empty file")
    try:
        ds = read_netcdf(p)
    except (OSError, ValueError, RuntimeError, KeyError) as err:
        why = str(err).splitlines()[0] if str(err) else type(err).__name__
        raise SurrogateFileError(path, f"not a readable NetCDF file (truncated or foreign: {why})") from None
    return from_dataset(ds, path)


# ----------------------------------------------------------------------------------------------
# validation


def validate(sur: Surrogate, holdout: xr.Dataset) -> list[dict[str, Any]]:
    """Error of the surrogate at held-out points, per output.

    Returns rows with: ``output``, ``units``, ``transform``, ``n_train``, ``n_test``, ``rmse``,
    ``max_abs_error``, ``nrmse`` (rmse / range of the training values), ``max_rel_error``
    (|error| / |true|, over points with true ≠ 0), ``mean_std`` (mean predicted standard deviation)
    and ``coverage_2sigma`` (fraction of held-out points within two predicted standard deviations).
    """
    flat = _flat_points(holdout)
    ok = flat["converged"].values.astype(bool)
    pred = sur.predict(speed_rpm=flat["speed_rpm"].values[ok], p_inj_bar=flat["p_inj_bar"].values[ok])
    rows = []
    for j, label in enumerate(sur.outputs):
        name, idx = sur.variables[j], sur.indices[j]
        lay = sur.layout[name]
        sel = dict(zip(lay["dims"], [_coord_values([i])[0] for i in idx], strict=True))
        if name not in flat:
            continue
        true = flat[name].isel(point=np.flatnonzero(ok)).sel(sel).values.astype(float)
        mu = pred[name].sel(sel).values
        sd = pred[name + "_std"].sel(sel).values
        good = np.isfinite(true)
        err = (mu - true)[good]
        train = sur.y_train[j][np.isfinite(sur.y_train[j])]
        span = float(np.ptp(train)) if train.size else np.nan
        nz = np.abs(true[good]) > 0
        rows.append({
            "output": label, "units": lay["attrs"].get("units", "1"), "transform": sur.transforms[j],
            "n_train": int(train.size), "n_test": int(good.sum()),
            "rmse": float(np.sqrt(np.mean(err**2))) if err.size else np.nan,
            "max_abs_error": float(np.max(np.abs(err))) if err.size else np.nan,
            "nrmse": float(np.sqrt(np.mean(err**2)) / span) if err.size and span > 0 else np.nan,
            "max_rel_error": float(np.max(np.abs(err[nz]) / np.abs(true[good][nz]))) if nz.any() else np.nan,
            "mean_std": float(np.mean(sd[good])) if good.any() else np.nan,
            "coverage_2sigma": float(np.mean(np.abs(err) <= 2 * sd[good] + 1e-9 * np.abs(true[good])))
            if err.size else np.nan,
        })
    return rows


def rows_to_csv(rows: Sequence[Mapping[str, Any]]) -> str:
    """CSV text of validation rows (fixed column order, ``%.6g`` numbers)."""
    cols = ["output", "units", "transform", "n_train", "n_test", "rmse", "max_abs_error", "nrmse",
            "max_rel_error", "mean_std", "coverage_2sigma"]
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(cols)
    for r in rows:
        w.writerow([f"{r[c]:.6g}" if isinstance(r[c], float) else r[c] for c in cols])
    return buf.getvalue()
