"""Helpers shared by the beam modules (cantilever, Myklestad, finite elements).  Internal."""
from __future__ import annotations

import numpy as np


def check_n_modes(n_modes) -> int:
    """``n_modes`` as an int ≥ 1; ValueError naming it otherwise."""
    if isinstance(n_modes, bool) or not isinstance(n_modes, (int, np.integer)):
        raise ValueError(f"n_modes must be an integer >= 1, got {n_modes!r}")
    if n_modes < 1:
        raise ValueError(f"n_modes must be an integer >= 1, got {n_modes}")
    return int(n_modes)
