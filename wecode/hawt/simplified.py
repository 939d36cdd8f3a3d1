"""Section 3.11: the simplified rotor performance method (Manwell 1990), (3.139)-(3.144).

With a linear lift curve (3.137) and small angles of attack, the Method 1 condition (3.117)
with φ = α + θ_p becomes a quadratic in α, solved in closed form (3.139); only the tip loss
factor needs iterating.  The derivation is in :func:`wecode.derivations.simplified_method`.

Angles: the closed form works in **radians** (C_l,α per radian); the public functions take and
return degrees where noted.

References
----------
Manwell, J. F., McGowan, J. G., Rogers, A. L. (2009) *Wind Energy Explained*, 2nd ed., Wiley,
Section 3.11.  Manwell, J. F. (1990) A simplified method for predicting the performance of a
horizontal axis wind turbine rotor. Proc. AWEA Conference 1990.
"""
from __future__ import annotations

import numpy as np

from .._registry import implements
from .._validation import as_float_array, check_positive
from .airfoil import LinearAirfoil
from ._element_kernels import _axial_induction
from .elements import tip_loss_factor

#: Where the simplified method is used (Section 3.11's two conditions, made numbers): the
#: angle of attack within ±20° (small angles: there sin α/α = 0.980 and cos α = 0.940, and on
#: the WF-1 rotor α departs from Method 1 by 0.8° at 18.6° but by 2.2° at 27°; and a lift
#: line is linear only below stall, which no section delays much beyond 20°), the angular
#: induction |a′| ≤ 1 (wake rotation at most the blade speed: beyond it (3.117)'s momentum
#: balance is far outside the lightly loaded range the closed form is built on) and the
#: relative wind in the windmill state, 0 < φ < 90°.  An element outside them is flagged.
SIMPLIFIED_BOUNDS = {"alpha_deg": 20.0, "a_prime": 1.0, "phi_deg": (0.0, 90.0)}


def simplified_outside_bounds(alpha_deg, a_prime, phi_deg):
    """True where an element's simplified solution is outside :data:`SIMPLIFIED_BOUNDS`
    (NaN counts as outside)."""
    b = SIMPLIFIED_BOUNDS
    with np.errstate(invalid="ignore"):
        inside = ((np.abs(alpha_deg) <= b["alpha_deg"]) & (np.abs(a_prime) <= b["a_prime"])
                  & (phi_deg > b["phi_deg"][0]) & (phi_deg < b["phi_deg"][1]))
    return ~inside


__all__ = ["small_angle_d1", "small_angle_d2", "simplified_q1", "simplified_q2",
           "simplified_q3", "simplified_angle_of_attack", "simplified_required_lift_coefficient",
           "simplified_element"]


@implements("3.143", "Small-angle coefficient d1", r"d_1 = \cos\theta_p - \lambda_r\sin\theta_p")
def small_angle_d1(section_pitch_rad, local_tsr):
    r""":math:`d_1 = \cos\theta_p - \lambda_r\sin\theta_p`, Eq. (3.143) (θ_p in rad)."""
    tp = as_float_array("section_pitch_rad", section_pitch_rad)
    return np.cos(tp) - as_float_array("local_tsr", local_tsr) * np.sin(tp)


@implements("3.144", "Small-angle coefficient d2", r"d_2 = \sin\theta_p + \lambda_r\cos\theta_p")
def small_angle_d2(section_pitch_rad, local_tsr):
    r""":math:`d_2 = \sin\theta_p + \lambda_r\cos\theta_p`, Eq. (3.144) (θ_p in rad)."""
    tp = as_float_array("section_pitch_rad", section_pitch_rad)
    return np.sin(tp) + as_float_array("local_tsr", local_tsr) * np.cos(tp)


@implements("3.140", "Coefficient q1 of the angle-of-attack quadratic",
            r"q_1 = C_{l,0}\,d_2 - \frac{4F}{\sigma'}\,d_1\sin\theta_p")
def simplified_q1(cl0, d1, d2, section_pitch_rad, solidity, tip_loss=1.0):
    r""":math:`q_1 = C_{l,0}d_2 - (4F/\sigma')d_1\sin\theta_p`, Eq. (3.140)."""
    return cl0 * d2 - 4.0 * tip_loss / solidity * d1 * np.sin(section_pitch_rad)


@implements("3.141", "Coefficient q2 of the angle-of-attack quadratic",
            r"\begin{aligned} "
            r"q_2 = {} & C_{l,\alpha}\,d_2 + d_1\,C_{l,0} \\ "
            r"& - \frac{4F}{\sigma'}\,(d_1\cos\theta_p - d_2\sin\theta_p) "
            r"\end{aligned}")
def simplified_q2(cl0, cl_alpha_rad, d1, d2, section_pitch_rad, solidity, tip_loss=1.0):
    r""":math:`q_2 = C_{l,\alpha}d_2 + d_1C_{l,0} - (4F/\sigma')(d_1\cos\theta_p - d_2\sin
    \theta_p)`, Eq. (3.141); C_l,α per radian."""
    tp = section_pitch_rad
    return (cl_alpha_rad * d2 + d1 * cl0
            - 4.0 * tip_loss / solidity * (d1 * np.cos(tp) - d2 * np.sin(tp)))


@implements("3.142", "Coefficient q3 of the angle-of-attack quadratic",
            r"q_3 = C_{l,\alpha}\,d_1 + \frac{4F}{\sigma'}\,d_2\cos\theta_p")
def simplified_q3(cl_alpha_rad, d1, d2, section_pitch_rad, solidity, tip_loss=1.0):
    r""":math:`q_3 = C_{l,\alpha}d_1 + (4F/\sigma')d_2\cos\theta_p`, Eq. (3.142)."""
    return cl_alpha_rad * d1 + 4.0 * tip_loss / solidity * d2 * np.cos(section_pitch_rad)


@implements("3.139", "Angle of attack in closed form (simplified method)",
            r"\alpha = \frac{-q_2 \pm \sqrt{q_2^2 - 4q_1q_3}}{2q_3}")
def simplified_angle_of_attack(q1, q2, q3, root="right"):
    r"""Angle of attack from the quadratic :math:`q_3\alpha^2 + q_2\alpha + q_1 = 0`, Eq. (3.139).

    Parameters
    ----------
    q1, q2, q3 : array_like
        Coefficients (3.140)-(3.142).
    root : {"right", "left", "both"}
        "right" (default): the larger root, the right-hand intersection of Figure 3.32, which
        gives a < 1/2; "left": the smaller one; "both": a tuple (left, right).

    Returns
    -------
    numpy.ndarray
        α [rad]; NaN where the discriminant is negative (no intersection, e.g. stall-free
        line above the required curve) — callers flag it.
    """
    q1, q2, q3 = (as_float_array(n, v) for n, v in (("q1", q1), ("q2", q2), ("q3", q3)))
    disc = q2 * q2 - 4.0 * q1 * q3
    with np.errstate(invalid="ignore", divide="ignore"):
        sq = np.sqrt(np.where(disc >= 0, disc, np.nan))
        r_plus = (-q2 + sq) / (2.0 * q3)
        r_minus = (-q2 - sq) / (2.0 * q3)
    lo, hi = np.fmin(r_plus, r_minus), np.fmax(r_plus, r_minus)
    lo = np.where(np.isnan(sq), np.nan, lo)
    hi = np.where(np.isnan(sq), np.nan, hi)
    if root == "right":
        return hi
    if root == "left":
        return lo
    if root == "both":
        return lo, hi
    raise ValueError("root must be 'right', 'left' or 'both'")


def simplified_required_lift_coefficient(alpha_deg, local_tsr, solidity, section_pitch_deg,
                                         tip_loss=1.0):
    r"""Small-angle form of (3.117) (the "simplified" curve of Figure 3.32).

    With :math:`\sin\varphi \approx \sin\theta_p + \alpha\cos\theta_p` and
    :math:`\cos\varphi \approx \cos\theta_p - \alpha\sin\theta_p`,

    .. math:: C_l \approx \frac{4F}{\sigma'}\,\frac{(\sin\theta_p + \alpha\cos\theta_p)
              (d_1 - \alpha d_2)}{d_2 + \alpha d_1}

    (α in rad inside; ``alpha_deg`` in degrees).
    """
    al = np.radians(as_float_array("alpha_deg", alpha_deg))
    tp = np.radians(as_float_array("section_pitch_deg", section_pitch_deg))
    d1 = small_angle_d1(tp, local_tsr)
    d2 = small_angle_d2(tp, local_tsr)
    return 4.0 * tip_loss / solidity * (np.sin(tp) + al * np.cos(tp)) * (d1 - al * d2) / \
        (d2 + al * d1)


def simplified_element(airfoil: LinearAirfoil, local_tsr, solidity, section_pitch_deg,
                       blades=3, r_over_R=None, tip_loss=True, max_iter=50, tol=1e-12):
    """Solve blade elements by the simplified method, F iterated (Section 3.11).

    Parameters
    ----------
    airfoil : LinearAirfoil
        Linear lift, quadratic drag airfoil (coefficients per degree).
    local_tsr : array_like
        λ_r [-], > 0.
    solidity : array_like
        σ' [-], > 0.
    section_pitch_deg : array_like
        θ_p = θ_T + θ_p,0 [deg].
    blades : float
        B (for the tip loss factor).
    r_over_R : array_like, optional
        r/R (needed when ``tip_loss``).
    tip_loss : bool
        Iterate F from (3.120) with φ = α + θ_p; F = 1 otherwise.

    Returns
    -------
    dict
        ``alpha_deg``, ``phi_deg``, ``cl``, ``cd`` (3.137)-(3.138), ``F``, ``a`` (final a of
        Method 1 with F), ``converged`` (bool array: real root and F iteration converged;
        where there is no real root α is set to 0 and flagged).
    """
    if not isinstance(airfoil, LinearAirfoil):
        raise ValueError("airfoil must be a LinearAirfoil for the simplified method")
    lr = check_positive("local_tsr", local_tsr)
    sig = check_positive("solidity", solidity)
    tp = np.radians(as_float_array("section_pitch_deg", section_pitch_deg))
    lr, sig, tp = np.broadcast_arrays(lr, sig, tp)
    if tip_loss and r_over_R is None:
        raise ValueError("r_over_R is needed with tip_loss=True")
    d1 = small_angle_d1(tp, lr)
    d2 = small_angle_d2(tp, lr)
    cl0 = airfoil.cl0
    cla = airfoil.cl_alpha_per_rad
    F = np.ones(lr.shape)
    alpha = np.zeros(lr.shape)
    conv = np.zeros(lr.shape, bool)
    for _ in range(max_iter):
        q1 = simplified_q1(cl0, d1, d2, tp, sig, F)
        q2 = simplified_q2(cl0, cla, d1, d2, tp, sig, F)
        q3 = simplified_q3(cla, d1, d2, tp, sig, F)
        alpha_new = simplified_angle_of_attack(q1, q2, q3)
        if not tip_loss:
            alpha = alpha_new
            conv = np.isfinite(alpha)
            break
        phi = alpha_new + tp
        F_new = tip_loss_factor(blades, r_over_R, np.where(np.isfinite(phi), phi, 0.1))
        step = np.abs(np.where(np.isfinite(alpha_new), alpha_new - alpha, 0.0))
        alpha, F = alpha_new, F_new
        conv = np.isfinite(alpha) & (step < tol)
        if conv[np.isfinite(alpha)].all():
            break
    found = np.isfinite(alpha)
    conv &= found
    alpha = np.where(found, alpha, 0.0)   # no real root: flagged, value only a placeholder
    alpha_deg = np.degrees(alpha)
    cl = airfoil.cl(alpha_deg)
    cd = airfoil.cd(alpha_deg)
    phi = alpha + tp
    a = _axial_induction(np.sin(phi), np.cos(phi), sig, cl, F)   # (3.131) with F
    return dict(alpha_deg=alpha_deg, phi_deg=np.degrees(phi), cl=cl, cd=cd, F=F, a=a,
                converged=conv)


def simplified_rotor_solution(rotor, lam, pitch, tip_loss):
    """φ [rad] and converged flags of every element of ``rotor`` by the simplified method.

    ``lam`` and ``pitch`` are flat arrays of operating points; the result has shape
    (n_operating_points, n_elements).  Elements without a real root keep the φ of zero
    induction and are flagged.
    """
    lr = lam[:, None] * rotor.r_over_R[None, :]
    tp = rotor.twist_deg[None, :] + pitch[:, None]
    sig = np.broadcast_to(rotor.solidity[None, :], lr.shape)
    x = np.broadcast_to(rotor.r_over_R[None, :], lr.shape)
    phi = np.empty(lr.shape)
    conv = np.empty(lr.shape, bool)
    for foil, idx in rotor.airfoils.linear_groups():
        res = simplified_element(foil, lr[:, idx], sig[:, idx], tp[:, idx], rotor.blades,
                                 x[:, idx], tip_loss)
        ok = res["converged"]
        p = np.radians(res["phi_deg"])
        phi[:, idx] = np.where(ok, p, np.arctan2(1.0, lr[:, idx]))
        conv[:, idx] = ok
    return phi, conv
