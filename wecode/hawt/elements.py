"""The element equations of blade element momentum theory, Section 3.10.1.3, (3.117)-(3.136).

Each registered equation is written once, as a numpy **kernel** (no input checks, broadcasting
over elements and operating points), and has a public function that checks its inputs,
documents the units and calls the kernel (``implements(..., kernel=...)`` records it, so that
``wecode.equation_info("3.131").kernel`` is the code the solvers run).  The solvers of
:mod:`wecode.hawt.bem` (bracketed, Method 1, the fixed point, the simplified method) are built
from these kernels; none of the formulas is written a second time.

The kernels live in the private module ``_element_kernels``.  Import chain of the topic: the
element equations (``_element_kernels``, this module) → ``_bem_kernel`` (the element residual
and outputs) → ``_bem_solve`` (the methods) → :mod:`wecode.hawt.bem` (``Rotor`` and its
results).

References
----------
Manwell, J. F., McGowan, J. G., Rogers, A. L. (2009) *Wind Energy Explained*, 2nd ed., Wiley,
Section 3.10.1.3.
"""
from __future__ import annotations


import numpy as np

from .._registry import implements
from .._validation import as_float_array, check_positive, check_range, scalar_or_array
from ._checks import check_angle_deg, check_blades
from ._element_kernels import (_local_solidity, _required_lift_coefficient,
                              _relative_wind_angle_deg, _angle_of_attack_deg, _tip_loss_factor,
                              _initial_axial_induction,
                              _initial_angular_induction, _relative_wind_angle_from_induction,
                              _local_thrust_coefficient, _axial_induction,
                              _axial_induction_high_thrust, _angular_induction,
                              _power_coefficient, _equal_element_local_speed_ratio_step,
                              _power_coefficient_equal_elements)


__all__ = ["local_solidity", "required_lift_coefficient", "relative_wind_angle_deg",
           "tip_loss_factor", "axial_induction_final", "initial_axial_induction",
           "initial_angular_induction", "relative_wind_angle_from_induction",
           "angle_of_attack_deg", "local_thrust_coefficient", "axial_induction",
           "axial_induction_high_thrust", "angular_induction", "power_coefficient",
           "equal_element_local_speed_ratio_step", "power_coefficient_equal_elements"]


# ------------------------------------------------------------------ public functions

@implements("3.118", "Local solidity", r"\sigma'_i = \frac{B c_i}{2\pi r_i}", kernel=_local_solidity)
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
    b = check_blades(blades)
    c = check_positive("chord", chord)
    rr = check_positive("r", r)
    return _local_solidity(b, c, rr)


@implements("3.117", "Lift coefficient required by momentum and blade element theory (Method 1)",
            r"C_{l,i} = \frac{4F_i\sin\varphi_i}{\sigma'_i}\, "
            r"\frac{\cos\varphi_i - \lambda_{r,i}\sin\varphi_i} "
            r"{\sin\varphi_i + \lambda_{r,i}\cos\varphi_i}", kernel=_required_lift_coefficient)
def required_lift_coefficient(phi, local_tsr, solidity, tip_loss_factor=1.0):
    r"""Lift coefficient that satisfies momentum and blade element theory at φ, Eq. (3.117).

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
    tip_loss_factor : array_like, default 1
        Tip loss factor F [-].
    """
    F = tip_loss_factor
    ph = as_float_array("phi", phi)
    return _required_lift_coefficient(np.sin(ph), np.cos(ph),
                                      as_float_array("local_tsr", local_tsr),
                                      check_positive("solidity", solidity),
                                      check_range("tip_loss_factor", F, 0.0, 1.0))


@implements("3.119", "Relative wind angle from angle of attack, twist and tip pitch",
            r"\varphi_i = \alpha_i + \theta_{T,i} + \theta_{p,0}", kernel=_relative_wind_angle_deg)
@implements("3.123", "Next estimate of the relative wind angle (Method 1)",
            r"\varphi_{i,j+1} = \theta_{p,i} + \alpha_{i,j}", kernel=_relative_wind_angle_deg)
def relative_wind_angle_deg(alpha_deg, twist_deg, pitch_deg=0.0):
    r"""Angle of the relative wind :math:`\varphi = \alpha + \theta_T + \theta_{p,0}` [deg].

    Eq. (3.119); with the section pitch :math:`\theta_{p,i} = \theta_{T,i} + \theta_{p,0}`
    it is also the update (3.123) of Method 1, :math:`\varphi_{j+1} = \theta_{p,i} + \alpha_j`.
    """
    return _relative_wind_angle_deg(as_float_array("alpha_deg", alpha_deg),
                                    check_angle_deg("twist_deg", twist_deg)
                                    + check_angle_deg("pitch_deg", pitch_deg))


@implements("3.129", "Angle of attack from the relative wind angle and the section pitch",
            r"\alpha_{i,j} = \varphi_{i,j} - \theta_{p,i}", kernel=_angle_of_attack_deg)
def angle_of_attack_deg(phi_deg, twist_deg, pitch_deg=0.0):
    r"""Angle of attack :math:`\alpha = \varphi - \theta_{p,i}` with
    :math:`\theta_{p,i} = \theta_{T,i} + \theta_{p,0}`, Eq. (3.129) [deg]."""
    return _angle_of_attack_deg(as_float_array("phi_deg", phi_deg),
                                check_angle_deg("twist_deg", twist_deg)
                                + check_angle_deg("pitch_deg", pitch_deg))




@implements("3.120", "Prandtl tip loss factor",
            r"\begin{aligned} "
            r"F_i &= \frac{2}{\pi}\cos^{-1}\!\left[\exp(-f_i)\right], \\ "
            r"f_i &= \frac{(B/2)\,[1 - r_i/R]}{(r_i/R)\sin\varphi_i} "
            r"\end{aligned}", kernel=_tip_loss_factor)
@implements("3.122", "Tip loss factor for the next iteration (Method 1)",
            r"\begin{aligned} "
            r"F_{i,j} &= \frac{2}{\pi}\cos^{-1}\!\left[\exp(-f_{i,j})\right], \\ "
            r"f_{i,j} &= \frac{(B/2)\,[1 - r_i/R]}{(r_i/R)\sin\varphi_{i,j}} "
            r"\end{aligned}", kernel=_tip_loss_factor)
@implements("3.128", "Tip loss factor in the iteration of Method 2",
            r"\begin{aligned} "
            r"F_{i,j} &= \frac{2}{\pi}\cos^{-1}\!\left[\exp(-f_{i,j})\right], \\ "
            r"f_{i,j} &= \frac{(B/2)\,[1 - r_i/R]}{(r_i/R)\sin\varphi_{i,j}} "
            r"\end{aligned}", kernel=_tip_loss_factor)
def tip_loss_factor(blades, r_over_R, phi):
    r"""Prandtl tip loss factor, Eqs. (3.120), (3.122), (3.128).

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
        The absolute value of sin φ is used so the factor is also defined for φ < 0.
    """
    b = check_blades(blades)
    x = check_range("r_over_R", r_over_R, 0.0, 1.0, low_inclusive=False)
    return _tip_loss_factor(b, x, np.sin(as_float_array("phi", phi)))


@implements("3.125", "First estimate of the axial induction factor (Method 2)",
            r"a_{i,1} = \frac{1}{1 + 4\sin^2\varphi_{i,1}\,/\, "
            r"(\sigma'_i C_{l,\mathrm{design}}\cos\varphi_{i,1})}", kernel=_initial_axial_induction)
def initial_axial_induction(phi, solidity, cl_design):
    r"""Starting value of a for Method 2 from the design condition, Eq. (3.125)."""
    ph = as_float_array("phi", phi)
    return _initial_axial_induction(np.sin(ph), np.cos(ph),
                                    check_positive("solidity", solidity),
                                    as_float_array("cl_design", cl_design))


@implements("3.126", "First estimate of the angular induction factor (Method 2)",
            r"a'_{i,1} = \frac{1 - 3a_{i,1}}{4a_{i,1} - 1}", kernel=_initial_angular_induction)
def initial_angular_induction(a):
    r"""Starting value of a' for Method 2, :math:`a' = (1-3a)/(4a-1)`, Eq. (3.126).

    The optimum-rotor relation of Section 3.3 (1/4 < a < 1/3 gives a' > 0)."""
    a = as_float_array("a", a)
    if np.any(a == 0.25):
        raise ValueError("a must not be 1/4, where (3.126) is singular")
    return _initial_angular_induction(a)


@implements("3.127", "Relative wind angle from the induction factors",
            r"\begin{aligned} "
            r"\tan\varphi_{i,j} &= \frac{U(1-a_{i,j})}{\Omega r(1+a'_{i,j})} \\ "
            r"&= \frac{1 - a_{i,j}}{(1 + a'_{i,j})\lambda_{r,i}} "
            r"\end{aligned}", kernel=_relative_wind_angle_from_induction)
def relative_wind_angle_from_induction(a, a_prime, local_tsr):
    r"""Angle of the relative wind from the velocity triangle, Eq. (3.127) [rad].

    :math:`\tan\varphi = U(1-a)/(\Omega r(1+a')) = (1-a)/((1+a')\lambda_r)`; evaluated with
    ``arctan2`` so that the quadrant is right for any signs.
    """
    return _relative_wind_angle_from_induction(as_float_array("a", a),
                                               as_float_array("a_prime", a_prime),
                                               as_float_array("local_tsr", local_tsr))


@implements("3.130", "Local thrust coefficient",
            r"\begin{aligned} "
            r"C_{T_r,i,j} = {} & \frac{\sigma'_i (1-a_{i,j})^2}{\sin^2\varphi_{i,j}} \\ "
            r"& \times (C_{l,i,j}\cos\varphi_{i,j} + C_{d,i,j}\sin\varphi_{i,j}) "
            r"\end{aligned}", kernel=_local_thrust_coefficient)
def local_thrust_coefficient(solidity, a, phi, cl, cd):
    r"""Local thrust coefficient from blade element theory, Eq. (3.130).

    The element thrust :math:`dT = B\tfrac12\rho U_{rel}^2(C_l\cos\varphi + C_d\sin\varphi)c\,dr`
    with :math:`U_{rel} = U(1-a)/\sin\varphi`, normalised by :math:`\tfrac12\rho U^2 2\pi r\,dr`.
    """
    ph = as_float_array("phi", phi)
    return _local_thrust_coefficient(check_positive("solidity", solidity), as_float_array("a", a),
                                     np.sin(ph), np.cos(ph), as_float_array("cl", cl),
                                     as_float_array("cd", cd))


@implements("3.131", "Axial induction factor from momentum with tip loss (C_T < 0.96)",
            r"a_{i,j+1} = \frac{1}{1 + 4F_{i,j}\sin^2\varphi_{i,j}\,/\, "
            r"(\sigma'_i C_{l,i,j}\cos\varphi_{i,j})}", kernel=_axial_induction)
def axial_induction(phi, solidity, cl, tip_loss_factor=1.0):
    r"""Axial induction factor from momentum and blade element theory, Eq. (3.131).

    written as :math:`\sigma'C_l\cos\varphi/(\sigma'C_l\cos\varphi + 4F\sin^2\varphi)`, which
    is finite for C_l = 0.  The same form (with F) ends Method 1; see the errata.
    """
    F = tip_loss_factor
    ph = as_float_array("phi", phi)
    return _axial_induction(np.sin(ph), np.cos(ph), check_positive("solidity", solidity),
                            as_float_array("cl", cl), check_range("tip_loss_factor", F, 0.0, 1.0))


#: Name used in Method 1, where the book prints the same relation (without F, see errata).
axial_induction_final = axial_induction


@implements("3.132", "Axial induction factor in the high-thrust (turbulent wake) state",
            r"\begin{aligned} "
            r"a_{i,j+1} &= \frac{1}{F_{i,j}}\left[0.143 + \sqrt{s_{i,j}}\right], \\ "
            r"s_{i,j} &= 0.0203 - 0.6427\,(0.889 - C_{T_r,i,j}) "
            r"\end{aligned}", kernel=_axial_induction_high_thrust)
def axial_induction_high_thrust(ct_local, tip_loss_factor=1.0):
    r"""Axial induction from Glauert's empirical thrust relation with tip loss, Eq. (3.132).

    Used where :math:`C_{T_r} > 0.96`.  At F = 1 and C_T = 0.96 it gives a = 0.3998, where
    momentum theory :math:`C_T = 4a(1-a)` gives 0.4: the two branches meet (nearly) there.

    Parameters
    ----------
    ct_local : array_like
        Local thrust coefficient C_T,r [-], ≥ 0.857 (where the root is real).
    tip_loss_factor : array_like, default 1
        F [-], in (0, 1].
    """
    F = tip_loss_factor
    ct = as_float_array("ct_local", ct_local)
    if np.any(0.0203 - 0.6427 * (0.889 - ct) < 0):
        raise ValueError("ct_local must be >= 0.8574 for (3.132) to be real")
    return _axial_induction_high_thrust(ct, check_range("tip_loss_factor", F, 0.0, 1.0,
                                                        low_inclusive=False))


@implements("3.133", "Angular induction factor",
            r"a'_{i,j+1} = \left[\frac{4F_{i,j}\cos\varphi_{i,j}}{\sigma'_i C_{l,i,j}} - 1"
            r"\right]^{-1}", kernel=_angular_induction)
def angular_induction(phi, solidity, cl, tip_loss_factor=1.0):
    r"""Angular induction factor, Eq. (3.133)."""
    F = tip_loss_factor
    ph = as_float_array("phi", phi)
    return _angular_induction(np.sin(ph), np.cos(ph), check_positive("solidity", solidity),
                              as_float_array("cl", cl), check_range("tip_loss_factor", F, 0.0, 1.0))


@implements("3.134", "Power coefficient as a sum over blade elements",
            r"\begin{aligned} "
            r"C_P = \frac{8\,\Delta\lambda_r}{\lambda^2}\sum_{i=1}^{N} & F_i\sin^2\varphi_i "
            r"\\ "
            r"& \times (\cos\varphi_i - \lambda_{r,i}\sin\varphi_i) \\ "
            r"& \times (\sin\varphi_i + \lambda_{r,i}\cos\varphi_i) \\ "
            r"& \times \left[1 - \frac{C_d}{C_l}\cot\varphi_i\right]\lambda_{r,i}^2 "
            r"\end{aligned}", kernel=_power_coefficient)
def power_coefficient(tsr, local_tsr, phi, cl, cd, tip_loss_factor=1.0, d_local_tsr=None):
    r"""Power coefficient from the element solution, Eq. (3.134).

    a midpoint sum of :math:`C_P = (8/\lambda^2)\int F a'(1-a)\lambda_r^3[1-(C_d/C_l)\cot
    \varphi]\,d\lambda_r` with a and a' of Method 1.  The last axis is the element axis.

    Parameters
    ----------
    tsr : array_like
        λ [-], > 0, one per operating point (broadcast against the leading axes).
    local_tsr, phi, cl, cd, tip_loss_factor : array_like
        Element values (φ in rad), last axis = elements.
    d_local_tsr : array_like, optional
        Δλ_r per element (λ Δr/R); default λ/N with N the number of elements, (3.135).

    Returns
    -------
    numpy.ndarray or float
        C_P [-].  An element with C_l = 0 carries no lift, and (3.117) makes its first factors
        zero with it; its drag term is taken as zero instead of 0/0.
    """
    F = tip_loss_factor
    lam = check_positive("tsr", tsr)
    lr = as_float_array("local_tsr", local_tsr)
    n = lr.shape[-1]
    lam_b = lam[..., None] if lam.ndim else lam
    dlr = lam_b / n if d_local_tsr is None else as_float_array("d_local_tsr", d_local_tsr)
    ph = as_float_array("phi", phi)
    return scalar_or_array(_power_coefficient(lam, lr, np.sin(ph), np.cos(ph),
                                              as_float_array("cl", cl), as_float_array("cd", cd),
                                              check_range("tip_loss_factor", F, 0.0, 1.0), dlr))


@implements("3.135", "Local speed ratio step of N equal elements", r"\Delta\lambda_r = \lambda_{r,i} - \lambda_{r,i-1} = \lambda/N", kernel=_equal_element_local_speed_ratio_step)
def equal_element_local_speed_ratio_step(tsr, n_elements):
    r""":math:`\Delta\lambda_r = \lambda_{r,i} - \lambda_{r,i-1} = \lambda/N`, Eq. (3.135), for
    hub plus blade divided into N equal elements."""
    return _equal_element_local_speed_ratio_step(
        check_positive("tsr", tsr), float(check_range("n_elements", n_elements, 1)))


@implements("3.136", "Power coefficient with N equal elements from the first airfoil element k",
            r"\begin{aligned} "
            r"C_P = \frac{8}{\lambda N}\sum_{i=k}^{N} & F_i\sin^2\varphi_i \\ "
            r"& \times (\cos\varphi_i - \lambda_{r,i}\sin\varphi_i) \\ "
            r"& \times (\sin\varphi_i + \lambda_{r,i}\cos\varphi_i) \\ "
            r"& \times \left[1 - \frac{C_d}{C_l}\cot\varphi_i\right]\lambda_{r,i}^2 "
            r"\end{aligned}", kernel=_power_coefficient_equal_elements)
def power_coefficient_equal_elements(tsr, local_tsr, phi, cl, cd, tip_loss_factor=1.0,
                                     n_elements=None):
    r"""Power coefficient with hub plus blade in N equal elements, Eq. (3.136).

    The arrays hold the blade elements k…N only (those with an airfoil); ``n_elements`` is N,
    the count including the hub elements (default: the number of elements given, k = 1).
    It is (3.134) with Δλ_r = λ/N from (3.135).
    """
    F = tip_loss_factor
    lr = as_float_array("local_tsr", local_tsr)
    n = lr.shape[-1] if n_elements is None else n_elements
    ph = as_float_array("phi", phi)
    return scalar_or_array(_power_coefficient_equal_elements(
        check_positive("tsr", tsr), lr, np.sin(ph), np.cos(ph), as_float_array("cl", cl),
        as_float_array("cd", cd), check_range("tip_loss_factor", F, 0.0, 1.0),
        float(check_range("n_elements", n, 1))))


