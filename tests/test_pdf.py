"""The two printed editions of the book (``make pdf``, ``tools/make_pdf.py``).

``make pdf`` writes ``_build/pdf/wecode-student.pdf`` (from the student edition,
``_build/student-html``) and ``_build/pdf/wecode-instructor.pdf`` (from the full book,
``_build/html``).  This file checks, without printing, which pages they print, and after
``make pdf`` both PDFs (tests/pdf_checks.py): page count and size, the contents and every page,
the equation numbers, no raw TeX and no renderer error, the figures, an outline whose titles
appear once, no link to the build machine (the notebooks shipped beside the PDF instead), the
folds printed open, the solutions present in the instructor's edition and absent from the
student's.  A PDF is skipped when it is missing or older than the HTML build it prints.

``make test`` does not print the editions: it prints a sample of pages (:data:`SAMPLE`) with the
same code and checks it the same way.
"""
from __future__ import annotations

import json
import os
import pathlib

import pytest

import pdf_checks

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
    from tools import make_pdf

    return make_pdf


# Titles of Chromium's outline of a printed page, as it wrote them for two headings that wrap
# onto a second line (a line of the heading said twice), and the page's headings as read from
# the page (make_pdf.INSPECT).
WRAPPED = [
    ("Flapwise bending moment, stress andFlapwise bending moment, stress andshear",
     "Flapwise bending moment, stress and shear"),
    ("Mechanics, vibrations, beams and loads(Chapter 4)(Chapter 4)",
     "Mechanics, vibrations, beams and loads (Chapter 4)"),
]


@pytest.mark.parametrize("chromium, heading", WRAPPED)
def test_an_outline_title_is_its_heading_once(make_pdf, chromium, heading):
    """The outline takes the page's heading for a title that Chromium wrote with a line twice;
    and the check of the PDF's outline would catch the title as Chromium wrote it."""
    headings = ["Induced velocity", heading, "References"]
    assert make_pdf._heading_title(chromium, headings) == heading
    assert headings == ["Induced velocity", "References"]         # used once
    assert pdf_checks.title_problem(chromium) == "a run repeated"
    assert pdf_checks.title_problem(heading) is None
    # a title that is no heading of the page (nor one with a run doubled) stays as it is
    assert make_pdf._heading_title("Induced velocity and thrust", ["Induced velocity"]) == \
        "Induced velocity and thrust"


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


# --- A sample printed by `make test` --------------------------------------------------------
# `make pdf` prints both editions (about 500 pages, checked above); `make test` prints these
# pages of the full book with the same code, into one PDF, and checks it the same way: a section
# with exercises, solutions, figures and numbered equations whose heading wraps in print, the
# Nomenclature (another wrapped heading) and the Errata.
SAMPLE = ("book/hawt/3_12_drag_and_blade_number", "book/loads/4_4_1_ideal_rotor_loads",
          "book/reference/nomenclature", "book/errata")


@pytest.fixture(scope="module")
def sample(make_pdf, tmp_path_factory):
    if not (HTML / "index.html").exists():
        _no_book()
    pages = [p for p in make_pdf.edition_pages(ROOT, "instructor") if p.docname in SAMPLE]
    assert [p.docname for p in pages] == list(SAMPLE)
    out = tmp_path_factory.mktemp("pdf") / "sample.pdf"
    summary = make_pdf.build(HTML, out, pages=pages, quiet=True, edition="instructor")
    return pdf_checks.Printed(out, pages, summary, HTML)


def test_sample_prints_without_a_problem(sample):
    pdf_checks.printing_reported_no_problem(sample)
    pdf_checks.page_count_and_contents(sample)
    pdf_checks.every_page_is_in_the_text(sample)


def test_sample_shows_every_equation_number_of_its_pages(sample):
    import re

    numbers = sorted({m.replace("-", ".", 1).replace("-", "") for p in SAMPLE for m in
                      re.findall(r'id="eq-(\d+-\d+[a-z]?)"', (HTML / f"{p}.html").read_text("utf-8"))})
    assert len(numbers) >= 10, numbers
    pdf_checks.equation_numbers_and_no_raw_tex(sample, numbers)
    pdf_checks.no_renderer_errors(sample)


def test_sample_figures_code_and_outline(sample):
    pdf_checks.figures_are_present(sample, 2)
    pdf_checks.code_is_wrapped_not_clipped(sample)
    # sections print under their chapter, not under the part (the sample has no chapter page)
    pdf_checks.outline_and_page_numbers(sample, ("Reference",), 2)
    pdf_checks.outline_titles_once(sample)
    pdf_checks.no_link_to_the_build_machine(sample, notebooks=1)


def test_sample_folds_print_open_with_the_solutions(sample):
    assert pdf_checks.folds_printed_open(sample, minimum=2) >= 2
    assert pdf_checks.exercises(sample, minimum=2) >= 2
    pdf_checks.solutions(sample, present=True, full_html=HTML, minimum=2)
