"""Section 3.14.2.1: the high-tip-speed-ratio closed forms (3.166)-(3.174) of the single stream tube.

For a symmetric airfoil with linear lift (3.165) and constant drag (3.171) at small angles of
attack, the single stream tube integrals can be done by hand.  The printed steps (3.166)-(3.168)
are kept as functions that evaluate each step's integral by quadrature, so that the tests can
check that each step follows from the one before; (3.169), (3.170), (3.172) and (3.173) are the
closed forms, and (3.174) the optimum.  The sympy derivation is
:func:`wecode.derivations.vawt_induction_derivation` and :func:`wecode.derivations.vawt_power_derivation`.

Approximations, named as the book makes them:

1. linear lift, C_l = C_l,α α (3.165), and constant drag, C_d = C_d,0 (3.171);
2. small angles with the high-λ angle of attack α ≈ (1−a)cos φ/λ = cos φ/y (3.150), so that
   cos(φ + α) ≈ cos φ, sin α ≈ α, cos α ≈ 1;
3. y ≫ 1: y + 1/y ≈ y in (3.169) and y² + 1 ≈ y² in (3.172).

References
----------
Manwell, J. F., McGowan, J. G., Rogers, A. L. (2009) *Wind Energy Explained*, 2nd ed., Wiley,
Eqs. (3.165)-(3.174).
"""
from __future__ import annotations

import dataclasses
import warnings

import numpy as np

from .._registry import implements
from .._validation import check_nonnegative, check_positive, check_range
from . import _common, _kernels
from .airfoils import linearize_airfoil

__all__ = ["small_angle_induction_integral", "expanded_induction_integral",
           "reduced_induction_integral", "induction_closed_form", "high_tsr_induction",
           "small_angle_power_coefficient", "high_tsr_power_coefficient", "closed_form_optimum",
           "closed_form_performance", "ClosedFormOptimum", "ClosedFormPerformance",
           "LINEAR_LIFT_TOLERANCE"]


_ret = _common.scalar_or_array


def _inputs(y, solidity, cl_alpha_per_rad, n_azimuth):
    y = check_positive("y", y)
    sigma = check_positive("solidity", solidity)
    cla = check_positive("cl_alpha_per_rad", cl_alpha_per_rad)
    phi = _common.periodic_azimuth(_common.check_count("n_azimuth", n_azimuth, 8))
    y, sigma, cla = np.broadcast_arrays(y, sigma, cla)
    return y, sigma, cla, phi


# --------------------------------------------------------------------------- kernels
def _small_angle_induction_integral(y, sigma, cla, phi):
    """(3.166): 1/(1−a) by quadrature on the nodes ``phi``; y, σ, C_l,α of the result's shape.

    C_l from (3.165) at the high-λ angle of attack (3.150) with (1−a)/λ = 1/y.
    """
    y, cla = np.asarray(y, float)[..., None], np.asarray(cla, float)[..., None]
    alpha = _kernels.angle_of_attack_high_tsr(phi, y, 0.0)
    bracket = (y + np.sin(phi)) ** 2 + np.cos(phi) ** 2
    integrand = bracket * _kernels.symmetric_lift(alpha, cla) * np.cos(phi)
    return 1.0 + sigma / 8.0 * np.mean(integrand, axis=-1)


def _expanded_induction_integral(y, sigma, cla, phi):
    """(3.167): 1/(1−a) by quadrature on the nodes ``phi``."""
    y, cla = np.asarray(y, float)[..., None], np.asarray(cla, float)[..., None]
    s, c = np.sin(phi), np.cos(phi)
    integrand = (y**2 + 2 * y * s + s**2 + c**2) * cla / y * c**2
    return 1.0 + sigma / 16.0 * 2.0 * np.mean(integrand, axis=-1)


def _reduced_induction_integral(y, sigma, cla, phi):
    """(3.168): 1/(1−a) by quadrature on the nodes ``phi``."""
    y, cla = np.asarray(y, float)[..., None], np.asarray(cla, float)[..., None]
    integrand = (y + 2 * np.sin(phi) + 1 / y) * cla * np.cos(phi) ** 2
    return 1.0 + sigma / 16.0 * 2.0 * np.mean(integrand, axis=-1)


def _induction_closed_form(y, sigma, cla, high_tsr):
    """(3.169): 1/(1−a) = 1 + σC_l,α(y + 1/y)/16, or ≈ 1 + σC_l,α y/16 with ``high_tsr``."""
    return 1.0 + sigma * cla / 16.0 * (y if high_tsr else y + 1.0 / y)


def _high_tsr_induction(lam, sigma, cla):
    """(3.170): a ≈ σC_l,α λ/16."""
    return sigma * cla * lam / 16.0


def _small_angle_power_coefficient(lam, a, sigma, cla, cd0):
    """(3.172), corrected: C_P with linear lift, constant drag and small angles, y = λ/(1−a)."""
    y = lam / (1.0 - a)
    return (0.25 * sigma * cla / lam * (1 - a) ** 4 * (y**2 + 1)
            - 0.5 * sigma * cd0 * lam * (1 - a) ** 2 * (y**2 + 1))


def _high_tsr_power_coefficient(lam, a, sigma, cd0):
    """(3.173): C_P ≈ 4a(1−a)² − ½σC_d,0 λ³."""
    return 4.0 * a * (1.0 - a) ** 2 - 0.5 * sigma * cd0 * lam**3


def _closed_form_optimum(sigma, cla, cd0):
    """(3.174) and its drag form: (λ_opt, a, C_P,max) of (3.173) with a from (3.170).

    With k = σC_l,α/16 (a = kλ) and β = (3/2)σC_d,0/k³, the root in (0, 1/3] of
    (12 − β) a² − 16a + 4 = 0, written without cancellation.
    """
    k = sigma * cla / 16.0
    beta = 1.5 * sigma * cd0 / k**3
    a = 8.0 / (16.0 + np.sqrt(64.0 + 16.0 * beta))
    lam = a / k
    return lam, a, _high_tsr_power_coefficient(lam, a, sigma, cd0)


# --------------------------------------------------------------------------- public functions


@implements("3.166", "Single stream tube induction with linear lift at small angles",
            r"\begin{aligned} "
            r"\frac{1}{1-a} = {} & 1 + \frac{1}{8}\frac{Bc}{R}\frac{1}{2\pi} \\ "
            r"& \times \int_0^{2\pi} \left\{(y+\sin\varphi)^2+\cos^2\varphi\right\} \\ "
            r"& \times C_{l,\alpha}\,\alpha\cos\varphi\,\mathrm{d}\varphi, \\ "
            r"& \alpha = \cos\varphi/y "
            r"\end{aligned}",
            kernel=_small_angle_induction_integral)
def small_angle_induction_integral(y, solidity, cl_alpha_per_rad, n_azimuth=64):
    r"""1/(1−a) from (3.157) with C_l = C_l,α α and cos(φ+α) ≈ cos φ, Eq. (3.166).

    with the high-λ angle of attack (3.150), α = (1−a)cos φ/λ = cos φ/y.  The integral is the
    periodic trapezoidal rule (exact here for ``n_azimuth`` ≥ 8: the integrand is a
    trigonometric polynomial of degree 4).

    Parameters
    ----------
    y : array_like
        λ/(1−a) [-], > 0.
    solidity : array_like
        σ = Bc/R [-], > 0.
    cl_alpha_per_rad : array_like
        C_l,α [1/rad], > 0.
    n_azimuth : int, default 64

    Returns
    -------
    numpy.ndarray or float
        1/(1−a) [-].
    """
    y, sigma, cla, phi = _inputs(y, solidity, cl_alpha_per_rad, n_azimuth)
    return _ret(_small_angle_induction_integral(y, sigma, cla, phi))


@implements("3.167", "The bracket of (3.166) expanded, with α = cos φ / y",
            r"\begin{aligned} "
            r"\frac{1}{1-a} = {} & 1 + \frac{1}{16}\frac{Bc}{R}\frac{1}{\pi}\int_0^{2\pi} "
            r"\left\{y^2 + 2y\sin\varphi \right. \\ "
            r"& \left. + \sin^2\varphi + \cos^2\varphi\right\} "
            r"C_{l,\alpha}\frac{1}{y}\cos^2\varphi\,\mathrm{d}\varphi "
            r"\end{aligned}",
            kernel=_expanded_induction_integral)
def expanded_induction_integral(y, solidity, cl_alpha_per_rad, n_azimuth=64):
    r"""1/(1−a) in the expanded form (3.167), by quadrature.

    Parameters and return as in :func:`small_angle_induction_integral`.
    """
    y, sigma, cla, phi = _inputs(y, solidity, cl_alpha_per_rad, n_azimuth)
    return _ret(_expanded_induction_integral(y, sigma, cla, phi))


@implements("3.168", "The bracket of (3.167) reduced with sin² + cos² = 1",
            r"\begin{aligned} "
            r"\frac{1}{1-a} = {} & 1 + \frac{1}{16}\frac{Bc}{R}\frac{1}{\pi} \\ "
            r"& \times \int_0^{2\pi} \left\{y + 2\sin\varphi + \frac{1}{y}\right\} \\ "
            r"& \times C_{l,\alpha}\cos^2\varphi\,\mathrm{d}\varphi "
            r"\end{aligned}",
            kernel=_reduced_induction_integral)
def reduced_induction_integral(y, solidity, cl_alpha_per_rad, n_azimuth=64):
    r"""1/(1−a) in the form (3.168), by quadrature.

    Parameters and return as in :func:`small_angle_induction_integral`.
    """
    y, sigma, cla, phi = _inputs(y, solidity, cl_alpha_per_rad, n_azimuth)
    return _ret(_reduced_induction_integral(y, sigma, cla, phi))


@implements("3.169", "Single stream tube induction after the integration (and for y >> 1)",
            r"\begin{aligned} "
            r"\frac{1}{1-a} &= 1 + \frac{1}{16}\frac{Bc}{R}C_{l,\alpha}\left(y + "
            r"\frac{1}{y}\right) \\ "
            r"&\approx 1 + \frac{1}{16}\frac{Bc}{R}C_{l,\alpha}\,y "
            r"\end{aligned}",
            kernel=_induction_closed_form)
def induction_closed_form(y, solidity, cl_alpha_per_rad, high_tsr=False):
    r"""1/(1−a) after integrating (3.168), Eq. (3.169).

    Parameters
    ----------
    y : array_like
        λ/(1−a) [-], > 0.
    solidity : array_like
        σ = Bc/R [-], > 0.
    cl_alpha_per_rad : array_like
        C_l,α [1/rad], > 0.
    high_tsr : bool, default False
        False: the first (exact) form with y + 1/y; True: the approximate form with y alone.

    Returns
    -------
    numpy.ndarray or float
        1/(1−a) [-].
    """
    y = check_positive("y", y)
    sigma = check_positive("solidity", solidity)
    cla = check_positive("cl_alpha_per_rad", cl_alpha_per_rad)
    return _ret(_induction_closed_form(y, sigma, cla, bool(high_tsr)))


def _warn_if_heavily_loaded(a, where):
    if np.any(np.asarray(a) >= 0.5):
        warnings.warn(f"{where}: the closed-form induction factor reaches a >= 1/2, where "
                      "momentum theory (and so this approximation) does not hold",
                      UserWarning, stacklevel=3)


@implements("3.170", "High tip speed ratio induction factor of the single stream tube",
            r"a \approx \frac{1}{16}\frac{Bc}{R}C_{l,\alpha}\,\lambda",
            kernel=_high_tsr_induction)
def high_tsr_induction(tsr, solidity, cl_alpha_per_rad):
    r"""Closed-form induction factor at high λ, Eq. (3.170).

    It follows *exactly* from the approximate form of (3.169) with y = λ/(1−a): then
    a/(1−a) = σC_l,αλ/(16(1−a)).  All its error comes from the approximations before it.

    Parameters
    ----------
    tsr : array_like
        λ [-], > 0.
    solidity : array_like
        σ = Bc/R [-], > 0.
    cl_alpha_per_rad : array_like
        C_l,α [1/rad], > 0.

    Returns
    -------
    numpy.ndarray or float
        a [-].

    Warns
    -----
    UserWarning
        Where a ≥ 1/2 (λ ≥ 8/(σC_l,α)): momentum theory does not hold there.
    """
    lam = check_positive("tsr", tsr)
    sigma = check_positive("solidity", solidity)
    cla = check_positive("cl_alpha_per_rad", cl_alpha_per_rad)
    a = _high_tsr_induction(lam, sigma, cla)
    _warn_if_heavily_loaded(a, "high_tsr_induction")
    return _ret(a)


@implements("3.172", "Single stream tube power coefficient with linear lift, constant drag and "
            "small angles (corrected: 1/4, not 1/(4π))",
            r"\begin{aligned} "
            r"C_P = {} & \frac{1}{4}\frac{Bc}{R}\frac{C_{l,\alpha}}{\lambda}(1-a)^4(y^2+1) "
            r"\\ "
            r"& - \frac{1}{2}\frac{Bc}{R}C_{d,0}\,\lambda(1-a)^2(y^2+1) "
            r"\end{aligned}",
            kernel=_small_angle_power_coefficient)
def small_angle_power_coefficient(tsr, a, solidity, cl_alpha_per_rad, cd0):
    r"""Power coefficient from (3.164) with (3.165), (3.171) and small angles, Eq. (3.172) corrected.

    The print has 1/(4π) in the first term; the integral of cos²φ over the revolution is π,
    which cancels the π of (3.164), and (3.173) follows only with 1/4 (see
    ``wecode.vawt.errata``).

    Parameters
    ----------
    tsr : array_like
        λ [-], > 0.
    a : array_like
        Induction factor [-], < 1.
    solidity : array_like
        σ = Bc/R [-], > 0.
    cl_alpha_per_rad : array_like
        C_l,α [1/rad], > 0.
    cd0 : array_like
        C_d,0 [-], ≥ 0.

    Returns
    -------
    numpy.ndarray or float
        C_P [-].
    """
    lam = check_positive("tsr", tsr)
    a = check_range("a", a, -np.inf, 1.0, high_inclusive=False)
    sigma = check_positive("solidity", solidity)
    cla = check_positive("cl_alpha_per_rad", cl_alpha_per_rad)
    cd0 = check_nonnegative("cd0", cd0)
    return _ret(_small_angle_power_coefficient(lam, a, sigma, cla, cd0))


@implements("3.173", "High tip speed ratio power coefficient of the single stream tube",
            r"C_P \approx 4a(1-a)^2 - \frac{1}{2}\frac{Bc}{R}C_{d,0}\lambda^3",
            kernel=_high_tsr_power_coefficient)
def high_tsr_power_coefficient(tsr, a, solidity, cd0):
    r"""Closed-form power coefficient at high λ, Eq. (3.173).

    with a from (3.170) for the rotor in question.  The first term is the actuator disc's
    power coefficient; the second the profile-drag loss, growing with λ³.

    The arguments are in the order (tsr, a) of every VAWT function.

    Parameters
    ----------
    tsr : array_like
        λ [-], > 0.
    a : array_like
        Induction factor [-], (3.170).
    solidity : array_like
        σ = Bc/R [-], > 0.
    cd0 : array_like
        C_d,0 [-], ≥ 0.

    Returns
    -------
    numpy.ndarray or float
        C_P [-].
    """
    lam = check_positive("tsr", tsr)
    a = check_range("a", a, -np.inf, 1.0)
    sigma = check_positive("solidity", solidity)
    cd0 = check_nonnegative("cd0", cd0)
    _warn_if_heavily_loaded(a, "high_tsr_power_coefficient")
    return _ret(_high_tsr_power_coefficient(lam, a, sigma, cd0))


@dataclasses.dataclass(frozen=True)
class ClosedFormOptimum:
    """Best operating point of the closed forms (3.170) and (3.173)."""

    tsr: float  #: optimum tip speed ratio λ_opt [-]
    a: float    #: induction factor there [-] (1/3 without drag)
    cp: float   #: C_P,max [-] (16/27 without drag)


@implements("3.174", "Maximum power coefficient of the closed form (Betz limit without drag)",
            r"C_{P,\max} = \frac{16}{27} = 0.5926 \quad (C_{d,0} = 0,\ a = 1/3)",
            kernel=_closed_form_optimum)
def closed_form_optimum(solidity, cl_alpha_per_rad, cd0=0.0):
    r"""Optimum of (3.173) with a from (3.170); without drag, Eq. (3.174).

    With k = σC_l,α/16, a = kλ and :math:`C_P(\lambda) = 4k\lambda(1-k\lambda)^2 -
    \tfrac12\sigma C_{d,0}\lambda^3`; dC_P/dλ = 0 gives, with
    :math:`c = \tfrac32\sigma C_{d,0}/k^2`,

    .. math:: (12 - c/k)\,a^2 - 16a + 4 = 0 ,

    whose root in (0, 1/3], :math:`a = 8/(16 + \sqrt{64 + 16c/k})`, is the optimum induction.  With C_d,0 = 0 it is a = 1/3 and
    C_P,max = 16/27, Eq. (3.174): the Betz limit, at λ_opt = 16/(3σC_l,α).

    Parameters
    ----------
    solidity : float
        σ = Bc/R [-], > 0.
    cl_alpha_per_rad : float
        C_l,α [1/rad], > 0.
    cd0 : float, default 0
        C_d,0 [-], ≥ 0.

    Returns
    -------
    ClosedFormOptimum
    """
    sigma = float(check_positive("solidity", solidity))
    cla = float(check_positive("cl_alpha_per_rad", cl_alpha_per_rad))
    cd0 = float(check_nonnegative("cd0", cd0))
    lam, a, cp = _closed_form_optimum(sigma, cla, cd0)
    return ClosedFormOptimum(float(lam), float(a), float(cp))


@dataclasses.dataclass(frozen=True)
class ClosedFormPerformance:
    """Closed-form performance of a rotor with a symmetric airfoil: (3.170) and (3.173)."""

    tsr: np.ndarray      #: λ [-]
    a: np.ndarray        #: induction factor (3.170) [-]
    cp: np.ndarray       #: power coefficient (3.173) [-]
    cl_alpha_per_rad: float  #: lift slope used [1/rad]
    cd0: float           #: drag coefficient used [-]


def closed_form_performance(tsr, solidity, airfoil):
    r"""a from (3.170) and C_P from (3.173) for a symmetric airfoil.

    The lift slope and the drag are taken from the airfoil near α = 0 with
    :func:`~wecode.vawt.linearize_airfoil` (from its parameters for a ``wecode.LinearAirfoil``,
    which must have C_l,0 = 0), which raises ``ValueError`` for an airfoil that is not
    symmetric.

    Parameters
    ----------
    tsr : array_like
        λ [-], > 0.
    solidity : float
        σ = Bc/R [-], > 0.
    airfoil : object with ``cl(alpha_deg)``, ``cd(alpha_deg)``
        Symmetric: e.g. :class:`~wecode.vawt.SymmetricLinearAirfoil`, a ``wecode.LinearAirfoil``
        with C_l,0 = 0 and C_d,α1 = 0, or a symmetric ``wecode.Airfoil`` table.

    Returns
    -------
    ClosedFormPerformance

    Raises
    ------
    ValueError
        If the airfoil is not symmetric (e.g. S809, or a cambered ``LinearAirfoil``).

    Warns
    -----
    UserWarning
        Where a ≥ 1/2; where the airfoil's lift departs from the linear C_l,α α by more than
        ``LINEAR_LIFT_TOLERANCE`` of C_l,α α_max over the angles the blade sees,
        :math:`|\alpha| \le \alpha_{\max} = \sin^{-1}\{(1-a)/\lambda\}` (stall: only the
        approximation is at stake, the numbers are still returned); and for a ``LinearAirfoil``
        with quadratic drag (C_d,0 is used).
    """
    lam = check_positive("tsr", tsr)
    sigma = check_positive("solidity", solidity)
    if sigma.ndim:
        raise ValueError("solidity must be a scalar (one rotor per call)")
    sigma = float(sigma)
    cla, cd0 = linearize_airfoil(airfoil)
    a = _high_tsr_induction(lam, sigma, cla)
    cp = _high_tsr_power_coefficient(lam, a, sigma, cd0)
    _warn_if_heavily_loaded(a, "closed_form_performance")
    _warn_if_lift_not_linear(airfoil, cla, lam, np.asarray(a))
    return ClosedFormPerformance(lam, np.asarray(a), np.asarray(cp), cla, cd0)


#: Largest departure of the airfoil's C_l from C_l,α α, as a fraction of C_l,α α_max, that
#: :func:`closed_form_performance` accepts without a warning.
LINEAR_LIFT_TOLERANCE = 0.1


def _warn_if_lift_not_linear(airfoil, cla, lam, a):
    """Warn where the airfoil is not linear over the angles of attack the blade sees."""
    lam, a = np.broadcast_arrays(np.atleast_1d(lam), np.atleast_1d(a))
    ok = a < 0.5   # beyond, the heavy-loading warning has been given
    if not ok.any():
        return
    alpha_max = _common.largest_angle_of_attack(lam[ok], a[ok])
    frac = np.linspace(-1.0, 1.0, 33)
    alpha = alpha_max[:, None] * frac
    cl = np.asarray(airfoil.cl(np.degrees(alpha).ravel()), float).reshape(alpha.shape)
    dev = np.max(np.abs(cl - _kernels.symmetric_lift(alpha, cla)), axis=1) / (cla * alpha_max)
    bad = lam[ok][~(dev <= LINEAR_LIFT_TOLERANCE)]
    if bad.size:
        listed = ", ".join(f"{x:.3g}" for x in bad[:8]) + (", ..." if bad.size > 8 else "")
        warnings.warn(
            "closed_form_performance: the airfoil's lift is not linear over the angles of attack "
            f"the blade sees (up to sin^-1((1-a)/lambda)) at tsr = {listed} (stall?); the closed "
            "forms assume C_l = C_l,alpha alpha (3.165) and are only a rough estimate there",
            UserWarning, stacklevel=3)
