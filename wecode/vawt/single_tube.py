"""Section 3.14.2.1: the straight-blade vertical axis rotor in one stream tube (de Vries 1979).

Kinematics around the circle (3.146)-(3.150), the momentum balance of one stream tube that
encloses the whole rotor (3.151)-(3.156), the book's solution scheme in the variable
y = λ/(1−a) (3.157)-(3.158), and the power averaged over a revolution (3.159)-(3.164).  The
entry point :func:`single_streamtube` solves for the induction factor at every requested tip
speed ratio at once.

Conventions: azimuth φ [rad] between the blade radius and the wind direction (Figure 3.36),
counter-clockwise rotation; solidity σ = Bc/R; C_P on the projected area 2RH.

References
----------
Manwell, J. F., McGowan, J. G., Rogers, A. L. (2009) *Wind Energy Explained*, 2nd ed., Wiley,
Section 3.14.2.1.

de Vries, O. (1979) *Fluid Dynamic Aspects of Wind Energy Conversion*. AGARDograph 243.
"""
from __future__ import annotations


import numpy as np

from .._registry import implements
from ..constants import AIR_DENSITY
from .._validation import as_float_array, check_whole_numbers, check_nonnegative, check_positive, check_range
from . import _common, _kernels as _k
from ._common import NoMomentumSolutionError, StreamtubeResult
from .airfoils import check_airfoil

__all__ = ["relative_velocity", "relative_velocity_ratio", "relative_velocity_ratio_high_tsr",
           "angle_of_attack", "angle_of_attack_high_tsr", "velocity_change",
           "streamwise_force_from_momentum", "mass_flow_per_height", "momentum_streamwise_force",
           "blade_element_streamwise_force", "blade_element_induction_term", "induction_from_y",
           "tsr_from_y", "mean_power", "tangential_force_per_length",
           "torque_from_tangential_force", "straight_blade_power", "power_coefficient_from_power", "single_streamtube_power_coefficient",
           "single_streamtube", "StreamtubeResult", "NoMomentumSolutionError", "AIR_DENSITY",
           "DEFAULT_N_AZIMUTH"]

#: Default number of azimuth nodes of the periodic trapezoidal rule over one revolution.
DEFAULT_N_AZIMUTH = 144


_ret = _common.scalar_or_array


def _kinematic_inputs(azimuth, tsr, a):
    phi = as_float_array("azimuth", azimuth)
    lam = check_positive("tsr", tsr)
    a = check_range("a", a, -np.inf, 1.0, high_inclusive=False)
    return phi, lam, a


# --------------------------------------------------------------------------- kinematics
@implements("3.146", "Velocity relative to the blade of a straight-blade VAWT",
            r"\begin{aligned} "
            r"U_{rel}^2 = {} & \{\Omega R + (1-a)U\sin\varphi\}^2 \\ "
            r"& + \{(1-a)U\cos\varphi\}^2 "
            r"\end{aligned}",
            kernel=_k.relative_velocity)
def relative_velocity(azimuth, blade_speed, wind_speed, a):
    r"""Speed of the air relative to the blade, Eq. (3.146).

    Parameters
    ----------
    azimuth : array_like
        Blade azimuth φ [rad] (Figure 3.36).
    blade_speed : array_like
        Blade speed ΩR [m/s], > 0.
    wind_speed : array_like
        Free-stream wind speed U [m/s], > 0.
    a : array_like
        Induction factor [-], < 1.

    Returns
    -------
    numpy.ndarray or float
        U_rel [m/s], broadcast over the inputs.
    """
    phi = as_float_array("azimuth", azimuth)
    omega_r = check_positive("blade_speed", blade_speed)
    u = check_positive("wind_speed", wind_speed)
    a = check_range("a", a, -np.inf, 1.0, high_inclusive=False)
    return _ret(_k.relative_velocity(phi, omega_r, u, a))


@implements("3.147", "Relative velocity ratio U_rel/U around the circle",
            r"\begin{aligned} "
            r"\left(\frac{U_{rel}}{U}\right)^2 = {} & \{\lambda + (1-a)\sin\varphi\}^2 \\ "
            r"& + \{(1-a)\cos\varphi\}^2 "
            r"\end{aligned}",
            kernel=_k.relative_velocity_ratio)
def relative_velocity_ratio(azimuth, tsr, a):
    r"""Relative velocity over wind speed, Eq. (3.147).

    Parameters
    ----------
    azimuth : array_like
        Blade azimuth φ [rad].
    tsr : array_like
        Tip speed ratio λ = ΩR/U [-], > 0.
    a : array_like
        Induction factor [-], < 1.

    Returns
    -------
    numpy.ndarray or float
        U_rel/U [-].
    """
    phi, lam, a = _kinematic_inputs(azimuth, tsr, a)
    return _ret(_k.relative_velocity_ratio(phi, lam, a))


@implements("3.148", "Relative velocity ratio at high tip speed ratio",
            r"\frac{U_{rel}}{U} \approx \lambda + (1-a)\sin\varphi",
            kernel=_k.relative_velocity_ratio_high_tsr)
def relative_velocity_ratio_high_tsr(azimuth, tsr, a):
    r"""High-λ approximation of U_rel/U, Eq. (3.148): :math:`U_{rel}/U \approx \lambda + (1-a)\sin\varphi`.

    Leaving out the normal component lowers U_rel/U by about (1−a)²cos²φ / (2(λ + (1−a)sin φ)),
    a relative error of about (1−a)²cos²φ/(2λ²): under 1 % wherever λ > 7(1−a).  Same
    parameters as :func:`relative_velocity_ratio`.
    """
    phi, lam, a = _kinematic_inputs(azimuth, tsr, a)
    return _ret(_k.relative_velocity_ratio_high_tsr(phi, lam, a))


@implements("3.149", "Angle of attack of the straight blade (chord tangent to the circle)",
            r"\alpha = \tan^{-1}\left[\frac{(1-a)\cos\varphi}{\lambda + (1-a)\sin\varphi}\right]",
            kernel=_k.angle_of_attack)
def angle_of_attack(azimuth, tsr, a):
    r"""Angle of attack around the circle, Eq. (3.149).

    Evaluated with the two-argument arctangent, which equals the printed form wherever
    λ + (1−a) sin φ > 0 (always when λ > 1 − a) and stays correct beyond ±90° where the blade
    moves downwind slower than the wind (λ < 1 − a).

    Parameters
    ----------
    azimuth, tsr, a : array_like
        As in :func:`relative_velocity_ratio`.

    Returns
    -------
    numpy.ndarray or float
        α [rad], in (−π, π].
    """
    phi, lam, a = _kinematic_inputs(azimuth, tsr, a)
    return _ret(_k.angle_of_attack(phi, lam, a))


@implements("3.150", "Angle of attack at high tip speed ratio",
            r"\alpha \approx \frac{(1-a)\cos\varphi}{\lambda}",
            kernel=_k.angle_of_attack_high_tsr)
def angle_of_attack_high_tsr(azimuth, tsr, a):
    r"""High-λ, small-angle approximation of the angle of attack, Eq. (3.150).

    Same parameters as :func:`angle_of_attack`; returns α [rad].
    """
    phi, lam, a = _kinematic_inputs(azimuth, tsr, a)
    return _ret(_k.angle_of_attack_high_tsr(phi, lam, a))


# --------------------------------------------------------------------------- momentum
@implements("3.151", "Velocity change from far upstream to the far wake",
            r"\Delta U = U - U(1-2a) = 2aU",
            kernel=_k.velocity_change)
def velocity_change(wind_speed, a):
    r"""Velocity change across the stream tube, Eq. (3.151): :math:`\Delta U = U - U(1-2a)`.

    Parameters
    ----------
    wind_speed : array_like
        U [m/s], > 0.
    a : array_like
        Induction factor [-].

    Returns
    -------
    numpy.ndarray or float
        ΔU [m/s].
    """
    u = check_positive("wind_speed", wind_speed)
    a = as_float_array("a", a)
    return _ret(_k.velocity_change(u, a))


@implements("3.152", "Streamwise force per unit height from the momentum change",
            r"\tilde F_D = \dot{\tilde m}\,\Delta U",
            kernel=_k.streamwise_force_from_momentum)
def streamwise_force_from_momentum(mass_flow, velocity_change):
    r"""Force per unit height in the wind direction, Eq. (3.152): :math:`\tilde F_D = \dot{\tilde m}\Delta U`.

    Parameters
    ----------
    mass_flow : array_like
        Mass flow rate per unit height :math:`\dot{\tilde m}` [kg/(m s)], ≥ 0.
    velocity_change : array_like
        ΔU [m/s].

    Returns
    -------
    numpy.ndarray or float
        :math:`\tilde F_D` [N/m].
    """
    mdot = check_nonnegative("mass_flow", mass_flow)
    du = as_float_array("velocity_change", velocity_change)
    return _ret(_k.streamwise_force_from_momentum(mdot, du))


@implements("3.153", "Mass flow rate per unit height through the rotor",
            r"\dot{\tilde m} = \rho\,2R\,U(1-a)",
            kernel=_k.mass_flow_per_height)
def mass_flow_per_height(radius, wind_speed, a, air_density=AIR_DENSITY):
    r"""Mass flow per unit height through the rotor's width 2R, Eq. (3.153).

    Parameters
    ----------
    radius : array_like
        Rotor radius R [m], > 0.
    wind_speed : array_like
        U [m/s], > 0.
    a : array_like
        Induction factor [-], ≤ 1.
    air_density : array_like, default 1.225
        Air density ρ [kg/m³], > 0.

    Returns
    -------
    numpy.ndarray or float
        [kg/(m s)].
    """
    r = check_positive("radius", radius)
    u = check_positive("wind_speed", wind_speed)
    a = check_range("a", a, -np.inf, 1.0)
    rho = check_positive("air_density", air_density)
    return _ret(_k.mass_flow_per_height(r, u, a, rho))


@implements("3.154", "Streamwise force per unit height from momentum theory",
            r"\tilde F_D = 4R\rho\,a(1-a)U^2",
            kernel=_k.momentum_streamwise_force)
def momentum_streamwise_force(radius, wind_speed, a, air_density=AIR_DENSITY):
    r"""Momentum-theory force per unit height on the rotor, Eq. (3.154).

    Parameters as in :func:`mass_flow_per_height`; returns [N/m].
    """
    r = check_positive("radius", radius)
    u = check_positive("wind_speed", wind_speed)
    a = check_range("a", a, -np.inf, 1.0)
    rho = check_positive("air_density", air_density)
    return _ret(_k.momentum_streamwise_force(r, u, a, rho))


def _prepare(tsr, a, airfoil, n_azimuth):
    lam = check_positive("tsr", tsr)
    a = check_range("a", a, -np.inf, 1.0, high_inclusive=False)
    check_airfoil(airfoil)
    n = _common.check_count("n_azimuth", n_azimuth, 8)
    lam, a = np.broadcast_arrays(lam, a)
    return lam[..., None], a[..., None], _common.periodic_azimuth(n)


@implements("3.155", "Streamwise force per unit height from blade element theory, averaged "
            "over a revolution",
            r"\tilde F_D = \frac{B}{2\pi}\int_0^{2\pi}\tfrac{1}{2}\rho U_{rel}^2 c\, "
            r"C_l\cos(\alpha+\varphi)\,\mathrm{d}\varphi",
            kernel=_k.blade_element_streamwise_force)
def blade_element_streamwise_force(wind_speed, tsr, a, blades, chord, airfoil,
                                   air_density=AIR_DENSITY, n_azimuth=DEFAULT_N_AZIMUTH):
    r"""Blade-element force per unit height in the wind direction, Eq. (3.155).

    Only lift is counted, as in the book (the drag's share, C_d sin(α+φ), is left out).  The
    integral is the periodic trapezoidal rule on ``n_azimuth`` nodes.

    Parameters
    ----------
    wind_speed : array_like
        U [m/s], > 0.
    tsr : array_like
        λ [-], > 0.
    a : array_like
        Induction factor [-], < 1.
    blades : float
        Number of blades B [-], > 0.
    chord : float
        Chord c [m], > 0.
    airfoil : object with ``cl(alpha_deg)``, ``cd(alpha_deg)``
    air_density : float, default 1.225
        ρ [kg/m³].
    n_azimuth : int, default 144

    Returns
    -------
    numpy.ndarray or float
        :math:`\tilde F_D` [N/m], broadcast over ``wind_speed``, ``tsr``, ``a``.
    """
    u = check_positive("wind_speed", wind_speed)
    b = check_whole_numbers("blades", blades, 1.0)
    c = check_positive("chord", chord)
    rho = check_positive("air_density", air_density)
    lam, a, phi = _prepare(tsr, a, airfoil, n_azimuth)
    return _ret(_k.blade_element_streamwise_force(u, lam, a, b, c, airfoil, rho, phi))


@implements("3.156", "Momentum balance of the single stream tube",
            r"\begin{aligned} "
            r"a(1-a) = {} & \frac{1}{8}\frac{Bc}{R}\frac{1}{2\pi} \\ "
            r"& \times \int_0^{2\pi} \left(\frac{U_{rel}}{U}\right)^2 "
            r"C_l\cos(\alpha+\varphi)\, "
            r"\mathrm{d}\varphi "
            r"\end{aligned}",
            kernel=_k.blade_element_induction_term)
def blade_element_induction_term(tsr, a, solidity, airfoil, n_azimuth=DEFAULT_N_AZIMUTH):
    r"""Right side of the single stream tube balance (3.156); equals a(1−a) at a solution.

    Parameters
    ----------
    tsr : array_like
        λ [-], > 0.
    a : array_like
        Induction factor [-], < 1 (U_rel and α are evaluated with it).
    solidity : float
        σ = Bc/R [-], > 0.
    airfoil : object with ``cl(alpha_deg)``, ``cd(alpha_deg)``
    n_azimuth : int, default 144

    Returns
    -------
    numpy.ndarray or float
        The right side [-], broadcast over ``tsr`` and ``a``.
    """
    sigma = check_positive("solidity", solidity)
    lam, a, phi = _prepare(tsr, a, airfoil, n_azimuth)
    return _ret(_k.blade_element_induction_term(lam, a, sigma, airfoil, phi))


@implements("3.157", "Induction factor from y = λ/(1-a) (the book's iteration variable)",
            r"\begin{aligned} "
            r"\frac{1}{1-a} = {} & 1 + \frac{1}{8}\frac{Bc}{R}\frac{1}{2\pi} \\ "
            r"& \times \int_0^{2\pi} \left\{(y+\sin\varphi)^2+\cos^2\varphi\right\} \\ "
            r"& \times C_l\cos(\varphi+\alpha)\,\mathrm{d}\varphi, \\ "
            r"\alpha = {} & \tan^{-1}\left[\frac{\cos\varphi}{y+\sin\varphi}\right] "
            r"\end{aligned}",
            kernel=_k.induction_from_y)
def induction_from_y(y, solidity, airfoil, n_azimuth=DEFAULT_N_AZIMUTH):
    r"""Induction factor a for a given y = λ/(1−a), Eq. (3.157).

    with C_l taken at α = tan⁻¹[cos φ/(y + sin φ)] (the two-argument arctangent).  Together with
    (3.158), λ = y(1 − a), this is the book's scheme: pick y, get a, then λ.

    Parameters
    ----------
    y : array_like
        λ/(1−a) [-], > 0.
    solidity : float
        σ = Bc/R [-], > 0.
    airfoil : object with ``cl(alpha_deg)``, ``cd(alpha_deg)``
    n_azimuth : int, default 144

    Returns
    -------
    numpy.ndarray or float
        a [-].
    """
    y = check_positive("y", y)
    sigma = float(check_positive("solidity", solidity))
    check_airfoil(airfoil)
    phi = _common.periodic_azimuth(_common.check_count("n_azimuth", n_azimuth, 8))
    return _ret(_k.induction_from_y(y, sigma, airfoil, phi))


@implements("3.158", "Tip speed ratio from y and a", r"\lambda = y(1-a)",
            kernel=_k.tsr_from_y)
def tsr_from_y(y, a):
    r"""Tip speed ratio that belongs to y and a, Eq. (3.158): :math:`\lambda = y(1-a)`.

    Parameters
    ----------
    y : array_like
        λ/(1−a) [-], > 0.
    a : array_like
        Induction factor [-], < 1.

    Returns
    -------
    numpy.ndarray or float
        λ [-].
    """
    y = check_positive("y", y)
    a = check_range("a", a, -np.inf, 1.0, high_inclusive=False)
    return _ret(_k.tsr_from_y(y, a))


# --------------------------------------------------------------------------- power
@implements("3.159", "Power as rotor speed times the torque averaged over a revolution",
            r"P = \Omega\frac{1}{2\pi}\int_0^{2\pi} Q\,\mathrm{d}\varphi",
            kernel=_k.mean_power)
def mean_power(rotor_speed, torque):
    r"""Mean power over a revolution, Eq. (3.159): :math:`P = \Omega\frac{1}{2\pi}\int_0^{2\pi}Q\,\mathrm{d}\varphi`.

    Parameters
    ----------
    rotor_speed : array_like
        Ω [rad/s], > 0.
    torque : array_like
        Torque Q [N m] sampled at equally spaced azimuths over one revolution (last axis, the
        end point 2π not repeated); the integral is the periodic trapezoidal rule.

    Returns
    -------
    numpy.ndarray or float
        P [W].
    """
    omega = check_positive("rotor_speed", rotor_speed)
    q = as_float_array("torque", torque)
    if q.ndim == 0 or q.shape[-1] < 2:
        raise ValueError("torque must hold at least 2 samples over the revolution (last axis)")
    return _ret(_k.mean_power(omega, q))


@implements("3.160", "Tangential (chordwise) force per unit length of blade",
            r"\tilde F_T = \frac{1}{2}\rho U_{rel}^2 c\,(C_l\sin\alpha - C_d\cos\alpha)",
            kernel=_k.tangential_force_per_length)
def tangential_force_per_length(relative_speed, chord, alpha, cl, cd, air_density=AIR_DENSITY):
    r"""Driving force per unit blade length, Eq. (3.160).

    Parameters
    ----------
    relative_speed : array_like
        U_rel [m/s], ≥ 0.
    chord : array_like
        c [m], > 0.
    alpha : array_like
        Angle of attack [rad].
    cl, cd : array_like
        Lift and drag coefficients at α [-].
    air_density : array_like, default 1.225
        ρ [kg/m³].

    Returns
    -------
    numpy.ndarray or float
        :math:`\tilde F_T` [N/m], positive in the direction of rotation.
    """
    w = check_nonnegative("relative_speed", relative_speed)
    c = check_positive("chord", chord)
    al = as_float_array("alpha", alpha)
    cl = as_float_array("cl", cl)
    cd = as_float_array("cd", cd)
    rho = check_positive("air_density", air_density)
    return _ret(_k.tangential_force_per_length(w, c, al, cl, cd, rho))


@implements("3.161", "Rotor torque from the tangential force of B blades of height H "
            "(corrected: the radius is missing in the print)",
            r"Q = B\,R\,H\,\tilde F_T",
            kernel=_k.torque_from_tangential_force)
def torque_from_tangential_force(tangential_force, radius, height, blades):
    r"""Torque of B straight blades of height H at radius R, Eq. (3.161) corrected.

    The print reads Q = BHF̃_T, which is a force, not a torque; the text before it ("the product
    of the radius and the tangential force") and (3.162) have the radius.  See
    ``wecode.vawt.errata``.

    Parameters
    ----------
    tangential_force : array_like
        :math:`\tilde F_T` [N/m] (per unit length of blade; all blades at the same azimuth).
    radius : array_like
        R [m], > 0.
    height : array_like
        Blade length H [m], > 0.
    blades : array_like
        B [-], > 0.

    Returns
    -------
    numpy.ndarray or float
        Q [N m].
    """
    ft = as_float_array("tangential_force", tangential_force)
    r = check_positive("radius", radius)
    h = check_positive("height", height)
    b = check_whole_numbers("blades", blades, 1.0)
    return _ret(_k.torque_from_tangential_force(ft, r, h, b))


@implements("3.162", "Rotor power averaged over one revolution",
            r"\begin{aligned} "
            r"P = \Omega R H\frac{Bc}{2\pi}\int_0^{2\pi} & \tfrac{1}{2}\rho U_{rel}^2 \\ "
            r"& \times (C_l\sin\alpha - C_d\cos\alpha)\,\mathrm{d}\varphi "
            r"\end{aligned}",
            kernel=_k.straight_blade_power)
def straight_blade_power(rotor_speed, radius, height, blades, chord, wind_speed, a, airfoil,
                         air_density=AIR_DENSITY, n_azimuth=DEFAULT_N_AZIMUTH):
    r"""Power of a straight-blade rotor with a uniform induction factor, Eq. (3.162).

    Parameters
    ----------
    rotor_speed : array_like
        Ω [rad/s], > 0.
    radius, height : float
        R, H [m], > 0.
    blades : float
        B [-], > 0.
    chord : float
        c [m], > 0.
    wind_speed : array_like
        U [m/s], > 0.
    a : array_like
        Induction factor [-], < 1.
    airfoil : object with ``cl(alpha_deg)``, ``cd(alpha_deg)``
    air_density : float, default 1.225
    n_azimuth : int, default 144

    Returns
    -------
    numpy.ndarray or float
        P [W].
    """
    omega = check_positive("rotor_speed", rotor_speed)
    r = check_positive("radius", radius)
    h = check_positive("height", height)
    b = check_whole_numbers("blades", blades, 1.0)
    c = check_positive("chord", chord)
    u = check_positive("wind_speed", wind_speed)
    rho = check_positive("air_density", air_density)
    _, a, phi = _prepare(omega * r / u, a, airfoil, n_azimuth)
    return _ret(_k.straight_blade_power(omega, r, h, b, c, u, a[..., 0], airfoil, rho, phi))


@implements("3.163", "Power coefficient on the projected area 2RH",
            r"C_P = \frac{P}{\frac{1}{2}\rho\,2RH\,U^3}",
            kernel=_k.power_coefficient_from_power)
def power_coefficient_from_power(power, radius, height, wind_speed, air_density=AIR_DENSITY):
    r"""Power coefficient on the projected (frontal) area 2RH, Eq. (3.163).

    Parameters
    ----------
    power : array_like
        P [W].
    radius, height : array_like
        R, H [m], > 0.
    wind_speed : array_like
        U [m/s], > 0.
    air_density : array_like, default 1.225

    Returns
    -------
    numpy.ndarray or float
        C_P [-].
    """
    p = as_float_array("power", power)
    r = check_positive("radius", radius)
    h = check_positive("height", height)
    u = check_positive("wind_speed", wind_speed)
    rho = check_positive("air_density", air_density)
    return _ret(_k.power_coefficient_from_power(p, r, h, u, rho))


@implements("3.164", "Power coefficient of the single stream tube",
            r"\begin{aligned} "
            r"C_P = \frac{\lambda}{4\pi}\frac{Bc}{R}\int_0^{2\pi} & "
            r"\left(\frac{U_{rel}}{U}\right)^2 "
            r"C_l\sin\alpha \\ "
            r"& \times \left(1 - \frac{C_d}{C_l\tan\alpha}\right)\mathrm{d}\varphi "
            r"\end{aligned}",
            kernel=_k.single_streamtube_power_coefficient)
def single_streamtube_power_coefficient(tsr, a, solidity, airfoil, n_azimuth=DEFAULT_N_AZIMUTH):
    r"""Power coefficient for a uniform induction factor, Eq. (3.164).

    evaluated in the equivalent form (U_rel/U)²(C_l sin α − C_d cos α), which has no 0/0 where
    C_l or α vanish.

    Parameters
    ----------
    tsr : array_like
        λ [-], > 0.
    a : array_like
        Induction factor [-], < 1.
    solidity : float
        σ = Bc/R [-], > 0.
    airfoil : object with ``cl(alpha_deg)``, ``cd(alpha_deg)``
    n_azimuth : int, default 144

    Returns
    -------
    numpy.ndarray or float
        C_P [-], broadcast over ``tsr`` and ``a``.
    """
    sigma = check_positive("solidity", solidity)
    lam, a, phi = _prepare(tsr, a, airfoil, n_azimuth)
    return _ret(_k.single_streamtube_power_coefficient(lam, a, sigma, airfoil, phi))


# --------------------------------------------------------------------------- solver
def single_streamtube(tsr, solidity, airfoil, *, n_azimuth=DEFAULT_N_AZIMUTH, errors="flag"):
    r"""Solve the single stream tube model (3.157)-(3.158) and (3.164) at every tip speed ratio.

    For each requested λ the book's variable y = λ/(1−a) is found in [λ, 2λ] (that is,
    0 ≤ a ≤ 1/2) as the first root of the residual

    .. math:: r(y) = y\,\{1 - a(y)\} - \lambda ,

    λ from (3.158) with a(y) from (3.157); the root is bracketed by a scan of the interval and
    refined by bisection, for all λ at once.  C_P then follows from (3.164), and the thrust
    coefficient from (3.154).  Near stall the balance can have more than one root in the
    interval; the first one (the smallest a) is returned.

    Parameters
    ----------
    tsr : array_like
        Tip speed ratios λ = ΩR/U [-], > 0 (any shape).
    solidity : float
        σ = Bc/R [-], > 0.
    airfoil : object with ``cl(alpha_deg)``, ``cd(alpha_deg)``
        E.g. :class:`wecode.vawt.SymmetricLinearAirfoil`, or a table airfoil covering the angles
        the rotor sees (up to ±90° and beyond at low λ).
    n_azimuth : int, default 144
        Nodes of the periodic trapezoidal rule over the revolution.
    errors : {"flag", "raise"}
        What to do at a λ with no solution 0 ≤ a < 1/2: return with ``converged`` False and NaN
        there (default, as every sweep of the package), or raise
        :class:`NoMomentumSolutionError`.

    Returns
    -------
    StreamtubeResult
        ``a``, ``cp``, ``ct`` and ``converged`` with the shape of ``tsr``.

    Raises
    ------
    NoMomentumSolutionError
        With ``errors="raise"``, naming the tip speed ratios without a solution.

    Warns
    -----
    UserWarning
        If the airfoil is a table (has ``alpha_deg``, e.g. ``wecode.Airfoil``) that does not
        cover the angles of attack the blade sees at the solution (its end values are then used).
    """
    lam, sigma = _common.streamtube_inputs(tsr, solidity, airfoil, errors)
    phi = _common.periodic_azimuth(_common.check_count("n_azimuth", n_azimuth, 8))
    trig = _k.azimuth_trig(phi)

    def residual(y):
        return _k.tsr_from_y(y, _k.induction_from_y(y, sigma, airfoil, phi, trig)) - lam

    y, found = _common.first_root(residual, lam, 2.0 * lam)
    a = np.full(lam.shape, np.nan)
    a[found] = _k.induction_from_y(y[found], sigma, airfoil, phi, trig)
    found &= a < 0.5
    a[~found] = np.nan
    cp = np.full(lam.shape, np.nan)
    if found.any():
        cp[found] = _k.single_streamtube_power_coefficient(
            lam[found][:, None], a[found][:, None], sigma, airfoil, phi)
        _common.warn_if_table_too_narrow(
            airfoil, _common.largest_angle_of_attack(lam[found], a[found]), lam[found],
            "single_streamtube")
    # (3.154) on ½ρ(2R)U², with ρ = R = U = 1 (so that ½ρ(2R)U² = 1): C_T = 4a(1−a)
    ct = _k.momentum_streamwise_force(1.0, 1.0, a, 1.0)
    result = StreamtubeResult("single", lam, sigma, a, cp, ct, found)
    return _common.report_unconverged(result, errors, "exists")


# Deprecated names (one release): they collided with the HAWT rotor's torque and power.
