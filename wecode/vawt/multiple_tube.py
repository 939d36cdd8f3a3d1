"""Section 3.14.2.2: multiple stream tube momentum theory for the straight-blade rotor.

The rotor is cut into stream tubes parallel to the wind; the tube at azimuth φ has width
R|cos φ|Δφ and its own induction factor a(φ), the same where the blade crosses it on the upwind
half (azimuth π − φ) and on the downwind half (azimuth φ).  Momentum (3.175) and blade elements
(3.176)-(3.177) give one equation (3.178) per tube; :func:`multiple_streamtube` solves all tubes
and all tip speed ratios at once and sums the power.  The book stops at (3.178) ("beyond the
scope of this book"); the solution here follows the same equations.

References
----------
Manwell, J. F., McGowan, J. G., Rogers, A. L. (2009) *Wind Energy Explained*, 2nd ed., Wiley,
Section 3.14.2.2.

Strickland, J. H. (1975) *The Darrieus Turbine: A Performance Prediction Model Using Multiple
Streamtubes*. Sandia Laboratories, SAND75-0431.

Paraschivoiu, I. (2002) *Wind Turbine Design with Emphasis on Darrieus Concept*. Polytechnic
International Press, Montréal.
"""
from __future__ import annotations

import numpy as np

from .._registry import implements
from .._validation import as_float_array, check_whole_numbers, check_positive, check_range
from . import _common, _kernels as _k
from .airfoils import check_airfoil
from ..constants import AIR_DENSITY
from ._common import StreamtubeResult

__all__ = ["streamtube_momentum_force", "streamtube_blade_force", "blade_pass_force_estimate",
           "streamtube_induction_term", "multiple_streamtube", "tube_azimuths",
           "DEFAULT_N_TUBES"]

#: Default number of stream tubes across the rotor.
DEFAULT_N_TUBES = 36


_ret = _common.scalar_or_array


def tube_azimuths(n_tubes=DEFAULT_N_TUBES):
    """Centres φ_i [rad] of ``n_tubes`` equal azimuth intervals of (−π/2, π/2), and their width Δφ."""
    n = _common.check_count("n_tubes", n_tubes, 2)
    dphi = np.pi / n
    return -0.5 * np.pi + (np.arange(n) + 0.5) * dphi, dphi


@implements("3.175", "Momentum force per unit height on one stream tube",
            r"\Delta\tilde F_D = R\cos(\varphi)\,\Delta\varphi\,\rho\,2a(1-a)U^2",
            kernel=_k.streamtube_momentum_force)
def streamtube_momentum_force(azimuth, delta_azimuth, radius, wind_speed, a,
                              air_density=AIR_DENSITY):
    r"""Momentum-theory force per unit height on the stream tube at azimuth φ, Eq. (3.175).

    The tube's width is R|cos φ|Δφ; the book writes cos φ for the half of the circle where it
    is positive.

    Parameters
    ----------
    azimuth : array_like
        φ [rad].
    delta_azimuth : array_like
        Δφ [rad], > 0.
    radius : array_like
        R [m], > 0.
    wind_speed : array_like
        U [m/s], > 0.
    a : array_like
        The tube's induction factor [-], ≤ 1.
    air_density : array_like, default 1.225

    Returns
    -------
    numpy.ndarray or float
        [N/m].
    """
    phi = as_float_array("azimuth", azimuth)
    dphi = check_positive("delta_azimuth", delta_azimuth)
    r = check_positive("radius", radius)
    u = check_positive("wind_speed", wind_speed)
    a = check_range("a", a, -np.inf, 1.0)
    rho = check_positive("air_density", air_density)
    return _ret(_k.streamtube_momentum_force(phi, dphi, r, u, a, rho))


@implements("3.176", "Blade-element force on one stream tube, two blade passes per revolution",
            r"\begin{aligned} "
            r"\Delta\tilde F_D = {} & "
            r"2\,\frac{B}{2\pi}\int_{\varphi}^{\varphi+\Delta\varphi} "
            r"\tfrac{1}{2}\rho U_{rel}^2 c \\ "
            r"& \times C_l\cos(\varphi+\alpha)\,\mathrm{d}\varphi "
            r"\end{aligned}",
            kernel=_k.streamtube_blade_force)
def streamtube_blade_force(azimuth, delta_azimuth, wind_speed, tsr, a, blades, chord, airfoil,
                           air_density=AIR_DENSITY, n_gauss=8):
    r"""Mean blade force per unit height on one stream tube, Eq. (3.176).

    The factor 2 counts the two crossings of the tube per revolution, whose forces are equal for
    a symmetric airfoil (see :func:`streamtube_induction_term`).  The integral is done with
    ``n_gauss``-point Gauss-Legendre quadrature, not with the one-point rule (3.177).

    Parameters
    ----------
    azimuth : array_like
        Lower end φ of the tube's azimuth interval [rad].
    delta_azimuth : float
        Δφ [rad], > 0.
    wind_speed : array_like
        U [m/s], > 0.
    tsr : array_like
        λ [-], > 0.
    a : array_like
        The tube's induction factor [-], < 1.
    blades : float
        B [-], > 0.
    chord : float
        c [m], > 0.
    airfoil : object with ``cl(alpha_deg)``, ``cd(alpha_deg)``
    air_density : float, default 1.225
    n_gauss : int, default 8

    Returns
    -------
    numpy.ndarray or float
        [N/m].
    """
    phi = as_float_array("azimuth", azimuth)
    dphi = float(check_positive("delta_azimuth", delta_azimuth))
    u = check_positive("wind_speed", wind_speed)
    lam = check_positive("tsr", tsr)
    a = check_range("a", a, -np.inf, 1.0, high_inclusive=False)
    b = float(check_whole_numbers("blades", blades, 1.0))
    c = float(check_positive("chord", chord))
    rho = float(check_positive("air_density", air_density))
    check_airfoil(airfoil)
    n = _common.check_count("n_gauss", n_gauss, 1)
    return _ret(_k.streamtube_blade_force(phi, dphi, u, lam, a, b, c, airfoil, rho, n))


@implements("3.177", "One-point estimate of the blade-element integral over a stream tube",
            r"\begin{aligned} "
            r"& \int_{\varphi}^{\varphi+\Delta\varphi}\frac{1}{2}\rho U_{rel}^2 "
            r"c\,C_l\cos(\varphi+\alpha) "
            r"\,\mathrm{d}\varphi \\ "
            r"& \qquad \approx \frac{1}{2}\rho U_{rel}^2 "
            r"c\,C_l\cos(\varphi+\alpha)\,\Delta\varphi "
            r"\end{aligned}",
            kernel=_k.blade_pass_force_estimate)
def blade_pass_force_estimate(azimuth, delta_azimuth, wind_speed, tsr, a, chord, airfoil,
                              air_density=AIR_DENSITY):
    r"""The integrand of (3.176) at φ times Δφ, Eq. (3.177).

    A one-point rule at the lower end: its relative error is O(Δφ) (O(Δφ²) if φ is taken at
    the centre of the interval, as :func:`multiple_streamtube` does).

    Parameters as in :func:`streamtube_blade_force` (without ``blades``); returns [N/m].
    """
    phi = as_float_array("azimuth", azimuth)
    dphi = check_positive("delta_azimuth", delta_azimuth)
    u = check_positive("wind_speed", wind_speed)
    lam = check_positive("tsr", tsr)
    a = check_range("a", a, -np.inf, 1.0, high_inclusive=False)
    c = check_positive("chord", chord)
    rho = check_positive("air_density", air_density)
    check_airfoil(airfoil)
    return _ret(_k.blade_pass_force_estimate(phi, dphi, u, lam, a, c, airfoil, rho))


@implements("3.178", "Momentum balance of one stream tube (multiple stream tube theory)",
            r"\begin{aligned} "
            r"a(1-a) = {} & \frac{1}{4\pi}\frac{Bc}{R}\left(\frac{U_{rel}}{U}\right)^2 \\ "
            r"& \times C_l\,\frac{\cos(\varphi+\alpha)}{\cos\varphi} "
            r"\end{aligned}",
            kernel=_k.streamtube_induction_term)
def streamtube_induction_term(azimuth, tsr, a, solidity, airfoil):
    r"""Right side of the stream tube balance (3.178); equals a(1−a) at a solution.

    with U_rel/U from (3.147) and α from (3.149) at the tube's a.  The book writes cos φ for
    the half circle where it is positive; with abs(cos φ) the term is the same at the tube's two
    crossings φ and π − φ for a symmetric airfoil (there α changes sign, C_l too, and
    cos(φ + α) changes sign).  For an asymmetric airfoil the two crossings differ, and
    :func:`multiple_streamtube` uses their mean, the exact form of (3.176) with two passes.

    Parameters
    ----------
    azimuth : array_like
        Crossing azimuth φ [rad], with cos φ ≠ 0.
    tsr : array_like
        λ [-], > 0.
    a : array_like
        The tube's induction factor [-], < 1.
    solidity : float
        σ = Bc/R [-], > 0.
    airfoil : object with ``cl(alpha_deg)``, ``cd(alpha_deg)``

    Returns
    -------
    numpy.ndarray or float
        The right side [-], broadcast over the inputs.
    """
    phi = as_float_array("azimuth", azimuth)
    if np.any(np.abs(np.cos(phi)) < 1e-12):
        raise ValueError("azimuth must not be ±π/2: a stream tube there has no width")
    lam = check_positive("tsr", tsr)
    a = check_range("a", a, -np.inf, 1.0, high_inclusive=False)
    sigma = float(check_positive("solidity", solidity))
    check_airfoil(airfoil)
    cl = _common.lift(airfoil, _k.angle_of_attack(phi, lam, a))
    return _ret(_k.streamtube_induction_term(phi, lam, _k.relative_velocity_ratio(phi, lam, a),
                                             cl, sigma))


def multiple_streamtube(tsr, solidity, airfoil, *, n_tubes=DEFAULT_N_TUBES, errors="flag"):
    r"""Solve the multiple stream tube model (3.178) for every tube and tip speed ratio.

    The tubes are centred at φ_i in (−π/2, π/2) with equal azimuth width Δφ = π/n_tubes.  In each
    tube a_i is the first root in [0, 1/2] of

    .. math:: r(a) = {} &a(1-a) \\
              &- \tfrac12\left[T(\varphi_i, a) + T(\pi - \varphi_i, a)\right],

    where T is the right side of (3.178) at each of the two crossings (equal for a symmetric
    airfoil), found by a scan and bisection on all tubes and λ at once (where stall gives more
    than one root, the smallest a).  The crossings φ_i and π − φ_i are 2·n_tubes equally spaced
    azimuths, so the power coefficient on 2RH is (3.164) on those nodes, each crossing at its
    tube's induction factor:

    .. math:: C_P &= \frac{\lambda}{4\pi}\frac{Bc}{R}\sum_i \Delta\varphi \\
              &\quad \times \left[g(\varphi_i, a_i) + g(\pi - \varphi_i, a_i)\right], \\
              g &= \left(\frac{U_{rel}}{U}\right)^2 \\
              &\quad \times (C_l\sin\alpha - C_d\cos\alpha).

    The thrust coefficient on 2RH is the momentum force (3.175) summed over the tubes, over
    ½ρ(2RH)U².

    Parameters
    ----------
    tsr : array_like
        λ [-], > 0 (any shape).
    solidity : float
        σ = Bc/R [-], > 0.
    airfoil : object with ``cl(alpha_deg)``, ``cd(alpha_deg)``
    n_tubes : int, default 36
        Number of stream tubes across the rotor (≥ 2).
    errors : {"flag", "raise"}
        At a λ where some tube has no solution 0 ≤ a < 1/2: flag it in ``converged`` with NaN
        (default, as every sweep of the package) or raise
        :class:`~wecode.vawt.NoMomentumSolutionError`.

    Returns
    -------
    StreamtubeResult
        ``a`` of shape ``(n_tubes,) + tsr.shape``; ``cp``, ``ct`` and ``converged`` of the shape
        of ``tsr``; ``azimuth`` the tube centres.

    Warns
    -----
    UserWarning
        If the airfoil is a table (has ``alpha_deg``, e.g. ``wecode.Airfoil``) that does not
        cover the angles of attack the blade sees at the solution (its end values are then used).
    """
    lam, sigma = _common.streamtube_inputs(tsr, solidity, airfoil, errors)
    phi, dphi = tube_azimuths(n_tubes)
    n = phi.size
    # the tubes' downwind crossings φ_i on the first axis; the upwind ones are at π − φ_i, where
    # sin is the same and cos changes sign: U_rel/U is the same, α changes sign
    down = phi.reshape((n,) + (1,) * lam.ndim)

    def residual(a):
        r = _k.relative_velocity_ratio(down, lam, a)
        alpha = _k.angle_of_attack(down, lam, a)
        cl_down, cl_up = _common.lift(airfoil, alpha), _common.lift(airfoil, -alpha)
        # sum of (3.178) at the two crossings: it is linear in C_l, and sign(cos) flips
        t = _k.streamtube_induction_term(down, lam, r, cl_down - cl_up, sigma)
        return a * (1.0 - a) - 0.5 * t

    shape = (n,) + lam.shape
    a, found = _common.first_root(residual, np.zeros(shape), np.full(shape, 0.5))
    found = found & (a < 0.5)
    ok = np.all(found, axis=0)
    a = np.where(ok, a, np.nan)
    cp = np.full(lam.shape, np.nan)
    if ok.any():
        a_ok = a[:, ok]
        lam_ok = lam[ok]
        # (3.164) on the 2n crossings (last axis), each at its tube's a
        cp[ok] = _k.single_streamtube_power_coefficient(
            lam_ok[:, None], np.concatenate([a_ok, a_ok]).T, sigma, airfoil,
            np.concatenate([phi, np.pi - phi]))
        if getattr(airfoil, "alpha_deg", None) is not None:
            # largest |α| over the tubes' crossings, at each tube's own a
            alpha = _k.angle_of_attack(phi[:, None], lam_ok, a_ok)
            _common.warn_if_table_too_narrow(airfoil, np.max(np.abs(alpha), axis=0), lam_ok,
                                             "multiple_streamtube")
    # (3.175) summed over the tubes, on ½ρ(2R)U² with ρ = R = U = 1 (so that ½ρ(2R)U² = 1)
    ct = np.sum(_k.streamtube_momentum_force(down, dphi, 1.0, 1.0, a, 1.0), axis=0)
    result = StreamtubeResult("multiple", lam, sigma, a, cp, ct, ok, azimuth=phi)
    return _common.report_unconverged(result, errors, "exists in every stream tube")
