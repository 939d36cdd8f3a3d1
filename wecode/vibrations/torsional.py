"""Section 4.3.2.1: rotational vibration of a disc on a torsional spring, Eq. (4.28).

A body of polar mass moment of inertia J on a shaft of torsional stiffness k_θ fixed at the other
end (Figure 4.6 of the book) obeys the rotational analogue of (4.15): J θ̈ = −k_θ θ.

References
----------
Manwell, J. F., McGowan, J. G., Rogers, A. L. (2009) *Wind Energy Explained: Theory, Design
and Application*, 2nd ed., Wiley, Section 4.3.2.1.
"""
from __future__ import annotations

import numpy as np

from .._registry import implements
from .._validation import as_float_array, broadcast, scalar_or_array
from . import _common

__all__ = ["torsional_acceleration", "torsional_natural_frequency", "torsional_free_response"]

_NAMES = ("polar_inertia", "torsional_stiffness")


def _torsional_acceleration(th, j, k):
    """Kernel of (4.28), unchecked (see :func:`torsional_acceleration`)."""
    return -k * th / j


@implements("4.28", "Equation of motion of a disc on a torsional spring",
            r"J\ddot{\theta} = -k_\theta\,\theta", kernel=_torsional_acceleration)
def torsional_acceleration(angle, polar_inertia, torsional_stiffness):
    r"""Angular acceleration of a disc on a torsional spring, Eq. (4.28).

    Parameters
    ----------
    angle : array_like
        Twist θ from equilibrium [rad].
    polar_inertia : array_like
        J [kg·m²], > 0.
    torsional_stiffness : array_like
        k_θ [N·m/rad], > 0.

    Returns
    -------
    numpy.ndarray or float
        θ̈ [rad/s²].
    """
    th = as_float_array("angle", angle)
    j, k = _common.mass_and_stiffness(polar_inertia, torsional_stiffness, _NAMES)
    th, j, k = broadcast(angle=th, polar_inertia=j, torsional_stiffness=k)
    return scalar_or_array(_torsional_acceleration(th, j, k))


def torsional_natural_frequency(polar_inertia, torsional_stiffness):
    r"""Natural frequency ω_n = √(k_θ/J) of a disc on a torsional spring [rad/s].

    Parameters
    ----------
    polar_inertia : array_like
        J [kg·m²], > 0.
    torsional_stiffness : array_like
        k_θ [N·m/rad], > 0.
    """
    j, k = _common.mass_and_stiffness(polar_inertia, torsional_stiffness, _NAMES)
    return scalar_or_array(np.sqrt(k / j))


def torsional_free_response(t, polar_inertia, torsional_stiffness, angle0, rate0=0.0):
    r"""Free response θ(t) of a disc on a torsional spring, the analogue of Eq. (4.17).

    .. math:: \theta(t) &= \theta_0\cos(\omega_n t) + \frac{\dot\theta_0}{\omega_n}
              \sin(\omega_n t), \\
              \omega_n &= \sqrt{k_\theta/J}

    Parameters
    ----------
    t : array_like
        Time [s].
    polar_inertia : array_like
        J [kg·m²], > 0.
    torsional_stiffness : array_like
        k_θ [N·m/rad], > 0.
    angle0 : array_like
        Twist at t = 0 [rad].
    rate0 : array_like, default 0
        Angular velocity at t = 0 [rad/s].

    Returns
    -------
    numpy.ndarray or float
        θ(t) [rad].
    """
    wn = np.asarray(torsional_natural_frequency(polar_inertia, torsional_stiffness))
    return _common.undamped_response(t, wn, angle0, rate0, names=("angle0", "rate0"))
