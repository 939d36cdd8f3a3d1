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

#: Every figure is drawn for the book's column: at most this wide (inches) ...
FIGURE_WIDTH_IN = 5.0
#: ... with no text smaller than this (points), so that on a 390 px phone, where the column
#: shows a figure about 340 CSS px wide, its smallest text is still at least 8 CSS px
#: (9 pt at 96/72 px per pt, scaled by 340 px over the 5 in = 480 px of the image: 8.5 px).
MIN_FONT_PT = 9.0


def _wrap(text: str, width: int) -> str:
    """``text`` broken into lines of at most ``width`` characters at spaces outside mathtext
    (``$...$``)."""
    words, lines, line = [], [], ""
    for i, part in enumerate(text.split("$")):
        pieces = part.split(" ") if i % 2 == 0 else [part]
        if i % 2:
            words[-1:] = [words[-1] + "$" + part + "$"] if words else ["$" + part + "$"]
            continue
        if words and pieces:
            words[-1] += pieces.pop(0)
        words += pieces
    for word in words:
        if line and len(line) + 1 + len(word) > width:
            lines.append(line)
            line = word
        else:
            line = f"{line} {word}" if line else word
    return "\n".join(lines + [line])


def _tight_layout(fig):
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        fig.tight_layout()


def fit_for_column(fig):
    """Size ``fig`` for the book's column (style only): at most :data:`FIGURE_WIDTH_IN` wide
    (the height scaled by the square root of the width's factor, as the text keeps its size)
    and no text smaller than :data:`MIN_FONT_PT`.  Returns ``fig``."""
    import matplotlib.text

    width, height = fig.get_size_inches()
    if width > FIGURE_WIDTH_IN:
        fig.set_size_inches(FIGURE_WIDTH_IN, height * (FIGURE_WIDTH_IN / width) ** 0.5)
    for ax in fig.axes:
        for axis in ax._axis_map.values() if hasattr(ax, "_axis_map") else (ax.xaxis, ax.yaxis):
            for tick in axis.get_major_ticks() + axis.get_minor_ticks():
                size = tick.label1.get_fontsize()
                if size < MIN_FONT_PT:
                    axis.set_tick_params(which="both", labelsize=MIN_FONT_PT)
                    break
    for text in fig.findobj(matplotlib.text.Text):
        if text.get_fontsize() < MIN_FONT_PT:
            text.set_fontsize(MIN_FONT_PT)
    manual = fig.subplotpars.left == 0 or any(ax.name == "3d" for ax in fig.axes)
    if width > FIGURE_WIDTH_IN and fig.get_layout_engine() is None and not manual:
        _tight_layout(fig)
    # Text outside the axes (a long title) widens the saved image, which is cropped to what is
    # drawn: such a title is broken into lines; then what is still too wide (labels beside
    # the axes) narrows the figure by the excess.
    renderer = getattr(fig.canvas, "get_renderer", lambda: None)()
    if renderer is not None:
        limit = FIGURE_WIDTH_IN * fig.dpi
        titles = [t for ax in fig.axes for t in (ax.title, ax._left_title, ax._right_title)]
        titles += [fig._suptitle] if getattr(fig, "_suptitle", None) is not None else []
        for title in titles:
            text = title.get_text()
            wide = title.get_window_extent(renderer).width if text else 0.0
            if wide > 0.95 * limit:
                title.set_text(_wrap(text, int(len(text) * 0.9 * limit / wide)))
        drawn = fig.get_tightbbox(renderer).width
        if drawn > FIGURE_WIDTH_IN + 0.05:
            width, height = fig.get_size_inches()
            fig.set_size_inches(max(0.6 * width, width - (drawn - FIGURE_WIDTH_IN)), height)
        if fig.get_layout_engine() is None and not manual:
            _tight_layout(fig)
    return fig


def register_figure(number: str, caption: str) -> Callable[[Callable], Callable]:
    """Register a function (no required arguments) that draws figure ``number``.

    ``number`` is the book's figure number ("3.33") or, for figures that wecode adds,
    a name with the section it belongs to ("3.14-cp-solidity").  A number registered twice
    raises :class:`wecode.RegistryError`.  The function returned draws the figure and sizes it
    for the book's column (``fit_for_column``).
    """
    import functools

    def decorate(func: Callable) -> Callable:
        if number in _FIGURES:
            raise RegistryError(f"figure {number} is already registered to "
                                f"{_FIGURES[number].function.__qualname__}")

        @functools.wraps(func)
        def draw(*args, **kwargs):
            return fit_for_column(func(*args, **kwargs))

        _FIGURES[number] = FigureInfo(number, caption, draw)
        return draw
    return decorate


def registered_figures() -> dict[str, FigureInfo]:
    """The figures registered so far, by number (those of the topics imported until now)."""
    return _FIGURES
