"""The book's numbered equations, from the package's registry: one LaTeX text per equation.

* ``{equation} 3.131`` (a directive, on a chapter page) shows Eq. (3.131) as display math: the
  LaTeX registered by ``wecode.implements("3.131", ...)`` followed by its ``\\tag``, with the
  label ``eq-3-131`` (so ``[(3.131)](eq-3-131)`` links to it), and under it a line that links
  the function's API entry and the tests that check it (on the Test sources page).  The pages
  type no equation number: a formula fixed in the registry is fixed on the page.
* **Docstrings.** For every function that implements an equation, and every kernel, autodoc's
  docstring gets the registry's LaTeX after its summary (``autodoc-process-docstring``), so the
  API reference shows the same text; the docstrings themselves do not repeat the formula.
"""
from __future__ import annotations

import functools
import pathlib
import sys

from docutils import nodes
from sphinx import addnodes
from sphinx.util.docutils import SphinxDirective

#: Tests listed by name under an equation; the rest are counted and left to the Equation index.
SHOWN_TESTS = 3


def label(number: str) -> str:
    """The label (and HTML id) of an equation: ``"3.131"`` -> ``"eq-3-131"``."""
    return "eq-" + number.replace(".", "-")


def display_tex(number: str) -> str:
    """The TeX the page shows for equation ``number``: the registry's text and its tag."""
    import wecode

    info = wecode.equation_info(number)
    if not info.implemented:
        raise ValueError(f"equation {number} is not implemented: the registry has no LaTeX for it")
    return f"{info.latex} \\tag{{{number}}}"


@functools.lru_cache(maxsize=1)
def _pages():
    """``tools/pages.py`` of the source tree (the marked tests and the public names)."""
    root = str(pathlib.Path(__file__).resolve().parents[2])
    if root not in sys.path:
        sys.path.insert(0, root)
    from tools import pages

    return pages


@functools.lru_cache(maxsize=1)
def _tests_by_number() -> dict:
    found: dict = {}
    for t in _pages().marked_tests():
        if t.kind == "equation":
            for n in t.numbers:
                found.setdefault(n, []).append(t)
    return found


def _xref(domain, reftype, target, content, refdoc):
    ref = addnodes.pending_xref("", refdomain=domain, reftype=reftype, reftarget=target,
                                refexplicit=True, refwarn=True, refdoc=refdoc)
    ref += content
    return ref


class EquationDirective(SphinxDirective):
    """``{equation} NUMBER``: the registered equation, numbered and labelled, with its links."""

    required_arguments = 1
    has_content = False

    def run(self):
        import wecode

        number = self.arguments[0].strip("()")
        try:
            tex = display_tex(number)
        except (KeyError, ValueError) as exc:
            raise self.error(f"equation: {exc}") from None
        name = label(number)
        target = nodes.target("", "", ids=[name], names=[name])
        self.state.document.note_explicit_target(target)
        block = nodes.math_block(tex, tex, nowrap=False, docname=self.env.docname)
        self.set_source_info(block)
        info = wecode.equation_info(number)
        doc = self.env.docname
        line = nodes.paragraph(classes=["wecode-eq-source"])
        func = _pages().public_name(info)
        line += nodes.Text("Code: ")
        line += _xref("py", "func", func, nodes.literal(func, func), doc)
        tests = _tests_by_number().get(number, [])
        if tests:
            line += nodes.Text(" · tests: ")
            for i, t in enumerate(tests[:SHOWN_TESTS]):
                if i:
                    line += nodes.Text(", ")
                short = t.name.split("::")[-1]
                line += _xref("std", "ref", t.label, nodes.inline(short, short), doc)
            if len(tests) > SHOWN_TESTS:
                line += nodes.Text(f" and {len(tests) - SHOWN_TESTS} more (")
                line += _xref("std", "ref", "sec-equation-index",
                              nodes.inline("Equation index", "Equation index"), doc)
                line += nodes.Text(")")
        return [target, block, line]


@functools.lru_cache(maxsize=1)
def kernels() -> dict:
    """Every registered function and kernel -> the numbers of the equations it computes."""
    import wecode

    found: dict = {}
    for e in wecode.catalogue():
        for f in {e.function, e.kernel} - {None}:
            found.setdefault(f, []).append(e.number)
    return found


def _process_docstring(app, what, name, obj, options, lines):
    """Insert the registry's LaTeX of each equation ``obj`` computes after its summary."""
    if what not in ("function", "method"):
        return
    try:
        numbers = kernels().get(obj)
    except TypeError:          # an unhashable object
        return
    if not numbers:
        return
    import wecode

    block = []
    for n in numbers:
        block += [".. math::", "", "   " + wecode.equation_info(n).latex, ""]
    first = next((i for i, text in enumerate(lines) if text.strip()), len(lines))
    at = next((i + 1 for i in range(first, len(lines)) if not lines[i].strip()), None)
    if at is None:
        lines.append("")
        at = len(lines)
    lines[at:at] = block


def setup(app):
    app.add_directive("equation", EquationDirective)
    app.connect("autodoc-process-docstring", _process_docstring, priority=550)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
