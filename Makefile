# wecode: `make book` builds the executed HTML book, `make test` runs every test.
# Both create .venv and install what is missing on a fresh machine.
PYTHON ?= python3
VENV ?= .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.wecode-installed
MATHJAX_VERSION := 3.2.2
MATHJAX := book/_static/mathjax/tex-mml-chtml.js
# Code is always imported from this checkout (also when VENV is shared between checkouts).
export PYTHONPATH := $(CURDIR)
export PYDEVD_DISABLE_FILE_VALIDATION := 1

.PHONY: all book test install unit notebooks chromium benchmarks pages clean refresh-notebooks pdf

all: test

$(STAMP): pyproject.toml requirements/constraints.txt
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -c requirements/constraints.txt -e ".[book,test]"
	touch $@

# INSTALL=no skips the pip step (for a checkout that borrows another's VENV).
install: $(if $(filter no,$(INSTALL)),,$(STAMP)) $(MATHJAX)

# MathJax is served from the build itself so that math renders offline (no CDN).
$(MATHJAX):
	rm -rf .cache/npm book/_static/mathjax
	mkdir -p .cache/npm book/_static
	npm install --silent --no-audit --no-fund --prefix .cache/npm mathjax@$(MATHJAX_VERSION)
	cp -r .cache/npm/node_modules/mathjax/es5 book/_static/mathjax

pages: install
	$(PY) book/generate_pages.py

book: install pages
	rm -rf _build/html _build/jupyter_execute
	$(VENV)/bin/jupyter-book build . --warningiserror --nitpick --keep-going --quiet

# The whole book as one PDF, _build/pdf/wecode.pdf: the HTML book printed page by page by headless
# Chromium, joined by pypdf with a contents page and an outline.  Builds the book if there is none;
# after a change run `make book` first (the PDF prints the current HTML build).
pdf: install chromium
	@test -f _build/html/index.html || $(MAKE) book
	$(PY) book/make_pdf.py

# Debian's Chromium and ChromeDriver for the browser test.
chromium:
	@if ! command -v chromium >/dev/null || ! command -v chromedriver >/dev/null; then \
	  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium chromium-driver; fi

unit: install
	$(PY) -m pytest -q tests

notebooks: install
	$(PY) -m pytest -q --nbval --nbval-sanitize-with notebooks/sanitize.cfg notebooks

test: install chromium book
	WECODE_REQUIRE_BOOK=1 $(PY) -m pytest -q tests --nbval --nbval-sanitize-with notebooks/sanitize.cfg notebooks

benchmarks: install
	$(PY) benchmarks/run.py

# After an intended change: re-execute the classroom notebooks and store their new outputs.
refresh-notebooks: install
	$(VENV)/bin/jupyter nbconvert --to notebook --execute --inplace notebooks/*.ipynb

clean:
	rm -rf _build .pytest_cache book/_static/mathjax book/equation_index.md book/errata.md
