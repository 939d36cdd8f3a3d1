"""The validation cases and limits as a table (pandas) or as MyST Markdown for the book."""
from __future__ import annotations

import pathlib
import re

from ._case import run_all

__all__ = ["validation_frame", "validation_markdown", "kind_counts", "limits_markdown",
           "bad_input_markdown", "book_equation_labels"]

_CHAPTER_OF = {"3": "Chapter 3: Aerodynamics of wind turbines",
               "4": "Chapter 4: Mechanics and dynamics"}


def validation_frame(cases=None):
    """Every validation case as a :class:`pandas.DataFrame` (one row per case, key as index)."""
    import pandas as pd
    cases = run_all() if cases is None else cases
    return pd.DataFrame([c.as_dict() for c in cases]).set_index("key")


def book_equation_labels(book_dir) -> set[str]:
    """Equation numbers that a page under ``book_dir`` labels with ``(eq-3-145)=``."""
    found = set()
    for path in pathlib.Path(book_dir).rglob("*.md"):
        text = path.read_text("utf-8")
        for m in re.finditer(r"^[ \t>]*\(eq-(\d+)-(\d+[a-z]?)\)=\s*$", text, re.M):
            found.add(f"{m.group(1)}.{m.group(2)}")
    return found


def _cell(text: str) -> str:
    return str(text).replace("|", "\\|").replace("\n", " ")


def _equation_runs(numbers) -> list[list[str]]:
    """Group equation numbers into runs that are consecutive in the registry's order."""
    from .._catalogue import catalogue
    order = {e.number: i for i, e in enumerate(catalogue())}
    nums = sorted(numbers, key=lambda n: order.get(n, 10**6))
    runs: list[list[str]] = []
    for n in nums:
        if runs and n in order and runs[-1][-1] in order and order[n] == order[runs[-1][-1]] + 1:
            runs[-1].append(n)
        else:
            runs.append([n])
    return runs


def _equations_md(numbers, labels) -> str:
    def one(n):
        if labels is not None and n in labels:
            return f"{{ref}}`({n}) <eq-{n.replace('.', '-')}>`"
        return f"({n})"

    parts = []
    for run in _equation_runs(numbers):
        parts.append(one(run[0]) if len(run) == 1 else
                     (f"{one(run[0])}, {one(run[1])}" if len(run) == 2 else
                      f"{one(run[0])}–{one(run[-1])}"))
    return ", ".join(parts)


def kind_counts(cases=None) -> dict:
    """The number of cases of each kind (:data:`KINDS`), in that order."""
    from ._case import KINDS
    cases = run_all() if cases is None else cases
    return {k: sum(c.kind == k for c in cases) for k in KINDS}


def validation_markdown(cases=None, equation_labels=None, chapter=None) -> str:
    """The validation table as MyST Markdown, one row per case.

    Parameters
    ----------
    cases : list of ValidationCase, optional
        Default: every case (:func:`run_all`).
    equation_labels : set of str, optional
        Equation numbers that have a label ``eq-3-145`` in the book (linked); default none.
    chapter : {"3", "4"}, optional
        Only the cases of that chapter.

    Returns
    -------
    str
        A Markdown table whose section column links each row with ``{ref}`` to the label
        ``sec-3-10`` of the chapter page that discusses it.
    """
    cases = run_all() if cases is None else cases
    if chapter is not None:
        cases = [c for c in cases if c.section.split(".")[0] == str(chapter)]
    lines = ["| Model | Kind | Compared with | Quantity, conditions | Agreement | Asserted, and why "
             "| Section |",
             "|---|---|---|---|---|---|---|"]
    for c in cases:
        model = _cell(c.model)
        if c.equations:
            model += ", " + _equations_md(c.equations, equation_labels)
        status = "" if c.passed else " **(fails)**"
        lines.append(
            f"| {model} | **{_cell(c.kind)}** ({_cell(c.source_type)}) | {_cell(c.reference)} "
            f"| **{_cell(c.quantity)}**; {_cell(c.conditions)} | {_cell(c.agreement)}{status} "
            f"| {_cell(c.tolerance_text)}: {_cell(c.tolerance_reason)} "
            f"| {{ref}}`{c.section} <{c.label}>` |")
    return "\n".join(lines) + "\n"


def limits_markdown(limits=None) -> str:
    """The limits of validity as MyST Markdown: one table row per limit."""
    from .limits import limits_of_validity
    limits = limits_of_validity() if limits is None else limits
    lines = ["| Model | Limit or failure mode | What wecode does | Section |", "|---|---|---|---|"]
    for lim in limits:
        lines.append(f"| {_cell(lim.model)} | {_cell(lim.limit)} | **{lim.action}**: "
                     f"{_cell(lim.behaviour)} | {{ref}}`{lim.section} <{lim.label}>` |")
    return "\n".join(lines) + "\n"


def bad_input_markdown(rows=None) -> str:
    """The bad-input table as MyST Markdown: each bad call, the allowed range, and the message
    of the ``ValueError`` it raises (computed by calling it)."""
    from .limits import bad_inputs
    rows = bad_inputs() if rows is None else rows
    lines = ["| Bad call; what is allowed | `ValueError` message |", "|---|---|"]
    for row in rows:
        lines.append(f"| `{_cell(row.call_text())}`; allowed: {_cell(row.allowed)} "
                     f"| {_cell(row.message()) or '**(accepted)**'} |")
    return "\n".join(lines) + "\n"
