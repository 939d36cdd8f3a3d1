"""Sphinx extension for the wecode book: what the build needs beyond Jupyter Book itself.

* **Generated pages.** ``{wecode-page} equation-index`` (also ``test-sources``, ``errata``)
  renders the text of that page, made by ``tools/pages.py`` from the registry, the tests and
  the errata when the page is read (every build reads them again).
* **Math** is typeset at build time by ``wecode_math`` (KaTeX from npm, no script in the pages).
* **Figures open full size.** Every image of a figure is a link to the image file, so that a
  tap on a phone opens it at full size (Sphinx links only images with a size option).
* **Unique ids.** sphinx-exercise gives the body of every exercise and solution the same id
  (``exercise-content``, ``solution-content``); each gets its exercise's or solution's id in
  front instead (``ex-3-12-1-content``), so that no id is repeated on a page.
* **Named sidebar toggles.** The theme's sidebar opens and closes each part with a
  ``<summary>`` that holds only an icon; each gets a name, "Sections of <title>" (WCAG 4.1.2,
  axe's summary-name).  The theme's search and colour-mode buttons are overridden in
  ``book/_templates``; myst-nb's hidden cells are named by the text they show.
* **Static files.** An ``html_static_path`` entry that does not exist is dropped instead of
  failing the build under ``-W``.
* **Thebe.** Jupyter Book 1 always loads sphinx-thebe, which with Sphinx 7 adds its inline
  configuration script once more on every page it renders (the browser then logs "Identifier
  'THEBE_JS_URL' has already been declared").  The book does not use live code (Thebe needs a
  network and a Binder server; classrooms are often offline), so its scripts and style sheet
  are dropped.
* **The two editions of a classroom notebook.** ``{course-notebook} STEM`` (a directive, at the
  top of a chapter page) links first the student notebook (``notebooks/STEM.ipynb`` without its
  solution cells) and then the instructor's notebook (with the solutions, labelled so); the
  instructor's link is left out of a build with ``hide_solutions`` (the student edition of the
  book).  When the build ends, ``tools/editions.py`` writes both editions of every classroom
  notebook (and of the build-it-yourself notebooks, ``notebooks/build/``) into
  ``notebooks/student/`` and ``notebooks/instructor/`` of the HTML output.
"""
from __future__ import annotations

import html as _html
import pathlib
import re
import sys

from docutils import nodes
from docutils.statemachine import StringList
from sphinx.util import logging
from sphinx.util.docutils import SphinxDirective
from sphinx.util.osutil import relative_uri

logger = logging.getLogger(__name__)

def _is_thebe(asset) -> bool:
    name = str(getattr(asset, "filename", asset) or "")
    body = str(getattr(asset, "attributes", {}).get("body", ""))
    return "thebe" in name.lower() or "THEBE_JS_URL" in body


def _drop_thebe(app, pagename, templatename, context, doctree):
    for key in ("script_files", "css_files"):
        if key in context:
            context[key] = [a for a in context[key] if not _is_thebe(a)]


def _static_path(app, config):
    src = pathlib.Path(app.srcdir)
    config.html_static_path = [p for p in config.html_static_path if (src / p).is_dir()]


def _link_figure_images(app, doctree, docname):
    """Wrap each figure's image (not already a link) in a link to the image as written to
    ``_images`` (the name the HTML builder gives it, ``env.images``)."""
    if app.builder.format != "html":
        return

    images = relative_uri(app.builder.get_target_uri(docname), "_images")
    for figure in doctree.findall(nodes.figure):
        for image in list(figure.findall(nodes.image)):
            uri = image.get("uri", "")
            if isinstance(image.parent, nodes.reference) or uri not in app.env.images:
                continue
            name = app.env.images[uri][1]
            link = nodes.reference("", "", internal=True, refuri=f"{images}/{name}",
                                   classes=["wecode-figure-link"])
            image.replace_self(link)
            link.append(image)


_SHARED_IDS = ("exercise-content", "solution-content")


def _unique_exercise_ids(app, doctree, docname):

    for node in doctree.findall(nodes.Element):
        shared = [i for i in node.get("ids", []) if i in _SHARED_IDS]
        if not shared:
            continue
        owner = node.parent
        while owner is not None and not [i for i in owner.get("ids", []) if i not in _SHARED_IDS]:
            owner = owner.parent
        prefix = next((i for i in owner["ids"] if i not in _SHARED_IDS), None) if owner else None
        node["ids"] = [i for i in node["ids"] if i not in _SHARED_IDS] + (
            [f"{prefix}-{shared[0].split('-')[1]}"] if prefix else [])


_TOGGLE = re.compile(r'(<a\b[^>]*>(.*?)</a>\s*<details\b[^>]*>\s*)<summary>', re.S)


def _named_toggles(html: str) -> str:
    """``html`` of the theme's sidebar with a name on every ``<summary>`` toggle (the theme
    returns its sidebar as BeautifulSoup, named in ``_name_sidebar_toggles``, or as text)."""
    def name(m):
        title = " ".join(re.sub(r"<[^>]+>", "", m.group(2)).split())
        label = _html.escape(f"Sections of {_html.unescape(title)}", quote=True)
        return f'{m.group(1)}<summary aria-label="{label}">'
    return _TOGGLE.sub(name, html)


def _name_sidebar_toggles(app, pagename, templatename, context, doctree):
    original = context.get("generate_toctree_html")
    if original is None or getattr(original, "wecode_named", False):
        return

    def generate_toctree_html(*args, **kwargs):
        out = original(*args, **kwargs)
        if isinstance(out, str):
            return _named_toggles(out)
        for summary in out.select("details > summary") if hasattr(out, "select") else ():
            item = summary.parent.parent          # <li><a>title</a><details><summary>
            link = item.find("a") if item is not None else None
            title = " ".join(link.get_text().split()) if link is not None else ""
            summary["aria-label"] = f"Sections of {title}" if title else "Sections"
        return out

    generate_toctree_html.wecode_named = True
    context["generate_toctree_html"] = generate_toctree_html


def _summary_names_from_text(app, pagename, templatename, context, doctree):
    """myst-nb names the ``<summary>`` of a hidden cell "Toggle hidden content" whatever it
    shows ("Show code cell source", "How the solver works"): the name must contain the visible
    text (WCAG 2.5.3, axe's label-content-name-mismatch), so the summary is left to be named
    by its text."""
    body = context.get("body")
    if body and 'aria-label="Toggle hidden content"' in body:
        context["body"] = body.replace('<summary aria-label="Toggle hidden content">',
                                       "<summary>")


def _tools(app):
    """The ``tools`` package of the source tree (the book's helpers, not part of wecode)."""
    if str(app.srcdir) not in sys.path:
        sys.path.insert(0, str(app.srcdir))
    import tools.editions
    import tools.pages

    return tools


class GeneratedPage(SphinxDirective):
    """``{wecode-page} NAME``: the text of a generated page (``tools.pages.PAGES[NAME]``)."""

    required_arguments = 1

    def run(self):
        make = _tools(self.env.app).pages.PAGES.get(self.arguments[0])
        if make is None:
            raise self.error(f"wecode-page: no generated page {self.arguments[0]!r}")
        holder = nodes.section()
        self.state.nested_parse(StringList(make().splitlines(), self.env.docname),
                                self.content_offset, holder, match_titles=True)
        return holder.children


def _generated_pages_outdated(app, env, added, changed, removed):
    """The generated pages are read at every build (their text comes from outside book/)."""
    return [d for d in env.found_docs
            if "{wecode-page}" in pathlib.Path(env.doc2path(d)).read_text("utf-8")]


#: Where the editions of the classroom notebooks are published, in the HTML output.
NOTEBOOK_EDITIONS = {"student": "notebooks/student", "instructor": "notebooks/instructor"}


class notebook_link(nodes.reference):
    """A link that downloads a notebook (``<a download>``)."""


def _visit_notebook_link(self, node):
    self.body.append(self.starttag(node, "a", "", href=node["refuri"], download="",
                                   CLASS="reference download internal"))


def _depart_notebook_link(self, node):
    self.body.append("</a>")


def _visit_as_text(self, node):
    pass


class CourseNotebook(SphinxDirective):
    """``{course-notebook} STEM``: the links to the editions of ``notebooks/STEM.ipynb``.

    The student notebook comes first; the instructor's (with solutions) follows unless the
    build hides solutions.  The directive's content, if any, is added to the paragraph.
    """

    required_arguments = 1
    has_content = True

    def _link(self, edition: str, stem: str, text: str) -> nodes.Node:
        target = f"{NOTEBOOK_EDITIONS[edition]}/{stem}.ipynb"
        here = self.env.app.builder.get_target_uri(self.env.docname)
        node = notebook_link("", "", refuri=relative_uri(here, target),
                             classes=[f"wecode-{edition}-notebook"])
        node += nodes.strong(text, text) if edition == "student" else nodes.Text(text)
        return node

    def run(self):
        stem = self.arguments[0]
        source = pathlib.Path(self.env.srcdir) / "notebooks" / f"{stem}.ipynb"
        if not source.is_file():
            raise self.error(f"course-notebook: no notebook notebooks/{stem}.ipynb")
        self.env.note_dependency(str(source))
        para = nodes.paragraph(classes=["wecode-course-notebooks"])
        para += nodes.Text("Work through this section in a notebook: the ")
        para += self._link("student", stem, "student notebook")
        para += nodes.Text(" (the exercises to do)")
        if not getattr(self.config, "hide_solutions", False):
            para += nodes.Text(", or the ")
            para += self._link("instructor", stem, "instructor's notebook, with solutions")
        para += nodes.Text(". ")
        if self.content:
            inline, messages = self.state.inline_text(" ".join(self.content), self.lineno)
            para += inline
            para += messages
        return [para]


def _publish_notebooks(app, exception):
    """Write the editions of every classroom notebook into the HTML output."""
    if exception is not None or app.builder.format != "html":
        return
    editions = _tools(app).editions
    root = pathlib.Path(app.srcdir) / "notebooks"
    # the classroom notebooks and the build-it-yourself track (notebooks/build/)
    sources = sorted(root.glob("*.ipynb")) + sorted(root.glob("build/*.ipynb"))
    for edition, folder in NOTEBOOK_EDITIONS.items():
        if edition == "instructor" and getattr(app.config, "hide_solutions", False):
            continue
        for source in sources:
            target = pathlib.Path(app.outdir) / folder / source.relative_to(root)
            editions.write_edition(source, target, edition)
    logger.info("wecode: published the editions of %d notebooks in %s", len(sources),
                ", ".join(NOTEBOOK_EDITIONS.values()))


def setup(app):
    app.connect("config-inited", _static_path)
    app.add_directive("wecode-page", GeneratedPage)
    app.connect("env-get-outdated", _generated_pages_outdated)
    app.connect("html-page-context", _drop_thebe, priority=900)
    app.connect("doctree-resolved", _link_figure_images)
    app.connect("doctree-resolved", _unique_exercise_ids)
    app.connect("html-page-context", _name_sidebar_toggles, priority=900)
    app.connect("html-page-context", _summary_names_from_text)
    app.add_node(notebook_link, html=(_visit_notebook_link, _depart_notebook_link),
                 latex=(_visit_as_text, _visit_as_text), text=(_visit_as_text, _visit_as_text))
    app.add_directive("course-notebook", CourseNotebook)
    app.connect("build-finished", _publish_notebooks)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
