# Two commands set everything up on a fresh machine:
#   make demo   - creates .venv, installs tripsmt with llama-cpp-python and the bundled model,
#                 and plans a real trip from a request in plain English
#   make test   - installs the dev dependencies, runs ruff (make lint) and the test suite
# Afterwards the command is .venv/bin/tripsmt: `source .venv/bin/activate` puts it on PATH.
PYTHON ?= python3
VENV ?= .venv
BIN := $(VENV)/bin
# llama-cpp-python builds from source; the default native build (AVX-512/AMX) segfaults
# in decode on these machines, so pin the instruction sets explicitly.
export CMAKE_ARGS ?= -DGGML_NATIVE=OFF -DGGML_AVX2=ON -DGGML_FMA=ON -DGGML_F16C=ON
PIP := $(BIN)/python -m pip --disable-pip-version-check
# (a variable: a comma written inside $(call …) would split its arguments)
LLM_EXTRAS := '.[dev,llm,model]'
# (tests/conftest.py decides what a run must have done: locally an empty selection passes; under
# CI=true it fails, and so do a missing model or shared folder and model tests that all skipped)
PYTEST = $(BIN)/python -m pytest $(1)
# seconds between two "still installing" lines while a long install runs
HEARTBEAT_SECONDS ?= 30
# run $(1), printing a line every HEARTBEAT_SECONDS so a long silent compile shows it is alive
WITH_HEARTBEAT = start=$$(date +%s); \
	( while sleep $(HEARTBEAT_SECONDS); do \
	    now=$$(date +%s); echo "  ... still installing: $$(( (now - start) / 60 )) min $$(( (now - start) % 60 )) s so far ($(2))"; \
	  done ) & ticker=$$!; \
	trap 'kill $$ticker 2>/dev/null' EXIT INT TERM; \
	$(1); rc=$$?; kill $$ticker 2>/dev/null; exit $$rc

# the request `make demo` plans (on the bundled demo database, with the bundled model); it is
# passed in single quotes: write no single quote in it, and $$ for a dollar sign
DEMO_REQUEST ?= Plan a 5-day trip for 3 people from Atlanta to 2 cities in Florida, March 16 to 20 2022, with a budget of $$7,900. We need entire homes that allow parties.

.PHONY: venv install install-llm demo lint test test-slow test-model test-all record-stubs clean

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)
	$(PIP) install --upgrade pip

venv: $(BIN)/python

install: venv
	$(PIP) install --progress-bar on -e '.[dev]'

install-llm: venv
	@echo "Installing llama-cpp-python and the model. llama-cpp-python compiles from source the first time"
	@echo "(pip caches the wheel afterwards); a line every $(HEARTBEAT_SECONDS) s shows the build is alive."
	@$(call WITH_HEARTBEAT,$(PIP) install --progress-bar on -e $(LLM_EXTRAS),compiling llama-cpp-python)

demo: install-llm
	$(BIN)/tripsmt model info
	$(BIN)/tripsmt plan '$(DEMO_REQUEST)' --yes
	@echo
	@echo "tripsmt is installed in $(VENV): run $(BIN)/tripsmt, or 'source $(BIN)/activate' to put it on PATH."

lint: install
	$(BIN)/ruff check .

test: install lint
	@$(call PYTEST,)

# examples per command of the fuzz suite's long budget (tests/fuzz; the fast suite runs a few)
FUZZ_EXAMPLES ?= 40

test-slow: install
	@TRIPSMT_FUZZ_EXAMPLES=$(FUZZ_EXAMPLES) $(call PYTEST,-m "slow and not model")

# the tests that run the real bundled model, and those that need llama-cpp-python's runtime
# (both skip without it locally; under CI=true a missing model, or no model test passing, fails);
# llama-cpp-python's server extra is a test dependency only: the openai-local backend is tested
# against a real `python -m llama_cpp.server` on loopback
test-model: install-llm
	$(PIP) install --progress-bar off 'llama-cpp-python[server]>=0.3.38,<0.4'
	@$(call PYTEST,-m "model or llm")

test-all: install-llm
	@$(call PYTEST,-m "")

# re-record the model calls the end-to-end tests replay (models/stub/requests.toml), with the real model
record-stubs: install-llm
	$(BIN)/python -c "import tomllib; [print(r['text']) for r in tomllib.load(open('models/stub/requests.toml','rb'))['request']]" \
	  | while IFS= read -r request; do $(BIN)/tripsmt plan "$$request" --yes --record --json > /dev/null; done; true
	printf 'asdf\nno\nq\n' | $(BIN)/tripsmt repair examples/demo_trip_tight.json --backend llama-cpp --complete --record > /dev/null; true

clean:
	rm -rf $(VENV) build *.egg-info .pytest_cache .ruff_cache
