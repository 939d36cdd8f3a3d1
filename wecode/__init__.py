"""wecode: a validated companion to *Wind Energy Explained* (Manwell, McGowan, Rogers, 2nd ed.).

Sections 3.10-3.14 (rotor design and performance, the simplified method, drag and blade
number, vertical axis rotors) and Chapter 4 up to the hinge-spring flap model.  Every numbered
equation is findable by its number::

    >>> import wecode
    >>> f = wecode.equation("3.145")
    >>> round(float(f(7.0, 3)), 4)
    0.5433

``import wecode`` is light: pandas, matplotlib, sympy and scipy's submodules are imported when a
function needs them, and :mod:`wecode.figures` and :mod:`wecode.derivations` on first access.
"""
import importlib as _importlib

from ._errors import NoSolutionError  # noqa: F401
from . import constants  # noqa: F401
from . import airfoils  # noqa: F401
from ._lazy import export as _export, resolve_lazy as _resolve_lazy
from ._registry import (Equation, RegistryError, catalogue, equation,  # noqa: F401
                        equation_info, implements)
from ._topics import TOPICS as _TOPICS
from . import errata  # noqa: F401

__version__ = "0.1.0"  # the one place the version is written (pyproject.toml reads it)

_PACKAGES = {name: _importlib.import_module(f"{__name__}.{name}") for name in _TOPICS}
globals().update(_PACKAGES)

#: Subpackages loaded on first access (they import matplotlib and sympy).
_LAZY_SUBPACKAGES = ("figures", "derivations")

_names = _export(globals(), [constants, airfoils]
                 + [pkg for pkg in _PACKAGES.values() if pkg.EXPORT])

__all__ = list(dict.fromkeys(
    ["NoSolutionError", "Equation", "RegistryError", "catalogue", "equation", "equation_info",
     "implements", "constants", "airfoils", "errata", "figures", "derivations"]
    + [name for name, pkg in _PACKAGES.items() if not pkg.EXPORT]
    + _names))
del _names


def __getattr__(name):
    # PEP 562: the heavy subpackages and the lazily built names (e.g. TABLE_3_4)
    if name in _LAZY_SUBPACKAGES:
        return _importlib.import_module(f"{__name__}.{name}")
    return _resolve_lazy(globals(), name)


def __dir__():
    return sorted(set(globals()) | set(__all__))
