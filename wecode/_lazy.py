"""Lazy loading, so that ``import wecode`` costs little more than ``import numpy, scipy``.

Heavy dependencies (pandas, scipy's submodules, matplotlib, sympy) are imported on first use:

* :func:`lazy_module` gives a stand-in for a module that imports it at the first attribute
  access (``pd = lazy_module("pandas")``; ``pd.DataFrame(...)`` then imports pandas);
* a module may list in ``__lazy__`` public names that its own PEP 562 ``__getattr__`` builds on
  first access (e.g. ``TABLE_3_4``, a pandas DataFrame);
* :func:`export` copies a topic's public names into a package namespace (its ``__all__``, plus the
  deprecated aliases a module lists in ``__deprecated__``) and leaves the lazy ones to the
  package's ``__getattr__``, which :func:`export` installs.
"""
from __future__ import annotations

import importlib
import types

__all__ = ["lazy_module", "export", "resolve_lazy"]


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


def export(namespace: dict, modules) -> list[str]:
    """Copy the public names of ``modules`` into ``namespace``; return them as a list.

    The names of each module's ``__all__`` are copied, except those it lists in ``__lazy__``:
    those are looked up on first access by a ``__getattr__`` installed in ``namespace`` (and
    then cached there).  Names listed in ``__deprecated__`` (aliases kept for one release) are
    copied too, but not returned, so they stay out of the package's ``__all__``.
    """
    lazy = namespace.setdefault("_LAZY_NAMES", {})
    deprecated = namespace.setdefault("__deprecated__", [])
    names: list[str] = []
    for mod in modules:
        deferred = set(getattr(mod, "__lazy__", ())) | set(getattr(mod, "_LAZY_NAMES", {}))
        for name in mod.__all__:
            if name in deferred:
                lazy[name] = mod
            else:
                namespace[name] = getattr(mod, name)
        names.extend(mod.__all__)
    for mod in modules:
        # deprecated aliases never hide a public name
        for name in getattr(mod, "__deprecated__", ()):
            if name not in names and name not in namespace:
                namespace[name] = getattr(mod, name)
                deprecated.append(name)

    if lazy and "__getattr__" not in namespace:
        def __getattr__(name):
            return resolve_lazy(namespace, name)
        namespace["__getattr__"] = __getattr__
    return names


def resolve_lazy(namespace: dict, name: str):
    """The lazy name ``name`` of ``namespace`` (see :func:`export`), cached; AttributeError if none."""
    table = namespace.get("_LAZY_NAMES", {})
    if name in table:
        value = getattr(table[name], name)
        namespace[name] = value
        return value
    raise AttributeError(f"module {namespace['__name__']!r} has no attribute {name!r}")


#: pandas, imported on first use (``from .._lazy import pandas as pd``).
pandas = lazy_module("pandas")
