"""Section 4.3.1.3: rigid body planar rotation, Eqs. (4.4)-(4.9).

Angular momentum, Newton's second law for rotation, rotational kinetic energy and power, for a
body of polar mass moment of inertia J turning at Ω about a fixed axis.

References
----------
Manwell, J. F., McGowan, J. G., Rogers, A. L. (2009) *Wind Energy Explained: Theory, Design
and Application*, 2nd ed., Wiley, Section 4.3.1.3.
"""
from __future__ import annotations

import numpy as np

from .._registry import implements
from .._validation import (as_float_array, broadcast, check_positive, check_same_length,
                          scalar_or_array)

__all__ = ["angular_momentum", "net_moment_from_momentum", "angular_acceleration",
           "rotational_kinetic_energy", "rotational_power"]


def _angular_momentum(j, omega):
    """Kernel of (4.4), unchecked (see :func:`angular_momentum`)."""
    j, omega = broadcast(polar_inertia=j, rotor_speed=omega)
    return j * omega


@implements("4.4", "Angular momentum of a rotating body", r"H = J\,\Omega",
            kernel=_angular_momentum)
def angular_momentum(polar_inertia, rotor_speed):
    r"""Angular momentum H = JΩ, Eq. (4.4).

    Parameters
    ----------
    polar_inertia : array_like
        Polar mass moment of inertia J [kg·m²], > 0.
    rotor_speed : array_like
        Rotational speed Ω [rad/s].  A vector Ω (last axis of length 3) gives the vector H,
        directed by the right-hand rule.

    Returns
    -------
    numpy.ndarray or float
        H [kg·m²/s] (N·m·s).
    """
    j = check_positive("polar_inertia", polar_inertia)
    omega = as_float_array("rotor_speed", rotor_speed)
    return scalar_or_array(_angular_momentum(j, omega))


def _net_moment_from_momentum(h, t):
    """Kernel of (4.5), unchecked (see :func:`net_moment_from_momentum`)."""
    return np.gradient(h, t, edge_order=2)


@implements("4.5", "Sum of moments equals the rate of change of angular momentum",
            r"\sum M = \dot{H}", kernel=_net_moment_from_momentum)
def net_moment_from_momentum(angular_momentum, time):
    r"""Net moment about the mass centre from a time history of angular momentum, Eq. (4.5).

    The derivative is taken numerically with second-order central differences
    (:func:`numpy.gradient`, one-sided second order at the ends), so it also holds when J varies.

    Parameters
    ----------
    angular_momentum : array_like
        H at each time [N·m·s], 1-D.
    time : array_like
        Times t [s], 1-D, strictly increasing, same length as ``angular_momentum`` (≥ 3).

    Returns
    -------
    numpy.ndarray
        ΣM [N·m] at each time.
    """
    h = as_float_array("angular_momentum", angular_momentum)
    t = as_float_array("time", time)
    if h.ndim != 1 or t.ndim != 1:
        raise ValueError("angular_momentum and time must be 1-D arrays")
    n = check_same_length(angular_momentum=h, time=t)
    if n < 3:
        raise ValueError(f"time must have at least 3 points, got {n}")
    if np.any(np.diff(t) <= 0):
        raise ValueError("time must be strictly increasing")
    return _net_moment_from_momentum(h, t)


def _angular_acceleration(q, j):
    """Kernel of (4.6), (4.7), unchecked (see :func:`angular_acceleration`)."""
    return q / j


@implements("4.6", "Sum of moments for constant inertia", r"\sum M = J\dot{\Omega} = J\alpha",
            kernel=_angular_acceleration)
@implements("4.7", "Sum of torques and angular acceleration", r"\sum Q = J\alpha",
            kernel=_angular_acceleration)
def angular_acceleration(torque, polar_inertia, axis=None):
    r"""Angular acceleration α from the applied torques, Eqs. (4.6)-(4.7).

    Parameters
    ----------
    torque : array_like
        Applied torques Q [N·m], signed (driving positive, generator and loss torques
        negative).  If ``axis`` is given, the torques along that axis are summed; otherwise
        ``torque`` is already the net torque ΣQ.
    polar_inertia : array_like
        Polar mass moment of inertia J [kg·m²], > 0, constant.
    axis : int, optional
        Axis of ``torque`` that holds the individual torques to be summed.

    Returns
    -------
    numpy.ndarray or float
        α [rad/s²].  Zero when the torques balance (constant speed).
    """
    q = as_float_array("torque", torque)
    if axis is not None:
        q = q.sum(axis=axis)
    j = check_positive("polar_inertia", polar_inertia)
    q, j = broadcast(torque=q, polar_inertia=j)
    return scalar_or_array(_angular_acceleration(q, j))


def _rotational_kinetic_energy(j, omega):
    """Kernel of (4.8), unchecked (see :func:`rotational_kinetic_energy`)."""
    j, omega = broadcast(polar_inertia=j, rotor_speed=omega)
    return 0.5 * j * omega**2


@implements("4.8", "Kinetic energy of a rotating body", r"E = \tfrac{1}{2}\,J\,\Omega^2",
            kernel=_rotational_kinetic_energy)
def rotational_kinetic_energy(polar_inertia, rotor_speed):
    r"""Kinetic energy E = ½JΩ², Eq. (4.8).

    Parameters
    ----------
    polar_inertia : array_like
        J [kg·m²], > 0.
    rotor_speed : array_like
        Ω [rad/s].

    Returns
    -------
    numpy.ndarray or float
        E [J].
    """
    j = check_positive("polar_inertia", polar_inertia)
    omega = as_float_array("rotor_speed", rotor_speed)
    return scalar_or_array(_rotational_kinetic_energy(j, omega))


def _rotational_power(q, omega):
    """Kernel of (4.9), unchecked (see :func:`rotational_power`)."""
    q, omega = broadcast(torque=q, rotor_speed=omega)
    return q * omega


@implements("4.9", "Power of a rotating shaft", r"P = Q\,\Omega", kernel=_rotational_power)
def rotational_power(torque, rotor_speed):
    r"""Power P = QΩ transmitted by a torque Q at speed Ω, Eq. (4.9).

    Parameters
    ----------
    torque : array_like
        Q [N·m].
    rotor_speed : array_like
        Ω [rad/s].

    Returns
    -------
    numpy.ndarray or float
        P [W]; positive when torque and speed have the same sign (power delivered to the body).
    """
    q = as_float_array("torque", torque)
    omega = as_float_array("rotor_speed", rotor_speed)
    return scalar_or_array(_rotational_power(q, omega))
