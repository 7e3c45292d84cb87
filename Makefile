# railmem: the two set-up commands are `make run` and `make test`; both create .venv on a fresh machine.
PY ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
export NUMBA_CACHE_DIR ?= $(CURDIR)/.numba_cache

.PHONY: run test bench lint docs scenarios clean

$(STAMP): pyproject.toml
	$(PY) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e ".[all]"
	rm -rf $(NUMBA_CACHE_DIR)
	touch $(STAMP)

run: $(STAMP)
	$(BIN)/railmem run --out out/default

test: $(STAMP)
	$(BIN)/python -m ruff check src tests benchmarks examples
	$(BIN)/python -m pytest -q

bench: $(STAMP)
	$(BIN)/python benchmarks/run.py --out docs/performance.md

docs: $(STAMP)
	$(BIN)/python -c "from railmem.scenario import scenario_reference as r; open('docs/scenario-reference.md', 'w').write(r())"

scenarios: $(STAMP)
	$(BIN)/python -m railmem.studies.scenarios --write scenarios

lint: $(STAMP)
	$(BIN)/python -m ruff check src tests benchmarks examples

clean:
	rm -rf $(VENV) .numba_cache out .pytest_cache
