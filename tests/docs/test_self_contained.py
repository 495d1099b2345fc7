"""The repository stands alone: no file refers to a document that is not in it.

Every tracked text file is scanned for the names of the developers' notes that are not shipped, and
every relative link of the Markdown documents (``[text](path)``) and every ``docs/...`` path named in
code, configs and docs must exist in the checkout. The user documentation (README.md, docs/, the
config files' comments) describes the current state only: development history ("session 4", "sessions
2–3's default") belongs in CHANGELOG.md.
"""

import re
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
NOT_SHIPPED = re.compile(r"\b(DESIGN|PHYSICS|STYLE)\.md\b|\.\./shared\b|\bshared/(paper|literature)\b")
DOCS_PATH = re.compile(r"(?<![\w/.])(docs/[\w./-]+\.md)")
MD_LINK = re.compile(r"\]\(([^)#\s]+)(?:#[^)]*)?\)")
SESSION = re.compile(r"\bsessions?\s+\d", re.IGNORECASE)
TEXT = {".py", ".md", ".yaml", ".yml", ".smk", ".toml", ".txt", ".cfg", ".in", ".sh", ""}


def _tracked() -> list[Path]:
    try:
        out = subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True, text=True, check=True).stdout
    except (OSError, subprocess.CalledProcessError):
        pytest.skip("not a git checkout")
    files = [ROOT / f for f in out.splitlines()]
    return [f for f in files if f.is_file() and (f.suffix in TEXT or f.name in {"Makefile", "Snakefile"})
            and f != Path(__file__).resolve()]


def test_no_reference_to_documents_outside_the_repository():
    bad = []
    for f in _tracked():
        for n, line in enumerate(f.read_text(encoding="utf-8", errors="replace").splitlines(), 1):
            if NOT_SHIPPED.search(line):
                bad.append(f"{f.relative_to(ROOT)}:{n}: {line.strip()[:100]}")
    assert not bad, "references to documents that are not in the repository:\n" + "\n".join(bad)


def test_every_named_docs_page_and_markdown_link_exists():
    missing = []
    for f in _tracked():
        text = f.read_text(encoding="utf-8", errors="replace")
        for m in DOCS_PATH.finditer(text):
            if not (ROOT / m.group(1)).exists():
                missing.append(f"{f.relative_to(ROOT)}: {m.group(1)}")
        if f.suffix == ".md":
            for m in MD_LINK.finditer(text):
                target = m.group(1)
                if "://" in target or target.startswith("mailto:"):
                    continue
                if not (f.parent / target).exists():
                    missing.append(f"{f.relative_to(ROOT)}: link {target}")
    assert not missing, "named files that do not exist:\n" + "\n".join(missing)


def _user_docs() -> list[Path]:
    """README, docs and config files (CHANGELOG.md, the history's own place, is not among them)."""
    files = [ROOT / "README.md", *sorted((ROOT / "docs").rglob("*.md")),
             *sorted((ROOT / "config").rglob("*.yaml"))]
    return [f for f in files if f.is_file()]


def test_user_docs_tell_no_development_history():
    bad = []
    for f in _user_docs():
        for n, line in enumerate(f.read_text(encoding="utf-8", errors="replace").splitlines(), 1):
            if SESSION.search(line):
                bad.append(f"{f.relative_to(ROOT)}:{n}: {line.strip()[:100]}")
    assert not bad, ("development history in the user documentation (it belongs in CHANGELOG.md):\n"
                     + "\n".join(bad))


def test_the_history_check_sees_its_patterns():
    assert SESSION.search("62 s in Session 4") and SESSION.search("sessions 2–3's default")
    assert not SESSION.search("a tmux session: Snakemake") and not SESSION.search("login session lost")
