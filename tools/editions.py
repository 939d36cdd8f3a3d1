"""The two editions of a classroom notebook: the student's and the instructor's.

* **Student edition**: the classroom notebook without the cells tagged ``solution``, and
  without the stored output of every cell that checks an answer (tagged ``check``: it was run
  on the worked solution and would say "right" before any work).  Every other cell, with its
  output, is kept as it is.  This is the notebook a chapter page links first.
* **Instructor's edition**: the classroom notebook as it is, with its worked solutions, and a
  first cell saying so.

``make student-notebooks`` writes the student copies (``python -m tools.editions student DIR
NOTEBOOK...``); the book's build publishes both editions next to the HTML pages
(``book/_ext/wecode_book.py``: ``notebooks/student/`` and ``notebooks/instructor/`` of the build,
the instructor's only when the build shows solutions).  Needs only the standard library.
"""
from __future__ import annotations

import copy
import json
import pathlib
import sys

#: The tag of a cell that belongs to the instructor's edition only.
SOLUTION_TAG = "solution"

#: The tag of a cell that checks an answer: its stored output is the worked solution's.
CHECK_TAG = "check"

#: The first cell of an instructor's copy.
INSTRUCTOR_LABEL = (
    "**Instructor's edition, with worked solutions.** Students work from the student notebook "
    "linked first on the chapter page: the same notebook without the solution cells.")


def _tags(cell: dict) -> list:
    return cell.get("metadata", {}).get("tags", [])


def is_solution(cell: dict) -> bool:
    """Whether a cell is part of an exercise's worked solution (tagged ``solution``)."""
    return SOLUTION_TAG in _tags(cell)


def student_copy(notebook: dict) -> dict:
    """The student edition: ``notebook`` (nbformat JSON) without its solution cells, and its
    checks without their stored output."""
    nb = copy.deepcopy(notebook)
    nb["cells"] = [c for c in nb["cells"] if not is_solution(c)]
    for cell in nb["cells"]:
        if CHECK_TAG in _tags(cell) and cell.get("cell_type") == "code":
            cell["outputs"], cell["execution_count"] = [], None
    nb.setdefault("metadata", {})["wecode_edition"] = "student"
    return nb


def instructor_copy(notebook: dict) -> dict:
    """The instructor's edition: ``notebook`` with a first cell that labels it so."""
    nb = copy.deepcopy(notebook)
    label = {"cell_type": "markdown", "metadata": {"tags": ["edition-label"]},
             "source": INSTRUCTOR_LABEL}
    if nb.get("nbformat", 4) == 4 and nb.get("nbformat_minor", 0) >= 5:
        label["id"] = "wecode-instructor-edition"
    nb["cells"] = [label] + nb["cells"]
    nb.setdefault("metadata", {})["wecode_edition"] = "instructor"
    return nb


def write_edition(source: pathlib.Path, target: pathlib.Path, edition: str) -> pathlib.Path:
    """Write the ``edition`` ("student" or "instructor") of notebook ``source`` to ``target``."""
    make = {"student": student_copy, "instructor": instructor_copy}.get(edition)
    if make is None:
        raise ValueError(f"edition must be 'student' or 'instructor', got {edition!r}")
    nb = json.loads(pathlib.Path(source).read_text(encoding="utf-8"))
    target = pathlib.Path(target)
    target.parent.mkdir(parents=True, exist_ok=True)
    target.write_text(json.dumps(make(nb), indent=1, ensure_ascii=False) + "\n", encoding="utf-8")
    return target


def main(argv: list[str]) -> int:
    if len(argv) < 3 or argv[0] not in ("student", "instructor"):
        print("usage: python -m tools.editions student|instructor OUTDIR NOTEBOOK...",
              file=sys.stderr)
        return 2
    edition, outdir, sources = argv[0], pathlib.Path(argv[1]), argv[2:]
    for source in sources:
        write_edition(pathlib.Path(source), outdir / pathlib.Path(source).name, edition)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
