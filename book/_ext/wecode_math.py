"""Math typeset when the book is built: KaTeX (from npm) renders every equation to HTML and MathML.

The pages carry no math script: each equation is HTML that the browser lays out with KaTeX's
style sheet and fonts (``book/_static/katex``, copied there by ``make book`` from the npm package
``katex``; never a CDN), with its MathML and its TeX (a ``<annotation encoding="application/x-tex">``)
for screen readers and for copying.

* **Rendering.** ``sphinxcontrib-katex`` (loaded in ``_config.yml``, ``katex_prerender: true``)
  adds KaTeX's style sheet and runs KaTeX in a Node.js server.  Its own prerender path renders
  with fixed options that never fail (``throwOnError: false``), so this extension registers its
  own HTML math renderer, ``wecode_katex`` (``html_math_renderer`` in ``_config.yml``), which asks
  the same server with ``throwOnError: true``, ``strict: "error"`` and
  ``output: "htmlAndMathml"``.  One server per process (Sphinx writes pages in forked
  processes, and a server's socket must not be shared between them).
* **Errors fail the build.** A TeX error (an undefined macro, a LaTeX-incompatible input, a
  ``\\tag`` inside ``aligned`` or ``split``, which MathJax cannot show) is a warning at the
  page and line of the equation, and the equation is written as a ``katex-error`` element
  carrying the page, the line and KaTeX's message.  When the build finishes, the written pages
  are searched for such elements and the build fails with an :class:`EquationError` naming
  every page, line and message, also without ``-W``.
* **Equation numbers.** The book numbers equations with the textbook's numbers, ``\\tag{...}``
  (KaTeX prints the tag at the right); the label written before the equation, ``(eq-3-131)=``,
  becomes the ``id`` of the equation's ``div.math``, so ``#eq-3-131`` links to it.
* **Without the local KaTeX** (a plain ``jupyter-book build .`` before ``make book``) the build
  stops at once and says how to install it; without Node.js likewise.
"""
from __future__ import annotations

import atexit
import html
import json
import os
import pathlib
import re
import shutil

from docutils import nodes
from sphinx.errors import ExtensionError
from sphinx.util import logging

logger = logging.getLogger(__name__)

#: Where ``make book`` puts KaTeX's distribution (from the npm package's ``dist`` folder),
#: relative to the book's root: ``katex/`` in one of the ``html_static_path`` folders.
#: KATEX_VERSION in the Makefile says which version.
KATEX_DIR = "book/_static/katex"

#: KaTeX's options for every equation.  ``strict: "error"``: what LaTeX would not accept either
#: fails (e.g. ``\\\\`` at the top level of a display equation), so the TeX stays portable.
KATEX_OPTIONS = {"throwOnError": True, "strict": "error", "output": "htmlAndMathml",
                 "trust": False}

#: Seconds one equation may take, and the server to start (the machine may be loaded).
RENDER_TIMEOUT = 60.0
STARTUP_TIMEOUT = 60.0

#: The class of the element written in place of an equation that failed.
ERROR_CLASS = "katex-error"

_MISSING = ("wecode: KaTeX is not installed for the book ({path} is missing). `make book` "
            "installs it from npm (KATEX_VERSION in the Makefile); without make: npm install "
            "--prefix .cache/npm katex@0.16 && cp -r .cache/npm/node_modules/katex/dist "
            "book/_static/katex")
_NO_NODE = ("wecode: the book typesets its math with KaTeX in Node.js, and `node` is not on "
            "PATH: install Node.js (and npm)")


class EquationError(ExtensionError):
    """Equations that KaTeX could not typeset (page, line and message of each)."""


def _katex():
    from sphinxcontrib import katex

    return katex


_servers: dict[int, object] = {}

#: Node.js runs sphinxcontrib-katex's server script after this line, which ends the server when
#: its standard input closes: when the process that started it has ended (Sphinx's writing
#: processes end without running ``atexit``).
_WATCH_PARENT = "process.stdin.on('end', () => process.exit(0)); process.stdin.resume(); "


def _server_class():
    katex = _katex()  # noqa: F841  (raises if KaTeX is not installed)

    class Server(katex.KaTeXServer):
        @classmethod
        def build_command(cls, socket=None, port=None):
            cmd = super().build_command(socket=socket, port=port)
            assert cmd[1] == katex.SCRIPT_PATH
            script = _WATCH_PARENT + f"require({json.dumps(katex.SCRIPT_PATH)});"
            return [cmd[0], "-e", script, "--", *cmd[2:]]

        @classmethod
        def start_server_process(cls, rundir, timeout):
            # As sphinxcontrib-katex's, but the socket file appears before the server listens
            # on it: a connection refused then is tried again.
            import socket
            import subprocess
            import time

            timeout = max(timeout, STARTUP_TIMEOUT)
            path = rundir / "katex.sock"
            process = subprocess.Popen(cls.build_command(socket=path), stdin=subprocess.PIPE,
                                       stdout=subprocess.DEVNULL, cwd=rundir)
            end = time.monotonic() + timeout
            while True:
                if process.poll() is not None:
                    raise EquationError(f"the KaTeX server ended at once ({process.returncode})")
                if path.is_socket():
                    sock = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
                    try:
                        sock.connect(str(path))
                        return process, sock
                    except (ConnectionRefusedError, FileNotFoundError):
                        sock.close()
                if time.monotonic() > end:
                    process.kill()
                    raise cls.timeout_error(timeout)
                time.sleep(0.005)

    Server.katex_path = katex.KaTeXServer.katex_path
    return Server


def _server():
    """This process's KaTeX server (started on first use)."""
    pid = os.getpid()
    if pid not in _servers:
        _servers.clear()               # a forked process must not use its parent's socket
        server = _server_class().start()
        atexit.unregister(_katex().KaTeXServer.terminate)
        atexit.register(_stop_servers)
        _servers[pid] = server
    return _servers[pid]


def _stop_servers():
    for pid, server in list(_servers.items()):
        if pid == os.getpid():
            server.terminate()
    _servers.clear()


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
    parts = [p for p in tex.split("\n\n") if p.strip()]
    out = []
    for part in parts:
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


def render(tex: str, display: bool) -> str:
    """KaTeX's HTML and MathML for ``tex``; :class:`EquationError` with KaTeX's message if it
    cannot be typeset."""
    where = tag_inside_block(tex) if display else None
    if where:
        raise EquationError(f"\\tag inside {where}: put \\tag{{...}} after \\end{{{where}}} "
                            "(MathJax cannot show a tag inside it)")
    katex = _katex()  # noqa: F841  (raises if KaTeX is not installed)
    request = {"latex": tex, "katex_options": dict(KATEX_OPTIONS, displayMode=display)}
    try:
        response = _server().render(request, RENDER_TIMEOUT)
    except OSError as exc:     # socket.timeout is an OSError
        raise EquationError(f"KaTeX did not answer ({exc!r})") from exc
    if "html" in response:
        return group_equation(response["html"]) if display else response["html"]
    raise EquationError(response.get("error", "unknown answer from KaTeX"))


def _source(self, node) -> str:
    """'page:line' of ``node`` (the page's source file, relative to the book's root)."""
    docname = getattr(self.builder, "current_docname", None)
    source = self.builder.env.doc2path(docname, False) if docname else (node.source or "?")
    return f"{source}:{node.line}" if node.line else str(source)


def _typeset(self, node, tex: str, display: bool) -> str:
    try:
        return render(tex, display)
    except EquationError as exc:
        where = _source(self, node)
        message = " ".join(str(exc).split())
        logger.warning("KaTeX could not typeset an equation: %s (TeX: %s)", message,
                       tex.strip()[:200], location=node, type="wecode", subtype="math")
        title = html.escape(f"{where}: {message}", quote=True)
        return (f'<span class="{ERROR_CLASS}" title="{title}">'
                f"{html.escape(tex)}</span>")


def visit_math(self, node):
    self.body.append(self.starttag(node, "span", "", CLASS="math notranslate nohighlight"))
    self.body.append(_typeset(self, node, node.astext(), False))
    self.body.append("</span>")
    raise nodes.SkipNode


def visit_displaymath(self, node):
    self.body.append(self.starttag(node, "div", CLASS="math notranslate nohighlight"))
    if node.get("number"):
        number = _katex().get_node_equation_number(self, node)
        self.body.append(f'<span class="eqno">({number})')
        self.add_permalink_ref(node, "Permalink to this equation")
        self.body.append("</span>")
    tex = node.astext()
    self.body.append(_typeset(self, node, tex if node.get("nowrap") else wrap_display(tex), True))
    self.body.append("</div>\n")
    raise nodes.SkipNode


def find_katex(confdir, static_paths) -> pathlib.Path | None:
    """The folder ``katex`` (with ``katex.min.js`` and ``katex.min.css``) in one of the
    ``html_static_path`` folders (relative to ``confdir``), else None."""
    for folder in static_paths:
        katex_dir = pathlib.Path(confdir, folder, "katex")
        if (katex_dir / "katex.min.js").is_file() and (katex_dir / "katex.min.css").is_file():
            return katex_dir
    return None


def _config_inited(app, config):
    """Point sphinxcontrib-katex at the local KaTeX (its style sheet, and the script its server
    runs); stop with a clear message if KaTeX or Node.js is missing."""
    katex_dir = find_katex(app.confdir, config.html_static_path)
    if katex_dir is None:
        raise ExtensionError(_MISSING.format(path=f"{KATEX_DIR}/katex.min.js"))
    if shutil.which(_katex().NODEJS_BINARY) is None:
        raise ExtensionError(_NO_NODE)
    config.katex_js_path = str(katex_dir / "katex.min.js")
    config.katex_css_path = "katex/katex.min.css"     # from html_static_path
    config.katex_prerender = True


def _builder_inited(app):
    if app.builder.format == "html":
        _katex().KaTeXServer.katex_path = app.config.katex_js_path


_ERROR = re.compile(r'class="[^"]*\b' + ERROR_CLASS + r'\b[^"]*"[^>]*\btitle="([^"]*)"')


def failed_equations(outdir: pathlib.Path) -> list[str]:
    """Every ``katex-error`` in the pages written to ``outdir``: 'page:line: message'."""
    found = []
    for page in sorted(pathlib.Path(outdir).rglob("*.html")):
        text = page.read_text("utf-8", errors="replace")
        if ERROR_CLASS in text:
            found += [html.unescape(m) for m in _ERROR.findall(text)]
    return found


def _build_finished(app, exception):
    _stop_servers()
    if exception is not None or app.builder.format != "html":
        return
    failed = failed_equations(pathlib.Path(app.outdir))
    if failed:
        raise EquationError(f"KaTeX could not typeset {len(failed)} equation(s):\n  "
                            + "\n  ".join(failed))


def setup(app):
    app.setup_extension("sphinxcontrib.katex")
    app.add_html_math_renderer("wecode_katex", inline_renderers=(visit_math, None),
                               block_renderers=(visit_displaymath, None))
    app.connect("config-inited", _config_inited)
    app.connect("builder-inited", _builder_inited, priority=600)  # after sphinxcontrib-katex
    app.connect("build-finished", _build_finished, priority=400)  # before it removes its files
    return {"parallel_read_safe": True, "parallel_write_safe": True}
