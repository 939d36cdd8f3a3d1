"""Section 3.12: effect of drag and blade number on optimum performance.

The maximum power coefficient of an optimum rotor with a finite number of blades and airfoil
drag (Wilson, Lissaman and Walker 1976), Eq. (3.145), and the reference it is measured against,
the ideal rotor with wake rotation (infinite blades, no drag; Glauert, Section 3.3 of the book).

References
----------
Manwell, J. F., McGowan, J. G., Rogers, A. L. (2009) *Wind Energy Explained: Theory, Design
and Application*, 2nd ed., Wiley, Sections 3.5 and 3.12.

Wilson, R. E., Lissaman, P. B. S., Walker, S. N. (1976) *Aerodynamic Performance of Wind
Turbines*. Energy Research and Development Administration, ERDA/NSF/04014-76/1.
"""
from __future__ import annotations

import warnings

import numpy as np
from .._registry import implements
from ..constants import BETZ_LIMIT
from .._validation import check_positive, check_range, check_whole_numbers, scalar_or_array

__all__ = ["wilson_max_power_coefficient", "ideal_max_power_coefficient",
           "ideal_rotor_induction", "WILSON_VALIDITY", "BETZ_LIMIT"]


#: Stated validity of the fit (3.145): accurate to 0.5 % inside these ranges.
WILSON_VALIDITY = {"tsr": (4.0, 20.0), "lift_to_drag": (25.0, np.inf), "blades": (1.0, 3.0)}


@implements("3.145", "Maximum power coefficient of an optimum rotor with B blades and drag "
            "(Wilson, Lissaman and Walker)",
            r"\begin{aligned} "
            r"C_{P,\max} = {} & \frac{16}{27}\,\lambda\left[\lambda + \frac{1.32 + "
            r"\left(\frac{\lambda-8}{20}\right)^2}{B^{2/3}}\right]^{-1} \\ "
            r"& - \frac{0.57\,\lambda^2}{\frac{C_l}{C_d}\left(\lambda + "
            r"\frac{1}{2B}\right)} "
            r"\end{aligned}")
def wilson_max_power_coefficient(tsr, blades, lift_to_drag=np.inf):
    r"""Maximum achievable power coefficient with finite blade number and drag, Eq. (3.145).

    Parameters
    ----------
    tsr : array_like
        Tip speed ratio λ = ΩR/U [-], > 0.
    blades : array_like
        Number of blades B [-], ≥ 1.
    lift_to_drag : array_like, default ``np.inf``
        Airfoil lift-to-drag ratio C_l/C_d at the design point [-], > 0; ``np.inf`` for no drag.

    Returns
    -------
    numpy.ndarray or float
        C_P,max [-], broadcast over the inputs.

    Warns
    -----
    UserWarning
        Outside the fit's stated range (4 ≤ λ ≤ 20, 25 ≤ C_l/C_d ≤ ∞, B = 1-3), where the
        authors do not claim their 0.5 % accuracy.  The value is still returned.

    Notes
    -----
    A curve fit by Wilson, Lissaman and Walker (1976) to optimum-rotor calculations with Prandtl
    tip loss and drag.  As B → ∞ and C_l/C_d → ∞ it tends to the Betz limit 16/27 for every λ;
    the wake-rotation loss of the ideal rotor (:func:`ideal_max_power_coefficient`) is not in it.

    References
    ----------
    Manwell et al. (2009), Eq. (3.145); Wilson, Lissaman and Walker (1976).
    """
    lam = check_positive("tsr", tsr)
    b = check_whole_numbers("blades", blades, 1.0)
    ld = check_positive("lift_to_drag", lift_to_drag, allow_inf=True)
    outside = []
    lo, hi = WILSON_VALIDITY["tsr"]
    if np.any((lam < lo) | (lam > hi)):
        outside.append(f"tsr in [{lo:g}, {hi:g}]")
    if np.any(ld < WILSON_VALIDITY["lift_to_drag"][0]):
        outside.append("lift_to_drag >= 25")
    if np.any(b > WILSON_VALIDITY["blades"][1]):
        outside.append("blades in 1-3")
    if outside:
        warnings.warn("wilson_max_power_coefficient: outside the fit's stated range ("
                      + ", ".join(outside) + "); accuracy is not claimed there",
                      UserWarning, stacklevel=2)
    wake_and_tip = lam / (lam + (1.32 + ((lam - 8.0) / 20.0) ** 2) / b ** (2.0 / 3.0))
    drag = 0.57 * lam**2 / (ld * (lam + 1.0 / (2.0 * b)))
    result = BETZ_LIMIT * wake_and_tip - drag
    return scalar_or_array(result)


def ideal_rotor_induction(local_tsr):
    r"""Axial induction of the ideal rotor with wake rotation at local speed ratio λ_r.

    The root in [1/4, 1/3) of :math:`\lambda_r^2 = (1-a)(4a-1)^2/(1-3a)` (Section 3.3 of the
    book) in closed form: with the relative wind angle of the optimum rotor,
    Eq. (3.111), :math:`\varphi = \tfrac23\tan^{-1}(1/\lambda_r)`,

    .. math:: a = \frac{\cos\varphi}{1 + 2\cos\varphi},

    which runs from 1/4 at λ_r = 0 (φ = π/3) to 1/3 as λ_r → ∞ (φ → 0).  The tests check it
    against a bisection of the cubic.

    Parameters
    ----------
    local_tsr : array_like
        Local speed ratio λ_r = Ωr/U [-], ≥ 0.

    Returns
    -------
    numpy.ndarray
        a [-], same shape as ``local_tsr``.
    """
    lr = check_range("local_tsr", local_tsr, 0.0)
    cos_phi = np.cos(2.0 / 3.0 * np.arctan2(1.0, lr))
    return cos_phi / (1.0 + 2.0 * cos_phi)


def ideal_max_power_coefficient(tsr):
    r"""Maximum power coefficient of the ideal rotor with wake rotation (infinite blades).

    With the optimum induction of Glauert's analysis (Manwell et al., Section 3.3),
    :math:`a' = (1-3a)/(4a-1)` and :math:`\lambda_r^2 = (1-a)(4a-1)^2/(1-3a)`, the power
    coefficient :math:`C_P = (8/\lambda^2)\int_0^\lambda a'(1-a)\lambda_r^3\,d\lambda_r`
    becomes

    .. math::

        C_{P,\max} = \frac{8}{\lambda^2}\int_0^{\lambda} (1-a)^2(4a-1)\,\lambda_r
        \,\mathrm{d}\lambda_r ,

    whose integrand is smooth in λ_r.  It is evaluated with 64-point Gauss-Legendre quadrature
    for all tip speed ratios at once.  (The book's equivalent form, an integral over a from 1/4
    to the tip's a₂, has an integrable but steep integrand near a = 1/3; the tests use it as
    the independent check.)

    Parameters
    ----------
    tsr : array_like
        Tip speed ratio λ [-], > 0.

    Returns
    -------
    numpy.ndarray or float
        C_P,max [-]; tends to 16/27 as λ → ∞ and to 0 as λ → 0.
    """
    lam = check_positive("tsr", tsr)
    nodes, weights = np.polynomial.legendre.leggauss(64)
    half = 0.5 * lam[..., None]
    lr = half * (nodes + 1.0)
    a = ideal_rotor_induction(lr)
    integral = np.sum(weights * (1.0 - a) ** 2 * (4.0 * a - 1.0) * lr, axis=-1) * half[..., 0]
    result = 8.0 / lam**2 * integral
    return scalar_or_array(result)
