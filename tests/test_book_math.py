"""Math is typeset when the book is built (``book/_ext/wecode_math.py``), and a TeX error fails
the build naming the page, the line and the macro.

The build test copies one chapter page into a temporary Jupyter Book that reuses the book's
``_config.yml`` (its math, MyST and theme settings; only ``wecode_math`` of ``book/_ext``,
without execution) and puts an undefined macro and a ``\\tag`` inside ``aligned`` into it: the
build must fail, naming those two equations only, and typeset every other equation of the page.
It runs with no ``node`` on PATH: KaTeX comes from PyPI (the ``book`` extra) and runs in QuickJS.
"""
from __future__ import annotations

import os
import pathlib
import re
import shutil
import subprocess
import sys

import pytest

from helpers import load_script

ROOT = pathlib.Path(__file__).resolve().parents[1]
PAGE = ROOT / "book" / "hawt" / "3_12_drag_and_blade_number.md"


@pytest.fixture(scope="module")
def math_ext():
    for module in ("sphinx", "quickjs", "djangocms_katex"):     # the `book` extra
        pytest.importorskip(module)
    return load_script("book/_ext/wecode_math.py")


@pytest.mark.parametrize("tex, where", [
    (r"\begin{aligned} a &= b \\ c &= d \end{aligned} \tag{3.1}", None),
    (r"\begin{aligned} a &= b \\ c &= d \tag{3.1} \end{aligned}", "aligned"),
    (r"\begin{split} a &= b \tag{3.1} \end{split}", "split"),
    (r"\left[\begin{aligned} a \end{aligned}\right] \begin{split} b \tag{2} \end{split}", "split"),
    (r"x = 1 \tag{4.2}", None),
])
def test_tag_inside_a_multiline_block_is_found(math_ext, tex, where):
    assert math_ext.tag_inside_block(tex) == where


def test_katex_from_pypi_is_0_16_or_newer_with_its_style_sheet_and_fonts(math_ext):
    """The script that renders and the style sheet that lays the HTML out are of one KaTeX
    release, 0.16 or newer, and every font the style sheet names is there to be served."""
    version = math_ext.katex_version()
    css = (math_ext.KATEX / "katex.min.css").read_text("utf-8")
    assert re.search(r'\.katex-version:after\{content:"([^"]+)"', css).group(1) == version
    assert tuple(int(n) for n in version.split(".")[:2]) >= (0, 16), version
    fonts = set(re.findall(r"url\((fonts/[^)]+)\)", css))
    assert len({f for f in fonts if f.endswith(".woff2")}) == 20
    assert all((math_ext.KATEX / f).is_file() for f in fonts)


def test_jot_between_the_lines_of_aligned_not_below_the_last(math_ext):
    """As in LaTeX, ``\\jot`` (3 pt, 0.3 em) is added between the lines of ``aligned``, not
    below the last one: one line is as tall as in ``array`` (which adds no jot), two lines one
    jot taller (KaTeX 0.16.40 adds it below the last line too; wecode_math applies the fix)."""
    def extent(tex):     # KaTeX's strut: height plus depth of the whole equation, in em
        return float(re.search(r'class="strut" style="height:([\d.]+)em',
                               math_ext.render(tex, True)).group(1))
    one, two = "a", r"a \\ b"
    assert extent(rf"\begin{{aligned}}{one}\end{{aligned}}") == pytest.approx(
        extent(rf"\begin{{array}}{{l}}{one}\end{{array}}"), abs=1e-3)
    assert extent(rf"\begin{{aligned}}{two}\end{{aligned}}") == pytest.approx(
        extent(rf"\begin{{array}}{{l}}{two}\end{{array}}") + 0.3, abs=1e-3)


def test_katex_renders_html_and_mathml_with_the_tex(math_ext):
    out = math_ext.render(r"C_P = \frac{16}{27} \tag{3.131}", True)
    assert 'class="katex-display"' in out and 'class="katex-html"' in out
    assert '<math xmlns="http://www.w3.org/1998/Math/MathML" display="block">' in out
    assert r'<annotation encoding="application/x-tex">C_P = \frac{16}{27} \tag{3.131}' in out
    assert 'class="tag"' in out and "3.131" in out
    with pytest.raises(math_ext.EquationError, match=r"Undefined control sequence: \\nosuch"):
        math_ext.render(r"\nosuch x", True)


def _tiny_book(tmp: pathlib.Path) -> pathlib.Path:
    """The book's _config.yml for a book of one copy of PAGE (no execution, only
    ``wecode_math`` of book/_ext); paths that point into the book made absolute."""
    import yaml

    tmp.mkdir(parents=True, exist_ok=True)
    config = yaml.safe_load((ROOT / "_config.yml").read_text("utf-8"))
    config["execute"] = {"execute_notebooks": "off"}
    config["only_build_toc_files"] = True
    config["bibtex_bibfiles"] = [str(ROOT / f) for f in config.get("bibtex_bibfiles", [])]
    sphinx = config["sphinx"]
    sphinx["local_extensions"] = {"wecode_math": str(ROOT / "book" / "_ext")}
    sphinx["config"]["html_static_path"] = [str(ROOT / p)
                                            for p in sphinx["config"]["html_static_path"]]
    sphinx["config"]["nitpicky"] = False       # the copies refer to pages not in this book
    (tmp / "_config.yml").write_text(yaml.safe_dump(config), "utf-8")
    (tmp / "_toc.yml").write_text("format: jb-book\nroot: broken\n", "utf-8")
    return tmp


def test_an_undefined_macro_fails_the_build_naming_page_line_and_macro(math_ext, tmp_path):
    book = _tiny_book(tmp_path / "book")
    text = PAGE.read_text("utf-8")
    lines = text.splitlines()
    # after the first paragraph of prose: two broken display equations
    at = next(i for i, line in enumerate(lines) if i > 5 and line.startswith("$$")) - 1
    broken = lines[:at] + ["", "$$", r"P = \wecodeNoSuchMacro{x}", "$$", "",
                           "$$", r"\begin{aligned} a &= b \tag{9.9} \end{aligned}", "$$", ""
                           ] + lines[at:]
    (book / "broken.md").write_text("\n".join(broken) + "\n", "utf-8")
    jb = pathlib.Path(sys.executable).with_name("jupyter-book")
    path = str(jb.parent)           # the virtual environment's commands, no node
    assert shutil.which("node", path=path) is None
    # No -W: the extension itself fails the build (make book adds -W for every other warning).
    done = subprocess.run([str(jb), "build", str(book), "--quiet"], capture_output=True,
                          text=True, timeout=600, env=dict(os.environ, PATH=path))
    out = done.stdout + done.stderr
    assert done.returncode != 0, out[-3000:]
    failed = re.search(r"KaTeX could not typeset (\d+) equation\(s\):\n((?:  .*\n?)+)", out)
    assert failed, out[-3000:]
    listed = failed.group(2).strip().splitlines()
    assert failed.group(1) == "2" and len(listed) == 2, listed
    assert re.search(rf"broken\.md:{at + 2}: .*Undefined control sequence: \\wecodeNoSuchMacro",
                     listed[0]), listed
    assert re.search(rf"broken\.md:{at + 6}: \\tag inside aligned", listed[1]), listed
    # ... and the build also warns at the equations (for an editor's problem list)
    assert re.search(r"broken\.md:\d+: WARNING: KaTeX could not typeset an equation", out)
    # Every other equation of the page is typeset (HTML, MathML and TeX), with KaTeX's style
    # sheet and fonts in the build's _static.
    page = (book / "_build" / "html" / "broken.html").read_text("utf-8")
    blocks, inline = page.count('<div class="math notranslate'), page.count('<span class="math ')
    assert blocks > 2 and inline > 10
    assert page.count('<span class="katex-display">') == blocks - 2
    assert page.count('<annotation encoding="application/x-tex">') == blocks - 2 + inline
    assert page.count(f'class="{math_ext.ERROR_CLASS}"') == 2
    static = book / "_build" / "html" / "_static" / "katex"
    assert re.search(r'<link [^>]*href="_static/katex/katex\.min\.css', page)
    assert (static / "katex.min.css").is_file()
    assert (static / "fonts" / "KaTeX_Main-Regular.woff2").is_file()


@pytest.mark.parametrize("tex, wrapped", [
    (r"a = b", r"a = b"),
    (r"\begin{aligned} a &= b \\ c &= d \end{aligned} \tag{3.1}",
     r"\begin{aligned} a &= b \\ c &= d \end{aligned} \tag{3.1}"),
    # Sphinx's ``.. math::`` style (the package's docstrings): lines without an environment
    ("S &= S_i \\\\\nM &= M_i \\tag{4.34}",
     "\\begin{aligned}S &= S_i \\\\\nM &= M_i \\end{aligned}\\tag{4.34}"),
    (r"x = 10\,\% \text{ and } \& y", r"x = 10\,\% \text{ and } \& y"),
    ("a = b\n\nc = d", r"\begin{gathered}a = b \\ c = d\end{gathered}"),
])
def test_multiline_equations_without_environment_are_aligned(math_ext, tex, wrapped):
    assert math_ext.wrap_display(tex) == wrapped
    assert math_ext.tag_inside_block(math_ext.wrap_display(tex)) is None


def test_the_equation_is_grouped_apart_from_its_number(math_ext):
    html = ('<span class="katex-display"><span class="katex"><span class="katex-mathml">M'
            '</span><span class="katex-html" aria-hidden="true"><span class="base">a</span>'
            '<span class="base">b</span><span class="tag">(1)</span></span></span></span>')
    grouped = math_ext.group_equation(html)
    assert ('<span class="katex-html" aria-hidden="true"><span class="wecode-eq">'
            '<span class="base">a</span><span class="base">b</span></span>'
            '<span class="tag">(1)</span>') in grouped
    untagged = html.replace('<span class="tag">(1)</span>', "")
    assert math_ext.group_equation(untagged).endswith(
        '<span class="base">b</span></span></span></span></span>')


def test_the_sidebar_toggles_get_names():
    """The theme's sidebar ``<summary>`` toggles (an icon only) are named after their section
    (book/_ext/wecode_book.py; axe's summary-name), whether the theme returns soup or text."""
    bs4 = pytest.importorskip("bs4")
    pytest.importorskip("sphinx")          # the extension needs Sphinx (make test-min has none)
    ext = load_script("book/_ext/wecode_book.py")
    html = ('<ul><li class="toctree-l1 has-children"><a class="reference internal" href="x.html">'
            '3.10 Rotor <em>design</em></a><details><summary><span class="toctree-toggle" '
            'role="presentation"><i class="fa-solid fa-chevron-down"></i></span></summary>'
            '<ul><li><a href="y.html">y</a></li></ul></details></li></ul>')
    for theme_returns in (lambda **kw: bs4.BeautifulSoup(html, "html.parser"), lambda **kw: html):
        context = {"generate_toctree_html": theme_returns}
        ext._name_sidebar_toggles(None, "page", "page.html", context, None)
        out = str(context["generate_toctree_html"](kind="sidebar", startdepth=0))
        assert '<summary aria-label="Sections of 3.10 Rotor design">' in out, out
