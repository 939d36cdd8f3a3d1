"""The API reference of the book (``book/_ext/wecode_api.py``, ``book/api/``).

Without a build: every exported name is on a topic page, with an autodoc entry, and the
scanner of the chapters finds what their code uses.  With a build (``make book``; required
when WECODE_REQUIRE_BOOK=1): every name has an entry in the HTML, every entry of a function
that implements an equation links the equation on its chapter page, and the chapters link back.
"""
from __future__ import annotations

import os
import pathlib
import re

import pytest

import wecode
from helpers import load_script
from wecode._topics import TOPICS

ROOT = pathlib.Path(__file__).resolve().parents[1]
HTML = ROOT / "_build" / "html"


@pytest.fixture(scope="module")
def api():
    # the extension needs Sphinx (the `book` extra); `make test-min` installs only `test`
    pytest.importorskip("sphinx", reason="the API extension needs Sphinx (the book extra)")
    return load_script("book/_ext/wecode_api.py")


@pytest.fixture(scope="module")
def catalogue(api):
    return api.collect()


def _exported():
    """Every (namespace, name, object) the reference must document."""
    out = [("wecode", n, getattr(wecode, n)) for n in wecode.__all__]
    for topic in TOPICS:
        pkg = getattr(wecode, topic)
        out += [(f"wecode.{topic}", n, getattr(pkg, n)) for n in pkg.__all__]
    out += [("wecode.derivations", n, getattr(wecode.derivations, n))
            for n in wecode.derivations.__all__]
    out += [("wecode.figures", n, getattr(wecode.figures, n)) for n in wecode.figures.__all__]
    return out


def test_every_exported_name_is_documented(catalogue):
    missing = [f"{ns}.{n}" for ns, n, obj in _exported()
               if f"{ns}.{n}" not in catalogue.names and id(obj) not in catalogue.by_id]
    assert not missing, missing
    assert len(catalogue.names) >= len({f"{ns}.{n}" for ns, n, _ in _exported()}) - 3


def test_topic_names_are_documented_under_their_topic(catalogue):
    # The topic modules are the API: wecode.hawt.Rotor, not wecode.Rotor; a cross-cutting
    # object (wecode.hawt.Airfoil is wecode.Airfoil) is documented once, as wecode.X.
    assert "wecode.hawt.Rotor" in catalogue.names and "wecode.Rotor" not in catalogue.names
    assert "wecode.beams.myklestad_frequencies" in catalogue.names
    for topic in TOPICS:
        pkg = getattr(wecode, topic)
        for n in pkg.__all__:
            obj = getattr(pkg, n)
            assert ((n in wecode.__all__ and getattr(wecode, n) is obj
                     and f"wecode.{n}" in catalogue.names)
                    or f"wecode.{topic}.{n}" in catalogue.names), f"wecode.{topic}.{n}"


def test_every_equation_function_is_on_a_page(api, catalogue):
    documented = {e.name: e for page in catalogue.pages.values() for _, _, es in page for e in es}
    for eq in wecode.catalogue():
        assert eq.implemented, eq.number
        name = catalogue.by_id.get(id(eq.function))
        assert name in documented, (eq.number, eq.qualname)


def test_pages_have_an_autodoc_entry_per_name(api, catalogue):
    for page, title, package, chapter in api.TOPICS:
        text = api.page_text(page, title, package, chapter, catalogue.pages[page])
        for _, _, entries in catalogue.pages[page]:
            for e in entries:
                assert re.search(rf"^\.\. (auto\w+|py:data):: {re.escape(e.name)}$", text,
                                 re.M), e.name


def test_topics_match_the_toc(api):
    toc = (ROOT / "_toc.yml").read_text("utf-8")
    for page, *_ in api.TOPICS:
        assert f"file: book/api/{page}\n" in toc, page


def test_names_used_by_code(api, catalogue):
    code = """
import numpy as np
import wecode
from wecode import vawt as v
from wecode.derivations import betz_limit
from wecode.hawt.bem import tip_loss_factor
cp = wecode.hawt.wilson_max_power_coefficient(7.0, 3)
res = v.single_streamtube(np.array([3.0]), 0.1, v.SymmetricLinearAirfoil())
fig = wecode.figures.figure("3.33")
fig = wecode.figures.figure_3_34(lift_to_drag=[50])
x = wecode.not_a_name
"""
    names = api.names_used(code, catalogue)
    assert names == ["wecode.derivations.betz_limit", "wecode.hawt.tip_loss_factor",
                     "wecode.hawt.wilson_max_power_coefficient", "wecode.figure",
                     "wecode.figures.figure_3_34",
                     "wecode.vawt.single_streamtube", "wecode.vawt.SymmetricLinearAirfoil",
                     "wecode.figures.figure_3_33"]


def test_chapter_scan_finds_equation_labels(api, catalogue):
    src = api.scan_sources(ROOT, catalogue)
    labelled = set(src.eq_labels)
    assert {"3.145", "4.76"} <= labelled
    for number, docname in src.eq_labels.items():
        assert (ROOT / f"{docname}.md").exists(), number
    assert src.used, "no chapter code uses the package?"


# ------------------------------------------------------------------ the built book

def _built():
    if not (HTML / "book" / "api" / "hawt.html").exists():
        if os.environ.get("WECODE_REQUIRE_BOOK") == "1":
            pytest.fail("no API reference in _build/html: run `make book`")
        pytest.skip("no built API reference (run `make book`)")


def _entries(html_text: str) -> dict[str, str]:
    """id -> HTML of the entry (up to the next entry of the same page)."""
    starts = [(m.start(), m.group(1)) for m in
              re.finditer(r'<dt class="sig sig-object py" id="([^"]+)"', html_text)]
    out = {}
    for (pos, name), nxt in zip(starts, starts[1:] + [(len(html_text), "")]):
        out[name] = html_text[pos:nxt[0]]
    return out


@pytest.fixture(scope="module")
def built_entries():
    _built()
    entries = {}
    for path in (HTML / "book" / "api").glob("*.html"):
        for name, body in _entries(path.read_text("utf-8")).items():
            entries[name] = (path, body)
    return entries


def test_every_name_has_an_entry_in_the_html(catalogue, built_entries):
    modules = set()
    for path in (HTML / "book" / "api").glob("*.html"):
        modules |= set(re.findall(r'id="module-([\w.]+)"', path.read_text("utf-8")))
    assert "wecode.validation" in modules        # its own API page (book/api/validation)
    missing = sorted(catalogue.names - set(built_entries) - modules)
    assert not missing, missing


def test_equation_entries_link_their_equation(api, catalogue, built_entries):
    src = api.scan_sources(ROOT, catalogue)
    unlinked = []
    for eq in wecode.catalogue():
        name = catalogue.by_id[id(eq.function)]
        label = f"eq-{eq.number.replace('.', '-')}"
        body = built_entries[name][1]
        assert f"({eq.number})" in body, (eq.number, name)
        if eq.number in src.eq_labels:
            page = src.eq_labels[eq.number]
            target = f"{pathlib.PurePosixPath(page).name}.html#{label}"
            if target not in body:
                unlinked.append((eq.number, name))
    assert not unlinked, unlinked


def test_figure_parameters_are_documented(built_entries):
    for name, params in (("wecode.figures.figure_3_33", ["blades"]),
                         ("wecode.figures.figure_3_34", ["lift_to_drag", "blades"]),
                         ("wecode.figures.figure_3_31", ["design_tsr", "blades", "radius",
                                                          "hub_radius", "n_elements"])):
        body = built_entries[name][1]
        for p in params:
            assert re.search(rf">{p}<", body), (name, p)
        assert "Command line" in re.sub(r"\s+", " ", body), name


def test_chapters_link_the_functions_they_use(api, catalogue):
    _built()
    src = api.scan_sources(ROOT, catalogue)
    for docname, names in src.used.items():
        text = (HTML / f"{docname}.html").read_text("utf-8")
        m = re.search(r'<div class="[^"]*wecode-api-used.*?</div>', text, re.S)
        assert m, docname
        for name in names:
            assert f"#{name}\"" in m.group(0), (docname, name)
