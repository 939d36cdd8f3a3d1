"""sympy derivations of the book's closed forms.

Each function returns the derived expressions (sympy objects, in a small dataclass or dict)
so that the book can show them and the tests can assert them.  One module per topic.
"""
from . import (betz, simplified_method, vawt, mechanics, vibrations, beams, loads,
               hinge_spring)

_MODULES = (betz, simplified_method, vawt, mechanics, vibrations, beams, loads, hinge_spring)
from .betz import *  # noqa: F401,F403
from .simplified_method import *  # noqa: F401,F403
from .vawt import *  # noqa: F401,F403
from .mechanics import *  # noqa: F401,F403
from .vibrations import *  # noqa: F401,F403
from .beams import *  # noqa: F401,F403
from .loads import *  # noqa: F401,F403
from .hinge_spring import *  # noqa: F401,F403

__all__ = [name for mod in _MODULES for name in mod.__all__]
