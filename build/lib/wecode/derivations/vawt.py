"""Closed forms of the single stream tube VAWT analysis (Section 3.14.2.1), derived with sympy.

* :func:`vawt_induction_derivation`: (3.157) → (3.166) → (3.167) → (3.168) → (3.169) → (3.170),
  a ≈ (1/16)(Bc/R)C_l,α λ, each approximation named.
* :func:`vawt_power_derivation`: (3.164) with (3.165), (3.171) and small angles → (3.172), then
  (3.173) and its optimum (3.174), a = 1/3 and C_P,max = 16/27 without drag.
* :func:`vawt_energy_identity`: λ sin α = (1−a) cos(φ + α), which makes the lift's power equal
  to the thrust times the wind speed at the rotor, so that C_P = 4a(1−a)² exactly without drag.
* :func:`vawt_streamtube_derivation`: (3.175)-(3.177) → (3.178).
"""
from __future__ import annotations

import dataclasses
import functools

import sympy as sp

from .betz import betz_limit

__all__ = ["VawtInductionDerivation", "VawtPowerDerivation", "vawt_induction_derivation",
           "vawt_power_derivation", "vawt_energy_identity", "vawt_streamtube_derivation"]

_phi = sp.Symbol("varphi", real=True)
_y = sp.Symbol("y", positive=True)
_sigma = sp.Symbol("sigma", positive=True)        # Bc/R
_cla = sp.Symbol("C_l_alpha", positive=True)
_cd0 = sp.Symbol("C_d0", nonnegative=True)
_a = sp.Symbol("a", real=True)
_lam = sp.Symbol("lambda", positive=True)


def _integrate(expr):
    return sp.simplify(sp.integrate(sp.expand(expr), (_phi, 0, 2 * sp.pi)))


@dataclasses.dataclass(frozen=True)
class VawtInductionDerivation:
    """Steps from (3.157) to (3.170).  Every ``rhs_*`` is the right side of 1/(1 − a) = ...."""

    symbols: dict            #: phi, y, sigma (= Bc/R), C_l_alpha, a, lambda
    approximations: tuple    #: the approximations, in the order they are made
    integrand_3_157: sp.Expr  #: integrand of (3.157), with C_l still a function of alpha
    integrand_3_166: sp.Expr  #: (3.166): C_l = C_l,α α, cos(φ+α) → cos φ, α = cos φ / y
    integrand_3_167: sp.Expr  #: (3.167): the bracket expanded
    integrand_3_168: sp.Expr  #: (3.168): sin² + cos² = 1
    rhs_3_169: sp.Expr        #: (3.169) after integration: 1 + σC_l,α(y + 1/y)/16
    rhs_3_169_high_tsr: sp.Expr  #: (3.169) with y ≫ 1: 1 + σC_l,α y/16
    a_3_170: sp.Expr          #: (3.170) solved from (3.169, y ≫ 1) with y = λ/(1−a)
    a_with_inverse_y: sp.Expr  #: a from (3.169) keeping 1/y (the root of a quadratic, a < 1/2)
    steps_agree: dict         #: printed step → True if it equals the step before


@functools.lru_cache(maxsize=None)
def vawt_induction_derivation() -> VawtInductionDerivation:
    """Derive the high-λ induction factor (3.170) from the single stream tube balance (3.157).

    Approximations (in the order made):

    1. linear lift of a symmetric airfoil, C_l = C_l,α α (3.165);
    2. the high-λ angle of attack (3.150), α = (1 − a) cos φ/λ = cos φ/y;
    3. cos(φ + α) ≈ cos φ (small α);
    4. y ≫ 1 in (3.169): y + 1/y ≈ y.

    Given the last form of (3.169), (3.170) is exact: a/(1 − a) = σC_l,α y/16 with y = λ/(1 − a)
    gives a = σC_l,α λ/16.

    Returns
    -------
    VawtInductionDerivation
    """
    phi, y, sigma, cla, a, lam = _phi, _y, _sigma, _cla, _a, _lam
    alpha = sp.Function("alpha")(phi)
    cl = sp.Function("C_l")
    bracket = (y + sp.sin(phi)) ** 2 + sp.cos(phi) ** 2
    i157 = bracket * cl(alpha) * sp.cos(phi + alpha)
    # (3.166): linear lift, cos(φ + α) ≈ cos φ, α = cos φ / y
    i166 = bracket * cla * (sp.cos(phi) / y) * sp.cos(phi)
    # (3.167) as printed: {y² + 2y sin φ + sin² φ + cos² φ} C_l,α (1/y) cos² φ
    i167 = (y**2 + 2 * y * sp.sin(phi) + sp.sin(phi) ** 2 + sp.cos(phi) ** 2) * cla / y \
        * sp.cos(phi) ** 2
    # (3.168) as printed: {y + 2 sin φ + 1/y} C_l,α cos² φ
    i168 = (y + 2 * sp.sin(phi) + 1 / y) * cla * sp.cos(phi) ** 2
    # prefactors: (3.166) has (1/8)σ(1/2π); (3.167), (3.168) have (1/16)σ(1/π): the same number
    pre166 = sigma / 8 / (2 * sp.pi)
    pre167 = sigma / 16 / sp.pi
    rhs166 = 1 + pre166 * _integrate(i166)
    rhs167 = 1 + pre167 * _integrate(i167)
    rhs168 = 1 + pre167 * _integrate(i168)
    rhs169 = 1 + sigma * cla / 16 * (y + 1 / y)
    rhs169_hi = 1 + sigma * cla / 16 * y
    agree = {
        "3.166 from 3.157": sp.simplify(i157.subs(cl(alpha), cla * alpha)
                                        .subs(sp.cos(phi + alpha), sp.cos(phi))
                                        .subs(alpha, sp.cos(phi) / y) - i166) == 0,
        "3.167 from 3.166": sp.simplify(pre166 * i166 - pre167 * i167) == 0,
        "3.168 from 3.167": sp.simplify(i167 - i168) == 0,
        "3.169 from 3.168": sp.simplify(rhs168 - rhs169) == 0,
        "3.166 = 3.169 (integrated)": sp.simplify(rhs166 - rhs169) == 0 and
        sp.simplify(rhs167 - rhs169) == 0,
        "3.169 high-tsr limit": sp.limit((rhs169 - 1) / (rhs169_hi - 1), y, sp.oo) == 1,
    }
    sol = sp.solve(sp.Eq(1 / (1 - a), rhs169_hi.subs(y, lam / (1 - a))), a)
    a170 = sp.simplify(sol[0]) if len(sol) == 1 else sol
    agree["3.170 from 3.169"] = sp.simplify(a170 - sigma * cla * lam / 16) == 0
    # Keeping 1/y: a/(1−a) = k(λ/(1−a) + (1−a)/λ), a quadratic in a; its root below 1/2.
    k = sigma * cla / 16
    quad = sp.expand((a - k * lam) * lam - k * (1 - a) ** 2)
    roots = sp.solve(quad, a)
    # the root that tends to σC_l,αλ/16 as σ → 0 (the other one exceeds 1)
    sample = {sigma: sp.Rational(1, 10), cla: 2 * sp.pi, lam: 5}
    a_inv = sp.simplify(min(roots, key=lambda r: float(r.subs(sample))))
    return VawtInductionDerivation(
        symbols={"phi": phi, "y": y, "sigma": sigma, "C_l_alpha": cla, "a": a, "lambda": lam},
        approximations=(
            "linear lift of a symmetric airfoil: C_l = C_l,alpha * alpha (3.165)",
            "high-lambda angle of attack: alpha = (1-a) cos(phi)/lambda = cos(phi)/y (3.150)",
            "small angle: cos(phi + alpha) = cos(phi)",
            "y >> 1: y + 1/y = y in (3.169)",
        ),
        integrand_3_157=i157, integrand_3_166=i166, integrand_3_167=i167, integrand_3_168=i168,
        rhs_3_169=rhs169, rhs_3_169_high_tsr=rhs169_hi, a_3_170=a170, a_with_inverse_y=a_inv,
        steps_agree=agree)


@dataclasses.dataclass(frozen=True)
class VawtPowerDerivation:
    """Steps from (3.164) to (3.174)."""

    symbols: dict
    approximations: tuple
    cp_3_172: sp.Expr          #: (3.172) as derived (with 1/4)
    cp_3_172_printed: sp.Expr  #: (3.172) as printed (with 1/(4π))
    cp_3_173: sp.Expr          #: (3.173): 4a(1−a)² − σC_d,0λ³/2
    a_optimum: sp.Expr         #: (3.174): 1/3
    cp_max: sp.Expr            #: (3.174): 16/27
    printed_3_172_is_wrong: bool
    steps_agree: dict


@functools.lru_cache(maxsize=None)
def vawt_power_derivation() -> VawtPowerDerivation:
    """Derive (3.172)-(3.174) from (3.164) with linear lift, constant drag and small angles.

    (3.164) is C_P = (λ/4π)σ∫(U_rel/U)²(C_l sin α − C_d cos α)dφ.  With
    (U_rel/U)² = (1−a)²{(y + sin φ)² + cos² φ} (3.147), C_l = C_l,α α (3.165), C_d = C_d,0 (3.171),
    sin α ≈ α, cos α ≈ 1 and α = cos φ/y (3.150), the integral is elementary.  Then y² + 1 ≈ y²,
    (1−a)y = λ and σC_l,αλ = 16a (3.170) give (3.173), whose no-drag maximum is (3.174).

    Returns
    -------
    VawtPowerDerivation
    """
    phi, y, sigma, cla, cd0, a, lam = _phi, _y, _sigma, _cla, _cd0, _a, _lam
    w2 = (1 - a) ** 2 * ((y + sp.sin(phi)) ** 2 + sp.cos(phi) ** 2)
    alpha = sp.cos(phi) / y
    integrand = w2 * (cla * alpha * alpha - cd0)
    cp = sp.simplify(lam / (4 * sp.pi) * sigma * _integrate(integrand))
    cp = sp.simplify(cp.subs(lam, y * (1 - a)))  # express with y, then the book's grouping
    cp172 = (sp.Rational(1, 4) * sigma * cla / lam * (1 - a) ** 4 * (y**2 + 1)
             - sp.Rational(1, 2) * sigma * cd0 * lam * (1 - a) ** 2 * (y**2 + 1))
    cp172_printed = (1 / (4 * sp.pi) * sigma * cla / lam * (1 - a) ** 4 * (y**2 + 1)
                     - sp.Rational(1, 2) * sigma * cd0 * lam * (1 - a) ** 2 * (y**2 + 1))
    on_y = {lam: y * (1 - a)}
    agree = {"3.172 from 3.164": sp.simplify(cp - cp172.subs(on_y)) == 0}
    printed_wrong = sp.simplify(cp - cp172_printed.subs(on_y)) != 0
    # (3.173): y² + 1 → y², then (1 − a) y = λ, then σ C_l,α λ = 16 a
    hi = cp172.subs(y**2 + 1, y**2).subs(y, lam / (1 - a))
    hi = sp.simplify(hi.subs(cla, 16 * a / (sigma * lam)))
    cp173 = 4 * a * (1 - a) ** 2 - sp.Rational(1, 2) * sigma * cd0 * lam**3
    agree["3.173 from 3.172"] = sp.simplify(hi - cp173) == 0
    # the only approximation from (3.172) to (3.173) besides (3.170): both terms carry the
    # same factor (y² + 1)/y², which tends to 1 as y → ∞
    agree["3.172 / 3.173 -> 1 as y -> oo"] = sp.limit(
        sp.simplify(cp172.subs(lam, y * (1 - a)) / cp172.subs(y**2 + 1, y**2)
                    .subs(lam, y * (1 - a))), y, sp.oo) == 1
    betz = betz_limit()
    no_drag = cp173.subs(cd0, 0)
    agree["3.173 without drag = actuator disc"] = sp.simplify(
        no_drag - betz.power_coefficient.subs(betz.a, a)) == 0
    crit = [r for r in sp.solve(sp.diff(no_drag, a), a) if 0 < r < sp.Rational(1, 2)]
    a_opt = crit[0]
    return VawtPowerDerivation(
        symbols={"phi": phi, "y": y, "sigma": sigma, "C_l_alpha": cla, "C_d0": cd0, "a": a,
                 "lambda": lam},
        approximations=(
            "linear lift (3.165) and constant drag (3.171)",
            "small angles: sin(alpha) = alpha, cos(alpha) = 1, alpha = cos(phi)/y (3.150)",
            "y >> 1: y^2 + 1 = y^2, and (1-a) y = lambda (3.158)",
            "a = sigma C_l,alpha lambda / 16 (3.170) in the lift term",
        ),
        cp_3_172=cp172, cp_3_172_printed=cp172_printed, cp_3_173=cp173, a_optimum=a_opt,
        cp_max=sp.nsimplify(no_drag.subs(a, a_opt)), printed_3_172_is_wrong=printed_wrong,
        steps_agree=agree)


@functools.lru_cache(maxsize=None)
def vawt_energy_identity() -> sp.Expr:
    """λ sin α − (1 − a) cos(φ + α), simplified with α from (3.149); it is identically zero.

    So the lift's share of the power integrand of (3.164), λ(U_rel/U)²C_l sin α, equals
    (1−a)(U_rel/U)²C_l cos(φ + α): the thrust integrand of (3.156) times (1 − a).  Lift does no
    work in the blade's frame, and the power is the thrust times the wind speed U(1−a) at the
    rotor: without drag the single stream tube gives C_P = 4a(1−a)² exactly, at any λ.
    """
    phi, a, lam = _phi, sp.Symbol("a", positive=True), _lam
    s = lam + (1 - a) * sp.sin(phi)
    n = (1 - a) * sp.cos(phi)
    r = sp.sqrt(s**2 + n**2)
    # sin α = n/r, cos α = s/r for α = atan2(n, s)
    expr = lam * n / r - (1 - a) * (sp.cos(phi) * s / r - sp.sin(phi) * n / r)
    return sp.simplify(expr)


@functools.lru_cache(maxsize=None)
def vawt_streamtube_derivation() -> dict:
    """(3.178) from the momentum force (3.175) and the one-point blade force (3.176)-(3.177).

    Returns
    -------
    dict
        ``"a(1-a)"``: the right side solved from (3.175) = 2(B/2π)·(3.177);
        ``"printed"``: (3.178) as printed; ``"agree"``: True when they are equal.
    """
    phi = _phi
    r, dphi, rho, u, b, c, w, clv, al = sp.symbols("R Delta_varphi rho U B c U_rel C_l alpha",
                                                   positive=True)
    q = sp.Symbol("q")  # q = a(1 − a)
    momentum = r * sp.cos(phi) * dphi * rho * 2 * q * u**2
    blade = 2 * b / (2 * sp.pi) * sp.Rational(1, 2) * rho * w**2 * c * clv * sp.cos(phi + al) * dphi
    solved = sp.solve(sp.Eq(momentum, blade), q)[0]
    printed = 1 / (4 * sp.pi) * (b * c / r) * (w / u) ** 2 * clv * sp.cos(phi + al) / sp.cos(phi)
    return {"a(1-a)": sp.simplify(solved), "printed": printed,
            "agree": sp.simplify(solved - printed) == 0}
