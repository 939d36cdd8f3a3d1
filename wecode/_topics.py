"""The topics of wecode, listed once.

Each topic is a package ``wecode/<topic>/`` that declares, in its ``__init__.py``:

* ``SECTIONS``: the book's sections it implements, as ``(first, last, section, title)`` ranges of
  equation numbers (the catalogue and the equation index read them);
* ``DERIVATIONS``: the modules of :mod:`wecode.derivations` that belong to it;

and imports its modules' public names plainly (``wecode.<topic>.<name>`` is the API).
Optionally it has ``figures.py`` (its figures, registered with ``register_figure``) and
``errata.py`` (its ``ERRATA``).  Adding a topic is adding its package, its name here, and one
plain import in each of :mod:`wecode._catalogue`, :mod:`wecode.figures`, :mod:`wecode.errata`
and :mod:`wecode.derivations` (``tests/test_top_level.py`` checks that they agree with
:data:`TOPICS`); imports run one way, from those modules down to the topics
(``tests/test_import_graph.py``).
"""
from __future__ import annotations

__all__ = ["TOPICS"]

#: The topic packages, in the book's order.
TOPICS = ("hawt", "vawt", "mechanics", "vibrations", "beams", "loads", "hinge_spring")
