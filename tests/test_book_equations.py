"""One text per numbered equation: the registry's LaTeX, which the pages and the API show.

* The pages type no equation number and no registered formula: they show each numbered equation
  with ``{equation} N`` (``book/_ext/wecode_equations.py``), once in the book.
* The built pages (when there is a build) show exactly the registry's TeX, with the tag, the
  label ``eq-N`` and the links to the code and its tests; the API reference shows the same TeX.
* The docstrings of the registered functions and kernels do not repeat their formula (the API
  reference gets it from the registry through the extension's autodoc hook).
"""
from __future__ import annotations

import functools
import html
import inspect
import os
import pathlib
import re

import pytest

import wecode
from wecode._registry import equation_sort_key

ROOT = pathlib.Path(__file__).resolve().parents[1]
BOOK = ROOT / "book"
HTML = pathlib.Path(os.environ.get("WECODE_BOOK_HTML", ROOT / "_build" / "html"))
#: The pages that book/generate_pages.py writes at build time (not typed; the Errata page shows
#: the errata's own printed and correct forms).
GENERATED = {"equation_index.md", "errata.md", "test_sources.md"}
PAGES = sorted(p for p in BOOK.rglob("*.md") if p.name not in GENERATED)
DIRECTIVE = re.compile(r"^[ \t>]*(`{3,}|:{3,})\{equation\}[ \t]+(\S+)[ \t]*\n[ \t>]*\1[ \t]*$",
                       re.M)
REGISTERED = {e.number: e for e in wecode.catalogue() if e.implemented}

#: Docstring math of registered functions that is not their formula: what it shows instead.
OTHER_MATH = {
    "closed_form_optimum": "the quadratic for the optimum a that dC_P/dλ = 0 gives",
    "flap_acceleration_nonlinear": "the form with hinge offset ε that the function computes; "
                                   "(4.72) is its ε = 0 case",
}


def _squeeze(tex: str) -> str:
    """TeX without whitespace, spacing commands and a final full stop or comma."""
    tex = re.sub(r"\\[,;!: ]|\s+", "", tex)
    return re.sub(r"[.,]$", "", tex)


@functools.lru_cache(maxsize=1)
def _shown() -> list[tuple[str, str]]:
    return [(p.relative_to(ROOT).as_posix(), m.group(2))
            for p in PAGES for m in DIRECTIVE.finditer(p.read_text("utf-8"))]


def test_no_equation_number_is_typed_in_the_book():
    """No ``\\tag{`` on a page, and no ``\\tag{3.``/``\\tag{4.`` in any file of ``book/``."""
    typed = [p.relative_to(ROOT).as_posix() for p in PAGES if "\\tag{" in p.read_text("utf-8")]
    typed += [p.relative_to(ROOT).as_posix() for p in BOOK.rglob("*")
              if p.is_file() and p.suffix in (".py", ".md", ".html", ".js", ".css", ".yml")
              and re.search(r"\\tag\*?\{[34]\.", p.read_text("utf-8"))]
    assert not typed, f"equation numbers typed in book/: {typed}"


def test_every_registered_equation_is_shown_once_by_the_directive():
    shown = _shown()
    numbers = [n for _, n in shown]
    assert sorted(numbers, key=equation_sort_key) == sorted(REGISTERED, key=equation_sort_key), \
        (sorted(set(numbers) ^ set(REGISTERED)), [n for n in numbers if numbers.count(n) > 1])


def test_no_page_types_a_registered_formula():
    """No display math on a page (``$$ ... $$``, ``{math}``) is a registered equation's text."""
    registry = {_squeeze(e.latex): n for n, e in REGISTERED.items()}
    typed = []
    for p in PAGES:
        text = p.read_text("utf-8")
        blocks = re.findall(r"\$\$(.+?)\$\$", text, re.S)
        blocks += re.findall(r"^`{3,}\{math\}[^\n]*\n(.*?)^`{3,}", text, re.S | re.M)
        typed += [(p.name, registry[_squeeze(b)]) for b in blocks if _squeeze(b) in registry]
    assert not typed, f"registered equations typed on the pages, not shown by {{equation}}: {typed}"


def test_the_squeeze_ignores_only_spacing():
    assert _squeeze(r"a = \frac{1}{F}\, b .") == _squeeze(r"a=\frac{1}{F}b")
    assert _squeeze(r"a = \frac{1}{F} b") != _squeeze(r"a = \frac{1}{G} b")


def test_docstrings_do_not_repeat_their_formula():
    """No ``.. math::`` block in the docstring of a registered function or of a kernel (the API
    reference inserts the registry's text), except :data:`OTHER_MATH`, which shows another
    formula than the registry's."""
    repeated, others = [], set()
    for e in REGISTERED.values():
        for f in {e.function, e.kernel}:
            doc = inspect.getdoc(f) or ""
            if ".. math::" not in doc:
                continue
            if f.__name__ in OTHER_MATH:
                others.add(f.__name__)
                block = doc.split(".. math::", 1)[1].split("\n\n")[0]
                assert _squeeze(block) != _squeeze(e.latex), f.__name__
            else:
                repeated.append(f"{f.__module__}.{f.__qualname__} ({e.number})")
    assert not repeated, f"docstrings that repeat their formula: {sorted(set(repeated))}"
    assert others == set(OTHER_MATH)


def test_the_autodoc_hook_inserts_the_registry_text_after_the_summary():
    pytest.importorskip("sphinx")
    from helpers import load_script

    ext = load_script("book/_ext/wecode_equations.py")
    f = wecode.equation("3.132")
    lines = ["Summary line.", "", "More text.", "", "Parameters", "----------"]
    ext._process_docstring(None, "function", "x", f, {}, lines)
    assert lines[:2] == ["Summary line.", ""] and lines[2] == ".. math::"
    assert lines[4] == "   " + wecode.equation_info("3.132").latex and lines[6] == "More text."
    kernel = wecode.equation_info("3.132").kernel
    assert kernel is not f
    k_lines = ["Kernel."]
    ext._process_docstring(None, "function", "k", kernel, {}, k_lines)
    assert "   " + wecode.equation_info("3.132").latex in k_lines
    plain = ["Not an equation.", "", "Text."]
    ext._process_docstring(None, "function", "y", equation_sort_key, {}, plain)
    assert plain == ["Not an equation.", "", "Text."]
    assert ext.display_tex("4.33a") == wecode.equation_info("4.33a").latex + r" \tag{4.33a}"
    with pytest.raises(KeyError):
        ext.display_tex("3.999")


# --- The built book ---------------------------------------------------------------------------

def _built(rel: str) -> str:
    page = HTML / rel
    if not page.is_file():
        if os.environ.get("WECODE_REQUIRE_BOOK") == "1":
            pytest.fail(f"no built book ({page}): run `make book`")
        pytest.skip("no built book in _build/html (run `make book`)")
    return page.read_text("utf-8")


_ANNOTATION = re.compile(r'<annotation encoding="application/x-tex">(.*?)</annotation>', re.S)


def _numbered(text: str) -> dict[str, tuple[str, str]]:
    """id -> (the TeX of the equation's annotation, the HTML after it up to the next equation)."""
    found = {}
    for m in re.finditer(r'<div class="math notranslate nohighlight" id="(eq-[^"]+)">', text):
        tex = _ANNOTATION.search(text, m.end())
        end = text.find('<div class="math', tex.end())
        found[m.group(1)] = (html.unescape(tex.group(1)), text[tex.end():end if end > 0 else None])
    return found


@pytest.mark.parametrize("source", sorted({s for s, _ in _shown()}))
def test_the_built_page_shows_the_registry_text(source):
    """Each equation of the page, as built: its annotation TeX is the registry's string and its
    tag, its block has the id ``eq-N``, and the line under it links the function's API entry
    and (where it has them) its tests on the Test sources page."""
    text = _built(str(pathlib.PurePosixPath(source).with_suffix(".html")))
    numbered = _numbered(text)
    problems = []
    for src, number in _shown():
        if src != source:
            continue
        got = numbered.get("eq-" + number.replace(".", "-"))
        e = REGISTERED[number]
        if got is None:
            problems.append((number, "no block with its id"))
            continue
        tex, after = got
        if tex != f"{e.latex} \\tag{{{number}}}":
            problems.append((number, tex))
        line = re.search(r'<p class="wecode-eq-source">(.*?)</p>', after, re.S)
        if not line or not re.search(rf'href="\.\./api/\w+\.html#wecode\.[\w.]*\b'
                                     rf'{e.function.__name__}"', line.group(1)):
            problems.append((number, "no link to the API entry"))
        elif e.number in _tests() and "test_sources.html#test-" not in line.group(1):
            problems.append((number, "no link to its tests"))
    assert not problems, problems


@functools.lru_cache(maxsize=1)
def _tests() -> dict:
    """Equation number -> its marked tests (book/generate_pages.py, as the pages link them)."""
    from helpers import load_script

    return load_script("book/generate_pages.py").equation_tests()


def test_the_api_reference_shows_the_registry_text():
    """Every registered function's API entry shows its equations in the registry's TeX."""
    pages = {p: _built(f"book/api/{p}.html") for p in
             ("hawt", "vawt", "mechanics", "vibrations", "beams", "loads", "hinge_spring",
              "package")}
    shown = {html.unescape(t).strip() for text in pages.values() for t in _ANNOTATION.findall(text)}
    missing = [n for n, e in REGISTERED.items() if e.latex not in shown]
    assert not missing, f"registered equations not shown in the API reference: {missing}"
