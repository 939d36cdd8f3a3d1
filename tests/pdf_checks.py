"""Checks of a PDF printed from the built book by ``tools/make_pdf.py``.

Used by ``tests/test_pdf.py``, on the two editions of ``make pdf`` (the student's and the
instructor's) and on the sample of pages it prints itself in ``make test``.  Each check takes a :class:`Printed`: the file, the printed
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

#: Long listings of the HTML book (not printed).
LISTINGS = {f"book/api/{topic}" for topic in ("hawt", "vawt", "mechanics", "vibrations", "beams",
                                              "hinge_spring", "figures", "derivations")} | {
    "book/equation_index", "book/reference/test_sources"}


#: Text that a TeX renderer (MathJax, KaTeX) prints instead of an equation it cannot typeset.
RENDERER_ERRORS = ("\\tag not allowed", "katex-error", "KaTeX parse error", "ParseError:",
                   "Undefined control sequence", "Math input error", "Misplaced &",
                   "Missing open brace", "Missing close brace", "Extra close brace",
                   "Double subscripts", "Double superscripts", "Unknown environment")


@dataclasses.dataclass
class Printed:
    path: pathlib.Path
    pages: list              # make_pdf.Page, in print order
    summary: dict | None     # make_pdf.assemble()'s summary and the printing problems, or None
    html: pathlib.Path = HTML    # the HTML build that was printed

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


def _html(page, html: pathlib.Path = HTML) -> str:
    return (html / f"{page.docname}.html").read_text("utf-8")


def html_titles(pages, html: pathlib.Path = HTML) -> dict[str, str]:
    titles = {}
    for p in pages:
        m = re.search(r"<h1[^>]*>(.*?)</h1>", _html(p, html), re.S)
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
    for docname, title in html_titles(pdf.pages, pdf.html).items():
        assert re.sub(r"\s+", "", title)[:30] in squashed, (docname, title)


def every_page_is_in_the_text(pdf: Printed) -> None:
    body = re.sub(r"\s+", "", "".join(pdf.texts[2:]))
    for docname, title in html_titles(pdf.pages, pdf.html).items():
        assert re.sub(r"\s+", "", title)[:30] in body, (docname, title)


def equation_numbers_and_no_raw_tex(pdf: Printed, numbers=()) -> None:
    text = "\n".join(pdf.texts)
    for number in numbers:
        assert f"({number})" in text, number
    for raw in ("\\frac", "$$", "\\begin{", "\\tag{", "\\left(", "\\mathrm"):
        assert raw not in text, raw


def figures_are_present(pdf: Printed, at_least: int = 1) -> None:
    from pypdf.generic import DictionaryObject

    n_html_images = sum(len(re.findall(r"<img\b", _html(p, pdf.html))) for p in pdf.pages)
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


# --- The two editions of `make pdf` (tests/test_pdf.py) ----------------------------------------

def no_renderer_errors(pdf: Printed) -> None:
    """No page shows the error text of a TeX renderer instead of an equation."""
    found = [(k + 1, err) for k, text in enumerate(pdf.texts) for err in RENDERER_ERRORS
             if err in text]
    assert not found, f"renderer errors printed (page, text): {found[:10]} of {len(found)}"


def size_and_pages(pdf: Printed, max_pages: int, max_bytes: float = 15e6) -> None:
    size = pdf.path.stat().st_size
    assert size <= max_bytes, f"{pdf.path.name}: {size / 1e6:.1f} MB > {max_bytes / 1e6:.0f} MB"
    assert len(pdf.texts) <= max_pages, f"{pdf.path.name}: {len(pdf.texts)} > {max_pages} pages"
    # the content streams are compressed
    raw = [k for k, page in enumerate(pdf.reader.pages[:50])
           if _uncompressed(page.get("/Contents"))]
    assert not raw, f"uncompressed content streams on pages {raw[:10]}"


def _uncompressed(contents) -> bool:
    if contents is None:
        return False
    contents = contents.get_object()
    streams = contents if isinstance(contents, list) else [contents]
    return any("/Filter" not in s.get_object() for s in streams)


def _outline_titles(items, depth=0):
    """(depth, title, titles of its siblings) for every item of a pypdf outline."""
    siblings = [str(i.title) for i in items if not isinstance(i, list)]
    for item in items:
        if isinstance(item, list):
            yield from _outline_titles(item, depth + 1)
        else:
            yield depth, str(item.title), siblings


def title_problem(title: str, siblings: list[str] = ()) -> str | None:
    """What is wrong with an outline title, or None: empty, doubled ("AB" with A == B), a run
    of it said twice in a row ("stress andFlapwise ... stress andshear", "(Chapter 4)(Chapter
    4)"), twice among its siblings, or with its math left out (a gap where an equation was)."""
    t = title.strip()
    half = len(t) // 2
    if not t:
        return "empty"
    if len(t) % 2 == 0 and t[:half] == t[half:]:
        return "doubled"
    if re.search(r"(\S.{4,}?)\1", t):
        return "a run repeated"
    if list(siblings).count(title) > 1:
        return "repeated"
    if "  " in title or re.search(r"(\s(and|for|of|the|to|with)|[(:–-])$", t):
        return "math left out"
    return None


def outline_titles_once(pdf: Printed) -> None:
    """Every outline title says its heading once (:func:`title_problem`)."""
    bad = [(why, depth, title) for depth, title, siblings in _outline_titles(pdf.reader.outline)
           if (why := title_problem(title, siblings))]
    assert not bad, bad[:10]


def no_link_to_the_build_machine(pdf: Printed, notebooks: int = 1) -> None:
    """No ``file:`` link and no path of this checkout; every relative link (a notebook) goes to
    a file shipped beside the PDF, and there are at least ``notebooks`` of them."""
    relative, bad = [], []
    for k, page in enumerate(pdf.reader.pages):
        for ref in page.get("/Annots") or []:
            action = ref.get_object().get("/A")
            uri = str(action.get_object().get("/URI", "")) if action is not None else ""
            if not uri:
                continue
            if uri.startswith("file:") or str(ROOT) in uri:
                bad.append((k + 1, uri))
            elif "://" not in uri and not uri.startswith("mailto:"):
                relative.append(uri)
                if not (pdf.path.parent / uri).is_file():
                    bad.append((k + 1, f"{uri}: not shipped beside the PDF"))
    assert not bad, bad[:10]
    assert len(relative) >= notebooks, relative
    text = "\n".join(pdf.texts)
    assert "file://" not in text and str(ROOT) not in text


def shipped_notebooks(pdf: Printed) -> list[pathlib.Path]:
    """The notebooks the PDF links (relative links), as files."""
    out = []
    for page in pdf.reader.pages:
        for ref in page.get("/Annots") or []:
            action = ref.get_object().get("/A")
            uri = str(action.get_object().get("/URI", "")) if action is not None else ""
            if uri.endswith(".ipynb") and "://" not in uri:
                out.append(pdf.path.parent / uri)
    return sorted(set(out))


@functools.lru_cache(maxsize=None)
def _soup(path: pathlib.Path):
    from bs4 import BeautifulSoup

    return BeautifulSoup(path.read_text("utf-8"), "html.parser")


def _squash(text: str) -> str:
    return re.sub(r"\s+", "", unicodedata.normalize("NFKC", text))


def _plain_piece(el, minimum: int = 20) -> str | None:
    """The longest run of plain text (no math, no inline code) of ``el``, squashed."""
    import copy

    el = copy.copy(el)
    for m in el.select(".math, mjx-container, .katex, code, sup, sub, a"):
        m.replace_with("\x00")
    pieces = [_squash(t) for t in re.split(r"[\x00\n]", el.get_text())]
    best = max(pieces, key=len, default="")
    return best if len(best) >= minimum else None


def _code_piece(el, minimum: int = 20) -> str | None:
    """The first code line of ``el`` long enough to be its own, squashed."""
    for pre in el.select("div.cell_input pre"):
        for line in pre.get_text().splitlines():
            if len(_squash(line)) >= minimum:
                return _squash(line)
    return None


def _pieces(pdf: Printed, html: pathlib.Path, selector: str):
    """(docname, id, pieces) for each element matched by ``selector`` on the printed pages of
    ``html``: a code line and the plain text of each of its paragraphs."""
    for p in pdf.pages:
        main = _soup(html / f"{p.docname}.html").find("main")
        for el in main.select(selector) if main else []:
            pieces = [_code_piece(el)] + [_plain_piece(para) for para in el.select("p")]
            yield p.docname, el.get("id") or el.get("class"), [x for x in pieces if x]


def solutions(pdf: Printed, present: bool, full_html: pathlib.Path = HTML,
              minimum: int = 30) -> int:
    """The worked solutions of the full book (``full_html``) are all printed (``present``),
    their code and prose, or none of them is (the student edition).  Returns their number."""
    body = _squash("".join(pdf.texts))
    n, wrong = 0, []
    for docname, label, pieces in _pieces(pdf, full_html, "div.solution"):
        n += 1
        assert pieces, (docname, label)
        # a solution's prose may repeat a sentence of the page: count it gone only if most is
        found = [x in body for x in pieces]
        if present and not all(found):
            wrong.append((docname, label, [x for x, f in zip(pieces, found) if not f][:2]))
        if not present and sum(found) > len(found) // 2:
            wrong.append((docname, label, [x for x, f in zip(pieces, found) if f][:2]))
    assert n >= minimum, n
    assert not wrong, (f"solutions {'missing' if present else 'printed'}", wrong[:5])
    assert ("Solution to" in "".join(pdf.texts)) == present
    return n


def exercises(pdf: Printed, minimum: int = 30) -> int:
    """Every exercise of the printed pages is printed."""
    body = _squash("".join(pdf.texts))
    n, missing = 0, []
    for docname, label, pieces in _pieces(pdf, pdf.html, "div.exercise"):
        n += 1
        if not pieces or not all(x in body for x in pieces):
            missing.append((docname, label))
    assert n >= minimum, n
    assert not missing, missing[:5]
    return n


def folds_printed_open(pdf: Printed, minimum: int = 10) -> int:
    """Every fold of the printed pages other than a solution (the solver explanations, the
    hidden checks) prints open: its content is in the PDF.  Returns their number."""
    body = _squash("".join(pdf.texts))
    n, closed = 0, []
    for docname, label, pieces in _pieces(pdf, pdf.html, "details.sd-dropdown, details.hide"):
        n += 1
        if not pieces or not all(x in body for x in pieces):
            closed.append((docname, label, pieces[:2]))
    assert n >= minimum, n
    assert not closed, closed[:5]
    return n
