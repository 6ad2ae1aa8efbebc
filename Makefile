# moorsim: two entry points, both install what they need into .venv first.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
# pytest-xdist workers for `make test` (CI has 2 cores); TEST_WORKERS=0 runs serially.
# A plain `pytest` stays serial for debugging.
TEST_WORKERS ?= 2

.PHONY: demo test lint bench clean

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip

$(STAMP): $(BIN)/python pyproject.toml
	$(BIN)/python -m pip install --quiet -e ".[test]"
	touch $(STAMP)

demo: $(STAMP)
	$(BIN)/moorsim demo --out out

test: $(STAMP)
	$(BIN)/python -m ruff check src tests benchmarks
	$(BIN)/lint-imports
	$(BIN)/python -m pytest -n $(TEST_WORKERS) --dist loadfile --no-loadscope-reorder

bench: $(STAMP)
	$(BIN)/python benchmarks/spm_stability.py

clean:
	rm -rf $(VENV) out .pytest_cache
	find src -name '*.nbi' -delete -o -name '*.nbc' -delete  # numba caches
