"""The hinge–spring flapping model (Section 4.4.2), derived with sympy.

* (4.50) → (4.51) and the inertia of a blade hinged at eR (4.59);
* (4.70) → (4.72) → (4.73): the moment balance integrated over the blade, then the
  small-angle step sin β ≈ β, cos β ≈ 1;
* the offset term ε (4.74) and the full equation (4.75) from the moment integral of a uniform
  blade hinged at eR;
* (4.58): the hinge offset e solved from Z = (ω_R² − ω_NR²)/Ω², and the round trip;
* (4.76): the gyroscopic flap moment from the kinematics of a blade element on a rotor that
  yaws steadily.
"""
from __future__ import annotations

import dataclasses

import sympy as sp

__all__ = ["InertiaDerivation", "inertia_derivation", "FlappingEquationDerivation",
           "flapping_equation_derivation", "OffsetDerivation", "offset_derivation",
           "HingeOffsetDerivation", "hinge_offset_derivation", "YawMomentDerivation",
           "yaw_moment_derivation"]


@dataclasses.dataclass(frozen=True)
class InertiaDerivation:
    """Flap inertia of a uniform blade about its hinge."""

    symbols: dict
    no_offset: sp.Expr           #: ∫₀^R r² (m_B/R) dr = m_B R²/3  (4.50) → (4.51)
    with_offset: sp.Expr         #: blade of mass m_B from eR to R: m_B R²(1-e)²/3
    printed_4_59: sp.Expr        #: m_B (R²/3)(1-e)³ as printed
    full_blade_reading: sp.Expr  #: density m_B/R from axis to tip, only (1-e)R flaps: (1-e)³
    epsilon_printed_pair: sp.Expr  #: m_B e r_g R / I_b with the printed (4.59): 3e/[2(1-e)²]


def inertia_derivation() -> InertiaDerivation:
    """Flap inertias of a uniform blade, with and without hinge offset.

    Returns
    -------
    InertiaDerivation
    """
    m, big_r, r, e = sp.symbols("m_B R r e", positive=True)
    no_offset = sp.integrate(r**2 * m / big_r, (r, 0, big_r))
    length = (1 - e) * big_r
    with_offset = sp.factor(sp.integrate(r**2 * m / length, (r, 0, length)))
    printed = m * big_r**2 / 3 * (1 - e) ** 3
    full = sp.factor(sp.integrate(r**2 * m / big_r, (r, 0, length)))
    r_g = length / 2
    eps_pair = sp.factor(sp.simplify(m * e * r_g * big_r / printed))
    return InertiaDerivation(symbols={"m_B": m, "R": big_r, "r": r, "e": e},
                             no_offset=no_offset, with_offset=with_offset,
                             printed_4_59=printed, full_blade_reading=full,
                             epsilon_printed_pair=eps_pair)


@dataclasses.dataclass(frozen=True)
class FlappingEquationDerivation:
    """(4.70) → (4.72) → (4.73) for a blade hinged on the axis, any mass distribution."""

    symbols: dict
    integrand: sp.Expr      #: of (4.70), per unit dm
    eq_4_72: sp.Expr        #: the integral with ∫r²dm = I_b and ∫r dm = m_B r_g (= 0)
    small_angle: dict       #: the step: {sin β: β, cos β: 1}, from the series in β
    eq_4_73: sp.Expr        #: β̈ + [Ω² + G cos ψ + K_β/I_b] β  (= 0)
    stiffness_4_73: sp.Expr  #: the bracket Ω² + G cos ψ + K_β/I_b
    remainder: sp.Expr      #: leading neglected term of (4.72)/I_b, O(β³)


def flapping_equation_derivation() -> FlappingEquationDerivation:
    """Integrate the element moments (4.70) over the blade, then linearise in β.

    The integrand of (4.70) is a polynomial in r times dm; its r² part integrates to I_b
    (4.50) and its r part to m_B r_g (4.71), for any distribution of mass.  The small-angle
    step is the first-order Taylor expansion in β (sin β = β + O(β³), cos β = 1 + O(β²)),
    and G = g m_B r_g / I_b.

    Returns
    -------
    FlappingEquationDerivation
    """
    r, beta, bdd, omega, psi, g, k, ib, mrg, big_g = sp.symbols(
        "r beta betaddot Omega psi g K_beta I_b m_Br_g G", real=True)
    integrand = (r**2 * bdd + r * sp.cos(beta) * r * sp.sin(beta) * omega**2
                 + r * g * sp.cos(psi) * sp.sin(beta))
    poly = sp.Poly(sp.expand(integrand), r)
    moments = {2: ib, 1: mrg, 0: sp.Symbol("m_B")}
    eq72 = sum(coeff * moments[deg[0]] for deg, coeff in zip(poly.monoms(), poly.coeffs()))
    eq72 = eq72 + k * beta
    series = sp.series(eq72 / ib, beta, 0, 4).removeO()
    linear = sp.expand(series.coeff(beta, 1) * beta + series.coeff(beta, 0))
    remainder = sp.simplify(series.coeff(beta, 3)) * beta**3
    eq73 = sp.expand(linear.subs(g * mrg, big_g * ib).subs(mrg, big_g * ib / g))
    stiffness = sp.simplify(sp.expand(eq73 - bdd).coeff(beta, 1))
    small = {sp.sin(beta): sp.series(sp.sin(beta), beta, 0, 2).removeO(),
             sp.cos(beta): sp.series(sp.cos(beta), beta, 0, 2).removeO()}
    return FlappingEquationDerivation(
        symbols={"r": r, "beta": beta, "betaddot": bdd, "Omega": omega, "psi": psi, "g": g,
                 "K_beta": k, "I_b": ib, "m_Br_g": mrg, "G": big_g},
        integrand=integrand, eq_4_72=eq72, small_angle=small, eq_4_73=eq73,
        stiffness_4_73=stiffness, remainder=remainder)


@dataclasses.dataclass(frozen=True)
class OffsetDerivation:
    """The uniform blade hinged at eR: moment integral, ε (4.74), G and (4.75)."""

    symbols: dict
    flap_inertia: sp.Expr        #: ∫ s² dm = m_B R²(1-e)²/3
    first_moment: sp.Expr        #: ∫ s dm = m_B r_g, r_g = R(1-e)/2
    moment_balance: sp.Expr      #: ∫[s²β̈ + s sinβ Ω²(eR + s cosβ) + s sinβ g cosψ] dm + K_β β
    epsilon: sp.Expr             #: eR m_B r_g / I_b
    gravity_term: sp.Expr        #: m_B r_g g / I_b
    inertia_coefficient: sp.Expr  #: coefficient of β̈ in the linearised balance / I_b (= 1)
    stiffness: sp.Expr           #: coefficient of β in it, in e, R, g, K_β, m_B
    stiffness_named: sp.Expr     #: Ω²(1+ε) + G cos ψ + K_β/I_b (equal to ``stiffness``)
    eq_4_75: sp.Expr             #: β̈ + [Ω²(1+ε) + G cos ψ + K_β/I_b] β  (= 0)


def offset_derivation() -> OffsetDerivation:
    """Derive the offset term (4.74) and (4.75) for a uniform blade hinged at eR.

    An element at distance s from the hinge is at eR + s cos β from the rotor axis, so its
    centrifugal force Ω²(eR + s cos β) dm has the arm s sin β about the hinge.  The blade of
    mass m_B is uniform over s ∈ [0, (1-e)R].

    Returns
    -------
    OffsetDerivation
    """
    s, e, big_r, m, beta, bdd, omega, psi, g, k = sp.symbols(
        "s e R m_B beta betaddot Omega psi g K_beta", positive=True)
    eps_s, big_g = sp.symbols("varepsilon G", positive=True)
    length = (1 - e) * big_r
    dm = m / length
    ib = sp.factor(sp.integrate(s**2 * dm, (s, 0, length)))
    mrg = sp.factor(sp.integrate(s * dm, (s, 0, length)))
    integrand = (s**2 * bdd + s * sp.sin(beta) * omega**2 * (e * big_r + s * sp.cos(beta))
                 + s * sp.sin(beta) * g * sp.cos(psi))
    balance = sp.integrate(integrand * dm, (s, 0, length)) + k * beta
    epsilon = sp.factor(sp.simplify(e * big_r * mrg / ib))
    gterm = sp.factor(sp.simplify(mrg * g / ib))
    lin = sp.expand(sp.series(balance / ib, beta, 0, 2).removeO())
    inertia_coeff = sp.simplify(lin.coeff(bdd, 1))
    stiff = sp.simplify(lin.coeff(beta, 1))
    i_s = sp.Symbol("I_b", positive=True)
    stiff_named = omega**2 * (1 + eps_s) + big_g * sp.cos(psi) + k / i_s
    return OffsetDerivation(
        symbols={"s": s, "e": e, "R": big_r, "m_B": m, "beta": beta, "betaddot": bdd,
                 "Omega": omega, "psi": psi, "g": g, "K_beta": k, "varepsilon": eps_s,
                 "G": big_g, "I_b": i_s},
        flap_inertia=ib, first_moment=mrg, moment_balance=balance, epsilon=epsilon,
        gravity_term=gterm, inertia_coefficient=inertia_coeff, stiffness=stiff,
        stiffness_named=stiff_named, eq_4_75=bdd + stiff_named * beta)


@dataclasses.dataclass(frozen=True)
class HingeOffsetDerivation:
    """(4.58) from the model frequencies (4.56)/(4.75) and ε (4.74)."""

    symbols: dict
    z_of_e: sp.Expr           #: Z = (ω_R² − ω_NR²)/Ω² of the model = 1 + ε(e)
    e_of_z: sp.Expr           #: the root for e
    printed_4_58: sp.Expr     #: 2(Z-1)/[3 + 2(Z-1)]
    round_trip_z: sp.Expr     #: Z(e(Z)), which simplifies to Z
    round_trip_e: sp.Expr     #: e(Z(e)), which simplifies to e


def hinge_offset_derivation() -> HingeOffsetDerivation:
    """Solve the model's Z = 1 + 3e/[2(1 − e)] for the hinge offset e.

    Returns
    -------
    HingeOffsetDerivation
    """
    e, z, wr, wnr, omega = sp.symbols("e Z omega_R omega_NR Omega", positive=True)
    eps = 3 * e / (2 * (1 - e))
    model_wr2 = wnr**2 + omega**2 * (1 + eps)
    z_of_e = sp.simplify((model_wr2 - wnr**2) / omega**2)
    sols = sp.solve(sp.Eq(z_of_e, z), e)
    e_of_z = sp.factor(sols[0])
    printed = 2 * (z - 1) / (3 + 2 * (z - 1))
    return HingeOffsetDerivation(
        symbols={"e": e, "Z": z, "omega_R": wr, "omega_NR": wnr, "Omega": omega},
        z_of_e=z_of_e, e_of_z=e_of_z, printed_4_58=printed,
        round_trip_z=sp.simplify(z_of_e.subs(e, e_of_z)),
        round_trip_e=sp.simplify(e_of_z.subs(z, z_of_e)))


@dataclasses.dataclass(frozen=True)
class YawMomentDerivation:
    """(4.76) from the acceleration of a blade element on a steadily yawing rotor."""

    symbols: dict
    acceleration_out_of_plane: sp.Expr  #: Z′ component of the element's acceleration
    moment: sp.Expr                     #: −∫ r a_z dm, with ∫ r² dm = I_b


def yaw_moment_derivation() -> YawMomentDerivation:
    """Gyroscopic flap moment under a steady yaw rate q about the tower axis X′.

    The element at distance r along the unflapped blade (β = 0) at azimuth ψ = Ωt has, in the
    nacelle frame X′ (down the tower, the blade's direction at ψ = 0), Y′, Z′ (rotor axis,
    downwind), the position r(cos ψ, sin ψ, 0); the nacelle turns about X′ at the constant
    rate q.  Its acceleration in the earth frame, resolved on the nacelle axes, has the
    out-of-plane component a_z; the inertial force −a_z dm has the moment −r a_z dm about
    the hinge, positive downwind.

    Returns
    -------
    YawMomentDerivation
    """
    t, r, q, omega, ib, psi = sp.symbols("t r q Omega I_b psi", real=True)
    rot = sp.Matrix([[1, 0, 0],
                     [0, sp.cos(q * t), -sp.sin(q * t)],
                     [0, sp.sin(q * t), sp.cos(q * t)]])
    p_nacelle = sp.Matrix([r * sp.cos(omega * t), r * sp.sin(omega * t), 0])
    p_earth = rot * p_nacelle
    a_earth = p_earth.diff(t, 2)
    a_nacelle = sp.simplify(rot.T * a_earth)
    a_z = sp.simplify(a_nacelle[2]).subs(omega * t, psi)
    # -∫ r a_z dm: a_z is r times a function of ψ, so the integral is -(a_z/r) ∫ r² dm
    moment = sp.simplify(-(a_z / r) * ib)
    return YawMomentDerivation(symbols={"t": t, "r": r, "q": q, "Omega": omega, "I_b": ib,
                                        "psi": psi},
                               acceleration_out_of_plane=a_z, moment=moment)
