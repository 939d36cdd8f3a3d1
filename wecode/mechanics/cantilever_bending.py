"""Section 4.3.1.2: bending of a uniformly loaded cantilevered beam, Eqs. (4.1)-(4.3).

A wind turbine blade is, to a first approximation, a cantilevered beam.  Under a uniform load w
(force per unit length) the bending moment falls parabolically from the root to the free tip.

References
----------
Manwell, J. F., McGowan, J. G., Rogers, A. L. (2009) *Wind Energy Explained: Theory, Design
and Application*, 2nd ed., Wiley, Section 4.3.1.2.
"""
from __future__ import annotations

import numpy as np

from .._registry import implements
from .._validation import (as_float_array, broadcast, check_nonnegative, check_positive,
                          check_range, scalar_or_array)

__all__ = ["uniform_load_bending_moment", "max_bending_moment_uniform_load",
           "max_bending_stress"]


def _uniform_load_bending_moment(w, length, x):
    """Kernel of (4.1), unchecked (see :func:`uniform_load_bending_moment`)."""
    return 0.5 * w * (length - x) ** 2


@implements("4.1", "Bending moment along a uniformly loaded cantilever",
            r"M(x) = \frac{w}{2}\,(L - x)^2", kernel=_uniform_load_bending_moment)
def uniform_load_bending_moment(x, load_per_length, length):
    r"""Bending moment at a distance x from the fixed end of a uniformly loaded cantilever, Eq. (4.1).

    Parameters
    ----------
    x : array_like
        Distance from the fixed (root) end [m], 0 ≤ x ≤ L.
    load_per_length : array_like
        Uniform load w [N/m], ≥ 0.
    length : array_like
        Beam length L [m], > 0.

    Returns
    -------
    numpy.ndarray or float
        Bending moment M [N·m], broadcast over the inputs.

    References
    ----------
    Manwell et al. (2009), Eq. (4.1).
    """
    w = check_nonnegative("load_per_length", load_per_length)
    length = check_positive("length", length)
    x = check_range("x", x, 0.0)
    x, w, length = broadcast(x=x, load_per_length=w, length=length)
    if np.any(x > length):
        raise ValueError("x must be in [0, length] (distance from the fixed end)")
    return scalar_or_array(_uniform_load_bending_moment(w, length, x))


def _max_bending_moment_uniform_load(w, length):
    """Kernel of (4.2), unchecked (see :func:`max_bending_moment_uniform_load`)."""
    return 0.5 * w * length**2


@implements("4.2", "Maximum bending moment of a uniformly loaded cantilever (at the root)",
            r"M_{\max} = \frac{wL^2}{2} = \frac{WL}{2}", kernel=_max_bending_moment_uniform_load)
def max_bending_moment_uniform_load(load_per_length, length):
    r"""Root bending moment of a uniformly loaded cantilever, Eq. (4.2).

    Parameters
    ----------
    load_per_length : array_like
        Uniform load w [N/m], ≥ 0.  For a total load W use ``W / L``.
    length : array_like
        Beam length L [m], > 0.

    Returns
    -------
    numpy.ndarray or float
        M_max [N·m], at the fixed end x = 0.
    """
    w = check_nonnegative("load_per_length", load_per_length)
    length = check_positive("length", length)
    w, length = broadcast(load_per_length=w, length=length)
    return scalar_or_array(_max_bending_moment_uniform_load(w, length))


def _max_bending_stress(m, c, inertia):
    """Kernel of (4.3), unchecked (see :func:`max_bending_stress`)."""
    return m * c / inertia


@implements("4.3", "Maximum bending stress at the outer fibre",
            r"\sigma_{\max} = \frac{M_{\max}\,c}{I}", kernel=_max_bending_stress)
def max_bending_stress(moment, distance_from_neutral_axis, area_moment_of_inertia):
    r"""Bending stress at distance c from the neutral axis, Eq. (4.3).

    Parameters
    ----------
    moment : array_like
        Bending moment M [N·m] (the root moment M_max for the maximum stress).
    distance_from_neutral_axis : array_like
        Distance c of the outer fibre from the neutral axis [m], > 0 (about half the
        airfoil thickness for a blade bending flapwise).
    area_moment_of_inertia : array_like
        Area moment of inertia I of the section [m⁴], > 0.

    Returns
    -------
    numpy.ndarray or float
        Stress σ [Pa], with the sign of ``moment``.
    """
    m = as_float_array("moment", moment)
    c = check_positive("distance_from_neutral_axis", distance_from_neutral_axis)
    inertia = check_positive("area_moment_of_inertia", area_moment_of_inertia)
    m, c, inertia = broadcast(moment=m, distance_from_neutral_axis=c,
                              area_moment_of_inertia=inertia)
    return scalar_or_array(_max_bending_stress(m, c, inertia))
