"""``tpjb rotor import-ross`` — a ROSS rotor file as a tpjb rotor file (docs/ross.md).

Reads a rotor saved by ROSS (``ross.Rotor.save``: .toml or .json; ROSS must be installed, the
``ross`` extra) and writes the tpjb rotor file (docs/rotor_file.md) of
:func:`tpjb.interop.ross.rotor_file_from_ross`; an element tpjb's rotor file cannot express
(tapered, a point mass, a linked support, bearing mass terms) is a one-line error, exit status 2.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from tpjb.cli.boundary import check_output, parse_list
from tpjb.config.errors import ConfigError


def add_parser(rotor_sub: Any) -> None:
    """Register ``tpjb rotor import-ross`` under the ``rotor`` subcommands."""
    p = rotor_sub.add_parser(
        "import-ross", help="convert a ROSS rotor file (.toml/.json) into a tpjb rotor file",
        description="Convert a rotor saved by ROSS (ross.Rotor.save, .toml or .json) into a tpjb rotor file: "
                    "shaft elements, disks, bearings and seals with given coefficients (docs/ross.md). "
                    "An element the rotor file cannot hold is a one-line error, exit 2.")
    p.add_argument("ross_file", metavar="ROSS_FILE", help="rotor saved by ross.Rotor.save (.toml, .json)")
    p.add_argument("--out", required=True, help="tpjb rotor file to write (YAML)")
    p.add_argument("--speed-range-rpm", default=None, metavar="MIN,MAX",
                   help="operating range [rpm] (default: the ROSS rotor's min_w/max_w, else its "
                        "bearings' frequency range)")
    p.add_argument("--name", default=None, help="label of the rotor (default: the ROSS rotor's tag)")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    out = check_output(args.out, "--out")
    src = Path(args.ross_file)
    if not src.is_file():
        raise FileNotFoundError(2, "no such file", str(src))
    if src.suffix.lower() not in (".toml", ".json"):
        raise ConfigError("ROSS_FILE", str(src), "must be a .toml or .json file written by ross.Rotor.save")
    speed_range = None
    if args.speed_range_rpm is not None:
        speed_range = parse_list(args.speed_range_rpm, "--speed-range-rpm", lo=0.0, hi=2e5, max_count=2,
                                 unit="rpm")
        if len(speed_range) != 2 or not 0 < speed_range[0] <= speed_range[1]:
            raise ConfigError("--speed-range-rpm", args.speed_range_rpm,
                              "must be MIN,MAX with 0 < MIN <= MAX")
    try:
        import ross
    except ImportError:
        raise ConfigError("ROSS_FILE", str(src), "needs ROSS: pip install 'tpjb[ross]'") from None
    from tpjb.interop.ross import rotor_file_from_ross, write_rotor_file

    try:
        rotor = ross.Rotor.load(str(src))
    except Exception as err:  # noqa: BLE001 - ROSS raises whatever its reader meets
        raise ConfigError("ROSS_FILE", str(src), f"not a rotor saved by ROSS ({type(err).__name__}: "
                          f"{err})") from None
    try:
        data = rotor_file_from_ross(rotor, speed_range_rpm=speed_range, name=args.name)
    except ValueError as err:
        raise ConfigError("ROSS_FILE", str(src), str(err)) from None
    write_rotor_file(data, out, source=f"the ROSS file {src.name}")
    from tpjb.config.rotor import load_rotor

    load_rotor(out)      # what was written reads back as a valid rotor file
    print(f"tpjb: wrote {out}: {len(data['shaft'])} shaft elements, {len(data.get('disks', []))} disks, "
          f"{len(data['bearings'])} supports", file=sys.stderr)
    return 0
