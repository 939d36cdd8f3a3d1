"""Self-checked exercises, build-it-yourself checks and seeded problem sets.

Every exercise of the book has a label (``ex-3-12-1``, as on its page), a level (apply,
analyse or design) and named parts::

    >>> from wecode import exercises
    >>> r = exercises.check("ex-4-3-2-2-2", 0.6)
    >>> r.ok
    False
    >>> print(r.message)
    ex-4-3-2-2-2: not yet: 0 of 1 parts right.
      - factor: it is too high

:func:`check` says right or wrong, part by part, with a hint (the direction, or the slip the
value matches: degrees for radians, Hz for rad/s, the root a > 1/2, F left out, a printed
erratum), and never the answer.  A printed misprint followed faithfully is accepted with a note,
or refused with the erratum's explanation: the lecturer's switch :func:`set_printed_errata`.
:func:`answer` is the instructor's answer, computed by wecode at the time of the call; :func:`rubric` says what a full explanation contains.  With ``seed``
the numbers of the exercise change (one problem set per student, see :func:`problem_set`), and
the same seed checks it.  Open design problems (``design-3-10``, ``design-4-3-2-1``) accept any
design that meets their constraints.

The build-it-yourself track: :func:`implementations`, :func:`reference` and
:func:`check_implementation` test a student's function against wecode on random cases.
"""
from __future__ import annotations

from ._api import (_ALL, _BOOK, _DESIGNS, _EXTRAS, answer, auto_checked_fraction,  # noqa: F401
                   check, exercise, labels, level, params, rubric, statement, template_for)
from ._core import LEVELS as _LEVELS, Exercise, Part, Result, Slip  # noqa: F401
from ._core import printed_errata_policy, set_printed_errata  # noqa: F401
from .build import check_implementation, implementations, reference  # noqa: F401

#: The level of an exercise, from recall to open design: ``("apply", "analyse", "design")``.
LEVELS = _LEVELS

__all__ = ["labels", "check", "answer", "rubric", "level", "exercise", "statement", "template_for",
           "params", "problem_set", "implementations", "reference", "check_implementation",
           "set_printed_errata", "printed_errata_policy",
           "Result", "Exercise", "Part", "Slip", "LEVELS"]

def problem_set(section: str, seed: int, directory, key_dir=None, *, secret=None,
                self_checks: bool = True, template: str | None = None):
    """Write a seeded problem-set notebook into ``directory`` and its answer key into
    ``key_dir`` (a folder of its own; none without it); return their paths.  ``secret`` (None:
    the environment variable ``WECODE_SECRET``) salts the seed; ``self_checks=False`` leaves
    the check cells out (a graded set); ``template`` "A" or "B" writes one of the section's
    two problem sets (None: all its exercises).  See ``wecode.exercises.problem_sets``."""
    from .problem_sets import write_problem_set
    return write_problem_set(section, seed, directory, key_dir, secret=secret,
                             self_checks=self_checks, template=template)
