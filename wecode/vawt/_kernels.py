"""The numpy kernels of the stream tube equations (3.146)-(3.164), (3.175)-(3.178).

Each kernel computes one registered equation, without input checks, for any broadcastable
shapes; the public function of the equation (``wecode.vawt.<name>``) checks its inputs and calls
it, and the solvers :func:`wecode.vawt.single_streamtube` and
:func:`wecode.vawt.multiple_streamtube` are composed of these kernels, so that
``wecode.equation_info("3.147").kernel`` is the code that runs inside them.

Arguments are the equations' symbols: ``phi`` the azimuth φ [rad], ``lam`` the tip speed ratio
λ, ``a`` the induction factor, ``sigma`` the solidity Bc/R, ``rho`` the air density; an
``airfoil`` is any object with ``cl(alpha_deg)`` and ``cd(alpha_deg)``.  An integral over the
revolution is the mean over the azimuth nodes ``phi`` on the last axis (the periodic
trapezoidal rule; nodes from :func:`wecode.vawt._common.periodic_azimuth`).
"""
from __future__ import annotations

import numpy as np

from ._common import coefficients, lift, lift_inplace


# --------------------------------------------------------------------------- airfoil
def symmetric_lift(alpha, cl_alpha_per_rad):
    """(3.165): C_l = C_l,α α (α in the unit of the slope's inverse)."""
    return cl_alpha_per_rad * alpha


def constant_drag(alpha, cd0):
    """(3.171): C_d = C_d,0 with the shape of ``alpha``."""
    return np.full(np.shape(alpha), cd0)


# --------------------------------------------------------------------------- kinematics
def relative_velocity(phi, blade_speed, wind_speed, a):
    """(3.146): U_rel [m/s] = U times (3.147) at λ = ΩR/U."""
    return wind_speed * relative_velocity_ratio(phi, blade_speed / wind_speed, a)


def relative_velocity_ratio(phi, lam, a):
    """(3.147): U_rel/U = √({λ + (1−a) sin φ}² + {(1−a) cos φ}²)."""
    b = 1.0 - a
    s = lam + b * np.sin(phi)
    n = b * np.cos(phi)
    return np.sqrt(s * s + n * n)


def relative_velocity_ratio_high_tsr(phi, lam, a):
    """(3.148): U_rel/U ≈ λ + (1−a) sin φ."""
    return lam + (1.0 - a) * np.sin(phi)


def angle_of_attack(phi, lam, a):
    """(3.149): α [rad] = tan⁻¹[(1−a) cos φ / (λ + (1−a) sin φ)], as ``arctan2``."""
    b = 1.0 - a
    return np.arctan2(b * np.cos(phi), lam + b * np.sin(phi))


def angle_of_attack_high_tsr(phi, lam, a):
    """(3.150): α ≈ (1−a) cos φ / λ [rad]."""
    return (1.0 - a) * np.cos(phi) / lam


# --------------------------------------------------------------------------- momentum
def velocity_change(wind_speed, a):
    """(3.151): ΔU = U − U(1−2a) [m/s]."""
    return wind_speed - wind_speed * (1.0 - 2.0 * a)


def streamwise_force_from_momentum(mass_flow, velocity_change):
    """(3.152): F̃_D = ṁ ΔU [N/m]."""
    return mass_flow * velocity_change


def mass_flow_per_height(radius, wind_speed, a, rho):
    """(3.153): ṁ = ρ 2R U(1−a) [kg/(m s)]."""
    return rho * 2.0 * radius * wind_speed * (1.0 - a)


def momentum_streamwise_force(radius, wind_speed, a, rho):
    """(3.154): F̃_D = 4Rρ a(1−a) U² [N/m]."""
    return 4.0 * radius * rho * a * (1.0 - a) * wind_speed**2


def lift_streamwise_coefficient(phi, lam, a, airfoil):
    """(U_rel/U)² C_l cos(α + φ): the lift on ½ρU²c per unit length, in the wind direction.

    The integrand of (3.155)-(3.156) and (3.176)-(3.178), with U_rel/U from (3.147) and α from
    (3.149).
    """
    alpha = angle_of_attack(phi, lam, a)
    r = relative_velocity_ratio(phi, lam, a)
    return r * r * lift(airfoil, alpha) * np.cos(alpha + phi)


def blade_element_streamwise_force(wind_speed, lam, a, blades, chord, airfoil, rho, phi):
    """(3.155): F̃_D = (B/2π) ∫ ½ρU_rel²c C_l cos(α+φ) dφ [N/m], over the nodes ``phi``.

    ``lam`` and ``a`` broadcast against ``phi`` on the last axis (shape (..., 1)); the other
    arguments against the result, shape (...).  So in (3.156) and (3.164).
    """
    mean = np.mean(lift_streamwise_coefficient(phi, lam, a, airfoil), axis=-1)
    return blades * 0.5 * rho * wind_speed**2 * chord * mean


def blade_element_induction_term(lam, a, sigma, airfoil, phi):
    """(3.156): (σ/8)(1/2π) ∫ (U_rel/U)² C_l cos(α+φ) dφ, the right side of a(1−a) = …"""
    return sigma / 8.0 * np.mean(lift_streamwise_coefficient(phi, lam, a, airfoil), axis=-1)


def azimuth_trig(phi):
    """(sin φ, cos φ, cos²φ) of the azimuth nodes, for :func:`induction_from_y`."""
    sin_phi, cos_phi = np.sin(phi), np.cos(phi)
    return sin_phi, cos_phi, cos_phi * cos_phi


def induction_from_y(y, sigma, airfoil, phi, trig=None):
    """(3.157): a from 1/(1−a) = 1 + (σ/8)(1/2π) ∫ {(y+sin φ)² + cos²φ} C_l cos(φ+α) dφ.

    With α = tan⁻¹[cos φ/(y + sin φ)], r² = (y + sin φ)² + cos²φ, sin α = cos φ/r and
    cos α = (y + sin φ)/r, the integrand r² C_l cos(φ + α) is r C_l y cos φ; that form is
    evaluated (in place: this is the single stream tube solver's residual).  ``y`` any shape,
    ``phi`` the 1-D azimuth nodes; ``trig``, optional, is :func:`azimuth_trig` of ``phi``
    (a solver computes it once).
    """
    y = np.asarray(y, dtype=float)[..., None]
    sin_phi, cos_phi, cos2_phi = azimuth_trig(phi) if trig is None else trig
    s = y + sin_phi
    r = s * s
    r += cos2_phi
    np.sqrt(r, out=r)
    r *= lift_inplace(airfoil, np.arctan2(cos_phi, s))
    integral = (r @ cos_phi) * (y[..., 0] / phi.size)   # mean over the revolution
    return 1.0 - 1.0 / (1.0 + sigma / 8.0 * integral)


def tsr_from_y(y, a):
    """(3.158): λ = y(1−a)."""
    return y * (1.0 - a)


# --------------------------------------------------------------------------- power
def mean_power(rotor_speed, torque):
    """(3.159): P = Ω (1/2π) ∫ Q dφ [W], Q sampled on the last axis."""
    return rotor_speed * np.mean(torque, axis=-1)


def tangential_force_per_length(relative_speed, chord, alpha, cl, cd, rho):
    """(3.160): F̃_T = ½ρU_rel²c (C_l sin α − C_d cos α) [N/m]."""
    return 0.5 * rho * relative_speed**2 * chord * (cl * np.sin(alpha) - cd * np.cos(alpha))


def torque_from_tangential_force(tangential_force, radius, height, blades):
    """(3.161), corrected: Q = B R H F̃_T [N m]."""
    return blades * radius * height * tangential_force


def tangential_force_coefficient(phi, lam, a, airfoil):
    """(U_rel/U)² (C_l sin α − C_d cos α): (3.160) on ½ρU²c (U = c = 1, ρ = 2), the integrand
    of (3.162) and (3.164)."""
    alpha = angle_of_attack(phi, lam, a)
    cl, cd = coefficients(airfoil, alpha)
    return tangential_force_per_length(relative_velocity_ratio(phi, lam, a), 1.0, alpha, cl, cd,
                                       2.0)


def straight_blade_power(rotor_speed, radius, height, blades, chord, wind_speed, a, airfoil,
                         rho, phi):
    """(3.162): P = ΩRH (Bc/2π) ∫ ½ρU_rel² (C_l sin α − C_d cos α) dφ [W].

    Composed as printed: (3.159) of the torque (3.161) of the force (3.160) at each node.
    Every argument but ``phi`` (the nodes, 1-D) has the shape of the result.
    """
    rotor_speed, radius, height, blades, chord, wind_speed, a, rho = (
        np.asarray(v, dtype=float)[..., None]
        for v in (rotor_speed, radius, height, blades, chord, wind_speed, a, rho))
    lam = rotor_speed * radius / wind_speed
    alpha = angle_of_attack(phi, lam, a)
    cl, cd = coefficients(airfoil, alpha)
    force = tangential_force_per_length(wind_speed * relative_velocity_ratio(phi, lam, a),
                                        chord, alpha, cl, cd, rho)
    torque = torque_from_tangential_force(force, radius, height, blades)
    return mean_power(rotor_speed[..., 0], torque)


def power_coefficient_from_power(power, radius, height, wind_speed, rho):
    """(3.163): C_P = P / (½ρ 2RH U³)."""
    return power / (0.5 * rho * 2.0 * radius * height * wind_speed**3)


def single_streamtube_power_coefficient(lam, a, sigma, airfoil, phi):
    """(3.164): C_P = (λ/4π)(Bc/R) ∫ (U_rel/U)² (C_l sin α − C_d cos α) dφ.

    The printed C_l sin α (1 − C_d/(C_l tan α)) is evaluated as C_l sin α − C_d cos α (no 0/0).
    ``a`` may differ from node to node (the multiple stream tube's crossings).
    """
    return sigma / 2.0 * np.mean(lam * tangential_force_coefficient(phi, lam, a, airfoil),
                                 axis=-1)


# --------------------------------------------------------------------------- multiple tubes
def streamtube_momentum_force(phi, delta_phi, radius, wind_speed, a, rho):
    """(3.175): ΔF̃_D = R|cos φ|Δφ ρ 2a(1−a)U² [N/m]."""
    return radius * np.abs(np.cos(phi)) * delta_phi * rho * 2.0 * a * (1.0 - a) * wind_speed**2


def blade_pass_force_estimate(phi, delta_phi, wind_speed, lam, a, chord, airfoil, rho):
    """(3.177): ∫_φ^{φ+Δφ} ½ρU_rel²c C_l cos(φ+α) dφ ≈ ½ρU_rel²c C_l cos(φ+α) Δφ [N/m]."""
    return (0.5 * rho * wind_speed**2 * chord * lift_streamwise_coefficient(phi, lam, a, airfoil)
            * delta_phi)


def streamtube_blade_force(phi, delta_phi, wind_speed, lam, a, blades, chord, airfoil, rho,
                           n_gauss):
    """(3.176): ΔF̃_D = 2(B/2π) ∫_φ^{φ+Δφ} ½ρU_rel²c C_l cos(φ+α) dφ [N/m].

    The integral is Gauss-Legendre quadrature on ``n_gauss`` nodes: the sum of one-point
    estimates (3.177) at the nodes with the weights as widths.
    """
    x, w = np.polynomial.legendre.leggauss(n_gauss)
    phi, wind_speed, lam, a = (np.asarray(v, float)[..., None] for v in (phi, wind_speed, lam, a))
    nodes = phi + 0.5 * delta_phi * (x + 1.0)
    integral = np.sum(blade_pass_force_estimate(nodes, 0.5 * delta_phi * w, wind_speed, lam, a,
                                                chord, airfoil, rho), axis=-1)
    return 2.0 * blades / (2.0 * np.pi) * integral


def streamtube_induction_term(phi, lam, velocity_ratio, cl, sigma):
    """(3.178): (1/4π)(Bc/R)(U_rel/U)² C_l cos(φ+α)/|cos φ|, the right side of a(1−a) = …

    Given U_rel/U (3.147) and C_l at the crossing φ.  Evaluated as (σ/4π) λ (U_rel/U) C_l
    sign(cos φ), which is the same: (U_rel/U) cos(φ + α) = λ cos φ, from the velocity
    components of (3.147) and α of (3.149).
    """
    return sigma / (4.0 * np.pi) * lam * velocity_ratio * cl * np.sign(np.cos(phi))
