"""The topics of wecode, listed once.

Each topic is a package ``wecode/<topic>/`` that declares, in its ``__init__.py``:

* ``SECTIONS``: the book's sections it implements, as ``(first, last, section, title)`` ranges of
  equation numbers (the registry and the equation index read them);
* ``DERIVATIONS``: the modules of :mod:`wecode.derivations` that belong to it;
* ``EXPORT``: whether its public names are also in ``wecode``'s namespace (``wecode.vawt``'s
  are not: they stay under ``wecode.vawt``);

and, optionally, ``figures.py`` (its figures, registered with ``register_figure``) and
``errata.py`` (its ``ERRATA``).  ``wecode``'s namespace, :mod:`wecode.figures`,
:mod:`wecode.derivations`, :func:`wecode.errata.all_errata` and the registry's sections are all
derived from :data:`TOPICS`: adding a topic is adding its package and its name here.
"""
from __future__ import annotations

import functools
import importlib
import importlib.util

__all__ = ["TOPICS", "topic_package", "topic_submodules", "sections", "derivation_modules"]

#: The topic packages, in the book's order.
TOPICS = ("hawt", "vawt", "mechanics", "vibrations", "beams", "loads", "hinge_spring")


def topic_package(name: str):
    """The package ``wecode.<name>``."""
    return importlib.import_module(f"wecode.{name}")


def topic_submodules(kind: str) -> list:
    """The module ``wecode.<topic>.<kind>`` of every topic that has one (e.g. ``"figures"``)."""
    mods = []
    for name in TOPICS:
        full = f"wecode.{name}.{kind}"
        if importlib.util.find_spec(full) is not None:
            mods.append(importlib.import_module(full))
    return mods


@functools.lru_cache(maxsize=None)
def sections() -> tuple:
    """Every topic's ``SECTIONS``, in the order of :data:`TOPICS`."""
    return tuple(s for name in TOPICS for s in topic_package(name).SECTIONS)


def derivation_modules() -> list[str]:
    """Names of the modules of :mod:`wecode.derivations`, topic by topic."""
    return [d for name in TOPICS for d in topic_package(name).DERIVATIONS]
