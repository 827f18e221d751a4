# Swivel: all set-up happens here, so a fresh machine needs only `make serve` or `make test`.
PYTHON ?= python3
VENV ?= .venv
BIN := $(VENV)/bin
# The one runtime install command; the Dockerfile uses exactly this line (tests/test_layout.py checks).
INSTALL_RUNTIME := pip install --no-cache-dir -c constraints.txt -e .

RUNTIME_STAMP := $(VENV)/.runtime-installed
DEV_STAMP := $(VENV)/.dev-installed

.PHONY: install serve test lint bench fuzz wrk load load-long clean chromium viewer viewer-check

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)

$(RUNTIME_STAMP): pyproject.toml constraints.txt | $(BIN)/python
	$(BIN)/$(INSTALL_RUNTIME)
	touch $@

$(DEV_STAMP): $(RUNTIME_STAMP)
	$(BIN)/pip install --no-cache-dir -c constraints.txt -e '.[dev,bench]'
	touch $@

install: $(DEV_STAMP)

serve: $(RUNTIME_STAMP)
	$(BIN)/swivel serve --host 127.0.0.1 --port 8000

lint: $(DEV_STAMP)
	$(BIN)/ruff check swivel tests benchmarks
	$(BIN)/ruff format --check swivel tests benchmarks
	$(BIN)/mypy swivel

# Two steps: everything else on both cores (pytest-xdist, whole files per worker so module fixtures are built once,
# a live server per worker), then the latency tests (marker `serial`, tests/conftest.py) alone on the machine.
test: lint chromium
	$(BIN)/pytest -n 2 --dist loadfile -m "not serial"
	$(BIN)/pytest -m serial

bench: $(DEV_STAMP)
	$(BIN)/python -m benchmarks

# The long contract fuzz (~14,000 requests, 10-15 min): phase 1 fixed (explicit examples, coverage cases, 30
# generated per operation: the coverage cases dominate), phase 2 five passes of 60 random cases per operation with
# hypothesis seeds from the clock (SWIVEL_FUZZ_SEED, printed and recorded), phase 3 500 numeric IK bodies (URDF,
# fixed joints, mink, huge weights); counts in fuzz-record.json, rewritten after every test.
fuzz: $(DEV_STAMP)
	SWIVEL_FUZZ_EXAMPLES=$${SWIVEL_FUZZ_EXAMPLES:-30} SWIVEL_FUZZ_RECORD=$${SWIVEL_FUZZ_RECORD:-fuzz-record.json} \
	SWIVEL_FUZZ_SEED_PASSES=$${SWIVEL_FUZZ_SEED_PASSES:-5} SWIVEL_FUZZ_SEED_EXAMPLES=$${SWIVEL_FUZZ_SEED_EXAMPLES:-60} \
	SWIVEL_FUZZ_SEED=$${SWIVEL_FUZZ_SEED:-$$(date +%s)} SWIVEL_FUZZ_NUMERIC=$${SWIVEL_FUZZ_NUMERIC:-500} \
		$(BIN)/pytest -s tests/test_contract_fuzz.py

wrk:
	@command -v wrk >/dev/null || (apt-get update -qq && apt-get install -y -qq wrk)

# Debian's Chromium for the viewer's browser test (Playwright drives it; no browser download).
chromium:
	@command -v chromium >/dev/null || (apt-get update -qq && apt-get install -y -qq chromium)

# Rebuild the viewer bundle and the offline manual's assets into swivel/viewer/static (commit the result).
viewer:
	cd viewer && npm ci --no-audit --no-fund && node build.mjs

# The committed bundle is what `make viewer` builds: rebuild into a temporary folder and compare byte for byte
# (node's major version is checked against viewer/.nvmrc by build.mjs; npm ci refuses other engines: .npmrc).
viewer-check:
	cd viewer && npm ci --no-audit --no-fund && out=$$(mktemp -d) && node build.mjs --out $$out/static \
	  && diff -r $$out/static ../swivel/viewer/static && rm -rf $$out && echo "viewer bundle: reproducible"

# Load test of the real server on loopback (not part of `make test`): the table in the README.
load: $(DEV_STAMP) wrk
	$(BIN)/python -m benchmarks.load --workers $${WORKERS:-1}

# Five minutes at 32 connections: zero errors, RSS flat within 10% and at most 400 MiB (non-zero exit otherwise).
load-long: $(DEV_STAMP) wrk
	$(BIN)/python -m benchmarks.load --workers $${WORKERS:-1} --soak $${SECONDS_LONG:-300}

clean:
	rm -rf $(VENV) .pytest_cache .mypy_cache .ruff_cache .hypothesis
	rm -rf $${XDG_CACHE_HOME:-$$HOME/.cache}/swivel  # numba's compiled kernels
