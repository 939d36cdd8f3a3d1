"""Errata: printed equations of the textbook that fail an independent check.

Each topic keeps its entries in ``wecode/<topic>/errata.py`` as a list ``ERRATA`` of
:class:`Erratum` (defined in ``wecode._errata``); :func:`all_errata` collects them in equation
order for the book's errata page.
"""
from __future__ import annotations

from ._errata import Erratum
from ._registry import equation_sort_key
from .beams import errata as _beams
from .hawt import errata as _hawt
from .hinge_spring import errata as _hinge_spring
from .loads import errata as _loads
from .mechanics import errata as _mechanics
from .vawt import errata as _vawt
from .vibrations import errata as _vibrations

__all__ = ["Erratum", "all_errata"]

#: Every topic's errata module, in the book's order (``wecode._topics.TOPICS``).
_TOPIC_ERRATA = (_hawt, _vawt, _mechanics, _vibrations, _beams, _loads, _hinge_spring)


def _sort_key(number: str):
    """Equations in order; a table such as ``Table 3.2`` before the equations of its chapter."""
    if number.startswith("Table "):
        chapter, _, rest = number[len("Table "):].partition(".")
        return int(chapter), -1, rest
    return equation_sort_key(number)


def all_errata() -> list[Erratum]:
    """Every erratum of every topic, in equation order (tables first in their chapter)."""
    entries: list[Erratum] = [e for mod in _TOPIC_ERRATA for e in mod.ERRATA]
    return sorted(entries, key=lambda e: _sort_key(e.number))
