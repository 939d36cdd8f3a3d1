"""The book's figures, one function each, returning a matplotlib Figure.

``wecode.figures.figure("3.33")`` draws Figure 3.33; ``available_figures()`` lists what is
implemented.  Each topic's figures live in ``wecode/<topic>/figures.py``.
"""
from .._figures import (FigureInfo, available_figures, figure, figure_info,  # noqa: F401
                        register_figure, save_figure)
from ..hawt.figures import *  # noqa: F401,F403
from ..vawt.figures import *  # noqa: F401,F403
from ..mechanics.figures import *  # noqa: F401,F403
from ..vibrations.figures import *  # noqa: F401,F403
from ..beams.figures import *  # noqa: F401,F403
from ..loads.figures import *  # noqa: F401,F403
from ..hinge_spring.figures import *  # noqa: F401,F403
