"""The built book in a real browser: headless Chromium, offline, every page.

Fails if a page shows raw TeX instead of rendered math, if an image does not load, if an
internal link points at a missing page or anchor, or if the page logs an error to the console.
The book must be built first (``make book``; ``make test`` does it).  Outside ``make test``
the test is skipped when there is no build, unless WECODE_REQUIRE_BOOK=1.
"""
from __future__ import annotations

import html.parser
import os
import pathlib
import shutil
import tempfile
import urllib.parse

import pytest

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


def _parse(path: pathlib.Path) -> _LinksAndIds:
    p = _LinksAndIds()
    p.feed(path.read_text(encoding="utf-8"))
    return p


def test_the_book_was_built():
    if not PAGES:
        if os.environ.get("WECODE_REQUIRE_BOOK") == "1":
            pytest.fail("no built book in _build/html: run `make book`")
        pytest.skip("no built book in _build/html (run `make book`)")
    names = {p.relative_to(HTML).as_posix() for p in PAGES}
    assert {"index.html", "book/equation_index.html", "book/errata.html",
            "book/hawt/3_12_drag_and_blade_number.html"} <= names


@pytest.fixture(scope="module")
def browser():
    if not PAGES:
        pytest.skip("no built book")
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    from helpers import CHROME_MISSING, find_chrome

    chromium, driver_path = find_chrome()
    if not (chromium and driver_path):
        pytest.fail(CHROME_MISSING)
    opts = webdriver.ChromeOptions()
    opts.binary_location = chromium
    profile = tempfile.mkdtemp(prefix="wecode-chromium-")
    for flag in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-quic",
                 "--no-first-run", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync", "--disable-dev-shm-usage",
                 "--allow-file-access-from-files", f"--user-data-dir={profile}",
                 "--window-size=1280,1000"):
        opts.add_argument(flag)
    opts.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    driver = webdriver.Chrome(service=Service(driver_path), options=opts)
    driver.set_page_load_timeout(60)
    driver.set_script_timeout(60)
    yield driver
    driver.quit()
    shutil.rmtree(profile, ignore_errors=True)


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


@pytest.mark.parametrize("page", CONTENT_PAGES,
                         ids=[p.relative_to(HTML).as_posix() for p in CONTENT_PAGES])
def test_page_renders_offline(browser, page):
    import re

    browser.get_log("browser")  # drop what an earlier page left
    browser.get(page.as_uri())
    state = browser.execute_async_script(_WAIT_FOR_MATHJAX)
    assert not str(state).startswith(("error", "mathjax did not")), state
    # Let images finish loading.
    browser.execute_async_script("""
        const done = arguments[arguments.length - 1];
        Promise.all(Array.from(document.images).map(i => i.complete ? 0 :
          new Promise(r => { i.onload = i.onerror = r; }))).then(() => done(1));""")
    got = browser.execute_script(_INSPECT)
    assert not got["unrendered"], f"math not rendered by MathJax: {got['unrendered'][:3]}"
    raw = re.findall(r"\$\$|\\\(|\\\[|\\(?:frac|begin|left|right|mathrm|lambda|alpha)\b|"
                     r"\$[^$\s][^$\n]{0,80}\$", got["text"])
    assert not raw, f"raw TeX in the page text: {raw[:5]}"
    broken = [i["src"] for i in got["images"] if not i["ok"]]
    assert not broken, f"images that did not load: {broken}"
    errors = [e for e in browser.get_log("browser") if e["level"] in ("SEVERE", "ERROR")]
    assert not errors, f"console errors: {[e['message'] for e in errors][:5]}"


@pytest.mark.parametrize("page", PAGES, ids=[p.relative_to(HTML).as_posix() for p in PAGES])
def test_internal_links_resolve(page):
    cache: dict[pathlib.Path, set[str]] = {}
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
            if target not in cache:
                cache[target] = _parse(target).ids
            if urllib.parse.unquote(url.fragment) not in cache[target]:
                broken.append(href)
    assert not broken, f"broken internal links: {broken[:10]}"
