"""Aerodynamics of vertical axis wind turbines: Section 3.14 of the book.

The straight-blade rotor of de Vries's single stream tube analysis (3.146)-(3.164), its high
tip speed ratio closed forms (3.165)-(3.174), and the multiple stream tube theory
(3.175)-(3.178).  Entry points: :func:`single_streamtube` and :func:`multiple_streamtube`,
vectorised over the tip speed ratio; airfoils are any object with ``cl(alpha_deg)`` and
``cd(alpha_deg)`` (:class:`wecode.airfoils.AirfoilLike`): the table ``wecode.Airfoil`` and the
linear fit ``wecode.LinearAirfoil`` of :mod:`wecode.airfoils`, or :class:`SymmetricLinearAirfoil`
(a ``LinearAirfoil`` with C_l,0 = 0 and optional stall).
"""
from .._lazy import export
from . import airfoils as _af, single_tube as _st, closed_forms as _cf, multiple_tube as _mt
from . import sandia as _sandia

#: The book's sections this topic implements: (first, last equation, section, title).
SECTIONS = (
    ("3.146", "3.174", "3.14.2.1", "Single stream tube analysis"),
    ("3.175", "3.178", "3.14.2.2", "Multiple stream tube momentum theory"),
)
#: Its modules of wecode.derivations.
DERIVATIONS = ("vawt",)
#: Its public names stay under wecode.vawt (several share a name with the HAWT ones).
EXPORT = False

__all__ = export(globals(), [_af, _st, _cf, _mt, _sandia])
