"""Section 4.3.2.1: free vibration of a single degree of freedom system, Eqs. (4.15)-(4.23).

A mass m on a spring of stiffness k (Figure 4.4 of the book), with or without a viscous damper
of constant c, released from displacement x₀ with velocity ẋ₀.

References
----------
Manwell, J. F., McGowan, J. G., Rogers, A. L. (2009) *Wind Energy Explained: Theory, Design
and Application*, 2nd ed., Wiley, Section 4.3.2.1.

Thomson, W. T., Dahleh, M. D. (1997) *Theory of Vibration with Applications*, 5th ed.,
Prentice Hall, Chapters 1-2.
"""
from __future__ import annotations

import numpy as np

from .._registry import implements
from . import _common
from .._validation import (as_float_array, broadcast, check_nonnegative, check_positive,
                          check_range, scalar_or_array)

__all__ = ["undamped_natural_frequency", "spring_mass_acceleration", "undamped_free_response",
           "harmonic_motion", "free_vibration_amplitude", "free_vibration_phase",
           "critical_damping", "damping_ratio", "damped_natural_frequency",
           "damped_free_amplitude_phase", "damped_free_response"]


def undamped_natural_frequency(mass, stiffness):
    r"""Natural frequency ω_n = √(k/m) of a mass on a spring [rad/s] (defined with Eq. 4.16).

    Parameters
    ----------
    mass : array_like
        m [kg], > 0.
    stiffness : array_like
        k [N/m], > 0.

    Returns
    -------
    numpy.ndarray or float
        ω_n [rad/s].
    """
    m, k = _common.mass_and_stiffness(mass, stiffness)
    return scalar_or_array(np.sqrt(k / m))


def _spring_mass_acceleration(x, v, m, k, c, f):
    """Kernel of (4.24), (4.21), (4.15), unchecked (see :func:`spring_mass_acceleration`)."""
    return (f - c * v - k * x) / m


@implements("4.15", "Equation of motion of an undamped mass on a spring", r"m\ddot{x} = -kx",
            kernel=_spring_mass_acceleration)
@implements("4.21", "Equation of motion with viscous damping",
            r"m\ddot{x} = -c\dot{x} - kx", kernel=_spring_mass_acceleration)
@implements("4.24", "Equation of motion with harmonic forcing",
            r"m\ddot{x} + c\dot{x} + kx = F_0\sin(\omega t)", kernel=_spring_mass_acceleration)
def spring_mass_acceleration(displacement, velocity, mass, stiffness, damping=0.0, force=0.0):
    r"""Acceleration of a mass-spring-damper from Newton's second law, Eqs. (4.15), (4.21), (4.24).

    With c = 0 and F = 0 this is (4.15); with F = 0, (4.21); with F = F₀ sin ωt, (4.24).  Use it
    as the right-hand side of an ODE integration.

    Parameters
    ----------
    displacement : array_like
        x [m], measured from the static equilibrium.
    velocity : array_like
        ẋ [m/s].
    mass : array_like
        m [kg], > 0.
    stiffness : array_like
        k [N/m], > 0.
    damping : array_like, default 0
        Viscous damping constant c [N·s/m], ≥ 0.
    force : array_like, default 0
        External force F(t) at this instant [N], e.g. ``F0 * np.sin(omega * t)``.

    Returns
    -------
    numpy.ndarray or float
        ẍ [m/s²].
    """
    x = as_float_array("displacement", displacement)
    v = as_float_array("velocity", velocity)
    m = check_positive("mass", mass)
    k = check_positive("stiffness", stiffness)
    c = check_nonnegative("damping", damping)
    f = as_float_array("force", force)
    x, v, m, k, c, f = broadcast(displacement=x, velocity=v, mass=m, stiffness=k, damping=c,
                                 force=f)
    return scalar_or_array(_spring_mass_acceleration(x, v, m, k, c, f))


@implements("4.16", "Free undamped response released from rest at x0",
            r"\begin{aligned} "
            r"x &= x_0\cos(\omega_n t), \\ "
            r"\omega_n &= \sqrt{k/m} "
            r"\end{aligned}")
@implements("4.17", "Free undamped response with initial displacement and velocity",
            r"\begin{aligned} "
            r"x &= x_0\cos(\omega_n t) \\ "
            r"&\quad + \frac{\dot{x}_0}{\omega_n}\sin(\omega_n t) "
            r"\end{aligned}")
def undamped_free_response(t, mass, stiffness, x0, v0=0.0):
    r"""Free response of an undamped mass on a spring, Eqs. (4.16)-(4.17).

    With ``v0 = 0`` (released from rest) this is (4.16).

    Parameters
    ----------
    t : array_like
        Time [s].
    mass : array_like
        m [kg], > 0.
    stiffness : array_like
        k [N/m], > 0.
    x0 : array_like
        Displacement at t = 0 [m].
    v0 : array_like, default 0
        Velocity at t = 0 [m/s].

    Returns
    -------
    numpy.ndarray or float
        x(t) [m], broadcast over the inputs.
    """
    return _common.undamped_response(t, np.asarray(undamped_natural_frequency(mass, stiffness)), x0, v0)


def _harmonic_motion(t, c, w, p):
    """Kernel of (4.18), unchecked (see :func:`harmonic_motion`)."""
    return c * np.sin(w * t + p)


@implements("4.18", "Free undamped response as a single sinusoid",
            r"x = C\sin(\omega_n t + \phi)", kernel=_harmonic_motion)
def harmonic_motion(t, amplitude, frequency, phase):
    r"""A single sinusoid x = C sin(ωt + φ), the form (4.18) of the free undamped response.

    Parameters
    ----------
    t : array_like
        Time [s].
    amplitude : array_like
        C [m], ≥ 0 (from (4.19)).
    frequency : array_like
        Angular frequency [rad/s], > 0 (ω_n for free vibration).
    phase : array_like
        φ [rad] (from (4.20)).

    Returns
    -------
    numpy.ndarray or float
        x(t) [m].
    """
    t = as_float_array("t", t)
    c = check_nonnegative("amplitude", amplitude)
    w = check_positive("frequency", frequency)
    p = as_float_array("phase", phase)
    t, c, w, p = broadcast(t=t, amplitude=c, frequency=w, phase=p)
    return scalar_or_array(_harmonic_motion(t, c, w, p))


@implements("4.19", "Amplitude of free undamped vibration from the initial conditions",
            r"C = \sqrt{x_0^2 + \left(\frac{\dot{x}_0}{\omega_n}\right)^2}")
def free_vibration_amplitude(x0, v0, natural_frequency):
    r"""Amplitude C of the free undamped response, Eq. (4.19).

    Parameters
    ----------
    x0 : array_like
        Initial displacement [m].
    v0 : array_like
        Initial velocity [m/s].
    natural_frequency : array_like
        ω_n [rad/s], > 0.

    Returns
    -------
    numpy.ndarray or float
        C [m].
    """
    x0, v0, wn = _common.initial_state(x0, v0, natural_frequency)
    return scalar_or_array(np.hypot(x0, v0 / wn))


@implements("4.20", "Phase angle of free undamped vibration from the initial conditions",
            r"\begin{aligned} "
            r"\phi &= \tan^{-1}\left(\frac{x_0\,\omega_n}{\dot{x}_0}\right) \\ "
            r"&\text{in the quadrant of } (\dot{x}_0,\ x_0\omega_n) "
            r"\end{aligned}")
def free_vibration_phase(x0, v0, natural_frequency):
    r"""Phase angle φ of the free undamped response x = C sin(ω_n t + φ), Eq. (4.20).

    taken in the quadrant of the point (ẋ₀, x₀ω_n), i.e. ``arctan2(x0 * wn, v0)``, since
    sin φ = x₀/C and cos φ = ẋ₀/(ω_n C).  (The principal value of tan⁻¹ alone is right only for
    ẋ₀ > 0; ẋ₀ = 0 gives φ = ±π/2.)  The printed (4.20) is not wrong, since tan φ is the
    printed ratio for this φ too: it leaves the quadrant implied, so this is a note, not an
    erratum.

    Parameters
    ----------
    x0 : array_like
        Initial displacement [m].
    v0 : array_like
        Initial velocity [m/s].
    natural_frequency : array_like
        ω_n [rad/s], > 0.

    Returns
    -------
    numpy.ndarray or float
        φ [rad] in (−π, π].
    """
    x0, v0, wn = _common.initial_state(x0, v0, natural_frequency)
    return scalar_or_array(np.arctan2(x0 * wn, v0))


@implements("4.22", "Critical damping constant",
            r"c = c_c = 2\sqrt{km} = 2m\omega_n")
def critical_damping(mass, stiffness):
    r"""Critical damping constant c_c = 2√(km) = 2mω_n, Eq. (4.22).

    The damping at which the free response just stops oscillating: the characteristic equation
    ms² + cs + k = 0 has a double root.

    Parameters
    ----------
    mass : array_like
        m [kg], > 0.
    stiffness : array_like
        k [N/m], > 0.

    Returns
    -------
    numpy.ndarray or float
        c_c [N·s/m].
    """
    m, k = _common.mass_and_stiffness(mass, stiffness)
    return scalar_or_array(2.0 * np.sqrt(k * m))


def damping_ratio(mass, stiffness, damping):
    r"""Damping ratio ξ = c/c_c (defined after Eq. 4.22).

    Parameters
    ----------
    mass : array_like
        m [kg], > 0.
    stiffness : array_like
        k [N/m], > 0.
    damping : array_like
        c [N·s/m], ≥ 0.

    Returns
    -------
    numpy.ndarray or float
        ξ [-]: < 1 underdamped, 1 critically damped, > 1 overdamped.
    """
    c = check_nonnegative("damping", damping)
    cc = np.asarray(critical_damping(mass, stiffness))
    c, cc = broadcast(damping=c, critical_damping=cc)
    return scalar_or_array(c / cc)


def damped_natural_frequency(natural_frequency, damping_ratio):
    r"""Frequency of damped oscillation ω_d = ω_n√(1 − ξ²) (defined with Eq. 4.23).

    Parameters
    ----------
    natural_frequency : array_like
        ω_n [rad/s], > 0.
    damping_ratio : array_like
        ξ [-], 0 ≤ ξ < 1 (an overdamped or critically damped system does not oscillate).

    Returns
    -------
    numpy.ndarray or float
        ω_d [rad/s].
    """
    wn = check_positive("natural_frequency", natural_frequency)
    xi = check_range("damping_ratio", damping_ratio, 0.0, 1.0, high_inclusive=False)
    wn, xi = broadcast(natural_frequency=wn, damping_ratio=xi)
    return scalar_or_array(wn * np.sqrt(1.0 - xi**2))


def damped_free_amplitude_phase(x0, v0, natural_frequency, damping_ratio):
    r"""Amplitude C and phase φ of the underdamped response (4.23) from the initial conditions.

    From x(0) = C sin φ = x₀ and ẋ(0) = C(ω_d cos φ − ξω_n sin φ) = ẋ₀:

    .. math:: C\sin\phi = x_0, \qquad C\cos\phi = \frac{\dot{x}_0 + \xi\omega_n x_0}{\omega_d}

    Parameters
    ----------
    x0, v0 : array_like
        Initial displacement [m] and velocity [m/s].
    natural_frequency : array_like
        ω_n [rad/s], > 0.
    damping_ratio : array_like
        ξ [-], 0 ≤ ξ < 1.

    Returns
    -------
    tuple of (numpy.ndarray or float)
        (C [m], φ [rad]).  With ξ = 0 they reduce to (4.19) and (4.20).
    """
    x0 = as_float_array("x0", x0)
    v0 = as_float_array("v0", v0)
    wd = np.asarray(damped_natural_frequency(natural_frequency, damping_ratio))
    wn = check_positive("natural_frequency", natural_frequency)
    xi = as_float_array("damping_ratio", damping_ratio)
    x0, v0, wn, xi, wd = broadcast(x0=x0, v0=v0, natural_frequency=wn, damping_ratio=xi,
                                   damped_frequency=wd)
    s = x0
    c = (v0 + xi * wn * x0) / wd
    return scalar_or_array(np.hypot(s, c)), scalar_or_array(np.arctan2(s, c))


def _damped_free_response(t, wn, xi, x0, v0):
    """Kernel of (4.23), unchecked (see :func:`damped_free_response`)."""
    out = np.empty(t.shape)
    under = xi < 1.0
    crit = xi == 1.0
    over = xi > 1.0
    if np.any(under):
        tt, w, z, a, b = (v[under] for v in (t, wn, xi, x0, v0))
        wd = w * np.sqrt(1.0 - z**2)
        out[under] = np.exp(-z * w * tt) * (a * np.cos(wd * tt)
                                            + (b + z * w * a) / wd * np.sin(wd * tt))
    if np.any(crit):
        tt, w, a, b = (v[crit] for v in (t, wn, x0, v0))
        out[crit] = (a + (b + w * a) * tt) * np.exp(-w * tt)
    if np.any(over):
        tt, w, z, a, b = (v[over] for v in (t, wn, xi, x0, v0))
        # x = e^{-xi wn t}[x0 cosh(rho t) + (v0 + xi wn x0) sinh(rho t)/rho], written with
        # the slow exponential factored out and expm1, so that it stays accurate both for
        # large t and as xi -> 1+ (rho -> 0).
        rho = w * np.sqrt(z**2 - 1.0)
        slow = np.exp((rho - z * w) * tt)
        fast_ratio = np.exp(-2.0 * rho * tt)
        sinh_over_rho = -np.expm1(-2.0 * rho * tt) / (2.0 * rho)
        out[over] = slow * (0.5 * a * (1.0 + fast_ratio) + (b + z * w * a) * sinh_over_rho)
    return out


@implements("4.23", "Free response of an underdamped system",
            r"\begin{aligned} "
            r"x &= C e^{-\xi\omega_n t}\sin(\omega_d t + \phi), \\ "
            r"\omega_d &= \omega_n\sqrt{1-\xi^2} "
            r"\end{aligned}", kernel=_damped_free_response)
def damped_free_response(t, mass, stiffness, damping, x0, v0=0.0):
    r"""Free response of a damped mass on a spring, Eq. (4.23), for any damping.

    Underdamped (ξ < 1), Eq. (4.23):

    with C and φ from :func:`damped_free_amplitude_phase`.  The two cases the book names but
    does not write out are included so that a sweep over ξ is seamless:
    critically damped (ξ = 1), :math:`x = [x_0 + (\dot{x}_0 + \omega_n x_0)t]e^{-\omega_n t}`;
    overdamped (ξ > 1), :math:`x = A e^{s_1 t} + B e^{s_2 t}` with
    :math:`s_{1,2} = -\omega_n(\xi \mp \sqrt{\xi^2-1})`.

    Parameters
    ----------
    t : array_like
        Time [s], ≥ 0.
    mass : array_like
        m [kg], > 0.
    stiffness : array_like
        k [N/m], > 0.
    damping : array_like
        c [N·s/m], ≥ 0.
    x0 : array_like
        Displacement at t = 0 [m].
    v0 : array_like, default 0
        Velocity at t = 0 [m/s].

    Returns
    -------
    numpy.ndarray or float
        x(t) [m], broadcast over the inputs.
    """
    t = check_nonnegative("t", t)
    wn = np.asarray(undamped_natural_frequency(mass, stiffness))
    xi = np.asarray(damping_ratio(mass, stiffness, damping))
    x0 = as_float_array("x0", x0)
    v0 = as_float_array("v0", v0)
    t, wn, xi, x0, v0 = broadcast(t=t, natural_frequency=wn, damping_ratio=xi, x0=x0, v0=v0)
    return scalar_or_array(_damped_free_response(t, wn, xi, x0, v0))
