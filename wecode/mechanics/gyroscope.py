"""Section 4.3.1.5: gyroscopic motion, Eqs. (4.12)-(4.14).

A body spinning with angular momentum JΩ that precesses at rate ω about an axis perpendicular
to Ω carries a moment JΩω about the third axis (the principal theorem of the gyroscope).
Yawing a spinning rotor loads it this way.

References
----------
Manwell, J. F., McGowan, J. G., Rogers, A. L. (2009) *Wind Energy Explained: Theory, Design
and Application*, 2nd ed., Wiley, Section 4.3.1.5.
"""
from __future__ import annotations

import numpy as np

from .._registry import implements
from .._validation import (as_float_array, broadcast, check_nonnegative, check_positive,
                          scalar_or_array)

__all__ = ["gyroscopic_moment", "precession_rate", "gyroscopic_moment_vector"]


def _gyroscopic_moment(j, spin, prec):
    """Kernel of (4.12), unchecked (see :func:`gyroscopic_moment`)."""
    return j * spin * prec


@implements("4.12", "Gyroscopic moment: weight times arm balances spin momentum times "
            "precession rate", r"W a = J\,\Omega\,\omega", kernel=_gyroscopic_moment)
def gyroscopic_moment(polar_inertia, spin_speed, precession_rate):
    r"""Magnitude of the gyroscopic moment JΩω, Eq. (4.12).

    For the wheel of Figure 4.3 this moment is supplied by the weight W at arm a: Wa = JΩω.
    It acts about the axis perpendicular to both the spin and the precession axes.

    Parameters
    ----------
    polar_inertia : array_like
        Polar mass moment of inertia J about the spin axis [kg·m²], > 0.
    spin_speed : array_like
        Spin speed Ω [rad/s], ≥ 0.
    precession_rate : array_like
        Precession (for a rotor, yaw) rate ω about an axis perpendicular to Ω [rad/s], ≥ 0.

    Returns
    -------
    numpy.ndarray or float
        Moment [N·m].
    """
    j = check_positive("polar_inertia", polar_inertia)
    spin = check_nonnegative("spin_speed", spin_speed)
    prec = check_nonnegative("precession_rate", precession_rate)
    j, spin, prec = broadcast(polar_inertia=j, spin_speed=spin, precession_rate=prec)
    return scalar_or_array(_gyroscopic_moment(j, spin, prec))


def _precession_rate(w, a, j, spin):
    """Kernel of (4.13), unchecked (see :func:`precession_rate`)."""
    return w * a / (j * spin)


@implements("4.13", "Rate of precession of a gyroscope under a moment Wa",
            r"\omega = \frac{W a}{J\,\Omega}", kernel=_precession_rate)
def precession_rate(weight, arm, polar_inertia, spin_speed):
    r"""Rate of precession of a spinning wheel supported at one end, Eq. (4.13).

    Parameters
    ----------
    weight : array_like
        Weight W [N], ≥ 0.
    arm : array_like
        Distance a from the support to the line of action of the weight [m], > 0.
    polar_inertia : array_like
        J [kg·m²], > 0.
    spin_speed : array_like
        Ω [rad/s], > 0 (a wheel that does not spin does not precess: it falls).

    Returns
    -------
    numpy.ndarray or float
        ω [rad/s].
    """
    w = check_nonnegative("weight", weight)
    a = check_positive("arm", arm)
    j = check_positive("polar_inertia", polar_inertia)
    spin = check_positive("spin_speed", spin_speed)
    w, a, j, spin = broadcast(weight=w, arm=a, polar_inertia=j, spin_speed=spin)
    return scalar_or_array(_precession_rate(w, a, j, spin))


def _gyroscopic_moment_vector(w, s, j3):
    """Kernel of (4.14), unchecked (see :func:`gyroscopic_moment_vector`)."""
    return np.cross(w, j3 * s)


@implements("4.14", "Gyroscopic moment vector", r"\sum \mathbf{M} = W a = "
            r"\boldsymbol{\omega}\times J\boldsymbol{\Omega}", kernel=_gyroscopic_moment_vector)
def gyroscopic_moment_vector(precession_rate, polar_inertia, spin):
    r"""Moment vector needed to precess a spinning body, Eq. (4.14).

    This is the rate of change of the angular momentum J**Ω** when it is carried round at the
    precession rate **ω** (the spin speed itself constant).

    Parameters
    ----------
    precession_rate : array_like, shape (..., 3)
        Precession angular velocity vector **ω** [rad/s].
    polar_inertia : array_like
        J about the spin axis [kg·m²], > 0, broadcast over the leading axes.
    spin : array_like, shape (..., 3)
        Spin angular velocity vector **Ω** [rad/s].

    Returns
    -------
    numpy.ndarray, shape (..., 3)
        **M** [N·m].
    """
    w = as_float_array("precession_rate", precession_rate)
    s = as_float_array("spin", spin)
    j = check_positive("polar_inertia", polar_inertia)
    for name, v in (("precession_rate", w), ("spin", s)):
        if v.ndim < 1 or v.shape[-1] != 3:
            raise ValueError(f"{name} must be a vector with last axis of length 3, "
                             f"got shape {v.shape}")
    w, s, j3 = broadcast(precession_rate=w, spin=s, polar_inertia=j[..., None])
    return _gyroscopic_moment_vector(w, s, j3)
