"""Helpers shared by the beam modules (cantilever, Myklestad, finite elements).  Internal."""
from __future__ import annotations

from .._validation import check_count


def check_n_modes(n_modes) -> int:
    """``n_modes`` as an int ≥ 1; ValueError naming it otherwise."""
    return check_count("n_modes", n_modes, 1)
