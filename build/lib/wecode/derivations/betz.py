"""The Betz limit from actuator-disc momentum theory (Section 3.2 of the book).

Used by (3.145), whose no-drag, many-blade, high-λ limit is 16/27, and by the VAWT optimum
(3.174).
"""
from __future__ import annotations

import dataclasses

import sympy as sp

__all__ = ["BetzDerivation", "betz_limit"]


@dataclasses.dataclass(frozen=True)
class BetzDerivation:
    """Steps of the actuator-disc derivation."""

    a: sp.Symbol                 #: axial induction factor
    thrust_coefficient: sp.Expr  #: C_T = 4a(1 - a)
    power_coefficient: sp.Expr   #: C_P = 4a(1 - a)^2
    a_optimum: sp.Expr           #: root of dC_P/da in 0 < a < 1/2
    cp_max: sp.Expr              #: C_P at the optimum (16/27)


def betz_limit() -> BetzDerivation:
    """Derive C_P = 4a(1-a)² for the actuator disc and maximise it.

    Momentum: the wind speed at the disc is U(1-a) and far downstream U(1-2a), so the thrust
    is T = ṁ(U - U(1-2a)) with ṁ = ρA U(1-a), and the power is P = T U(1-a).  Normalising
    by ½ρAU² and ½ρAU³ gives C_T and C_P.  The optimum is the root of dC_P/da = 0 with
    0 < a < 1/2 (a = 1 is a minimum outside the model's range).

    Returns
    -------
    BetzDerivation
    """
    a, rho, area, u = sp.symbols("a rho A U", positive=True)
    mdot = rho * area * u * (1 - a)
    thrust = mdot * (u - u * (1 - 2 * a))
    power = thrust * u * (1 - a)
    ct = sp.factor(sp.simplify(thrust / (rho * area * u**2 / 2)))
    cp = sp.factor(sp.simplify(power / (rho * area * u**3 / 2)))
    roots = sp.solve(sp.diff(cp, a), a)
    a_opt = next(r for r in roots if 0 < r < sp.Rational(1, 2))
    return BetzDerivation(a=a, thrust_coefficient=ct, power_coefficient=cp,
                          a_optimum=a_opt, cp_max=sp.nsimplify(cp.subs(a, a_opt)))
