"""Vibration of cantilevered beams, Euler and Myklestad: Section 4.3.2.2 of the book, Eqs. (4.29)-(4.38)."""
from .._lazy import export
from . import cantilever as _cantilever, myklestad as _myklestad, fem as _fem
from . import reference_data as _reference_data

#: The book's sections this topic implements: (first, last equation, section, title).
SECTIONS = (("4.29", "4.38", "4.3.2.2", "Vibration of cantilevered beams"),)
#: Its modules of wecode.derivations.
DERIVATIONS = ("beams",)
#: Its public names are also wecode's.
EXPORT = True

__all__: list[str] = export(globals(), [_cantilever, _myklestad, _fem, _reference_data])
