"""The linearized hinge-spring blade rotor model: Section 4.4.2 of the book, Eqs. (4.48)-(4.76)."""
from .._lazy import export
from . import flapping as _flapping, rotating_beam as _rotating_beam

#: The book's sections this topic implements: (first, last equation, section, title).
SECTIONS = (
    ("4.48", "4.61", "4.4.2.4", "Development of flapping blade model"),
    ("4.62", "4.75", "4.4.2.5", "Derivation of flapping equation of motion (free)"),
    ("4.76", "4.76", "4.4.2.6", "Equations of motion (forced)"),
)
#: Its modules of wecode.derivations.
DERIVATIONS = ("hinge_spring",)
#: Its public names are also wecode's.
EXPORT = True

__all__: list[str] = export(globals(), [_flapping, _rotating_beam])
