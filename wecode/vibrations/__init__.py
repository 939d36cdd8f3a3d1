"""Vibrations of single degree of freedom systems: Section 4.3.2.1 of the book, Eqs. (4.15)-(4.28)."""
from .._lazy import export
from . import free as _free, forced as _forced, torsional as _tors

#: The book's sections this topic implements: (first, last equation, section, title).
SECTIONS = (("4.15", "4.28", "4.3.2.1", "Single degree of freedom systems"),)
#: Its modules of wecode.derivations.
DERIVATIONS = ("vibrations",)
#: Its public names are also wecode's.
EXPORT = True

__all__ = export(globals(), [_free, _forced, _tors])
