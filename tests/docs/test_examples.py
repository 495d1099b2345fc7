"""The documentation's Python runs: every script of ``docs/examples/`` (on a coarse mesh) and every
``python`` block of the user pages that are meant to be run as they stand (README.md,
docs/sweep.md, docs/rotor.md), so an API change that breaks them fails here.

The blocks run in a sandbox directory holding ``config/`` (a link to the repository's) and the
files they name under ``results/`` (a database written by ``docs/examples/sweep_to_rotor.py``).
Not run: docs/pads.md (a reference of the pad API with symbols, not a script), docs/active.md and
docs/pipeline.md (fragments that continue from other code or need a pipeline run).
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = sorted((ROOT / "docs/examples").glob("*.py"))
RUN_BLOCKS = ("README.md", "docs/sweep.md", "docs/rotor.md")
BLOCK = re.compile(r"```python\n(.*?)```", re.S)


def _python(args: list[str], cwd: Path) -> subprocess.CompletedProcess:
    env = {**os.environ, "OPENBLAS_NUM_THREADS": "1", "MPLBACKEND": "Agg"}
    env["PYTHONPATH"] = os.pathsep.join(p for p in (str(ROOT / "src"), env.get("PYTHONPATH", "")) if p)
    return subprocess.run([sys.executable, *args], cwd=cwd, capture_output=True, text=True, env=env,
                          timeout=900)


@pytest.fixture(scope="module")
def sandbox(tmp_path_factory) -> Path:
    box = tmp_path_factory.mktemp("docs")
    (box / "config").symlink_to(ROOT / "config", target_is_directory=True)
    out = _python([str(ROOT / "docs/examples/sweep_to_rotor.py"), "results/example", "--coarse"], box)
    assert out.returncode == 0, out.stderr[-3000:]
    (box / "results/database").mkdir(parents=True)
    for name in ("bearing1", "bearing2"):
        shutil.copy(box / "results/example/bearing.nc", box / f"results/database/{name}.nc")
    return box


def test_the_sweep_to_rotor_example_writes_its_files(sandbox):
    out = sandbox / "results/example"
    for name in ("bearing.nc", "bearing.csv", "campbell.png", "mode_shapes.png", "unbalance.png"):
        assert (out / name).stat().st_size > 0, name
    assert len((out / "bearing.csv").read_text().splitlines()) == 1 + 7 * 2


@pytest.mark.parametrize("script", [p for p in EXAMPLES if p.name != "sweep_to_rotor.py"],
                         ids=lambda p: p.name)
def test_example_runs(script, sandbox):
    out = _python([str(script), "--coarse"], sandbox)
    assert out.returncode == 0, out.stderr[-3000:]
    assert out.stdout.strip()


def _blocks() -> list[tuple[str, int, str]]:
    found = []
    for page in RUN_BLOCKS:
        for k, m in enumerate(BLOCK.finditer((ROOT / page).read_text(encoding="utf-8"))):
            found.append((page, k, m.group(1)))
    return found


@pytest.mark.parametrize(("page", "k", "code"), _blocks(), ids=lambda v: str(v)[:20])
def test_documented_python_runs(page, k, code, sandbox):
    out = _python(["-c", code], sandbox)
    assert out.returncode == 0, f"{page} block {k + 1}:\n{out.stderr[-3000:]}"


def test_the_rotor_template_is_a_valid_rotor_file(capsys):
    from tpjb.cli import main

    assert main(["check", str(ROOT / "docs/examples/rotor_template.yaml")]) == 0
    out = capsys.readouterr().out
    assert "valid" in out and "bearing drive_end" in out and "seal eye_seal" in out


def test_every_example_is_named_in_the_docs():
    text = "".join(p.read_text(encoding="utf-8") for p in [ROOT / "README.md", *ROOT.glob("docs/*.md")])
    for script in [*EXAMPLES, ROOT / "docs/examples/rotor_template.yaml"]:
        assert f"docs/examples/{script.name}" in text, script.name
