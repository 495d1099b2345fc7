# The two commands: `make run` (default pipeline) and `make test` (test suite).
# Both create the virtual environment from nothing when it is missing, installing the exact
# versions of the lock file `constraints.txt` (pip constraints, resolved for Python 3.11).
# `make lock` re-resolves the lock from pyproject.toml's ranges; `make test-latest` runs the
# suite against the newest releases those ranges admit, in a separate environment.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed-stamp
LOCK   := constraints.txt
EXTRAS := pipeline,slurm,test,ross
CORES  ?= 2

.PHONY: run test test-slow test-latest test-cluster lock bench lint clean-env

$(STAMP): pyproject.toml $(LOCK)
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet -c $(LOCK) pip
	$(BIN)/python -m pip install --quiet -c $(LOCK) -e ".[$(EXTRAS)]"
	touch $(STAMP)

run: $(STAMP)
	$(BIN)/snakemake --cores $(CORES) --workflow-profile workflow/profiles/default

# TPJB_REQUIRE_ROSS: the ROSS tests (tests/cli/test_ross.py) fail instead of skipping without ROSS
test: $(STAMP)
	TPJB_REQUIRE_ROSS=1 $(BIN)/python -m pytest -q

test-slow: $(STAMP)
	$(BIN)/python -m pytest -q -m slow

# The SLURM path on a one-node cluster started on this machine (root: installs slurm + munge when missing;
# every daemon it starts is stopped on exit): .test pipeline through workflow/profiles/slurm against a
# local run, then the fault paths. Not part of `make test`. See docs/cluster.md.
test-cluster: $(STAMP)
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

lint: $(STAMP)
	$(BIN)/ruff check src tests workflow benchmarks

clean-env:
	rm -rf $(VENV) .venv-latest .venv-lock
