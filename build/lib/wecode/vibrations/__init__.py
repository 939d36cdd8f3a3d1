"""Vibrations of single degree of freedom systems: Section 4.3.2.1 of the book, Eqs. (4.15)-(4.28)."""
from .free import *  # noqa: F401,F403
from .forced import *  # noqa: F401,F403
from .torsional import *  # noqa: F401,F403
from . import free as _free, forced as _forced, torsional as _tors

__all__ = list(_free.__all__) + list(_forced.__all__) + list(_tors.__all__)
