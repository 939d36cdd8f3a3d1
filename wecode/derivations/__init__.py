"""sympy derivations of the book's closed forms.

Each function returns the derived expressions (sympy objects, in a small dataclass or dict)
so that the book can show them and the tests can assert them.  One module per topic, named in
that topic's ``DERIVATIONS``.  Importing this package imports sympy, so ``import wecode`` does
not: ``wecode.derivations`` is loaded on first access.
"""
from . import betz as _betz
from . import simplified_method as _simplified_method
from . import vawt as _vawt
from . import mechanics as _mechanics
from . import vibrations as _vibrations
from . import beams as _beams
from . import loads as _loads
from . import hinge_spring as _hinge_spring
from .betz import *  # noqa: F401,F403
from .simplified_method import *  # noqa: F401,F403
from .vawt import *  # noqa: F401,F403
from .mechanics import *  # noqa: F401,F403
from .vibrations import *  # noqa: F401,F403
from .beams import *  # noqa: F401,F403
from .loads import *  # noqa: F401,F403
from .hinge_spring import *  # noqa: F401,F403

__all__ = (_betz.__all__ + _simplified_method.__all__ + _vawt.__all__ + _mechanics.__all__
           + _vibrations.__all__ + _beams.__all__ + _loads.__all__ + _hinge_spring.__all__)
