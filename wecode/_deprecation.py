"""Deprecated names kept for one release: aliases of renamed functions and renamed keywords.

Both warn with :class:`DeprecationWarning` naming the new spelling.  Every use is listed in
CHANGELOG.md under "Renamed".
"""
from __future__ import annotations

import functools
import warnings

__all__ = ["deprecated_alias", "renamed_keyword", "deprecated_keyword"]


def deprecated_alias(new_func, old_name):
    """Return a wrapper of ``new_func`` under ``old_name`` that warns on every call."""
    @functools.wraps(new_func)
    def alias(*args, **kwargs):
        warnings.warn(f"{old_name} is deprecated and will be removed in the next release; "
                      f"use {new_func.__name__}", DeprecationWarning, stacklevel=2)
        return new_func(*args, **kwargs)
    alias.__name__ = alias.__qualname__ = old_name
    alias.__doc__ = f"Deprecated alias of :func:`{new_func.__name__}` (renamed)."
    return alias


def renamed_keyword(old, new):
    """Decorator: accept keyword ``old`` for one release as ``new``, with a warning."""
    def decorate(func):
        @functools.wraps(func)
        def wrapper(*args, **kwargs):
            if old in kwargs:
                if new in kwargs:
                    raise TypeError(f"{func.__name__}() got both {old!r} (deprecated) and {new!r}")
                warnings.warn(f"{func.__name__}(): keyword {old!r} is deprecated; use {new!r}",
                              DeprecationWarning, stacklevel=2)
                kwargs[new] = kwargs.pop(old)
            return func(*args, **kwargs)
        return wrapper
    return decorate


def deprecated_keyword(deprecated, func, old, new, value, default, *, required=False):
    """The value of keyword ``new``, or of its deprecated spelling ``old`` if that was given.

    ``deprecated`` is the function's ``**deprecated`` (the old keywords it still accepts for one
    release, CHANGELOG.md); ``value`` is what ``new`` received and ``default`` its default.
    Warns with :class:`DeprecationWarning` for ``old``; ``TypeError`` for both spellings, for
    any other keyword and, if ``required``, where neither was given (``value`` is ``None``).
    """
    if deprecated:
        unknown = sorted(set(deprecated) - {old})
        if unknown:
            raise TypeError(f"{func}() got an unexpected keyword argument {unknown[0]!r}")
        if value is not default:
            raise TypeError(f"{func}() got both {old!r} (deprecated) and {new!r}")
        warnings.warn(f"{func}(): keyword {old!r} is deprecated and will be removed in the next "
                      f"release; use {new!r}", DeprecationWarning, stacklevel=3)
        value = deprecated[old]
    if required and value is None:
        raise TypeError(f"{func}() missing required argument {new!r}")
    return value
