"""Reference cases solved beside the configured bearing: the passive baseline (the same bearing
without injection holes) and the same bearing with another film wall model.

A pad with an open hole at 0 bar is not a conventional pad: the hole vents the film to the supply
pressure over its area, which lowers the film's stiffness and damping. The baseline of a study of
controllable lubrication is therefore the bearing *without* holes, solved on the same speed grid with
the same physics. This module writes that bearing as a bearing file (the injection block removed,
everything else as given), so that every stage of the pipeline and ``tpjb solve`` can solve it like
any other bearing, and names the rotor-study cases consistently.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml

from tpjb.config.yamlfile import read_yaml
from tpjb.io.atomic import write_text_atomic

#: Name of the case of the bearing without holes in rotor-study files (``case`` coordinates, labels).
PASSIVE = "passive"


def passive_bearing_data(data: dict[str, Any]) -> dict[str, Any]:
    """A bearing file's mapping without its ``injection`` block, renamed ``<name>-passive``."""
    out = {k: v for k, v in data.items() if k != "injection"}
    out["name"] = f"{data.get('name', 'bearing')}-passive"
    return out


def write_passive_bearing(source: str | Path, target: str | Path) -> dict[str, Any]:
    """Write the bearing file ``source`` without injection holes to ``target`` (atomically).

    Returns the mapping written. Relative paths in the file are not rewritten (bearing files hold
    none); the file is read with the strict reader of every bearing file.
    """
    data = read_yaml(source, "bearing")
    out = passive_bearing_data(data)
    header = (f"# The bearing of {Path(source).name} without injection holes (the passive baseline),\n"
              "# written by the pipeline; edit the source file, not this one.\n")
    write_text_atomic(target, header + yaml.safe_dump(out, sort_keys=False, default_flow_style=None))
    return out


def film_walls_bearing_data(data: dict[str, Any], film_walls: str) -> dict[str, Any]:
    """A bearing file's mapping with ``thermal.film_walls`` set to ``film_walls``, renamed
    ``<name>-<film_walls>``: e.g. the paper's thickness-averaged adiabatic film beside the default
    cross-film model, so that a figure can show what the assumption changes."""
    out = dict(data)
    out["thermal"] = {**(data.get("thermal") or {}), "film_walls": film_walls}
    out["name"] = f"{data.get('name', 'bearing')}-{film_walls.replace('_', '-')}"
    return out


def write_film_walls_bearing(source: str | Path, target: str | Path, film_walls: str) -> dict[str, Any]:
    """Write the bearing file ``source`` with the film wall model ``film_walls`` to ``target``
    (atomically; checked by the strict bearing reader, so a bad model name fails here)."""
    from tpjb.config import load_bearing

    out = film_walls_bearing_data(read_yaml(source, "bearing"), film_walls)
    header = (f"# The bearing of {Path(source).name} with thermal.film_walls: {film_walls},\n"
              "# written by the pipeline; edit the source file, not this one.\n")
    write_text_atomic(target, header + yaml.safe_dump(out, sort_keys=False, default_flow_style=None))
    load_bearing(Path(target))
    return out


def case_label(p_inj_bar: float | None) -> str:
    """The name of a rotor-study case: ``"passive"`` (None: no holes) or ``"<p> bar"``."""
    return PASSIVE if p_inj_bar is None else f"{float(p_inj_bar):g} bar"


__all__ = ["PASSIVE", "passive_bearing_data", "write_passive_bearing", "film_walls_bearing_data",
           "write_film_walls_bearing", "case_label"]
