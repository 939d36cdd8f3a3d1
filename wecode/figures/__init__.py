"""The book's figures, one function each, returning a matplotlib Figure.

``wecode.figures.figure("3.33")`` draws Figure 3.33; ``available_figures()`` lists what is
implemented.  Each topic's figures live in ``wecode/<topic>/figures.py``; this package collects
them from every topic of ``wecode._topics.TOPICS``.  Importing it imports matplotlib, so
``import wecode`` does not: ``wecode.figures`` is loaded on first access.
"""
from .._figures import (FigureInfo, available_figures, figure, figure_info,  # noqa: F401
                        register_figure, save_figure)
from .._lazy import export as _export
from .._topics import topic_submodules as _topic_submodules

__all__ = (["FigureInfo", "available_figures", "figure", "figure_info", "register_figure",
            "save_figure"] + _export(globals(), _topic_submodules("figures")))
