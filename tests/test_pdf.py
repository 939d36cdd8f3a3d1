"""The whole book as one PDF (``make pdf``, ``book/make_pdf.py``).

Checks a PDF printed from the built HTML book: more pages than HTML pages, a contents page,
every page's title and the equation numbers in its text, no raw TeX, the figures present as
images, an outline and links inside the file, code inside the page.  Uses
``_build/pdf/wecode.pdf`` when it is newer than the HTML build (``make pdf``: the whole book).
Otherwise it prints, into a temporary directory and with the same code, every page of the book
except the long reference listings (:data:`LISTINGS`: the per-topic API pages, the Equation
index and its test sources), which are about 380 of the whole book's 530 printed pages and
would take ``make test`` two more minutes; that ``make pdf`` prints every page of the HTML
book is checked without printing.  Skipped when there is no built book or no Chromium, unless
WECODE_REQUIRE_BOOK=1.  Text and its position on the page are read with pypdfium2 (fast), the
outline and the images with pypdf.
"""
from __future__ import annotations

import os
import pathlib
import re
import unicodedata

import pytest

from helpers import find_chrome, load_script

ROOT = pathlib.Path(__file__).resolve().parents[1]
HTML = ROOT / "_build" / "html"
PDF = ROOT / "_build" / "pdf" / "wecode.pdf"

#: Pages that the test's own print leaves out (``make pdf`` prints them): long listings whose
#: print is the same code path as the pages kept (book/api/index, loads and package are kept).
LISTINGS = {f"book/api/{topic}" for topic in ("hawt", "vawt", "mechanics", "vibrations", "beams",
                                              "hinge_spring", "figures", "derivations")} | {
    "book/equation_index", "book/reference/test_sources"}

pytestmark = pytest.mark.browser


def _skip_or_fail(why: str):
    if os.environ.get("WECODE_REQUIRE_BOOK") == "1":
        pytest.fail(why)
    pytest.skip(why)


@pytest.fixture(scope="module")
def make_pdf():
    return load_script("book/make_pdf.py")


@pytest.fixture(scope="module")
def book_pdf(make_pdf, tmp_path_factory):
    """(path, summary or None, printed pages) of a PDF of the current HTML build."""
    if not (HTML / "index.html").exists():
        _skip_or_fail("no built book in _build/html (run `make book`)")
    pages = make_pdf.toc_pages(ROOT)
    if PDF.exists() and PDF.stat().st_mtime > (HTML / "index.html").stat().st_mtime:
        return PDF, None, pages
    if not all(find_chrome()):
        _skip_or_fail("Chromium and ChromeDriver are needed to print the book")
    pages = [p for p in pages if p.docname not in LISTINGS]
    out = tmp_path_factory.mktemp("pdf") / "wecode.pdf"
    return out, make_pdf.build(HTML, out, pages=pages, quiet=True), pages


@pytest.fixture(scope="module")
def reader(book_pdf):
    from pypdf import PdfReader

    return PdfReader(book_pdf[0])


@pytest.fixture(scope="module")
def document(book_pdf):
    import pypdfium2

    doc = pypdfium2.PdfDocument(str(book_pdf[0]))
    yield doc
    doc.close()


@pytest.fixture(scope="module")
def texts(document):
    # NFKC folds the typographic ligatures Chromium's fonts print ("ﬁ" -> "fi")
    return [unicodedata.normalize("NFKC", page.get_textpage().get_text_bounded())
            for page in document]


def test_make_pdf_prints_every_page_of_the_book(make_pdf):
    if not (HTML / "index.html").exists():
        _skip_or_fail("no built book in _build/html (run `make book`)")
    built = {p.relative_to(HTML).with_suffix("").as_posix() for p in HTML.glob("book/**/*.html")}
    printed = [p.docname for p in make_pdf.toc_pages(ROOT)]
    assert len(printed) == len(set(printed))
    assert set(printed) == built
    assert LISTINGS < built


def _html(page) -> str:
    return (HTML / f"{page.docname}.html").read_text("utf-8")


def _html_titles(pages):
    titles = {}
    for p in pages:
        text = _html(p)
        m = re.search(r"<h1[^>]*>(.*?)</h1>", text, re.S)
        titles[p.docname] = re.sub(r"\s+", " ", re.sub(r"<[^>]+>|#|¶", "", m.group(1))).strip()
    return titles


def test_printing_reported_no_problem(book_pdf):
    summary = book_pdf[1]
    if summary is None:
        pytest.skip("the PDF of `make pdf` was checked, not printed here")
    assert summary["problems"] == [], summary["problems"]
    assert summary["links"] > 0


def test_page_count_and_contents(book_pdf, texts):
    pages = book_pdf[2]
    assert len(texts) >= len(pages) + 2          # at least a page each, and the front
    front = "\n".join(texts[:3])
    assert "Contents" in front
    # the contents list each printed page of the HTML book with its page number
    titles = _html_titles(pages)
    squashed = re.sub(r"\s+", "", front)
    for docname, title in titles.items():
        assert re.sub(r"\s+", "", title)[:30] in squashed, (docname, title)


def test_every_chapter_is_in_the_text(book_pdf, texts):
    body = re.sub(r"\s+", "", "".join(texts[2:]))
    for docname, title in _html_titles(book_pdf[2]).items():
        assert re.sub(r"\s+", "", title)[:30] in body, (docname, title)


def test_equation_numbers_and_no_raw_tex(texts):
    text = "\n".join(texts)
    for number in ("3.110", "3.145", "3.178", "4.1", "4.33a", "4.76"):
        assert f"({number})" in text, number
    for raw in ("\\frac", "$$", "\\begin{", "\\tag{", "\\left(", "\\mathrm"):
        assert raw not in text, raw


def test_figures_are_present(book_pdf, reader):
    from pypdf.generic import DictionaryObject

    n_html_images = sum(len(re.findall(r"<img\b", _html(p)))
                        for p in book_pdf[2])
    drawn = 0
    for page in reader.pages:
        xobjects = page.get("/Resources", DictionaryObject()).get("/XObject")
        if xobjects is None:
            continue
        for obj in xobjects.get_object().values():
            if obj.get_object().get("/Subtype") in ("/Image", "/Form"):
                drawn += 1
    assert n_html_images > 10
    assert drawn >= 0.9 * n_html_images, (drawn, n_html_images)


def test_outline_and_page_numbers(reader, texts):
    top = [item for item in reader.outline if not isinstance(item, list)]
    titles = [str(item.title) for item in top]
    assert "Contents" in titles
    assert any("Chapter 3" in t for t in titles) and any("Chapter 4" in t for t in titles)
    nested = sum(isinstance(item, list) for item in reader.outline)
    assert nested >= 3
    # running foot: the page number of the PDF page
    for k in (5, len(texts) // 2, len(texts) - 1):
        assert re.search(rf"(^|\s){k + 1}\s*$", texts[k].strip()), (k, texts[k][-80:])


def test_code_is_wrapped_not_clipped(document):
    # A line of code wider than the column would run past the right margin: every piece of
    # text on every page ends inside the page box.
    overflow = []
    for k, page in enumerate(document):
        width = page.get_width()
        textpage = page.get_textpage()
        for i in range(textpage.count_rects()):
            left, bottom, right, top = textpage.get_rect(i)
            if right > width + 0.5:
                overflow.append((k + 1, textpage.get_text_bounded(left, bottom, right, top)))
    assert not overflow, overflow[:5]
