"""wecode: a validated companion to *Wind Energy Explained* (Manwell, McGowan, Rogers, 2nd ed.).

Sections 3.10-3.14 (rotor design and performance, the simplified method, drag and blade
number, vertical axis rotors) and Chapter 4 up to the hinge-spring flap model.

The topic modules are the API, as in pvlib: :mod:`wecode.hawt`, :mod:`wecode.vawt`,
:mod:`wecode.mechanics`, :mod:`wecode.vibrations`, :mod:`wecode.beams`, :mod:`wecode.loads`,
:mod:`wecode.hinge_spring`, with :mod:`wecode.figures`, :mod:`wecode.derivations`,
:mod:`wecode.validation` and :mod:`wecode.exercises` beside them (``wecode.hawt.Rotor``,
``wecode.beams.myklestad_frequencies``).  This namespace keeps the cross-cutting names: every
numbered equation is findable by its number, every figure by its::

    >>> import wecode
    >>> f = wecode.equation("3.145")
    >>> round(float(f(7.0, 3)), 4)
    0.5433

``import wecode`` is light: the topic modules are loaded on first access (``lazy_loader``,
SPEC 1), and pandas, matplotlib, sympy and scipy's submodules when a function needs them.
"""
import lazy_loader as _lazy_loader

from . import constants  # noqa: F401
from ._errors import NoSolutionError  # noqa: F401
from ._registry import Equation, RegistryError, implements  # noqa: F401
from .airfoils import Airfoil, AirfoilLike, DesignPoint, LinearAirfoil, check_airfoil  # noqa: F401
from .constants import AIR_DENSITY, BETZ_LIMIT, GRAVITY  # noqa: F401

__version__ = "0.1.0"  # the one place the version is written (pyproject.toml reads it)

_EAGER = ["Equation", "RegistryError", "implements", "NoSolutionError", "constants",
          "AIR_DENSITY", "BETZ_LIMIT", "GRAVITY", "airfoils", "Airfoil", "AirfoilLike",
          "DesignPoint", "LinearAirfoil", "check_airfoil"]

#: The subpackages, loaded on first access.
_SUBMODULES = ["hawt", "vawt", "mechanics", "vibrations", "beams", "loads", "hinge_spring",
               "figures", "derivations", "validation", "exercises", "errata"]

_lazy_getattr, _lazy_dir, _lazy_all = _lazy_loader.attach(
    __name__, submodules=_SUBMODULES,
    submod_attrs={"_catalogue": ["equation", "equation_info", "catalogue"],
                  "figures": ["figure"],
                  "beams": ["MyklestadConvergenceError"],
                  "vawt": ["NoMomentumSolutionError"]})

__all__ = sorted(set(_EAGER) | set(_lazy_all))


def __getattr__(name):
    if name in _lazy_all:
        return _lazy_getattr(name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__():
    return list(__all__)
