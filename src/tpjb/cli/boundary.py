"""The command line's error boundary: argument checks, output paths, JSON output, solver failures.

Every ``tpjb`` command ends in one of three ways (docs/contracts.md):

* exit 0 with its result;
* exit 2 and one line naming the argument or file field and the allowed range, for bad input —
  checked before anything is solved (arguments by :func:`number_arg` / :func:`int_arg` as
  argparse parses them, output paths by :func:`check_output`);
* exit 1 and one line with the reason, for a solver that fails: the JSON is still written with
  ``converged: false`` and ``message`` (:func:`guarded`).

Output files are written atomically (``tpjb.io.atomic``) as strict JSON (``null``, never NaN).
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import Any, NoReturn, TypeVar

from tpjb.config.errors import ConfigError, check_number, one_line, short_repr
from tpjb.io.atomic import dumps_json, write_json_atomic

T = TypeVar("T")


class OneLineParser(argparse.ArgumentParser):
    """``argparse`` parser whose errors are one line (no usage block) with exit status 2."""

    def error(self, message: str) -> NoReturn:
        self.exit(2, f"{self.prog}: error: {one_line(message)} (see {self.prog} --help)\n")


class SolverFailed(Exception):
    """A solver failure already written as JSON with ``converged: false``; the CLI exits 1."""


def _bounds_text(lo: float | None, hi: float | None, lo_open: bool, hi_open: bool) -> str:
    return (f"{'(' if lo_open else '['}{'-inf' if lo is None else f'{lo:g}'}, "
            f"{'inf' if hi is None else f'{hi:g}'}{')' if hi_open else ']'}")


def number_arg(lo: float | None = None, hi: float | None = None, *, lo_open: bool = False,
               hi_open: bool = False) -> Callable[[str], float]:
    """argparse ``type=``: a finite number in the interval (a one-line error otherwise)."""

    def parse(text: str) -> float:
        try:
            return check_number(text, "", lo=lo, hi=hi, lo_open=lo_open, hi_open=hi_open)
        except ConfigError as err:
            raise argparse.ArgumentTypeError(f"{short_repr(text)}: {err.allowed}") from None

    parse.__name__ = f"number in {_bounds_text(lo, hi, lo_open, hi_open)}"
    return parse


def int_arg(lo: int, hi: int) -> Callable[[str], int]:
    """argparse ``type=``: an integer in [lo, hi]."""

    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{short_repr(text)}: must be an integer in "
                                             f"[{lo}, {hi}]") from None
        if not lo <= value <= hi:
            raise argparse.ArgumentTypeError(f"{value}: must be an integer in [{lo}, {hi}]")
        return value

    parse.__name__ = f"integer in [{lo}, {hi}]"
    return parse


def parse_list(text: str, field: str, *, lo: float, hi: float, max_count: int, unit: str) -> list[float]:
    """``"a,b,c"`` or ``"start:stop:step"`` (stop included) → numbers in [lo, hi], at most ``max_count``.

    The count of a range is checked before the list is built, so ``0:1e9:1e-3`` costs nothing.
    """
    usage = f"give a,b,c or start:stop:step in {unit}"
    try:
        parts = [float(x) for x in text.split(":" if ":" in text else ",") if x.strip() or ":" in text]
    except ValueError:
        raise ConfigError(field, text, usage) from None
    if ":" in text:
        if len(parts) != 3 or not all(math.isfinite(x) for x in parts):
            raise ConfigError(field, text, usage + " (three finite numbers)")
        start, stop, step = parts
        if step <= 0 or stop < start:
            raise ConfigError(field, text, "needs step > 0 and stop ≥ start")
        n = math.floor((stop - start) / step + 1e-9) + 1
        if n > max_count:
            raise ConfigError(field, text, f"gives {n:g} values; at most {max_count} allowed")
        out = [start + k * step for k in range(n)]
    else:
        out = parts
    if not out:
        raise ConfigError(field, text, f"needs at least one value; {usage}")
    if len(out) > max_count:
        raise ConfigError(field, text, f"has {len(out)} values; at most {max_count} allowed")
    for x in out:
        check_number(x, field, lo=lo, hi=hi)
    return out


def check_output(path: str | os.PathLike[str] | None, field: str = "--out") -> Path | None:
    """Check, before any solve, that ``path`` can receive an atomically written file.

    The parent directory is created when missing (as the writers always did); refused with a
    ConfigError: a directory, a device or other non-regular file (``/dev/full``), a path below a
    file, a directory this process cannot write in.
    """
    if path is None:
        return None
    p = Path(path)
    if p.is_dir():
        raise ConfigError(field, str(p), "is a directory; give a file name")
    if p.exists() and not p.is_file():
        raise ConfigError(field, str(p), "is not a regular file (a device or pipe); give a file name")
    parent = p.parent
    for up in (parent, *parent.parents):
        if up.exists():
            if not up.is_dir():
                raise ConfigError(field, str(p), f"{up} is a file, not a directory")
            break
    try:
        parent.mkdir(parents=True, exist_ok=True)
        fd, probe = tempfile.mkstemp(prefix=f".{p.name}.", suffix=".probe", dir=parent)
        os.close(fd)
        os.unlink(probe)
    except OSError as err:
        raise ConfigError(field, str(p), f"cannot be written ({err.strerror or err})") from None
    return p


def emit_json(payload: Any, out: str | os.PathLike[str] | None, indent: int = 2) -> None:
    """Strict JSON to ``out`` (atomically) or to stdout."""
    if out is None:
        sys.stdout.write(dumps_json(payload, indent=indent) + "\n")
    else:
        write_json_atomic(out, payload, indent=indent)


def guarded(compute: Callable[[], T], out: str | os.PathLike[str] | None, info: dict[str, Any]) -> T:
    """Run a solve; a solver exception becomes JSON ``{**info, converged: false, message}`` and
    :class:`SolverFailed`. Bad input (:class:`ConfigError`) passes through (exit 2)."""
    try:
        return compute()
    except ConfigError:
        raise
    except Exception as exc:  # noqa: BLE001 - every solver failure is reported, never a traceback
        reason = one_line(f"{type(exc).__name__}: {exc}")
        emit_json({**info, "converged": False, "message": reason}, out)
        raise SolverFailed(reason) from exc


def read_pipeline_file(path: Path, field: str, reader: Callable[[Path], T], what: str) -> T:
    """Read a pipeline file given on the command line; a missing, foreign or damaged file is a
    ConfigError naming the argument."""
    if not path.is_file():
        raise ConfigError(field, str(path), "no such file")
    try:
        return reader(path)
    except ConfigError:
        raise
    except Exception as exc:  # noqa: BLE001 - netCDF4/xarray raise OSError, KeyError, ValueError...
        raise ConfigError(field, str(path), f"is not a readable {what} ({type(exc).__name__}: "
                          f"{one_line(str(exc), 120)})") from None

