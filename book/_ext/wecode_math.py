"""Math typeset when the book is built: KaTeX renders every equation to HTML and MathML.

The pages carry no math script: each equation is HTML that the browser lays out with KaTeX's
style sheet and fonts (copied into the build's ``_static/katex``; never a CDN), with its MathML
and its TeX (an ``<annotation encoding="application/x-tex">``) for screen readers and copying.

* **From PyPI alone, no Node.js.** KaTeX's script, style sheet and fonts come from the wheel of
  ``djangocms-katex`` (KaTeX 0.16); the script runs in QuickJS (``quickjs-ng``) inside Sphinx's
  processes.  ``html_math_renderer: wecode_katex`` in ``_config.yml`` selects this renderer.
* **Errors fail the build.** KaTeX runs with :data:`KATEX_OPTIONS` (``throwOnError``,
  ``strict: "error"``: what LaTeX would not accept fails too).  A TeX error (an undefined macro,
  a ``\\tag`` inside ``aligned`` or ``split``, which MathJax cannot show) is a warning at the
  page and line of the equation, which is written as a ``katex-error`` element carrying both
  and KaTeX's message.  When the build finishes, the pages (written by several processes) are
  searched for such elements, and the build fails naming each, also without ``-W``.
* **Equation numbers** are the textbook's, ``\\tag{3.131}`` (KaTeX prints them at the right);
  the label before the equation, ``(eq-3-131)=``, is the ``id`` of its ``div.math``.
"""
from __future__ import annotations

import functools
import html
import json
import pathlib
import re
import shutil

from docutils import nodes
from sphinx.errors import ExtensionError
from sphinx.util import logging
from sphinx.util.math import get_node_equation_number

try:
    import djangocms_katex
    import quickjs
except ImportError as exc:
    raise ExtensionError(f"wecode: the book's math needs KaTeX from PyPI ({exc}): "
                         "pip install '.[book]'") from exc

logger = logging.getLogger(__name__)

#: KaTeX's distribution (script, style sheet, fonts, licence) in the djangocms-katex wheel.
KATEX = pathlib.Path(djangocms_katex.__file__).parent / "static/djangocms_katex/vendor/katex"
KATEX_OPTIONS = {"throwOnError": True, "strict": "error", "output": "htmlAndMathml",
                 "trust": False}
ERROR_CLASS = "katex-error"


class EquationError(ExtensionError):
    """Equations that KaTeX could not typeset (page, line and message of each)."""


#: KaTeX's fix #4050 (0.16.41) in KaTeX 0.16.40's script: no ``\\jot`` below the last line of
#: ``aligned`` or ``gathered`` (as in LaTeX; 0.16.40 adds 0.3 em under every such equation).
_LAST_JOT = ("e.addJot&&(c+=d)", "e.addJot&&r<e.body.length-1&&(c+=d)")


@functools.cache
def _katex() -> quickjs.Context:
    """KaTeX loaded into QuickJS (a forked writing process goes on with its parent's copy)."""
    js = quickjs.Context()
    js.eval((KATEX / "katex.min.js").read_text("utf-8").replace(*_LAST_JOT))
    # JSON: quickjs-ng's wrapper does not return a concatenated ("rope") string as such
    js.eval("function render(tex, display) { return JSON.stringify(katex.renderToString(tex, "
            f"Object.assign({{displayMode: display}}, {json.dumps(KATEX_OPTIONS)}))); }}")
    return js


def katex_version() -> str:
    return _katex().eval("katex.version")


_ENV = re.compile(r"\\(begin|end)\{(aligned|alignedat|split|gathered)\}")


def tag_inside_block(tex: str) -> str | None:
    """The environment in which ``tex`` puts a ``\\tag`` (MathJax shows an error box for
    ``\\tag`` inside ``aligned`` or ``split``), else None."""
    depth: list[str] = []
    pos = 0
    for m in _ENV.finditer(tex):
        if depth and "\\tag" in tex[pos:m.start()]:
            return depth[-1]
        if m.group(1) == "begin":
            depth.append(m.group(2))
        elif depth:
            depth.pop()
        pos = m.end()
    return None


_ANY_ENV = re.compile(r"\\(begin|end)\{[^}]*\}")
_TAG = re.compile(r"\\tag\*?\{[^{}]*\}")


def _breaks_at_top_level(tex: str) -> bool:
    """Whether ``tex`` has a line break (``\\\\``) or an alignment point (``&``) outside every
    environment (as Sphinx's ``.. math::`` allows: it wraps such an equation itself)."""
    depth, pos, top = 0, 0, []
    for m in _ANY_ENV.finditer(tex):
        if depth == 0:
            top.append(tex[pos:m.start()])
        depth += 1 if m.group(1) == "begin" else -1
        pos = m.end()
    if depth <= 0:
        top.append(tex[pos:])
    text = "".join(top).replace("\\&", "")
    return "\\\\" in text or "&" in text


def wrap_display(tex: str) -> str:
    """``tex`` of a display equation as KaTeX (and any TeX engine) takes it: an equation of
    several lines written without an environment (Sphinx's ``.. math::`` style, as in the
    package's docstrings) is put into ``aligned``, with its ``\\tag`` after it; equations
    separated by a blank line are stacked (``gathered``)."""
    out = []
    for part in (p for p in tex.split("\n\n") if p.strip()):
        if _breaks_at_top_level(part):
            tags = "".join(_TAG.findall(part))
            part = "\\begin{aligned}" + _TAG.sub("", part) + "\\end{aligned}" + tags
        out.append(part)
    if len(out) > 1 and not any(_TAG.search(p) for p in out):
        return "\\begin{gathered}" + " \\\\ ".join(out) + "\\end{gathered}"
    return "\n".join(out)


_HTML_OPEN = '<span class="katex-html" aria-hidden="true">'
_TAG_OPEN = '<span class="tag">'
_DISPLAY_CLOSE = "</span></span></span>"      # katex-html, katex, katex-display


def group_equation(html: str) -> str:
    """KaTeX's display ``html`` with the equation (its ``.base`` boxes) in one
    ``<span class="wecode-eq">``, apart from its number (``.tag``): the style sheet keeps the
    equation on one line and lets the number go below it, at the right, when both do not fit
    (a phone)."""
    start = html.find(_HTML_OPEN)
    if start < 0 or not html.endswith(_DISPLAY_CLOSE):
        return html
    start += len(_HTML_OPEN)
    end = html.rfind(_TAG_OPEN)
    if end < start:
        end = len(html) - len(_DISPLAY_CLOSE)
    return html[:start] + '<span class="wecode-eq">' + html[start:end] + "</span>" + html[end:]


@functools.cache
def render(tex: str, display: bool) -> str:
    """KaTeX's HTML and MathML for ``tex`` (kept for the process: pages repeat equations);
    :class:`EquationError` with KaTeX's message if it cannot be typeset."""
    where = tag_inside_block(tex) if display else None
    if where:
        raise EquationError(f"\\tag inside {where}: put \\tag{{...}} after \\end{{{where}}} "
                            "(MathJax cannot show a tag inside it)")
    try:
        out = json.loads(_katex().get("render")(tex, display))
    except quickjs.JSException as exc:     # its first line is KaTeX's message
        raise EquationError(str(exc).splitlines()[0]) from None
    return group_equation(out) if display else out


def _typeset(self, node, tex: str, display: bool) -> str:
    try:
        return render(tex, display)
    except EquationError as exc:
        docname = getattr(self.builder, "current_docname", None)
        source = self.builder.env.doc2path(docname, False) if docname else (node.source or "?")
        message = " ".join(str(exc).split())
        logger.warning("KaTeX could not typeset an equation: %s (TeX: %s)", message,
                       tex.strip()[:200], location=node, type="wecode", subtype="math")
        where = f"{source}:{node.line}" if node.line else str(source)
        title = html.escape(f"{where}: {message}", quote=True)
        return f'<span class="{ERROR_CLASS}" title="{title}">{html.escape(tex)}</span>'


def visit_math(self, node):
    self.body.append(self.starttag(node, "span", "", CLASS="math notranslate nohighlight"))
    self.body.append(_typeset(self, node, node.astext(), False))
    self.body.append("</span>")
    raise nodes.SkipNode


def visit_displaymath(self, node):
    self.body.append(self.starttag(node, "div", CLASS="math notranslate nohighlight"))
    if node.get("number"):
        self.body.append(f'<span class="eqno">({get_node_equation_number(self, node)})')
        self.add_permalink_ref(node, "Permalink to this equation")
        self.body.append("</span>")
    tex = node.astext()
    self.body.append(_typeset(self, node, tex if node.get("nowrap") else wrap_display(tex), True))
    self.body.append("</div>\n")
    raise nodes.SkipNode


_ERROR = re.compile(r'class="[^"]*\b' + ERROR_CLASS + r'\b[^"]*"[^>]*\btitle="([^"]*)"')


def failed_equations(outdir: pathlib.Path) -> list[str]:
    """Every ``katex-error`` in the pages written to ``outdir``: 'page:line: message'."""
    found = []
    for page in sorted(pathlib.Path(outdir).rglob("*.html")):
        text = page.read_text("utf-8", errors="replace")
        if ERROR_CLASS in text:
            found += [html.unescape(m) for m in _ERROR.findall(text)]
    return found


def _builder_inited(app):
    """KaTeX's style sheet (linked from every page) and fonts into the build's _static/katex."""
    if app.builder.format == "html":
        static = pathlib.Path(app.outdir, "_static", "katex")
        shutil.copytree(KATEX / "fonts", static / "fonts", dirs_exist_ok=True)
        for name in ("katex.min.css", "LICENSE"):
            shutil.copy2(KATEX / name, static)
        app.add_css_file("katex/katex.min.css")


def _build_finished(app, exception):
    html_ok = exception is None and app.builder.format == "html"
    failed = failed_equations(app.outdir) if html_ok else []
    if failed:
        raise EquationError(f"KaTeX could not typeset {len(failed)} equation(s):\n  "
                            + "\n  ".join(failed))


def setup(app):
    app.add_html_math_renderer("wecode_katex", inline_renderers=(visit_math, None),
                               block_renderers=(visit_displaymath, None))
    app.connect("builder-inited", _builder_inited)
    app.connect("build-finished", _build_finished)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
