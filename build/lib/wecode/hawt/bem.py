"""Section 3.10.1.3: rotor performance by blade element momentum theory, (3.117)-(3.136).

Element relations of the book (Methods 1 and 2, the Prandtl tip loss factor, the local thrust
coefficient with the high-induction branch, the power coefficient sum) as small vectorised
functions, and :class:`Rotor`, which solves every element at every operating point at once.

The production solver (``method=2``) solves one residual in the angle of the relative wind φ
for every element, the way CCBlade does (Ning 2014): for a trial φ the angle of attack, the
airfoil coefficients, the tip loss factor and the induction factors follow from the book's
Method 2 update formulas (3.128)-(3.133), and

.. math::

    R(\\varphi) = \\frac{\\sin\\varphi}{1-a(\\varphi)}
                 - \\frac{\\cos\\varphi}{\\lambda_r\\,(1 + a'(\\varphi))}

is zero exactly when (3.127) holds, i.e. at a fixed point of the book's iteration.  With
:math:`a = k/(1+k)`, :math:`k = \\sigma' C_l\\cos\\varphi/(4F\\sin^2\\varphi)` and
:math:`1/(1+a') = 1 - \\sigma' C_l/(4F\\cos\\varphi)` the residual is written without any
division by :math:`1-a` or :math:`\\cos\\varphi`, so it is finite on all of (0, π/2].

R can have more than one root.  As φ → 0 the pure momentum relation (3.131) drives a → 1 and
R → +∞, so below the physical root R turns negative and comes back: a second, spurious root
with a close to 1 (the turbulent-wake state that momentum theory cannot describe).  A naive
solver that brackets from small φ finds it.  The solver scans a grid of φ over (0, π/2] for
every element (one pass gives the residuals of the momentum branch and of the high-thrust
branch), tries the sign changes from the **largest φ** down (the root of least induction; at
φ = π/2, a = 0 and R = 1 > 0), refines each by a safeguarded regula falsi (Illinois), and
accepts it only if the residual is zero to tolerance there (a sign change at a jump is not a
root) and the branch's condition holds.  Of the two branches the solution of larger φ is
taken.  Elements with no windmill solution are tried in the propeller brake range
(−π/4, 0) and then in (π/2, π); elements with no root at all are flagged in ``converged``.

The high-thrust relation is Buhl's (2005) form of (3.132) by default (identical at F = 1, and
continuous with momentum theory for every F); ``high_induction="book"`` uses (3.132) as
printed, whose branches do not meet for F < 0.96 (see the errata).

References
----------
Manwell, J. F., McGowan, J. G., Rogers, A. L. (2009) *Wind Energy Explained*, 2nd ed., Wiley,
Section 3.10.1.3.

Ning, S. A. (2014) A simple solution method for the blade element momentum equations with
guaranteed convergence. *Wind Energy* 17, 1327-1345.
"""
from __future__ import annotations

import dataclasses
from typing import Sequence

import numpy as np

from .._registry import implements
from .._roots import illinois as _illinois
from .._validation import as_float_array, check_positive, check_range, scalar_or_array

__all__ = ["local_solidity", "required_lift_coefficient", "relative_wind_angle",
           "tip_loss_factor", "axial_induction_final", "initial_axial_induction",
           "initial_angular_induction", "relative_wind_angle_from_induction", "angle_of_attack",
           "local_thrust_coefficient", "axial_induction", "axial_induction_high_thrust",
           "angular_induction", "power_coefficient", "equal_element_local_speed_ratio_step",
           "power_coefficient_equal_elements", "Rotor", "BEMSolution", "HIGH_THRUST_SWITCH",
           "method1_graphical_solution"]

#: Local thrust coefficient above which (3.132) replaces (3.131).
HIGH_THRUST_SWITCH = 0.96
_SWITCH_TOL = 1e-2


# ------------------------------------------------------------------ element equations

@implements("3.118", "Local solidity", r"\sigma'_i = \frac{B c_i}{2\pi r_i}")
def local_solidity(blades, chord, r):
    r"""Local solidity :math:`\sigma' = Bc/(2\pi r)`, Eq. (3.118).

    Parameters
    ----------
    blades : float
        Number of blades B, ≥ 1.
    chord : array_like
        Chord c [m], > 0.
    r : array_like
        Radius r [m], > 0.
    """
    b = check_range("blades", blades, 1.0)
    c = check_positive("chord", chord)
    rr = check_positive("r", r)
    return b * c / (2.0 * np.pi * rr)


@implements("3.117", "Lift coefficient required by momentum and blade element theory (Method 1)",
            r"C_{l,i} = 4F_i\,\frac{\sin\varphi_i(\cos\varphi_i - \lambda_{r,i}\sin\varphi_i)}"
            r"{\sigma'_i(\sin\varphi_i + \lambda_{r,i}\cos\varphi_i)}")
def required_lift_coefficient(phi, local_tsr, solidity, tip_loss=1.0):
    r"""Lift coefficient that satisfies momentum and blade element theory at φ, Eq. (3.117).

    .. math:: C_l = 4F\frac{\sin\varphi(\cos\varphi - \lambda_r\sin\varphi)}
              {\sigma'(\sin\varphi + \lambda_r\cos\varphi)}

    (drag neglected in the induction, as in the book).  Where it meets the airfoil's
    C_l(α) with φ = α + θ_T + θ_p,0 the element is solved (Method 1, Figure 3.30).

    Parameters
    ----------
    phi : array_like
        Angle of the relative wind φ [rad].
    local_tsr : array_like
        Local speed ratio λ_r [-].
    solidity : array_like
        Local solidity σ' [-], > 0.
    tip_loss : array_like, default 1
        Tip loss factor F [-].
    """
    ph = as_float_array("phi", phi)
    lr = as_float_array("local_tsr", local_tsr)
    s, c = np.sin(ph), np.cos(ph)
    return 4.0 * tip_loss * s * (c - lr * s) / (solidity * (s + lr * c))


@implements("3.119", "Relative wind angle from angle of attack, twist and tip pitch",
            r"\varphi_i = \alpha_i + \theta_{T,i} + \theta_{p,0}")
@implements("3.123", "Next estimate of the relative wind angle (Method 1)",
            r"\varphi_{i,j+1} = \theta_{p,i} + \alpha_{i,j}")
def relative_wind_angle(alpha_deg, twist_deg, pitch_deg=0.0):
    r"""Angle of the relative wind :math:`\varphi = \alpha + \theta_T + \theta_{p,0}` [deg].

    Eq. (3.119); with the section pitch :math:`\theta_{p,i} = \theta_{T,i} + \theta_{p,0}`
    it is also the update (3.123) of Method 1, :math:`\varphi_{j+1} = \theta_{p,i} + \alpha_j`.
    """
    return (as_float_array("alpha_deg", alpha_deg) + as_float_array("twist_deg", twist_deg)
            + as_float_array("pitch_deg", pitch_deg))


@implements("3.129", "Angle of attack from the relative wind angle and the section pitch",
            r"\alpha_{i,j} = \varphi_{i,j} - \theta_{p,i}")
def angle_of_attack(phi_deg, twist_deg, pitch_deg=0.0):
    r"""Angle of attack :math:`\alpha = \varphi - \theta_{p,i}` with
    :math:`\theta_{p,i} = \theta_{T,i} + \theta_{p,0}`, Eq. (3.129) [deg]."""
    return (as_float_array("phi_deg", phi_deg) - as_float_array("twist_deg", twist_deg)
            - as_float_array("pitch_deg", pitch_deg))


@implements("3.120", "Prandtl tip loss factor",
            r"F_i = \frac{2}{\pi}\cos^{-1}\left[\exp\left(-\frac{(B/2)\,[1 - r_i/R]}"
            r"{(r_i/R)\sin\varphi_i}\right)\right]")
@implements("3.122", "Tip loss factor for the next iteration (Method 1)",
            r"F_{i,j} = \frac{2}{\pi}\cos^{-1}\left[\exp\left(-\frac{(B/2)\,[1 - r_i/R]}"
            r"{(r_i/R)\sin\varphi_{i,j}}\right)\right]")
@implements("3.128", "Tip loss factor in the iteration of Method 2",
            r"F_{i,j} = \frac{2}{\pi}\cos^{-1}\left[\exp\left(-\frac{(B/2)\,[1 - r_i/R]}"
            r"{(r_i/R)\sin\varphi_{i,j}}\right)\right]")
def tip_loss_factor(blades, r_over_R, phi):
    r"""Prandtl tip loss factor, Eqs. (3.120), (3.122), (3.128).

    .. math:: F = \frac{2}{\pi}\cos^{-1}\left[\exp\left(-\frac{(B/2)(1 - r/R)}
              {(r/R)\sin\varphi}\right)\right]

    Parameters
    ----------
    blades : float
        Number of blades B, ≥ 1.
    r_over_R : array_like
        Non-dimensional radius r/R in (0, 1].
    phi : array_like
        Angle of the relative wind φ [rad].

    Returns
    -------
    numpy.ndarray
        F in [0, 1]: 0 at the tip (r = R), → 1 as sin φ → 0 inboard of the tip.
        |sin φ| is used so the factor is also defined for φ < 0.
    """
    b = check_range("blades", blades, 1.0)
    x = check_range("r_over_R", r_over_R, 0.0, 1.0, low_inclusive=False)
    return _tip_loss(b, x, as_float_array("phi", phi))


def _tip_loss(b, x, phi):
    """(3.120) without input checks (internal loops)."""
    s = np.abs(np.sin(phi))
    num = 0.5 * b * (1.0 - x)
    with np.errstate(divide="ignore", invalid="ignore"):
        f = np.where(num > 0, num / (x * s), 0.0)   # 0/0 at the tip -> 0 (F = 0)
    return 2.0 / np.pi * np.arccos(np.exp(-f))


@implements("3.125", "First estimate of the axial induction factor (Method 2)",
            r"a_{i,1} = \left[1 + \frac{4\sin^2\varphi_{i,1}}{\sigma'_i C_{l,\mathrm{design}}"
            r"\cos\varphi_{i,1}}\right]^{-1}")
def initial_axial_induction(phi, solidity, cl_design):
    r"""Starting value of a for Method 2 from the design condition, Eq. (3.125)."""
    ph = as_float_array("phi", phi)
    num = solidity * cl_design * np.cos(ph)
    return num / (num + 4.0 * np.sin(ph) ** 2)


@implements("3.126", "First estimate of the angular induction factor (Method 2)",
            r"a'_{i,1} = \frac{1 - 3a_{i,1}}{4a_{i,1} - 1}")
def initial_angular_induction(a):
    r"""Starting value of a' for Method 2, :math:`a' = (1-3a)/(4a-1)`, Eq. (3.126).

    The optimum-rotor relation of Section 3.5 (1/4 < a < 1/3 gives a' > 0)."""
    a = as_float_array("a", a)
    return (1.0 - 3.0 * a) / (4.0 * a - 1.0)


@implements("3.127", "Relative wind angle from the induction factors",
            r"\tan\varphi_{i,j} = \frac{1 - a_{i,j}}{(1 + a'_{i,j})\,\lambda_{r,i}}")
def relative_wind_angle_from_induction(a, a_prime, local_tsr):
    r"""Angle of the relative wind from the velocity triangle, Eq. (3.127) [rad].

    :math:`\tan\varphi = U(1-a)/(\Omega r(1+a')) = (1-a)/((1+a')\lambda_r)`; evaluated with
    ``arctan2`` so that the quadrant is right for any signs.
    """
    a = as_float_array("a", a)
    ap = as_float_array("a_prime", a_prime)
    lr = as_float_array("local_tsr", local_tsr)
    return np.arctan2(1.0 - a, (1.0 + ap) * lr)


@implements("3.130", "Local thrust coefficient",
            r"C_{T_r,i,j} = \frac{\sigma'_i (1-a_{i,j})^2 (C_{l,i,j}\cos\varphi_{i,j} + "
            r"C_{d,i,j}\sin\varphi_{i,j})}{\sin^2\varphi_{i,j}}")
def local_thrust_coefficient(solidity, a, phi, cl, cd):
    r"""Local thrust coefficient from blade element theory, Eq. (3.130).

    .. math:: C_{T_r} = \frac{\sigma'(1-a)^2(C_l\cos\varphi + C_d\sin\varphi)}{\sin^2\varphi}

    The element thrust :math:`dT = B\tfrac12\rho U_{rel}^2(C_l\cos\varphi + C_d\sin\varphi)c\,dr`
    with :math:`U_{rel} = U(1-a)/\sin\varphi`, normalised by :math:`\tfrac12\rho U^2 2\pi r\,dr`.
    """
    ph = as_float_array("phi", phi)
    a = as_float_array("a", a)
    s, c = np.sin(ph), np.cos(ph)
    return solidity * (1.0 - a) ** 2 * (cl * c + cd * s) / s**2


@implements("3.131", "Axial induction factor from momentum with tip loss (C_T < 0.96)",
            r"a_{i,j+1} = \left[1 + \frac{4F_{i,j}\sin^2\varphi_{i,j}}{\sigma'_i C_{l,i,j}"
            r"\cos\varphi_{i,j}}\right]^{-1}")
def axial_induction(phi, solidity, cl, tip_loss=1.0):
    r"""Axial induction factor from momentum and blade element theory, Eq. (3.131).

    .. math:: a = \left[1 + \frac{4F\sin^2\varphi}{\sigma' C_l\cos\varphi}\right]^{-1}

    written as :math:`\sigma'C_l\cos\varphi/(\sigma'C_l\cos\varphi + 4F\sin^2\varphi)`, which
    is finite for C_l = 0.  The same form (with F) ends Method 1; see the errata.
    """
    ph = as_float_array("phi", phi)
    num = solidity * cl * np.cos(ph)
    return num / (num + 4.0 * tip_loss * np.sin(ph) ** 2)


#: Name used in Method 1, where the book prints the same relation (without F, see errata).
axial_induction_final = axial_induction


@implements("3.132", "Axial induction factor in the high-thrust (turbulent wake) state",
            r"a_{i,j+1} = \frac{1}{F_{i,j}}\left[0.143 + \sqrt{0.0203 - 0.6427\,"
            r"(0.889 - C_{T_r,i,j})}\right]")
def axial_induction_high_thrust(ct_local, tip_loss=1.0):
    r"""Axial induction from Glauert's empirical thrust relation with tip loss, Eq. (3.132).

    .. math:: a = \frac{1}{F}\left[0.143 + \sqrt{0.0203 - 0.6427(0.889 - C_{T_r})}\right]

    Used where :math:`C_{T_r} > 0.96`.  At F = 1 and C_T = 0.96 it gives a = 0.3998, where
    momentum theory :math:`C_T = 4a(1-a)` gives 0.4: the two branches meet (nearly) there.

    Parameters
    ----------
    ct_local : array_like
        Local thrust coefficient C_T,r [-], ≥ 0.857 (where the root is real).
    tip_loss : array_like, default 1
        F [-], > 0.
    """
    ct = as_float_array("ct_local", ct_local)
    arg = 0.0203 - 0.6427 * (0.889 - ct)
    if np.any(arg < 0):
        raise ValueError("ct_local must be >= 0.8574 for (3.132) to be real")
    return (0.143 + np.sqrt(arg)) / tip_loss


@implements("3.133", "Angular induction factor",
            r"a'_{i,j+1} = \left[\frac{4F_{i,j}\cos\varphi_{i,j}}{\sigma'_i C_{l,i,j}} - 1"
            r"\right]^{-1}")
def angular_induction(phi, solidity, cl, tip_loss=1.0):
    r"""Angular induction factor, Eq. (3.133).

    .. math:: a' = \left[\frac{4F\cos\varphi}{\sigma' C_l} - 1\right]^{-1}
              = \frac{\sigma'C_l}{4F\cos\varphi - \sigma'C_l}
    """
    ph = as_float_array("phi", phi)
    num = solidity * cl
    return num / (4.0 * tip_loss * np.cos(ph) - num)


@implements("3.134", "Power coefficient as a sum over blade elements",
            r"C_P = \frac{8\Delta\lambda_r}{\lambda^2}\sum_{i=1}^{N} F_i\sin^2\varphi_i"
            r"(\cos\varphi_i - \lambda_{r,i}\sin\varphi_i)(\sin\varphi_i + \lambda_{r,i}"
            r"\cos\varphi_i)\left[1 - \frac{C_d}{C_l}\cot\varphi_i\right]\lambda_{r,i}^2")
def power_coefficient(tsr, local_tsr, phi, cl, cd, tip_loss=1.0, d_local_tsr=None):
    r"""Power coefficient from the element solution, Eq. (3.134).

    .. math:: C_P = \frac{8}{\lambda^2}\sum_i \Delta\lambda_{r,i} F_i\sin^2\varphi_i
              (\cos\varphi_i - \lambda_{r,i}\sin\varphi_i)(\sin\varphi_i + \lambda_{r,i}
              \cos\varphi_i)\left[1 - \frac{C_{d,i}}{C_{l,i}}\cot\varphi_i\right]
              \lambda_{r,i}^2

    a midpoint sum of :math:`C_P = (8/\lambda^2)\int F a'(1-a)\lambda_r^3[1-(C_d/C_l)\cot
    \varphi]\,d\lambda_r` with a and a' of Method 1.  The last axis is the element axis.

    Parameters
    ----------
    tsr : array_like
        λ [-], > 0, one per operating point (broadcast against the leading axes).
    local_tsr, phi, cl, cd, tip_loss : array_like
        Element values (φ in rad), last axis = elements.
    d_local_tsr : array_like, optional
        Δλ_r per element (λ Δr/R); default λ/N with N the number of elements, (3.135).

    Returns
    -------
    numpy.ndarray or float
        C_P [-].  An element with C_l = 0 carries no lift, and (3.117) makes its first factors
        zero with it; its drag term is taken as zero instead of 0/0.
    """
    lam = check_positive("tsr", tsr)
    lr = as_float_array("local_tsr", local_tsr)
    ph = as_float_array("phi", phi)
    cl = as_float_array("cl", cl)
    cd = as_float_array("cd", cd)
    n = lr.shape[-1]
    lam_b = lam[..., None] if lam.ndim else lam
    dlr = lam_b / n if d_local_tsr is None else as_float_array("d_local_tsr", d_local_tsr)
    s, c = np.sin(ph), np.cos(ph)
    ratio = np.divide(cd, cl, out=np.zeros(np.broadcast(cd, cl).shape), where=cl != 0)
    term = tip_loss * s**2 * (c - lr * s) * (s + lr * c) * (1.0 - ratio * c / s) * lr**2
    result = 8.0 / lam**2 * np.sum(dlr * term, axis=-1)
    return scalar_or_array(result)


@implements("3.135", "Local speed ratio step of N equal elements", r"\Delta\lambda_r = \lambda/N")
def equal_element_local_speed_ratio_step(tsr, n_elements):
    r""":math:`\Delta\lambda_r = \lambda_{r,i} - \lambda_{r,i-1} = \lambda/N`, Eq. (3.135), for
    hub plus blade divided into N equal elements."""
    return check_positive("tsr", tsr) / float(check_range("n_elements", n_elements, 1))


@implements("3.136", "Power coefficient with N equal elements from the first airfoil element k",
            r"C_P = \frac{8}{\lambda N}\sum_{i=k}^{N} F_i\sin^2\varphi_i(\cos\varphi_i - "
            r"\lambda_{r,i}\sin\varphi_i)(\sin\varphi_i + \lambda_{r,i}\cos\varphi_i)\left[1 - "
            r"\frac{C_d}{C_l}\cot\varphi_i\right]\lambda_{r,i}^2")
def power_coefficient_equal_elements(tsr, local_tsr, phi, cl, cd, tip_loss=1.0, n_elements=None):
    r"""Power coefficient with hub plus blade in N equal elements, Eq. (3.136).

    The arrays hold the blade elements k…N only (those with an airfoil); ``n_elements`` is N,
    the count including the hub elements (default: the number of elements given, k = 1).
    It is (3.134) with Δλ_r = λ/N from (3.135).
    """
    lr = as_float_array("local_tsr", local_tsr)
    n = lr.shape[-1] if n_elements is None else n_elements
    step = equal_element_local_speed_ratio_step(tsr, n)
    step = step[..., None] if np.ndim(step) else step
    return power_coefficient(tsr, lr, phi, cl, cd, tip_loss, d_local_tsr=step)


# ------------------------------------------------------------------ the rotor

class _Airfoils:
    """Evaluate one airfoil or one per element on arrays whose axis 1 is the element axis."""

    def __init__(self, airfoil, n):
        if isinstance(airfoil, (list, tuple)):
            if len(airfoil) != n:
                raise ValueError(f"airfoil must be one object or one per element ({n}), "
                                 f"got {len(airfoil)}")
            self.items = list(airfoil)
        else:
            self.items = [airfoil] * n
        for a in self.items:
            if not (hasattr(a, "cl") and hasattr(a, "cd")):
                raise ValueError("airfoil must have cl(alpha_deg) and cd(alpha_deg) methods")
        uniq = {}
        for i, a in enumerate(self.items):
            uniq.setdefault(id(a), (a, []))[1].append(i)
        self.groups = [(a, np.array(idx)) for a, idx in uniq.values()]
        self.group_of = np.empty(n, int)
        for g, (_, idx) in enumerate(self.groups):
            self.group_of[idx] = g

    def __call__(self, alpha_deg, el=None):
        """C_l, C_d at ``alpha_deg``; its axis 1 is the element axis, or ``el`` (broadcast
        against it) gives the element of every entry."""
        if len(self.groups) == 1:
            a = self.groups[0][0]
            return np.asarray(a.cl(alpha_deg), float), np.asarray(a.cd(alpha_deg), float)
        cl = np.empty_like(alpha_deg)
        cd = np.empty_like(alpha_deg)
        if el is None:
            for a, idx in self.groups:
                sub = alpha_deg[:, idx]
                cl[:, idx] = a.cl(sub)
                cd[:, idx] = a.cd(sub)
            return cl, cd
        g_of = np.broadcast_to(self.group_of[el], alpha_deg.shape)
        for g, (a, _) in enumerate(self.groups):
            m = g_of == g
            if m.any():
                cl[m] = a.cl(alpha_deg[m])
                cd[m] = a.cd(alpha_deg[m])
        return cl, cd


@dataclasses.dataclass
class BEMSolution:
    """Element solution of a rotor at one or several operating points.

    Element arrays have shape (n_operating_points, n_elements), or (n_elements,) when a
    single tip speed ratio and pitch were given; ``cp``, ``cp_torque`` and ``ct_rotor`` have
    one value per operating point.
    """

    tsr: np.ndarray            #: tip speed ratio λ [-]
    pitch_deg: np.ndarray      #: blade (tip) pitch θ_p,0 [deg]
    r: np.ndarray              #: element radii [m]
    local_tsr: np.ndarray      #: λ_r [-]
    solidity: np.ndarray       #: σ' [-]
    a: np.ndarray              #: axial induction factor [-]
    a_prime: np.ndarray        #: angular induction factor [-]
    phi_deg: np.ndarray        #: angle of the relative wind [deg]
    alpha_deg: np.ndarray      #: angle of attack [deg]
    cl: np.ndarray             #: lift coefficient [-]
    cd: np.ndarray             #: drag coefficient [-]
    F: np.ndarray              #: tip loss factor [-]
    ct_local: np.ndarray       #: local thrust coefficient (3.130) [-]
    converged: np.ndarray      #: True where the element equations are satisfied to tolerance
    high_induction: np.ndarray  #: True where the high-thrust relation is used ((3.132) or Buhl's)
    propeller_brake: np.ndarray  #: True where only a propeller brake state (φ < 0, a > 1) solves the element
    method: np.ndarray         #: method that solved each element (1 or 2; 2 where Method 1 gave a > 0.4)
    cn: np.ndarray             #: force coefficient normal to the rotor plane, C_l cosφ + C_d sinφ (0 where F = 0)
    ct: np.ndarray             #: force coefficient tangential (torque direction), C_l sinφ − C_d cosφ (0 where F = 0)
    w: np.ndarray              #: relative wind speed over the free-stream speed, U_rel/U [-]
    cp: np.ndarray             #: power coefficient by (3.134); elements not in the momentum state by their torque [-]
    cp_torque: np.ndarray      #: power coefficient from the blade element torque [-]
    ct_rotor: np.ndarray       #: rotor thrust coefficient from the blade element thrust [-]


def _check_rotor_inputs(radius, blades, r, chord, twist_deg, hub_radius):
    R = float(check_positive("radius", radius))
    b = float(check_range("blades", blades, 1.0))
    h = float(check_range("hub_radius", hub_radius, 0.0, R, high_inclusive=False))
    rr = check_range("r", r, h, R, low_inclusive=False).ravel()
    if rr.size < 1:
        raise ValueError("r must have at least one element")
    if np.any(np.diff(rr) <= 0):
        raise ValueError("r must be strictly increasing")
    c = check_positive("chord", chord).ravel()
    tw = as_float_array("twist_deg", twist_deg).ravel()
    c = np.broadcast_to(c, rr.shape).astype(float) if c.size == 1 else c
    tw = np.broadcast_to(tw, rr.shape).astype(float) if tw.size == 1 else tw
    if c.size != rr.size or tw.size != rr.size:
        raise ValueError(f"arrays must have the same length: r has {rr.size}, chord has "
                         f"{c.size}, twist_deg has {tw.size}")
    return R, b, h, rr, c, tw


def _element_widths(r, radius, hub_radius):
    """Widths of the elements centred on ``r``: edges halfway between neighbours."""
    if r.size == 1:
        return np.array([radius - hub_radius])
    mid = 0.5 * (r[1:] + r[:-1])
    first = max(hub_radius, r[0] - (mid[0] - r[0]))
    last = min(radius, r[-1] + (r[-1] - mid[-1]))
    edges = np.concatenate([[first], mid, [last]])
    return np.diff(edges)


def _phi_grid():
    """Scan grid of φ [rad]: windmill range (0, π/2] dense near 0, then the fallbacks."""
    k = np.arange(1, 37)
    eps = 1e-6   # as CCBlade: the residual is singular at φ = 0 itself
    # quadratic spacing resolves small φ (high λ_r); 1° steps to 60°, 2° above.  Two roots
    # closer than the spacing can be missed (the solver then returns the next one down).
    windmill = np.unique(np.concatenate([[eps], 0.5 * np.pi * (k / 36.0) ** 2,
                                         np.radians(np.arange(1.0, 60.0, 1.0)),
                                         np.radians(np.arange(60.0, 90.0, 2.0))]))
    brake = np.concatenate([[-eps], -0.25 * np.pi * (np.arange(1, 25) / 24.0) ** 2])
    upper = 0.5 * np.pi + (0.5 * np.pi - 1e-3) * np.arange(1, 25) / 24.0
    return windmill, brake, upper


class Rotor:
    """A horizontal axis rotor for blade element momentum analysis.

    Parameters
    ----------
    radius : float
        Rotor (tip) radius R [m], > 0.
    blades : int
        Number of blades B, ≥ 1.
    r : array_like
        Element (midpoint) radii [m], strictly increasing, in (hub_radius, R].
    chord : array_like
        Chord of each element [m], > 0.
    twist_deg : array_like
        Twist θ_T of each element relative to the tip [deg]; the section pitch is
        θ_p,i = θ_T,i + θ_p,0 with the blade pitch θ_p,0 given at solve time.
    airfoil : Airfoil or LinearAirfoil or sequence
        One airfoil for all elements, or one per element.  Any object with
        ``cl(alpha_deg)`` and ``cd(alpha_deg)`` works.
    hub_radius : float, default 0
        Radius where the blade starts [m]; the first element's inner edge is not placed below it.
    dr : array_like, optional
        Element widths [m] for the sums (default: edges halfway between the radii, the first
        and last element symmetric about their radius, clipped to [hub_radius, R]).

    Examples
    --------
    >>> import numpy as np, wecode
    >>> foil = wecode.LinearAirfoil(0.368, 0.0942, 0.00994, 0.000259, 0.0001055)
    >>> r = np.linspace(0.75, 4.75, 9)
    >>> rotor = wecode.Rotor(5.0, 3, r, 0.3, 10 * (1 - r / 5), foil)
    >>> bool(0 < rotor.cp(7.0) < 16 / 27)
    True
    """

    def __init__(self, radius, blades, r, chord, twist_deg, airfoil, hub_radius=0.0, dr=None):
        (self.radius, self.blades, self.hub_radius, self.r, self.chord,
         self.twist_deg) = _check_rotor_inputs(radius, blades, r, chord, twist_deg, hub_radius)
        self.n_elements = self.r.size
        self.airfoils = _Airfoils(airfoil, self.n_elements)
        self.airfoil = airfoil
        if dr is None:
            self.dr = _element_widths(self.r, self.radius, self.hub_radius)
        else:
            self.dr = check_positive("dr", dr).ravel()
            if self.dr.size != self.n_elements:
                raise ValueError(f"arrays must have the same length: r has {self.n_elements}, "
                                 f"dr has {self.dr.size}")
        self.r_over_R = self.r / self.radius
        self.solidity = local_solidity(self.blades, self.chord, self.r)

    def __repr__(self) -> str:
        return (f"Rotor(R={self.radius:g} m, B={self.blades:g}, {self.n_elements} elements, "
                f"r = {self.r[0]:g}..{self.r[-1]:g} m)")

    # -------------------------------------------------------------- operating points
    def _operating_points(self, tsr, pitch_deg):
        lam = check_positive("tsr", tsr)
        pitch = as_float_array("pitch_deg", pitch_deg)
        scalar = lam.ndim == 0 and pitch.ndim == 0
        try:
            lam, pitch = np.broadcast_arrays(np.atleast_1d(lam), np.atleast_1d(pitch))
        except ValueError:
            raise ValueError("tsr and pitch_deg must broadcast to one shape") from None
        return lam.ravel().astype(float), pitch.ravel().astype(float), scalar

    # -------------------------------------------------------------- element state at φ
    def _state(self, phi, lr, theta, tip_loss, induction_drag, mode=3, high_induction="book",
               sig=None, x=None, el=None):
        """Everything that follows from φ (shape (n_op, n_el, m)) by the Method 2 formulas.

        ``mode`` (scalar or array broadcast against ``phi``) picks the branch of the book's
        switch: 0 the momentum branch (3.131) where C_T,r ≤ 0.96 and a ≤ 1/2 (the physical
        windmill state), 1 the high-thrust branch (3.132) where it is self-consistent
        (C_T,r > 0.96 at its own a), 2 the momentum branch with any a (a > 1/2: the
        unphysical momentum solution), 3 whichever applies (momentum where C_T,r ≤ 0.96).
        Outside its branch's range the residual of modes 0-2 is NaN.
        """
        if sig is None:        # element axis 1 (else: explicit per-point arrays)
            sig = self.solidity[None, :, None]
            x = self.r_over_R[None, :, None]
        alpha = np.degrees(phi) - theta
        cl, cd = self.airfoils(alpha, el)
        s, c = np.sin(phi), np.cos(phi)
        if tip_loss:
            F = _tip_loss(self.blades, x, phi)
        else:
            F = np.ones_like(phi)
        Fs = np.where(F > 0, F, 1.0)          # F = 0 (tip node) handled by the caller
        cn = cl * c + cd * s
        cT = cl * s - cd * c
        cn_i = cn if induction_drag else cl * c
        cT_i = cT if induction_drag else cl * s
        q = sig / (4.0 * Fs * s)               # σ'/(4F sinφ)
        # momentum branch, (3.131) and (3.133): a = k/(1+k), 1/(1+a') = 1 - kp
        first_low = s + q * cn_i               # sinφ/(1-a) = sinφ(1+k)
        second = (c - q * cT_i) / lr           # cosφ/(λr(1+a'))
        k = q * cn_i / s
        with np.errstate(divide="ignore", invalid="ignore"):
            ct_low = sig * cn / (s * s * (1.0 + k) ** 2)   # (3.130) at the momentum a
            a_low = k / (1.0 + k)
        K = sig * cn / (s * s)
        with np.errstate(divide="ignore", invalid="ignore"):
            low_ok = _momentum_branch_valid(k, ct_low, high_induction)
            a_h, ok, high_ok = _high_thrust_branch(K, Fs, high_induction)
            first_high = s / (1.0 - a_h)
        mode = np.broadcast_to(mode, phi.shape)
        use_high = (mode == 1) | ((mode == 3) & ~low_ok & high_ok)
        first = np.where(use_high, first_high, first_low)
        a = np.where(use_high, a_h, a_low)
        # mode 4, φ < 0: propeller brake state (a > 1), momentum C_T = 4Fa(a - 1), so
        # a = k/(k - 1) for k > 1 (as in CCBlade; not in the book)
        brake = (mode == 4)
        if np.any(brake):
            with np.errstate(divide="ignore", invalid="ignore"):
                a_pb = np.where(k > 1.0, k / (k - 1.0), 0.0)
            first = np.where(brake, np.where(k > 1.0, s * (1.0 - k), s), first)
            a = np.where(brake, a_pb, a)
        # The residual of a branch is continued beyond the branch's range (so that it has no
        # artificial ends); ``valid`` says where a root of it is a solution of the book's switch.
        valid = np.select([mode == 0, mode == 1, mode == 2],
                          [low_ok & (a_low <= 0.5), high_ok, low_ok], True)
        defined = np.where(mode == 1, ok, True)
        resid = np.where(defined, first - second, np.nan)
        scale = np.abs(first) + np.abs(second)
        return dict(resid=resid, scale=scale, valid=valid, a=a, alpha=alpha, cl=cl, cd=cd, F=F,
                    cn=cn, cT=cT, cT_i=cT_i, q=q, high=use_high, s=s, c=c,
                    resid_low=first_low - second, valid_low=low_ok,
                    resid_high=np.where(ok, first_high - second, np.nan), valid_high=high_ok)

    def _branch_residual(self, phi, mode, P, idx, tip_loss, induction_drag, high_induction):
        """Residual, scale and validity of one branch (2: momentum, 1: high thrust) at
        ``phi`` (shape (len(idx), m)); the same formulas as :meth:`_state`, nothing more."""
        lr, sig, x = P["lr"][idx, None], P["sig"][idx, None], P["x"][idx, None]
        alpha = np.degrees(phi) - P["theta"][idx, None]
        cl, cd = self.airfoils(alpha, P["el"][idx, None])
        s, c = np.sin(phi), np.cos(phi)
        if tip_loss:
            F = _tip_loss(self.blades, x, phi)
            F = np.where(F > 0, F, 1.0)
        else:
            F = np.ones_like(phi)
        q = sig / (4.0 * F * s)
        cn = cl * c + cd * s
        cn_i = cn if induction_drag else cl * c
        cT_i = cl * s - cd * c if induction_drag else cl * s
        second = (c - q * cT_i) / lr
        with np.errstate(divide="ignore", invalid="ignore"):
            if mode == 2:
                first = s + q * cn_i
                k = q * cn_i / s
                valid = _momentum_branch_valid(k, sig * cn / (s * s * (1.0 + k) ** 2),
                                               high_induction)
                return first - second, np.abs(first) + np.abs(second), valid
            a_h, ok, valid = _high_thrust_branch(sig * cn / (s * s), F, high_induction)
            first = s / (1.0 - a_h)
        return (np.where(ok, first - second, np.nan), np.abs(first) + np.abs(second), valid)

    def _grid_branches(self, grid, P, tip_loss, induction_drag, high_induction):
        """Residuals of both branches on the scan grid for every point, in one pass.

        The same quantities as :meth:`_state`, computed lean: the trigonometry of the grid
        once, the tip loss factor once per element (it does not depend on λ).
        """
        s = np.sin(grid)[None, :]
        c = np.cos(grid)[None, :]
        el = P["el"]
        if tip_loss:
            F = _tip_loss(self.blades, self.r_over_R[:, None], grid[None, :])
            F = np.where(F > 0, F, 1.0)[el]
        else:
            F = np.ones((el.size, grid.size))
        alpha = np.degrees(grid)[None, :] - P["theta"][:, None]
        cl, cd = self.airfoils(alpha, el[:, None])
        sig = P["sig"][:, None]
        q = sig / (4.0 * F * s)
        clc, cds_ = cl * c, cd * s
        cn = clc + cds_
        cn_i = cn if induction_drag else clc
        cT_i = cl * s - cd * c if induction_drag else cl * s
        qcn = q * cn_i
        second = (c - q * cT_i) / P["lr"][:, None]
        first_low = s + qcn
        k = qcn / s
        K = sig * cn / (s * s)
        # The high-thrust root can satisfy its branch's condition only where K is large
        # (Buhl: a ≥ 0.4 needs K ≥ 8F/3; book: C_T,r = K(1-a)² > 0.95 needs K > 0.95).  A
        # candidate cell needs the condition at one end and the residual at both, so the root
        # is computed there and at the neighbours only.
        need = K >= (8.0 / 3.0 * F if high_induction != "book" else
                     HIGH_THRUST_SWITCH - _SWITCH_TOL)
        need[:, 1:] |= need[:, :-1].copy()
        need[:, :-1] |= need[:, 1:].copy()
        r_high = np.full(K.shape, np.nan)
        high_ok = np.zeros(K.shape, bool)
        sel = np.nonzero(need)
        with np.errstate(divide="ignore", invalid="ignore"):
            ct_low = sig * cn / (s * s * (1.0 + k) ** 2) if high_induction == "book" else None
            low_ok = _momentum_branch_valid(k, ct_low, high_induction)
            if sel[0].size:
                a_h, ok, high_ok[sel] = _high_thrust_branch(K[sel], F[sel], high_induction)
                r_high[sel] = np.where(ok, np.broadcast_to(s, K.shape)[sel] / (1.0 - a_h)
                                       - second[sel], np.nan)
        return dict(resid_low=first_low - second, valid_low=low_ok, resid_high=r_high,
                    valid_high=high_ok)

    # -------------------------------------------------------------- bracketed solve
    @staticmethod
    def _bracket_solve(residual, n, stages, n_iter=60):
        """Roots of ``residual(phi, mode, idx) -> (R, scale, valid)`` for ``n`` points.

        ``idx`` selects the points (flat indices), ``phi`` has shape ``(len(idx), m)``.
        ``stages`` is a sequence of (grid, from_top, mode): for the points not solved yet the
        residual of ``mode`` is scanned on ``grid``; the sign changes are tried in order (from
        the top of the grid first if ``from_top``), each refined by safeguarded regula falsi
        and accepted only where the residual is zero to tolerance (a sign change across a
        jump is not a root) and ``valid`` is true there.  Only the points still unsolved are
        carried into each refinement.

        Returns (phi, solved, stage index) as flat arrays, stage −1 where nothing was found
        (φ is then the grid point of least |R|, never NaN).
        """
        phi_out = np.full(n, np.nan)
        done = np.zeros(n, bool)
        stage_out = np.full(n, -1)
        best_phi = np.full(n, np.nan)
        best_res = np.full(n, np.inf)
        for si, stage in enumerate(stages):
            grid, from_top, mode = stage[:3]
            pts = np.flatnonzero(~done)
            if pts.size == 0:
                break
            if len(stage) > 3:        # residual and validity on the grid, precomputed
                R, grid_valid = stage[3][0][pts], stage[3][1][pts]
            else:
                R = residual(np.broadcast_to(grid, (pts.size, grid.size)), mode, pts)[0]
                grid_valid = None
            R = np.where(np.isfinite(R), R, np.nan)
            neg = R <= 0                      # NaN compares False on both tests
            sign_change = (neg[:, :-1] & (R[:, 1:] >= 0)) | ((R[:, :-1] >= 0) & neg[:, 1:])
            if grid_valid is not None:
                # a root can satisfy the branch's condition only in a cell where it holds at
                # one end at least (the condition changes smoothly with φ)
                sign_change &= grid_valid[:, :-1] | grid_valid[:, 1:]
            n_cells = grid.size - 1
            order = np.arange(n_cells)
            key = np.where(sign_change, order if from_top else n_cells - order, -1)
            for _ in range(4):             # up to four sign changes per point and stage
                local = np.flatnonzero((key.max(axis=-1) >= 0) & ~done[pts])
                if local.size == 0:
                    break
                cell = np.argmax(key[local], axis=-1)
                idx = pts[local]
                root = _illinois(lambda x, sel: residual(x[:, None], mode, idx[sel])[0][:, 0],
                                 grid[cell], grid[cell + 1], R[local, cell],
                                 R[local, cell + 1], n_iter)
                Rr, scale, valid = residual(root[:, None], mode, idx)
                valid = np.broadcast_to(valid, Rr.shape)[:, 0]
                ok = (np.abs(Rr[:, 0]) <= 1e-9 * np.maximum(scale[:, 0], 1.0)) & valid
                phi_out[idx[ok]] = root[ok]
                stage_out[idx[ok]] = si
                done[idx[ok]] = True
                key[local, cell] = -1
            # for points this stage left unsolved, remember the grid point of least |R|
            left = np.flatnonzero(~done[pts])
            if left.size:
                absR = np.where(np.isnan(R[left]), np.inf, np.abs(R[left]))
                imin = np.argmin(absR, axis=-1)
                rmin = absR[np.arange(left.size), imin]
                better = rmin < best_res[pts[left]]
                best_res[pts[left][better]] = rmin[better]
                best_phi[pts[left][better]] = grid[imin[better]]
        phi_out = np.where(done, phi_out, best_phi)
        return phi_out, done, stage_out

    def _points(self, lam, pitch):
        """Flat per-point arrays (operating point × element) for the bracketed solves."""
        shape = (lam.size, self.n_elements)
        x = np.broadcast_to(self.r_over_R[None, :], shape).ravel()
        return dict(shape=shape, lr=(lam[:, None] * self.r_over_R[None, :]).ravel(),
                    theta=(self.twist_deg[None, :] + pitch[:, None]).ravel(), x=x,
                    sig=np.broadcast_to(self.solidity[None, :], shape).ravel(),
                    el=np.broadcast_to(np.arange(self.n_elements)[None, :], shape).ravel())

    # -------------------------------------------------------------- methods
    def _solve_method2(self, lam, pitch, tip_loss, induction_drag, high_induction="book"):
        """Bracketed solve of the Method 2 equations; returns (phi, converged, mode)."""
        P = self._points(lam, pitch)
        shape, n = P["shape"], P["lr"].size

        def residual(phi, mode, idx):
            if mode in (1, 2):
                return self._branch_residual(phi, mode, P, idx, tip_loss, induction_drag,
                                             high_induction)
            st = self._state(phi, P["lr"][idx, None], P["theta"][idx, None], tip_loss,
                             induction_drag, mode, high_induction, sig=P["sig"][idx, None],
                             x=P["x"][idx, None], el=P["el"][idx, None])
            return st["resid"], st["scale"], st["valid"]

        windmill, brake, upper = _phi_grid()
        # The book's equations can have several solutions: the momentum branch (3.131) and
        # the high-thrust branch (3.132) are each scanned over (0, π/2] and the solution of
        # largest φ (least induction) is taken; the spurious momentum root near a = 1 at
        # small φ lies below the physical one.
        g = self._grid_branches(windmill, P, tip_loss, induction_drag, high_induction)
        phi_m, ok_m, _ = self._bracket_solve(
            residual, n, [(windmill, True, 2, (g["resid_low"], g["valid_low"]))])
        phi_h, ok_h, _ = self._bracket_solve(
            residual, n, [(windmill, True, 1, (g["resid_high"], g["valid_high"]))])
        del g
        take_h = ok_h & (~ok_m | (phi_h > phi_m))
        phi = np.where(take_h, phi_h, phi_m)
        mode = np.where(take_h, 1, 2)
        conv = ok_m | ok_h
        if not conv.all():
            # no windmill solution: propeller brake range, then φ > 90°
            phi_f, ok_f, st_f = self._bracket_solve(
                residual, n, [(brake[::-1], True, 4), (upper, False, 3)])
            use = ~conv & ok_f
            phi = np.where(use, phi_f, phi)
            mode = np.where(use, np.where(st_f == 0, 4, 3), mode)
            conv = conv | use
        return phi.reshape(shape), conv.reshape(shape), mode.reshape(shape)

    def _solve_method1(self, lam, pitch, tip_loss, max_iter=50, tol=1e-11):
        """Method 1: intersection of (3.117) with the airfoil C_l(α), F iterated (3.121)-(3.123)."""
        lr = lam[:, None] * self.r_over_R[None, :]
        theta = self.twist_deg[None, :] + pitch[:, None]
        shape = lr.shape
        phi = optimum_relative_wind_angle_np(lr)          # (3.121)
        P = self._points(lam, pitch)
        conv = np.zeros(shape, bool)
        found = np.ones(shape, bool)
        for _ in range(max_iter):
            F = (tip_loss_factor(self.blades, self.r_over_R[None, :], phi) if tip_loss
                 else np.ones(shape))                       # (3.122)
            Ff = F.ravel()

            def residual(p, mode, idx):
                cl, _ = self.airfoils(np.degrees(p) - P["theta"][idx, None], P["el"][idx, None])
                req = required_lift_coefficient(p, P["lr"][idx, None], P["sig"][idx, None],
                                                Ff[idx, None])
                return cl - req, np.abs(cl) + np.abs(req), True

            # α_j at the right-hand (largest φ) intersection, then φ_{j+1} by (3.123)
            new, found, _ = self._bracket_solve(residual, Ff.size,
                                                [(_phi_grid()[0], True, 0)])
            new, found = new.reshape(shape), found.reshape(shape)
            step = np.abs(new - phi)
            phi = new
            conv = found & (step < tol)
            if np.all(step[found] < tol):
                break
        F = (tip_loss_factor(self.blades, self.r_over_R[None, :], phi) if tip_loss
             else np.ones(shape))
        return phi, conv, F

    def _fixed_point(self, lam, pitch, tip_loss, induction_drag, max_iter=2000, tol=1e-10,
                     relaxation=1.0, high_induction="book"):
        """The book's Method 2 iteration (3.124)-(3.133), all elements at once."""
        lr = lam[:, None] * self.r_over_R[None, :]
        theta = self.twist_deg[None, :] + pitch[:, None]
        sig = np.broadcast_to(self.solidity[None, :], lr.shape)
        cl_des = np.empty(self.n_elements)
        for foil, idx in self.airfoils.groups:
            cl_des[idx] = _design_lift_coefficient(foil)
        phi = optimum_relative_wind_angle_np(lr)               # (3.124)
        # (3.125) with the design C_l; a section without a design point (no lift, e.g. a root
        # cylinder, or an airfoil object without design_point()) starts from the optimum
        # rotor's a = 1/3 that goes with the φ of (3.124) instead
        a = np.where(np.isfinite(cl_des)[None, :],
                     initial_axial_induction(phi, sig, np.nan_to_num(cl_des)[None, :]),
                     1.0 / 3.0)
        ap = initial_angular_induction(a)                        # (3.126)
        conv = np.zeros(lr.shape, bool)
        x = self.r_over_R[None, :]
        with np.errstate(divide="ignore", invalid="ignore"):
            for _ in range(max_iter):
                phi = np.arctan2(1.0 - a, (1.0 + ap) * lr)              # (3.127)
                F = _tip_loss(self.blades, x, phi) if tip_loss else np.ones(lr.shape)
                alpha = np.degrees(phi) - theta                          # (3.129)
                cl, cd = self.airfoils(alpha[..., None])
                cl, cd = cl[..., 0], cd[..., 0]
                s, c = np.sin(phi), np.cos(phi)
                ct_loc = sig * (1.0 - a) ** 2 * (cl * c + cd * s) / s**2  # (3.130)
                cn_i = cl * c + cd * s if induction_drag else cl * c
                cT_i = cl * s - cd * c if induction_drag else cl * s
                a_low = sig * cn_i / (sig * cn_i + 4.0 * F * s**2)     # (3.131)
                if high_induction == "book":
                    arg = np.maximum(0.0203 - 0.6427 * (0.889 - ct_loc), 0.0)
                    a_high = (0.143 + np.sqrt(arg)) / F                 # (3.132)
                    a_new = np.where(ct_loc > HIGH_THRUST_SWITCH, a_high, a_low)
                else:
                    a_high = _buhl_a_from_ct(ct_loc, F)
                    a_new = np.where(ct_loc > HIGH_THRUST_SWITCH * F, a_high, a_low)
                ap_new = sig * cT_i / (4.0 * F * s * c - sig * cT_i)   # (3.133)
                a_new = a + relaxation * (a_new - a)
                ap_new = ap + relaxation * (ap_new - ap)
                dif = np.maximum(np.abs(a_new - a), np.abs(ap_new - ap))
                a, ap = a_new, ap_new
                # a' = -1 (φ = 90°, λ_r(1 + a') = 0) is a degenerate fixed point, not a solution
                conv = np.isfinite(dif) & (dif < tol) & (np.abs(1.0 + ap) > 1e-6)
                if conv.all():
                    break
        phi = np.arctan2(1.0 - a, (1.0 + ap) * lr)
        conv &= np.isfinite(phi)
        phi = np.where(np.isfinite(phi), phi, np.arctan2(1.0, lr))
        a = np.where(conv, a, 0.0)
        ap = np.where(conv, ap, 0.0)
        return phi, conv, a, ap

    # -------------------------------------------------------------- public
    def solve(self, tsr, pitch_deg=0.0, method=2, tip_loss=True, induction_drag=False,
              high_induction="buhl", max_iter=2000, relaxation=1.0) -> BEMSolution:
        """Solve every element at every operating point.

        Parameters
        ----------
        tsr : float or array_like
            Tip speed ratio(s) λ [-], > 0.
        pitch_deg : float or array_like, default 0
            Blade pitch θ_p,0 [deg] (broadcast against ``tsr``).
        method : {2, 1, "fixed_point", "simplified"}
            2: the robust bracketed solve of the Method 2 equations (3.127)-(3.133) (default);
            1: Method 1, (3.117)-(3.123), elements with a > 0.4 re-solved by Method 2
            (``method`` field says which); ``"fixed_point"``: the book's Method 2 iteration
            itself (the reference; elements where it does not converge are flagged);
            ``"simplified"``: Section 3.11 (needs a :class:`LinearAirfoil`), with the same
            hand-over to Method 2 as Method 1.
        tip_loss : bool, default True
            Include the Prandtl tip loss factor (3.120)/(3.128); F = 1 otherwise.
        induction_drag : bool, default False
            Include drag in the induction (C_l cosφ + C_d sinφ and C_l sinφ − C_d cosφ in
            place of C_l cosφ and C_l sinφ in (3.131) and (3.133)), as CCBlade and AeroDyn
            do.  The book neglects it.
        high_induction : {"buhl", "book"}
            The turbulent-wake (high thrust) relation.  "buhl" (default): Buhl's (2005)
            :math:`C_T = 8/9 + (4F - 40/9)a + (50/9 - 4F)a^2` for a > 0.4, which at F = 1 is
            (3.132) of the book to its printed digits, and which joins momentum theory
            smoothly at a = 0.4 for every F, so that a solution exists for every element
            (Ning 2014).  "book": (3.132) as printed, a = (1/F)[0.143 + √(0.0203 −
            0.6427(0.889 − C_T,r))] where C_T,r > 0.96.  For F < 0.96 momentum theory never
            reaches C_T,r = 0.96, the two branches do not meet, and heavily loaded tip
            elements have no windmill-state solution (even at the design point of a rotor
            designed by Section 3.10.1); the solver then falls back to the propeller brake
            state (``propeller_brake``) or flags the element.
        max_iter, relaxation
            For ``method="fixed_point"`` only.

        Returns
        -------
        BEMSolution
        """
        lam, pitch, scalar = self._operating_points(tsr, pitch_deg)
        shape = (lam.size, self.n_elements)
        lr = lam[:, None] * self.r_over_R[None, :]
        theta = self.twist_deg[None, :] + pitch[:, None]
        sig = np.broadcast_to(self.solidity[None, :], shape)
        method_used = np.full(shape, 2)
        mode = np.full(shape, 3)
        a_direct = ap_direct = None
        if method == 2:
            phi, conv, mode = self._solve_method2(lam, pitch, tip_loss, induction_drag,
                                                  high_induction)
        elif method == 1:
            if induction_drag:
                raise ValueError("method 1 neglects drag in the induction (induction_drag=False)")
            phi, conv, _ = self._solve_method1(lam, pitch, tip_loss)
            method_used[:] = 1
            mode[:] = 2
        elif method == "fixed_point":
            phi, conv, a_direct, ap_direct = self._fixed_point(
                lam, pitch, tip_loss, induction_drag, max_iter=max_iter, relaxation=relaxation,
                high_induction=high_induction)
        elif method == "simplified":
            from .simplified import simplified_rotor_solution
            phi, conv = simplified_rotor_solution(self, lam, pitch, tip_loss)
            method_used[:] = 1
            mode[:] = 2
        else:
            raise ValueError(f"method must be 1, 2, 'fixed_point' or 'simplified', got {method!r}")

        if high_induction not in ("book", "buhl"):
            raise ValueError("high_induction must be 'book' or 'buhl'")

        def state(phi, mode, drag):
            st = self._state(phi[..., None], lr[..., None], theta[..., None], tip_loss, drag,
                             mode[..., None], high_induction)
            st = {k: v[..., 0] for k, v in st.items()}
            with np.errstate(divide="ignore", invalid="ignore"):
                kp = st["q"] * st["cT_i"] / st["c"]
                st["a_prime"] = kp / (1.0 - kp)
            return st

        st = state(phi, mode, induction_drag)
        a, ap, high = st["a"], st["a_prime"], st["high"]
        if method in (1, "simplified"):
            # Final a of Method 1: (3.131) with F (see errata).  a > 0.4: Method 2 instead.
            a = axial_induction(phi, sig, st["cl"], np.where(st["F"] > 0, st["F"], 1.0))
            # Method 1 and the simplified method hand elements with a > 0.4 (and, for the
            # simplified method, elements without a real root) to Method 2, as the book says
            need2 = (a > 0.4) if method == 1 else ((a > 0.4) | ~conv)
            high = np.zeros(shape, bool)
            if need2.any():
                phi2, conv2, mode2 = self._solve_method2(lam, pitch, tip_loss, False,
                                                         high_induction)
                phi = np.where(need2, phi2, phi)
                conv = np.where(need2, conv2, conv)
                method_used = np.where(need2, 2, 1)
                st = state(phi, np.where(need2, mode2, 2), False)
                a = np.where(need2, st["a"], a)
                ap = st["a_prime"]
                high = st["high"] & need2
        if a_direct is not None:
            a, ap = a_direct, ap_direct
            # the switch of the iteration itself: C_T,r > 0.96 (book), > 0.96F (Buhl)
            switch = HIGH_THRUST_SWITCH * (st["F"] if high_induction == "buhl" else 1.0)
            with np.errstate(divide="ignore", invalid="ignore"):
                high = local_thrust_coefficient(sig, a, phi, st["cl"], st["cd"]) > switch
        F = st["F"]
        unloaded = F <= 0.0
        if unloaded.any():
            # The tip node (r = R with tip loss): F = 0, no load, no induction.
            phi_free = np.arctan2(1.0, lr)
            phi = np.where(unloaded, phi_free, phi)
            a = np.where(unloaded, 0.0, a)
            ap = np.where(unloaded, 0.0, ap)
            alpha_free = np.degrees(phi_free) - theta
            clf, cdf = self.airfoils(alpha_free[..., None])
            st["alpha"] = np.where(unloaded, alpha_free, st["alpha"])
            st["cl"] = np.where(unloaded, clf[..., 0], st["cl"])
            st["cd"] = np.where(unloaded, cdf[..., 0], st["cd"])
            conv = conv | unloaded
            high = high & ~unloaded
        cl, cd = st["cl"], st["cd"]
        s, c = np.sin(phi), np.cos(phi)
        cn = np.where(unloaded, 0.0, cl * c + cd * s)
        cT = np.where(unloaded, 0.0, cl * s - cd * c)
        w = np.sqrt((1.0 - a) ** 2 + ((1.0 + ap) * lr) ** 2)
        with np.errstate(divide="ignore", invalid="ignore"):
            ct_loc = np.where(unloaded, 0.0, local_thrust_coefficient(sig, a, phi, cl, cd))
        dlr = lam[:, None] * self.dr[None, :] / self.radius
        # (3.134) is built on the momentum relations of Method 1 (drag out of the induction);
        # on elements in another state (high-thrust branch, propeller brake, φ outside
        # (0, 90°), drag in the induction) its term is replaced by the element's blade
        # element torque, which (3.134) equals where those relations hold.
        B, R = self.blades, self.radius
        torque_terms = B * lam[:, None] / (np.pi * R**3) * w**2 * self.chord * cT * self.r * \
            self.dr
        use134 = (~unloaded & ~high & (mode != 4) & (phi > 0) & (phi < 0.5 * np.pi)
                  & (not induction_drag))
        cp = power_coefficient(lam, lr, phi, cl, cd, np.where(use134, F, 0.0),
                               d_local_tsr=dlr) + np.sum(np.where(use134, 0.0, torque_terms),
                                                         axis=-1)
        cp_t = np.sum(torque_terms, axis=-1)
        ct_r = B / (np.pi * R**2) * np.sum(w**2 * self.chord * cn * self.dr, axis=-1)
        for name, arr in (("a", a), ("a_prime", ap), ("phi", phi), ("cp", cp)):
            bad = ~np.isfinite(arr)
            if bad.any():
                # never a silent NaN: non-finite values only where flagged
                if name == "cp":
                    raise RuntimeError("BEM: non-finite power coefficient")
                conv = conv & ~bad
        sol = BEMSolution(
            tsr=lam, pitch_deg=pitch, r=self.r, local_tsr=lr, solidity=sig.copy(),
            a=a, a_prime=ap, phi_deg=np.degrees(phi), alpha_deg=np.degrees(phi) - theta,
            cl=cl, cd=cd, F=F, ct_local=ct_loc, converged=conv, high_induction=high,
            propeller_brake=(mode == 4) & ~unloaded, method=method_used, cn=cn, ct=cT, w=w, cp=cp, cp_torque=cp_t, ct_rotor=ct_r)
        if scalar:
            for f in dataclasses.fields(sol):
                v = getattr(sol, f.name)
                if f.name == "r":
                    continue
                if isinstance(v, np.ndarray) and v.ndim == 2:
                    setattr(sol, f.name, v[0])
                elif isinstance(v, np.ndarray) and v.ndim == 1:
                    setattr(sol, f.name, float(v[0]))
        return sol

    def cp(self, tsr, pitch_deg=0.0, method=2, tip_loss=True, induction_drag=False,
           formula="3.134", high_induction="buhl"):
        """Power coefficient at each tip speed ratio (and pitch), all solved at once.

        Parameters
        ----------
        tsr, pitch_deg, method, tip_loss, induction_drag, high_induction
            As for :meth:`solve`.
        formula : {"3.134", "torque"}
            The book's sum (3.134) (default) or the blade element torque
            :math:`C_P = (B\\lambda/\\pi R^3)\\sum_i w_i^2 c_i C_{t,i} r_i\\,\\Delta r_i`.
            They are equal where drag is left out of the induction and no element is in the
            high-induction state.

        Returns
        -------
        numpy.ndarray or float
            C_P [-].  ``solve(...).converged`` says which elements converged.
        """
        sol = self.solve(tsr, pitch_deg, method=method, tip_loss=tip_loss,
                         induction_drag=induction_drag, high_induction=high_induction)
        if formula == "3.134":
            return sol.cp
        if formula == "torque":
            return sol.cp_torque
        raise ValueError("formula must be '3.134' or 'torque'")

    def loads(self, wind_speed, rotor_speed_rpm, pitch_deg=0.0, rho=1.225, method=2,
              tip_loss=True, induction_drag=True, high_induction="buhl"):
        """Dimensional torque, power and thrust from the blade element forces.

        Parameters
        ----------
        wind_speed : array_like
            Free-stream speed U [m/s], > 0.
        rotor_speed_rpm : array_like
            Rotor speed [rpm], > 0 (broadcast against ``wind_speed``).
        pitch_deg : array_like, default 0
            Blade pitch θ_p,0 [deg].
        rho : array_like, default 1.225
            Air density [kg/m³], > 0 (broadcast against ``wind_speed``).
        method, tip_loss, induction_drag, high_induction
            As for :meth:`solve` (by default drag in the induction and Buhl's high-induction
            relation, as in AeroDyn and CCBlade).

        Returns
        -------
        dict
            ``tsr``, ``torque`` [N m], ``power`` [W], ``thrust`` [N], ``cp``, ``ct`` and
            ``solution`` (the :class:`BEMSolution`, non-dimensional).
        """
        U = check_positive("wind_speed", wind_speed)
        n = check_positive("rotor_speed_rpm", rotor_speed_rpm)
        rho = check_positive("rho", rho)
        U, n, p, rho = np.broadcast_arrays(np.atleast_1d(U), np.atleast_1d(n),
                                           np.atleast_1d(as_float_array("pitch_deg", pitch_deg)),
                                           np.atleast_1d(rho))
        omega = n * 2.0 * np.pi / 60.0
        lam = omega * self.radius / U
        sol = self.solve(lam.ravel(), p.ravel(), method=method, tip_loss=tip_loss,
                         induction_drag=induction_drag, high_induction=high_induction)
        q = 0.5 * rho.ravel() * U.ravel() ** 2
        area = np.pi * self.radius**2
        power = sol.cp_torque * q * U.ravel() * area
        torque = power / omega.ravel()
        thrust = sol.ct_rotor * q * area
        return dict(tsr=lam.ravel(), torque=torque, power=power, thrust=thrust,
                    cp=sol.cp_torque, ct=sol.ct_rotor, solution=sol)


def _design_lift_coefficient(foil):
    """C_l at the airfoil's design point, NaN where it has none (no lift, or no method)."""
    design_point = getattr(foil, "design_point", None)
    if design_point is None:
        return np.nan
    try:
        cl = float(design_point().cl)
    except ValueError:          # no table point with C_l > 0: a section without lift
        return np.nan
    return cl if cl > 0 else np.nan


def optimum_relative_wind_angle_np(local_tsr):
    """(3.111) without input checks, for internal use on arrays [rad]."""
    return 2.0 / 3.0 * np.arctan2(1.0, local_tsr)


def _momentum_branch_valid(k, ct_low, high_induction):
    """Where the momentum branch (3.131) holds under the chosen high-induction switch.

    ``k = σ'C_n/(4F sin²φ)`` (so a = k/(1+k)) and ``ct_low``, the C_T,r of (3.130) at that a.
    Book: C_T,r ≤ 0.96, with the tolerance ``_SWITCH_TOL``: the printed branches do not meet
    exactly (at F = 1 the constants join them to 2e-4 in a, and (3.130) carries drag that
    (3.131) leaves out, which moves C_T,r at the junction by about (C_d/C_l) tan(φ) C_T), so
    each branch is accepted up to 0.01 beyond 0.96 and, where both then hold, the solution of
    larger φ is taken.  Buhl: a ≤ 0.4, i.e. k ≤ 0.4/0.6.
    """
    if high_induction == "book":
        return ct_low <= HIGH_THRUST_SWITCH + _SWITCH_TOL
    return k <= (0.4 / 0.6)


def _high_thrust_branch(K, F, high_induction):
    """The high-thrust branch at ``K = σ'C_n/sin²φ``: (a, defined, valid).

    a solves K(1-a)² = C_T(a) with the book's (3.132) or Buhl's relation; ``valid`` is the
    branch's own condition (book: C_T,r > 0.96 within ``_SWITCH_TOL``; Buhl: a ≥ 0.4).
    """
    if high_induction == "book":
        a_h, ok = _high_thrust_root(K, F)
        return a_h, ok, ok & (K * (1.0 - a_h) ** 2 > HIGH_THRUST_SWITCH - _SWITCH_TOL)
    a_h, ok = _buhl_root(K, F)
    return a_h, ok, ok & (a_h >= 0.4)


def _high_thrust_root(K, F):
    """a with K(1-a)² = C_T and a = (1/F)[0.143 + √(0.0203 - 0.6427(0.889 - C_T))].

    Eliminating C_T gives a quadratic in a; on [0.143/F, 1) the left side falls and Glauert's
    empirical C_T rises with a, so there is at most one root there.  Returns (a, found).
    """
    A = F * F - 0.6427 * K
    Bq = -0.286 * F + 2.0 * 0.6427 * K
    C = 0.143**2 - 0.0203 + 0.6427 * 0.889 - 0.6427 * K
    with np.errstate(divide="ignore", invalid="ignore"):
        disc = Bq * Bq - 4.0 * A * C
        sq = np.sqrt(np.maximum(disc, 0.0))
        lin = np.abs(A) < 1e-14
        r1 = np.where(lin, -C / Bq, (-Bq + sq) / (2.0 * A))
        r2 = np.where(lin, np.nan, (-Bq - sq) / (2.0 * A))
    lo = 0.143 / F
    ok1 = (disc >= 0) & (r1 >= lo) & (r1 < 1.0)
    ok2 = (disc >= 0) & (r2 >= lo) & (r2 < 1.0)
    a = np.where(ok1, r1, np.where(ok2, r2, 0.0))
    return a, ok1 | ok2


def _buhl_root(K, F):
    """Root a < 1 of K(1-a)² = 8/9 + (4F - 40/9)a + (50/9 - 4F)a² (Buhl 2005).

    Returns (a, defined): the root is continued below a = 0.4 (where the relation does not
    apply) so that the residual has no artificial end; validity (a ≥ 0.4) is checked by the
    caller.  The quadratic A a² + B a + C (A = 50/9 - 4F - K) equals 2 at a = 1 whatever K
    and F: for A < 0 exactly one root lies below 1, the smaller; for A > 0 both lie on the
    same side and the larger continues the branch.  Both are (-B + √D)/(2A), written as
    2C/(-B - √D), finite as A → 0.
    """
    A = 50.0 / 9.0 - 4.0 * F - K
    Bq = 4.0 * F - 40.0 / 9.0 + 2.0 * K
    C = 8.0 / 9.0 - K
    disc = Bq * Bq - 4.0 * A * C
    with np.errstate(divide="ignore", invalid="ignore"):
        a = 2.0 * C / (-Bq - np.sqrt(np.maximum(disc, 0.0)))
    ok = (disc >= 0) & np.isfinite(a) & (a < 1.0)
    return np.where(ok, a, 0.0), ok


def _buhl_a_from_ct(ct, F):
    """a from Buhl's C_T(a) for C_T > 0.96F (the root ≥ 0.4)."""
    A = 50.0 / 9.0 - 4.0 * F
    Bq = 4.0 * F - 40.0 / 9.0
    C = 8.0 / 9.0 - ct
    disc = np.maximum(Bq * Bq - 4.0 * A * C, 0.0)
    return (-Bq + np.sqrt(disc)) / (2.0 * A)


def method1_graphical_solution(rotor: Rotor, element: int, tsr, pitch_deg=0.0, tip_loss=True,
                               alpha_deg=None):
    """Data of the graphical solution of Method 1 for one element (Figure 3.30).

    Parameters
    ----------
    rotor : Rotor
    element : int
        Index of the element, 0 to ``rotor.n_elements - 1``.
    tsr : float
        Tip speed ratio λ, > 0.
    pitch_deg : float
        Blade pitch θ_p,0 [deg].
    tip_loss : bool
        With F from the converged solution (held fixed along the curve).
    alpha_deg : array_like, optional
        Angles of attack for the curves (default −5° to 20°).

    Returns
    -------
    dict
        ``alpha_deg``, ``cl_airfoil`` (the airfoil's C_l), ``cl_required`` ((3.117) with
        (3.119) and the converged F), and the solution ``alpha_i``, ``cl_i``, ``a_i``, ``F``.
    """
    alpha = np.linspace(-5.0, 20.0, 501) if alpha_deg is None else as_float_array(
        "alpha_deg", alpha_deg)
    i = int(check_range("element", element, 0, rotor.n_elements - 1))
    if i != element:
        raise ValueError(f"element must be an integer index, got {element!r}")
    sol = rotor.solve(float(tsr), pitch_deg, method=1, tip_loss=tip_loss)
    lr = float(sol.local_tsr[i])
    theta = rotor.twist_deg[i] + float(pitch_deg)
    phi = np.radians(relative_wind_angle(alpha, rotor.twist_deg[i], pitch_deg))
    foil = rotor.airfoils.items[i]
    req = required_lift_coefficient(phi, lr, rotor.solidity[i], float(sol.F[i]))
    return dict(alpha_deg=alpha, cl_airfoil=np.asarray(foil.cl(alpha)), cl_required=req,
                alpha_i=float(sol.alpha_deg[i]), cl_i=float(sol.cl[i]), a_i=float(sol.a[i]),
                F=float(sol.F[i]), local_tsr=lr, section_pitch_deg=theta,
                method=int(sol.method[i]))
