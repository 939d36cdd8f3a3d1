"""Aerodynamics of vertical axis wind turbines: Section 3.14 of the book.

The straight-blade rotor of de Vries's single stream tube analysis (3.146)-(3.164), its high
tip speed ratio closed forms (3.165)-(3.174), and the multiple stream tube theory
(3.175)-(3.178).  Entry points: :func:`single_streamtube` and :func:`multiple_streamtube`,
vectorised over the tip speed ratio; airfoils are any object with ``cl(alpha_deg)`` and
``cd(alpha_deg)``: the HAWT code's table ``wecode.Airfoil`` and linear fit
``wecode.LinearAirfoil``, or :class:`SymmetricLinearAirfoil` (a ``LinearAirfoil`` with
C_l,0 = 0 and optional stall).
"""
from .airfoils import *  # noqa: F401,F403
from .single_tube import *  # noqa: F401,F403
from .closed_forms import *  # noqa: F401,F403
from .multiple_tube import *  # noqa: F401,F403
from .sandia import *  # noqa: F401,F403
from . import airfoils as _af, single_tube as _st, closed_forms as _cf, multiple_tube as _mt
from . import sandia as _sandia

__all__ = list(_af.__all__) + list(_st.__all__) + list(_cf.__all__) + list(_mt.__all__) + list(
    _sandia.__all__)
