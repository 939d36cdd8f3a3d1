"""The whole book as one PDF (``make pdf``, ``book/make_pdf.py``).

``make test`` prints the book with the same code in tests/test_book_browser.py, from the page
loads of its browser checks, in two PDFs (the chapters and the reference part, without the long
reference listings of :data:`pdf_checks.LISTINGS`), and checks them there.  This file checks,
without printing, that ``make pdf`` prints every page of the HTML book, and, after ``make pdf``,
the whole-book PDF ``_build/pdf/wecode.pdf`` with the same checks (tests/pdf_checks.py); they
are skipped when there is no such PDF newer than the HTML build.
"""
from __future__ import annotations

import os
import pathlib

import pytest

import pdf_checks
from helpers import load_script

ROOT = pathlib.Path(__file__).resolve().parents[1]
HTML = ROOT / "_build" / "html"
PDF = ROOT / "_build" / "pdf" / "wecode.pdf"

pytestmark = pytest.mark.browser


def _no_book():
    why = "no built book in _build/html (run `make book`)"
    if os.environ.get("WECODE_REQUIRE_BOOK") == "1":
        pytest.fail(why)
    pytest.skip(why)


@pytest.fixture(scope="module")
def make_pdf():
    return load_script("book/make_pdf.py")


def test_make_pdf_prints_every_page_of_the_book(make_pdf):
    if not (HTML / "index.html").exists():
        _no_book()
    built = {p.relative_to(HTML).with_suffix("").as_posix() for p in HTML.glob("book/**/*.html")}
    printed = [p.docname for p in make_pdf.toc_pages(ROOT)]
    assert len(printed) == len(set(printed))
    assert set(printed) == built
    assert pdf_checks.LISTINGS < built


@pytest.fixture(scope="module")
def whole_book(make_pdf):
    if not (HTML / "index.html").exists():
        _no_book()
    if not (PDF.exists() and PDF.stat().st_mtime > (HTML / "index.html").stat().st_mtime):
        pytest.skip("no _build/pdf/wecode.pdf newer than the HTML build (run `make pdf`); "
                    "make test checks the book printed by tests/test_book_browser.py")
    return pdf_checks.Printed(PDF, make_pdf.toc_pages(ROOT), None)


def test_whole_book_contents_and_every_page(whole_book):
    pdf_checks.page_count_and_contents(whole_book)
    pdf_checks.every_page_is_in_the_text(whole_book)


def test_whole_book_equation_numbers_and_no_raw_tex(whole_book):
    pdf_checks.equation_numbers_and_no_raw_tex(
        whole_book, ("3.110", "3.145", "3.178", "4.1", "4.33a", "4.76"))


def test_whole_book_figures(whole_book):
    pdf_checks.figures_are_present(whole_book, 10)


def test_whole_book_outline_and_page_numbers(whole_book):
    pdf_checks.outline_and_page_numbers(whole_book, ("Chapter 3", "Chapter 4", "Reference"), 3)


def test_whole_book_code_is_wrapped(whole_book):
    pdf_checks.code_is_wrapped_not_clipped(whole_book)
