"""Sphinx extension for the wecode book: what the build needs beyond Jupyter Book itself.

* **Generated pages.** The Equation index and the Errata (``book/equation_index.md``,
  ``book/errata.md``) are written by ``book/generate_pages.py`` when the builder starts
  (``builder-inited``), so ``jupyter-book build .`` works without ``make``.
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
* **Parallel reading.** ``jupyter-book build`` always asks Sphinx for one process, so the
  chapters would execute one after the other.  Every extension the book loads declares itself
  safe for parallel reading, so the build reads (and executes) the pages in as many processes
  as the machine has cores, at most four; ``WECODE_BOOK_JOBS=1`` turns this off.  A
  ``sphinx-build -j N`` of the book keeps its own N.  (sphinx-multitoc-numbering, which Jupyter
  Book loads, does not declare it; it only replaces how section numbers are assigned after
  reading, in the main process.  Nor does sphinx-jupyterbook-latex, whose transforms change
  only the page they run on.  Both are marked safe here.)  Sphinx hands each process runs of
  neighbouring pages; the executed chapters are spread over more, interleaved runs instead,
  so that no process is left with most of them.
* **The two editions of a classroom notebook.** ``{course-notebook} STEM`` (a directive, at the
  top of a chapter page) links first the student notebook (``notebooks/STEM.ipynb`` without its
  solution cells) and then the instructor's notebook (with the solutions, labelled so); the
  instructor's link is left out of a build with ``hide_solutions`` (the student edition of the
  book).  When the build ends, ``book/editions.py`` writes both editions of every classroom
  notebook (and of the build-it-yourself notebooks, ``notebooks/build/``) into
  ``notebooks/student/`` and ``notebooks/instructor/`` of the HTML output.
"""
from __future__ import annotations

import html as _html
import importlib.util
import os
import pathlib
import re

from docutils import nodes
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


def _generate_pages(app):
    script = pathlib.Path(app.srcdir) / "book" / "generate_pages.py"
    spec = importlib.util.spec_from_file_location("wecode_generate_pages", script)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    for path in module.main():
        logger.info("wecode: generated %s", path.relative_to(app.srcdir))


def _load_book_script(app, name: str):
    script = pathlib.Path(app.srcdir) / "book" / f"{name}.py"
    spec = importlib.util.spec_from_file_location(f"wecode_{name}", script)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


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
    editions = _load_book_script(app, "editions")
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


def _jobs() -> int:
    """Processes for reading the book: ``$WECODE_BOOK_JOBS``, else the cores (at most 4)."""
    value = os.environ.get("WECODE_BOOK_JOBS", "")
    if value:
        try:
            jobs = int(value)
        except ValueError:
            jobs = 0
        if jobs < 1:
            raise ValueError(f"WECODE_BOOK_JOBS must be a whole number >= 1, got {value!r}")
        return jobs
    return max(1, min(4, len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity")
                      else os.cpu_count() or 1))


#: Extensions that Jupyter Book loads, that keep no state while pages are read and that do not
#: declare so themselves.
_READ_SAFE = ("sphinx_multitoc_numbering", "sphinx_jupyterbook_latex")


def _declare_read_safe(app):
    for name in _READ_SAFE:
        ext = app.extensions.get(name)
        if ext is not None and ext.parallel_read_safe is None:
            ext.parallel_read_safe = True


def _interleaved_chunks(make_chunks):
    """Sphinx's ``make_chunks``, but at least four runs per process, each taking every n-th page
    (neighbouring pages, e.g. the chapters of one part, go to different runs)."""
    def chunks(arguments, nproc, maxbatch=10):
        n = max(len(make_chunks(arguments, nproc, maxbatch)), min(len(arguments), 4 * nproc))
        return [list(arguments[i::n]) for i in range(n)]
    chunks.wrapped = make_chunks
    return chunks


def _parallel_reading(app):
    if getattr(app, "parallel", 1) <= 1:
        app.parallel = _jobs()
    import sphinx.builders

    if app.parallel > 1 and not hasattr(sphinx.builders.make_chunks, "wrapped"):
        sphinx.builders.make_chunks = _interleaved_chunks(sphinx.builders.make_chunks)


def setup(app):
    _parallel_reading(app)
    app.connect("config-inited", _static_path)
    app.connect("builder-inited", _generate_pages)
    app.connect("builder-inited", _declare_read_safe)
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
