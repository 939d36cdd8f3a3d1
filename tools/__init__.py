"""The project's build and test tooling (not part of the package, not shipped in the wheel).

* :mod:`tools.book`: ``make book`` and ``make student-book``: the two HTML editions, built from
  one shared execution cache;
* :mod:`tools.pages`: the generated reference pages (Equation index, Test sources, Errata), which
  the book's directives render;
* :mod:`tools.editions`: the student and instructor's editions of a classroom notebook;
* :mod:`tools.make_pdf`: ``make pdf``, the two printed editions;
* :mod:`tools.test`: ``make test`` and ``make check``.

Run them from the repository's root (``python -m tools.book``); the Makefile does.
"""
