"""Section 4.4.1: steady loads on an ideal (Betz) rotor, Eqs. (4.39)-(4.47).

The rotor is rigid and aerodynamically ideal: axial induction a = 1/3 everywhere, no wake
rotation, no drag, no tip loss.  Then the thrust per unit disc area is uniform,
dT = C_T ½ρU² 2πr dr with C_T = 8/9, and the power per unit area is uniform too,
dP = C_P ½ρU³ 2πr dr with C_P = 16/27.  Everything below follows from these two facts and
from dividing the rotor's loads equally among its B blades.

All functions broadcast over their array inputs (wind speeds, radii, tip speed ratios, blade
numbers), so a sweep over operating points or rotor sizes is one call.

References
----------
Manwell, J. F., McGowan, J. G., Rogers, A. L. (2009) *Wind Energy Explained: Theory, Design
and Application*, 2nd ed., Wiley, Section 4.4.1.
"""
from __future__ import annotations

import numpy as np

from .._lazy import lazy_module
from .._registry import implements
from ..constants import AIR_DENSITY, BETZ_LIMIT
from .._validation import (as_float_array, check_count, check_whole_numbers, check_nonnegative, check_positive,
                           check_positive_because, check_samples,
                           scalar_or_array)

integrate = lazy_module("scipy.integrate")   # loaded on first use (light import)

__all__ = ["IDEAL_THRUST_COEFFICIENT", "IDEAL_POWER_COEFFICIENT", "AIR_DENSITY",
           "rotor_thrust", "root_flap_moment", "root_flap_moment_integral",
           "root_flap_stress", "root_flap_shear", "ideal_rotor_torque",
           "torque_coefficient", "torque_from_coefficient", "root_edgewise_moment",
           "ideal_tangential_force_per_length", "root_edgewise_shear",
           "ideal_rotor_loads"]

#: Thrust coefficient of the ideal (Betz) rotor, 4a(1 - a) at a = 1/3.
IDEAL_THRUST_COEFFICIENT = 8.0 / 9.0
#: Power coefficient of the ideal (Betz) rotor, the Betz limit 16/27 (``wecode.constants``).
IDEAL_POWER_COEFFICIENT = BETZ_LIMIT


def _blades(blades):
    return check_whole_numbers("blades", blades, 1.0)


def _rotor_thrust(u, r, ct, rho):
    """Kernel of (4.39), unchecked (see :func:`rotor_thrust`)."""
    return ct * 0.5 * rho * np.pi * r**2 * u**2


@implements("4.39", "Rotor thrust", r"T = C_T\,\tfrac12\rho\pi R^2 U^2", kernel=_rotor_thrust)
def rotor_thrust(wind_speed, radius, thrust_coefficient=IDEAL_THRUST_COEFFICIENT,
                 air_density=AIR_DENSITY):
    r"""Rotor thrust, Eq. (4.39): :math:`T = C_T\,\tfrac12\rho\pi R^2U^2`.

    Parameters
    ----------
    wind_speed : array_like
        Free-stream wind speed U [m/s], ≥ 0.
    radius : array_like
        Rotor radius R [m], > 0.
    thrust_coefficient : array_like, default 8/9
        C_T [-], ≥ 0; 8/9 for the ideal rotor.
    air_density : array_like, default 1.225
        ρ [kg/m³], > 0.

    Returns
    -------
    numpy.ndarray or float
        Thrust T [N], broadcast over the inputs.

    References
    ----------
    Manwell et al. (2009), Eq. (4.39).
    """
    u = check_nonnegative("wind_speed", wind_speed)
    r = check_positive("radius", radius)
    ct = check_nonnegative("thrust_coefficient", thrust_coefficient)
    rho = check_positive("air_density", air_density)
    return scalar_or_array(_rotor_thrust(u, r, ct, rho))


def _root_flap_moment(t, r, b):
    """Kernel of (4.41), unchecked (see :func:`root_flap_moment`)."""
    return t / b * 2.0 * r / 3.0


@implements("4.41", "Root flapwise bending moment of one blade of an ideal rotor",
            r"M_\beta = \frac{T}{B}\,\frac23 R", kernel=_root_flap_moment)
def root_flap_moment(thrust, radius, blades):
    r"""Root flapwise bending moment of one blade of an ideal rotor, Eq. (4.41).

    :math:`M_\beta = (T/B)(2R/3)`: with uniform thrust per unit disc area the blade's share
    of the thrust acts at two thirds of the radius.

    Parameters
    ----------
    thrust : array_like
        Rotor thrust T [N], ≥ 0 (e.g. from :func:`rotor_thrust`).
    radius : array_like
        Rotor radius R [m], > 0.
    blades : array_like
        Number of blades B [-], ≥ 1.

    Returns
    -------
    numpy.ndarray or float
        M_β [N m].

    References
    ----------
    Manwell et al. (2009), Eq. (4.41); it is the integral (4.40), see
    :func:`root_flap_moment_integral`.
    """
    t = check_nonnegative("thrust", thrust)
    r = check_positive("radius", radius)
    b = _blades(blades)
    return scalar_or_array(_root_flap_moment(t, r, b))


def _root_flap_moment_integral(u, big_r, b, rho, ct, n_points):
    """Kernel of (4.40), unchecked (see :func:`root_flap_moment_integral`)."""
    x, w = np.polynomial.legendre.leggauss(int(n_points))
    r = 0.5 * big_r[..., None] * (x + 1.0)                     # nodes on [0, R]
    dt_dr = ct[..., None] * 0.5 * rho[..., None] * u[..., None] ** 2 * 2.0 * np.pi * r
    moment = 0.5 * big_r * np.sum(w * r * dt_dr, axis=-1) / b
    return moment


@implements("4.40", "Root flapwise bending moment as the integral of r dT over one blade",
            r"M_\beta = \frac1B\int_0^R r\left[\tfrac12\rho\pi\,\tfrac89\,U^2\,2r\,\mathrm "
            r"dr\right]",
            kernel=_root_flap_moment_integral)
def root_flap_moment_integral(wind_speed, radius, blades, air_density=AIR_DENSITY,
                              thrust_coefficient=IDEAL_THRUST_COEFFICIENT, n_points=16):
    r"""Root flapwise moment of one blade by integrating the annular thrust, Eq. (4.40).

    evaluated by Gauss–Legendre quadrature on ``n_points`` nodes for every operating point
    at once (exact for this quadratic integrand with any ``n_points`` ≥ 2; the quadrature is
    there so that the closed form (4.41) has an independent check).

    Parameters
    ----------
    wind_speed : array_like
        U [m/s], ≥ 0.
    radius : array_like
        R [m], > 0.
    blades : array_like
        B [-], ≥ 1.
    air_density : array_like, default 1.225
        ρ [kg/m³], > 0.
    thrust_coefficient : array_like, default 8/9
        Local thrust coefficient of every annulus [-], ≥ 0.
    n_points : int, default 16
        Number of quadrature nodes, ≥ 1.

    Returns
    -------
    numpy.ndarray or float
        M_β [N m], broadcast over the inputs.
    """
    u = check_nonnegative("wind_speed", wind_speed)
    big_r = check_positive("radius", radius)
    b = _blades(blades)
    rho = check_positive("air_density", air_density)
    ct = check_nonnegative("thrust_coefficient", thrust_coefficient)
    n_points = check_count("n_points", n_points, 1)
    u, big_r, b, rho, ct = np.broadcast_arrays(u, big_r, b, rho, ct)
    return scalar_or_array(_root_flap_moment_integral(u, big_r, b, rho, ct, n_points))


def _root_flap_stress(m, c, i):
    """Kernel of (4.42), unchecked (see :func:`root_flap_stress`)."""
    return m * c / i


@implements("4.42", "Maximum flapwise bending stress at the blade root",
            r"\sigma_{\beta,\max} = \frac{M_\beta\,c}{I_\beta}", kernel=_root_flap_stress)
def root_flap_stress(moment, distance, area_moment):
    r"""Maximum flapwise bending stress at the root, Eq. (4.42): :math:`\sigma = M_\beta c/I`.

    Parameters
    ----------
    moment : array_like
        Root flapwise bending moment M_β [N m] (any sign).
    distance : array_like
        Distance c from the flapwise neutral axis to the outer fibre [m], ≥ 0.
    area_moment : array_like
        Area moment of inertia of the root section about the flapwise neutral axis [m⁴], > 0.
        (The book calls it I_b as well; it is not the mass moment of inertia of
        Section 4.4.2.)

    Returns
    -------
    numpy.ndarray or float
        σ_β,max [Pa].
    """
    m = as_float_array("moment", moment)
    c = check_nonnegative("distance", distance)
    i = check_positive("area_moment", area_moment)
    return scalar_or_array(_root_flap_stress(m, c, i))


def _root_flap_shear(t, b):
    """Kernel of (4.43), unchecked (see :func:`root_flap_shear`)."""
    return t / b


@implements("4.43", "Root flapwise shear force of one blade", r"S_\beta = T/B",
            kernel=_root_flap_shear)
def root_flap_shear(thrust, blades):
    r"""Root shear force of one blade, Eq. (4.43): :math:`S_\beta = T/B`.

    Parameters
    ----------
    thrust : array_like
        Rotor thrust T [N], ≥ 0.
    blades : array_like
        B [-], ≥ 1.

    Returns
    -------
    numpy.ndarray or float
        S_β [N].
    """
    t = check_nonnegative("thrust", thrust)
    b = _blades(blades)
    return scalar_or_array(_root_flap_shear(t, b))


def _ideal_rotor_torque(u, r, omega, rho):
    """Kernel of (4.44), unchecked (see :func:`ideal_rotor_torque`)."""
    return 8.0 / 27.0 * rho * np.pi * r**2 * u**3 / omega


@implements("4.44", "Torque of the ideal rotor",
            r"\begin{aligned} "
            r"Q = \frac{P}{\Omega} &= \frac{16}{27}\,\frac{\tfrac12\rho\pi R^2U^3}{\Omega} "
            r"\\ "
            r"&= \frac{8}{27}\,\frac{\rho\pi R^2U^3}{\Omega} "
            r"\end{aligned}", kernel=_ideal_rotor_torque)
def ideal_rotor_torque(wind_speed, radius, rotor_speed, air_density=AIR_DENSITY):
    r"""Mean torque of the ideal (Betz) rotor, Eq. (4.44): :math:`Q = P/\Omega`.

    Parameters
    ----------
    wind_speed : array_like
        U [m/s], ≥ 0.
    radius : array_like
        R [m], > 0.
    rotor_speed : array_like
        Ω [rad/s], > 0 (the torque is power divided by Ω).
    air_density : array_like, default 1.225
        ρ [kg/m³], > 0.

    Returns
    -------
    numpy.ndarray or float
        Q [N m].
    """
    u = check_nonnegative("wind_speed", wind_speed)
    r = check_positive("radius", radius)
    omega = _rotor_speed(rotor_speed)
    rho = check_positive("air_density", air_density)
    return scalar_or_array(_ideal_rotor_torque(u, r, omega, rho))


def _rotor_speed(rotor_speed):
    return check_positive_because("rotor_speed", rotor_speed,
                                  "the torque is the power divided by the rotor speed")


def torque_coefficient(power_coefficient, tsr):
    r"""Torque coefficient :math:`C_Q = C_P/\lambda` (the definition used with Eq. 4.45).

    Parameters
    ----------
    power_coefficient : array_like
        C_P [-].
    tsr : array_like
        Tip speed ratio λ = ΩR/U [-], > 0.

    Returns
    -------
    numpy.ndarray or float
        C_Q [-].
    """
    cp = as_float_array("power_coefficient", power_coefficient)
    lam = check_positive("tsr", tsr)
    return scalar_or_array(cp / lam)


def _torque_from_coefficient(cq, u, r, rho):
    """Kernel of (4.45), unchecked (see :func:`torque_from_coefficient`)."""
    return cq * 0.5 * rho * np.pi * r**3 * u**2


@implements("4.45", "Rotor torque from the torque coefficient",
            r"Q = C_Q\,\tfrac12\rho\pi R^3 U^2", kernel=_torque_from_coefficient)
def torque_from_coefficient(torque_coeff, wind_speed, radius, air_density=AIR_DENSITY):
    r"""Rotor torque from the torque coefficient, Eq. (4.45) (corrected).

    The book prints :math:`R^2`, which gives a force, not a torque; with
    :math:`\lambda = \Omega R/U` the definition :math:`Q = P/\Omega` needs :math:`R^3` (see the
    errata page).

    Parameters
    ----------
    torque_coeff : array_like
        C_Q [-] (e.g. from :func:`torque_coefficient`).
    wind_speed : array_like
        U [m/s], ≥ 0.
    radius : array_like
        R [m], > 0.
    air_density : array_like, default 1.225
        ρ [kg/m³], > 0.

    Returns
    -------
    numpy.ndarray or float
        Q [N m].
    """
    cq = as_float_array("torque_coeff", torque_coeff)
    u = check_nonnegative("wind_speed", wind_speed)
    r = check_positive("radius", radius)
    rho = check_positive("air_density", air_density)
    return scalar_or_array(_torque_from_coefficient(cq, u, r, rho))


def _root_edgewise_moment(q, b):
    """Kernel of (4.46), unchecked (see :func:`root_edgewise_moment`)."""
    return q / b


@implements("4.46", "Root edgewise (lead-lag) bending moment of one blade", r"M_\zeta = Q/B",
            kernel=_root_edgewise_moment)
def root_edgewise_moment(torque, blades):
    r"""Root edgewise (lead–lag) bending moment of one blade, Eq. (4.46): :math:`M_\zeta = Q/B`.

    Parameters
    ----------
    torque : array_like
        Rotor torque Q [N m].
    blades : array_like
        B [-], ≥ 1.

    Returns
    -------
    numpy.ndarray or float
        M_ζ [N m].
    """
    q = as_float_array("torque", torque)
    b = _blades(blades)
    return scalar_or_array(_root_edgewise_moment(q, b))


def ideal_tangential_force_per_length(wind_speed, rotor_speed, blades,
                                      air_density=AIR_DENSITY):
    r"""Tangential (edgewise) aerodynamic force per unit span on one blade of the ideal rotor.

    The ideal rotor extracts the same power per unit disc area everywhere,
    :math:`\mathrm dP = \tfrac{16}{27}\tfrac12\rho U^3\,2\pi r\,\mathrm dr`, so the
    tangential force on the annulus is :math:`\mathrm dF_T = \mathrm dP/(\Omega r)` and the
    force per unit span of one blade is constant along the blade:

    .. math:: \frac{\mathrm dF_T}{\mathrm dr} = \frac{16}{27}\,\frac{\pi\rho U^3}{B\,\Omega}

    Parameters
    ----------
    wind_speed : array_like
        U [m/s], ≥ 0.
    rotor_speed : array_like
        Ω [rad/s], > 0.
    blades : array_like
        B [-], ≥ 1.
    air_density : array_like, default 1.225
        ρ [kg/m³], > 0.

    Returns
    -------
    numpy.ndarray or float
        dF_T/dr [N/m], independent of r.
    """
    u = check_nonnegative("wind_speed", wind_speed)
    omega = _rotor_speed(rotor_speed)
    b = _blades(blades)
    rho = check_positive("air_density", air_density)
    return scalar_or_array(IDEAL_POWER_COEFFICIENT * np.pi * rho * u**3 / (b * omega))


def _root_edgewise_shear(r, f):
    """Kernel of (4.47), unchecked (see :func:`root_edgewise_shear`)."""
    return integrate.trapezoid(f, r, axis=-1)


@implements("4.47", "Root edgewise shear force as the integral of the tangential force",
            r"S_\zeta = \int_0^R \mathrm dF_T", kernel=_root_edgewise_shear)
def root_edgewise_shear(r, force_per_length):
    r"""Root edgewise shear force, Eq. (4.47): :math:`S_\zeta = \int_0^R \mathrm dF_T`.

    The integral of a tabulated tangential force per unit span over the blade, by the
    trapezoidal rule along the last axis.

    Parameters
    ----------
    r : array_like
        Radial stations [m], increasing, ≥ 0, covering the blade (last axis).
    force_per_length : array_like
        dF_T/dr at the stations [N/m] (last axis matches ``r``; leading axes are operating
        points).

    Returns
    -------
    numpy.ndarray or float
        S_ζ [N].
    """
    r, f = check_samples("r", r, "force_per_length", force_per_length)
    return scalar_or_array(_root_edgewise_shear(r, f))


def ideal_rotor_loads(wind_speed, radius, tsr, blades, air_density=AIR_DENSITY):
    r"""All the steady loads of Section 4.4.1 for an ideal rotor at once.

    The rotor speed follows from the tip speed ratio, Ω = λU/R.  Broadcasts over wind speed,
    radius, tip speed ratio and blade number.

    Parameters
    ----------
    wind_speed : array_like
        U [m/s], > 0.
    radius : array_like
        R [m], > 0.
    tsr : array_like
        Design tip speed ratio λ [-], > 0.
    blades : array_like
        B [-], ≥ 1.
    air_density : array_like, default 1.225
        ρ [kg/m³], > 0.

    Returns
    -------
    dict of numpy.ndarray
        ``thrust`` T [N] (4.39), ``flap_moment`` M_β [N m] (4.41), ``flap_shear`` S_β [N]
        (4.43), ``rotor_speed`` Ω [rad/s], ``torque`` Q [N m] (4.44), ``torque_coefficient``
        C_Q [-], ``edgewise_moment`` M_ζ [N m] (4.46), ``edgewise_shear`` S_ζ [N] (4.47 with
        the ideal rotor's uniform tangential load, = 2M_ζ/R).
    """
    u = check_positive("wind_speed", wind_speed)
    big_r = check_positive("radius", radius)
    lam = check_positive("tsr", tsr)
    b = _blades(blades)
    rho = check_positive("air_density", air_density)
    u, big_r, lam, b = np.broadcast_arrays(u, big_r, lam, b)
    # the registered kernels of (4.39)-(4.47), composed
    omega = lam * u / big_r
    thrust = _rotor_thrust(u, big_r, IDEAL_THRUST_COEFFICIENT, rho)
    torque = _ideal_rotor_torque(u, big_r, omega, rho)
    force = np.asarray(ideal_tangential_force_per_length(u, omega, b, rho), float)
    shear_z = _root_edgewise_shear(np.stack([np.zeros_like(big_r), big_r], axis=-1),
                                   np.repeat(force[..., None], 2, axis=-1))
    loads = {"thrust": thrust,
             "flap_moment": _root_flap_moment(thrust, big_r, b),
             "flap_shear": _root_flap_shear(thrust, b),
             "rotor_speed": omega,
             "torque": torque,
             "torque_coefficient": torque_coefficient(IDEAL_POWER_COEFFICIENT, lam),
             "edgewise_moment": _root_edgewise_moment(torque, b),
             "edgewise_shear": shear_z}
    return {key: scalar_or_array(value) for key, value in loads.items()}
