"""Vibration of cantilevered beams, Euler and Myklestad: Section 4.3.2.2 of the book, Eqs. (4.29)-(4.38)."""
from .cantilever import *  # noqa: F401,F403
from .myklestad import *  # noqa: F401,F403
from .fem import *  # noqa: F401,F403
from .reference_data import *  # noqa: F401,F403
from . import cantilever as _cantilever, myklestad as _myklestad, fem as _fem
from . import reference_data as _reference_data

__all__: list[str] = (list(_cantilever.__all__) + list(_myklestad.__all__) + list(_fem.__all__)
                      + list(_reference_data.__all__))
