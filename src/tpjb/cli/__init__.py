"""The ``tpjb`` command line (docs/contracts.md).

Subcommands register themselves through ``add_parser(subparsers)`` in their own module and are run
through the ``func`` default they set. Every command ends in one line on failure, never a
traceback (``tpjb.cli.boundary``): exit 2 for bad input (a ``ConfigError``, a bad argument, a
missing file), exit 1 for a solver failure (its JSON written with ``converged: false``).
``TPJB_DEBUG=1`` re-raises unexpected errors with their traceback.

Verbosity: ``-v`` (info; ``-vv`` debug) and ``-q`` (errors only, no progress bars) are accepted
before the subcommand (``tpjb -v solve ...``) or anywhere after it (``tpjb solve ... -v``); they
configure the ``tpjb`` loggers and progress bars (:func:`tpjb.progress.configure`). Python warnings
raised by the library (e.g. a starved groove) are shown as one line,
``tpjb: warning: <Category>: <message>``.
"""

from __future__ import annotations

import argparse
import os
import sys
import warnings
from collections.abc import Sequence
from typing import Any

from tpjb import __version__
from tpjb.cli.boundary import OneLineParser, SolverFailed
from tpjb.config.errors import ConfigError, one_line

EXIT_BAD_INPUT = 2
EXIT_FAILED = 1


def build_parser() -> OneLineParser:
    from tpjb.cli import check, rotor, solve, sweep

    parser = OneLineParser(prog="tpjb", description=__doc__.splitlines()[0])
    parser.add_argument("--version", action="version", version=f"tpjb {__version__}")
    _add_verbosity(parser, count=0, flag=False)
    sub = parser.add_subparsers(dest="command", required=True)
    solve.add_parser(sub)
    sweep.add_parser(sub)
    rotor.add_parser(sub)
    check.add_parser(sub)
    for p in _subparsers(parser):
        _add_verbosity(p, count=argparse.SUPPRESS, flag=argparse.SUPPRESS)  # absent: the top level's
    return parser


def _add_verbosity(parser: argparse.ArgumentParser, count: Any, flag: Any) -> None:
    parser.add_argument("-v", "--verbose", action="count", default=count,
                        help="more log output: -v progress messages, -vv debug")
    parser.add_argument("-q", "--quiet", action="store_true", default=flag,
                        help="errors only: no warnings, log messages or progress bars")


def _subparsers(parser: argparse.ArgumentParser) -> list[argparse.ArgumentParser]:
    """Every parser below ``parser`` (subcommands and their own subcommands)."""
    found = []
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for child in action.choices.values():
                found += [child, *_subparsers(child)]
    return found


def verbosity(args: argparse.Namespace) -> int:
    """−1 for ``-q``, else the number of ``-v``."""
    return -1 if getattr(args, "quiet", False) else int(getattr(args, "verbose", 0) or 0)


def _show_warning(message: Warning | str, category: type[Warning], filename: str, lineno: int,
                  file: Any = None, line: str | None = None) -> None:
    """``warnings.showwarning`` for the command line: one line, no source path or code line."""
    print(f"tpjb: warning: {category.__name__}: {one_line(str(message))}", file=file or sys.stderr)


def _quiet_warning(*_args: Any, **_kwargs: Any) -> None:
    """``warnings.showwarning`` under ``-q``: nothing."""


def _say(text: str) -> None:
    print(f"tpjb: {one_line(text)}", file=sys.stderr)


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:          # argparse: --help, --version (0) or a one-line error (2)
        return exc.code if isinstance(exc.code, int) else EXIT_BAD_INPUT
    from tpjb import progress

    level = verbosity(args)
    progress.configure(level)
    shown = warnings.showwarning
    warnings.showwarning = _quiet_warning if level < 0 else _show_warning
    try:
        return _run(args)
    finally:
        warnings.showwarning = shown


def _run(args: argparse.Namespace) -> int:
    """``args.func(args)`` inside the error boundary (the exit status)."""
    try:
        return int(args.func(args) or 0)
    except ConfigError as err:
        _say(f"error: {err}")
        return EXIT_BAD_INPUT
    except FileNotFoundError as err:
        _say(f"error: file not found: {err.filename or err}")
        return EXIT_BAD_INPUT
    except SolverFailed as err:
        _say(f"solver failed: {err}")
        return EXIT_FAILED
    except OSError as err:             # writing a result after the checks (disk full, ...)
        _say(f"error: {err}")
        return EXIT_FAILED
    except Exception as err:  # noqa: BLE001 - the last resort: still one line
        if os.environ.get("TPJB_DEBUG"):
            raise
        _say(f"internal error: {type(err).__name__}: {err} (TPJB_DEBUG=1 shows the traceback)")
        return EXIT_FAILED


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
