"""Search in the built book finds equations by number, offline from file://.

Sphinx's search drops all-digit words, so without ``book/_ext/wecode_search.py`` "3.145" finds
nothing.  The test opens the search page of the built book in headless Chromium (as
``tests/test_book_browser.py`` does; skipped the same way when there is no build, unless
WECODE_REQUIRE_BOOK=1) and checks that the page showing the equation is listed.
"""
from __future__ import annotations

import json
import os
import pathlib
import re
import urllib.parse

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
HTML = ROOT / "_build" / "html"
SEARCH = HTML / "search.html"

pytestmark = pytest.mark.browser


def _built() -> bool:
    return SEARCH.exists() and (HTML / "searchindex.js").exists()


def _pages_showing(number: str) -> set[str]:
    """HTML pages (relative to the build) that carry the anchor of equation ``number``."""
    anchor = f'id="eq-{number.replace(".", "-")}"'
    return {p.relative_to(HTML).as_posix() for p in HTML.rglob("*.html")
            if not p.relative_to(HTML).parts[0].startswith("_")
            and anchor in p.read_text("utf-8")}


def test_search_index_has_equation_entries():
    if not _built():
        if os.environ.get("WECODE_REQUIRE_BOOK") == "1":
            pytest.fail("no built book in _build/html: run `make book`")
        pytest.skip("no built book in _build/html (run `make book`)")
    text = (HTML / "searchindex.js").read_text("utf-8")
    index = json.loads(text[text.index("(") + 1:text.rindex(")")])
    entries = index["indexentries"]
    for number in ("3.145", "4.58", "4.33a"):
        assert number in entries, number
        docs = {index["docnames"][i] for i, *_ in entries[number]}
        assert docs, number
    # one entry per labelled equation in the chapters
    labels = set()
    for path in (ROOT / "book").rglob("*.md"):
        labels |= {f"{a}.{b}" for a, b in re.findall(
            r"^[ \t>]*(?:\(eq-|`{3,}\{equation\}[ \t]+)(\d+)[-.](\d+[ab]?)\)?=?[ \t]*$",
            path.read_text("utf-8"), re.M)}
    assert labels and labels <= set(entries)


@pytest.fixture(scope="module")
def browser():
    if not _built():
        if os.environ.get("WECODE_REQUIRE_BOOK") == "1":
            pytest.fail("no built book in _build/html: run `make book`")
        pytest.skip("no built book")
    from helpers import headless_chrome

    yield from headless_chrome(browser_log=False)


_RESULTS = """
const done = arguments[arguments.length - 1];
let n = 0;
const t = setInterval(() => {
  const status = document.querySelector('#search-results .search-summary, #search-results p');
  const items = Array.from(document.querySelectorAll('#search-results ul.search li a'));
  const finished = status && /found|did not match|no results/i.test(status.textContent || "");
  if (finished || ++n > 300) {
    clearInterval(t);
    done({finished: !!finished, summary: status ? status.textContent : "",
          links: items.map(a => ({href: a.href, text: a.textContent}))});
  }
}, 50);
"""


def _search(browser, query: str) -> dict:
    browser.get(SEARCH.as_uri() + "?q=" + urllib.parse.quote(query))
    return browser.execute_async_script(_RESULTS)


def _result_pages(got: dict) -> set[str]:
    out = set()
    for link in got["links"]:
        path = urllib.parse.unquote(urllib.parse.urlsplit(link["href"]).path)
        out.add(pathlib.Path(path).resolve().relative_to(HTML.resolve()).as_posix())
    return out


@pytest.mark.parametrize("query, number", [
    ("3.145", "3.145"), ("4.58", "4.58"), ("(3.145)", "3.145"), ("Eq. 4.58", "4.58"),
    ("equation (4.33a)", "4.33a"),
])
def test_equation_number_finds_the_page_that_shows_it(browser, query, number):
    showing = _pages_showing(number)
    assert showing, f"no built page has the anchor of ({number})"
    got = _search(browser, query)
    assert got["finished"], f"search for {query!r} did not finish: {got['summary']!r}"
    pages = _result_pages(got)
    assert showing <= pages, f"search for {query!r} listed {sorted(pages)}, not {sorted(showing)}"
    # the result is the page title, linked to the equation's anchor
    anchor = "#eq-" + number.replace(".", "-")
    assert any(link["href"].endswith(anchor) and link["text"].strip() for link in got["links"])


def test_words_are_still_found(browser):
    got = _search(browser, "Myklestad")
    assert got["finished"] and len(_result_pages(got)) >= 2
