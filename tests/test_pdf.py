"""The two printed editions of the book (``make pdf``, ``book/make_pdf.py``).

``make pdf`` writes ``_build/pdf/wecode-student.pdf`` (from the student edition,
``_build/student-html``) and ``_build/pdf/wecode-instructor.pdf`` (from the full book,
``_build/html``).  This file checks, without printing, which pages they print, and after
``make pdf`` both PDFs (tests/pdf_checks.py): page count and size, the contents and every page,
the equation numbers, no raw TeX and no renderer error, the figures, an outline whose titles
appear once, no link to the build machine (the notebooks shipped beside the PDF instead), the
folds printed open, the solutions present in the instructor's edition and absent from the
student's.  A PDF is skipped when it is missing or older than the HTML build it prints.

``make test`` does not print the editions (it prints the chapters and reference pages in
tests/test_book_browser.py, with the same code, and checks them there).
"""
from __future__ import annotations

import json
import os
import pathlib

import pytest

import pdf_checks
from helpers import load_script

ROOT = pathlib.Path(__file__).resolve().parents[1]
HTML = ROOT / "_build" / "html"
PDF_DIR = ROOT / "_build" / "pdf"

pytestmark = pytest.mark.browser


def _no_book():
    why = "no built book in _build/html (run `make book`)"
    if os.environ.get("WECODE_REQUIRE_BOOK") == "1":
        pytest.fail(why)
    pytest.skip(why)


@pytest.fixture(scope="module")
def make_pdf():
    return load_script("book/make_pdf.py")


def test_the_editions_print_every_page_but_the_html_only_ones(make_pdf):
    if not (HTML / "index.html").exists():
        _no_book()
    built = {p.relative_to(HTML).with_suffix("").as_posix() for p in HTML.glob("book/**/*.html")}
    book = [p.docname for p in make_pdf.toc_pages(ROOT)]
    printed = [p.docname for p in make_pdf.edition_pages(ROOT)]
    assert len(book) == len(set(book)) and set(book) == built
    html_only = built - set(printed)
    assert html_only == {d for d in built if make_pdf.is_html_only(d)}
    # the API reference, the Equation index, the test listings; nothing else
    assert html_only == {d for d in built if d.startswith("book/api/")} | {
        "book/equation_index", "book/reference/test_sources"}
    assert {"book/intro", "book/reference/nomenclature", "book/reference/validation",
            "book/errata", "book/hawt/3_10_rotor_design"} <= set(printed)
    # the student edition leaves out the Instructor's guide, if the book has one
    student = {p.docname for p in make_pdf.edition_pages(ROOT, "student")}
    assert set(printed) - student <= {"book/reference/instructors_guide"}
    assert pdf_checks.LISTINGS <= html_only


@pytest.fixture(scope="module", params=["student", "instructor"])
def edition(request, make_pdf):
    if not (HTML / "index.html").exists():
        _no_book()
    e = make_pdf.EDITIONS[request.param]
    pdf = PDF_DIR / e.filename
    index = e.html / "index.html"
    if not (index.exists() and pdf.exists() and pdf.stat().st_mtime > index.stat().st_mtime):
        pytest.skip(f"no _build/pdf/{e.filename} newer than {e.html.name} (run `make pdf`)")
    return e, pdf_checks.Printed(pdf, make_pdf.edition_pages(ROOT, e.name), None, e.html)


def test_pages_and_size(edition):
    e, pdf = edition
    pdf_checks.size_and_pages(pdf, e.max_pages)


def test_contents_and_every_page(edition):
    _, pdf = edition
    pdf_checks.page_count_and_contents(pdf)
    pdf_checks.every_page_is_in_the_text(pdf)


def test_equation_numbers_no_raw_tex_no_renderer_error(edition):
    _, pdf = edition
    pdf_checks.equation_numbers_and_no_raw_tex(
        pdf, ("3.110", "3.145", "3.178", "4.1", "4.33a", "4.76"))
    pdf_checks.no_renderer_errors(pdf)


def test_figures(edition):
    _, pdf = edition
    pdf_checks.figures_are_present(pdf, 10)


def test_outline_page_numbers_and_titles_once(edition):
    _, pdf = edition
    pdf_checks.outline_and_page_numbers(pdf, ("Chapter 3", "Chapter 4", "Reference"), 3)
    pdf_checks.outline_titles_once(pdf)


def test_code_is_wrapped(edition):
    _, pdf = edition
    pdf_checks.code_is_wrapped_not_clipped(pdf)


def test_no_link_to_the_build_machine(edition):
    e, pdf = edition
    pdf_checks.no_link_to_the_build_machine(pdf, notebooks=9)
    shipped = pdf_checks.shipped_notebooks(pdf)
    tagged = [any("solution" in c.get("metadata", {}).get("tags", [])
                  for c in json.loads(nb.read_text("utf-8"))["cells"]) for nb in shipped]
    if e.name == "student":
        assert not any(tagged), [nb.name for nb, t in zip(shipped, tagged) if t]
    else:
        assert any(tagged)


def test_folds_print_open_and_the_solutions_as_the_edition_says(edition):
    e, pdf = edition
    assert pdf_checks.folds_printed_open(pdf) >= 10
    assert pdf_checks.exercises(pdf) >= 30
    pdf_checks.solutions(pdf, present=e.name == "instructor", full_html=HTML)
