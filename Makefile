# Two commands do everything (see README):
#   make demo   install, then run the main job in the embedded simulator
#   make test   install (with dev tools), then lint, type-check and run the tests
PYTHON ?= python3.11
VENV   ?= .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed
OUT    ?= out/demo

export MUJOCO_GL ?= egl

.PHONY: install demo test lint typecheck clean

$(BIN)/python:
	$(PYTHON) -m venv $(VENV) || python3 -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip

# Re-install only when pyproject.toml changed: the second `make` is fast.
$(STAMP): pyproject.toml | $(BIN)/python
	$(BIN)/python -m pip install --quiet -e ".[dev]"
	touch $(STAMP)

install: $(STAMP)

demo: install
	$(BIN)/semkin demo --out $(OUT)

lint: install
	$(BIN)/ruff check src tests

typecheck: install
	$(BIN)/mypy

test: lint typecheck
	$(BIN)/python -m pytest -n 2 tests

clean:
	rm -rf $(VENV) out .pytest_cache .mypy_cache .ruff_cache
