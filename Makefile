# Seawater: two commands on a fresh machine are `make render` and `make test`.
# The first call creates .venv from Python 3.11 and requirements.txt; later calls reuse it.

PYTHON ?= python3.11
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.requirements-installed
CACHE  ?= $(HOME)/.cache/seawater

# Mesa's shader cache turns a 27 s first EEVEE render into 3.5 s: keep it across runs.
export MESA_SHADER_CACHE_DIR ?= $(CACHE)/mesa
$(shell mkdir -p $(MESA_SHADER_CACHE_DIR))
export PIP_CACHE_DIR ?= $(CACHE)/pip
export PYTHONUNBUFFERED := 1

BPY_SCRIPTS := $(VENV)/lib/python3.11/site-packages/bpy/5.0/scripts
BLENDER_EXT := $(PY) $(BPY_SCRIPTS)/addons_core/bl_pkg/cli/blender_ext.py
VALID_TAGS  := --valid-tags $(BPY_SCRIPTS)/modules/_bpy_internal/extensions/tags.py
VERSION     := $(shell sed -n 's/^version = "\(.*\)"/\1/p' blender_manifest.toml)
ZIP         := dist/seawater-$(VERSION).zip

.PHONY: venv render test test-fast extension validate bench figures reliability clean

venv: $(STAMP)

$(STAMP): requirements.txt
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --disable-pip-version-check -q -r requirements.txt
	touch $@

## The main job: render the default sample scene to out/ and print the PNG's path.
render: $(STAMP)
	$(PY) -m seawater_addon render sample_scenes/default.toml --out out --overwrite

## Every test: the pure-numpy core and the bpy tests (renders included).
test: $(STAMP)
	$(PY) -m pytest tests

## Only the pure-numpy tests (milliseconds each).
test-fast: $(STAMP)
	$(PY) -m pytest tests/unit

validate: $(STAMP)
	$(BLENDER_EXT) validate . $(VALID_TAGS)

## dist/seawater-<version>.zip, built by Blender's own extension builder.
extension: $(STAMP) validate
	mkdir -p dist
	rm -f $(ZIP)
	$(BLENDER_EXT) build --source-dir . --output-dir dist $(VALID_TAGS)

bench: $(STAMP)
	$(PY) -m benchmarks.run --out out/bench --docs docs/benchmarks.md

figures: $(STAMP)
	$(PY) -m seawater_addon figures --out out/figures

clean:
	rm -rf out dist .pytest_cache

## The suite again, writing what the robustness tests tried into docs/reliability.md.
reliability: $(STAMP)
	$(PY) -m pytest tests --reliability-report docs/reliability.md
