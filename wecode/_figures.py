"""Registry of the book's figures: one function per figure, each returning a matplotlib Figure.

Topic modules (``wecode/<topic>/figures.py``) import :func:`register_figure` from here and
define their figure functions with it.  This module is a leaf of the import graph; the look-ups
(:func:`wecode.figures.figure`, ``figure_info``, ``available_figures``, ``save_figure``), which
need every topic's figures registered, live in :mod:`wecode.figures`, above the topics.
"""
from __future__ import annotations

import dataclasses
from typing import Callable

from ._registry import RegistryError

__all__ = ["FigureInfo", "register_figure", "registered_figures"]


@dataclasses.dataclass(frozen=True)
class FigureInfo:
    number: str
    caption: str
    function: Callable


_FIGURES: dict[str, FigureInfo] = {}


def register_figure(number: str, caption: str) -> Callable[[Callable], Callable]:
    """Register a function (no required arguments) that draws figure ``number``.

    ``number`` is the book's figure number ("3.33") or, for figures that wecode adds,
    a name with the section it belongs to ("3.14-cp-solidity").  A number registered twice
    raises :class:`wecode.RegistryError`.
    """
    def decorate(func: Callable) -> Callable:
        if number in _FIGURES:
            raise RegistryError(f"figure {number} is already registered to "
                                f"{_FIGURES[number].function.__qualname__}")
        _FIGURES[number] = FigureInfo(number, caption, func)
        return func
    return decorate


def registered_figures() -> dict[str, FigureInfo]:
    """The figures registered so far, by number (those of the topics imported until now)."""
    return _FIGURES
