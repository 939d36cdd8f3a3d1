"""The catalogue of the book's equations: :func:`equation`, :func:`equation_info`, :func:`catalogue`.

These look-ups need every topic's equations registered, so this module imports every topic
package (plainly, at the top): it sits above the topics in the import graph, and
:mod:`wecode._registry`, which the topics import to register their equations, stays a leaf.
``wecode.equation`` and the others are loaded from here on first access.
"""
from __future__ import annotations

import dataclasses
import inspect
from typing import Callable

from . import beams, hawt, hinge_spring, loads, mechanics, vawt, vibrations
from ._registry import CATALOGUE, Equation, equation_sort_key, registered

__all__ = ["equation", "equation_info", "catalogue", "code_objects", "sections", "TOPIC_PACKAGES"]

#: The topic packages, in the book's order (the names of :data:`wecode._topics.TOPICS`).
TOPIC_PACKAGES = {"hawt": hawt, "vawt": vawt, "mechanics": mechanics, "vibrations": vibrations,
                  "beams": beams, "loads": loads, "hinge_spring": hinge_spring}


def sections() -> tuple:
    """Every topic's ``SECTIONS`` ((first, last, section, title) ranges), in the book's order."""
    return tuple(s for pkg in TOPIC_PACKAGES.values() for s in pkg.SECTIONS)


def _section_of(number: str) -> tuple[str, str]:
    k = equation_sort_key(number)[:2]
    for first, last, sec, title in sections():
        if equation_sort_key(first)[:2] <= k <= equation_sort_key(last)[:2]:
            return sec, title
    raise KeyError(number)


def equation_info(number: str) -> Equation:
    """The :class:`~wecode.Equation` record for ``number`` (implemented or not).

    Raises
    ------
    KeyError
        If ``number`` is not a numbered equation of the textbook (Sections 3.10-3.14, Chapter 4).
    """
    implemented = registered()
    number = str(number).strip().strip("()")
    if number in implemented:
        eq = implemented[number]
        if not eq.section:
            sec, title = _section_of(number)
            eq = implemented[number] = dataclasses.replace(eq, section=sec, section_title=title)
        return eq
    if number not in CATALOGUE:
        raise KeyError(
            f"no equation {number!r} in Sections 3.10-3.14 or Chapter 4 of the textbook: "
            f"wecode covers 3.110-3.178, 4.1-4.32, 4.33a, 4.33b and 4.34-4.76")
    sec, title = _section_of(number)
    return Equation(number, sec, title)


def equation(number: str) -> Callable:
    """Return the function that implements equation ``number`` of the book.

    >>> import wecode
    >>> wecode.equation("3.145").__name__
    'wilson_max_power_coefficient'

    Raises
    ------
    KeyError
        If the number is not in the textbook, or is in it but not implemented yet.
    """
    info = equation_info(number)
    if info.function is None:
        raise KeyError(f"equation {info.number} (Section {info.section}) is not implemented yet")
    return info.function


def catalogue() -> list[Equation]:
    """Every numbered equation of the textbook, in order, implemented or not."""
    return [equation_info(n) for n in CATALOGUE]


def _code_of(func) -> object | None:
    func = inspect.unwrap(func)
    func = getattr(func, "__func__", func)          # a staticmethod or classmethod
    return getattr(func, "__code__", None)


def code_objects() -> dict[object, tuple[str, ...]]:
    """The code objects of every registered function and kernel, with the numbers each computes.

    For tests: a profiler that sees one of these code objects run knows that the registered
    equations it maps to were executed (``tests/conftest.py``).
    """
    codes: dict[object, set[str]] = {}
    for number, eq in registered().items():
        for f in (eq.function, eq.kernel):
            code = _code_of(f) if f is not None else None
            if code is not None:
                codes.setdefault(code, set()).add(number)
    return {code: tuple(sorted(numbers)) for code, numbers in codes.items()}
