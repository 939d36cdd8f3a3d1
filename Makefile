# wecode: `make book` builds the executed HTML book, `make test` runs every test.
# Both create .venv and install what is missing on a fresh machine, all from PyPI (KaTeX, which
# typesets the book's math when it is built, and axe-core, the browser test's accessibility
# rules, included: no Node.js).
PYTHON ?= python3
VENV ?= .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.wecode-installed
# `make test-min`: every runtime dependency at its stated minimum (requirements/minimum.txt).
MIN_VENV ?= .venv-min
MIN_STAMP := $(MIN_VENV)/.wecode-installed
# `make test-wheel`: the built wheel in a virtual environment that never sees the checkout.
WHEEL_VENV ?= .venv-wheel
WHEEL_STAMP := $(WHEEL_VENV)/.wecode-deps-installed
DIST := _build/dist
# Tests run in one process per core (pytest-xdist); the tests of one file or class (and the
# cells of one notebook, for nbval) stay together in one process.  TEST_JOBS=0 runs them in
# this process.
TEST_JOBS ?= auto
# PYTEST_ARGS: more pytest options for `make test` (e.g. --durations=30).
PYTEST_ARGS ?=
XDIST = $(if $(filter 0,$(TEST_JOBS)),,-n $(TEST_JOBS) --dist loadscope)

# Code is always imported from this checkout (also when VENV is shared between checkouts).
export PYTHONPATH := $(CURDIR)
export PYDEVD_DISABLE_FILE_VALIDATION := 1

.PHONY: all book test install lint unit notebooks chromium benchmarks pages clean refresh-notebooks \
	test-min test-wheel wheel student-notebooks lab pdf student-book

all: test

$(STAMP): pyproject.toml requirements/constraints.txt
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -c requirements/constraints.txt -e ".[book,test]"
	touch $@

# INSTALL=no skips the pip step (for a checkout that borrows another's VENV).
install: $(if $(filter no,$(INSTALL)),,$(STAMP))

# The Equation index and Errata pages (the book's build also writes them, from book/_ext).
pages: install
	$(PY) book/generate_pages.py

book: install
	rm -rf _build/html _build/jupyter_execute _build/.doctrees
	$(VENV)/bin/jupyter-book build . --warningiserror --nitpick --keep-going --quiet

# The student edition of the HTML book, _build/student-html/: every page and exercise, no
# solution (sphinx-exercise's hide_solutions), for a lecturer to publish.  Nothing is executed
# again: the pages executed by `make book` (_build/jupyter_execute) are reused through a
# jupyter-cache (book/student_book.py), so build the book first after a change.  If a page has
# no executed notebook (an incremental `make book` did not read it), the book is built afresh.
student-book: install
	@test -f _build/html/index.html -a -d _build/jupyter_execute || $(MAKE) book
	@$(PY) book/student_book.py || { status=$$?; test $$status = 3 || exit $$status; \
	  rm -rf _build/.doctrees && $(MAKE) book && $(PY) book/student_book.py; }

# The book as two PDFs in _build/pdf/: wecode-student.pdf (the student edition, no solutions)
# and wecode-instructor.pdf (every solution worked): the chapters, Nomenclature, Validation and
# Errata printed page by page by headless Chromium from the HTML builds, joined by pypdf with a
# contents page and an outline; the notebooks they link are shipped beside them
# (_build/pdf/notebooks/).  Builds what is missing; after a change run `make book` first.
pdf: install chromium
	@test -f _build/html/index.html || $(MAKE) book
	@test _build/student-html/index.html -nt _build/html/index.html || $(MAKE) student-book
	$(PY) book/make_pdf.py

# Chromium (or Chrome) and ChromeDriver for the browser test: found wherever they are
# (tests/helpers.py), installed with apt only as root on Debian, otherwise one line on what to
# install (the browser tests then fail with the same line).
chromium:
	@$(PYTHON) tests/helpers.py chrome >/dev/null 2>&1 || \
	if [ "$$(id -u)" = 0 ] && [ -f /etc/debian_version ] && command -v apt-get >/dev/null; then \
	  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium chromium-driver; \
	else $(PYTHON) tests/helpers.py chrome || true; fi

unit: install
	$(PY) -m pytest -q $(XDIST) tests

# ruff (pyflakes and pycodestyle's errors; configured in pyproject.toml), part of `make test`.
lint: install
	$(VENV)/bin/ruff check --quiet .

notebooks: install
	$(PY) -m pytest -q $(XDIST) --nbval --nbval-sanitize-with notebooks/sanitize.cfg notebooks

# The wheel is built while the book builds (the book's serial stretches leave a core free),
# and so are the notebook tests, which need neither: nbval on notebooks/ and the student
# copies, in one more pytest at the lowest CPU priority (nice 19), so that they take only what
# the book build and then the other tests leave idle.  Their report follows the others'.
NOTEBOOK_TESTS := tests/test_student_notebooks.py --nbval --nbval-sanitize-with \
	notebooks/sanitize.cfg notebooks
test: install lint $(if $(filter no,$(INSTALL)),,$(WHEEL_STAMP)) chromium
	@mkdir -p _build && rm -f _build/notebook-tests.log; \
	echo "nice -n 19 $(PY) -m pytest -q $(NOTEBOOK_TESTS) $(PYTEST_ARGS) (report below)"; \
	( nice -n 19 $(PY) -m pytest -q -p no:cacheprovider $(NOTEBOOK_TESTS) $(PYTEST_ARGS) \
	  >_build/notebook-tests.log 2>&1 ) & notebooks=$$!; status=0; \
	$(MAKE) --no-print-directory --output-sync=target -j2 book wheel || status=$$?; \
	if [ $$status = 0 ]; then \
	  echo "$(PY) -m pytest -q $(XDIST) tests --ignore=tests/test_student_notebooks.py $(PYTEST_ARGS)"; \
	  WECODE_REQUIRE_BOOK=1 WECODE_REQUIRE_WHEEL=1 $(PY) -m pytest -q $(XDIST) tests \
	    --ignore=tests/test_student_notebooks.py $(PYTEST_ARGS) || status=$$?; fi; \
	wait $$notebooks || status=$$?; \
	echo "--- the notebook tests (nbval on notebooks/, the student copies):"; \
	cat _build/notebook-tests.log; exit $$status

# $(WHEEL_VENV) with the package's dependencies (pyproject.toml), installed once, as part of
# the installation; the wheel itself is installed there at every `make wheel`.
$(WHEEL_STAMP): pyproject.toml requirements/constraints.txt
	test -x $(WHEEL_VENV)/bin/python || $(PYTHON) -m venv $(WHEEL_VENV)
	$(PY) -c "import tomllib; print('\n'.join(tomllib.load(open('pyproject.toml', 'rb'))['project']['dependencies']))" >$(WHEEL_VENV)/dependencies.txt
	env -u PYTHONPATH $(WHEEL_VENV)/bin/python -m pip install --quiet --disable-pip-version-check \
	  -c requirements/constraints.txt -r $(WHEEL_VENV)/dependencies.txt
	touch $@

# The sdist, the wheel built from it, and the wheel installed into $(WHEEL_VENV).
wheel: install $(if $(filter no,$(INSTALL)),,$(WHEEL_STAMP))
	rm -rf $(DIST) && mkdir -p $(DIST)
	$(PY) -m build --sdist --wheel --outdir $(DIST) . >_build/dist.log 2>&1 || { cat _build/dist.log; exit 1; }
	test -x $(WHEEL_VENV)/bin/python || $(PYTHON) -m venv $(WHEEL_VENV)
	env -u PYTHONPATH $(WHEEL_VENV)/bin/python -m pip uninstall --quiet --yes wecode 2>/dev/null
	env -u PYTHONPATH $(WHEEL_VENV)/bin/python -m pip install --quiet --disable-pip-version-check \
	  -c requirements/constraints.txt $(DIST)/wecode-*.whl

test-wheel: wheel
	WECODE_REQUIRE_WHEEL=1 $(PY) -m pytest -q tests/test_wheel.py

# The test suite (without the book and the browser) with every runtime dependency at its
# stated minimum. Not part of `make test` (it would not fit the 5-minute budget); .ci/run runs it.
$(MIN_STAMP): pyproject.toml requirements/minimum.txt
	rm -rf $(MIN_VENV)
	$(PYTHON) -m venv $(MIN_VENV)
	$(MIN_VENV)/bin/python -m pip install --quiet --upgrade pip
	$(MIN_VENV)/bin/python -m pip install --quiet --only-binary=numpy,scipy,matplotlib,pandas,sympy \
	  -c requirements/minimum.txt ".[test]"
	touch $@

test-min: $(MIN_STAMP)
	$(MIN_VENV)/bin/python -m pip list --disable-pip-version-check 2>/dev/null | grep -iE '^(numpy|scipy|matplotlib|sympy|pandas) '
	$(MIN_VENV)/bin/python -m pytest -q $(XDIST) -p no:cacheprovider -m "not browser and not benchmark" tests \
	  --ignore=tests/test_book_browser.py --ignore=tests/test_wheel.py

# CCBlade (WISDEM 4.2.9, without its dependencies) for benchmarks/bench_ccblade.py.
benchmarks: install
	$(PY) -c "import importlib.util, sys; sys.exit(importlib.util.find_spec('wisdem') is None)" \
	  || $(PY) -m pip install --quiet --no-deps wisdem==4.2.9
	$(PY) benchmarks/run.py
	$(PY) -m pytest -q -p no:cacheprovider -m benchmark tests

# After an intended change: re-execute the classroom notebooks and store their new outputs.
refresh-notebooks: install
	$(VENV)/bin/jupyter nbconvert --to notebook --execute --inplace notebooks/*.ipynb

# Student copies of the classroom notebooks and of the build-it-yourself track (build/): the
# cells tagged `solution` removed (outputs of the demonstrations kept), by book/editions.py, which
# the book's build also uses to publish the student and instructor's editions.  STUDENT_DIR may
# be overridden (tests/test_student_notebooks.py does).
STUDENT_DIR ?= _build/student-notebooks
student-notebooks: $(if $(filter no,$(INSTALL)),,$(STAMP))
	rm -rf $(STUDENT_DIR) && mkdir -p $(STUDENT_DIR)
	$(PY) book/editions.py student $(STUDENT_DIR) notebooks/*.ipynb
	$(PY) book/editions.py student $(STUDENT_DIR)/build notebooks/build/*.ipynb

# JupyterLab (the `notebooks` extra) on the student copies of the classroom notebooks (no
# solutions; `make lab EDITION=instructor` opens notebooks/ itself, with the solutions).
EDITION ?= student
lab: $(if $(filter no,$(INSTALL)),,$(STAMP))
	$(if $(filter no,$(INSTALL)),,$(PY) -m pip install --quiet -c requirements/constraints.txt -e ".[notebooks]")
	$(if $(filter instructor,$(EDITION)),,$(MAKE) --no-print-directory student-notebooks)
	$(VENV)/bin/jupyter lab --notebook-dir=$(if $(filter instructor,$(EDITION)),notebooks,$(STUDENT_DIR))

clean:
	rm -rf _build .pytest_cache book/equation_index.md book/errata.md \
	  book/reference/test_sources.md $(MIN_VENV) $(WHEEL_VENV)
