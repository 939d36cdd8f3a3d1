"""Loads on the ideal rotor (Section 4.4.1): (4.40) → (4.41), (4.44), (4.45), (4.46)-(4.47).

Each function derives a closed form with sympy from the definitions and returns the steps, so
the book can show them and the tests can assert them.
"""
from __future__ import annotations

import dataclasses

import sympy as sp

__all__ = ["RootFlapMomentDerivation", "root_flap_moment_derivation",
           "TorqueDerivation", "torque_derivation", "dimensions",
           "EdgewiseDerivation", "edgewise_derivation"]

_M, _L, _T = sp.symbols("M L T", positive=True)


def dimensions(expr, dims):
    """Dimensions of ``expr`` in mass M, length L, time T.

    ``dims`` maps each symbol of ``expr`` to its dimension (a monomial in M, L, T, e.g.
    ``{rho: M/L**3}``); numbers and symbols not in ``dims`` are taken as dimensionless.
    Returns the monomial, e.g. ``M*L**2/T**2`` for a torque.
    """
    sub = expr.subs({s: dims.get(s, 1) for s in expr.free_symbols}, simultaneous=True)
    sub = sp.powsimp(sp.simplify(sub)).subs(sp.pi, 1)
    coeff, monomial = sub.as_coeff_Mul()
    return monomial if coeff != 0 else sp.Integer(0)


@dataclasses.dataclass(frozen=True)
class RootFlapMomentDerivation:
    """Steps of (4.40) → (4.41)."""

    symbols: dict             #: rho, U, R, B, r
    annular_thrust: sp.Expr   #: dT/dr = ½ρ(8/9)U² 2πr
    thrust: sp.Expr           #: T = ∫ dT = (8/9)½ρπR²U² (4.39)
    moment_integral: sp.Expr  #: M_β = (1/B)∫₀^R r dT  (4.40), evaluated
    closed_form: sp.Expr      #: (T/B)(2/3)R  (4.41)
    lever_arm: sp.Expr        #: M_β B / T: where the blade's thrust acts (2R/3)


def root_flap_moment_derivation() -> RootFlapMomentDerivation:
    """Integrate (4.40) and compare with (4.41).

    The ideal rotor's thrust on the annulus of width dr is ½ρ(8/9)U² 2πr dr; its moment
    about the root is r dT; one blade carries 1/B of it.

    Returns
    -------
    RootFlapMomentDerivation
    """
    rho, u, big_r, b, r = sp.symbols("rho U R B r", positive=True)
    dt = sp.Rational(1, 2) * rho * sp.pi * sp.Rational(8, 9) * u**2 * 2 * r
    thrust = sp.integrate(dt, (r, 0, big_r))
    moment = sp.integrate(r * dt, (r, 0, big_r)) / b
    closed = thrust / b * sp.Rational(2, 3) * big_r
    return RootFlapMomentDerivation(
        symbols={"rho": rho, "U": u, "R": big_r, "B": b, "r": r},
        annular_thrust=dt, thrust=sp.factor(thrust), moment_integral=sp.factor(moment),
        closed_form=sp.factor(closed), lever_arm=sp.simplify(moment * b / thrust))


@dataclasses.dataclass(frozen=True)
class TorqueDerivation:
    """Steps of (4.44) and (4.45) from C_P, C_Q = C_P/λ and λ = ΩR/U, with dimensions."""

    symbols: dict
    ideal_torque: sp.Expr            #: P/Ω with P = (16/27)½ρπR²U³  (4.44)
    torque_from_cq: sp.Expr          #: C_P ½ρπR²U³/Ω with C_P = C_Q λ, λ = ΩR/U
    printed_4_45: sp.Expr            #: C_Q ½ρπR²U² as printed
    corrected_4_45: sp.Expr          #: C_Q ½ρπR³U²
    torque_dimensions: sp.Expr       #: of P/Ω: M L² T⁻²
    printed_dimensions: sp.Expr      #: of the printed (4.45): M L T⁻² (a force)
    corrected_dimensions: sp.Expr    #: of the corrected (4.45): M L² T⁻²
    ideal_torque_coefficient: sp.Expr  #: C_Q of the ideal rotor, (16/27)/λ


def torque_derivation() -> TorqueDerivation:
    """Derive (4.44) and (4.45) from Q = P/Ω and the definitions of C_P, C_Q and λ.

    Returns
    -------
    TorqueDerivation
    """
    rho, u, big_r, omega, cq, cp, lam = sp.symbols("rho U R Omega C_Q C_P lambda",
                                                   positive=True)
    power = sp.Rational(16, 27) * sp.Rational(1, 2) * rho * sp.pi * big_r**2 * u**3
    q_ideal = power / omega
    q_general = (cp * sp.Rational(1, 2) * rho * sp.pi * big_r**2 * u**3 / omega)
    q_general = sp.simplify(q_general.subs(cp, cq * lam).subs(lam, omega * big_r / u))
    printed = cq * sp.Rational(1, 2) * rho * sp.pi * big_r**2 * u**2
    corrected = cq * sp.Rational(1, 2) * rho * sp.pi * big_r**3 * u**2
    dims = {rho: _M / _L**3, u: _L / _T, big_r: _L, omega: 1 / _T}
    return TorqueDerivation(
        symbols={"rho": rho, "U": u, "R": big_r, "Omega": omega, "C_Q": cq, "C_P": cp,
                 "lambda": lam},
        ideal_torque=sp.factor(q_ideal), torque_from_cq=q_general,
        printed_4_45=printed, corrected_4_45=corrected,
        torque_dimensions=dimensions(q_ideal, dims),
        printed_dimensions=dimensions(printed, dims),
        corrected_dimensions=dimensions(corrected, dims),
        ideal_torque_coefficient=sp.Rational(16, 27) / lam)


@dataclasses.dataclass(frozen=True)
class EdgewiseDerivation:
    """Edgewise loads of one blade of the ideal rotor: (4.46) and (4.47)."""

    symbols: dict
    tangential_force_per_length: sp.Expr  #: dF_T/dr on one blade = dP/(Ω r B dr)
    edgewise_moment: sp.Expr              #: ∫ r dF_T, equal to Q/B (4.46)
    edgewise_shear: sp.Expr               #: ∫ dF_T (4.47)
    shear_over_moment: sp.Expr            #: S_ζ/M_ζ = 2/R (uniform tangential load)


def edgewise_derivation() -> EdgewiseDerivation:
    """Tangential load of the ideal rotor, and the edgewise moment and shear it gives.

    With uniform power per unit disc area, dP = (16/27)½ρU³ 2πr dr = Ω r dF_T (all blades),
    the tangential force per unit span is constant; its moment about the axis is the torque.

    Returns
    -------
    EdgewiseDerivation
    """
    rho, u, big_r, omega, b, r = sp.symbols("rho U R Omega B r", positive=True)
    dp = sp.Rational(16, 27) * sp.Rational(1, 2) * rho * u**3 * 2 * sp.pi * r
    f = sp.simplify(dp / (omega * r) / b)
    m = sp.integrate(r * f, (r, 0, big_r))
    s = sp.integrate(f, (r, 0, big_r))
    return EdgewiseDerivation(
        symbols={"rho": rho, "U": u, "R": big_r, "Omega": omega, "B": b, "r": r},
        tangential_force_per_length=f, edgewise_moment=sp.factor(m),
        edgewise_shear=sp.factor(s), shear_over_moment=sp.simplify(s / m))
