"""Blade element relations of Sections 3.10.1.3 and 3.11, derived with sympy.

* :func:`method1_relations`: from momentum with tip loss and blade element theory (drag left
  out of the induction, as the book does), the lift coefficient an element needs, (3.117), the
  final a of Method 1 (with F), a' (3.133), and the integrand of the power coefficient that
  (3.134) sums.
* :func:`simplified_method`: the small-angle, linear-lift form of (3.117) as a quadratic in α
  whose coefficients are (3.140)-(3.142) with (3.143)-(3.144), solved as (3.139).
"""
from __future__ import annotations

import dataclasses
import functools

import sympy as sp

__all__ = ["Method1Derivation", "method1_relations", "SimplifiedMethodDerivation",
           "simplified_method"]


@dataclasses.dataclass(frozen=True)
class Method1Derivation:
    """Method 1 relations derived from momentum and blade element theory."""

    symbols: dict                 #: phi, lambda_r, sigma, F, C_l
    lift_required: sp.Expr        #: C_l that closes tan φ = (1-a)/((1+a')λ_r): (3.117)
    axial_induction: sp.Expr      #: a at that C_l, 1/(1 + 4F sin²φ/(σ' C_l cos φ))
    axial_induction_closed: sp.Expr   #: a with (3.117) substituted: 1 - sinφ(sinφ + λ_r cosφ)
    angular_induction_closed: sp.Expr  #: a' with (3.117) substituted
    power_integrand: sp.Expr      #: F a'(1-a) λ_r³ with (3.117) substituted
    power_integrand_book: sp.Expr  #: F sin²φ (cosφ - λ_r sinφ)(sinφ + λ_r cosφ) λ_r²: (3.134)


@functools.lru_cache(maxsize=None)
def method1_relations() -> Method1Derivation:
    """Derive (3.117) and the (3.134) integrand.

    Momentum with tip loss and blade element theory (C_d left out of the induction) give,
    with :math:`X = \\sigma' C_l/(4F)`,

    .. math:: \\frac{a}{1-a} = \\frac{X\\cos\\varphi}{\\sin^2\\varphi}, \\qquad
              \\frac{a'}{1+a'} = \\frac{X}{\\cos\\varphi};

    the velocity triangle :math:`\\tan\\varphi = (1-a)/((1+a')\\lambda_r)` (3.127) then fixes
    X, hence C_l (3.117).  Substituting back gives a, a' and
    :math:`F a'(1-a)\\lambda_r^3`, the integrand of
    :math:`C_P = (8/\\lambda^2)\\int F a'(1-a)\\lambda_r^3[1 - (C_d/C_l)\\cot\\varphi]\\,
    d\\lambda_r` that (3.134) sums.
    """
    phi, lr, sig, F, cl = sp.symbols("varphi lambda_r sigma' F C_l", positive=True)
    X = sp.Symbol("X")
    one_minus_a = 1 / (1 + X * sp.cos(phi) / sp.sin(phi) ** 2)
    one_plus_ap = 1 / (1 - X / sp.cos(phi))
    triangle = sp.Eq(sp.tan(phi), one_minus_a / (one_plus_ap * lr))
    x_sol = sp.solve(triangle, X)
    assert len(x_sol) == 1
    x_sol = sp.simplify(x_sol[0])
    lift = sp.simplify(4 * F * x_sol / sig)
    a_expr = 1 / (1 + 4 * F * sp.sin(phi) ** 2 / (sig * cl * sp.cos(phi)))
    a_closed = sp.simplify(sp.trigsimp(1 - one_minus_a.subs(X, x_sol)))
    ap_closed = sp.simplify(sp.trigsimp(one_plus_ap.subs(X, x_sol) - 1))
    integrand = sp.simplify(F * ap_closed * (1 - a_closed) * lr**3)
    book = F * sp.sin(phi) ** 2 * (sp.cos(phi) - lr * sp.sin(phi)) * \
        (sp.sin(phi) + lr * sp.cos(phi)) * lr**2
    return Method1Derivation(symbols=dict(phi=phi, lambda_r=lr, sigma=sig, F=F, C_l=cl),
                             lift_required=lift, axial_induction=a_expr,
                             axial_induction_closed=a_closed,
                             angular_induction_closed=ap_closed, power_integrand=integrand,
                             power_integrand_book=book)


@dataclasses.dataclass(frozen=True)
class SimplifiedMethodDerivation:
    """The simplified method's quadratic in α."""

    symbols: dict      #: alpha, theta_p, lambda_r, sigma, F, C_l0, C_lalpha
    d1: sp.Expr        #: cos θ_p - λ_r sin θ_p (3.143)
    d2: sp.Expr        #: sin θ_p + λ_r cos θ_p (3.144)
    q1: sp.Expr        #: coefficient of α⁰ (3.140)
    q2: sp.Expr        #: coefficient of α¹ (3.141)
    q3: sp.Expr        #: coefficient of α² (3.142)
    quadratic: sp.Expr  #: q3 α² + q2 α + q1 (= 0)
    roots: tuple       #: the two roots in α (3.139)


@functools.lru_cache(maxsize=None)
def simplified_method() -> SimplifiedMethodDerivation:
    """Derive (3.139)-(3.144) from (3.117), (3.119) and (3.137) with small α.

    With φ = α + θ_p (3.119; θ_p the section pitch) and α small,
    :math:`\\sin\\varphi \\approx \\sin\\theta_p + \\alpha\\cos\\theta_p` and
    :math:`\\cos\\varphi \\approx \\cos\\theta_p - \\alpha\\sin\\theta_p` (first-order Taylor
    series in α).  Putting these and :math:`C_l = C_{l,0} + C_{l,\\alpha}\\alpha` (3.137, slope
    per radian) into (3.117) multiplied by its denominator leaves a polynomial in α; it is of
    second degree, and its coefficients are q₁, q₂, q₃.
    """
    al, tp, lr, sig, F = sp.symbols("alpha theta_p lambda_r sigma' F", real=True)
    cl0, cla = sp.symbols("C_l0 C_lalpha", real=True)
    sin_phi = sp.series(sp.sin(al + tp), al, 0, 2).removeO()
    cos_phi = sp.series(sp.cos(al + tp), al, 0, 2).removeO()
    cl = cl0 + cla * al
    # (3.117) times σ'(sinφ + λ_r cosφ)/σ': C_l(sinφ + λ_r cosφ) - (4F/σ') sinφ(cosφ - λ_r sinφ)
    expr = sp.expand(cl * (sin_phi + lr * cos_phi)
                     - 4 * F / sig * sin_phi * (cos_phi - lr * sin_phi))
    poly = sp.Poly(expr, al)
    assert poly.degree() == 2
    q3, q2, q1 = (sp.simplify(c) for c in poly.all_coeffs())
    d1 = sp.cos(tp) - lr * sp.sin(tp)
    d2 = sp.sin(tp) + lr * sp.cos(tp)
    quad = q3 * al**2 + q2 * al + q1
    roots = tuple(sp.solve(sp.Eq(sp.Symbol("q3") * al**2 + sp.Symbol("q2") * al
                                 + sp.Symbol("q1"), 0), al))
    return SimplifiedMethodDerivation(
        symbols=dict(alpha=al, theta_p=tp, lambda_r=lr, sigma=sig, F=F, C_l0=cl0,
                     C_lalpha=cla),
        d1=d1, d2=d2, q1=q1, q2=q2, q3=q3, quadratic=quad, roots=roots)
