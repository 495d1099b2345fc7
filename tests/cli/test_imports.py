"""Start-up cost: the command line and the point solver do not import the heavy optional stacks.

Each check runs in a fresh interpreter (a subprocess), so what an earlier test imported does not count.
The figure itself (the whole process of an isothermal point) is measured by
``benchmarks/bench_process.py``.
"""

import subprocess
import sys

import pytest

HEAVY = ("xarray", "matplotlib", "sklearn", "netCDF4", "snakemake", "ross", "plotly")
#: the parser needs none of the numerical stack: ``--help`` and bad arguments answer at once
NUMERICAL = ("numpy", "scipy", "yaml")
#: an isothermal point needs neither the thermal drivers nor the pad's finite-element models
THERMAL = ("tpjb.bearing.ethd", "tpjb.bearing.thermal", "tpjb.bearing.flexible", "tpjb.pad.basis")


def _imported(code: str, names: tuple[str, ...]) -> str:
    probe = f"{code}; import sys; print(' '.join(m for m in {names!r} if m in sys.modules))"
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True)
    return out.stdout.strip()


@pytest.mark.parametrize("module", ["tpjb.cli", "tpjb.bearing.solve"])
def test_module_does_not_import_heavy_stacks(module):
    found = _imported(f"import {module}", HEAVY)
    assert found == "", f"{module} imports {found}"


def test_parsing_every_subcommand_stays_light():
    """Building the whole parser (every subcommand registered) must not pull them in either, nor numpy."""
    found = _imported("from tpjb.cli import build_parser; build_parser()", HEAVY + NUMERICAL)
    assert found == "", f"build_parser imports {found}"


def test_point_solver_leaves_the_thermal_drivers_out():
    found = _imported("import tpjb.bearing.solve", THERMAL)
    assert found == "", f"tpjb.bearing.solve imports {found}"
