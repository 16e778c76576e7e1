# Seawater: two commands on a fresh machine are `make render` and `make test`.
# The first call creates the venv of the chosen Blender (5.2 LTS unless BLENDER= says otherwise)
# from requirements/<version>.txt; later calls reuse it.

# Supported Blender versions: each is a bpy wheel for one CPython, in its own venv.
BLENDERS := 5.2 5.0 4.5
BLENDER  ?= 5.2
ifeq ($(filter $(BLENDER),$(BLENDERS)),)
$(error BLENDER=$(BLENDER) is not supported: choose one of $(BLENDERS))
endif
PYTHON_VERSION_5.2 := 3.13
PYTHON_VERSION_5.0 := 3.11
PYTHON_VERSION_4.5 := 3.11
VENV_5.2 := .venv
VENV_5.0 := .venv-5.0
VENV_4.5 := .venv-4.5
PYV  := $(PYTHON_VERSION_$(BLENDER))
VENV := $(VENV_$(BLENDER))
PY   := $(VENV)/bin/python

# A CPython $(1): python$(1) on PATH if it runs (pyenv's shim is on PATH but refuses versions it
# has not selected), else pyenv's own copy. Empty when there is none. Expanded only when needed.
PYENV_ROOT ?= $(HOME)/.pyenv
find_python = $(firstword $(foreach p,python$(1) $(wildcard $(PYENV_ROOT)/versions/$(1).*/bin/python$(1)),\
  $(shell $(p) -c 'import sys; print(sys.executable) if sys.version_info[:2] == ($(subst .,$(comma),$(1))) else exit(1)' 2>/dev/null)))
comma  := ,
PYTHON ?= $(call find_python,$(PYV))

STAMP := $(VENV)/.requirements-installed
CACHE ?= $(HOME)/.cache/seawater

# Mesa's shader cache turns a 27 s first EEVEE render into 3.5 s: keep it across runs.
export MESA_SHADER_CACHE_DIR ?= $(CACHE)/mesa
$(shell mkdir -p $(MESA_SHADER_CACHE_DIR))
export PIP_CACHE_DIR ?= $(CACHE)/pip
export PYTHONUNBUFFERED := 1

BPY_SCRIPTS := $(VENV)/lib/python$(PYV)/site-packages/bpy/$(BLENDER)/scripts
BLENDER_EXT := $(PY) $(BPY_SCRIPTS)/addons_core/bl_pkg/cli/blender_ext.py
VALID_TAGS  := --valid-tags $(BPY_SCRIPTS)/modules/_bpy_internal/extensions/tags.py
VERSION     := $(shell sed -n 's/^version = "\(.*\)"/\1/p' blender_manifest.toml)
ZIP         := dist/seawater-$(VERSION).zip

# Static checks: one venv with ruff and basedpyright, and the API stubs of each supported Blender
# in a folder of their own (they all install the module "bpy"), put on the path one at a time.
LINT       := .venv-lint
LINT_STAMP := $(LINT)/.requirements-installed
STUBS      := fake-bpy-module-4-5==20260730 fake-bpy-module-5-0==20260730 fake-bpy-module-5-2==20260730

.PHONY: print-python venv render test test-fast test-matrix pytest pytest-older lint extension validate bench figures reliability sea-states clean

venv: $(STAMP)

$(STAMP): requirements/$(BLENDER).txt requirements/test.txt
	@test -n "$(PYTHON)" || { echo "Blender $(BLENDER) needs Python $(PYV): install python$(PYV) (your distribution's package, or 'pyenv install $(PYV)'), or pass PYTHON=/path/to/python$(PYV)"; exit 1; }
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --disable-pip-version-check -q -r requirements/$(BLENDER).txt
	touch $@

## The main job: render the default sample scene to out/ and print the PNG's path.
render: $(STAMP)
	$(PY) -m seawater_addon render sample_scenes/default.toml --out out --overwrite

## Every test: the static checks, then the pure-numpy core and the bpy tests (renders included).
test: lint pytest

## The venv's Python for BLENDER, relative to the checkout (farm/openjd's session environment reads it).
print-python:
	@echo $(PY)

## The suite alone, on BLENDER (5.2 by default).
pytest: $(STAMP)
	$(PY) -m pytest tests

## The suite on an older Blender (BLENDER=5.0 or 4.5): all but the orchestration tests, which
## test our own process handling and take about a third of its 12 minutes (pytest.ini).
pytest-older: $(STAMP)
	$(PY) -m pytest tests -m "not orchestration"

## The static checks once, the suite on 5.2 and the older Blenders' suite on each of them (as CI).
test-matrix: lint
	@echo "== Blender 5.2"; $(MAKE) --no-print-directory pytest BLENDER=5.2 || exit 1
	@for b in $(filter-out 5.2,$(BLENDERS)); do echo "== Blender $$b"; $(MAKE) --no-print-directory pytest-older BLENDER=$$b || exit 1; done

## Only the pure-numpy tests (milliseconds each).
test-fast: $(STAMP)
	$(PY) -m pytest tests/unit

$(LINT_STAMP): requirements/lint.txt
	@test -n "$(call find_python,3.13)$(call find_python,3.11)" || { echo "make lint needs Python 3.11 or 3.13"; exit 1; }
	test -x $(LINT)/bin/python || $(firstword $(call find_python,3.13) $(call find_python,3.11)) -m venv $(LINT)
	$(LINT)/bin/python -m pip install --disable-pip-version-check -q -r requirements/lint.txt
	for s in $(STUBS); do v=$$(echo $$s | sed 's/fake-bpy-module-\([0-9]*\)-\([0-9]*\)==.*/\1.\2/'); \
	  $(LINT)/bin/python -m pip install --disable-pip-version-check -q --no-deps --upgrade \
	    --target $(LINT)/stubs/$$v $$s || exit 1; done
	# The 4.5 and 5.0 stubs give Context a member named "property", which shadows the @property
	# decorator in the whole class body (every context member would read as a method): drop it.
	sed -i '/^    property: AnyType | None$$/d' $(LINT)/stubs/*/bpy-stubs/types/__init__.pyi
	touch $@

## ruff's lint and format check on the tree; basedpyright on seawater_addon/ and node_groups/
## against the API of every supported Blender, so a call one of them lacks fails here.
lint: $(LINT_STAMP)
	$(LINT)/bin/ruff check .
	$(LINT)/bin/ruff format --check .
	@for b in $(BLENDERS); do echo "basedpyright, Blender $$b API"; \
	  PYTHONPATH=$(LINT)/stubs/$$b $(LINT)/bin/basedpyright --pythonpath $(LINT)/bin/python || exit 1; done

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

## docs/sea-states.md: the sea states against Pierson-Moskowitz, JONSWAP, Cox-Munk and Monahan.
sea-states: $(STAMP)
	$(PY) -m seawater_addon.core.sea_state_tables > docs/sea-states.md

clean:
	rm -rf out dist .pytest_cache

## The suite again, writing what the robustness tests tried into docs/reliability.md.
reliability: $(STAMP)
	$(PY) -m pytest tests --reliability-report docs/reliability.md
