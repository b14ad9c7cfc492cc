# gearfault — every target creates or reuses .venv itself.
#   make reproduce   whole DAG on config/config.yaml (results/)
#   make test        ruff + import contracts + every test (pytest)
#   make bench       timed benchmarks (results/bench/)
#   make fuzz        the property-based tests with fresh random examples, FUZZ_ROUNDS times (failures kept in
#                    .hypothesis/ and replayed first; `make test` always draws the same, seeded examples)
#   make test-portability  the numerical tests under each OpenBLAS kernel (Haswell, SkylakeX, Zen), 1 and 2 BLAS
#                    threads and numpy's native and AVX2 SIMD paths (results/portability/matrix.md)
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

.PHONY: all venv reproduce test test-portability fuzz lint bench clean distclean slurm-up slurm-down reproduce-slurm

all: test

$(STAMP): pyproject.toml constraints.txt
	@test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --disable-pip-version-check --upgrade "pip==26.3" 2>&1 | grep -v "^WARNING: Location" || true
	$(BIN)/python -m pip install --quiet --disable-pip-version-check -c constraints.txt -e '.[dev]' 2>&1 | grep -v "^WARNING: Location" || true
	$(BIN)/python -c "import gearfault, snakemake, xarray, netCDF4, pytest" 
	@rm -f $(VENV)/.installed-*
	@touch $@

venv: $(STAMP)

reproduce: venv
	$(BIN)/snakemake --cores $(CORES)
	$(BIN)/snakemake --report results/report.html 2>&1 | grep -v "RuntimeWarning\|tracemalloc\|never awaited\|TBDString" || true
	@test -s results/report.html
	@echo "Done: results/reproduction.md, results/report.html, results/figures/gallery.md, results/recordings/*.rrd"

lint: venv
	$(BIN)/ruff check src tests benchmarks
	$(BIN)/ruff format --check src tests benchmarks
	$(BIN)/lint-imports

test: lint
	$(BIN)/python -m pytest

FUZZ_ROUNDS ?= 10
fuzz: venv
	for i in $$(seq $(FUZZ_ROUNDS)); do HYPOTHESIS_PROFILE=explore $(BIN)/python -m pytest -q \
		-m property tests || exit 1; done

# Every combination the CPU can execute; a kernel it cannot (SkylakeX without AVX-512) is listed as skipped.
test-portability: venv
	$(BIN)/python scripts/portability_matrix.py --out results/portability

bench: venv
	@mkdir -p results/bench
	$(BENCH_ENV) $(BIN)/python -m pytest benchmarks --benchmark-enable --benchmark-json=results/bench/latest.json -q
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
