"""The record of one erratum (:class:`Erratum`), a leaf of the import graph.

Each topic's ``errata.py`` imports it; :mod:`wecode.errata`, above the topics, collects them.
"""
from __future__ import annotations

import dataclasses

__all__ = ["Erratum"]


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
