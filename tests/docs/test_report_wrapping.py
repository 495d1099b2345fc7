"""``snakemake --report`` is the complete report: every figure and table output of the pipeline's
rules is wrapped in ``report()`` with a caption file that exists, and every caption is used.

Static (the rule files are read as text): a figure is an output named ``….{FMT}`` or a directory of
figures, a table an output named ``….csv``; each must sit in a ``report(`` call on its line.
The rules of ``rotor.smk`` and ``database.smk`` are wrapped by their owner (captions
``rotor.rst``, ``database_table.rst`` and ``report_md.rst`` are ready in ``workflow/report/``);
until then their cases are expected to fail.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
RULES = ROOT / "workflow/rules"
CAPTIONS = ROOT / "workflow/report"
PENDING: set[str] = set()
DIRECTIVE = re.compile(r"^    (\w+):\s*$")
PRODUCT = re.compile(r"""\.csv"|\.\{FMT\}"|figures"\)""")


def _outputs() -> list[tuple[str, int, str]]:
    found = []
    for smk in sorted(RULES.glob("*.smk")):
        section = None
        for n, line in enumerate(smk.read_text(encoding="utf-8").splitlines(), 1):
            m = DIRECTIVE.match(line)
            if m:
                section = m.group(1)
            elif line and not line.startswith(" "):
                section = None
            elif section == "output" and PRODUCT.search(line):
                found.append((smk.name, n, line.strip()))
    return found


def _case(item: tuple[str, int, str]):
    marks = [pytest.mark.xfail(reason="wrapped by the owner of that rule file", strict=False)] \
        if item[0] in PENDING else []
    return pytest.param(*item, marks=marks, id=f"{item[0]}:{item[1]}")


@pytest.mark.parametrize(("smk", "line_no", "line"), [_case(o) for o in _outputs()])
def test_every_figure_and_table_is_in_the_report(smk, line_no, line):
    assert "report(" in line, f"{smk}:{line_no}: {line}"


def test_captions_exist_and_are_used():
    text = "\n".join(p.read_text(encoding="utf-8") for p in [ROOT / "Snakefile", *RULES.glob("*.smk")])
    named = set(re.findall(r'caption="\.\./report/([\w.-]+\.rst)"', text))
    named |= set(re.findall(r'report:\s*"workflow/report/([\w.-]+\.rst)"', text))
    assert named, "no caption is named"
    for name in named:
        assert (CAPTIONS / name).is_file(), name
    ready = {"rotor.rst", "database_table.rst", "report_md.rst"}        # for the pending rule files
    unused = {p.name for p in CAPTIONS.glob("*.rst")} - named - ready
    assert not unused, unused


@pytest.mark.slow
def test_snakemake_report_holds_every_category(tmp_path):
    """The test pipeline, then ``snakemake --report``: one HTML file with the run's figures and
    tables under their categories (the pending rule files' categories once they are wrapped)."""
    import os
    import shutil
    import subprocess
    import sys

    exe = Path(sys.executable).with_name("snakemake")
    exe = str(exe) if exe.exists() else shutil.which("snakemake")
    if exe is None:
        pytest.skip("snakemake not installed")
    cmd = [exe, "--snakefile", str(ROOT / "Snakefile"), "--configfile", str(ROOT / ".test/config.yaml"),
           "--directory", str(tmp_path), "--cores", "2"]
    env = {**os.environ, "PYTHONWARNINGS": "ignore"}
    run = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=1800)
    assert run.returncode == 0, run.stderr[-3000:]
    html = tmp_path / "report.html"
    rep = subprocess.run([*cmd[:-2], "--report", str(html)], capture_output=True, text=True, env=env,
                         timeout=600)
    assert rep.returncode == 0, rep.stderr[-3000:]
    text = html.read_text(encoding="utf-8")
    for category in ("2 Surrogate", "4 Paper figures", "5 Validation"):
        assert f'"{category}"' in text, category
    for name in ("fig08_performance.png", "coefficients_vs_speed.png", "summary.csv",
                 "bearing2_validation.csv"):
        assert f'"filename": "{name}"' in text, name
