"""The book's figures, one function each, returning a matplotlib Figure.

``wecode.figures.figure("3.33")`` (also ``wecode.figure("3.33")``) draws Figure 3.33;
``available_figures()`` lists what is implemented.  Each topic's figures live in
``wecode/<topic>/figures.py``, registered with ``register_figure`` (``wecode._figures``); this
package imports them all (plainly: it sits above the topics in the import graph) and re-exports
their figure functions.  Importing it imports matplotlib, so ``import wecode`` does not:
``wecode.figures`` is loaded on first access.
"""
import pathlib

from .._figures import FigureInfo, registered_figures
from .._figures import register_figure as register_figure
from ..hawt import figures as _hawt_figures
from ..hawt import figures_phase_vi as _hawt_figures_phase_vi
from ..vawt import figures as _vawt_figures
from ..mechanics import figures as _mechanics_figures
from ..vibrations import figures as _vibrations_figures
from ..beams import figures as _beams_figures
from ..loads import figures as _loads_figures
from ..hinge_spring import figures as _hinge_spring_figures
from ..hawt.figures import *  # noqa: F401,F403
from ..hawt.figures_phase_vi import *  # noqa: F401,F403
from ..vawt.figures import *  # noqa: F401,F403
from ..mechanics.figures import *  # noqa: F401,F403
from ..vibrations.figures import *  # noqa: F401,F403
from ..beams.figures import *  # noqa: F401,F403
from ..loads.figures import *  # noqa: F401,F403
from ..hinge_spring.figures import *  # noqa: F401,F403

# (wecode.hawt.figures re-exports its Phase VI figures: each name once)
__all__ = list(dict.fromkeys(
    ["FigureInfo", "available_figures", "figure", "figure_info", "register_figure", "save_figure"]
    + _hawt_figures.__all__ + _hawt_figures_phase_vi.__all__ + _vawt_figures.__all__
    + _mechanics_figures.__all__ + _vibrations_figures.__all__ + _beams_figures.__all__
    + _loads_figures.__all__ + _hinge_spring_figures.__all__))


#: The numbers printed in the book for the figures that it adds ("Figure W4.1"), by the name
#: they are registered under (tests/test_cli.py checks them against the pages' captions).
PRINTED = {
    "3.13-s809-polars": "W3.1",
    "3.14-closed-form-error": "W3.2",
    "3.14-induction-azimuth": "W3.3",
    "3.14-cp-tsr": "W3.4",
    "3.14-sandia": "W3.5",
    "4.3-fan-plot": "W4.1",
    "4.4-ideal-rotor-loads": "W4.2",
    "4.4-hinge-offset": "W4.3",
    "4.4-frequency-vs-speed": "W4.4",
    "4.4-flap-azimuth": "W4.5",
}
_BY_PRINTED = {v.lower(): k for k, v in PRINTED.items()}


def printed_number(number: str) -> str:
    """The number the book prints for figure ``number`` ("W4.1" for "4.3-fan-plot")."""
    return PRINTED.get(number, number)


def figure_info(number: str) -> FigureInfo:
    """The :class:`FigureInfo` of figure ``number`` (as printed, "3.33" or "W4.1", or as
    registered, "4.3-fan-plot"); ``KeyError`` with the known numbers."""
    number = str(number).strip()
    number = _BY_PRINTED.get(number.lower().removeprefix("figure").strip(), number)
    figures = registered_figures()
    if number not in figures:
        known = ", ".join(printed_number(n) for n in available_figures())
        raise KeyError(f"no figure {number!r}; implemented figures: {known}")
    return figures[number]


def figure(number: str, **kwargs):
    """Draw figure ``number`` (``"3.33"``) and return the matplotlib Figure."""
    return figure_info(number).function(**kwargs)


def _sort_key(number: str):
    parts = number.replace("-", ".").split(".")
    return tuple((0, int(p), "") if p.isdigit() else (1, 0, p) for p in parts)


def available_figures() -> list[str]:
    """Numbers of all registered figures, in book order."""
    return sorted(registered_figures(), key=_sort_key)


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
