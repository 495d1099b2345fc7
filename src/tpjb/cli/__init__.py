"""The ``tpjb`` command line (DESIGN.md §6).

Subcommands register themselves through ``add_parser(subparsers)`` in their own module and are run
through the ``func`` default they set. Bad input (``ConfigError``, a missing file) is reported in one
line on stderr with exit status 2, never as a traceback.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence

from tpjb import __version__
from tpjb.config.errors import ConfigError

EXIT_BAD_INPUT = 2


def build_parser() -> argparse.ArgumentParser:
    from tpjb.cli import rotor, solve

    parser = argparse.ArgumentParser(prog="tpjb", description=__doc__.splitlines()[0])
    parser.add_argument("--version", action="version", version=f"tpjb {__version__}")
    sub = parser.add_subparsers(dest="command", required=True)
    solve.add_parser(sub)
    rotor.add_parser(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.func(args) or 0)
    except ConfigError as err:
        print(f"tpjb: error: {err}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except FileNotFoundError as err:
        print(f"tpjb: error: file not found: {err.filename or err}", file=sys.stderr)
        return EXIT_BAD_INPUT


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
