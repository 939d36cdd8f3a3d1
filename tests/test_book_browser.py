"""The built book in a real browser: headless Chromium, offline, every page.

Fails if a page shows raw TeX instead of rendered math, if an image does not load, if an
internal link points at a missing page or anchor, if the page logs an error to the console, if
a display equation is clipped at 1280 px or 390 px, if code is wider than its column, or if a
worked solution is not hidden until opened.  The same page loads also print the book (with
``book/make_pdf.py``, as ``make pdf`` does) in two PDFs, the chapters and the reference part,
which are checked with ``tests/pdf_checks.py``; only the long reference listings
(``pdf_checks.LISTINGS``) are left out of the print.  The book must be built first
(``make book``; ``make test`` does it).  Outside ``make test`` the test is skipped when there
is no build, unless WECODE_REQUIRE_BOOK=1.
"""
from __future__ import annotations

import functools
import html.parser
import os
import pathlib
import sys
import urllib.parse

import pytest

import pdf_checks
from helpers import load_script

ROOT = pathlib.Path(__file__).resolve().parents[1]
HTML = ROOT / "_build" / "html"

pytestmark = pytest.mark.browser


def _pages() -> list[pathlib.Path]:
    if not (HTML / "index.html").exists():
        return []
    return sorted(p for p in HTML.rglob("*.html")
                  if not p.relative_to(HTML).parts[0].startswith("_"))


PAGES = _pages()


def _redirect_target(page: pathlib.Path) -> str | None:
    """The URL of a meta-refresh redirect page (Jupyter Book's root index.html), else None."""
    import re

    m = re.search(r'http-equiv="Refresh" content="\d+; url=([^"]+)"', page.read_text("utf-8"),
                  re.IGNORECASE)
    return m.group(1) if m else None


CONTENT_PAGES = [p for p in PAGES if _redirect_target(p) is None]


class _LinksAndIds(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.links: list[str] = []
        self.ids: set[str] = set()

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if "id" in a and a["id"]:
            self.ids.add(a["id"])
        if tag == "a" and a.get("name"):
            self.ids.add(a["name"])
        if tag == "a" and a.get("href"):
            self.links.append(a["href"])


@functools.lru_cache(maxsize=None)
def _parse(path: pathlib.Path) -> _LinksAndIds:
    """The links and ids of a built page (parsed once per test process)."""
    p = _LinksAndIds()
    p.feed(path.read_text(encoding="utf-8"))
    return p


def _need_the_book():
    if not PAGES:
        if os.environ.get("WECODE_REQUIRE_BOOK") == "1":
            pytest.fail("no built book in _build/html: run `make book`")
        pytest.skip("no built book in _build/html (run `make book`)")


def test_the_book_was_built():
    _need_the_book()
    names = {p.relative_to(HTML).as_posix() for p in PAGES}
    assert {"index.html", "book/equation_index.html", "book/errata.html",
            "book/hawt/3_12_drag_and_blade_number.html"} <= names


@pytest.fixture(scope="class")
def browser():
    if not PAGES:
        pytest.skip("no built book")
    from helpers import headless_chrome

    yield from headless_chrome(browser_log=True)


_WAIT_FOR_MATHJAX = """
const done = arguments[arguments.length - 1];
const finish = () => done(window.MathJax && MathJax.startup ? "mathjax" : "none");
if (window.MathJax && MathJax.startup && MathJax.startup.promise) {
  MathJax.startup.promise.then(finish, e => done("error: " + e));
} else if (document.querySelector('.math')) {
  // MathJax is loaded with defer: wait for it to appear.
  let n = 0;
  const t = setInterval(() => {
    if (window.MathJax && MathJax.startup && MathJax.startup.promise) {
      clearInterval(t); MathJax.startup.promise.then(finish, e => done("error: " + e));
    } else if (++n > 200) { clearInterval(t); done("mathjax did not load"); }
  }, 50);
} else { finish(); }
"""

_INSPECT = """
const unrendered = Array.from(document.querySelectorAll('.math'))
  .filter(el => !el.querySelector('mjx-container')).map(el => el.textContent.slice(0, 80));
const clone = document.querySelector('main, body').cloneNode(true);
clone.querySelectorAll('pre, code, script, style, mjx-container, textarea').forEach(e => e.remove());
const text = clone.textContent;
const images = Array.from(document.images).map(img =>
  ({src: img.getAttribute('src'), ok: img.complete && img.naturalWidth > 0}));
return {unrendered: unrendered, text: text, images: images};
"""


@pytest.mark.parametrize("page", PAGES, ids=[p.relative_to(HTML).as_posix() for p in PAGES])
def test_internal_links_resolve(page):
    broken = []
    hrefs = _parse(page).links + [t for t in [_redirect_target(page)] if t]
    for href in hrefs:
        url = urllib.parse.urlsplit(href)
        if url.scheme or href.startswith(("//", "mailto:", "javascript:")):
            continue
        target = page if not url.path else (page.parent / urllib.parse.unquote(url.path)).resolve()
        if target.is_dir():
            target = target / "index.html"
        if not target.exists():
            broken.append(href)
            continue
        if url.fragment and target.suffix == ".html":
            if urllib.parse.unquote(url.fragment) not in _parse(target).ids:
                broken.append(href)
    assert not broken, f"broken internal links: {broken[:10]}"


# --- Layout: nothing cut off, nothing wider than the column -------------------------------
# One page load serves both widths: 1280 px (the browser window) and a 390 px phone (Chrome's
# device-metrics emulation).  Hidden content (closed dropdowns, toggled solutions) is opened
# first, so that solutions are measured too.

_OPEN_HIDDEN = """
document.querySelectorAll('details').forEach(d => { d.open = true; });
document.querySelectorAll('.toggle-hidden').forEach(e => e.classList.remove('toggle-hidden'));
document.querySelectorAll('button.toggle-button').forEach(b => {
  const t = document.getElementById(b.dataset.target || '');
  if (t) { t.classList.remove('toggle-hidden'); }
});
"""

_CLIPPED_MATH = """
// A display equation is clipped if any box that clips it (an element with overflow-x other
// than visible, from the equation's own container outwards, and finally the viewport) hides
// part of it: content left of such a box can never be shown (boxes do not scroll to negative
// offsets), content right of it only if the box scrolls that far.  Once the equation sits
// inside a scroll box that reaches all of it, the outer boxes need only show that scroll box.
const out = [];
for (const c of document.querySelectorAll('mjx-container[display="true"]')) {
  if (!c.getClientRects().length) continue;            // not rendered (e.g. print-only)
  const math = c.querySelector('mjx-math') || c;
  let left = Infinity, right = -Infinity;
  for (const el of [math, ...math.querySelectorAll('mjx-mtable, mjx-mtd, mjx-mrow, mjx-labels')]) {
    const r = el.getBoundingClientRect();
    if (r.width === 0) continue;
    left = Math.min(left, r.left); right = Math.max(right, r.right);
  }
  let why = null;
  for (let el = c; el && el !== document.documentElement && !why; el = el.parentElement) {
    const ov = getComputedStyle(el).overflowX;
    if (ov === 'visible') continue;
    const r = el.getBoundingClientRect();
    const inner = r.left + el.clientLeft;
    if (left < inner - 1) { why = 'left of ' + el.tagName.toLowerCase(); break; }
    if (right > inner + el.clientWidth + 1) {
      const scrolls = ov === 'auto' || ov === 'scroll';
      if (!scrolls || right > inner - el.scrollLeft + el.scrollWidth + 1) {
        why = 'right of ' + el.tagName.toLowerCase(); break;
      }
    }
    if (ov === 'auto' || ov === 'scroll') { left = r.left; right = r.right; }
  }
  const view = document.documentElement.clientWidth;
  if (!why && left < -1) why = 'left of the page';
  if (!why && right > view + 1) why = 'right of the page';
  if (why) {
    const label = (c.closest('.math') || c).id || (c.textContent || '').slice(0, 40);
    out.push({eq: label, clipped: why});
  }
}
return out;
"""

_WIDE_CODE = """
// A code cell or printed output is too wide if its text does not fit the block (it scrolls
// sideways) or the block itself sticks out of the page's article column.
const out = [];
const col = (document.querySelector('article.bd-article') || document.body).getBoundingClientRect();
for (const pre of document.querySelectorAll('article pre')) {
  if (!pre.getClientRects().length) continue;
  const r = pre.getBoundingClientRect();
  if (pre.scrollWidth > pre.clientWidth + 1 || r.right > col.right + 1) {
    const line = (pre.textContent || '').split('\\n')
      .reduce((a, b) => (b.length > a.length ? b : a), '');
    out.push({over: pre.scrollWidth - pre.clientWidth, line: line.slice(0, 100)});
  }
}
return out;
"""


# --- Exercises: solutions hidden until the reader opens them --------------------------------

_SOLUTIONS = """
const out = [];
const shown = el => !!el && el.getClientRects().length > 0 && el.offsetHeight > 0;
for (const sol of document.querySelectorAll('div.solution')) {
  const body = sol.querySelector(':scope > section, :scope > :not(.admonition-title)');
  const before = shown(body);
  const title = sol.querySelector('.admonition-title');
  if (title) title.click();
  out.push({id: sol.id, hidden_before: !before, shown_after: shown(body),
            code: !!sol.querySelector('.cell_input pre'),
            output: !!sol.querySelector('.cell_output')});
}
return out;
"""

SOLUTION_PAGES = [p for p in CONTENT_PAGES if 'class="solution' in p.read_text("utf-8")]


# --- One load per page serves every check above --------------------------------------------

_REMEMBER_HIDDEN = """
window.__wecodeHidden = {
  details: Array.from(document.querySelectorAll('details')).filter(d => !d.open),
  toggled: Array.from(document.querySelectorAll('.toggle-hidden'))};
"""

# Back to the page as loaded (solutions and dropdowns closed), so that it prints as in `make pdf`.
_RESTORE_HIDDEN = """
const h = window.__wecodeHidden;
h.details.forEach(d => { d.open = false; });
h.toggled.forEach(e => e.classList.add('toggle-hidden'));
"""

_REPORTS: dict[pathlib.Path, dict] = {}


def _make_pdf():
    return sys.modules.get("make_pdf") or load_script("book/make_pdf.py")


def _docname(page: pathlib.Path) -> str:
    return page.relative_to(HTML).with_suffix("").as_posix()


def _to_print(pages: list[pathlib.Path]) -> list:
    """The ``make_pdf.Page`` of each of ``pages`` that is printed here, in the book's order."""
    names = {_docname(p) for p in pages} & _printed_names()
    return [p for p in _make_pdf().toc_pages(ROOT) if p.docname in names]


@functools.lru_cache(maxsize=None)
def _printed_names() -> frozenset[str]:
    return frozenset(p.docname for p in _make_pdf().toc_pages(ROOT)) - pdf_checks.LISTINGS


def _blank(browser) -> None:
    """A blank page, then no emulation: the next page is laid out once, at 1280 px."""
    browser.get("about:blank")
    browser.execute_cdp_cmd("Emulation.clearDeviceMetricsOverride", {})
    browser.execute_cdp_cmd("Emulation.setEmulatedMedia", {"media": ""})
    browser.execute_cdp_cmd("Emulation.setScrollbarsHidden", {"hidden": False})


def _report(browser, page: pathlib.Path) -> dict:
    """Load ``page`` once and measure everything the tests of this file check.

    In this order: MathJax and the images finish; what was rendered (math, text, images, the
    console log); the solutions are clicked open one by one (hidden before, shown after);
    every other hidden block is opened; the layout at 1280 px and, with Chrome's
    device-metrics emulation, at 390 px; then, unless it is one of the listings, the page is
    closed again as it was loaded and printed (``make_pdf.print_loaded``).  The browser then
    goes to a blank page before the emulation is cleared, so that no page is laid out twice
    for nothing.
    """
    if page in _REPORTS:
        return _REPORTS[page]
    browser.get_log("browser")  # drop what an earlier page left
    browser.get(page.as_uri())
    got = {"mathjax": browser.execute_async_script(_WAIT_FOR_MATHJAX)}
    browser.execute_async_script("""
        const done = arguments[arguments.length - 1];
        Promise.all(Array.from(document.images).map(i => i.complete ? 0 :
          new Promise(r => { i.onload = i.onerror = r; }))).then(() => done(1));""")
    got.update(browser.execute_script(_INSPECT))
    got["console"] = browser.get_log("browser")
    browser.execute_script(_REMEMBER_HIDDEN)
    got["solutions"] = browser.execute_script(_SOLUTIONS)
    browser.execute_script(_OPEN_HIDDEN)
    got["wide_code"] = browser.execute_script(_WIDE_CODE)
    got["clipped_1280"] = browser.execute_script(_CLIPPED_MATH)
    try:
        browser.execute_cdp_cmd("Emulation.setDeviceMetricsOverride",
                                {"width": 390, "height": 844, "deviceScaleFactor": 1,
                                 "mobile": True})
        browser.execute_script("return document.body.offsetWidth")  # force a layout
        got["clipped_390"] = browser.execute_script(_CLIPPED_MATH)
        if _docname(page) in _printed_names():
            browser.execute_script(_RESTORE_HIDDEN)
            pdf, info = _make_pdf().print_loaded(browser)
            got["print"] = (pdf, dict(info, mathjax=got["mathjax"]))
    finally:
        _blank(browser)
    _REPORTS[page] = got
    return got


# --- The pages, in two classes ---------------------------------------------------------------
# Each class has its own browser, so that `pytest -n 2 --dist loadscope` (make test) checks
# the chapters in one process and the reference pages in the other.

def _ids(pages):
    return [p.relative_to(HTML).as_posix() for p in pages]


REFERENCE_PAGES = [p for p in CONTENT_PAGES
                   if not p.relative_to(HTML).as_posix().startswith("book/")
                   or p.relative_to(HTML).parts[1] in ("api", "reference")
                   or p.name in ("equation_index.html", "errata.html")]
CHAPTER_PAGES = [p for p in CONTENT_PAGES if p not in REFERENCE_PAGES]


def _page_checks(pages, numbers=(), parts=(), nested=1, images=0):
    """A class of checks of ``pages``, and of them printed as one PDF, which must show the
    equation ``numbers``, the outline ``parts`` (and ``nested`` entries with sections below
    them) and at least ``images`` figures."""
    class PageChecks:
        @pytest.fixture(scope="class")
        @classmethod
        def printed(cls, browser, tmp_path_factory):
            """The pages of this class that are printed, joined into one PDF as ``make pdf``
            does (the prints of the page loads above; the contents page printed here)."""
            make_pdf = _make_pdf()
            to_print = _to_print(pages)
            problems: list[str] = []
            for p in to_print:
                pdf, info = _report(browser, HTML / f"{p.docname}.html")["print"]
                make_pdf.record_page(p, pdf, info, problems)
            out = tmp_path_factory.mktemp("pdf") / "part.pdf"
            try:
                summary = make_pdf.assemble(make_pdf.Printer(browser), to_print, out, HTML)
            finally:
                _blank(browser)
            return pdf_checks.Printed(out, to_print, dict(summary, problems=problems))

        @pytest.mark.parametrize("page", pages, ids=_ids(pages))
        def test_page_renders_offline(self, browser, page):
            import re

            got = _report(browser, page)
            state = got["mathjax"]
            assert not str(state).startswith(("error", "mathjax did not")), state
            unrendered = got["unrendered"]
            assert not unrendered, f"math not rendered by MathJax: {unrendered[:3]}"
            raw = re.findall(r"\$\$|\\\(|\\\[|\\(?:frac|begin|left|right|mathrm|lambda|alpha)\b|"
                             r"\$[^$\s][^$\n]{0,80}\$", got["text"])
            assert not raw, f"raw TeX in the page text: {raw[:5]}"
            broken = [i["src"] for i in got["images"] if not i["ok"]]
            assert not broken, f"images that did not load: {broken}"
            errors = [e for e in got["console"] if e["level"] in ("SEVERE", "ERROR")]
            assert not errors, f"console errors: {[e['message'] for e in errors][:5]}"

        @pytest.mark.parametrize("page", pages, ids=_ids(pages))
        def test_page_fits_the_column(self, browser, page):
            """No display equation clipped at 1280 px or at 390 px; no code or output block wider
            than its column at 1280 px."""
            got = _report(browser, page)
            problems = []
            if got["wide_code"]:
                wide = got["wide_code"]
                problems.append(f"{len(wide)} code/output blocks wider than the column at "
                                f"1280 px, e.g. {wide[:3]}")
            for width in (1280, 390):
                clipped = got[f"clipped_{width}"]
                if clipped:
                    problems.append(f"{len(clipped)} display equations clipped at {width} px: "
                                    f"{clipped}")
            assert not problems, "; ".join(problems)

        # The pages printed (book/make_pdf.py), checked by tests/pdf_checks.py.
        def test_printing_reported_no_problem(self, printed):
            pdf_checks.printing_reported_no_problem(printed)

        def test_print_has_contents_and_every_page(self, printed):
            pdf_checks.page_count_and_contents(printed)
            pdf_checks.every_page_is_in_the_text(printed)

        def test_print_shows_equation_numbers_and_no_raw_tex(self, printed):
            pdf_checks.equation_numbers_and_no_raw_tex(printed, numbers)

        def test_print_has_the_figures(self, printed):
            pdf_checks.figures_are_present(printed, images)

        def test_print_has_an_outline_and_page_numbers(self, printed):
            pdf_checks.outline_and_page_numbers(printed, parts, nested)

        def test_print_wraps_code(self, printed):
            pdf_checks.code_is_wrapped_not_clipped(printed)

    return PageChecks


class TestChapterPages(_page_checks(CHAPTER_PAGES,
                                    numbers=("3.110", "3.145", "3.178", "4.1", "4.33a", "4.76"),
                                    parts=("Chapter 3", "Chapter 4"), nested=3, images=10)):
    """The chapters (they hold the exercises)."""

    @pytest.mark.parametrize("page", SOLUTION_PAGES, ids=_ids(SOLUTION_PAGES))
    def test_solutions_hidden_until_opened(self, browser, page):
        """Every worked solution is a dropdown: hidden when the page loads, shown when its title
        is clicked, and it carries executed code (a code cell and its output)."""
        got = _report(browser, page)["solutions"]
        assert got, "no solutions found"
        bad = [s for s in got if not (s["hidden_before"] and s["shown_after"] and s["code"]
                                      and s["output"])]
        assert not bad, f"solutions not hidden-then-shown with executed code: {bad}"


class TestReferencePages(_page_checks(REFERENCE_PAGES, parts=("Reference",))):
    """The index and reference pages: API, nomenclature, validation, equation index, errata."""


def test_the_pages_are_split_between_the_classes():
    _need_the_book()
    assert CHAPTER_PAGES and REFERENCE_PAGES
    assert sorted(CHAPTER_PAGES + REFERENCE_PAGES) == sorted(CONTENT_PAGES)
    assert set(SOLUTION_PAGES) <= set(CHAPTER_PAGES)
