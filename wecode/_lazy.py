"""A stand-in module that imports its target on first attribute access.

``integrate = lazy_module("scipy.integrate")`` at the top of a module keeps ``import wecode``
light (scipy's submodules, pandas) while the code reads as if the module were imported.  Unlike
``lazy_loader.load``, nothing is put into ``sys.modules`` until the first use, so
``tests/test_import_cost.py`` can tell what ``import wecode`` really loads.  The package's
namespaces themselves are plain imports, or ``lazy_loader.attach`` (SPEC 1) in
``wecode/__init__.py``.
"""
from __future__ import annotations

import importlib
import types

__all__ = ["lazy_module"]


class _LazyModule(types.ModuleType):
    """Stand-in for module ``name``: imported at the first attribute access."""

    def __init__(self, name: str):
        super().__init__(name)
        self.__dict__["_lazy_target"] = None

    def _load(self):
        target = self.__dict__["_lazy_target"]
        if target is None:
            target = importlib.import_module(self.__name__)
            self.__dict__["_lazy_target"] = target
        return target

    def __getattr__(self, attr):
        return getattr(self._load(), attr)

    def __dir__(self):
        return dir(self._load())


def lazy_module(name: str) -> types.ModuleType:
    """A stand-in for module ``name`` that imports it on first attribute access."""
    return _LazyModule(name)


#: pandas, imported on first use (``from .._lazy import pandas as pd``).
pandas = lazy_module("pandas")
