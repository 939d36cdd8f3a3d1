"""Selected topics from basic mechanics: Section 4.3.1 of the book, Eqs. (4.1)-(4.14)."""
from .cantilever_bending import *  # noqa: F401,F403
from .rotation import *  # noqa: F401,F403
from .gears import *  # noqa: F401,F403
from .gyroscope import *  # noqa: F401,F403
from . import cantilever_bending as _cb, rotation as _rot, gears as _gears, gyroscope as _gyro

__all__ = list(_cb.__all__) + list(_rot.__all__) + list(_gears.__all__) + list(_gyro.__all__)
