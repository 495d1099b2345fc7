"""``tpjb sweep``: a speed × injection-pressure grid (or a load ramp) of one bearing, solved by
continuation, written as the pipeline's coefficient database (docs/sweep.md).

How it runs:

* The points are cut into *chains*: one chain along speed per injection pressure (a load ramp is
  one chain along load). Each chain is solved by :func:`tpjb.bearing.continuation.continuation`,
  every point started from its neighbour's converged state, and chains run in ``--jobs``
  processes (a chain is cut in pieces when there are fewer chains than processes).
* Every point is written, as soon as its chain is done, to the points directory as a JSON file of
  ``tpjb solve``'s format plus ``start_state_x`` (its converged state) and ``sweep_settings`` (a
  hash of everything that changes the answer). A rerun reuses every point file made with the same
  settings and solves only the missing points, each gap started from its nearest finished
  neighbour; points that did not converge are kept (and retried only with ``--retry-failed``).
* The database (NetCDF) has the pipeline's variables, attributes and dims ``(speed_rpm,
  p_inj_bar)``; ``--csv`` adds the coefficient table. Failed points keep their place with
  ``converged = 0``; the command then exits 1 after writing everything.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import logging
import math
import resource
import sys
import time
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from tpjb.cli.boundary import check_output, int_arg, number_arg, parse_list
from tpjb.cli.solve import add_solver_options, mesh_override, solver_setup
from tpjb.config import ranges
from tpjb.config.errors import ConfigError, one_line, short_repr

log = logging.getLogger("tpjb.sweep")

#: Fewest points in a piece of a chain cut for more processes.
MIN_PIECE = 3


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "sweep", help="solve a speed x injection-pressure grid (or a load ramp) into a database",
        description="Solve a bearing over a grid of speeds and injection pressures (or over a ramp of "
                    "loads), each chain of points by continuation from its neighbour, and write the "
                    "pipeline's coefficient database (NetCDF, dims speed_rpm x p_inj_bar), optionally a "
                    "CSV table. Every point is kept as a JSON file in the points directory: a rerun "
                    "solves only what is missing. Exit 1 if a point did not converge (it is kept, "
                    "converged = 0), 2 for bad input. docs/sweep.md describes it.")
    p.add_argument("bearing", help="bearing file (YAML, docs/contracts.md)")
    p.add_argument("--speeds-rpm", required=True,
                   help="journal speeds [rpm]: a,b,c or start:stop:step (stop included), each in (0, 2e5]")
    p.add_argument("--p-inj-bar", default="0",
                   help="injection pressures [bar]: a,b,c or start:stop:step, each in [0, 2000] (default 0)")
    p.add_argument("--load-n", required=True,
                   help="static load [N] in [0, 1e8]; several (a,b,c or start:stop:step) make a load ramp "
                        "at one speed and one pressure")
    p.add_argument("--load-angle-deg", type=number_arg(*ranges.ANGLE_DEG), default=270.0,
                   help="direction the load acts in, from +x counter-clockwise [deg] (270 = -y)")
    add_solver_options(p)
    p.add_argument("--jobs", type=int_arg(1, 256), default=1, help="processes to run chains in, [1, 256]")
    p.add_argument("--out", type=Path, required=True, help="database to write (NetCDF)")
    p.add_argument("--csv", type=Path, default=None, help="also write the coefficient table (CSV) here")
    p.add_argument("--points-dir", type=Path, default=None,
                   help="directory of the per-point JSON files (default: beside --out, OUT.points)")
    p.add_argument("--retry-failed", action="store_true",
                   help="solve again the stored points that did not converge (default: keep them)")
    p.add_argument("--no-continuation", action="store_true",
                   help="solve every point from scratch, as separate tpjb solve calls would")
    p.add_argument("--summary", action="store_true",
                   help="also print a table on stderr: one line per point (converged, eccentricity, h_min, "
                        "T_max, power, K_yy, C_yy, the first warning)")
    p.set_defaults(func=run)


# ----------------------------------------------------------------------------------------------
# the plan


@dataclass(frozen=True)
class Plan:
    """What a sweep solves: the operating points in user units and how they chain."""

    speeds_rpm: tuple[float, ...]
    p_inj_bar: tuple[float, ...]
    loads_n: tuple[float, ...]
    load_angle_deg: float

    @property
    def ramp(self) -> bool:
        """A load ramp (several loads at one speed and pressure)."""
        return len(self.loads_n) > 1

    def chains(self) -> list[list[tuple[float, float, float]]]:
        """(speed, pressure, load) chains: along speed per pressure, or along load for a ramp."""
        if self.ramp:
            return [[(self.speeds_rpm[0], self.p_inj_bar[0], w) for w in self.loads_n]]
        return [[(n, p, self.loads_n[0]) for n in self.speeds_rpm] for p in self.p_inj_bar]


def _sorted_unique(values: list[float]) -> tuple[float, ...]:
    return tuple(sorted(set(values)))


def make_plan(speeds: str, pressures: str, loads: str, load_angle_deg: float) -> Plan:
    """Parse the list arguments (ConfigError naming the argument and the allowed range)."""
    n = parse_list(speeds, "--speeds-rpm", lo=ranges.SPEED_RPM[0], hi=ranges.SPEED_RPM[1],
                   max_count=ranges.MAX_SPEEDS, unit="rpm")
    if min(n) <= 0.0:
        raise ConfigError("--speeds-rpm", speeds, "every speed must lie in (0, 2e5] rpm")
    p = parse_list(pressures, "--p-inj-bar", lo=ranges.P_INJ_BAR[0], hi=ranges.P_INJ_BAR[1],
                   max_count=ranges.MAX_PRESSURES, unit="bar")
    w = parse_list(loads, "--load-n", lo=ranges.LOAD_N[0], hi=ranges.LOAD_N[1],
                   max_count=ranges.MAX_SPEEDS, unit="N")
    plan = Plan(_sorted_unique(n), _sorted_unique(p), _sorted_unique(w), float(load_angle_deg))
    if plan.ramp and (len(plan.speeds_rpm) > 1 or len(plan.p_inj_bar) > 1):
        raise ConfigError("--load-n", loads, "several loads make a load ramp: give one speed and one "
                          "injection pressure with it")
    return plan


# ----------------------------------------------------------------------------------------------
# point files


def point_name(speed_rpm: float, p_inj_bar: float, load_n: float) -> str:
    """File name of one point in the points directory."""
    return f"rpm~{speed_rpm:.10g}_pinj~{p_inj_bar:.10g}_load~{load_n:.10g}.json"


def settings_hash(bearing_file: str | Path, settings: dict[str, Any]) -> str:
    """Hash of the bearing file's bytes and every setting that changes a point's answer."""
    digest = hashlib.sha256(Path(bearing_file).read_bytes()).hexdigest()
    text = json.dumps({"bearing_sha256": digest, **settings}, sort_keys=True, default=str)
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def read_point_file(path: Path, key: str, where: tuple[float, float, float]) -> tuple[dict | None, str]:
    """The stored result at ``path`` if it is whole, of these settings and of this point, else
    ``None`` and why not (``""``: no file)."""
    if not path.is_file():
        return None, ""
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
        found = (float(data["speed_rpm"]), float(data["p_inj_bar"]), float(data["load_n"]))
        same = data.get("sweep_settings") == key and all(
            math.isclose(a, b, rel_tol=1e-9, abs_tol=1e-9) for a, b in zip(found, where, strict=True))
    except (OSError, ValueError, KeyError, TypeError) as err:
        return None, f"unreadable ({one_line(str(err), 80)})"
    return (data, "") if same else (None, "made with other settings")


def stored_points(chains: list[list[tuple[float, float, float]]], points_dir: Path, key: str,
                  retry_failed: bool) -> dict[tuple[float, float, float], dict]:
    """The reusable point files of ``chains``; one warning line per reason a file is not reused."""
    done: dict[tuple[float, float, float], dict] = {}
    dropped: dict[str, list[str]] = {}
    for pt in (pt for c in chains for pt in c):
        data, why = read_point_file(points_dir / point_name(*pt), key, pt)
        if data is not None and (data.get("converged") or not retry_failed):
            done[pt] = data
        elif why:
            dropped.setdefault(why.split(" (")[0], []).append(point_name(*pt))
    for why, names in dropped.items():
        log.warning("%d point file(s) in %s %s, solved again (e.g. %s)", len(names), points_dir, why,
                    names[0])
    return done


# ----------------------------------------------------------------------------------------------
# solving (in this process or a worker process)


@dataclass
class Run:
    """A piece of a chain to solve in one go: its points in order and the state to start from."""

    points: list[tuple[float, float, float]]
    start_x: list[float] | None = None


@dataclass
class Job:
    """Everything a process needs to solve runs (picklable)."""

    bearing_file: str
    mesh: dict[str, int] | None
    options: dict[str, Any]
    load_angle_deg: float
    points_dir: str
    key: str
    continuation: bool
    no_cache: bool
    basis_file: str | None = None
    influence_file: str | None = None
    extra: dict[str, Any] = field(default_factory=dict)   # loaded inputs (in-process runs only)


class BadPointInput(Exception):
    """A ConfigError raised in a worker process (re-raised as one by the command)."""

    def __init__(self, field_: str, value: str, allowed: str) -> None:
        super().__init__(field_, value, allowed)


_LOADED: dict[tuple[Any, ...], tuple[Any, dict[str, Any]]] = {}


def _inputs(job: Job) -> tuple[Any, dict[str, Any]]:
    """The bearing and extra inputs of ``job``, loaded once per process."""
    k = (job.bearing_file, json.dumps(job.mesh, sort_keys=True), job.basis_file, job.influence_file)
    if k not in _LOADED:
        from tpjb import cache, database
        from tpjb.config import load_bearing

        cache.enable(not job.no_cache)
        extra = dict(job.extra)
        if job.basis_file and "basis" not in extra:
            extra["basis"] = database.pad_basis(job.basis_file)
        if job.influence_file and "thermal_influence" not in extra:
            extra["thermal_influence"] = database.thermal_influence(job.influence_file)
        _LOADED[k] = (load_bearing(job.bearing_file, mesh=job.mesh), extra)
    return _LOADED[k]


def solve_run(job: Job, run: Run) -> list[bool]:
    """Solve ``run`` and write its point files; the converged flag of each point."""
    try:
        results = _solve(job, run)
    except ConfigError as err:
        raise BadPointInput(err.field, short_repr(err.value), err.allowed) from None
    flags = []
    from tpjb.io.atomic import write_json_atomic

    for (n, p, w), data in zip(run.points, results, strict=True):
        data["sweep_settings"] = job.key
        write_json_atomic(Path(job.points_dir) / point_name(n, p, w), data, indent=1)
        flags.append(bool(data.get("converged")))
    return flags


def _solve(job: Job, run: Run) -> list[dict[str, Any]]:
    """The JSON dictionaries of ``run``'s points (a raising solve becomes ``converged: false``)."""
    import numpy as np

    from tpjb.bearing.continuation import Point, continuation
    from tpjb.bearing.point import StartState
    from tpjb.bearing.solve import solve_point

    bearing, extra = _inputs(job)
    pts = [Point(n, w, job.load_angle_deg, p) for n, p, w in run.points]
    start = None if run.start_x is None else StartState(X=np.asarray(run.start_x, dtype=float))
    results: list[Any] | None = None
    if job.continuation:
        try:
            results = continuation(bearing, pts, start=start, **job.options, **extra)
        except ConfigError:
            raise
        except Exception as exc:  # noqa: BLE001 - the chain is solved point by point instead
            log.warning("continuation from %s failed (%s); its points are solved one by one",
                        _where(run.points[0]), one_line(f"{type(exc).__name__}: {exc}", 200))
    out = []
    for i, pt in enumerate(pts):
        if results is not None:
            r: Any = results[i]
        else:
            try:
                r = solve_point(bearing, **pt.kwargs(), **job.options, **extra)
            except ConfigError:
                raise
            except Exception as exc:  # noqa: BLE001 - recorded, never silent
                out.append({**pt.kwargs(), **job.options, "converged": False,
                            "message": one_line(f"{type(exc).__name__}: {exc}"), "warnings": [],
                            "start_state_x": None})
                continue
        data = r.to_json_dict()
        data["start_state_x"] = None if r.start_state is None else [float(v) for v in r.start_state.X]
        out.append(data)
    return out


def _where(point: tuple[float, float, float]) -> str:
    n, p, w = point
    return f"{n:g} rpm / {p:g} bar / {w:g} N"


# ----------------------------------------------------------------------------------------------
# what is left to solve


def pending_runs(chains: list[list[tuple[float, float, float]]], done: dict[tuple[float, float, float], dict],
                 continued: bool) -> list[Run]:
    """The missing points of every chain as runs, each gap started from its nearest finished
    (converged) neighbour: forward from the one before it, or backward from the one after it when
    the gap opens the chain."""
    runs: list[Run] = []
    for chain in chains:
        i = 0
        while i < len(chain):
            if chain[i] in done:
                i += 1
                continue
            j = i
            while j < len(chain) and chain[j] not in done:
                j += 1
            gap = chain[i:j]
            before = done.get(chain[i - 1]) if i > 0 else None
            after = done.get(chain[j]) if j < len(chain) else None
            if not continued:
                runs += [Run([pt]) for pt in gap]
            elif before is not None and before.get("start_state_x"):
                runs.append(Run(gap, before["start_state_x"]))
            elif after is not None and after.get("start_state_x"):
                runs.append(Run(gap[::-1], after["start_state_x"]))
            else:
                runs.append(Run(gap))
            i = j
    return runs


def spread(runs: list[Run], jobs: int) -> list[Run]:
    """Cut the longest runs in halves (the second half from scratch) until every process has one,
    keeping pieces of at least :data:`MIN_PIECE` points."""
    runs = list(runs)
    while len(runs) < jobs:
        longest = max(range(len(runs)), key=lambda k: len(runs[k].points), default=None)
        if longest is None or len(runs[longest].points) < 2 * MIN_PIECE:
            break
        r = runs.pop(longest)
        half = len(r.points) // 2
        runs += [replace(r, points=r.points[:half]), Run(r.points[half:])]
    return runs


def _worker_start(verbosity: int) -> None:
    """A worker process logs and warns as the command does (one line each, ``-q`` silences)."""
    import warnings

    from tpjb import cli, progress

    progress.configure(verbosity)
    warnings.showwarning = cli._quiet_warning if verbosity < 0 else cli._show_warning


def solve_runs(job: Job, runs: list[Run], jobs: int, verbosity: int = 0) -> None:
    """Solve ``runs`` here (one process) or in ``jobs`` processes, with a progress bar in points."""
    from tpjb import progress

    total = sum(len(r.points) for r in runs)
    with progress.bar(total, desc="sweep", unit="point") as b:
        if jobs <= 1 or len(runs) <= 1:
            for r in runs:
                _report(r, solve_run(job, r))
                b.update(len(r.points))
            return
        import multiprocessing
        from concurrent.futures import ProcessPoolExecutor, as_completed

        remote = replace(job, extra={})
        spawn = multiprocessing.get_context("spawn")
        with ProcessPoolExecutor(max_workers=min(jobs, len(runs)), mp_context=spawn,
                                 initializer=_worker_start, initargs=(verbosity,)) as pool:
            futures = {pool.submit(solve_run, remote, r): r for r in runs}
            try:
                for fut in as_completed(futures):
                    _report(futures[fut], fut.result())
                    b.update(len(futures[fut].points))
            except BaseException:
                pool.shutdown(wait=False, cancel_futures=True)
                raise


def _report(r: Run, flags: list[bool]) -> None:
    log.info("solved %d point(s) from %s, %d converged", len(r.points), _where(r.points[0]), sum(flags))


# ----------------------------------------------------------------------------------------------
# the command


def run(args: argparse.Namespace) -> int:
    t0 = time.perf_counter()
    plan = make_plan(args.speeds_rpm, args.p_inj_bar, args.load_n, args.load_angle_deg)
    check_output(args.out)
    if args.csv is not None:
        check_output(args.csv, "--csv")
    points_dir = Path(args.points_dir) if args.points_dir is not None else args.out.with_suffix(".points")
    if points_dir.exists() and not points_dir.is_dir():
        raise ConfigError("--points-dir", str(points_dir), "is a file; give a directory")
    check_output(points_dir / "point.json", "--points-dir")
    bearing, options, extra = solver_setup(args)
    _check_options(bearing, options)
    mesh = mesh_override(args)
    settings = {"mesh": mesh, "load_angle_deg": plan.load_angle_deg, "continuation": not args.no_continuation,
                "basis": None if args.basis is None else str(args.basis),
                "thermal_influence": None if args.thermal_influence is None else str(args.thermal_influence),
                **options}
    key = settings_hash(args.bearing, settings)
    chains = plan.chains()
    done = stored_points(chains, points_dir, key, args.retry_failed)
    runs = spread(pending_runs(chains, done, not args.no_continuation), args.jobs)
    job = Job(bearing_file=str(args.bearing), mesh=mesh, options=options, load_angle_deg=plan.load_angle_deg,
              points_dir=str(points_dir), key=key, continuation=not args.no_continuation,
              no_cache=args.no_cache, basis_file=None if args.basis is None else str(args.basis),
              influence_file=None if args.thermal_influence is None else str(args.thermal_influence),
              extra=extra)
    _LOADED[(job.bearing_file, json.dumps(mesh, sort_keys=True), job.basis_file, job.influence_file)] = (
        bearing, extra)
    try:
        from tpjb.cli import verbosity

        solve_runs(job, runs, args.jobs, verbosity(args))
    except BadPointInput as err:
        raise ConfigError(*err.args) from None
    results = []
    for pt in (pt for c in chains for pt in c):
        data = json.loads((points_dir / point_name(*pt)).read_text(encoding="utf-8"))
        # the planned values: the result's own went through rad/s and back (3999.9999999999995)
        results.append({**data, "speed_rpm": pt[0], "p_inj_bar": pt[1], "load_n": pt[2]})
    write_outputs(results, plan, args, mesh, options)
    if args.summary:
        print(summary_table(results, plan.ramp), file=sys.stderr)
    return _finish(args, results, len(done), t0, points_dir)


def write_outputs(results: list[dict[str, Any]], plan: Plan, args: argparse.Namespace,
                  mesh: dict[str, int] | None, options: dict[str, Any]) -> None:
    """The database (grid form; a load ramp: point form with a ``load_n`` coordinate) and the CSV."""
    import numpy as np

    from tpjb import database, export
    from tpjb.io.atomic import write_text_atomic

    attrs = database.global_attrs(bearing_file=str(args.bearing), load_n=plan.loads_n[0],
                                  load_angle_deg=plan.load_angle_deg, mesh=mesh, **options)
    attrs["history"] += " (tpjb sweep)"
    points = [database.point_dataset(r, speed_rpm=float(r["speed_rpm"]), p_inj_bar=float(r["p_inj_bar"]),
                                     attrs=attrs) for r in results]
    for ds, r in zip(points, results, strict=True):
        if r.get("warnings"):
            ds.attrs["warnings"] = "; ".join(str(w) for w in r["warnings"])
    allpts = database.combine_points(points, attrs=attrs)
    allpts["warnings"] = ("point", np.array([p.attrs.get("warnings", "") for p in points], dtype=object),
                          {"long_name": "warnings of the point (design limits, continuation notes)"})
    if plan.ramp:
        loads = np.array([float(r["load_n"]) for r in results])
        ds = allpts.assign_coords(load_n=("point", loads, {"units": "N", "long_name": "static load"}))
        ds.attrs["kind"] = "load_ramp"
        ds.attrs["load_n"] = float("nan")
        table = _with_load_column(export.coefficient_table(ds), loads)
    else:
        ds = database.to_grid(allpts)
        table = export.coefficient_table(ds)
    database.write(ds, args.out)
    if args.csv is not None:
        write_text_atomic(args.csv, table)


def _with_load_column(table: str, loads: Any) -> str:
    """The CSV ``table`` with a ``load_n`` column after ``p_inj_bar`` (one load per row)."""
    lines = table.splitlines()
    out = []
    for i, line in enumerate(lines):
        cells = line.split(",")
        cells.insert(2, "load_n" if i == 0 else f"{loads[i - 1]:.8g}")
        out.append(",".join(cells))
    return "\n".join(out) + "\n"


def summary_table(results: list[dict[str, Any]], ramp: bool = False) -> str:
    """One line per point: speed, pressure (and load for a ramp), converged, eccentricity, h_min
    [µm], T_max [°C], power [W], K_yy [MN/m], C_yy [kN s/m] and the first warning (shortened)."""
    from tpjb.cli.solve import _num as num

    head = ["rpm", "bar", *(["N"] if ramp else []), "conv", "eps", "h_min_um", "T_max_c", "power_w",
            "Kyy_MN_m", "Cyy_kNs_m", "note"]
    rows = [head]
    for r in results:
        K, C = r.get("K_reduced_n_m"), r.get("C_reduced_n_s_m")
        note = (r.get("warnings") or [""])[0] if r.get("converged") else str(r.get("message", ""))
        rows.append([f"{r['speed_rpm']:g}", f"{r['p_inj_bar']:g}", *([f"{r['load_n']:g}"] if ramp else []),
                     "yes" if r.get("converged") else "NO", num(r.get("eccentricity_ratio"), ".3f"),
                     num(r.get("h_min_m"), ".2f", 1e6), num(r.get("T_max_c"), ".1f"),
                     num(r.get("power_loss_w"), ".0f"), num(K[1][1] if K else None, ".2f", 1e-6),
                     num(C[1][1] if C else None, ".2f", 1e-3), one_line(note, 60)])
    widths = [max(len(row[k]) for row in rows) for k in range(len(head) - 1)]
    lines = ["  ".join([*(c.rjust(w) for c, w in zip(row[:-1], widths, strict=True)), row[-1]])
             for row in rows]
    return "\n".join(line.rstrip() for line in lines)


def _check_options(bearing: Any, options: dict[str, Any]) -> None:
    """The option combinations every point would refuse, refused once before any solve."""
    modes = options["modes_per_pad"]
    if options["physics"] == "thd" and modes != 1:
        raise ConfigError("--modes-per-pad", modes, "thd physics has rigid pads; use 1 (or --physics ethd)")
    if modes > 1 and bearing.pads.type != "tilting":
        raise ConfigError("--modes-per-pad", modes, "fixed pads are rigid; use 1")


def _finish(args: argparse.Namespace, results: list[dict], reused: int, t0: float, points_dir: Path) -> int:
    """The closing line(s) on stderr; exit 1 if a point did not converge."""
    failed = [r for r in results if not r.get("converged")]
    cpu = time.process_time() + resource.getrusage(resource.RUSAGE_CHILDREN).ru_utime
    wall = time.perf_counter() - t0
    if not getattr(args, "quiet", False):
        print(f"tpjb: sweep: {len(results)} points ({len(results) - reused} solved, {reused} reused), "
              f"{len(results) - len(failed)} converged, {wall:.1f} s wall, {cpu:.1f} s CPU; "
              f"wrote {args.out}" + (f" and {args.csv}" if args.csv else "") + f" (points in {points_dir})",
              file=sys.stderr)
    if failed:
        first = failed[0]
        where = _where((first["speed_rpm"], first["p_inj_bar"], first["load_n"]))
        print(f"tpjb: sweep: {len(failed)} of {len(results)} points did not converge (kept with "
              f"converged = 0); first at {where}: "
              f"{one_line(str(first.get('message', '')), 200)}", file=sys.stderr)
        return 1
    return 0
