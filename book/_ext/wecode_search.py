"""Sphinx extension for the wecode book: search finds equations by their number.

Sphinx's search splits a query at every character that is not a letter or a digit and then
drops the all-digit words, so "3.145" finds nothing.  Two small pieces fix that:

* a transform gives every page an index entry "3.145" (main entry, pointing at the equation's
  anchor) for each equation label ``(eq-3-145)=`` it shows.  The search page matches the whole
  query against index entries before it splits it, so "3.145" lists the page (title and
  anchor; this works offline, from file://, where the snippets cannot be fetched).  The
  entries also appear in the general index.
* a script on the search page rewrites the usual ways of writing an equation number, "(3.145)",
  "Eq. 3.145", "equation (4.58)", "eq-3-145", to the bare number before the search runs.
"""
from __future__ import annotations

import pathlib
import re

from docutils import nodes
from sphinx import addnodes
from sphinx.transforms import SphinxTransform

EQUATION_ID = re.compile(r"^eq-(\d+)-(\d+[a-z]?)$")
_STATIC = pathlib.Path(__file__).resolve().parent / "wecode_search_static"
_SCRIPT = "wecode_search.js"


def equation_number(node_id: str) -> str | None:
    """``"eq-3-145"`` -> ``"3.145"``; anything else -> None."""
    m = EQUATION_ID.match(node_id)
    return f"{m.group(1)}.{m.group(2)}" if m else None


class EquationIndexEntries(SphinxTransform):
    """Put an index entry "3.145" before each element that carries the id ``eq-3-145``.

    Runs after the targets have been propagated to the equations and before the domains
    collect the index entries (850).
    """

    default_priority = 840

    def apply(self, **kwargs) -> None:
        seen = set()
        for node in list(self.document.findall(nodes.Element)):
            if isinstance(node, (nodes.document, addnodes.index)) or node.parent is None:
                continue
            for node_id in node.get("ids", []):
                number = equation_number(node_id)
                if number is None or number in seen:
                    continue
                seen.add(number)
                entry = addnodes.index(entries=[("single", number, node_id, "main", None)])
                node.parent.insert(node.parent.index(node), entry)


def _static_path(app, config) -> None:
    config.html_static_path = list(config.html_static_path) + [str(_STATIC)]


def _search_page_script(app, pagename, templatename, context, doctree) -> None:
    if pagename == "search":
        app.add_js_file(_SCRIPT)


def setup(app):
    app.add_transform(EquationIndexEntries)
    app.connect("config-inited", _static_path)
    app.connect("html-page-context", _search_page_script)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
