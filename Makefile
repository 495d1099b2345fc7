# The two commands: `make run` (default pipeline) and `make test` (test suite).
# Both create the virtual environment from nothing when it is missing, installing the exact
# versions of the lock file `constraints.txt` (pip constraints, resolved for Python 3.11).
# `make lock` re-resolves the lock from pyproject.toml's ranges; `make test-latest` runs the
# suite against the newest releases those ranges admit, in a separate environment.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
LOCK   := constraints.txt
# `make run` installs what running the pipeline needs (locally or on SLURM); `make test` adds the
# test tools and ROSS on top, each with its own stamp, both from the same lock.
RUN_EXTRAS  := pipeline,slurm
TEST_EXTRAS := $(RUN_EXTRAS),test,ross
EXTRAS      := $(TEST_EXTRAS)
STAMP       := $(VENV)/.installed-stamp
TEST_STAMP  := $(VENV)/.installed-test-stamp
CORES  ?= 2
# pip installs without byte-compiling; compileall then compiles everything but the packages' own
# test suites on all cores (-j 0). Bytecode matters: with PYTHONDONTWRITEBYTECODE set, nothing is
# cached later and every pipeline job would recompile its imports.
PIP_INSTALL := $(BIN)/python -m pip install --quiet --no-compile -c $(LOCK)
COMPILE = $(BIN)/python -m compileall -q -j 0 -x '[/\\]site-packages[/\\].*[/\\]tests?[/\\]' \
	  "$$($(BIN)/python -c 'import sysconfig; print(sysconfig.get_path("purelib"))')" src >/dev/null

.PHONY: run test test-slow test-latest test-cluster lock bench lint clean-env

# The venv with the locked pip: put in by $(PYTHON)'s own pip (`--python`, pip >= 22.3) instead of
# ensurepip's bundled pip and an upgrade (about 5 s less); without a usable outer pip, the usual way.
$(BIN)/python:
	$(PYTHON) -m venv --without-pip $(VENV) && \
	  $(PYTHON) -m pip --python $(BIN)/python install --quiet --no-compile -c $(LOCK) pip || \
	  { rm -rf $(VENV) && $(PYTHON) -m venv $(VENV); }

$(STAMP): pyproject.toml $(LOCK) | $(BIN)/python
	$(BIN)/python -m pip --version | grep -qF "pip $$(sed -n 's/^pip==//p' $(LOCK)) " || $(PIP_INSTALL) pip
	$(PIP_INSTALL) -e ".[$(RUN_EXTRAS)]"
	$(COMPILE)
	touch $@

$(TEST_STAMP): $(STAMP)
	$(PIP_INSTALL) -e ".[$(TEST_EXTRAS)]"
	$(COMPILE)
	touch $@

run: $(STAMP)
	$(BIN)/snakemake --cores $(CORES) --workflow-profile workflow/profiles/default

# TPJB_REQUIRE_ROSS: the ROSS tests (tests/cli/test_ross.py) fail instead of skipping without ROSS
test: $(TEST_STAMP)
	TPJB_REQUIRE_ROSS=1 $(BIN)/python -m pytest -q

test-slow: $(TEST_STAMP)
	$(BIN)/python -m pytest -q -m slow

# The SLURM path on a one-node cluster started on this machine (root: installs slurm + munge when missing;
# every daemon it starts is stopped on exit): .test pipeline through workflow/profiles/slurm against a
# local run, then the fault paths. Not part of `make test`. See docs/cluster.md.
test-cluster: $(TEST_STAMP)
	PY=$(BIN)/python bash cluster/test_cluster.sh

# The suite against the newest releases (no lock): catches a new numpy/scipy/xarray before users do.
test-latest:
	rm -rf .venv-latest
	$(PYTHON) -m venv .venv-latest
	.venv-latest/bin/python -m pip install --quiet --upgrade pip
	.venv-latest/bin/python -m pip install --quiet --upgrade --upgrade-strategy eager -e ".[$(EXTRAS)]"
	.venv-latest/bin/python -m pip freeze --exclude-editable | grep -iE '^(numpy|scipy|xarray|netcdf4|scikit-learn|snakemake)=='
	.venv-latest/bin/python -m pytest -q

# Re-resolve the lock from pyproject.toml's ranges in a fresh environment.
lock:
	rm -rf .venv-lock
	$(PYTHON) -m venv .venv-lock
	.venv-lock/bin/python -m pip install --quiet --upgrade pip
	.venv-lock/bin/python -m pip install --quiet ".[$(EXTRAS)]"
	{ echo "# Lock (pip constraints) for Python 3.11: the exact versions 'make' and CI install."; \
	  echo "# Regenerate with 'make lock'; pyproject.toml keeps the ranges for library users."; \
	  echo "# Resolved from: pip install '.[$(EXTRAS)]' in a fresh Python 3.11 venv."; \
	  .venv-lock/bin/python -m pip freeze --all --exclude tpjb | grep -vE '^(setuptools|wheel)=='; } > $(LOCK)
	rm -rf .venv-lock build src/*.egg-info

bench: $(STAMP)
	for b in benchmarks/bench_*.py; do echo "== $$b"; $(BIN)/python $$b || exit 1; done

lint: $(TEST_STAMP)
	$(BIN)/ruff check src tests workflow benchmarks

clean-env:
	rm -rf $(VENV) .venv-latest .venv-lock
