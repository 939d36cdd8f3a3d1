"""The exercise cells of the classroom notebooks, written from wecode.exercises.

An exercise's statement is written once, in ``wecode/exercises`` (its ``statement`` template
and its parameters); the chapter page renders it (``{wecode-exercise}``, book/_ext), and so
does the notebook: a markdown cell whose metadata has ``"wecode_exercise": "<label>"`` holds
its heading, the statement with the book's numbers and its level, as :func:`markdown` writes
them.  Under it come the answer cell (tagged ``answer``, the dict of :func:`answer_cell`), the
worked solution (tagged ``solution``, instructor's edition only) and the check (tagged
``check``).

``python notebooks/sync_exercises.py NOTEBOOK...`` rewrites the statement cells (nothing else);
``--add LABEL NOTEBOOK`` appends the three cells of an exercise to a notebook.
``tests/test_student_notebooks.py`` checks that every statement cell is up to date and that
every book exercise has its cells.
"""
from __future__ import annotations

import pathlib
import re
import sys

import nbformat

from wecode import exercises

KEY = "wecode_exercise"


def heading(label: str) -> str:
    """"Exercise 3.10-2: its title" (the page's number), "Extra exercise 3.10-A (not in ...".
    """
    ex = exercises.exercise(label)
    if label.startswith("extra-"):
        return f"Extra exercise {ex.number} (not in the book): {ex.title}"
    return f"Exercise {ex.number}: {ex.title}"


def markdown(label: str, hashes: str = "##") -> str:
    """The statement cell of ``label``: heading, statement (book's numbers), level, check."""
    ex = exercises.exercise(label)
    return (f"{hashes} {heading(label)}\n\n{exercises.statement(label)}\n\n"
            f"*Level: {ex.level}.* Fill in `{variable(label)}` below, then run the check "
            f"under it: `exercises.check(\"{label}\", {variable(label)})`.")


def variable(label: str) -> str:
    return "answer_" + label.replace("-", "_")


def answer_cell(label: str) -> str:
    return (f"# Your answer to {label}: fill in, then run the check below.\n"
            f"{variable(label)} = {exercises.template_for(label)}")


def check_cell(label: str) -> str:
    return f'from wecode import exercises\n\nexercises.check("{label}", {variable(label)})'


def statement_cells(nb) -> dict:
    """{label: cell} of the notebook's statement cells."""
    return {c.metadata[KEY]: c for c in nb.cells if c.cell_type == "markdown" and KEY in c.metadata}


def sync(nb) -> bool:
    """Rewrite the statement cells of ``nb`` (nbformat); whether anything changed."""
    changed = False
    for label, cell in statement_cells(nb).items():
        hashes = re.match(r"#+", cell.source).group(0) if cell.source.startswith("#") else "##"
        new = markdown(label, hashes)
        changed |= cell.source != new
        cell.source = new
    return changed


def add(nb, label: str, hashes: str = "##", at: int | None = None) -> None:
    """Insert the statement, answer and check cells of ``label`` at ``at`` (the end)."""
    new = [nbformat.v4.new_markdown_cell(markdown(label, hashes), metadata={KEY: label}),
           nbformat.v4.new_code_cell(answer_cell(label), metadata={"tags": ["answer"]}),
           nbformat.v4.new_code_cell(check_cell(label), metadata={"tags": ["check"]})]
    at = len(nb.cells) if at is None else at
    nb.cells[at:at] = new


def _write(path: pathlib.Path, nb) -> None:
    path.write_text(nbformat.writes(nb) + "\n", encoding="utf-8")


def main(argv: list[str]) -> int:
    if argv[:1] == ["--add"] and len(argv) == 3:
        path = pathlib.Path(argv[2])
        nb = nbformat.read(path, as_version=4)
        add(nb, argv[1])
        _write(path, nb)
        return 0
    if not argv or argv[0].startswith("-"):
        print(__doc__.split("\n\n")[2], file=sys.stderr)
        return 2
    for name in argv:
        path = pathlib.Path(name)
        nb = nbformat.read(path, as_version=4)
        if sync(nb):
            _write(path, nb)
            print(f"updated {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
