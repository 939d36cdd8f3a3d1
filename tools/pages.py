"""The generated reference pages of the book: the Equation index, the Test sources, the Errata.

The pages ``book/equation_index.md``, ``book/reference/test_sources.md`` and ``book/errata.md``
hold their title and a directive, ``{wecode-page} equation-index`` (``book/_ext/wecode_book.py``),
which renders the text made here when the book is read: nothing is written into the sources.

* the Equation index: every numbered equation of the seed with its title, the function that
  implements it, its section and the tests that check it (found from the
  ``@pytest.mark.equation(...)`` marks in ``tests/``), or "not implemented yet";
* the Test sources: the source of each of those tests under its own label, so that the Equation
  index links every test name to its code (works offline, from file://);
* the Errata: the printed equations that fail a check, from :func:`wecode.errata.all_errata`.
"""

import ast
import dataclasses
import functools
import pathlib
import re

import wecode
from wecode.errata import all_errata

ROOT = pathlib.Path(__file__).resolve().parents[1]


@dataclasses.dataclass(frozen=True)
class MarkedTest:
    """A test function carrying ``@pytest.mark.equation(...)`` or ``@pytest.mark.bad_input(...)``."""

    path: str        #: path from the repository root, e.g. ``tests/test_hawt_bem.py``
    name: str        #: ``test_x`` or ``TestClass::test_x``
    first_line: int  #: first line of the test (its first decorator)
    last_line: int   #: last line of the test
    kind: str        #: "equation" (an independent check) or "bad_input"
    numbers: tuple   #: the equation numbers of the mark(s)

    @property
    def node_id(self) -> str:
        return f"{self.path}::{self.name}"

    @property
    def label(self) -> str:
        """The label of the test's listing on the Test sources page."""
        stem = pathlib.PurePosixPath(self.path).stem
        return f"test-{stem}-{self.name.replace('::', '-')}".lower()


def _marks(node, kind):
    for dec in getattr(node, "decorator_list", []):
        if (isinstance(dec, ast.Call) and isinstance(dec.func, ast.Attribute)
                and dec.func.attr == kind):
            for arg in dec.args:
                if isinstance(arg, ast.Constant) and isinstance(arg.value, str):
                    yield arg.value


@functools.lru_cache(maxsize=None)
def marked_tests(tests_dir: pathlib.Path = ROOT / "tests") -> list[MarkedTest]:
    """Every test function with an ``equation`` or ``bad_input`` mark, in file order."""
    found = []

    def add(rel, name, fn, extra_marks, owner=None):
        first = min([d.lineno for d in fn.decorator_list] + [fn.lineno])
        for kind in ("equation", "bad_input"):
            numbers = tuple(extra_marks.get(kind, ())) + tuple(_marks(fn, kind))
            if numbers:
                found.append(MarkedTest(rel, name, first, fn.end_lineno, kind, numbers))

    for path in sorted(tests_dir.rglob("test_*.py")):
        rel = path.relative_to(ROOT).as_posix()
        tree = ast.parse(path.read_text(encoding="utf-8"))
        for node in tree.body:
            if isinstance(node, ast.ClassDef):
                cls = {k: list(_marks(node, k)) for k in ("equation", "bad_input")}
                for item in node.body:
                    if isinstance(item, ast.FunctionDef) and item.name.startswith("test"):
                        add(rel, f"{node.name}::{item.name}", item, cls)
            elif isinstance(node, ast.FunctionDef) and node.name.startswith("test"):
                add(rel, node.name, node, {})
    return found


def equation_tests(tests_dir: pathlib.Path = ROOT / "tests",
                   kind: str = "equation") -> dict[str, list[str]]:
    """Map equation number -> node ids of the tests marked ``kind`` for it.

    ``kind="equation"`` (default): the independent checks; ``"bad_input"``: the tests that only
    check that bad input raises or warns (listed on the Equation index, not counted).
    """
    found: dict[str, list[str]] = {}
    for t in marked_tests(tests_dir):
        if t.kind == kind:
            for n in t.numbers:
                found.setdefault(n, []).append(t.node_id)
    return found


def equation_labels(book_dir: pathlib.Path = ROOT / "book") -> set[str]:
    """Equation numbers that a chapter labels with ``(eq-3-145)=`` or shows with ``{equation}``."""
    found = set()
    for path in book_dir.rglob("*.md"):
        for m in re.finditer(r"^[ \t>]*(?:\(eq-|`{3,}\{equation\}[ \t]+)(\d+)[-.](\d+[ab]?)\)?=?[ \t]*$",
                             path.read_text("utf-8"), re.M):
            found.add(f"{m.group(1)}.{m.group(2)}")
    return found


def public_name(e) -> str:
    """The public name of an equation's function: in its topic module (``wecode.hawt.x``), or
    ``wecode.x`` for the few cross-cutting names (the airfoils' (3.137), (3.138) are
    ``wecode.airfoils.x``)."""
    from wecode._topics import TOPICS

    name = e.function.__name__
    if name in wecode.__all__ and getattr(wecode, name) is e.function:
        return f"wecode.{name}"
    for prefix in ("airfoils",) + TOPICS:
        namespace = getattr(wecode, prefix)
        if getattr(namespace, name, None) is e.function:
            return f"wecode.{prefix}.{name}"
    return e.qualname


def _cell(text: str) -> str:
    return text.replace("|", "\\|").replace("\n", " ")


def _test_link(t: MarkedTest) -> str:
    return f"{{ref}}`{t.name.split('::')[-1]} <{t.label}>`"


def _tests_cell(tests: list[MarkedTest]) -> str:
    """The tests of one equation, grouped by file: ``file.py: a, b; other.py: c``."""
    by_file: dict[str, list[str]] = {}
    for t in tests:
        by_file.setdefault(pathlib.PurePosixPath(t.path).name, []).append(_test_link(t))
    return "; ".join(f"`{f}`: " + ", ".join(links) for f, links in by_file.items())


def equation_index() -> str:
    marked = marked_tests()
    checks: dict[str, list[MarkedTest]] = {}
    inputs: dict[str, list[MarkedTest]] = {}
    for t in marked:
        for n in t.numbers:
            (checks if t.kind == "equation" else inputs).setdefault(n, []).append(t)
    labels = equation_labels()
    eqs = wecode.catalogue()
    done = [e for e in eqs if e.implemented]
    tested = [e for e in done if checks.get(e.number)]
    n_checks = sum(t.kind == "equation" for t in marked)
    n_inputs = sum(t.kind == "bad_input" for t in marked)
    lines = [
        "Every numbered equation of the pages wecode covers, with the function that implements",
        "it and the tests that check it. This page is generated from the package's registry and",
        "the test suite at every build, so it shows how far the project has come.", "",
        f"**{len(done)} of {len(eqs)} equations implemented; {len(tested)} of them checked by an "
        f"independent test.** Look any of them up with `wecode.equation(\"3.145\")` or "
        f"`python -m wecode equation 3.145`.", "",
        "Equation numbers link to where a chapter of this book shows the equation; test names "
        "link to their source on the {ref}`Test sources <sec-test-sources>` page. "
        f"*Checked by* lists the {n_checks} tests that check an equation's values against "
        "something independent of its implementation (a derivation, a substitution, a limit, "
        "a published number, another method); *input checks* are the "
        f"{n_inputs} tests that only check that bad input raises or warns, which do not count "
        "as a check. The {ref}`validation page <sec-validation>` shows the agreement of each "
        "model with published, measured and peer-code references.", "",
        "| Eq. | What it is | Function | Section | Checked by |",
        "|---|---|---|---|---|",
    ]
    for e in eqs:
        if e.implemented:
            what = _cell(e.title)
            func = f"`{public_name(e)}`"
            check = _tests_cell(checks.get(e.number, [])) or "**no independent test**"
            if inputs.get(e.number):
                check += "<br>*input checks*: " + _tests_cell(inputs[e.number])
        else:
            what, func, check = "*not implemented yet*", "", ""
        num = f"({e.number})"
        if e.number in labels:
            num = f"{{ref}}`{num} <eq-{e.number.replace('.', '-')}>`"
        lines.append(f"| {num} | {what} | {func} | {e.section} {_cell(e.section_title)} "
                     f"| {check} |")
    return "\n".join(lines) + "\n"


def sources_page() -> str:
    """The source of every marked test, each under its own label, with its file's line numbers."""
    marked = marked_tests()
    lines = [
        "The source of every test on the {ref}`Equation index <sec-equation-index>`, as it is in",
        "the repository's `tests/` folder, with the file's line numbers. Run one with",
        "`python -m pytest \"tests/test_hawt_bem.py::test_name\"`; `tests/conftest.py` fails a",
        "test marked `equation` that never calls the equation's function or only checks bad",
        "input.", "",
    ]
    seen = set()
    current = None
    for t in marked:
        if t.node_id in seen:
            continue
        seen.add(t.node_id)
        if t.path != current:
            current = t.path
            lines += [f"## {t.path}", ""]
        kinds = {m.kind: m.numbers for m in marked if m.node_id == t.node_id}
        what = []
        if "equation" in kinds:
            what.append("checks " + ", ".join(f"({n})" for n in kinds["equation"]))
        if "bad_input" in kinds:
            what.append("bad input to " + ", ".join(f"({n})" for n in kinds["bad_input"]))
        lines += [f"({t.label})=", "",
                  f"**`{t.name}`** (line {t.first_line}): {'; '.join(what)}", "",
                  f"```{{literalinclude}} ../../{t.path}",
                  ":language: python",
                  ":class: wecode-test-source",
                  f":lines: {t.first_line}-{t.last_line}",
                  f":lineno-start: {t.first_line}",
                  "```", ""]
    return "\n".join(lines)


def errata_page() -> str:
    entries = all_errata()
    lines = [
        "Printed equations of the pages of *Wind Energy Explained* that wecode covers (Sections",
        "3.10-3.14 and Chapter 4 to Eq. (4.76)), and printed table entries that wecode checks,",
        "that fail an independent check: a derivation, a substitution, a limit or a second",
        "numerical method. wecode implements the corrected form; each entry says what is",
        "printed, what is right and how it was shown.", "",
        "What is printed is read from a text extraction of the book's PDF, which garbles some",
        "typeset math; where an entry cannot tell a printing error from an extraction artefact,",
        "it says so.", "",
    ]
    if not entries:
        lines.append("No printed equation has failed a check so far.")
    for e in entries:
        lines += [f"## {e.heading}", "", "Printed:", "", "$$", e.printed, "$$", "",
                  "Correct:", "", "$$", e.correct, "$$", "", f"Shown by: {e.shown_by}", ""]
        if e.note:
            lines += [e.note, ""]
    return "\n".join(lines) + "\n"


#: The pages, by the argument of their directive.
PAGES = {"equation-index": equation_index, "test-sources": sources_page, "errata": errata_page}
