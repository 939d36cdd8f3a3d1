"""Seeded problem sets: one notebook per student and, in a folder of its own, the answer key.

The numbers of every exercise of the section come from the seed (``params(label, seed)``).
With a lecturer's secret (the environment variable ``WECODE_SECRET``, or ``secret=``) the
seed is salted first (:func:`salted_seed`, an HMAC of the seed): the student's copy shows the
seed and the numbers of its exercises, never the secret, so that a student who knows a seed
cannot write its answer key (``python -m wecode problem-set`` without the secret draws other
numbers).  The numbers shown and the secret determine the key; the grader
(``python -m wecode grade``) draws them again from the seed and the secret.

The check cells call :func:`wecode.exercises.check` with the seed (no secret) or with the
exercise's numbers (``params=``, with a secret).  A self-check says right or wrong, so it is a
key of sorts: a graded problem set is written without them (``self_checks=False``).
"""
from __future__ import annotations

import hashlib
import hmac
import json
import os
import pathlib

from ._core import as_plain

#: The environment variable that holds the lecturer's secret.
SECRET_ENV = "WECODE_SECRET"


def secret_from_env() -> str | None:
    """The lecturer's secret from :data:`SECRET_ENV` (None when unset or empty)."""
    return os.environ.get(SECRET_ENV) or None


def salted_seed(seed: int, secret: str | None) -> int:
    """The seed the numbers are drawn from: ``seed`` itself without a secret, otherwise a
    64-bit HMAC-SHA256 of the seed keyed by the secret (not invertible without it)."""
    from ._core import seed_rng
    seed_rng("check", seed)                         # the seed's ValueError
    if not secret:
        return int(seed)
    digest = hmac.new(secret.encode("utf-8"), f"wecode problem set {int(seed)}".encode(),
                      hashlib.sha256).digest()
    return int.from_bytes(digest[:8], "big")


#: The problem-set templates of a section: "A" and "B", two distinct sets of its exercises.
TEMPLATES = ("A", "B")


def template_labels(section: str, template: str | None = None) -> list[str]:
    """The exercises of a problem set of ``section``: all of them with the design problems
    (``template`` None), or template "A" (the section's first three exercises, with those that
    share their numbers) or "B" (the others), so that two weeks on one section set two
    different problem sets.  ``ValueError`` for another template or a section with fewer than
    two templates' worth of exercises."""
    from ._api import exercise, labels
    if template is None:
        return labels(section, designs=True)
    if template not in TEMPLATES:
        raise ValueError(f"template must be one of {', '.join(TEMPLATES)} or None, got "
                         f"{template!r}")
    names = labels(section)

    def late(label):
        ex = exercise(label)
        base = ex.params_from or label
        return int(label.rsplit("-", 1)[1]) > 3 and int(base.rsplit("-", 1)[1]) > 3

    chosen = [lb for lb in names if late(lb) == (template == "B")]
    if not chosen:
        raise ValueError(f"section {section!r} has no exercises for template {template!r}")
    return chosen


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


def variable(label: str) -> str:
    """The notebook variable that holds the answer to ``label`` (``answer_ex_3_12_1``)."""
    return "answer_" + label.replace("-", "_")


def _params_cell(names, drawn) -> str:
    lines = ["# The numbers of your exercises (as in their statements), for the check cells.",
             "PARAMS = {"]
    for label in names:
        inner = ", ".join(f"{k!r}: {_literal(v)}" for k, v in as_plain(drawn(label)).items())
        lines.append(f"    {label!r}: {{{inner}}},")
    lines.append("}")
    return "\n".join(lines)


def _notebook(section, seed, key: bool, *, salted: bool, drawn_seed: int,
              self_checks: bool = True, template: str | None = None) -> dict:
    from ._api import answer, exercise, labels, params, rubric, statement, template_for
    names = labels(section, designs=True) and template_labels(section, template)
    if not names:
        raise ValueError(f"section must be one with exercises (e.g. 3.12, 4.3.2.1, 4), got "
                         f"{section!r}")
    kind = "Answer key" if key else "Problem set"
    checks = self_checks or key
    how = ("then run the check cell: it says which parts are right and gives a hint for the "
           "others, never the answer." if checks else
           "and hand the notebook in: it is graded after the deadline (there are no check "
           "cells), so keep the variable names.")
    cells = [
        _cell("markdown", f"# {kind}: Section {section}"
              + (f", problem set {template}" if template else "") + f", seed {seed}\n\n"
              + ("The instructor's answers, computed by wecode for this seed, and the rubrics of "
                 "the written parts. Every check cell below must say *right*. Keep this "
                 "notebook away from the students' folders.\n"
                 if key else
                 "Your numbers are your own (they come from your seed). For each exercise, fill "
                 "in the dict under it with your results (numbers in the units given, words "
                 f"where a choice is asked), {how} Explain the trends in a markdown cell of "
                 "your own.\n")),
        _cell("code", "import numpy as np\n\nimport wecode\nfrom wecode import exercises\n\n"
              f"SEED = {seed}  # your numbers: keep it with your answers"),
    ]
    if salted and checks:
        cells.append(_cell("code", _params_cell(names, lambda lb: params(lb, drawn_seed))))
    for i, label in enumerate(names, 1):
        ex = exercise(label)
        cells.append(_cell("markdown", f"## {i}. {ex.title} ({ex.level}; `{label}`)\n\n"
                           + statement(label, drawn_seed)
                           + (f"\n\n**Rubric.** {rubric(label)}" if key else "")))
        value = _literal(answer(label, drawn_seed)) if key else template_for(label)
        cells.append(_cell("code", f"{variable(label)} = {value}"))
        if checks:
            how_seeded = f'params=PARAMS["{label}"]' if salted else "seed=SEED"
            cells.append(_cell("code", f'exercises.check("{label}", {variable(label)}, '
                                       f'{how_seeded})', tags=["check"]))
    meta = {"section": str(section), "seed": int(seed), "salted": bool(salted),
            "self_checks": bool(checks), "answer_key": bool(key)}
    if template is not None:
        meta["template"] = template
    return {"cells": cells, "metadata": {"kernelspec": {"display_name": "Python 3",
                                                        "language": "python", "name": "python3"},
                                         "language_info": {"name": "python"},
                                         "wecode": {"problem_set": meta}},
            "nbformat": 4, "nbformat_minor": 5}


def _inside(path: pathlib.Path, folder: pathlib.Path) -> bool:
    path, folder = path.resolve(), folder.resolve()
    return path == folder or folder in path.parents


def _write(nb: dict, path: pathlib.Path, mode: int) -> None:
    for n, cell in enumerate(nb["cells"]):
        cell["id"] = f"c{n:03d}"
        cell["source"] = cell["source"].splitlines(keepends=True)
    text = json.dumps(nb, indent=1, ensure_ascii=False) + "\n"
    fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, mode)
    with os.fdopen(fd, "w", encoding="utf-8") as f:
        f.write(text)
    os.chmod(path, mode)


def write_problem_set(section: str, seed: int, directory, key_dir=None, *,
                      secret: str | None = None, self_checks: bool = True,
                      template: str | None = None
                      ) -> tuple[pathlib.Path, pathlib.Path | None]:
    """Write ``problem-set-<section>-seed<seed>.ipynb`` into ``directory`` and, when
    ``key_dir`` is given, ``answer-key-...ipynb`` into ``key_dir`` (readable by its owner
    only, mode 0600).

    ``secret`` salts the seed (None: :data:`SECRET_ENV`; "" for none); ``self_checks=False``
    writes the problem set without its check cells (for a graded set); ``template`` "A" or
    "B" writes that template's exercises (:func:`template_labels`; None: all).  Returns the two paths
    (the key's None without ``key_dir``).  ``ValueError`` for a section without exercises, a
    bad seed, or a ``key_dir`` inside ``directory``.
    """
    if secret is None:
        secret = secret_from_env()
    drawn = salted_seed(seed, secret)               # the seed's ValueError, before any file
    out = pathlib.Path(directory)
    keys = None if key_dir is None else pathlib.Path(key_dir)
    if keys is not None and _inside(keys, out):
        raise ValueError(f"key_dir must be a folder of its own, outside the problem set's "
                         f"folder {str(out)!r}, got {str(keys)!r}")
    kw = dict(salted=bool(secret), drawn_seed=drawn, template=template)
    student = _notebook(str(section), seed, False, self_checks=self_checks, **kw)
    answer_key = _notebook(str(section), seed, True, **kw) if keys is not None else None
    out.mkdir(parents=True, exist_ok=True)
    name = f"{section}-{template}" if template else f"{section}"
    path = out / f"problem-set-{name}-seed{seed}.ipynb"
    _write(student, path, 0o644)
    key_path = None
    if answer_key is not None:
        keys.mkdir(parents=True, exist_ok=True, mode=0o700)
        key_path = keys / f"answer-key-{name}-seed{seed}.ipynb"
        _write(answer_key, key_path, 0o600)
    return path, key_path
