"""Errata: printed equations of the textbook that fail an independent check.

Each topic keeps its entries in ``wecode/<topic>/errata.py`` as a list ``ERRATA`` of
:class:`Erratum`; :func:`all_errata` collects them in equation order for the book's errata page.
"""
from __future__ import annotations

import dataclasses

__all__ = ["Erratum", "all_errata"]

@dataclasses.dataclass(frozen=True)
class Erratum:
    """One printed equation that fails a check.

    Attributes
    ----------
    number : str
        Equation number, e.g. ``"3.139"``, or a table, e.g. ``"Table 3.2"``.
    printed : str
        What the book prints (LaTeX, without ``$``), as far as the extraction shows it.
    correct : str
        What is right, as wecode implements it (LaTeX, without ``$``).
    shown_by : str
        How it was shown: the derivation or test, named so a reader can run it.
    note : str
        Anything else the reader should know (may be empty).
    """

    number: str
    printed: str
    correct: str
    shown_by: str
    note: str = ""

    @property
    def heading(self) -> str:
        """``Eq. (3.139)`` for an equation, ``Table 3.2`` for a table."""
        return self.number if self.number.startswith("Table ") else f"Eq. ({self.number})"


def _sort_key(number: str):
    """Equations in order; a table ``Table 3.2`` before the equations of its chapter."""
    from ._registry import equation_sort_key
    if number.startswith("Table "):
        chapter, _, rest = number[len("Table "):].partition(".")
        return int(chapter), -1, rest
    return equation_sort_key(number)


def all_errata() -> list[Erratum]:
    """Every erratum of every topic, in equation order."""
    from ._topics import topic_submodules

    entries: list[Erratum] = [e for mod in topic_submodules("errata") for e in mod.ERRATA]
    return sorted(entries, key=lambda e: _sort_key(e.number))
