"""Loads in an ideal rotor: Section 4.4.1 of the book, Eqs. (4.39)-(4.47)."""
from .._lazy import export
from . import ideal_rotor as _ideal_rotor

#: The book's sections this topic implements: (first, last equation, section, title).
SECTIONS = (
    ("4.39", "4.39", "4.4.1.1", "Thrust"),
    ("4.40", "4.47", "4.4.1.2", "Bending moments and stresses"),
)
#: Its modules of wecode.derivations.
DERIVATIONS = ("loads",)
#: Its public names are also wecode's.
EXPORT = True

__all__: list[str] = export(globals(), [_ideal_rotor])
