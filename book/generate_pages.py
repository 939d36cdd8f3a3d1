"""Write the generated pages of the book: the Equation index and the Errata.

Run when the book's builder starts (``book/_ext/wecode_book.py``), or by hand with
``python book/generate_pages.py``; the pages are not committed.

* ``book/equation_index.md``: every numbered equation of the seed with its title, the function
  that implements it, its section and the tests that check it (found from the
  ``@pytest.mark.equation(...)`` marks in ``tests/``), or "not implemented yet".
* ``book/errata.md``: the printed equations that fail a check, from :func:`wecode.errata.all_errata`.
"""
from __future__ import annotations

import ast
import pathlib
import sys

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import wecode  # noqa: E402
from wecode.errata import all_errata  # noqa: E402


def equation_tests(tests_dir: pathlib.Path = ROOT / "tests") -> dict[str, list[str]]:
    """Map equation number -> test node ids that carry ``@pytest.mark.equation(number, ...)``."""
    found: dict[str, list[str]] = {}

    def marks(node):
        for dec in getattr(node, "decorator_list", []):
            if (isinstance(dec, ast.Call) and isinstance(dec.func, ast.Attribute)
                    and dec.func.attr == "equation"):
                for arg in dec.args:
                    if isinstance(arg, ast.Constant) and isinstance(arg.value, str):
                        yield arg.value

    for path in sorted(tests_dir.rglob("test_*.py")):
        rel = path.relative_to(ROOT).as_posix()
        tree = ast.parse(path.read_text(encoding="utf-8"))
        for node in tree.body:
            if isinstance(node, ast.ClassDef):
                class_marks = list(marks(node))
                for item in node.body:
                    if isinstance(item, ast.FunctionDef) and item.name.startswith("test"):
                        for n in class_marks + list(marks(item)):
                            found.setdefault(n, []).append(f"{rel}::{node.name}::{item.name}")
            elif isinstance(node, ast.FunctionDef) and node.name.startswith("test"):
                for n in marks(node):
                    found.setdefault(n, []).append(f"{rel}::{node.name}")
    return found


def equation_labels(book_dir: pathlib.Path = ROOT / "book") -> set[str]:
    """Equation numbers that a chapter labels with ``(eq-3-145)=`` (so they can be linked)."""
    import re

    found = set()
    for path in book_dir.rglob("*.md"):
        for m in re.finditer(r"^[ \t>]*\(eq-(\d+)-(\d+[ab]?)\)=\s*$", path.read_text("utf-8"), re.M):
            found.add(f"{m.group(1)}.{m.group(2)}")
    return found


def public_name(e) -> str:
    """The shortest public name of an equation's function (``wecode.x`` or ``wecode.vawt.x``)."""
    name = e.function.__name__
    for prefix, namespace in (("wecode", wecode), ("wecode.vawt", wecode.vawt)):
        if getattr(namespace, name, None) is e.function:
            return f"{prefix}.{name}"
    return e.qualname


def _cell(text: str) -> str:
    return text.replace("|", "\\|").replace("\n", " ")


def equation_index() -> str:
    tests = equation_tests()
    labels = equation_labels()
    eqs = wecode.catalogue()
    done = [e for e in eqs if e.implemented]
    tested = [e for e in done if tests.get(e.number)]
    lines = [
        "# Equation index", "",
        "Every numbered equation of the pages wecode covers, with the function that implements",
        "it and the tests that check it. This page is generated from the package's registry and",
        "the test suite at every build, so it shows how far the project has come.", "",
        f"**{len(done)} of {len(eqs)} equations implemented; {len(tested)} of them checked by a "
        f"marked test.** Look any of them up with `wecode.equation(\"3.145\")` or "
        f"`python -m wecode equation 3.145`.", "",
        "Equation numbers are links to where a chapter of this book shows the equation.", "",
        "| Eq. | What it is | Function | Section | Checked by |",
        "|---|---|---|---|---|",
    ]
    for e in eqs:
        if e.implemented:
            what = _cell(e.title)
            func = f"`{public_name(e)}`"
            found = [t.removeprefix("tests/") for t in tests.get(e.number, [])]
            shown = [f"`{t}`" for t in found[:3]]
            if len(found) > 3:
                shown.append(f"and {len(found) - 3} more")
            check = "<br>".join(shown) or "**no test**"
        else:
            what, func, check = "*not implemented yet*", "", ""
        num = f"({e.number})"
        if e.number in labels:
            num = f"{{ref}}`{num} <eq-{e.number.replace('.', '-')}>`"
        lines.append(f"| {num} | {what} | {func} | {e.section} {_cell(e.section_title)} "
                     f"| {check} |")
    return "\n".join(lines) + "\n"


def errata_page() -> str:
    entries = all_errata()
    lines = [
        "# Errata", "",
        "Printed equations of the pages of *Wind Energy Explained* that wecode covers (Sections",
        "3.10-3.14 and Chapter 4 to Eq. (4.76)) that fail an independent check: a derivation, a",
        "substitution, a limit or a second numerical method. wecode implements the corrected",
        "form; each entry says what is printed, what is right and how it was shown.", "",
        "What is printed is read from a text extraction of the book's PDF, which garbles some",
        "typeset math; where an entry cannot tell a printing error from an extraction artefact,",
        "it says so.", "",
    ]
    if not entries:
        lines.append("No printed equation has failed a check so far.")
    for e in entries:
        lines += [f"## Eq. ({e.number})", "", "Printed:", "", "$$", e.printed, "$$", "",
                  "Correct:", "", "$$", e.correct, "$$", "", f"Shown by: {e.shown_by}", ""]
        if e.note:
            lines += [e.note, ""]
    return "\n".join(lines) + "\n"


def main() -> list[pathlib.Path]:
    """Write the generated pages where their text changed; return the paths written."""
    written = []
    for path, text in ((ROOT / "book" / "equation_index.md", equation_index()),
                       (ROOT / "book" / "errata.md", errata_page())):
        if not path.is_file() or path.read_text(encoding="utf-8") != text:
            path.write_text(text, encoding="utf-8")
            written.append(path)
    return written


if __name__ == "__main__":
    main()
