"""Static consistency of the SLURM profile (no scheduler needed; the real run is `make test-cluster`).

Checks what a real scheduler rejected or mishandled on the one-node test cluster: every option is one
Snakemake or the SLURM plugin knows; every rule the profile names exists and is sent to SLURM (not a
local rule); every resource is a positive integer the plugin passes to sbatch (``--mem`` [MB], ``-t``
[min]) on the first and the retried attempt; no placeholder account or partition (sbatch refuses
them); no default ``cpus_per_task`` (it would override every rule's ``threads``); the grid's resources
come from the config, not from the profile; the grid point by point (``grid.jobs: point``).
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest
import yaml

REPO = Path(__file__).resolve().parents[2]
PROFILE = REPO / "workflow" / "profiles" / "slurm" / "config.yaml"
RESOURCE_KEYS = ("mem_mb", "runtime")


@pytest.fixture(scope="module")
def profile() -> dict:
    return yaml.safe_load(PROFILE.read_text())


def workflow_rules() -> tuple[set[str], set[str]]:
    """(all rule names, local rule names) of the Snakefile and workflow/rules/*.smk."""
    files = [REPO / "Snakefile", *sorted((REPO / "workflow/rules").glob("*.smk"))]
    text = "\n".join(p.read_text() for p in files)
    rules = set(re.findall(r"^\s*rule (\w+):", text, flags=re.M))      # (also defined under an if)
    rules |= set(re.findall(r"^\s*use rule \w+ as (\w+)", text, flags=re.M))   # derived rules
    local = set()
    for block in re.findall(r"^localrules:\s*\n((?:[ \t]+\w+,?\s*\n)+)", text, flags=re.M):
        local |= set(re.findall(r"\w+", block))
    return rules, local


def evaluate(value, attempt: int):
    """A profile resource as Snakemake evaluates it: a number, or an expression in ``attempt``."""
    if isinstance(value, str):
        return eval(value, {"__builtins__": {}}, {"attempt": attempt})  # noqa: S307 (the profile's own text)
    return value


def test_every_option_is_known(profile):
    snakemake_cli = pytest.importorskip("snakemake.cli")
    pytest.importorskip("snakemake_executor_plugin_slurm")
    parser = snakemake_cli.get_argument_parser()
    known = {opt for action in parser._actions for opt in action.option_strings}
    unknown = [k for k in profile if f"--{k}" not in known]
    assert not unknown, f"options neither Snakemake nor the SLURM plugin knows: {unknown}"
    assert profile["executor"] == "slurm"


def test_named_rules_exist_and_go_to_slurm(profile):
    rules, local = workflow_rules()
    assert {"ethd_point", "database", "all"} <= rules and "report" in local
    named = set(profile.get("set-resources", {}))
    arrays = str(profile.get("slurm-array-jobs", "")).replace(";", ",").split(",")
    named |= {r.strip() for r in arrays if r.strip()}
    assert named, "the profile names no rule"
    assert not named - rules, f"rules in the profile but not in the workflow: {named - rules}"
    assert not named & local, f"local rules never reach SLURM: {named & local}"
    assert "ethd_point" in str(profile["slurm-array-jobs"]), "the grid goes out as job arrays"
    # ethd_point exists with grid.jobs: point only (workflow/rules/ethd.smk): the profile selects it
    assert "grid={jobs: point}" in profile["config"], "the cluster's grid fans out point by point"


@pytest.mark.parametrize("attempt", [1, 2])
def test_resources_are_positive_integers(profile, attempt):
    blocks = {"default-resources": profile["default-resources"], **{
        f"set-resources.{rule}": res for rule, res in profile.get("set-resources", {}).items()}}
    for where, res in blocks.items():
        for key, value in res.items():
            if key.startswith("slurm_") or key == "constraint":
                continue
            v = evaluate(value, attempt)
            ok = isinstance(v, int) and not isinstance(v, bool) and v > 0
            assert ok, f"{where}.{key} = {value!r} -> {v!r}"
        for key in RESOURCE_KEYS:
            if where == "default-resources":
                assert key in res, f"default-resources needs {key} (sbatch --mem / -t for every rule)"
    limit = profile["slurm-array-limit"]
    # the plugin refuses arrays below 2 tasks and caps them at the site's MaxArraySize - 1 (default 1000)
    assert isinstance(limit, int) and 2 <= limit <= 1000
    # two: an array task also fails when its array's first task does (plugin 2.8.0, docs/cluster.md)
    assert isinstance(profile["retries"], int) and profile["retries"] >= 2


def test_no_placeholders_or_overrides(profile):
    defaults = profile["default-resources"]
    for key in ("slurm_account", "slurm_partition"):
        assert "CHANGE" not in str(defaults.get(key, "")).upper(), f"placeholder {key}: sbatch rejects it"
    assert "cpus_per_task" not in defaults, "a default cpus_per_task overrides every rule's threads"
    # the grid's mem_mb/runtime come from the config (resources.ethd_point_*): set-resources would win
    assert "ethd_point" not in profile.get("set-resources", {})
    text = (REPO / "workflow/rules/ethd.smk").read_text()
    for key in ("ethd_point_mem_mb", "ethd_point_runtime_min"):
        assert f'config["resources"]["{key}"]' in text, key
