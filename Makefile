# gearfault — every target creates or reuses .venv itself.
#   make reproduce   whole DAG on config/config.yaml (results/)
#   make test        ruff + import contracts + every test (pytest)
#   make bench       timed benchmarks (results/bench/)
#   make fuzz        the property-based tests with fresh random examples, FUZZ_ROUNDS times (failures kept in
#                    .hypothesis/ and replayed first; `make test` always draws the same, seeded examples)
#   make test-portability  the numerical tests under each OpenBLAS kernel (Haswell, SkylakeX, Zen), 1 and 2 BLAS
#                    threads and numpy's native and AVX2 SIMD paths, less repeats and combinations no CPU has
#                    (results/portability/matrix.md)
#   make test-install  `pip install .` alone (no extras, no pins) into a fresh venv per Python of PYTHON_VERSIONS,
#                    then scripts/install_check.py there: the library and the CLI stages work without Snakemake
#   make test-pythons  the test suite, bar the workflow runs, in a pinned venv per Python of PYTHON_VERSIONS
#   make test-lowest   the same at the lower bounds of the declared ranges (constraints-lowest.txt, Python 3.11)
#   make blind-trial the calibrated detection on synthetic records whose sensor angle, start and speed it is not
#                    told, both rigs and both transfer directions (results/diagnosis/blind_trial.md; ~16 min)
#   make lint        ruff + import-linter only
SHELL := /bin/bash
.SHELLFLAGS := -eu -o pipefail -c
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
CORES ?= 2
# The venv is rebuilt when the pins change.
STAMP := $(VENV)/.installed-$(shell cat pyproject.toml constraints.txt | sha256sum | cut -c1-16)

# Benchmarks run with BLAS on one thread, as every DAG job does: on 2 cores, threaded LAPACK calls on small
# matrices take one of two times (2x apart) from run to run, which no tolerance can absorb.
BENCH_ENV = OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 MKL_NUM_THREADS=1

.PHONY: all venv reproduce blind-trial test test-install test-pythons test-lowest test-portability fuzz lint bench clean distclean slurm-up slurm-down reproduce-slurm

all: test

$(STAMP): pyproject.toml constraints.txt
	@test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --disable-pip-version-check --upgrade "pip==26.3" 2>&1 | grep -v "^WARNING: Location" || true
	$(BIN)/python -m pip install --quiet --disable-pip-version-check -c constraints.txt -e '.[dev,slurm]' 2>&1 | grep -v "^WARNING: Location" || true
	$(BIN)/python -c "import gearfault, snakemake, xarray, netCDF4, pytest" 
	@rm -f $(VENV)/.installed-*
	@touch $@

venv: $(STAMP)

reproduce: venv
	$(BIN)/snakemake --cores $(CORES)
	$(BIN)/snakemake --report results/report.html
	@test -s results/report.html
	$(BIN)/gearfault job-resources results/benchmarks --out results/job_resources.md
	@echo "Done: results/reproduction.md, results/report.html, results/figures/gallery.md, results/recordings/*.rrd, results/job_resources.md"

blind-trial: venv
	$(BIN)/snakemake --cores $(CORES) blind_trial

lint: venv
	$(BIN)/ruff check src tests benchmarks
	$(BIN)/ruff format --check src tests benchmarks
	$(BIN)/lint-imports

# Two phases. First every test but those that use the CI DAG's cold runs, on TEST_WORKERS pytest-xdist workers
# (conftest.py keeps each file on one worker, so a module fixture is built once); then the cold-run tests in one
# process (tests/workflow/conftest.py: each cold run keeps both cores busy and is built once per process; beside a
# second worker it took 487 s where alone it took 130 s).
TEST_WORKERS ?= 2
test: lint
	$(BIN)/python -m pytest -n $(TEST_WORKERS) -m "not coldrun"
	$(BIN)/python -m pytest -n 0 -m coldrun

# Python versions the package supports; each is pyenv's newest 3.X.* if pyenv has one, else python3.X on PATH.
PYTHON_VERSIONS ?= 3.11 3.12 3.13
PYENV_ROOT ?= $(HOME)/.pyenv
python_for = $(or $(lastword $(sort $(wildcard $(PYENV_ROOT)/versions/$(1).*/bin/python))),$(shell command -v python$(1)),$(error no Python $(1): install it, e.g. pyenv install $(1)))
# The suite without the workflow runs (those need the one pinned venv's Snakemake and take minutes each).
UNIT_TESTS = -m "not workflow and not reliability and not slurm" -p no:cacheprovider -q

test-install:
	@for v in $(PYTHON_VERSIONS); do \
		py=$$(case $$v in 3.11) echo "$(call python_for,3.11)";; 3.12) echo "$(call python_for,3.12)";; \
			3.13) echo "$(call python_for,3.13)";; *) echo "python$$v";; esac); \
		dir=$$(mktemp -d /tmp/gearfault-install-$$v.XXXX); echo "== Python $$v ($$py): pip install . into $$dir"; \
		$$py -m venv $$dir && $$dir/bin/python -m pip install --quiet --disable-pip-version-check . 2>&1 \
			| grep -v "^WARNING: Location" || true; \
		(cd $$dir && PATH=$$dir/bin:$$PATH $$dir/bin/python $(CURDIR)/scripts/install_check.py) || exit 1; \
		rm -rf $$dir; done

test-pythons:
	@for v in $(PYTHON_VERSIONS); do \
		py=$$(case $$v in 3.11) echo "$(call python_for,3.11)";; 3.12) echo "$(call python_for,3.12)";; \
			3.13) echo "$(call python_for,3.13)";; *) echo "python$$v";; esac); \
		venv=.venv-$$v; echo "== Python $$v ($$py): $$venv"; \
		test -x $$venv/bin/python || $$py -m venv $$venv; \
		$$venv/bin/python -m pip install --quiet --disable-pip-version-check -c constraints.txt -e '.[dev,slurm]' 2>&1 \
			| grep -v "^WARNING: Location" || true; \
		$$venv/bin/python -m pytest $(UNIT_TESTS) || exit 1; done

test-lowest:
	@test -x .venv-lowest/bin/python || $(call python_for,3.11) -m venv .venv-lowest
	.venv-lowest/bin/python -m pip install --quiet --disable-pip-version-check -c constraints-lowest.txt -e '.[dev]' 2>&1 \
		| grep -v "^WARNING: Location" || true
	.venv-lowest/bin/python -m pytest $(UNIT_TESTS)

FUZZ_ROUNDS ?= 10
fuzz: venv
	for i in $$(seq $(FUZZ_ROUNDS)); do HYPOTHESIS_PROFILE=explore $(BIN)/python -m pytest -q \
		-m property tests || exit 1; done

# Every combination the CPU can execute; a kernel it cannot (SkylakeX without AVX-512) is listed as skipped.
test-portability: venv
	$(BIN)/python scripts/portability_matrix.py --out results/portability

# Every run is appended to a history keyed by commit and machine; keep it between clones with a folder outside
# the clone, e.g. make bench BENCH_HISTORY=~/.local/share/gearfault/bench-history
BENCH_HISTORY ?= results/bench/history

bench: venv
	@mkdir -p results/bench
	$(BENCH_ENV) $(BIN)/python -m pytest benchmarks --benchmark-enable --benchmark-json=results/bench/latest.json -q
	$(BIN)/python benchmarks/history.py append results/bench/latest.json --dir $(BENCH_HISTORY)
	$(BIN)/python benchmarks/history.py trend --dir $(BENCH_HISTORY) --out results/bench/trend
	$(BENCH_ENV) $(BIN)/python benchmarks/gate.py results/bench/latest.json --baseline benchmarks/baseline.json \
		--summary results/bench/summary.md --confirm

clean:
	rm -rf results/verification results/figures results/bench logs .snakemake .test/results .test/logs

distclean: clean
	rm -rf $(VENV)

# A real single-node SLURM cluster on this machine (root, Debian packages; state in .slurm/): docs/cluster.md.
#   make slurm-up          start it (idempotent)     make slurm-down   stop what slurm-up started
#   make reproduce-slurm   the whole DAG through Snakemake's SLURM executor on it
SLURM_PROFILES := --profile profiles/slurm --profile profiles/slurm-local --workflow-profile none

slurm-up:
	bash scripts/slurm/start_local_slurm.sh

slurm-down:
	bash scripts/slurm/stop_local_slurm.sh

reproduce-slurm: venv slurm-up
	$(BIN)/snakemake $(SLURM_PROFILES)
	@echo "Done through SLURM: results/ as with make reproduce (make slurm-down stops the cluster)"
