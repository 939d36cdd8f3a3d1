r"""Section 4.4.2: the linearized hinge–spring blade model of flapping, Eqs. (4.48)-(4.76).

A real blade's first flap mode is represented by a rigid uniform blade on a flapping hinge
with a spring, the hinge offset a fraction e of the radius R from the rotor axis (Eggleston
and Stoddard 1987).  The offset and the spring are chosen so that the model has the real
blade's non-rotating and rotating first flap frequencies.  The free motion then obeys

.. math:: \ddot\beta + \left[\Omega^2(1+\varepsilon) + G\cos\psi + K_\beta/I_b\right]\beta = 0

with the azimuth ψ = Ωt (zero with the blade pointing down), the offset term ε, the gravity
term G and the spring term K_β/I_b.

Conventions used throughout
---------------------------
* ``blade_mass`` m_B is the mass of the (flapping) blade, i.e. of the uniform rigid blade that
  runs from the hinge at eR to the tip at R.  Its flap inertia about the hinge is then
  I_b = m_B R²(1 − e)²/3 and its centre of mass is r_g = R(1 − e)/2 from the hinge.  With this
  meaning of m_B the book's ε = m_B e r_g R/I_b = 3e/[2(1 − e)] (4.74) and G = m_B r_g g/I_b
  hold as printed; the book's (4.59), I_b = m_B (R²/3)(1 − e)³, is the inertia for a blade
  whose m_B is the mass of a uniform blade reaching from the axis to the tip (so that only
  m_B(1 − e) flaps), see the errata page.
* Radial positions ``r`` of blade elements are measured from the flapping hinge.
* Angles in radians, frequencies in rad/s.

References
----------
Manwell, J. F., McGowan, J. G., Rogers, A. L. (2009) *Wind Energy Explained: Theory, Design
and Application*, 2nd ed., Wiley, Section 4.4.2.

Eggleston, D. M., Stoddard, F. S. (1987) *Wind Turbine Engineering Design*. Van Nostrand
Reinhold, New York.
"""
from __future__ import annotations

import dataclasses

import numpy as np

from .._errors import NoSolutionError
from .._registry import implements
from ..constants import GRAVITY
from .._validation import (as_float_array, check_count, check_flag, check_nonnegative, check_positive,
                           check_positive_because, check_samples, scalar_or_array)

__all__ = ["GRAVITY", "nonrotating_flap_frequency", "flap_inertia",
           "uniform_blade_flap_inertia", "uniform_blade_elements", "centrifugal_flap_moment",
           "rotating_flap_frequency", "rotational_stiffening_ratio", "hinge_offset_from_ratio",
           "hinge_offset", "flap_spring_constant", "offset_term", "gravity_term",
           "flap_acceleration", "flap_acceleration_nonlinear", "centrifugal_force",
           "centrifugal_moment", "gravity_force", "gravity_moment", "spring_moment",
           "inertial_moment", "flap_moment_sum", "first_mass_moment",
           "yaw_gyroscopic_moment", "HingeSpringConstants", "hinge_spring_constants",
           "FlapResponse", "simulate_flapping"]



def _offset(e):
    arr = as_float_array("hinge_offset", e)
    if np.any((arr < 0) | (arr >= 1)):
        bad = arr[(arr < 0) | (arr >= 1)].ravel()[0]
        raise ValueError("hinge_offset must be in [0, 1): it is the hinge's distance from the "
                         f"rotor axis as a fraction of the radius, got {bad:g}")
    return arr


# ----------------------------------------------------------------------------------------
# Blade inertia and natural frequencies, (4.48)-(4.60)
# ----------------------------------------------------------------------------------------

def _nonrotating_flap_frequency(k, i):
    """Kernel of (4.49), unchecked (see :func:`nonrotating_flap_frequency`)."""
    return np.sqrt(k / i)


@implements("4.49", "Non-rotating flap natural frequency of the hinge-spring blade",
            r"\omega_{NR} = \sqrt{K_\beta/I_b}", kernel=_nonrotating_flap_frequency)
def nonrotating_flap_frequency(spring_constant, flap_inertia):
    r"""Non-rotating flap natural frequency, Eq. (4.49): :math:`\omega_{NR}=\sqrt{K_\beta/I_b}`.

    Parameters
    ----------
    spring_constant : array_like
        Flapping hinge spring constant K_β [N m/rad], ≥ 0.
    flap_inertia : array_like
        Blade mass moment of inertia about the flapping hinge I_b [kg m²], > 0.

    Returns
    -------
    numpy.ndarray or float
        ω_NR [rad/s].
    """
    k = check_nonnegative("spring_constant", spring_constant)
    i = check_positive("flap_inertia", flap_inertia)
    return scalar_or_array(_nonrotating_flap_frequency(k, i))


def _flap_inertia(r, mu):
    """Kernel of (4.50), unchecked (see :func:`flap_inertia`)."""
    a, b = r[..., :-1], r[..., 1:]
    mid = 0.5 * (a + b)
    fa = a**2 * mu[..., :-1]
    fb = b**2 * mu[..., 1:]
    fm = mid**2 * 0.5 * (mu[..., :-1] + mu[..., 1:])
    return np.sum((b - a) / 6.0 * (fa + 4.0 * fm + fb), axis=-1)


@implements("4.50", "Blade mass moment of inertia about the flapping hinge as an integral",
            r"\begin{aligned} "
            r"I_b &= \int_0^R r^2\,\mathrm dm \\ "
            r"&= \int_0^R r^2\,\mu(r)\,\mathrm dr "
            r"\end{aligned}",
            kernel=_flap_inertia)
def flap_inertia(r, mass_per_length):
    r"""Blade mass moment of inertia about the flapping hinge, Eq. (4.50).

    for a mass per unit length μ given at stations r (measured from the hinge) and taken as
    linear between them.  Simpson's rule on each segment is exact for the cubic integrand, so
    the result is the exact inertia of the piecewise-linear distribution.  For the book's
    uniform blade, μ = m_B/R, it is m_B R²/3 (4.51).

    Parameters
    ----------
    r : array_like
        Stations from the hinge [m], strictly increasing, ≥ 0 (last axis).
    mass_per_length : array_like
        μ at the stations [kg/m], ≥ 0 (last axis matches ``r``).

    Returns
    -------
    numpy.ndarray or float
        I_b [kg m²].
    """
    r, mu = check_samples("r", r, "mass_per_length", mass_per_length, nonnegative_y=True)
    return scalar_or_array(_flap_inertia(r, mu))


def _uniform_blade_flap_inertia(m, big_r, e):
    """Kernel of (4.59), (4.51), unchecked (see :func:`uniform_blade_flap_inertia`)."""
    return m * big_r**2 / 3.0 * (1.0 - e) ** 2


@implements("4.51", "Flap inertia of a uniform blade hinged on the rotor axis",
            r"I_b = m_B R^2/3", kernel=_uniform_blade_flap_inertia)
@implements("4.59", "Flap inertia of a uniform blade hinged at eR (blade mass m_B from hinge "
            "to tip)", r"I_b = m_B\,\frac{R^2}{3}\,(1-e)^2", kernel=_uniform_blade_flap_inertia)
def uniform_blade_flap_inertia(blade_mass, radius, hinge_offset=0.0):
    r"""Flap inertia of a uniform rigid blade about its hinge, Eqs. (4.51) and (4.59).

    for a uniform blade of mass m_B that runs from the hinge at eR to the tip at R (length
    (1 − e)R).  With no offset (e = 0) it is (4.51), :math:`I_b = m_B R^2/3`.  The book prints
    (4.59) with :math:`(1-e)^3`, which is right only if m_B means the mass of a uniform blade
    reaching from the axis to the tip, of which only m_B(1 − e) flaps; with that meaning the
    book's ε (4.74) and G would need m_B(1 − e) in place of m_B (see the errata page).

    Parameters
    ----------
    blade_mass : array_like
        m_B [kg], ≥ 0.
    radius : array_like
        Rotor radius R [m], > 0.
    hinge_offset : array_like, default 0
        e [-], 0 ≤ e < 1.

    Returns
    -------
    numpy.ndarray or float
        I_b [kg m²].
    """
    m = check_nonnegative("blade_mass", blade_mass)
    big_r = check_positive("radius", radius)
    e = _offset(hinge_offset)
    return scalar_or_array(_uniform_blade_flap_inertia(m, big_r, e))


def uniform_blade_elements(blade_mass, radius, hinge_offset=0.0, n_elements=8):
    r"""Quadrature "elements" of a uniform blade for the element moments (4.62)-(4.71).

    Gauss–Legendre nodes on the blade from the hinge (r = 0) to the tip (r = (1 − e)R) and the
    masses dm that go with them: sums over these elements integrate polynomials in r of degree
    up to 2n − 1 exactly, so ∑ r² dm = I_b and ∑ r dm = m_B r_g without discretisation error.

    Parameters
    ----------
    blade_mass : float
        m_B [kg], ≥ 0.
    radius : float
        R [m], > 0.
    hinge_offset : float, default 0
        e [-], 0 ≤ e < 1.
    n_elements : int, default 8
        Number of nodes, ≥ 1.

    Returns
    -------
    r, dm : numpy.ndarray
        Distances from the hinge [m] and element masses [kg], shape (n_elements,).
    """
    m = float(check_nonnegative("blade_mass", blade_mass))
    big_r = float(check_positive("radius", radius))
    e = float(_offset(hinge_offset))
    n_elements = check_count("n_elements", n_elements, 1)
    length = (1.0 - e) * big_r
    x, w = np.polynomial.legendre.leggauss(int(n_elements))
    return 0.5 * length * (x + 1.0), 0.5 * w * m


def _rotating_flap_frequency(wnr, omega, eps):
    """Kernel of (4.56), (4.54), unchecked (see :func:`rotating_flap_frequency`)."""
    return np.sqrt(wnr**2 + omega**2 * (1.0 + eps))


@implements("4.54", "Flap natural frequency of a rotating hinged blade without spring or "
            "offset", r"\omega = \Omega", kernel=_rotating_flap_frequency)
@implements("4.56", "Rotating flap natural frequency of the hinge-spring blade",
            r"\begin{aligned} "
            r"\omega_R^2 &= K_\beta/I_b + \Omega^2 \\ "
            r"&= \omega_{NR}^2 + \Omega^2 "
            r"\end{aligned}", kernel=_rotating_flap_frequency)
def rotating_flap_frequency(omega_nonrotating, rotor_speed, offset_term=0.0):
    r"""Rotating flap natural frequency of the hinge–spring blade, Eqs. (4.54) and (4.56).

    With no offset (ε = 0) it is (4.56), :math:`\omega_R^2 = \omega_{NR}^2 + \Omega^2`; with no
    spring either it is (4.54), ω = Ω.  With offset it is the frequency of the free equation
    (4.75) without gravity.

    Parameters
    ----------
    omega_nonrotating : array_like
        ω_NR = √(K_β/I_b) [rad/s], ≥ 0.
    rotor_speed : array_like
        Ω [rad/s], ≥ 0.
    offset_term : array_like, default 0
        ε [-], ≥ 0 (from :func:`offset_term`).

    Returns
    -------
    numpy.ndarray or float
        ω_R [rad/s].
    """
    wnr = check_nonnegative("omega_nonrotating", omega_nonrotating)
    omega = check_nonnegative("rotor_speed", rotor_speed)
    eps = check_nonnegative("offset_term", offset_term)
    return scalar_or_array(_rotating_flap_frequency(wnr, omega, eps))


@implements("4.52", "Centrifugal restoring moment on a rotating hinged blade",
            r"\begin{aligned} "
            r"I_b\ddot\beta &= \int_0^R[-r\sin\beta]\,\mathrm dF_c \\ "
            r"&= \int_0^R[r\cos\beta\,\Omega^2][-r\sin\beta]\,\rho_{blade}\,\mathrm dr "
            r"\end{aligned}")
def centrifugal_flap_moment(beta, rotor_speed, *, r, dm):
    r"""Centrifugal restoring moment about a hinge on the rotor axis, the integral of (4.52).

    as a sum over blade elements (see :func:`uniform_blade_elements`), without the small-angle
    approximation.  Broadcasts ``beta`` and ``rotor_speed`` over the leading axes.

    Parameters
    ----------
    beta : array_like
        Flap angle β [rad].
    rotor_speed : array_like
        Ω [rad/s], ≥ 0.
    r, dm : array_like
        Element radii [m] (from the axis, which is the hinge here) and masses [kg], last axis.

    Returns
    -------
    numpy.ndarray or float
        The moment I_b β̈ [N m] (negative for β > 0: it restores).
    """
    b = as_float_array("beta", beta)[..., None]
    omega = check_nonnegative("rotor_speed", rotor_speed)[..., None]
    return scalar_or_array(-np.sum(centrifugal_moment(r, b, omega, dm), axis=-1))


def _rotational_stiffening_ratio(wr, wnr, omega):
    """Kernel of (4.57), unchecked (see :func:`rotational_stiffening_ratio`)."""
    return (wr**2 - wnr**2) / omega**2


@implements("4.57", "Rotational stiffening ratio Z; Z ≠ 1 when a real blade departs from "
            "the hinge-at-axis model", r"\begin{aligned} "
                                       r"& \omega_R^2 \ne \omega_{NR}^2 + \Omega^2 \\ "
                                       r"& \Leftrightarrow Z = \frac{\omega_R^2-\omega_{NR}^2}{\Omega^2} \ne 1 "
                                       r"\end{aligned}",
            kernel=_rotational_stiffening_ratio)
def rotational_stiffening_ratio(omega_rotating, omega_nonrotating, rotor_speed):
    r"""Ratio :math:`Z = (\omega_R^2 - \omega_{NR}^2)/\Omega^2` of the rotational stiffening.

    A blade hinged on the axis has Z = 1 (4.56); a real blade has, in general, Z ≠ 1 (4.57),
    which the hinge offset of (4.58) accounts for.  Z is the Southwell coefficient of the
    first flap mode when ω_R² − ω_NR² grows as Ω².

    Parameters
    ----------
    omega_rotating : array_like
        Rotating first flap frequency ω_R [rad/s], ≥ 0.
    omega_nonrotating : array_like
        Non-rotating first flap frequency ω_NR [rad/s], ≥ 0.
    rotor_speed : array_like
        Ω [rad/s], > 0 (Z divides by Ω²).

    Returns
    -------
    numpy.ndarray or float
        Z [-].
    """
    wr = check_nonnegative("omega_rotating", omega_rotating)
    wnr = check_nonnegative("omega_nonrotating", omega_nonrotating)
    omega = check_positive_because("rotor_speed", rotor_speed,
                            "Z = (omega_R^2 - omega_NR^2)/Omega^2 divides by the rotor speed")
    return scalar_or_array(_rotational_stiffening_ratio(wr, wnr, omega))


def _hinge_offset_from_ratio(z):
    """Kernel of (4.58), unchecked (see :func:`hinge_offset_from_ratio`)."""
    return 2.0 * (z - 1.0) / (3.0 + 2.0 * (z - 1.0))


@implements("4.58", "Non-dimensional hinge offset from the rotational stiffening ratio Z",
            r"\begin{aligned} "
            r"e &= \frac{2(Z-1)}{3 + 2(Z-1)}, \\ "
            r"Z &= \frac{\omega_R^2 - \omega_{NR}^2}{\Omega^2} "
            r"\end{aligned}",
            kernel=_hinge_offset_from_ratio)
def hinge_offset_from_ratio(z):
    r"""Hinge offset e of the hinge–spring model from Z, Eq. (4.58).

    the root of Z = 1 + ε(e) with ε = 3e/[2(1 − e)] (4.74): the offset makes the model's
    rotational stiffening Ω²(1 + ε) equal the real blade's ω_R² − ω_NR².  e rises from 0 at
    Z = 1 towards 1 as Z → ∞.

    Parameters
    ----------
    z : array_like
        Z [-], ≥ 1 (Z < 1 would need a negative hinge offset; Z = 1 is no offset).

    Returns
    -------
    numpy.ndarray or float
        e [-], in [0, 1).
    """
    z = as_float_array("z", z)
    if np.any(z < 1):
        raise ValueError("z must be >= 1: Z = (omega_R^2 - omega_NR^2)/Omega^2 < 1 would mean a "
                         f"negative hinge offset (Z = 1 is no offset), got {z[z < 1].ravel()[0]:g}")
    return scalar_or_array(_hinge_offset_from_ratio(z))


def hinge_offset(omega_rotating, omega_nonrotating, rotor_speed):
    r"""Hinge offset e from a blade's rotating and non-rotating flap frequencies, Eq. (4.58).

    :math:`Z = (\omega_R^2 - \omega_{NR}^2)/\Omega^2`, then
    :math:`e = 2(Z-1)/[3 + 2(Z-1)]` (:func:`hinge_offset_from_ratio`).

    Parameters
    ----------
    omega_rotating : array_like
        First flap natural frequency of the real blade rotating at ``rotor_speed``, ω_R [rad/s].
    omega_nonrotating : array_like
        First flap natural frequency of the real blade at rest, ω_NR [rad/s].
    rotor_speed : array_like
        Ω [rad/s], > 0.

    Returns
    -------
    numpy.ndarray or float
        e [-], in [0, 1).

    Raises
    ------
    ValueError
        If Ω ≤ 0 (naming ``rotor_speed``), or if Z < 1 (naming ``omega_rotating``: the
        offset would be negative).
    """
    z = np.asarray(rotational_stiffening_ratio(omega_rotating, omega_nonrotating, rotor_speed))
    if np.any(z < 1):
        raise ValueError("omega_rotating must be at least sqrt(omega_nonrotating^2 + "
                         "rotor_speed^2): a lower rotating frequency gives Z = (omega_R^2 - "
                         "omega_NR^2)/Omega^2 < 1, which would mean a negative hinge offset "
                         f"(Z = 1 is no offset), got Z = {z[z < 1].ravel()[0]:g}")
    return hinge_offset_from_ratio(z)


def _flap_spring_constant(wnr, i):
    """Kernel of (4.60), unchecked (see :func:`flap_spring_constant`)."""
    return wnr**2 * i


@implements("4.60", "Flapping hinge spring constant", r"K_\beta = \omega_{NR}^2\,I_b",
            kernel=_flap_spring_constant)
def flap_spring_constant(omega_nonrotating, flap_inertia):
    r"""Flapping hinge spring constant, Eq. (4.60): :math:`K_\beta = \omega_{NR}^2 I_b`.

    Parameters
    ----------
    omega_nonrotating : array_like
        ω_NR [rad/s], ≥ 0.
    flap_inertia : array_like
        I_b [kg m²], > 0.

    Returns
    -------
    numpy.ndarray or float
        K_β [N m/rad].
    """
    wnr = check_nonnegative("omega_nonrotating", omega_nonrotating)
    i = check_positive("flap_inertia", flap_inertia)
    return scalar_or_array(_flap_spring_constant(wnr, i))


def _offset_term(e):
    """Kernel of (4.74), unchecked (see :func:`offset_term`)."""
    return 3.0 * e / (2.0 * (1.0 - e))


@implements("4.74", "Offset term of the flapping equation for a uniform blade",
            r"\varepsilon = \frac{m_B\,e\,r_g\,R}{I_b} = \frac{3e}{2(1-e)}", kernel=_offset_term)
def offset_term(hinge_offset):
    r"""Offset term ε of the flapping equation for a uniform blade, Eq. (4.74).

    with r_g = R(1 − e)/2 the hinge-to-centre-of-mass distance and I_b = m_B R²(1 − e)²/3.

    Parameters
    ----------
    hinge_offset : array_like
        e [-], 0 ≤ e < 1.

    Returns
    -------
    numpy.ndarray or float
        ε [-], ≥ 0.
    """
    e = _offset(hinge_offset)
    return scalar_or_array(_offset_term(e))


def gravity_term(blade_mass, cg_distance, flap_inertia, gravity=GRAVITY):
    r"""Gravity term of the flapping equation, :math:`G = m_B r_g g/I_b` (defined with 4.61/4.73).

    The extraction of the book's definition after (4.61) reads G = m_B r_g/I_b, without g;
    only the form with g is a squared frequency and follows from (4.72) divided by I_b.

    Parameters
    ----------
    blade_mass : array_like
        m_B [kg], ≥ 0.
    cg_distance : array_like
        r_g, distance from the hinge to the blade's centre of mass [m], ≥ 0.
    flap_inertia : array_like
        I_b [kg m²], > 0.
    gravity : array_like, default 9.80665
        g [m/s²], ≥ 0.

    Returns
    -------
    numpy.ndarray or float
        G [1/s²].
    """
    m = check_nonnegative("blade_mass", blade_mass)
    rg = check_nonnegative("cg_distance", cg_distance)
    i = check_positive("flap_inertia", flap_inertia)
    g = check_nonnegative("gravity", gravity)
    return scalar_or_array(m * rg * g / i)


# ----------------------------------------------------------------------------------------
# Equations of free motion, (4.48), (4.53), (4.55), (4.61), (4.72), (4.73), (4.75)
# ----------------------------------------------------------------------------------------

def _linear_acceleration(b, psi, omega, k, eps, g):
    """Kernel of (4.48), (4.53), (4.55), (4.61), (4.73), (4.75), unchecked:
    β̈ = -[Ω²(1+ε) + G cos ψ + K_β/I_b] β."""
    return -(omega**2 * (1.0 + eps) + g * np.cos(psi) + k) * b


def _nonlinear_acceleration(b, psi, omega, k, eps, g):
    """Kernel of (4.72) divided by I_b, unchecked:
    β̈ = -[Ω² sin β (cos β + ε) + G cos ψ sin β + (K_β/I_b) β]."""
    s = np.sin(b)
    return -(omega**2 * s * (np.cos(b) + eps) + g * np.cos(psi) * s + k * b)


@implements("4.48", "Flapping of a non-rotating hinge-spring blade",
            r"\ddot\beta = -\left(K_\beta/I_b\right)\beta",
            kernel=_linear_acceleration)
@implements("4.53", "Small-angle flapping of a rotating hinged blade without spring",
            r"\begin{aligned} "
            r"\ddot\beta &= -\frac{\Omega^2}{I_b}\,\beta\int_0^R r^2\,\mathrm dm \\ "
            r"&= -\Omega^2\beta "
            r"\end{aligned}",
            kernel=_linear_acceleration)
@implements("4.55", "Flapping of a rotating hinge-spring blade without offset",
            r"\ddot\beta + \left(K_\beta/I_b + \Omega^2\right)\beta = 0",
            kernel=_linear_acceleration)
@implements("4.61", "Free flapping of the hinge-spring blade with offset and gravity",
            r"\begin{aligned} "
            r"\ddot\beta + \bigl[&\Omega^2(1+\varepsilon) + G\cos\psi \\ "
            r"&+ K_\beta/I_b\bigr]\beta = 0 "
            r"\end{aligned}",
            kernel=_linear_acceleration)
@implements("4.73", "Linearised free flapping without offset",
            r"\begin{aligned} "
            r"\ddot\beta + \bigl[&\Omega^2 + G\cos\psi \\ "
            r"&+ K_\beta/I_b\bigr]\beta = 0 "
            r"\end{aligned}",
            kernel=_linear_acceleration)
@implements("4.75", "Linearised free flapping equation with offset",
            r"\begin{aligned} "
            r"\ddot\beta + \bigl[&\Omega^2(1+\varepsilon) + G\cos\psi \\ "
            r"&+ K_\beta/I_b\bigr]\beta = 0 "
            r"\end{aligned}",
            kernel=_linear_acceleration)
def flap_acceleration(beta, azimuth, rotor_speed, spring_term, offset_term=0.0,
                      gravity_term=0.0):
    r"""Flap acceleration of the linearised free flapping equation, Eqs. (4.61)/(4.75).

    Its special cases are the book's simpler models: ε = 0 is (4.73); ε = G = 0 is (4.55);
    with no spring either it is (4.53), β̈ = −Ω²β; with Ω = 0 and G = 0 it is (4.48),
    β̈ = −(K_β/I_b)β.

    Parameters
    ----------
    beta : array_like
        Flap angle β [rad] (positive downwind).
    azimuth : array_like
        Azimuth ψ [rad] (0 with the blade pointing down).
    rotor_speed : array_like
        Ω [rad/s], ≥ 0.
    spring_term : array_like
        K_β/I_b = ω_NR² [rad²/s²], ≥ 0.
    offset_term : array_like, default 0
        ε [-], ≥ 0.
    gravity_term : array_like, default 0
        G [1/s²], ≥ 0.

    Returns
    -------
    numpy.ndarray or float
        β̈ [rad/s²], broadcast over the inputs.
    """
    return scalar_or_array(_linear_acceleration(*_flap_state(beta, azimuth, rotor_speed,
                                                             spring_term, offset_term,
                                                             gravity_term)))


def _flap_state(beta, azimuth, rotor_speed, spring_term, offset_term, gravity_term):
    """The checked arguments of the flapping equations (4.72)/(4.75), in their order."""
    return (as_float_array("beta", beta), as_float_array("azimuth", azimuth),
            check_nonnegative("rotor_speed", rotor_speed),
            check_nonnegative("spring_term", spring_term),
            check_nonnegative("offset_term", offset_term),
            check_nonnegative("gravity_term", gravity_term))


@implements("4.72", "Free flapping equation before the small-angle approximation",
            r"\begin{aligned} "
            r"I_b\ddot\beta &+ I_b\cos\beta\,\Omega^2\sin\beta \\ "
            r"&+ g\cos\psi\,\sin\beta\,m_B r_g + K_\beta\beta = 0 "
            r"\end{aligned}", kernel=_nonlinear_acceleration)
def flap_acceleration_nonlinear(beta, azimuth, rotor_speed, spring_term, offset_term=0.0,
                                gravity_term=0.0):
    r"""Flap acceleration without the small-angle approximation, Eq. (4.72) divided by I_b.

    .. math:: \ddot\beta = -\bigl[&\Omega^2\sin\beta\,(\cos\beta + \varepsilon) \\
              &+ G\cos\psi\,\sin\beta + (K_\beta/I_b)\,\beta\bigr]

    With ε = 0 this is (4.72) divided by I_b (G = m_B r_g g/I_b).  The offset term enters as
    the exact centrifugal moment of a blade hinged at eR,
    Ω² sinβ (I_b cosβ + eR m_B r_g); linearised in β it gives (4.75).

    Parameters
    ----------
    beta, azimuth, rotor_speed, spring_term, offset_term, gravity_term
        As for :func:`flap_acceleration`.

    Returns
    -------
    numpy.ndarray or float
        β̈ [rad/s²].
    """
    return scalar_or_array(_nonlinear_acceleration(*_flap_state(beta, azimuth, rotor_speed,
                                                                spring_term, offset_term,
                                                                gravity_term)))


# ----------------------------------------------------------------------------------------
# Forces and moments on a blade element, (4.62)-(4.71)
# ----------------------------------------------------------------------------------------

def _centrifugal_force(r, b, omega, m):
    """Kernel of (4.62), unchecked (see :func:`centrifugal_force`)."""
    return r * np.cos(b) * omega**2 * m


@implements("4.62", "Centrifugal force on a blade element", r"F_c = r\cos\beta\,\Omega^2\,\mathrm dm",
            kernel=_centrifugal_force)
def centrifugal_force(r, beta, rotor_speed, dm):
    r"""Centrifugal force on a blade element, Eq. (4.62): :math:`F_c = r\cos\beta\,\Omega^2 dm`.

    Parameters
    ----------
    r : array_like
        Distance of the element from the hinge (here on the axis) [m], ≥ 0.
    beta : array_like
        Flap angle [rad].
    rotor_speed : array_like
        Ω [rad/s], ≥ 0.
    dm : array_like
        Element mass [kg], ≥ 0.

    Returns
    -------
    numpy.ndarray or float
        F_c [N], perpendicular to the rotor axis.
    """
    r = check_nonnegative("r", r)
    b = as_float_array("beta", beta)
    omega = check_nonnegative("rotor_speed", rotor_speed)
    m = check_nonnegative("dm", dm)
    return scalar_or_array(_centrifugal_force(r, b, omega, m))


def _centrifugal_moment(r, b, omega, m):
    """Kernel of (4.63), unchecked (see :func:`centrifugal_moment`)."""
    return r * np.sin(b) * _centrifugal_force(r, b, omega, m)


@implements("4.63", "Moment of the centrifugal force about the flapping hinge",
            r"M_c = r\sin\beta\left[r\cos\beta\,\Omega^2\,\mathrm dm\right]", kernel=_centrifugal_moment)
def centrifugal_moment(r, beta, rotor_speed, dm):
    r"""Moment of the centrifugal force about the hinge, Eq. (4.63).

    :math:`M_c = r\sin\beta\,F_c` — the arm of F_c about the hinge is the element's
    out-of-plane distance r sin β.  Positive values oppose positive flap.

    Parameters
    ----------
    r, beta, rotor_speed, dm
        As for :func:`centrifugal_force`.

    Returns
    -------
    numpy.ndarray or float
        M_c [N m].
    """
    r = check_nonnegative("r", r)
    b = as_float_array("beta", beta)
    omega = check_nonnegative("rotor_speed", rotor_speed)
    m = check_nonnegative("dm", dm)
    return scalar_or_array(_centrifugal_moment(r, b, omega, m))


def _gravity_force(psi, m, g):
    """Kernel of (4.64), unchecked (see :func:`gravity_force`)."""
    return g * np.cos(psi) * m


@implements("4.64", "Component of gravity along the blade on an element",
            r"F_g = g\cos\psi\,\mathrm dm", kernel=_gravity_force)
def gravity_force(azimuth, dm, gravity=GRAVITY):
    r"""Gravity force along the blade on an element, Eq. (4.64): :math:`F_g = g\cos\psi\,dm`.

    Parameters
    ----------
    azimuth : array_like
        ψ [rad] (0 with the blade pointing down, where gravity pulls outward).
    dm : array_like
        Element mass [kg], ≥ 0.
    gravity : array_like, default 9.80665
        g [m/s²], ≥ 0.

    Returns
    -------
    numpy.ndarray or float
        F_g [N], a "cosine cyclic".
    """
    psi = as_float_array("azimuth", azimuth)
    m = check_nonnegative("dm", dm)
    g = check_nonnegative("gravity", gravity)
    return scalar_or_array(_gravity_force(psi, m, g))


def _gravity_moment(r, b, psi, m, g):
    """Kernel of (4.65), unchecked (see :func:`gravity_moment`)."""
    return r * np.sin(b) * _gravity_force(psi, m, g)


@implements("4.65", "Moment of the gravity force about the flapping hinge",
            r"M_g = r\sin\beta\left[g\cos\psi\,\mathrm dm\right]", kernel=_gravity_moment)
def gravity_moment(r, beta, azimuth, dm, gravity=GRAVITY):
    r"""Moment of the gravity component about the hinge, Eq. (4.65):
    :math:`M_g = r\sin\beta\,g\cos\psi\,dm`.

    Parameters
    ----------
    r : array_like
        Distance from the hinge [m], ≥ 0.
    beta : array_like
        Flap angle [rad].
    azimuth, dm, gravity
        As for :func:`gravity_force`.

    Returns
    -------
    numpy.ndarray or float
        M_g [N m].
    """
    r = check_nonnegative("r", r)
    b = as_float_array("beta", beta)
    psi = as_float_array("azimuth", azimuth)
    m = check_nonnegative("dm", dm)
    g = check_nonnegative("gravity", gravity)
    return scalar_or_array(_gravity_moment(r, b, psi, m, g))


def _spring_moment(k, b):
    """Kernel of (4.66), unchecked (see :func:`spring_moment`)."""
    return k * b


@implements("4.66", "Hinge spring moment", r"M_s = K_\beta\,\beta", kernel=_spring_moment)
def spring_moment(spring_constant, beta):
    r"""Moment of the hinge spring, Eq. (4.66): :math:`M_s = K_\beta\beta`.

    Parameters
    ----------
    spring_constant : array_like
        K_β [N m/rad], ≥ 0.
    beta : array_like
        Flap angle [rad].

    Returns
    -------
    numpy.ndarray or float
        M_s [N m].
    """
    k = check_nonnegative("spring_constant", spring_constant)
    b = as_float_array("beta", beta)
    return scalar_or_array(_spring_moment(k, b))


def _inertial_moment(r, a, m):
    """Kernel of (4.67), unchecked (see :func:`inertial_moment`)."""
    return r**2 * a * m


@implements("4.67", "Moment of the flapping inertia force of an element",
            r"M_f = r^2\ddot\beta\,\mathrm dm", kernel=_inertial_moment)
def inertial_moment(r, beta_ddot, dm):
    r"""Moment of the element's flapping inertia force, Eq. (4.67): :math:`M_f = r^2\ddot\beta dm`.

    Parameters
    ----------
    r : array_like
        Distance from the hinge [m], ≥ 0.
    beta_ddot : array_like
        Flap acceleration β̈ [rad/s²].
    dm : array_like
        Element mass [kg], ≥ 0.

    Returns
    -------
    numpy.ndarray or float
        M_f [N m].
    """
    r = check_nonnegative("r", r)
    a = as_float_array("beta_ddot", beta_ddot)
    m = check_nonnegative("dm", dm)
    return scalar_or_array(_inertial_moment(r, a, m))


def _flap_moment_sum(b, bdd, psi, omega, k, r, m, g):
    """Kernel of (4.68)-(4.70), unchecked (see :func:`flap_moment_sum`): the element moments
    (4.63), (4.65), (4.67) summed over the elements (last axis of ``r``, ``m``) plus (4.66)."""
    e = (b[..., None], bdd[..., None], psi[..., None], omega[..., None])
    elements = (_inertial_moment(r, e[1], m) + _centrifugal_moment(r, e[0], e[3], m)
                + _gravity_moment(r, e[0], e[2], m, g))
    return np.sum(elements, axis=-1) + _spring_moment(k, b)


@implements("4.68", "Sum of the moments about the flapping hinge (free motion)",
            r"\sum M = M_f + M_c + M_g + M_s = 0", kernel=_flap_moment_sum)
@implements("4.69", "Moment balance integrated over the blade",
            r"\int_0^R \left(M_f + M_c + M_g\right) + M_s = 0", kernel=_flap_moment_sum)
@implements("4.70", "Moment balance with the element moments written out",
            r"\begin{aligned} "
            r"\int_0^R \bigl[&r^2\ddot\beta + r\cos\beta\,r\sin\beta\,\Omega^2 \\ "
            r"&+ r g\cos\psi\sin\beta\bigr]\,\mathrm dm + K_\beta\beta = 0 "
            r"\end{aligned}", kernel=_flap_moment_sum)
def flap_moment_sum(beta, beta_ddot, azimuth, rotor_speed, *, spring_constant, r, dm,
                    gravity=GRAVITY):
    r"""Sum of the moments about the flapping hinge, Eqs. (4.68)-(4.70).

    with the element moments (4.63), (4.65), (4.67) summed over the blade's elements (the
    integral of (4.69)/(4.70); use :func:`uniform_blade_elements` for an exact quadrature) and
    the spring moment (4.66).  In free motion the sum is zero; a non-zero value is the
    residual of a trial motion.  Leading axes of the state broadcast; ``r`` and ``dm`` run
    along the last axis.  The hinge is on the rotor axis (no offset).

    Parameters
    ----------
    beta, beta_ddot, azimuth : array_like
        β [rad], β̈ [rad/s²], ψ [rad].
    rotor_speed : array_like
        Ω [rad/s], ≥ 0.
    spring_constant : array_like
        K_β [N m/rad], ≥ 0.
    r, dm : array_like
        Element radii [m] and masses [kg] (last axis).
    gravity : float, default 9.80665
        g [m/s²].

    Returns
    -------
    numpy.ndarray or float
        ΣM [N m].
    """
    b = as_float_array("beta", beta)
    bdd = as_float_array("beta_ddot", beta_ddot)
    psi = as_float_array("azimuth", azimuth)
    omega = check_nonnegative("rotor_speed", rotor_speed)
    k = check_nonnegative("spring_constant", spring_constant)
    r = check_nonnegative("r", r)
    m = check_nonnegative("dm", dm)
    g = check_nonnegative("gravity", gravity)
    return scalar_or_array(_flap_moment_sum(b, bdd, psi, omega, k, r, m, g))


def _first_mass_moment(r, m):
    """Kernel of (4.71), unchecked (see :func:`first_mass_moment`)."""
    return np.sum(r * m, axis=-1)


@implements("4.71", "First moment of the blade mass about the hinge",
            r"\int_0^R r\,\mathrm dm = m_B r_g", kernel=_first_mass_moment)
def first_mass_moment(r, dm):
    r"""First moment of the blade mass about the hinge, Eq. (4.71): :math:`\int r\,dm = m_B r_g`.

    Parameters
    ----------
    r, dm : array_like
        Element distances from the hinge [m] and masses [kg] (last axis).

    Returns
    -------
    numpy.ndarray or float
        m_B r_g [kg m]; divide by ∑dm for the centre-of-mass distance r_g.
    """
    r = check_nonnegative("r", r)
    m = check_nonnegative("dm", dm)
    return scalar_or_array(_first_mass_moment(r, m))


def _yaw_gyroscopic_moment(q, omega, psi, i):
    """Kernel of (4.76), unchecked (see :func:`yaw_gyroscopic_moment`)."""
    return -2.0 * q * omega * np.cos(psi) * i


@implements("4.76", "Gyroscopic flap moment under a steady yaw rate",
            r"M_{yaw} = -2\,q\,\Omega\cos\psi\,I_b", kernel=_yaw_gyroscopic_moment)
def yaw_gyroscopic_moment(yaw_rate, rotor_speed, *, azimuth, flap_inertia):
    r"""Gyroscopic flap moment on a blade under a steady yaw rate q, Eq. (4.76).

    The Coriolis acceleration 2 q × v of the blade elements, v = Ω × r, is out of the rotor
    plane; its moment about the hinge is a cosine cyclic.  The yaw rate is about the tower
    axis X′ with positive q by the right-hand rule about X′ (pointing from the hub along the
    blade at ψ = 0, i.e. down the tower), as in the book's Figure 4.11.

    Parameters
    ----------
    yaw_rate : array_like
        q [rad/s].
    rotor_speed : array_like
        Ω [rad/s], ≥ 0.
    azimuth : array_like
        ψ [rad].
    flap_inertia : array_like
        I_b [kg m²], ≥ 0.

    Returns
    -------
    numpy.ndarray or float
        M_yaw [N m] (positive downwind).
    """
    q = as_float_array("yaw_rate", yaw_rate)
    omega = check_nonnegative("rotor_speed", rotor_speed)
    psi = as_float_array("azimuth", azimuth)
    i = check_nonnegative("flap_inertia", flap_inertia)
    return scalar_or_array(_yaw_gyroscopic_moment(q, omega, psi, i))


# ----------------------------------------------------------------------------------------
# The model constants of a real blade, and time integration of the free motion
# ----------------------------------------------------------------------------------------

@dataclasses.dataclass(frozen=True)
class HingeSpringConstants:
    """Constants of the hinge–spring model of one blade (Section 4.4.2.4).

    Attributes
    ----------
    hinge_offset : float
        e [-] (4.58).
    flap_inertia : float
        I_b [kg m²] (4.59, corrected).
    spring_constant : float
        K_β [N m/rad] (4.60).
    offset_term : float
        ε [-] (4.74).
    gravity_term : float
        G [1/s²].
    omega_nonrotating : float
        ω_NR [rad/s] the model was matched to.
    """

    hinge_offset: float
    flap_inertia: float
    spring_constant: float
    offset_term: float
    gravity_term: float
    omega_nonrotating: float

    @property
    def spring_term(self) -> float:
        """K_β/I_b [rad²/s²]."""
        return self.spring_constant / self.flap_inertia

    def rotating_frequency(self, rotor_speed):
        """Model's rotating flap frequency √(K_β/I_b + Ω²(1+ε)) [rad/s] at ``rotor_speed``."""
        return rotating_flap_frequency(np.sqrt(self.spring_term), rotor_speed,
                                       self.offset_term)


def hinge_spring_constants(blade_mass, radius, omega_rotating, omega_nonrotating,
                           rotor_speed, gravity=GRAVITY):
    r"""Constants e, I_b, K_β, ε and G of the hinge–spring model of a blade.

    From the blade's first flap natural frequencies at rest (ω_NR) and at rotor speed Ω (ω_R):
    :math:`Z = (\omega_R^2-\omega_{NR}^2)/\Omega^2`, e from (4.58), I_b = m_B R²(1 − e)²/3
    (4.59, corrected), K_β = ω_NR² I_b (4.60), ε = 3e/[2(1 − e)] (4.74) and
    G = m_B r_g g/I_b with r_g = R(1 − e)/2.

    Parameters
    ----------
    blade_mass : float
        Mass of the blade m_B [kg], ≥ 0.
    radius : float
        Rotor radius R [m], > 0.
    omega_rotating : float
        ω_R [rad/s] at ``rotor_speed``.
    omega_nonrotating : float
        ω_NR [rad/s].
    rotor_speed : float
        Ω [rad/s], > 0.
    gravity : float, default 9.80665
        g [m/s²].

    Returns
    -------
    HingeSpringConstants

    Raises
    ------
    ValueError
        Negative mass, radius ≤ 0, Ω ≤ 0, or Z < 1.
    """
    m = float(check_nonnegative("blade_mass", blade_mass))
    big_r = float(check_positive("radius", radius))
    wnr = float(check_nonnegative("omega_nonrotating", omega_nonrotating))
    e = float(hinge_offset(omega_rotating, wnr, rotor_speed))
    # the registered kernels of (4.59), (4.60), (4.74)
    ib = float(_uniform_blade_flap_inertia(m, big_r, e))
    if ib <= 0:
        raise ValueError("blade_mass must be > 0 for the model's flap inertia to be positive")
    k = float(_flap_spring_constant(wnr, ib))
    return HingeSpringConstants(hinge_offset=e, flap_inertia=ib, spring_constant=k,
                                offset_term=float(_offset_term(e)),
                                gravity_term=float(gravity_term(m, 0.5 * big_r * (1.0 - e),
                                                                ib, gravity)),
                                omega_nonrotating=wnr)


@dataclasses.dataclass(frozen=True)
class FlapResponse:
    """Time history of the flap angle from :func:`simulate_flapping`.

    Attributes
    ----------
    t : numpy.ndarray
        Time [s], shape (n,).
    azimuth : numpy.ndarray
        ψ = ψ₀ + Ωt [rad], shape (n,).
    beta : numpy.ndarray
        β [rad], shape (n,) or (n, k) for k initial conditions.
    beta_rate : numpy.ndarray
        β̇ [rad/s], same shape as ``beta``.
    """

    t: np.ndarray
    azimuth: np.ndarray
    beta: np.ndarray
    beta_rate: np.ndarray


def simulate_flapping(beta0, rotor_speed, spring_term, offset_term=0.0, gravity_term=0.0, *,
                      beta_rate0=0.0, azimuth0=0.0, yaw_rate=0.0, revolutions=5.0,
                      t_end=None, points_per_revolution=180, n_points=None,
                      nonlinear=False, rtol=1e-9, atol=1e-12):
    r"""Integrate the free flapping equation (4.75), or (4.72) with ``nonlinear=True``, in time.

    .. math:: \ddot\beta &= -[\Omega^2(1+\varepsilon) + G\cos\psi + K_\beta/I_b]\beta \\
              &\quad - 2q\Omega\cos\psi, \\
              \psi &= \psi_0 + \Omega t

    (the last term is the yaw moment (4.76) over I_b, zero unless ``yaw_rate`` is given).
    Several initial flap angles (an array ``beta0``) are integrated together as one system.
    Uses :func:`scipy.integrate.solve_ivp` (DOP853) with tight tolerances.

    Parameters
    ----------
    beta0 : array_like
        Initial flap angle(s) β(0) [rad].
    rotor_speed : float
        Ω [rad/s], ≥ 0 (> 0 unless ``t_end`` is given).
    spring_term : float
        K_β/I_b [rad²/s²], ≥ 0.
    offset_term : float, default 0
        ε [-], ≥ 0.
    gravity_term : float, default 0
        G [1/s²], ≥ 0.
    beta_rate0 : array_like, default 0
        β̇(0) [rad/s], broadcast with ``beta0``.
    azimuth0 : float, default 0
        ψ at t = 0 [rad].
    yaw_rate : float, default 0
        Steady yaw rate q [rad/s].
    revolutions : float, default 5
        Duration in rotor revolutions (used when ``t_end`` is None).
    t_end : float, optional
        Duration [s], > 0.
    points_per_revolution : int, default 180
        Output points per revolution (when ``n_points`` is None).
    n_points : int, optional
        Number of output points.
    nonlinear : bool, default False
        Integrate the equation before the small-angle approximation, (4.72) with offset.
    rtol, atol : float
        Tolerances of the integrator.

    Returns
    -------
    FlapResponse

    Raises
    ------
    ValueError
        Bad parameters (Ω ≤ 0 with no ``t_end``, negative terms).
    wecode.NoSolutionError
        If the integrator fails (no answer for these inputs).
    """
    b0 = as_float_array("beta0", beta0)
    bd0 = as_float_array("beta_rate0", beta_rate0)
    b0, bd0 = np.broadcast_arrays(b0, bd0)
    shape = b0.shape
    omega, k, eps, g = (float(v) for v in _flap_state(b0, 0.0, rotor_speed, spring_term,
                                                       offset_term, gravity_term)[2:])
    q = float(as_float_array("yaw_rate", yaw_rate))
    psi0 = float(as_float_array("azimuth0", azimuth0))
    if t_end is None:
        revs = float(check_positive("revolutions", revolutions))
        if omega <= 0:
            raise ValueError("rotor_speed must be > 0 (rad/s) to give the duration in "
                             "revolutions (2 pi/Omega per revolution); give t_end instead")
        t_final = revs * 2.0 * np.pi / omega
        n = (int(round(revs * check_count("points_per_revolution", points_per_revolution, 1)))
             + 1 if n_points is None else check_count("n_points", n_points, 2))
    else:
        t_final = float(check_positive("t_end", t_end))
        n = 1001 if n_points is None else check_count("n_points", n_points, 2)
    if n < 2:
        raise ValueError(f"n_points must be ≥ 2, got {n}")
    t_eval = np.linspace(0.0, t_final, n)
    size = b0.size
    # the registered kernel of (4.75) or (4.72), which the integrator calls
    accel = _nonlinear_acceleration if check_flag("nonlinear", nonlinear) else _linear_acceleration

    def rhs(t, y):
        beta, rate = y[:size], y[size:]
        psi = psi0 + omega * t
        acc = accel(beta, psi, omega, k, eps, g) - 2.0 * q * omega * np.cos(psi)
        return np.concatenate([rate, acc])

    from scipy.integrate import solve_ivp

    sol = solve_ivp(rhs, (0.0, t_final), np.concatenate([b0.ravel(), bd0.ravel()]),
                    method="DOP853", t_eval=t_eval, rtol=rtol, atol=atol)
    if not sol.success:
        raise NoSolutionError(f"simulate_flapping: the integration failed: {sol.message}")
    beta = sol.y[:size].T.reshape((n,) + shape)
    rate = sol.y[size:].T.reshape((n,) + shape)
    return FlapResponse(t=sol.t, azimuth=psi0 + omega * sol.t, beta=beta, beta_rate=rate)
