"""The exercise catalogue and its checks (the public names are wecode.exercises')."""
from __future__ import annotations

import dataclasses
import functools

from ._core import (Exercise, Result, _blank, as_plain, compare, printed_errata_policy,
                    seed_rng, template)
from .chapter3 import EXERCISES as _CHAPTER3
from .chapter4 import EXERCISES as _CHAPTER4
from .design import DESIGNS as _DESIGN_PROBLEMS
from .extras import EXTRAS as _EXTRA_EXERCISES


_BOOK = {ex.label: ex for ex in _CHAPTER3 + _CHAPTER4}
_DESIGNS = {ex.label: ex for ex in _DESIGN_PROBLEMS}
_EXTRAS = {ex.label: ex for ex in _EXTRA_EXERCISES}
_ALL = {**_BOOK, **_DESIGNS, **_EXTRAS}


def labels(section: str | None = None, *, designs: bool = False,
           extras: bool = False) -> list[str]:
    """Labels of the book's exercises, in the book's order.

    ``designs`` adds the open design problems (``design-3-10``, ...), ``extras`` the classroom
    notebooks' extra exercises (``extra-3-10-a``, ...).  ``section`` (e.g. "3.12", "4.3", "4")
    keeps those of that section and its subsections.
    """
    pool = {**_BOOK, **(_DESIGNS if designs else {}), **(_EXTRAS if extras else {})}
    if section is None:
        return list(pool)
    sec = str(section).strip().rstrip(".")
    return [k for k, ex in pool.items() if ex.section == sec or ex.section.startswith(sec + ".")]


def exercise(label: str) -> Exercise:
    """The :class:`Exercise` of ``label``; ``KeyError`` naming the known labels otherwise."""
    try:
        return _ALL[label]
    except KeyError:
        raise KeyError(f"unknown exercise {label!r}; wecode.exercises.labels() lists "
                       "them") from None


def level(label: str) -> str:
    """"apply", "analyse" or "design"."""
    return exercise(label).level


def params(label: str, seed: int | None = None) -> dict:
    """The exercise's parameters: the book's (``seed`` None) or the seeded variant."""
    ex = exercise(label)
    if seed is None or ex.vary is None:
        return dict(ex.book)
    base = ex.params_from or label
    return dict(ex.vary(seed_rng(base, seed)))


_seeded = params


def _key(p: dict) -> tuple:
    return tuple(sorted((k, tuple(v) if isinstance(v, (list, tuple)) else v)
                        for k, v in p.items()))


@functools.lru_cache(maxsize=256)
def _solve(label, key):
    return exercise(label).solve(dict(key))


def answer(label: str, seed: int | None = None):
    """The instructor's answer (a dict of the parts, or the one value), computed by wecode.

    ``None`` for a free-text exercise (see :func:`rubric`); for a design problem, one design
    that meets the constraints.
    """
    ex = exercise(label)
    if ex.free_text:
        return None
    p = params(label, seed)
    right = _solve(label, _key(p))
    if ex.design is None and len(ex.parts) == 1:
        return as_plain(right[ex.parts[0].name])
    return as_plain(right)


def _only(ex: Exercise, parts) -> Exercise:
    """The exercise restricted to the named parts (a notebook may ask for only some)."""
    if parts is None:
        return ex
    names = [p.name for p in ex.parts]
    unknown = [p for p in parts if p not in names]
    if unknown or not parts:
        raise ValueError(f"parts must name parts of {ex.label} ({', '.join(names)}), got "
                         f"{list(parts)}")
    return dataclasses.replace(ex, parts=tuple(p for p in ex.parts if p.name in parts))


def _given_params(ex: Exercise, given) -> dict:
    """The exercise's numbers as a problem set shows them (``params=`` of :func:`check`)."""
    names = sorted(ex.book)
    if not isinstance(given, dict) or sorted(given) != names:
        raise ValueError(f"params must be a dict with the parameters of {ex.label} "
                         f"({', '.join(names)}), got {given!r}")
    return {k: tuple(v) if isinstance(v, list) else v for k, v in given.items()}


def check(label: str, answer, seed: int | None = None, parts=None, params=None,
          printed_errata: str | None = None) -> Result:
    """Check an answer: ``Result.ok`` and a ``message`` with a hint per wrong part.

    ``answer`` is a dict of the parts (``template_for(label)`` shows them), a list in the
    order of the parts, or the value itself when the exercise has one part.  ``seed`` is the
    problem set's seed (None: the book's numbers); ``parts`` (names) checks only those parts,
    for a notebook that asks for some of them.  ``params`` (instead of ``seed``) gives the
    exercise's numbers themselves, as a problem set written with a lecturer's secret shows
    them.  ``printed_errata`` ("accept" or "refuse"; None: the course's setting,
    :func:`set_printed_errata`) is the lecturer's switch for an answer that follows a printed
    misprint, such as (4.59) with (1 - e)^3.
    """
    ex = _only(exercise(label), parts)
    policy = printed_errata_policy(printed_errata)
    if params is not None and seed is not None:
        raise ValueError(f"give seed or params, not both (got seed={seed!r})")
    p = _seeded(label, seed) if params is None else _given_params(exercise(label), params)
    right = {} if ex.design is not None or _blank(answer) else _solve(label, _key(p))
    return compare(ex, answer, p, right, policy)


def rubric(label: str) -> str:
    """What a full written answer contains (the parts that the check cannot read)."""
    ex = exercise(label)
    text = ex.rubric or "No written part: the check covers the whole answer."
    return text + (f" Erratum: {ex.erratum}" if ex.erratum else "")


def statement(label: str, seed: int | None = None) -> str:
    """The exercise's text (Markdown) with its (book or seeded) numbers (``Exercise.text``)."""
    return exercise(label).text(params(label, seed))


def template_for(label: str, parts=None) -> str:
    """The Python expression a student fills in (``dict(part=None, ...)``)."""
    return template(_only(exercise(label), parts))


def auto_checked_fraction() -> float:
    """Share of the book's exercises checked automatically (at least one checked part)."""
    return sum(not ex.free_text for ex in _BOOK.values()) / len(_BOOK)
