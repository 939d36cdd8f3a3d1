"""Seeded problem sets: one notebook per student and a separate answer key.

The numbers of every exercise of the section come from the seed (``params(label, seed)``); the
notebook's check cells call :func:`wecode.exercises.check` with the same seed, so the student's
copy and the answer key are graded by the same checks.
"""
from __future__ import annotations

import json
import pathlib

from ._core import as_plain


def _cell(kind, source, **meta):
    cell = {"cell_type": kind, "metadata": dict(meta), "source": source}
    if kind == "code":
        cell.update(execution_count=None, outputs=[])
    return cell


def _literal(value) -> str:
    """A Python literal of ``value`` (floats written exactly)."""
    value = as_plain(value)
    if isinstance(value, dict):
        inner = "".join(f"    {k}={_literal(v)},\n" for k, v in value.items())
        return "dict(\n" + inner + ")"
    if isinstance(value, list):
        return "[" + ", ".join(_literal(v) for v in value) + "]"
    return repr(value)


def _variable(label: str) -> str:
    return "answer_" + label.replace("-", "_")


def _notebook(section, seed, key: bool) -> dict:
    from ._api import answer, exercise, labels, rubric, statement, template_for
    names = labels(section, designs=True)
    if not names:
        raise ValueError(f"section must be one with exercises (e.g. 3.12, 4.3.2.1, 4), got "
                         f"{section!r}")
    kind = "Answer key" if key else "Problem set"
    cells = [
        _cell("markdown", f"# {kind}: Section {section}, seed {seed}\n\n"
              + ("The instructor's answers, computed by wecode for this seed, and the rubrics of "
                 "the written parts. Every check cell below must say *right*.\n"
                 if key else
                 "Your numbers are your own (they come from your seed). For each exercise, fill "
                 "in the dict under it with your results (numbers in the units given, words "
                 "where a choice is asked), then run the check cell: it says which parts are "
                 "right and gives a hint for the others, never the answer. Explain the trends "
                 "in a markdown cell of your own.\n")),
        _cell("code", "import numpy as np\n\nimport wecode\nfrom wecode import exercises\n\n"
              f"SEED = {seed}  # your numbers: keep it with your answers"),
    ]
    for i, label in enumerate(names, 1):
        ex = exercise(label)
        cells.append(_cell("markdown", f"## {i}. {ex.title} ({ex.level}; `{label}`)\n\n"
                           + statement(label, seed)
                           + (f"\n\n**Rubric.** {rubric(label)}" if key else "")))
        value = _literal(answer(label, seed)) if key else template_for(label)
        cells.append(_cell("code", f"{_variable(label)} = {value}"))
        cells.append(_cell("code", f'exercises.check("{label}", {_variable(label)}, seed=SEED)',
                           tags=["check"]))
    return {"cells": cells, "metadata": {"kernelspec": {"display_name": "Python 3",
                                                        "language": "python", "name": "python3"},
                                         "language_info": {"name": "python"}},
            "nbformat": 4, "nbformat_minor": 5}


def write_problem_set(section: str, seed: int, directory) -> tuple[pathlib.Path, pathlib.Path]:
    """Write ``problem-set-<section>-seed<seed>.ipynb`` and ``answer-key-...ipynb``.

    Returns the two paths.  ``ValueError`` for a section without exercises or a bad seed.
    """
    from ._core import seed_rng
    seed_rng("check", seed)                         # the seed's ValueError, before any file
    out = pathlib.Path(directory)
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    for key, stem in ((False, "problem-set"), (True, "answer-key")):
        nb = _notebook(str(section), seed, key)
        for n, cell in enumerate(nb["cells"]):
            cell["id"] = f"c{n:03d}"
            cell["source"] = cell["source"].splitlines(keepends=True)
        path = out / f"{stem}-{section}-seed{seed}.ipynb"
        path.write_text(json.dumps(nb, indent=1, ensure_ascii=False) + "\n", encoding="utf-8")
        paths.append(path)
    return tuple(paths)
