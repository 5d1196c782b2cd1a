# raildyn: two commands to start — `make demo` and `make test`.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
export MPLBACKEND := Agg
PYTEST_WORKERS ?= 2

.PHONY: demo test validate bench lint clean install install-test docs wheel-check

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install -q --upgrade pip

$(VENV)/.installed: pyproject.toml | $(BIN)/python
	$(BIN)/python -m pip install -q -e .
	touch $@

$(VENV)/.installed-test: pyproject.toml | $(BIN)/python
	$(BIN)/python -m pip install -q -e '.[test]'
	touch $@ $(VENV)/.installed

install: $(VENV)/.installed
install-test: $(VENV)/.installed-test

## demo: create .venv, install, run every bundled case into out/ (results, plots, reports)
demo: install
	$(BIN)/raildyn run --all --out out
	@if $(BIN)/raildyn --help | grep -q " report "; then $(BIN)/raildyn --quiet report out; fi
	@echo "results in out/ (one folder per case)"

## test: install the test extras and run the whole suite (not the slow validations)
test: install-test
	$(BIN)/python -m pytest -q -n $(PYTEST_WORKERS) -m "not slow" tests

## validate: the long reproductions (slow tests)
validate: install-test
	$(BIN)/python -m pytest -q -n $(PYTEST_WORKERS) -m slow tests

## bench: performance ratios against baselines measured in the same run (see BENCHMARKS.md)
bench: install-test
	$(BIN)/python -m pip install -q -e '.[bench]'
	$(BIN)/python benchmarks/run.py

lint: install-test
	$(BIN)/ruff check src tests benchmarks docs/cases/data

$(VENV)/.installed-docs: pyproject.toml | $(BIN)/python
	$(BIN)/python -m pip install -q -e '.[docs]'
	touch $@

## docs: build the documentation site into site/ (MkDocs, --strict: any warning fails)
docs: $(VENV)/.installed-docs
	NO_MKDOCS_2_WARNING=1 $(BIN)/mkdocs build --strict

## wheel-check: build the wheel, install it into a fresh venv, run a case from another directory
wheel-check: install
	bash .ci/wheel-check $(BIN)/python

clean:
	rm -rf out site .pytest_cache build *.egg-info src/*.egg-info
