"""The whole book as one PDF (``make pdf``, ``book/make_pdf.py``).

Checks the PDF printed from the built HTML book: more pages than HTML pages, a contents page,
every page's title and the equation numbers in its text, no raw TeX, the figures present as
images, an outline and links inside the file.  Uses ``_build/pdf/wecode.pdf`` when it is newer
than the HTML build (``make pdf``), else prints one into a temporary directory.  Skipped when
there is no built book or no Chromium, unless WECODE_REQUIRE_BOOK=1.
"""
from __future__ import annotations

import os
import pathlib
import re
import shutil
import unicodedata

import pytest


ROOT = pathlib.Path(__file__).resolve().parents[1]
HTML = ROOT / "_build" / "html"
PDF = ROOT / "_build" / "pdf" / "wecode.pdf"

pytestmark = pytest.mark.browser


def _skip_or_fail(why: str):
    if os.environ.get("WECODE_REQUIRE_BOOK") == "1":
        pytest.fail(why)
    pytest.skip(why)


@pytest.fixture(scope="module")
def make_pdf():
    import importlib
    import sys

    sys.path.insert(0, str(ROOT / "book"))
    try:
        return importlib.import_module("make_pdf")
    finally:
        sys.path.pop(0)


@pytest.fixture(scope="module")
def book_pdf(make_pdf, tmp_path_factory):
    """(path, summary or None) of a PDF of the current HTML build."""
    if not (HTML / "index.html").exists():
        _skip_or_fail("no built book in _build/html (run `make book`)")
    if PDF.exists() and PDF.stat().st_mtime > (HTML / "index.html").stat().st_mtime:
        return PDF, None
    if not (shutil.which("chromium") or shutil.which("chromium-browser")) or not shutil.which(
            "chromedriver"):
        _skip_or_fail("Chromium and ChromeDriver are needed to print the book")
    out = tmp_path_factory.mktemp("pdf") / "wecode.pdf"
    return out, make_pdf.build(HTML, out, quiet=True)


@pytest.fixture(scope="module")
def reader(book_pdf):
    from pypdf import PdfReader

    return PdfReader(book_pdf[0])


@pytest.fixture(scope="module")
def texts(reader):
    # NFKC folds the typographic ligatures Chromium's fonts print ("ﬁ" -> "fi")
    return [unicodedata.normalize("NFKC", page.extract_text() or "") for page in reader.pages]


def _html_titles(make_pdf):
    titles = {}
    for p in make_pdf.toc_pages(ROOT):
        text = (HTML / f"{p.docname}.html").read_text("utf-8")
        m = re.search(r"<h1[^>]*>(.*?)</h1>", text, re.S)
        titles[p.docname] = re.sub(r"\s+", " ", re.sub(r"<[^>]+>|#|¶", "", m.group(1))).strip()
    return titles


def test_printing_reported_no_problem(book_pdf):
    summary = book_pdf[1]
    if summary is None:
        pytest.skip("the PDF of `make pdf` was checked, not printed here")
    assert summary["problems"] == [], summary["problems"]
    assert summary["links"] > 0


def test_page_count_and_contents(make_pdf, reader, texts):
    pages = make_pdf.toc_pages(ROOT)
    assert len(reader.pages) >= len(pages) + 2          # at least a page each, and the front
    front = "\n".join(texts[:3])
    assert "Contents" in front
    # the contents list each page of the HTML book with its page number
    titles = _html_titles(make_pdf)
    squashed = re.sub(r"\s+", "", front)
    for docname, title in titles.items():
        assert re.sub(r"\s+", "", title)[:30] in squashed, (docname, title)


def test_every_chapter_is_in_the_text(make_pdf, texts):
    body = re.sub(r"\s+", "", "".join(texts[2:]))
    for docname, title in _html_titles(make_pdf).items():
        assert re.sub(r"\s+", "", title)[:30] in body, (docname, title)


def test_equation_numbers_and_no_raw_tex(texts):
    text = "\n".join(texts)
    for number in ("3.110", "3.145", "3.178", "4.1", "4.33a", "4.76"):
        assert f"({number})" in text, number
    for raw in ("\\frac", "$$", "\\begin{", "\\tag{", "\\left(", "\\mathrm"):
        assert raw not in text, raw


def test_figures_are_present(reader):
    from pypdf.generic import DictionaryObject

    n_html_images = sum(len(re.findall(r"<img\b", p.read_text("utf-8")))
                        for p in HTML.rglob("*.html") if "_static" not in p.parts)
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


def test_outline_and_page_numbers(make_pdf, reader, texts):
    top = [item for item in reader.outline if not isinstance(item, list)]
    titles = [str(item.title) for item in top]
    assert "Contents" in titles
    assert any("Chapter 3" in t for t in titles) and any("Chapter 4" in t for t in titles)
    nested = sum(isinstance(item, list) for item in reader.outline)
    assert nested >= 3
    # running foot: the page number of the PDF page
    for k in (5, len(texts) // 2, len(texts) - 1):
        assert re.search(rf"(^|\s){k + 1}\s*$", texts[k].strip()), (k, texts[k][-80:])


def test_code_is_wrapped_not_clipped(reader):
    # A line of code wider than the column would run past the right margin: every text
    # fragment starts inside the page box.
    page_width = float(reader.pages[0].mediabox.width)
    overflow = []

    def visitor(text, cm, tm, font, size):
        x = cm[4] + tm[4] * cm[0]
        if text.strip() and x > page_width:
            overflow.append(text)

    for page in list(reader.pages)[::7]:
        page.extract_text(visitor_text=visitor)
    assert not overflow, overflow[:5]
