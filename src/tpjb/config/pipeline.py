"""Semantic checks of the pipeline config, before any job runs.

The JSON schema (``config/schema.yaml``) checks types and fills defaults; this module checks what
a schema cannot: numbers finite and in the ranges of :mod:`tpjb.config.ranges`, ordered ranges,
grid points that would merge when rounded to the pipeline's keys (integer rpm, integer kPa), a
``results_dir`` inside the working directory, bearing and rotor files that exist and load (with
the solver's mesh override), rotor nodes, the probe node and the unbalance cases against the
rotor file. ``workflow/rules/common.smk`` calls :func:`check_pipeline_config` right after the
schema validation; every problem is one :class:`~tpjb.config.errors.ConfigError` naming the
config key.

:func:`stop_on_config_error` lets a grid-point job stop the run on a configuration error
instead of recording it as a failed point.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from pathlib import Path, PurePosixPath
from typing import Any

from tpjb.config import ranges
from tpjb.config.errors import ConfigError, check_number
from tpjb.config.yamlfile import read_yaml

MAX_POINTS = 100_000        # grid, design and held-out points together


def load_pipeline_config(path: str | Path) -> Any:
    """Read a pipeline config file strictly (size cap, UTF-8, no aliases or duplicate keys)."""
    return read_yaml(path, "pipeline config")


def _resolve(path: str, base: Path | None) -> Path:
    """As the pipeline's ``repo_file``: the path as given when it exists, else under ``base``."""
    p = Path(path)
    if p.is_absolute() or p.exists() or base is None:
        return p
    return base / p


def _range(values: Iterable[Any], field: str, lo: float, hi: float, lo_open: bool = False) -> list[float]:
    return [check_number(v, f"{field}[{i}]", lo=lo, hi=hi, lo_open=lo_open) for i, v in enumerate(values)]


def _no_merge(values: list[float], keys: list[int], field: str, unit: str) -> None:
    seen: dict[int, float] = {}
    for v, k in zip(values, keys, strict=True):
        if k in seen and seen[k] != v:
            raise ConfigError(field, [seen[k], v], f"{seen[k]:g} and {v:g} {unit} round to the same grid "
                              "point; give points that differ after rounding")
        seen[k] = v


def grid_speeds(spec: Any, field: str = "grid.speeds_rpm") -> list[float]:
    """The speeds [rpm] of a ``{start, stop, step}`` or list spec, checked (count capped first)."""
    lo, hi = ranges.SPEED_RPM
    if isinstance(spec, Mapping):
        start = check_number(spec.get("start"), f"{field}.start", lo=lo, hi=hi, lo_open=True)
        stop = check_number(spec.get("stop"), f"{field}.stop", lo=lo, hi=hi, lo_open=True)
        step = check_number(spec.get("step"), f"{field}.step", lo=0.0, hi=hi, lo_open=True)
        if stop < start:
            raise ConfigError(field, dict(spec), "stop must not be below start")
        n = math.floor((stop - start) / step + 1e-9) + 1
        if n > ranges.MAX_SPEEDS:
            raise ConfigError(field, dict(spec), f"gives {n} speeds; at most {ranges.MAX_SPEEDS}")
        speeds = [start + i * step for i in range(n)]
    else:
        if len(spec) > ranges.MAX_SPEEDS:
            raise ConfigError(field, spec, f"at most {ranges.MAX_SPEEDS} speeds")
        speeds = _range(spec, field, lo, hi, lo_open=True)
    _no_merge(speeds, [round(s) for s in speeds], field, "rpm")
    return speeds


def _check_results_dir(cfg: Mapping[str, Any]) -> None:
    rd = cfg.get("results_dir", "results")
    parts = PurePosixPath(str(rd).replace("\\", "/")).parts
    if not str(rd).strip() or PurePosixPath(str(rd)).is_absolute() or ".." in parts or parts in ((), (".",)):
        raise ConfigError("results_dir", rd, "must be a non-empty relative directory below the working "
                          "directory (e.g. results), without '..'")


def _check_solver(cfg: Mapping[str, Any]) -> None:
    sv = cfg.get("solver", {})
    mu = sv.get("viscosity_pa_s")
    if mu is not None:
        check_number(mu, "solver.viscosity_pa_s", lo=0.0, hi=ranges.VISCOSITY_PA_S[1], lo_open=True)
    m = sv.get("modes_per_pad", 1)
    lo, hi = ranges.MODES_PER_PAD
    if isinstance(m, bool) or not isinstance(m, int) or not lo <= m <= hi:
        raise ConfigError("solver.modes_per_pad", m, f"must be an integer in [{lo}, {hi}]")
    if sv.get("physics") == "thd" and m != 1:
        raise ConfigError("solver.modes_per_pad", m, "thd physics has rigid pads; use 1 (or physics ethd)")


def _check_grid(cfg: Mapping[str, Any]) -> int:
    grid = cfg.get("grid", {})
    speeds = grid_speeds(grid.get("speeds_rpm", []))
    p = _range(grid.get("p_inj_bar", []), "grid.p_inj_bar", *ranges.P_INJ_BAR)
    _no_merge(p, [round(x * 100.0) for x in p], "grid.p_inj_bar", "bar (kPa keys)")
    d = cfg.get("design", {})
    for key, (lo, hi) in (("speed_range_rpm", ranges.SPEED_RPM), ("p_inj_range_bar", ranges.P_INJ_BAR)):
        if key in d:
            a, b = _range(d[key], f"design.{key}", lo, hi, lo_open=key.startswith("speed"))
            if b < a:
                raise ConfigError(f"design.{key}", d[key], "must be [low, high]")
    n = len(speeds) * len(p) + int(d.get("n_points", 0)) + int(d.get("n_holdout", 0))
    if n > MAX_POINTS:
        raise ConfigError("grid", f"{n} points", f"at most {MAX_POINTS} operating points")
    _range(cfg.get("figures", {}).get("field_speeds_rpm", []), "figures.field_speeds_rpm", *ranges.SPEED_RPM,
           lo_open=True)
    for i, pt in enumerate(cfg.get("debug", {}).get("fail_points", [])):
        check_number(pt[0], f"debug.fail_points[{i}][0]", lo=0.0, hi=ranges.SPEED_RPM[1], lo_open=True)
        check_number(pt[1], f"debug.fail_points[{i}][1]", lo=ranges.P_INJ_BAR[0], hi=ranges.P_INJ_BAR[1])
    return n


def _check_bearings(cfg: Mapping[str, Any], base: Path | None) -> None:
    from tpjb.config.bearing import load_bearing

    mesh = cfg.get("solver", {}).get("mesh")
    for name, b in cfg.get("bearings", {}).items():
        p = f"bearings.{name}"
        check_number(b.get("load_angle_deg", 270.0), f"{p}.load_angle_deg", lo=ranges.ANGLE_DEG[0],
                     hi=ranges.ANGLE_DEG[1])
        if b.get("load_n") is not None:
            check_number(b["load_n"], f"{p}.load_n", lo=0.0, hi=ranges.LOAD_N[1], lo_open=True)
        path = _resolve(str(b.get("file", "")), base)
        if not path.is_file():
            raise ConfigError(f"{p}.file", b.get("file"), f"bearing file not found (looked for {path})")
        try:
            bearing = load_bearing(path, mesh=dict(mesh) if mesh else None)
        except ConfigError as err:
            raise ConfigError(f"{p}.file", b.get("file"), f"does not load: {err}") from None
        if cfg.get("solver", {}).get("modes_per_pad", 1) > 1 and bearing.pads.type != "tilting":
            raise ConfigError("solver.modes_per_pad", cfg["solver"]["modes_per_pad"],
                              f"{p}.file has fixed pads, which are rigid; use 1")


def _check_rotor(cfg: Mapping[str, Any], base: Path | None) -> None:
    rc = cfg.get("rotor", {})
    for key in ("campbell_speeds_rpm", "unbalance_speeds_rpm"):
        spec = rc.get(key)
        if spec:
            top = ranges.SPEED_RPM[1]
            a = check_number(spec.get("start"), f"rotor.{key}.start", lo=0.0, hi=top, lo_open=True)
            b = check_number(spec.get("stop"), f"rotor.{key}.stop", lo=0.0, hi=top, lo_open=True)
            if b < a:
                raise ConfigError(f"rotor.{key}", dict(spec), "stop must not be below start")
            if not 2 <= int(spec.get("num", 2)) <= ranges.MAX_SPEEDS:
                raise ConfigError(f"rotor.{key}.num", spec.get("num"),
                                  f"must lie in [2, {ranges.MAX_SPEEDS}]")
    if int(rc.get("n_modes", 8)) > ranges.N_MODES[1]:
        raise ConfigError("rotor.n_modes", rc["n_modes"], f"must lie in {list(ranges.N_MODES)}")
    if rc.get("file") is None:
        return
    from tpjb.config.rotor import load_rotor

    path = _resolve(str(rc["file"]), base)
    if not path.is_file():
        raise ConfigError("rotor.file", rc["file"], f"rotor file not found (looked for {path})")
    try:
        rf = load_rotor(path)
    except ConfigError as err:
        raise ConfigError("rotor.file", rc["file"], f"does not load: {err}") from None
    nodes = [n for la in rf.rotor.layers for n in (la.node, la.node + 1)]
    first, last = min(nodes), max(nodes)
    probe = rc.get("probe_node")
    if probe is not None and not first <= probe <= last:
        raise ConfigError("rotor.probe_node", probe, f"must be a node of {rc['file']}, {first}…{last}")
    cases = rc.get("unbalance_cases")
    names = sorted({u.name for u in rf.unbalance})
    for i, c in enumerate(cases or []):
        if c not in names and c != "all":
            raise ConfigError(f"rotor.unbalance_cases[{i}]", c,
                              f"no such case in {rc['file']}; cases are {names}")
    for name, b in cfg.get("bearings", {}).items():
        for i, n in enumerate(b.get("rotor_nodes", [])):
            if not first <= n <= last:
                raise ConfigError(f"bearings.{name}.rotor_nodes[{i}]", n,
                                  f"must be a node of {rc['file']}, {first}…{last}")


def check_pipeline_config(cfg: Mapping[str, Any], base: str | Path | None = None,
                          files: Iterable[str | Path] = ()) -> None:
    """Check a schema-validated pipeline config; raise ConfigError on the first problem.

    Parameters
    ----------
    cfg : the config after ``snakemake.utils.validate`` (defaults filled).
    base : directory that relative file paths fall back to (the repository), as ``repo_file``.
    files : the config files read, re-read strictly for aliases, duplicate keys and encoding.
    """
    check_config_files(files)
    b = Path(base) if base is not None else None
    _check_results_dir(cfg)
    _check_solver(cfg)
    _check_grid(cfg)
    _check_rotor(cfg, b)
    _check_bearings(cfg, b)


def check_config_files(files: Iterable[str | Path]) -> None:
    """Re-read the config files strictly (aliases, duplicate keys, encoding, size): before the schema
    validation, which would otherwise walk an alias bomb's expansion."""
    for f in files:
        load_pipeline_config(f)


def validate_config(cfg: Any, schema: str | Path) -> None:
    """``snakemake.utils.validate`` against the JSON ``schema`` file (types, allowed values,
    defaults filled in), its refusal as one :class:`ConfigError` naming the key, the value and
    what is allowed (instead of Snakemake's page of schema text)."""
    from snakemake.utils import validate

    try:
        validate(cfg, str(schema))
    except Exception as err:
        cause = err.__context__                  # the jsonschema ValidationError
        if not hasattr(cause, "absolute_path"):
            raise
        field = ".".join(str(k) for k in cause.absolute_path) or "config"
        allowed = (f"must be one of {list(cause.validator_value)}" if cause.validator == "enum"
                   else cause.message)
        raise ConfigError(field, cause.instance, allowed) from None


def exit_on_config_error(check: Any, *args: Any, **kwargs: Any) -> None:
    """Run a check for the Snakefile; a ConfigError ends Snakemake with its one line."""
    try:
        check(*args, **kwargs)
    except (ConfigError, FileNotFoundError) as err:
        raise SystemExit(f"tpjb config: {err}") from None


def stop_on_config_error(attrs: Mapping[str, Any]) -> None:
    """Raise the ConfigError a grid point recorded (``attrs["error"]``), so that the run stops at
    once with its message instead of recording the point as failed; solver failures pass."""
    err = str(attrs.get("error", ""))
    prefix = f"{ConfigError.__name__}: "
    if err.startswith(prefix):
        raise PointConfigError(err[len(prefix):])


class PointConfigError(ConfigError):
    """A configuration error met inside a grid-point job (its message as recorded)."""

    def __init__(self, message: str) -> None:
        Exception.__init__(self, message)
        self.field, self.value, self.allowed, self.source = "<point>", None, message, None
