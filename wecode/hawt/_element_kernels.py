"""Kernels of the element equations (3.111), (3.117)-(3.136): numpy, no input checks, broadcasting.

Private to ``wecode.hawt``: the registered public functions of :mod:`wecode.hawt.elements` (and
``optimum_relative_wind_angle`` of :mod:`wecode.hawt.design`) check their inputs and call these;
the solvers (``_bem_kernel``, ``_bem_solve``, :mod:`wecode.hawt.simplified`) compose them.
``wecode.equation_info(number).kernel`` is the function here.  This module imports nothing of
wecode: it is the first link of the topic's chain, kernels → element residual → methods → rotor.
"""
from __future__ import annotations

import numpy as np


def _local_solidity(blades, chord, r):
    """(3.118) σ' = Bc/(2πr)."""
    return blades * chord / (2.0 * np.pi * r)


# The kernels of relations in φ take sin φ and cos φ (``s``, ``c``), computed once per trial φ
# by the solvers for all the element relations.

def _required_lift_coefficient(s, c, local_tsr, solidity, tip_loss_factor):
    """(3.117) C_l = 4F sinφ (cosφ − λ_r sinφ)/(σ'(sinφ + λ_r cosφ))."""
    return 4.0 * tip_loss_factor * s * (c - local_tsr * s) / (solidity * (s + local_tsr * c))


def _relative_wind_angle_deg(alpha_deg, section_pitch_deg):
    """(3.119), (3.123) φ = α + θ_p,i [deg] (θ_p,i = θ_T,i + θ_p,0)."""
    return alpha_deg + section_pitch_deg


def _angle_of_attack_deg(phi_deg, section_pitch_deg):
    """(3.129) α = φ − θ_p,i [deg]."""
    return phi_deg - section_pitch_deg


def _tip_loss_factor(blades, r_over_R, s):
    """(3.120), (3.122), (3.128) Prandtl's F from s = sin φ; |sin φ| so that φ < 0 works too;
    F = 0 at r = R."""
    s = np.abs(s)
    num = 0.5 * blades * (1.0 - r_over_R)
    with np.errstate(divide="ignore", invalid="ignore"):
        f = np.where(num > 0, num / (r_over_R * s), 0.0)   # 0/0 at the tip -> 0 (F = 0)
    return 2.0 / np.pi * np.arccos(np.exp(-f))


def optimum_relative_wind_angle_kernel(local_tsr):
    """(3.111), (3.121), (3.124) φ = (2/3) atan(1/λ_r) [rad] (kernel of
    :func:`wecode.hawt.optimum_relative_wind_angle`)."""
    return 2.0 / 3.0 * np.arctan2(1.0, local_tsr)


def _initial_axial_induction(s, c, solidity, cl_design):
    """(3.125) a₁ = [1 + 4 sin²φ₁/(σ' C_l,design cos φ₁)]⁻¹."""
    num = solidity * cl_design * c
    return num / (num + 4.0 * s * s)


def _initial_angular_induction(a):
    """(3.126) a′₁ = (1 − 3a₁)/(4a₁ − 1)."""
    return (1.0 - 3.0 * a) / (4.0 * a - 1.0)


def _relative_wind_angle_from_induction(a, a_prime, local_tsr):
    """(3.127) tan φ = (1 − a)/((1 + a′)λ_r), by arctan2 (the quadrant of the triangle)."""
    return np.arctan2(1.0 - a, (1.0 + a_prime) * local_tsr)


def _local_thrust_coefficient(solidity, a, s, c, cl, cd):
    """(3.130) C_T,r = σ'(1 − a)²(C_l cos φ + C_d sin φ)/sin²φ."""
    return solidity * (1.0 - a) ** 2 * (cl * c + cd * s) / s**2


def _axial_induction(s, c, solidity, cl, tip_loss_factor, cd=0.0):
    """(3.131) a = σ'C_n/(σ'C_n + 4F sin²φ), C_n = C_l cos φ (+ C_d sin φ with drag)."""
    num = solidity * (cl * c + cd * s)
    return num / (num + 4.0 * tip_loss_factor * s * s)


def _axial_induction_high_thrust(ct_local, tip_loss_factor):
    """(3.132) a = (1/F)[0.143 + √(0.0203 − 0.6427(0.889 − C_T,r))] (root clipped at 0)."""
    arg = 0.0203 - 0.6427 * (0.889 - ct_local)
    return (0.143 + np.sqrt(np.maximum(arg, 0.0))) / tip_loss_factor


def _angular_induction(s, c, solidity, cl, tip_loss_factor, cd=0.0):
    """(3.133) a′ = σ'C_t/(4F sinφ cosφ − σ'C_t), C_t = C_l sin φ (− C_d cos φ with drag).

    At C_d = 0 it is the book's [4F cos φ/(σ'C_l) − 1]⁻¹ multiplied through by sin φ (finite
    where C_l = 0)."""
    num = solidity * (cl * s - cd * c)
    return num / (4.0 * tip_loss_factor * s * c - num)


def _power_coefficient(tsr, local_tsr, s, c, cl, cd, tip_loss_factor, d_local_tsr):
    """(3.134) C_P = (8/λ²) Σ Δλ_r F sin²φ (cosφ − λ_r sinφ)(sinφ + λ_r cosφ)[1 − (C_d/C_l)cotφ]λ_r².

    The last axis is the element axis; ``tsr`` has the leading shape; the drag term of an
    element with C_l = 0 is taken as zero."""
    ratio = np.divide(cd, cl, out=np.zeros(np.broadcast(cd, cl).shape), where=cl != 0)
    term = tip_loss_factor * s**2 * (c - local_tsr * s) * (s + local_tsr * c) * \
        (1.0 - ratio * c / s) * local_tsr**2
    return 8.0 / tsr**2 * np.sum(d_local_tsr * term, axis=-1)


def _equal_element_local_speed_ratio_step(tsr, n_elements):
    """(3.135) Δλ_r = λ/N."""
    return tsr / n_elements


def _power_coefficient_equal_elements(tsr, local_tsr, s, c, cl, cd, tip_loss_factor,
                                      n_elements):
    """(3.136): (3.134) with the step (3.135)."""
    step = _equal_element_local_speed_ratio_step(tsr, n_elements)
    step = step[..., None] if np.ndim(step) else step
    return _power_coefficient(tsr, local_tsr, s, c, cl, cd, tip_loss_factor, step)
