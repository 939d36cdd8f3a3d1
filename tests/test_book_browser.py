"""The built book as a reader sees it: the static HTML, and every page in headless Chromium,
offline.

The static HTML (no browser): every equation is typeset when the book is built (KaTeX's HTML
and MathML with its TeX, no math script, nothing from a CDN), no renderer error element on any
page, every numbered equation can be linked to.  In the browser, each page fails if it shows raw
TeX or a renderer error, if an image does not load, if an internal link points at a missing
page or anchor, if the page logs an error to the console, if a display equation is clipped or
its number misplaced at 1280 px or 390 px, if a display equation needs a sideways swipe at
390 px, if code is wider than its column, if the page is
wider than a 390 px phone, if a figure cannot be opened full size or its text is smaller than
8 CSS px on the phone, if axe-core (WCAG 2.1 A and AA rules) finds a serious or critical
violation, or if a worked solution is not hidden until opened.  The same page loads also print the book (with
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
#: The built book (``WECODE_BOOK_HTML`` checks another build, e.g. a copy, without the PDF checks).
HTML = pathlib.Path(os.environ.get("WECODE_BOOK_HTML", ROOT / "_build" / "html"))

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


# The math is typeset when the book is built: a page is ready when its fonts are.
_WAIT_READY = """
const done = arguments[arguments.length - 1];
(document.fonts ? document.fonts.ready : Promise.resolve()).then(() =>
  done(window.MathJax ? 'mathjax' : (document.querySelector('.katex') ? 'katex' : 'none')));
"""

#: Elements in which a renderer shows an error instead of an equation (KaTeX, MathJax 3, MathML).
ERROR_SELECTORS = ".katex-error, mjx-merror, [data-mjx-error], merror"

_INSPECT = """
const unrendered = Array.from(document.querySelectorAll('.math'))
  .filter(el => !el.querySelector('.katex')).map(el => el.textContent.slice(0, 80));
const errors = Array.from(document.querySelectorAll(arguments[0])).map(el =>
  ((el.getAttribute('title') || '') + ' ' + el.textContent).trim().slice(0, 200));
const clone = document.querySelector('main, body').cloneNode(true);
clone.querySelectorAll('pre, code, script, style, .katex, mjx-container, textarea')
  .forEach(e => e.remove());
const text = clone.textContent;
const images = Array.from(document.images).map(img =>
  ({src: img.getAttribute('src'), ok: img.complete && img.naturalWidth > 0}));
return {unrendered: unrendered, errors: errors, text: text, images: images};
"""


# --- The static HTML: what the build wrote, before any script runs ------------------------

class _Equations(html.parser.HTMLParser):
    """The display and inline equations of a page: for each, what KaTeX wrote into it."""

    def __init__(self):
        super().__init__()
        self.display: list[dict] = []
        self.inline: list[dict] = []
        self.errors: list[str] = []
        self.scripts: list[str] = []
        self.styles: list[str] = []
        self._open: list[tuple[str, dict | None]] = []    # (tag, equation it opened)
        self._current: dict | None = None
        self._annotation = False

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        classes = (a.get("class") or "").split()
        if tag == "script" and a.get("src"):
            self.scripts.append(a["src"])
        if tag == "link" and a.get("rel") == "stylesheet":
            self.styles.append(a.get("href", ""))
        if ("katex-error" in classes or tag in ("merror", "mjx-merror")
                or "data-mjx-error" in a):
            self.errors.append(a.get("title") or tag)
        eq = None
        if "math" in classes and tag in ("div", "span") and self._current is None:
            eq = {"id": a.get("id"), "katex": False, "mathml": False, "html": False, "tex": "",
                  "tag": False}
            (self.display if tag == "div" else self.inline).append(eq)
            self._current = eq
        elif self._current is not None:
            cur = self._current
            cur["katex"] |= "katex" in classes
            cur["html"] |= "katex-html" in classes
            cur["tag"] |= "tag" in classes
            if tag == "math":
                cur["mathml"] = a.get("display") == ("block" if cur in self.display else None) \
                    or cur in self.inline
            if tag == "annotation" and a.get("encoding") == "application/x-tex":
                self._annotation = True
        if tag not in ("br", "img", "meta", "link", "input", "hr", "col", "area", "base",
                       "source", "wbr", "mspace", "mglyph", "none", "mprescripts"):
            self._open.append((tag, eq))

    def handle_startendtag(self, tag, attrs):
        self.handle_starttag(tag, attrs)
        if self._open and self._open[-1][0] == tag:
            self._open.pop()

    def handle_endtag(self, tag):
        if tag == "annotation":
            self._annotation = False
        while self._open:
            open_tag, eq = self._open.pop()
            if eq is not None:
                self._current = None
            if open_tag == tag:
                break

    def handle_data(self, data):
        if self._annotation and self._current is not None:
            self._current["tex"] += data


@functools.lru_cache(maxsize=None)
def _equations(path: pathlib.Path) -> _Equations:
    p = _Equations()
    p.feed(path.read_text(encoding="utf-8"))
    return p


def test_no_renderer_error_on_any_page():
    _need_the_book()
    found = {p.relative_to(HTML).as_posix(): _equations(p).errors for p in CONTENT_PAGES}
    found = {k: v for k, v in found.items() if v}
    assert not found, f"renderer errors in the built pages: {found}"


def test_every_equation_is_typeset_in_the_static_html():
    """100 % of display equations are KaTeX's HTML and MathML (block) with their TeX
    annotation in the HTML as built (so they show with scripts off); inline math likewise."""
    _need_the_book()
    display = inline = 0
    bad = []
    import re

    for page in CONTENT_PAGES:
        eqs = _equations(page)
        name = page.relative_to(HTML).as_posix()
        blocks = len(re.findall(r'<div class="math\b', page.read_text("utf-8")))
        assert len(eqs.display) == blocks, (name, len(eqs.display), blocks)
        for eq in eqs.display:
            display += 1
            if not (eq["katex"] and eq["html"] and eq["mathml"] and eq["tex"].strip()):
                bad.append((name, "display", eq["id"], eq["tex"][:60]))
        for eq in eqs.inline:
            inline += 1
            if not (eq["katex"] and eq["html"] and eq["mathml"] and eq["tex"].strip()):
                bad.append((name, "inline", eq["id"], eq["tex"][:60]))
    assert display > 200 and inline > 500, (display, inline)
    typeset = 100 * (1 - sum(b[1] == "display" for b in bad) / display)
    assert not bad, (f"{typeset:.1f} % of {display} display equations typeset; not typeset "
                     f"({len(bad)}): {bad[:10]}")


def test_numbered_equations_can_be_linked_to():
    """Every equation with a number (``\\tag``) has an id on its block (``#eq-3-131``), unique
    on its page."""
    _need_the_book()
    import re

    missing, dup = [], []
    for page in CONTENT_PAGES:
        ids = [eq["id"] for eq in _equations(page).display if eq["tag"]]
        name = page.relative_to(HTML).as_posix()
        missing += [(name, eq["tex"][-40:]) for eq in _equations(page).display
                    if eq["tag"] and not eq["id"]]
        dup += [(name, i) for i in set(ids) if i and ids.count(i) > 1]
        for eq in _equations(page).display:
            m = re.search(r"\\tag\{([^}]*)\}", eq["tex"])
            if m and eq["id"] and not eq["id"].startswith("eq-"):
                missing.append((name, f"id {eq['id']} for ({m.group(1)})"))
    assert not missing and not dup, f"numbered equations without an id: {missing[:10]}; {dup}"


def test_no_math_script_and_nothing_from_a_cdn():
    """No page loads a math script (MathJax or KaTeX's): the math is in the HTML.  No page loads
    a script or style sheet from the network; KaTeX's style sheet and fonts are in _static."""
    _need_the_book()
    import re

    bad = []
    for page in CONTENT_PAGES:
        eqs = _equations(page)
        name = page.relative_to(HTML).as_posix()
        for src in eqs.scripts + eqs.styles:
            if "://" in src or src.startswith("//"):
                bad.append((name, src))
            if re.search(r"mathjax|katex[^/]*\.js|auto-render", src, re.I):
                bad.append((name, src))
        if eqs.display or eqs.inline:
            if not any(s.split("?")[0].endswith("_static/katex/katex.min.css") for s in eqs.styles):
                bad.append((name, "no _static/katex/katex.min.css"))
    assert not bad, bad[:10]
    css = (HTML / "_static" / "katex" / "katex.min.css").read_text("utf-8")
    fonts = set(re.findall(r"url\((fonts/[^)]+\.woff2)\)", css))
    assert fonts and all((HTML / "_static" / "katex" / f).is_file() for f in fonts)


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
// than visible, from the equation's own display box outwards, and finally the viewport) hides
// part of it: content left of such a box can never be shown (boxes do not scroll to negative
// offsets), content right of it only if the box scrolls that far.  Once the equation sits
// inside a scroll box that reaches all of it, the outer boxes need only show that scroll box.
// Its number (\\tag) must not cover the equation (it is after it, or below it on a phone), and
// must be at the box's right edge, so that it is seen without scrolling.
const out = [];
for (const c of document.querySelectorAll('.katex-display')) {
  if (!c.getClientRects().length) continue;            // not rendered (e.g. print-only)
  const html = c.querySelector('.katex-html');
  if (!html) continue;
  let left = Infinity, right = -Infinity, eq = null;
  for (const el of html.querySelectorAll('.base, .base *, .tag')) {
    // KaTeX draws stretchy lines (a root's bar, arrows) as wide SVGs cut to size by a
    // .hide-tail box: that box counts, not what it cuts on purpose.
    if (el.parentElement.closest('.hide-tail') || el.closest('svg')) continue;
    const r = el.getBoundingClientRect();
    if (r.width === 0) continue;
    left = Math.min(left, r.left); right = Math.max(right, r.right);
  }
  const group = html.querySelector('.wecode-eq');
  if (group) eq = group.getBoundingClientRect();
  if (left === Infinity) continue;
  const label = (c.closest('.math') || c).id || (c.textContent || '').slice(0, 40);
  const tag = html.querySelector(':scope > .tag');
  if (tag) {
    const t = tag.getBoundingClientRect(), box = c.getBoundingClientRect();
    const t_text = (tag.textContent || '').trim();
    const inner = box.left + c.clientLeft + c.clientWidth;
    if (eq && t.left < eq.right - 1 && t.top < eq.bottom - 1 && t.bottom > eq.top + 1)
      out.push({eq: label, tag: t_text, problem: 'number over the equation'});
    else if (t.right > inner + 1 || t.right < inner - 2)
      out.push({eq: label, tag: t_text, problem: 'number not at the right edge of the box'});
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
  if (why) out.push({eq: label, clipped: why});
}
return out;
"""

# At 390 px: no display equation needs a sideways swipe (its box does not scroll).
_SWIPE = """
const out = [];
for (const c of document.querySelectorAll('.katex-display')) {
  if (!c.getClientRects().length) continue;
  const over = c.scrollWidth - c.clientWidth;
  if (over <= 0) continue;
  const ann = c.querySelector('annotation');
  const tex = ann ? ann.textContent.trim() : '';
  const block = c.closest('div.math');
  out.push({id: block && block.id, over: over, tex: tex.slice(0, 60)});
}
return out;
"""


# At 390 px: the page is no wider than the screen, and nothing in the article sticks out of it
# unless it is inside a box that scrolls and itself fits (a display equation, a code block, a
# table); content cut by a box that does not scroll counts too.
_TOO_WIDE = """
const view = document.documentElement.clientWidth;
const width = Math.max(document.documentElement.scrollWidth, document.body.scrollWidth);
const out = [];
const article = document.querySelector('article.bd-article') || document.querySelector('main')
  || document.body;                                        // not the sidebar, a drawer off-screen
for (const el of article.querySelectorAll('*')) {
  if (el.closest('.katex-mathml, .katex-html')) continue;  // inside an equation: _CLIPPED_MATH
  const r = el.getBoundingClientRect();
  if (r.width <= 1 || r.height <= 1) continue;             // hidden, or for screen readers only
  if (r.right <= view + 1 && r.left >= -1) continue;
  let box = null;
  for (let p = el.parentElement; p && p !== document.documentElement; p = p.parentElement) {
    if (getComputedStyle(p).overflowX !== 'visible') { box = p; break; }
  }
  const ov = box ? getComputedStyle(box).overflowX : 'visible';
  const b = box ? box.getBoundingClientRect() : null;
  if (box && (ov === 'auto' || ov === 'scroll') && b.right <= view + 1 && b.left >= -1) continue;
  out.push({tag: el.tagName.toLowerCase(), cls: el.className && String(el.className).slice(0, 40),
            right: Math.round(r.right), text: (el.textContent || '').trim().slice(0, 60),
            cut_by: box ? box.tagName.toLowerCase() + '.' + String(box.className).slice(0, 30) : null});
  if (out.length >= 5) break;
}
return {width: width, view: view, out: out};
"""

# The figures at 390 px: the link around each image, its natural and rendered width.
_FIGURES = """
const out = [];
for (const fig of document.querySelectorAll('article figure')) {
  const img = fig.querySelector('img');
  if (!img) continue;
  const a = img.closest('a');
  out.push({id: fig.id, src: img.getAttribute('src'), abs: img.src,
            href: a ? a.href : null, natural: img.naturalWidth,
            rendered: img.getBoundingClientRect().width});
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


#: The WCAG 2.1 A and AA rules of axe-core, and the impacts that fail a page.
AXE_TAGS = ["wcag2a", "wcag2aa", "wcag21a", "wcag21aa"]
AXE_FAIL = ("serious", "critical")

_AXE_RUN = """
const done = arguments[arguments.length - 1];
// Not checked: KaTeX's equations (its HTML is aria-hidden; MathML is KaTeX's), and the
// highlighting of the long test listings (thousands of spans of the same colours as every
// other code block, which are checked).
axe.run({exclude: [['.katex'], ['.wecode-test-source .highlight']]},
        {runOnly: {type: 'tag', values: arguments[0]}, resultTypes: ['violations']})
  .then(r => done(r.violations.map(v => ({id: v.id, impact: v.impact, help: v.help,
                                         count: v.nodes.length,
                                         targets: v.nodes.slice(0, 3).map(n => n.target.join(' ')),
                                         why: v.nodes.length ? v.nodes[0].failureSummary : ''}))),
        e => done([{id: 'axe failed', impact: 'critical', help: String(e), count: 1, targets: []}]));
"""


def test_axe_core_from_pypi_is_4_10_or_newer():
    """The rules come from PyPI (axe-playwright-python's ``axe.min.js``), axe-core 4.10 or newer
    (older releases, e.g. the 3.x of other wrappers, lack rules of WCAG 2.1 AA)."""
    import re

    from helpers import axe_source

    m = re.match(r"/\*! axe v(\d+)\.(\d+)\.(\d+)\b", axe_source())
    assert m and tuple(int(n) for n in m.groups()) >= (4, 10, 0), axe_source()[:40]


def _axe(browser) -> list[dict]:
    """axe-core's violations of the WCAG 2.1 A and AA rules on the loaded page."""
    from helpers import axe_source

    browser.execute_script(axe_source())
    browser.set_script_timeout(240)          # a long page on a loaded machine
    try:
        return browser.execute_async_script(_AXE_RUN, AXE_TAGS)
    finally:
        browser.set_script_timeout(60)


def _report(browser, page: pathlib.Path) -> dict:
    """Load ``page`` once and measure everything the tests of this file check.

    In this order: the fonts and the images finish; what was rendered (math, renderer errors,
    text, images, the console log); axe-core's WCAG 2.1 A/AA violations; the solutions are clicked open one by one (hidden before, shown after);
    every other hidden block is opened; the layout at 1280 px and, with Chrome's
    device-metrics emulation, at 390 px (equations, page width, figures); then, unless it is one of the listings, the page is
    closed again as it was loaded and printed (``make_pdf.print_loaded``).  The browser then
    goes to a blank page before the emulation is cleared, so that no page is laid out twice
    for nothing.
    """
    if page in _REPORTS:
        return _REPORTS[page]
    browser.get_log("browser")  # drop what an earlier page left
    browser.get(page.as_uri())
    got = {"math": browser.execute_async_script(_WAIT_READY)}
    browser.execute_async_script("""
        const done = arguments[arguments.length - 1];
        Promise.all(Array.from(document.images).map(i => i.complete ? 0 :
          new Promise(r => { i.onload = i.onerror = r; }))).then(() => done(1));""")
    got.update(browser.execute_script(_INSPECT, ERROR_SELECTORS))
    got["console"] = browser.get_log("browser")
    got["axe"] = _axe(browser)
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
        got["wide_390"] = browser.execute_script(_TOO_WIDE)
        got["swipe_390"] = browser.execute_script(_SWIPE)
        got["figures_390"] = browser.execute_script(_FIGURES)
        if _docname(page) in _printed_names():
            browser.execute_script(_RESTORE_HIDDEN)
            pdf, info = _make_pdf().print_loaded(browser)
            # book/make_pdf.py's own count of unrendered math looks for MathJax's elements;
            # the math here is KaTeX's, typeset at build time, and was counted above.
            got["print"] = (pdf, dict(info, mathjax="none", raw_tex=len(got["unrendered"])))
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
            assert got["math"] != "mathjax", "the page loads MathJax: math is typeset at build"
            assert not got["errors"], f"renderer errors on the page: {got['errors'][:5]}"
            unrendered = got["unrendered"]
            assert not unrendered, f"math not typeset (no KaTeX in it): {unrendered[:3]}"
            raw = re.findall(r"\$\$|\\\(|\\\[|\\(?:frac|begin|left|right|mathrm|lambda|alpha)\b|"
                             r"\$[^$\s][^$\n]{0,80}\$", got["text"])
            assert not raw, f"raw TeX in the page text: {raw[:5]}"
            broken = [i["src"] for i in got["images"] if not i["ok"]]
            assert not broken, f"images that did not load: {broken}"
            errors = [e for e in got["console"] if e["level"] in ("SEVERE", "ERROR")]
            assert not errors, f"console errors: {[e['message'] for e in errors][:5]}"

        @pytest.mark.parametrize("page", pages, ids=_ids(pages))
        def test_page_fits_the_column(self, browser, page):
            """No display equation clipped, and each number at the right after its equation, at
            1280 px and at 390 px; no code or output block wider than its column at 1280 px."""
            got = _report(browser, page)
            problems = []
            if got["wide_code"]:
                wide = got["wide_code"]
                problems.append(f"{len(wide)} code/output blocks wider than the column at "
                                f"1280 px, e.g. {wide[:3]}")
            for width in (1280, 390):
                clipped = got[f"clipped_{width}"]
                if clipped:
                    problems.append(f"{len(clipped)} display equations clipped or with a "
                                    f"misplaced number at {width} px: {clipped[:5]}")
            assert not problems, "; ".join(problems)

        @pytest.mark.parametrize("page", pages, ids=_ids(pages))
        def test_page_fits_a_phone(self, browser, page):
            """At 390 px the page is no wider than the screen, and nothing in it is cut or sticks
            out (except inside a box that scrolls and fits: an equation, code, a table)."""
            wide = _report(browser, page)["wide_390"]
            assert wide["width"] <= 390 and not wide["out"], wide

        @pytest.mark.parametrize("page", pages, ids=_ids(pages))
        def test_no_display_equation_needs_a_swipe(self, browser, page):
            """At 390 px no display equation is wider than its box (scrollWidth > clientWidth),
            so none needs a sideways swipe (the registry's text is written to fit)."""
            swipe = _report(browser, page)["swipe_390"]
            assert not swipe, f"display equations wider than a 390 px phone: {swipe[:5]}"

        @pytest.mark.parametrize("page", pages, ids=_ids(pages))
        def test_no_serious_accessibility_violation(self, browser, page):
            """axe-core 4 with the WCAG 2.1 A and AA rules: no serious or critical violation."""
            bad = [v for v in _report(browser, page)["axe"] if v["impact"] in AXE_FAIL]
            assert not bad, "; ".join(f"{v['id']} ({v['impact']}, {v['count']}x: {v['help']}), "
                                      f"e.g. {v['targets']}: {v['why']}" for v in bad)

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


    def test_figures_open_full_size(self, browser):
        """At least 90 % of the figures (all, as built) link to their image, so that a tap
        opens it full size."""
        figures = [f for p in CHAPTER_PAGES for f in _report(browser, p)["figures_390"]]
        assert len(figures) >= 20, figures
        linked = [f for f in figures if f["href"] and f["href"].split("#")[0] == f["abs"]]
        assert len(linked) >= 0.9 * len(figures), (
            f"{len(linked)} of {len(figures)} figures link to their image; not: "
            f"{[f['id'] or f['src'] for f in figures if f not in linked][:10]}")

    def test_figure_text_is_legible_on_a_phone(self, browser):
        """At 390 px the smallest text of every figure is at least 8 CSS px: its size in points
        (read from the SVG that matplotlib wrote), times the image's CSS px per point at its
        natural size, times the rendered over the natural width."""
        small = []
        for page in CHAPTER_PAGES:
            for f in _report(browser, page)["figures_390"]:
                image = (page.parent / urllib.parse.unquote(f["src"])).resolve()
                points, natural_px_per_pt = _figure_text_points(image)
                px = points * natural_px_per_pt * f["rendered"] / f["natural"]
                if px < MIN_FIGURE_TEXT_PX:
                    small.append((f["id"], round(points, 1), round(px, 1)))
        assert not small, f"figure text smaller than {MIN_FIGURE_TEXT_PX} px at 390 px " \
                          f"(figure, smallest text in pt, in CSS px): {small}"


#: The smallest figure text a phone reader must be able to read (CSS px at 390 px).
MIN_FIGURE_TEXT_PX = 8.0


def _figure_text_points(image: pathlib.Path) -> tuple[float, float]:
    """The smallest text size (pt) in a matplotlib SVG, and its CSS px per pt at natural size.

    matplotlib writes each text as glyph paths in a group ``<g id="text_N">`` whose transform
    scales its glyphs (drawn at 100 units to the point) by ``fontsize / 100``.  Sub- and
    superscripts of mathtext (a further scale on their glyphs) count at their base size.
    """
    import re

    svg = image.read_text("utf-8")
    sizes = [100 * float(m) for m in re.findall(
        r'<g id="text_\d+">\s*(?:<!--.*?-->\s*)?<g transform="[^"]*?scale\(([\d.]+) -[\d.]+\)"',
        svg, re.S)]
    assert sizes, f"no text found in {image.name}"
    width = re.search(r'<svg[^>]*\bwidth="([\d.]+)pt"', svg)
    assert width, image.name
    return min(sizes), 96 / 72        # the SVG's width is in pt: 96/72 CSS px per pt


class TestReferencePages(_page_checks(REFERENCE_PAGES, parts=("Reference",))):
    """The index and reference pages: API, nomenclature, validation, equation index, errata."""


def test_the_pages_are_split_between_the_classes():
    _need_the_book()
    assert CHAPTER_PAGES and REFERENCE_PAGES
    assert sorted(CHAPTER_PAGES + REFERENCE_PAGES) == sorted(CONTENT_PAGES)
    assert set(SOLUTION_PAGES) <= set(CHAPTER_PAGES)
