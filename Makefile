# The two commands a fresh machine needs (see README.md):
#   make book   installs everything, then builds the HTML book into _build/html (teacher edition)
#               and _build/student/_build/html (student edition: no solutions)
#   make test   installs everything (Chromium included), then runs the whole test suite
#   make test-fast  the everyday tier: every test without the marker `book` (no built book, kernel,
#               Chromium, otter or pip), in under 3 minutes
#   make lab    opens the chapters in JupyterLab (they open as notebooks: jupytext)
STAMP  := .make

# Where the packages go: the active virtual environment (or conda environment) if there is one;
# otherwise the project's own .venv, made here: Debian's and Ubuntu's Python refuse pip installs
# outside one (PEP 668). Its bin/ comes first on PATH for every command below, so jupyter-book,
# jupyter lab and the notebooks' kernels all run with the .venv's Python and its quatbook.
ifeq ($(VIRTUAL_ENV)$(CONDA_PREFIX),)
VENV   := .venv
PYTHON := $(VENV)/bin/python
export PATH := $(abspath $(VENV))/bin:$(PATH)
export VIRTUAL_ENV := $(abspath $(VENV))
else
PYTHON ?= python
endif
PIP    := $(PYTHON) -m pip

.PHONY: install browser axe sandbox book test test-fast notebooks assignments lab browser-test page-weight lighthouse clean

# python3-venv is a separate Debian package; install it when venv cannot make a pip (as root).
.venv/pyvenv.cfg:
	python3 -m venv .venv || \
		(rm -rf .venv && apt-get update -qq && apt-get install -y -qq python3-venv && python3 -m venv .venv)

# MathJax, which typesets the book's maths at build time (book/_ext/static_maths.py), runs in Node:
# the version pinned in book/_ext/mathjax/package-lock.json (Debian's npm, with Node, when missing).
MATHJAX_NODE := book/_ext/mathjax/node_modules/mathjax-full/package.json

$(STAMP)/installed: requirements.txt pyproject.toml $(VENV:%=%/pyvenv.cfg)
	$(PIP) install -q -r requirements.txt
	@mkdir -p $(STAMP) && touch $@

$(MATHJAX_NODE): book/_ext/mathjax/package.json book/_ext/mathjax/package-lock.json
	@command -v npm >/dev/null || (apt-get update -qq && apt-get install -y -qq npm)
	npm ci --prefix book/_ext/mathjax --ignore-scripts --no-audit --no-fund
	@touch $@

# PurgeCSS, which trims the theme's style sheets to the rules the book can use (book/_ext/lean_theme.py).
PURGECSS := book/_ext/trim_css/node_modules/purgecss/package.json

$(PURGECSS): book/_ext/trim_css/package.json book/_ext/trim_css/package-lock.json
	@command -v npm >/dev/null || (apt-get update -qq && apt-get install -y -qq npm)
	npm ci --prefix book/_ext/trim_css --ignore-scripts --no-audit --no-fund
	@touch $@

install: $(STAMP)/installed $(MATHJAX_NODE) $(PURGECSS)

# Debian's Chromium, driven by Playwright's Python package (its own browser download cannot work here).
browser:
	@test -x /usr/bin/chromium || (apt-get update -qq && apt-get install -y -qq chromium)

# bubblewrap, the sandbox in which the grader runs each student's submission (book/_ext/grading_sandbox.py).
sandbox:
	@command -v bwrap >/dev/null || (apt-get update -qq && apt-get install -y -qq bubblewrap)

# The execution cache is keyed on the cells' code only, so a change to src/quatbook would leave
# stale outputs behind: when the core's source (its .py and the figures' .js) changes, the cache and
# doctrees are dropped first.
CORE_HASH = $(shell cat $$(find src/quatbook -name '*.py' -o -name '*.js' | sort) | sha256sum | cut -c1-16)

# axe-core, the accessibility checker the browser tests load into each page, at the version
# pinned in tests/package-lock.json (npm comes with Debian's npm package when it is missing).
AXE := tests/node_modules/axe-core/axe.min.js
$(AXE): tests/package.json tests/package-lock.json
	@command -v npm >/dev/null || (apt-get update -qq && apt-get install -y -qq npm)
	npm ci --prefix tests --ignore-scripts --no-audit --no-fund
	@touch $@

axe: $(AXE)

# The build photographs each explorable figure for its poster picture in Chromium (book/_ext/figure_posters.py).
book: install browser
	@if [ "$$(cat $(STAMP)/core-hash 2>/dev/null)" != "$(CORE_HASH)" ]; then \
		echo "src/quatbook changed since the last build: re-executing every chapter"; \
		rm -rf _build/.jupyter_cache _build/.doctrees; fi
	jupyter-book build . -W -n --keep-going
	@echo $(CORE_HASH) > $(STAMP)/core-hash
	$(PYTHON) book/_ext/student_edition.py   # the student edition, no solutions: _build/student/_build/html

# Teacher (with solutions) and student (without) .ipynb of every chapter, into _build/notebooks
notebooks: install
	$(PYTHON) book/_ext/notebook_editions.py --out _build/notebooks

# Autograded assignments (otter-grader) of every chapter with checked exercises, into _build/assignments:
# a student notebook, a solutions notebook and an autograder zip each. Grade a folder of submissions,
# each in a bubblewrap sandbox of its own (make sandbox installs it, on Debian and Ubuntu):
#   .venv/bin/python book/_ext/otter_assignments.py grade 05-rotations submissions/*.ipynb --csv grades.csv
assignments: install
	$(PYTHON) book/_ext/otter_assignments.py assign --out _build/assignments

# JupyterLab on the chapters: right-click one → Open With → Jupytext Notebook. (Jupyter refuses
# to run as root, as in a container, unless told: --allow-root then.)
lab: install
	jupyter lab book/ $$([ "$$(id -u)" = 0 ] && echo --allow-root)

# pytest-xdist runs the tests in one worker per core (4 at most); the modules that share a costly
# fixture (a JupyterLab server, otter assign) keep to one worker (xdist_group), in collection order
# (tests/conftest.py puts the tests that need the built book last, and starts building it first).
test: install browser axe sandbox
	$(PYTHON) -m pytest -n auto --maxprocesses=4 --dist loadgroup --no-loadscope-reorder

# The everyday tier: the tests that need no built book, Jupyter kernel, Chromium, otter or pip
# (those carry the marker `book`, registered in pyproject.toml; tests/test_tiers.py keeps it honest).
test-fast: $(STAMP)/installed
	$(PYTHON) -m pytest -m "not book"

# Only the offline browser tests (they build the book first if _build/html is stale;
# QUATBOOK_HTML=<dir>/_build/html tests another build), and the page weight/speed table.
browser-test: install browser axe sandbox
	$(PYTHON) -m pytest -q tests/test_browser.py

page-weight: install browser
	$(PYTHON) benchmarks/page_weight.py --runs 3

# The same table, then Lighthouse's scores per page, the median of 3 runs (Lighthouse pinned in benchmarks/package-lock.json).
lighthouse: install browser
	npm ci --prefix benchmarks --ignore-scripts --no-audit --no-fund
	$(PYTHON) benchmarks/page_weight.py --lighthouse --runs 3

clean:
	rm -rf _build $(STAMP)
