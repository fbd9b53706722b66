# The two commands a fresh machine needs (see README.md):
#   make book   installs everything, then builds the HTML book into _build/html
#   make test   installs everything (Chromium included), then runs the whole test suite
PYTHON ?= python3
PIP    ?= $(PYTHON) -m pip
STAMP  := .make

.PHONY: install browser book test notebooks clean

$(STAMP)/installed: requirements.txt pyproject.toml
	$(PIP) install -q -r requirements.txt
	@mkdir -p $(STAMP) && touch $@

install: $(STAMP)/installed

# Debian's Chromium, driven by Playwright's Python package (its own browser download cannot work here).
browser:
	@test -x /usr/bin/chromium || (apt-get update -qq && apt-get install -y -qq chromium)

book: install
	jupyter-book build . -W -n --keep-going

# Teacher (with solutions) and student (without) .ipynb of every chapter, into _build/notebooks
notebooks: install
	$(PYTHON) -m quatbook.notebooks --out _build/notebooks

test: install browser
	$(PYTHON) -m pytest

clean:
	rm -rf _build $(STAMP)
