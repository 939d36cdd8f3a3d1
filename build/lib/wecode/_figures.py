"""Registry of the book's figures: one function per figure, each returning a matplotlib Figure.

Topic modules (``wecode/<topic>/figures.py``) import ``register_figure`` from here and define their figure functions with
:func:`register_figure`; the book, the notebooks and the command line all call them through
:func:`figure` (or directly by name, e.g. ``wecode.figures.figure_3_33()``).
"""
from __future__ import annotations

import dataclasses
import pathlib
from typing import Callable

__all__ = ["FigureInfo", "register_figure", "figure", "figure_info", "available_figures",
           "save_figure"]


@dataclasses.dataclass(frozen=True)
class FigureInfo:
    number: str
    caption: str
    function: Callable


_FIGURES: dict[str, FigureInfo] = {}


def register_figure(number: str, caption: str) -> Callable[[Callable], Callable]:
    """Register a function (no required arguments) that draws figure ``number``.

    ``number`` is the book's figure number ("3.33") or, for figures that wecode adds,
    a name with the section it belongs to ("3.14-cp-solidity").
    """
    def decorate(func: Callable) -> Callable:
        if number in _FIGURES:
            raise RuntimeError(f"figure {number} is already registered to "
                               f"{_FIGURES[number].function.__qualname__}")
        _FIGURES[number] = FigureInfo(number, caption, func)
        return func
    return decorate


def figure_info(number: str) -> FigureInfo:
    """The :class:`FigureInfo` of figure ``number``; ``KeyError`` with the known numbers."""
    import wecode.figures  # noqa: F401  (registers every topic's figures)
    number = str(number).strip()
    if number not in _FIGURES:
        known = ", ".join(available_figures())
        raise KeyError(f"no figure {number!r}; implemented figures: {known}")
    return _FIGURES[number]


def figure(number: str, **kwargs):
    """Draw figure ``number`` and return the matplotlib Figure."""
    return figure_info(number).function(**kwargs)


def _sort_key(number: str):
    parts = number.replace("-", ".").split(".")
    return tuple((0, int(p), "") if p.isdigit() else (1, 0, p) for p in parts)


def available_figures() -> list[str]:
    """Numbers of all registered figures, in book order."""
    import wecode.figures  # noqa: F401
    return sorted(_FIGURES, key=_sort_key)


def save_figure(number: str, path: str | pathlib.Path, dpi: int = 150) -> pathlib.Path:
    """Draw figure ``number`` and write it to ``path`` (png, svg or pdf, by suffix)."""
    import matplotlib.pyplot as plt

    path = pathlib.Path(path)
    suffix = path.suffix.lower().lstrip(".")
    if suffix not in {"png", "svg", "pdf"}:
        raise ValueError(f"output file must end in .png, .svg or .pdf, got {path.name!r}")
    fig = figure(number)
    try:
        fig.savefig(path, dpi=dpi, bbox_inches="tight")
    finally:
        plt.close(fig)
    return path
