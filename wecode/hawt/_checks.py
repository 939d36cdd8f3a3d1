"""Input checks shared by the HAWT modules (private): blade count, angles, tip speed ratio.

Every check raises ``ValueError`` naming the parameter and its allowed range.
"""
from __future__ import annotations


from .._validation import check_range, check_whole_numbers

#: Largest tip speed ratio accepted by the BEM solvers [-] (the validated range of the book's
#: examples and of the φ grid: λ_r = 50 puts the windmill root at φ ≈ 1.1°).
MAX_TSR = 50.0


def check_blades(blades):
    """Number of blades B: a whole number ≥ 1 (``ValueError`` otherwise)."""
    return check_whole_numbers("blades", blades, 1.0)


def check_angle_deg(name, value):
    """An angle in degrees in [-180, 180] (pitch, twist): larger angles are refused, not wrapped."""
    return check_range(name, value, -180.0, 180.0)


def check_tsr(name, value):
    """A tip speed ratio in (0, :data:`MAX_TSR`]."""
    return check_range(name, value, 0.0, MAX_TSR, low_inclusive=False)
