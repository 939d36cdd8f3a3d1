"""The book as two printable PDFs in ``_build/pdf/`` (``make pdf``).

* ``wecode-student.pdf``: the student edition (``make student-book``, ``_build/student-html``):
  the chapters, Nomenclature, Validation and limits and Errata (each page's references at its
  end), the exercises without solutions;
* ``wecode-instructor.pdf``: the same pages of the full book (``make book``, ``_build/html``),
  with every solution worked.

The API reference, the Equation index and the test listings (:data:`HTML_ONLY`) stay in the
HTML book.  Each page of an edition is printed by headless Chromium (the Debian ``chromium``
with ``chromedriver``, as for the browser test), so the math and the figures are the HTML
book's own.  For each page, in the order of ``_toc.yml``:

1. load it from ``file://``, wait for the math and the images;
2. open every fold (:data:`OPEN_FOLDS`: the solver explanations, the checks, and in the
   instructor's edition the solutions; the student edition has none), lay the page out for
   print at the width of the printed column (A4), with the print rules below (no navigation,
   code wrapped instead of scrolled, figures kept whole), display equations wider than the
   column scaled down to fit;
3. print it with ``Page.printToPDF`` and Chromium's outline of its headings.

pypdf then joins the pages behind a title page with a table of contents (page numbers), adds
page numbers and running titles to every page, a PDF outline (parts, chapters, sections and
each page's headings, each once), turns links between the printed pages into links inside the
PDF, links a classroom notebook to its copy shipped beside the PDF (``_build/pdf/notebooks/``;
the student edition's copies without the cells tagged ``solution``), drops every other link
into the build (a page left out, a figure's image file), and compresses the content streams.

Run ``python -m tools.make_pdf [--edition student|instructor ...] [--out-dir _build/pdf]``.
"""
from __future__ import annotations

import argparse
import base64
import dataclasses
import datetime
import functools
import html
import io
import json
import os
import pathlib
import re
import shutil
import sys
import tempfile
import time
import urllib.parse

ROOT = pathlib.Path(__file__).resolve().parents[1]
OUT_DIR = ROOT / "_build" / "pdf"


@dataclasses.dataclass(frozen=True)
class Edition:
    name: str
    html: pathlib.Path      # the HTML build it prints
    filename: str           # in the output folder
    subtitle: str           # on its title page
    max_pages: int          # what the edition may take, checked by tests/test_pdf.py
    leave_out: tuple = ()   # pages of the book it does not print, besides HTML_ONLY


#: The two printed editions: the student's (no solutions) and the instructor's.
EDITIONS = {
    "student": Edition("student", ROOT / "_build" / "student-html", "wecode-student.pdf",
                       "Student edition: the exercises without their solutions", 250,
                       ("book/reference/instructors_guide",)),
    "instructor": Edition("instructor", ROOT / "_build" / "html", "wecode-instructor.pdf",
                          "Instructor's edition: every exercise with its worked solution", 300),
}

#: Pages of the HTML book that are not printed: the API reference, the Equation index and the
#: test listings (long listings for the screen, searched rather than read).  A docname, or a
#: folder ending in "/".
HTML_ONLY = ("book/api/", "book/equation_index", "book/reference/test_sources")

#: A notebook cell with this tag is a worked solution (the student edition links no notebook
#: that has one).
SOLUTION_TAG = "solution"

# A4 with 14 mm side margins: the printed column is 182 mm = 688 CSS px wide.
PAPER_MM = (210.0, 297.0)
MARGIN_MM = {"top": 14.0, "bottom": 18.0, "left": 14.0, "right": 14.0}
COLUMN_PX = round((PAPER_MM[0] - MARGIN_MM["left"] - MARGIN_MM["right"]) / 25.4 * 96)

PRINT_CSS = """
@page { size: A4; }
/* No animation: a fold opened for print must not be caught half faded in. */
*, *::before, *::after { animation: none !important; transition: none !important; }
html, body { background: white !important; }
body { font-size: 10.5pt !important; }
.bd-header, .bd-header-article, .header-article, .bd-sidebar-primary, .bd-sidebar-secondary,
.bd-footer, .bd-footer-article, .bd-footer-content, .prev-next-area, .prev-next-footer,
.article-header-buttons, .headerlink, .copybtn, #pst-back-to-top, .search-button,
.theme-switch-button, .skip-link, #pst-skip-link, .sidebar-toggle, .bd-search,
.pst-async-banner-revealer, .bd-header-announcement, nav.bd-links, .onlyprint-hidden
  { display: none !important; }
.bd-container, .bd-container__inner, .bd-page-width, .bd-main, .bd-content,
.bd-article-container, .bd-article { max-width: none !important; width: 100% !important;
  margin: 0 !important; padding: 0 !important; display: block !important; }
pre, pre code, .highlight pre, div.cell_output pre, .output pre {
  white-space: pre-wrap !important; overflow-wrap: anywhere !important;
  word-break: break-word !important; overflow: visible !important; max-height: none !important;
  font-size: 8.5pt !important; }
div.highlight, div.cell, div.cell_input, div.cell_output { overflow: visible !important; }
/* A code cell or its output starts on a new page rather than leave an empty box behind
   (one longer than a page still breaks). */
div.cell_input, div.cell_output { break-inside: avoid; page-break-inside: avoid; }
img, svg, figure, .figure, div.cell_output img { max-width: 100% !important; height: auto;
  break-inside: avoid; page-break-inside: avoid; }
figure, .figure, table, dl.py, .admonition, div.math-wrapper, mjx-container[display="true"],
.katex-display { break-inside: avoid; page-break-inside: avoid; }
h1, h2, h3, h4, dt { break-after: avoid; page-break-after: avoid; }
mjx-container[display="true"], .katex-display { overflow: visible !important;
  max-width: 100% !important; }
.table-wrapper, .pst-scrollable-table-container { overflow: visible !important; }
table { font-size: 8.5pt !important; max-width: 100% !important; }
table td, table th { overflow-wrap: anywhere; }
a { color: #1a4f8b !important; text-decoration: none !important; }
/* Folds print open (OPEN_FOLDS): their title stays, as a heading, without the controls. */
details > summary { list-style: none !important; cursor: auto !important; }
details > summary::-webkit-details-marker, details > summary::marker { display: none !important; }
details > summary .sd-summary-state-marker, details > summary .expanded,
details > summary svg, details > summary i, button.toggle-button, .toggle-button-hidden
  { display: none !important; }
details > summary .collapsed { display: block !important; }
.toggle-hidden { visibility: visible !important; opacity: 1 !important; height: auto !important; }
"""

# Every fold of the page opens for print, the same way throughout: the <details> of the
# solver explanations (sphinx-design dropdowns) and of the hidden code cells ("How this is
# checked"), and the toggled admonitions (the solutions, where the edition has them).
OPEN_FOLDS = """
const main = document.querySelector('main') || document.body;
let n = 0;
main.querySelectorAll('details').forEach(d => { if (!d.open) { d.open = true; n += 1; } });
main.querySelectorAll('.toggle-hidden').forEach(e => { e.classList.remove('toggle-hidden'); n += 1; });
return n;
"""

# After the math: shrink display equations (MathJax's, KaTeX's) and wide tables that are wider
# than the column.
# The zoom that book/_static/wecode.js applies when the page turns to print media is undone
# first, so that the result is the same whether the page was loaded for print or turned to it.
FIT_WIDE = """
let n = 0;
const displays = 'mjx-container[display="true"], .katex-display';
document.querySelectorAll(displays).forEach(c => { c.style.zoom = ''; });
for (const el of document.querySelectorAll(displays + ', table')) {
  const avail = (el.parentElement || el).clientWidth;
  const need = el.scrollWidth;
  if (avail > 0 && need > avail + 1) {
    const fs = parseFloat(getComputedStyle(el).fontSize);
    el.style.fontSize = (fs * avail / need * 0.98) + 'px';
    n += 1;
  }
}
return n;
"""

WAIT_READY = """
const done = arguments[arguments.length - 1];
const images = () => Promise.all(Array.from(document.images).map(img =>
  img.complete ? Promise.resolve() : new Promise(r => { img.onload = r; img.onerror = r; })));
const math = () => new Promise(resolve => {
  let k = 0;
  const poll = () => {
    const maths = Array.from(document.querySelectorAll('.math'));
    if (window.MathJax && MathJax.startup && MathJax.startup.promise) {
      MathJax.startup.promise.then(() => resolve('mathjax'), e => resolve('error: ' + e));
    } else if (maths.length && maths.every(m => m.querySelector('.katex, math'))) {
      resolve('prerendered');
    } else if (!maths.length || ++k > 400) {
      resolve(document.querySelector('.math') ? 'mathjax did not load' : 'none');
    } else { setTimeout(poll, 25); }
  };
  poll();
});
Promise.all([math(), images(), document.fonts ? document.fonts.ready : null])
  .then(r => done(r[0]), e => done('error: ' + e));
"""

# The text of a heading as a reader would say it: the math as its MathML text (MathJax's
# assistive MathML, KaTeX's MathML without the TeX annotation), once, without the "#" link.
INSPECT = """
const main = document.querySelector('main') || document.body;
const textOf = el => {
  const c = el.cloneNode(true);
  c.querySelectorAll('.headerlink, annotation').forEach(e => e.remove());
  c.querySelectorAll('mjx-container').forEach(m => {
    const mml = m.querySelector('mjx-assistive-mml');
    m.replaceWith(document.createTextNode(mml ? mml.textContent : ''));
  });
  c.querySelectorAll('.katex').forEach(k => {
    const mml = k.querySelector('.katex-mathml');
    k.replaceWith(document.createTextNode(mml ? mml.textContent : k.textContent));
  });
  return c.textContent.replace(/[#¶]/g, '').replace(/\\s+/g, ' ').trim();
};
const h1 = main.querySelector('h1');
const headings = Array.from(main.querySelectorAll('h1, h2, h3, h4, h5, h6'))
  .filter(h => h.getClientRects().length).map(textOf);
return {title: h1 ? textOf(h1) : document.title, headings: headings,
        raw_tex: Array.from(document.querySelectorAll('.math'))
                   .filter(e => !e.querySelector('mjx-container, .katex')).length};
"""


@dataclasses.dataclass
class Page:
    docname: str
    level: int          # 0 root, 1 chapter, 2 section
    part: str           # caption of the part ("" for the root)
    title: str = ""
    pdf: bytes = b""
    n_pages: int = 0
    start: int = 0      # index of its first page in the final PDF
    headings: list = dataclasses.field(default_factory=list)   # as printed, math included


def is_html_only(docname: str) -> bool:
    """Whether a page stays in the HTML book (:data:`HTML_ONLY`)."""
    return any(docname.startswith(p) if p.endswith("/") else docname == p for p in HTML_ONLY)


def edition_pages(root: pathlib.Path = ROOT, edition: str | None = None) -> list[Page]:
    """The pages that are printed, in the order of ``_toc.yml``: all but :data:`HTML_ONLY`
    (and, for the student edition, the Instructor's guide)."""
    leave_out = EDITIONS[edition].leave_out if edition else ()
    return [p for p in toc_pages(root)
            if not is_html_only(p.docname) and p.docname not in leave_out]


def toc_pages(root: pathlib.Path = ROOT) -> list[Page]:
    """The book's pages in the order of ``_toc.yml``."""
    import yaml

    toc = yaml.safe_load((root / "_toc.yml").read_text("utf-8"))
    pages = [Page(toc["root"], 0, "")]

    def walk(entries, level, part):
        for e in entries or []:
            if "file" in e:
                pages.append(Page(e["file"], level, part))
            walk(e.get("sections"), level + 1, part)

    for part in toc.get("parts", []):
        walk(part.get("chapters"), 1, part.get("caption", ""))
    return pages


@functools.lru_cache(maxsize=None)
def _test_helpers():
    """``tests/helpers.py``: how the browser test finds and starts Chrome."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("wecode_test_helpers",
                                                  ROOT / "tests" / "helpers.py")
    helpers = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(helpers)
    return helpers


def find_chromium() -> tuple[str, str]:
    """The browser and ChromeDriver the browser test uses (``tests/helpers.find_chrome``)."""
    helpers = _test_helpers()
    browser, driver = helpers.find_chrome()
    if not (browser and driver):
        raise SystemExit(f"make_pdf: {helpers.CHROME_MISSING}")
    return browser, driver


def _cdp(driver, cmd, **params):
    return driver.execute_cdp_cmd(cmd, params)


def emulate_print(driver) -> None:
    """Lay the page in ``driver`` out as printed: print media at the width of the column."""
    _cdp(driver, "Emulation.setEmulatedMedia", media="print")
    _cdp(driver, "Emulation.setDeviceMetricsOverride", width=COLUMN_PX, height=1200,
         deviceScaleFactor=1, mobile=False)
    _cdp(driver, "Emulation.setScrollbarsHidden", hidden=True)


def print_loaded(driver, *, css: str = PRINT_CSS, outline: bool = True,
                 margins: dict | None = None) -> tuple[bytes, dict]:
    """Print the page that ``driver`` has loaded (MathJax done): its PDF and what was seen.

    Used by :meth:`Printer.print_url` and by the browser test, which prints the pages it has
    loaded for its own checks.
    """
    emulate_print(driver)
    driver.execute_script("const s = document.createElement('style'); s.textContent = "
                          "arguments[0]; document.head.appendChild(s);", css)
    opened = driver.execute_script(OPEN_FOLDS) if css else 0
    info = driver.execute_script(INSPECT)
    info["opened"] = opened
    info["fitted"] = driver.execute_script(FIT_WIDE)
    m = MARGIN_MM if margins is None else margins
    result = _cdp(driver, "Page.printToPDF", printBackground=True, preferCSSPageSize=False,
                  paperWidth=PAPER_MM[0] / 25.4, paperHeight=PAPER_MM[1] / 25.4,
                  marginTop=m["top"] / 25.4, marginBottom=m["bottom"] / 25.4,
                  marginLeft=m["left"] / 25.4, marginRight=m["right"] / 25.4,
                  displayHeaderFooter=False, generateDocumentOutline=outline,
                  generateTaggedPDF=outline)
    return base64.b64decode(result["data"]), info


def record_page(page: Page, pdf: bytes, info: dict, problems: list[str]) -> None:
    """Keep a printed page's PDF, title and page count; note what went wrong in ``problems``."""
    page.pdf, page.title, page.n_pages = pdf, info["title"], _count(pdf)
    page.headings = list(info.get("headings", []))
    if info.get("mathjax") not in ("mathjax", "prerendered", "none") or info["raw_tex"]:
        problems.append(f"{page.docname}: math {info.get('mathjax')}, {info['raw_tex']} raw")


class Printer:
    """One headless Chromium that prints pages of the book to PDF (or a driver lent to it)."""

    def __init__(self, driver=None):
        self.profile = None
        if driver is not None:
            self.driver = driver
            return
        from selenium import webdriver
        from selenium.webdriver.chrome.service import Service

        browser, driver_path = find_chromium()
        self.profile = tempfile.mkdtemp(prefix="wecode-pdf-")
        opts = webdriver.ChromeOptions()
        opts.binary_location = browser
        for flag in (*_test_helpers().CHROME_FLAGS, f"--user-data-dir={self.profile}",
                     "--hide-scrollbars", f"--window-size={COLUMN_PX},1200"):
            opts.add_argument(flag)
        self.driver = webdriver.Chrome(service=Service(driver_path), options=opts)
        self.driver.set_page_load_timeout(120)
        self.driver.set_script_timeout(120)

    def close(self):
        if self.profile is None:        # a lent driver stays with its owner
            return
        self.driver.quit()
        shutil.rmtree(self.profile, ignore_errors=True)

    def print_url(self, url: str, **kw) -> tuple[bytes, dict]:
        emulate_print(self.driver)
        self.driver.get(url)
        state = self.driver.execute_async_script(WAIT_READY)
        pdf, info = print_loaded(self.driver, **kw)
        info["mathjax"] = state
        return pdf, info

    def print_html(self, text: str, **kw) -> bytes:
        with tempfile.NamedTemporaryFile("w", suffix=".html", delete=False,
                                         encoding="utf-8") as f:
            f.write(text)
        try:
            return self.print_url(pathlib.Path(f.name).as_uri(), css="", outline=False,
                                  **kw)[0]
        finally:
            os.unlink(f.name)


def _count(pdf: bytes) -> int:
    from pypdf import PdfReader

    return len(PdfReader(io.BytesIO(pdf)).pages)


def contents_html(title: str, subtitle: str, pages: list[Page], offset: int,
                  source: str = "make book, _build/html/index.html") -> str:
    rows = []
    last_part = None
    for p in pages:
        if p.part != last_part and p.part:
            rows.append(f'<div class="part">{html.escape(p.part)}</div>')
        last_part = p.part
        number = p.start + 1 + offset
        rows.append(f'<div class="row l{p.level}"><span class="t">{html.escape(p.title)}</span>'
                    f'<span class="dots"></span><span class="n">{number}</span></div>')
    return f"""<!doctype html><html><head><meta charset="utf-8"><style>
body {{ font-family: system-ui, "DejaVu Sans", sans-serif; color: #222; font-size: 10.5pt; }}
.title {{ margin-top: 60mm; font-size: 26pt; font-weight: 600; }}
.subtitle {{ margin-top: 4mm; font-size: 13pt; color: #444; }}
.meta {{ margin-top: 10mm; color: #555; font-size: 10pt; line-height: 1.5; }}
.contents {{ break-before: page; }}
h2 {{ font-size: 16pt; margin: 0 0 6mm; }}
.part {{ font-weight: 600; margin: 5mm 0 1.5mm; font-size: 11pt; }}
.row {{ display: flex; align-items: baseline; margin: 1.2mm 0; }}
.row.l0 {{ font-weight: 600; }}
.row.l2 {{ padding-left: 7mm; color: #333; }}
.t {{ flex: 0 1 auto; }}
.dots {{ flex: 1 1 auto; border-bottom: 1px dotted #999; margin: 0 2mm; }}
.n {{ flex: 0 0 auto; }}
</style></head><body>
<div class="title">{html.escape(title)}</div>
<div class="subtitle">{html.escape(subtitle)}</div>
<div class="meta">Printed from the HTML book on {datetime.date.today().isoformat()}.
The HTML book (<code>{html.escape(source)}</code>) is the same text;
links between its pages are links inside this file.</div>
<div class="contents"><h2>Contents</h2>{''.join(rows)}</div>
</body></html>"""


def overlay_html(labels: list[tuple[str, str]]) -> str:
    """One A4 page per PDF page with its running title and page number at the foot."""
    bottom = MARGIN_MM["bottom"] * 0.45
    side = MARGIN_MM["left"]
    divs = "".join(f'<div class="p"><span class="l">{html.escape(left)}</span>'
                   f'<span class="r">{html.escape(right)}</span></div>' for left, right in labels)
    return f"""<!doctype html><html><head><meta charset="utf-8"><style>
@page {{ size: A4; margin: 0; }}
html, body {{ margin: 0; padding: 0; background: transparent; }}
.p {{ position: relative; width: 210mm; height: 297mm; break-after: page; overflow: hidden;
      font: 8.5pt system-ui, "DejaVu Sans", sans-serif; color: #666; }}
.p:last-child {{ break-after: auto; }}
.l, .r {{ position: absolute; bottom: {bottom}mm; }}
.l {{ left: {side}mm; }}
.r {{ right: {side}mm; }}
</style></head><body>{divs}</body></html>"""


def _squash(text: str) -> str:
    return "".join(text.split())


def _heading_title(title: str, headings: list[str]) -> str:
    """The title of a heading of Chromium's outline, once and with its math.

    Chromium's outline leaves the math out of a title, doubles some titles ("DragDrag") and
    repeats a line of a heading that wraps ("Flapwise bending moment, stress andFlapwise
    bending moment, stress andshear"); the title is the first of the page's ``headings``
    (:data:`INSPECT`, in page order, each used once) that reads the same, or that holds the
    title's characters in order (the math left out), or that reads the same once the
    repeated run is dropped.
    """
    t = title.strip()
    half = len(t) // 2
    if len(t) % 2 == 0 and t[:half] == t[half:]:
        t = t[:half]
    plain = _squash(t)
    for k, full in enumerate(headings):
        if _squash(full) == plain:
            return headings.pop(k)
    for k, full in enumerate(headings):
        rest = _squash(full)
        i = 0
        for ch in rest:
            if i < len(plain) and ch == plain[i]:
                i += 1
        if plain and i == len(plain) and rest[:1] == plain[:1]:
            return headings.pop(k)
    once = re.sub(r"(.{3,}?)\1", r"\1", plain)
    for k, full in enumerate(headings):
        if _squash(full) == once:
            return headings.pop(k)
    return t


def _import_outline(writer, reader, items, offset, parent, headings=None):
    """Copy ``reader``'s outline under ``parent``, shifting its pages by ``offset``; the titles
    are the page's ``headings`` with their math (Chromium's outline leaves math out), and the
    page's own list of contents ("Contents") is left out."""
    headings = [] if headings is None else headings
    current = None
    for item in items:
        if isinstance(item, list):
            if current is not None:
                _import_outline(writer, reader, item, offset, current, headings)
            continue
        if str(item.title).strip() == "Contents":
            current = None
            continue
        try:
            page = reader.get_destination_page_number(item)
        except Exception:  # noqa: BLE001 - a destination pypdf cannot read
            continue
        if page is None or page < 0:
            continue
        current = writer.add_outline_item(
            title=_heading_title(str(item.title).strip(), headings),
            page_number=offset + page, parent=parent)


def _uri_path(uri: str) -> tuple[pathlib.Path, str]:
    parsed = urllib.parse.urlparse(uri)
    return pathlib.Path(urllib.parse.unquote(parsed.path)).resolve(), parsed.fragment


def ship_notebook(source: pathlib.Path, rel: str, notebooks: pathlib.Path,
                  edition: str | None) -> str | None:
    """Copy a notebook the book links (``rel``: its path in the HTML build) beside the PDF.

    Returns its path relative to the PDF's folder, or ``None`` when the student edition links
    a notebook with solution cells (cells tagged ``solution``: the link is then dropped).  The
    HTML build's ``notebooks/student/x.ipynb`` and ``notebooks/instructor/x.ipynb`` keep their
    place under ``notebooks``; any other notebook goes to ``notebooks/x.ipynb``.
    """
    parts = pathlib.PurePosixPath(rel).parts
    target = pathlib.PurePosixPath("notebooks", *(parts[1:] if parts[0] == "notebooks"
                                                  else parts[-1:]))
    if edition == "student":
        cells = json.loads(source.read_text("utf-8")).get("cells", [])
        if any(SOLUTION_TAG in c.get("metadata", {}).get("tags", []) for c in cells):
            return None
    out = notebooks.parent / target
    out.parent.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(source, out)
    return target.as_posix()


def _relink(writer, html_dir: pathlib.Path, starts: dict[str, int],
            notebooks: pathlib.Path | None = None, edition: str | None = None) -> dict:
    """Rewrite the links into the build (``file://``), so that none points at this machine.

    A link to a printed page becomes a link to that page inside the PDF; a link to a notebook
    becomes a relative link to its copy in ``notebooks`` (:func:`ship_notebook`; without
    ``notebooks`` it is dropped); any other ``file:`` link (a page that is not printed, an
    image, anything outside the build) is dropped, its text left as it is.  Returns the
    counts of each.
    """
    from pypdf.generic import ArrayObject, DictionaryObject, NameObject, NumberObject, TextStringObject

    counts = {"pages": 0, "notebooks": 0, "dropped": 0}
    base = html_dir.resolve()
    shipped: dict[pathlib.Path, str | None] = {}
    for page in writer.pages:
        annots = page.get("/Annots")
        if not annots:
            continue
        keep = ArrayObject()
        for ref in annots:
            a = ref.get_object()
            action = a.get("/A")
            uri = str(action.get_object().get("/URI", "")) if action is not None else ""
            if not uri.startswith("file:"):
                keep.append(ref)
                continue
            path, _ = _uri_path(uri)
            try:
                rel = path.relative_to(base).as_posix()
            except ValueError:
                rel = None
            if rel is not None and rel.endswith(".html") and rel[:-5] in starts:
                target = writer.pages[starts[rel[:-5]]].indirect_reference
                a[NameObject("/A")] = DictionaryObject({
                    NameObject("/S"): NameObject("/GoTo"),
                    NameObject("/D"): ArrayObject([target, NameObject("/XYZ"), NumberObject(0),
                                                   NumberObject(842), NumberObject(0)])})
                counts["pages"] += 1
                keep.append(ref)
                continue
            if rel is not None and rel.endswith(".ipynb") and notebooks is not None:
                if path not in shipped:
                    shipped[path] = ship_notebook(path, rel, notebooks, edition)
                if shipped[path] is not None:
                    a[NameObject("/A")] = DictionaryObject({
                        NameObject("/S"): NameObject("/URI"),
                        NameObject("/URI"): TextStringObject(shipped[path])})
                    counts["notebooks"] += 1
                    keep.append(ref)
                    continue
            counts["dropped"] += 1
        page[NameObject("/Annots")] = keep
    return counts


def build(html_dir: pathlib.Path = ROOT / "_build" / "html",
          output: pathlib.Path = OUT_DIR / EDITIONS["instructor"].filename,
          pages: list[Page] | None = None, quiet: bool = False,
          edition: str = "instructor", printer: Printer | None = None) -> dict:
    """Print one edition of the built HTML book to one PDF; return a summary (pages, size,
    time, links, problems).  ``pages`` defaults to :func:`edition_pages`."""
    t0 = time.perf_counter()
    html_dir = pathlib.Path(html_dir)
    if not (html_dir / "index.html").exists():
        raise SystemExit(f"make_pdf: no built book in {html_dir} (run `make book` and "
                         f"`make student-book` first)")
    pages = edition_pages(edition=edition) if pages is None else pages
    own = printer is None
    printer = Printer() if own else printer
    problems: list[str] = []
    try:
        for p in pages:
            path = html_dir / f"{p.docname}.html"
            if not path.exists():
                raise SystemExit(f"make_pdf: {path} is missing; rebuild the book")
            record_page(p, *printer.print_url(path.resolve().as_uri()), problems)
            if not quiet:
                print(f"  {p.n_pages:3d} pages  {p.docname}", flush=True)
        summary = assemble(printer, pages, output, html_dir, edition=edition,
                           notebooks=pathlib.Path(output).parent / "notebooks")
    finally:
        if own:
            printer.close()
    summary.update(seconds=time.perf_counter() - t0, problems=problems)
    return summary


def assemble(printer: Printer, pages: list[Page], output: pathlib.Path,
             html_dir: pathlib.Path = ROOT / "_build" / "html", *,
             edition: str | None = None, notebooks: pathlib.Path | None = None) -> dict:
    """Join printed pages (:func:`record_page`) behind a contents page into one PDF at ``output``.

    ``printer`` prints the contents and the running feet; ``edition`` (a key of
    :data:`EDITIONS`) names the edition on the title page; ``notebooks`` is where the
    notebooks the pages link are shipped (:func:`_relink`).  Returns a summary: the output,
    its pages, the HTML pages, its size and the links rewritten.
    """
    import yaml
    from pypdf import PdfReader, PdfWriter

    from wecode import __version__

    config = yaml.safe_load((ROOT / "_config.yml").read_text("utf-8"))
    start = 0
    for p in pages:
        p.start, start = start, start + p.n_pages
    title = config.get("title", "wecode")
    subtitle = (f"A companion to Wind Energy Explained (2nd ed.), Sections 3.10-3.14 and "
                f"Chapter 4 · wecode {__version__}")
    source = "make book, _build/html/index.html"
    if edition in EDITIONS:
        subtitle += f". {EDITIONS[edition].subtitle}."
        if edition == "student":
            source = "make student-book, _build/student-html/index.html"
    front = printer.print_html(contents_html(title, subtitle, pages, 0, source))
    n_front = _count(front)
    front = printer.print_html(contents_html(title, subtitle, pages, n_front, source))
    assert _count(front) == n_front
    labels = [("", "")] * n_front
    for p in pages:
        labels += [(f"{title.split(':')[0]} · {p.title}", f"{p.start + n_front + k + 1}")
                   for k in range(p.n_pages)]
    overlay = PdfReader(io.BytesIO(printer.print_html(
        overlay_html(labels), margins={k: 0.0 for k in MARGIN_MM})))

    writer = PdfWriter()
    writer.append(PdfReader(io.BytesIO(front)), import_outline=False)
    writer.add_outline_item(title="Contents", page_number=min(1, n_front - 1))
    parents: dict[str, object] = {}
    chapter = None
    starts = {}
    for p in pages:
        reader = PdfReader(io.BytesIO(p.pdf))
        offset = len(writer.pages)
        writer.append(reader, import_outline=False)
        starts[p.docname] = offset
        if p.level <= 1:
            parent = None
            if p.part:
                if p.part not in parents:
                    parents[p.part] = writer.add_outline_item(title=p.part,
                                                              page_number=offset)
                parent = parents[p.part]
            item = writer.add_outline_item(title=p.title, page_number=offset,
                                           parent=parent)
            chapter = item
        else:
            item = writer.add_outline_item(title=p.title, page_number=offset,
                                           parent=chapter)
        outline = reader.outline
        # Chromium's outline: the page's h1 first, its sections below it.
        if len(outline) >= 1 and not isinstance(outline[0], list):
            inner = outline[1] if len(outline) > 1 and isinstance(outline[1], list) else []
            _import_outline(writer, reader, inner, offset, item, list(p.headings[1:]))
    for k, page in enumerate(writer.pages):
        if k >= n_front:
            page.merge_page(overlay.pages[k])
    links = _relink(writer, html_dir, starts, notebooks, edition)
    writer.page_mode = "/UseOutlines"
    writer.add_metadata({"/Title": title + (f" ({edition} edition)" if edition else ""),
                         "/Author": config.get("author", ""),
                         "/Subject": "Wind Energy Explained, Sections 3.10-3.14 and Chapter 4"})
    for page in writer.pages:
        page.compress_content_streams()
    if hasattr(writer, "compress_identical_objects"):   # pypdf >= 4.3; by default it merges
        writer.compress_identical_objects()             # duplicates and drops orphans
    output = pathlib.Path(output)
    output.parent.mkdir(parents=True, exist_ok=True)
    with open(output, "wb") as f:
        writer.write(f)
    summary = {"output": str(output), "pages": len(writer.pages), "html_pages": len(pages),
               "bytes": output.stat().st_size, "links": links["pages"],
               "notebook_links": links["notebooks"], "dropped_links": links["dropped"],
               "edition": edition}
    return summary


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="make_pdf", description=__doc__.split("\n\n")[0])
    ap.add_argument("--edition", action="append", choices=sorted(EDITIONS),
                    help="an edition to print (repeat for both; default: both)")
    ap.add_argument("--out-dir", default=str(OUT_DIR))
    ap.add_argument("--quiet", action="store_true")
    args = ap.parse_args(argv)
    out_dir = pathlib.Path(args.out_dir)
    shutil.rmtree(out_dir / "notebooks", ignore_errors=True)
    status = 0
    printer = Printer()
    try:
        for name in args.edition or ["student", "instructor"]:
            e = EDITIONS[name]
            s = build(e.html, out_dir / e.filename, quiet=args.quiet, edition=name,
                      printer=printer)
            print(f"{s['output']}: {s['pages']} pages from {s['html_pages']} HTML pages, "
                  f"{s['bytes'] / 1e6:.1f} MB, {s['links']} internal links, "
                  f"{s['notebook_links']} notebook links, {s['dropped_links']} links dropped, "
                  f"{s['seconds']:.0f} s")
            for p in s["problems"]:
                print(f"make_pdf: {p}", file=sys.stderr)
            status = status or bool(s["problems"])
    finally:
        printer.close()
    return int(status)


if __name__ == "__main__":
    sys.exit(main())
