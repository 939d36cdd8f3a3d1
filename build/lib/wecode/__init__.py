"""wecode: a validated companion to *Wind Energy Explained* (Manwell, McGowan, Rogers, 2nd ed.).

Sections 3.10-3.14 (rotor design and performance, the simplified method, drag and blade
number, vertical axis rotors) and Chapter 4 up to the hinge-spring flap model.  Every numbered
equation is findable by its number::

    >>> import wecode
    >>> f = wecode.equation("3.145")
    >>> round(float(f(7.0, 3)), 4)
    0.5433
"""
from ._errors import NoSolutionError  # noqa: F401
from . import constants  # noqa: F401
from ._registry import (Equation, RegistryError, catalogue, equation,  # noqa: F401
                        equation_info, implements)
from . import hawt, vawt, mechanics, vibrations, beams, loads, hinge_spring  # noqa: F401
from .hawt import *  # noqa: F401,F403
from .mechanics import *  # noqa: F401,F403
from .vibrations import *  # noqa: F401,F403
from .beams import *  # noqa: F401,F403
from .loads import *  # noqa: F401,F403
from .hinge_spring import *  # noqa: F401,F403
from . import derivations, errata, figures  # noqa: F401

__version__ = "0.1.0"  # the one place the version is written (pyproject.toml reads it)

__all__ = (["NoSolutionError", "constants", "Equation", "RegistryError", "catalogue", "equation", "equation_info",
            "implements", "derivations", "errata", "figures", "vawt"]
           + hawt.__all__ + mechanics.__all__ + vibrations.__all__ + beams.__all__
           + loads.__all__ + hinge_spring.__all__)
