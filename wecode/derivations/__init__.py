"""sympy derivations of the book's closed forms.

Each function returns the derived expressions (sympy objects, in a small dataclass or dict)
so that the book can show them and the tests can assert them.  One module per topic, named in
that topic's ``DERIVATIONS``.  Importing this package imports sympy, so ``import wecode`` does
not: ``wecode.derivations`` is loaded on first access.
"""
import importlib as _importlib

from .._lazy import export as _export
from .._topics import derivation_modules as _derivation_modules

_MODULES = tuple(_importlib.import_module(f"{__name__}.{name}") for name in _derivation_modules())
globals().update({mod.__name__.rsplit(".", 1)[1]: mod for mod in _MODULES})

__all__ = _export(globals(), _MODULES)
