"""Selected topics from basic mechanics: Section 4.3.1 of the book, Eqs. (4.1)-(4.14)."""
from .._lazy import export
from . import cantilever_bending as _cb, rotation as _rot, gears as _gears, gyroscope as _gyro

#: The book's sections this topic implements: (first, last equation, section, title).
SECTIONS = (
    ("4.1", "4.3", "4.3.1.2", "Bending of cantilevered beams"),
    ("4.4", "4.9", "4.3.1.3", "Rigid body planar rotation"),
    ("4.10", "4.11", "4.3.1.4", "Gears and gear ratios"),
    ("4.12", "4.14", "4.3.1.5", "Gyroscopic motion"),
)
#: Its modules of wecode.derivations.
DERIVATIONS = ("mechanics",)
#: Its public names are also wecode's.
EXPORT = True

__all__ = export(globals(), [_cb, _rot, _gears, _gyro])
