# Build, test and serve "The 3-PRP Planar Parallel Robot" book.
#
#   make book    set up, then build the HTML book with -W (executes every notebook)
#   make test    set up, unit tests + doctests, nbval, -W book build, browser test
#   make lab     JupyterLab on 127.0.0.1, in book/
#   make strip   remove outputs / execution counts from book/**/*.ipynb
#   make clean   remove build products (keeps .venv and node_modules)
#
# More targets are added at the end of this file by others: `make student`,
# `make explore`.

SHELL := /bin/bash
.DEFAULT_GOAL := book

PYTHON_BOOTSTRAP := $(shell command -v python3.11 2>/dev/null || command -v python3)
VENV      := .venv
BIN       := $(VENV)/bin
PY        := $(BIN)/python
PYTEST    := $(BIN)/pytest
JB        := $(BIN)/jupyter-book
STAMP     := $(VENV)/.installed
VENDOR    := book/_vendor
MATHJAX   := $(VENDOR)/mathjax
MJ_STAMP  := $(MATHJAX)/.vendored
MJ_SRC    := node_modules/mathjax
HTML      := _build/html
LAB_PORT  ?= 8888

# Notebooks of the book (same set as tests/test_notebooks_clean.py).
NOTEBOOKS = $(shell find book -name '*.ipynb' -not -path '*/.ipynb_checkpoints/*' -not -path '*/_build/*' 2>/dev/null)

.PHONY: all setup venv vendor book test unit nbval browser lab strip clean distclean help

all: book

help:
	@sed -n "2,11p" Makefile

# ---------------------------------------------------------------- set-up
setup: venv vendor

venv: $(STAMP)

$(STAMP): requirements.txt pyproject.toml
	@if [ ! -x "$(PY)" ]; then \
	  echo "Creating $(VENV) with $(PYTHON_BOOTSTRAP)"; \
	  "$(PYTHON_BOOTSTRAP)" -m venv $(VENV); \
	fi
	$(PY) -m pip install --disable-pip-version-check -q -r requirements.txt
	@touch $(STAMP)

# MathJax 3 from npm, copied into book/_vendor (served by Sphinx as _static/).
vendor: $(MJ_STAMP)

node_modules/.package-lock.json: package.json package-lock.json
	npm ci --no-audit --no-fund
	@touch $@

$(MJ_STAMP): node_modules/.package-lock.json
	rm -rf $(MATHJAX)
	mkdir -p $(MATHJAX)/es5/input/tex $(MATHJAX)/es5/output
	cp $(MJ_SRC)/LICENSE $(MJ_SRC)/package.json $(MATHJAX)/
	cp $(MJ_SRC)/es5/tex-mml-chtml.js $(MATHJAX)/es5/
	cp -R $(MJ_SRC)/es5/input/tex/extensions $(MATHJAX)/es5/input/tex/
	cp -R $(MJ_SRC)/es5/input/mml $(MATHJAX)/es5/input/
	cp -R $(MJ_SRC)/es5/output/chtml $(MATHJAX)/es5/output/
	cp -R $(MJ_SRC)/es5/a11y $(MJ_SRC)/es5/ui $(MJ_SRC)/es5/sre $(MATHJAX)/es5/
	@touch $@

# ---------------------------------------------------------------- book
# execute_notebooks: force (in _config.yml) plus --all (fresh Sphinx environment)
# and an emptied _build/html: every page is re-read, every notebook re-executed,
# every warning re-reported, and no stale page of a removed chapter survives.
book: setup
	rm -rf $(HTML)
	$(JB) build . -W -n --keep-going --all
	@echo "Start page: $(abspath $(HTML)/index.html)"

# ---------------------------------------------------------------- tests
test: setup
	$(MAKE) --no-print-directory unit
	$(MAKE) --no-print-directory nbval
	$(MAKE) --no-print-directory book
	$(MAKE) --no-print-directory browser
	$(MAKE) --no-print-directory test-student
	$(MAKE) --no-print-directory browser-explorer

unit: setup
	$(PYTEST) -m "not browser" --doctest-modules src/prp3lib tests

# nbval exits 5 ("no tests collected") when there is no notebook: only run it
# when notebooks exist; any real failure still fails the target.
nbval: setup
	@if [ -n "$(strip $(NOTEBOOKS))" ]; then \
	  set -x; $(PYTEST) --nbval-lax --nbval-current-env book/; \
	else \
	  echo "nbval: no notebooks in book/ yet, nothing to run"; \
	fi

# Needs a built book in _build/html (run `make book` first).
browser: setup
	$(PYTEST) -v -m browser tests/test_browser.py

# ---------------------------------------------------------------- lab
# A fresh random token each time; --allow-root only when run as root (CI, sandboxes).
lab: setup
	@token=$$($(PY) -c 'import secrets; print(secrets.token_hex(16))'); \
	echo "JupyterLab (root: book/, Ctrl-C to stop):"; \
	echo "    http://127.0.0.1:$(LAB_PORT)/lab?token=$$token"; \
	cd book && exec ../$(BIN)/jupyter lab --ip=127.0.0.1 --port=$(LAB_PORT) \
	  --no-browser --ServerApp.port_retries=0 --IdentityProvider.token="$$token" \
	  $(if $(filter 0,$(shell id -u)),--allow-root)

# ---------------------------------------------------------------- misc
strip: venv
	$(PY) tools/strip_outputs.py $(NOTEBOOKS)

clean:
	rm -rf _build .pytest_cache $(VENDOR)
	find . -path ./.venv -prune -o -path ./node_modules -prune -o \
	  \( -name __pycache__ -o -name .ipynb_checkpoints \) -type d -print0 | xargs -0 rm -rf

distclean: clean
	rm -rf $(VENV) node_modules

# ---------------------------------------------------------------- student edition, explorer
include make-fragments/issue4.mk
