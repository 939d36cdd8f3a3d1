"""Section 4.3.2.1: forced harmonic vibration of a damped mass on a spring, Eqs. (4.25)-(4.27).

The mass-spring-damper of Eq. (4.24), m ẍ + c ẋ + k x = F₀ sin(ωt), settles to a steady
oscillation at the forcing frequency, lagging the force by φ, with amplitude (F₀/k) times the
dynamic amplification of Eq. (4.27).

References
----------
Manwell, J. F., McGowan, J. G., Rogers, A. L. (2009) *Wind Energy Explained: Theory, Design
and Application*, 2nd ed., Wiley, Section 4.3.2.1.

Thomson, W. T., Dahleh, M. D. (1997) *Theory of Vibration with Applications*, 5th ed.,
Prentice Hall, Chapter 3.
"""
from __future__ import annotations

import numpy as np

from .._registry import implements
from .._validation import as_float_array, broadcast, check_nonnegative, scalar_or_array
from .free import damping_ratio, undamped_natural_frequency

__all__ = ["amplitude_ratio", "phase_angle", "forced_response"]


def _amplitude_ratio(r, xi):
    """Kernel of (4.27), unchecked (see :func:`amplitude_ratio`)."""
    with np.errstate(divide="ignore"):
        result = 1.0 / np.hypot(1.0 - r**2, 2.0 * xi * r)
    return result


@implements("4.27", "Non-dimensional steady-state amplitude of forced vibration",
            r"\begin{aligned} "
            r"\frac{xk}{F_0} &= \frac{1}{D}, \\ "
            r"D &= \sqrt{\left[1-(\omega/\omega_n)^2\right]^2 "
            r"+ \left[2\xi(\omega/\omega_n)\right]^2} "
            r"\end{aligned}", kernel=_amplitude_ratio)
def amplitude_ratio(freq_ratio, damping_ratio):
    r"""Dynamic amplification x k/F₀ of the steady forced response, Eq. (4.27) (corrected).

    The extraction of the book prints the second term as [2ξ(ω/ω_n)²]; substitution into
    (4.24) shows it is [2ξ(ω/ω_n)]² (see the errata page).

    Parameters
    ----------
    freq_ratio : array_like
        r = ω/ω_n [-], ≥ 0.
    damping_ratio : array_like
        ξ [-], ≥ 0.

    Returns
    -------
    numpy.ndarray or float
        x k/F₀ [-]: 1 at r = 0, 1/(2ξ) at r = 1, → 1/r² for large r; ``inf`` at r = 1, ξ = 0.
    """
    r = check_nonnegative("freq_ratio", freq_ratio)
    xi = check_nonnegative("damping_ratio", damping_ratio)
    r, xi = broadcast(freq_ratio=r, damping_ratio=xi)
    return scalar_or_array(_amplitude_ratio(r, xi))


def _phase_angle(r, xi):
    """Kernel of (4.26), unchecked (see :func:`phase_angle`)."""
    phi = np.arctan2(2.0 * xi * r, 1.0 - r**2)
    phi = np.where((xi == 0.0) & (r == 1.0), 0.5 * np.pi, phi)
    return phi


@implements("4.26", "Phase lag of the steady forced response behind the force",
            r"\phi = \tan^{-1}\left[\frac{2\xi(\omega/\omega_n)}{1-(\omega/\omega_n)^2}\right]"
            r"\in[0,\pi]", kernel=_phase_angle)
def phase_angle(freq_ratio, damping_ratio):
    r"""Phase lag φ of the steady forced response x = X sin(ωt − φ), Eq. (4.26).

    in the quadrant of (1 − r², 2ξr), so that φ runs from 0 (slow forcing) through π/2 at
    resonance to π (fast forcing).  The principal value of tan⁻¹ would give negative lags above
    resonance, which do not satisfy (4.24).  The printed (4.26) is not wrong (tan φ is the
    printed ratio for the lag in [π/2, π] too); it leaves the quadrant implied, so this is a
    note, not an erratum.  For ξ = 0 at r = 1 (undefined) the limit π/2 is
    returned.

    Parameters
    ----------
    freq_ratio : array_like
        r = ω/ω_n [-], ≥ 0.
    damping_ratio : array_like
        ξ [-], ≥ 0.

    Returns
    -------
    numpy.ndarray or float
        φ [rad] in [0, π].
    """
    r = check_nonnegative("freq_ratio", freq_ratio)
    xi = check_nonnegative("damping_ratio", damping_ratio)
    r, xi = broadcast(freq_ratio=r, damping_ratio=xi)
    return scalar_or_array(_phase_angle(r, xi))


@implements("4.25", "Steady-state response to a harmonic force",
            r"\begin{aligned} "
            r"x(t) &= \frac{F_0}{k}\,\frac{\sin(\omega t - \phi)}{D}, \\ "
            r"D &= \sqrt{\left[1-(\omega/\omega_n)^2\right]^2 "
            r"+ \left[2\xi(\omega/\omega_n)\right]^2} "
            r"\end{aligned}")
def forced_response(t, mass, stiffness, damping, force_amplitude, forcing_frequency):
    r"""Steady-state response of a mass-spring-damper to F₀ sin(ωt), Eq. (4.25) (corrected).

    with φ from :func:`phase_angle` (4.26).  This is the particular solution of (4.24); the
    free (transient) response of :func:`damped_free_response` adds to it and dies out.

    Parameters
    ----------
    t : array_like
        Time [s].
    mass : array_like
        m [kg], > 0.
    stiffness : array_like
        k [N/m], > 0.
    damping : array_like
        c [N·s/m], ≥ 0 (> 0 if the forcing is at resonance).
    force_amplitude : array_like
        F₀ [N].
    forcing_frequency : array_like
        ω [rad/s], ≥ 0.

    Returns
    -------
    numpy.ndarray or float
        x(t) [m].
    """
    t = as_float_array("t", t)
    wn = np.asarray(undamped_natural_frequency(mass, stiffness))
    xi = np.asarray(damping_ratio(mass, stiffness, damping))
    f0 = as_float_array("force_amplitude", force_amplitude)
    w = check_nonnegative("forcing_frequency", forcing_frequency)
    k = as_float_array("stiffness", stiffness)
    t, wn, xi, f0, w, k = broadcast(t=t, natural_frequency=wn, damping_ratio=xi,
                                    force_amplitude=f0, forcing_frequency=w, stiffness=k)
    r = w / wn
    if np.any((r == 1.0) & (xi == 0.0)):
        raise ValueError("undamped forcing at resonance (forcing_frequency equal to the "
                         "natural frequency with damping = 0) has no steady state")
    amp = _amplitude_ratio(r, xi)
    phi = _phase_angle(r, xi)
    return scalar_or_array(f0 / k * amp * np.sin(w * t - phi))
