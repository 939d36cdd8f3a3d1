"""Checks of a PDF printed from the built book by ``book/make_pdf.py``.

Used by ``tests/test_book_browser.py``, which prints the pages it loads for its own checks and
joins them into two PDFs (the chapters, the reference part), and by ``tests/test_pdf.py`` on the
whole-book PDF of ``make pdf``.  Each check takes a :class:`Printed`: the file, the printed
HTML pages (``make_pdf.Page``) and what printing reported (``None`` when the PDF was printed
elsewhere, by ``make pdf``).

Text and its position on the page are read with pypdfium2 (fast), the outline and the images
with pypdf.
"""
from __future__ import annotations

import dataclasses
import functools
import pathlib
import re
import unicodedata

ROOT = pathlib.Path(__file__).resolve().parents[1]
HTML = ROOT / "_build" / "html"

#: Pages that ``make test`` does not print (``make pdf`` prints them): long listings whose print
#: is the same code path as the pages kept (book/api/index, loads and package are kept).  They
#: are about 380 of the whole book's 530 printed pages.
LISTINGS = {f"book/api/{topic}" for topic in ("hawt", "vawt", "mechanics", "vibrations", "beams",
                                              "hinge_spring", "figures", "derivations")} | {
    "book/equation_index", "book/reference/test_sources"}


@dataclasses.dataclass
class Printed:
    path: pathlib.Path
    pages: list              # make_pdf.Page, in print order
    summary: dict | None     # make_pdf.assemble()'s summary and the printing problems, or None

    @functools.cached_property
    def texts(self) -> list[str]:
        import pypdfium2

        doc = pypdfium2.PdfDocument(str(self.path))
        try:
            # NFKC folds the typographic ligatures Chromium's fonts print ("ﬁ" -> "fi")
            return [unicodedata.normalize("NFKC", page.get_textpage().get_text_bounded())
                    for page in doc]
        finally:
            doc.close()

    @functools.cached_property
    def reader(self):
        from pypdf import PdfReader

        return PdfReader(self.path)


def _html(page) -> str:
    return (HTML / f"{page.docname}.html").read_text("utf-8")


def html_titles(pages) -> dict[str, str]:
    titles = {}
    for p in pages:
        m = re.search(r"<h1[^>]*>(.*?)</h1>", _html(p), re.S)
        titles[p.docname] = re.sub(r"\s+", " ", re.sub(r"<[^>]+>|#|¶", "", m.group(1))).strip()
    return titles


def printing_reported_no_problem(pdf: Printed) -> None:
    assert pdf.summary is not None
    assert pdf.summary["problems"] == [], pdf.summary["problems"]
    assert pdf.summary["links"] > 0


def page_count_and_contents(pdf: Printed) -> None:
    texts = pdf.texts
    assert len(texts) >= len(pdf.pages) + 2          # at least a page each, and the front
    front = "\n".join(texts[:3])
    assert "Contents" in front
    # the contents list each printed page of the HTML book with its page number
    squashed = re.sub(r"\s+", "", front)
    for docname, title in html_titles(pdf.pages).items():
        assert re.sub(r"\s+", "", title)[:30] in squashed, (docname, title)


def every_page_is_in_the_text(pdf: Printed) -> None:
    body = re.sub(r"\s+", "", "".join(pdf.texts[2:]))
    for docname, title in html_titles(pdf.pages).items():
        assert re.sub(r"\s+", "", title)[:30] in body, (docname, title)


def equation_numbers_and_no_raw_tex(pdf: Printed, numbers=()) -> None:
    text = "\n".join(pdf.texts)
    for number in numbers:
        assert f"({number})" in text, number
    for raw in ("\\frac", "$$", "\\begin{", "\\tag{", "\\left(", "\\mathrm"):
        assert raw not in text, raw


def figures_are_present(pdf: Printed, at_least: int = 1) -> None:
    from pypdf.generic import DictionaryObject

    n_html_images = sum(len(re.findall(r"<img\b", _html(p))) for p in pdf.pages)
    drawn = 0
    for page in pdf.reader.pages:
        xobjects = page.get("/Resources", DictionaryObject()).get("/XObject")
        if xobjects is None:
            continue
        for obj in xobjects.get_object().values():
            if obj.get_object().get("/Subtype") in ("/Image", "/Form"):
                drawn += 1
    assert n_html_images >= at_least
    assert drawn >= 0.9 * n_html_images, (drawn, n_html_images)


def outline_and_page_numbers(pdf: Printed, parts=(), nested: int = 1) -> None:
    outline = pdf.reader.outline
    titles = [str(item.title) for item in outline if not isinstance(item, list)]
    assert "Contents" in titles
    for part in parts:
        assert any(part in t for t in titles), (part, titles)
    assert sum(isinstance(item, list) for item in outline) >= nested
    # running foot: the page number of the PDF page
    texts = pdf.texts
    for k in (3, len(texts) // 2, len(texts) - 1):
        assert re.search(rf"(^|\s){k + 1}\s*$", texts[k].strip()), (k, texts[k][-80:])


def code_is_wrapped_not_clipped(pdf: Printed) -> None:
    # A line of code wider than the column would run past the right margin: every piece of
    # text on every page ends inside the page box.
    import pypdfium2

    overflow = []
    doc = pypdfium2.PdfDocument(str(pdf.path))
    try:
        for k, page in enumerate(doc):
            width = page.get_width()
            textpage = page.get_textpage()
            for i in range(textpage.count_rects()):
                left, bottom, right, top = textpage.get_rect(i)
                if right > width + 0.5:
                    overflow.append((k + 1, textpage.get_text_bounded(left, bottom, right, top)))
    finally:
        doc.close()
    assert not overflow, overflow[:5]
