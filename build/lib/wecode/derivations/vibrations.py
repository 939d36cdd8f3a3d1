"""sympy derivations for single degree of freedom vibration, Section 4.3.2.1 (Eqs. 4.15-4.28).

Each function solves or checks the closed forms of the book against their differential
equation.  ``residual`` fields are the closed form substituted into its equation of motion,
simplified: zero when the closed form solves it.
"""
from __future__ import annotations

import dataclasses

import sympy as sp

__all__ = ["UndampedFreeVibration", "undamped_free_vibration", "DampedFreeVibration",
           "damped_free_vibration", "ForcedVibration", "forced_vibration",
           "TorsionalVibration", "torsional_vibration"]

t = sp.Symbol("t", real=True)


@dataclasses.dataclass(frozen=True)
class UndampedFreeVibration:
    """Free undamped vibration m ẍ = −kx, (4.15)-(4.20)."""

    symbols: dict                #: t, m, k, x0, v0
    natural_frequency: sp.Expr   #: ω_n = √(k/m)
    dsolve_solution: sp.Expr     #: sympy's solution of (4.15) with x(0)=x0, ẋ(0)=v0
    book_4_16: sp.Expr           #: x0 cos(ω_n t)
    book_4_17: sp.Expr           #: x0 cos(ω_n t) + (v0/ω_n) sin(ω_n t)
    amplitude: sp.Expr           #: (4.19) C = √(x0² + (v0/ω_n)²)
    phase: sp.Expr               #: (4.20) φ = atan2(x0 ω_n, v0)
    book_4_18: sp.Expr           #: C sin(ω_n t + φ) with (4.19), (4.20)
    residual_4_16: sp.Expr       #: m x'' + k x for (4.16)
    residual_4_17: sp.Expr       #: m x'' + k x for (4.17)
    residual_4_18: sp.Expr       #: m x'' + k x for (4.18)


def undamped_free_vibration() -> UndampedFreeVibration:
    """Solve (4.15) with sympy and substitute (4.16)-(4.18) into it."""
    m, k = sp.symbols("m k", positive=True)
    x0, v0 = sp.symbols("x_0 v_0", real=True)
    x = sp.Function("x")
    wn = sp.sqrt(k / m)
    ode = sp.Eq(m * x(t).diff(t, 2), -k * x(t))
    sol = sp.dsolve(ode, x(t), ics={x(0): x0, x(t).diff(t).subs(t, 0): v0}).rhs
    f416 = x0 * sp.cos(wn * t)
    f417 = x0 * sp.cos(wn * t) + v0 / wn * sp.sin(wn * t)
    amp = sp.sqrt(x0**2 + (v0 / wn) ** 2)
    phase = sp.atan2(x0 * wn, v0)
    f418 = amp * sp.sin(wn * t + phase)

    def res(expr):
        return sp.simplify(m * expr.diff(t, 2) + k * expr)

    return UndampedFreeVibration(
        symbols=dict(t=t, m=m, k=k, x0=x0, v0=v0), natural_frequency=wn,
        dsolve_solution=sp.simplify(sol), book_4_16=f416, book_4_17=f417, amplitude=amp,
        phase=phase, book_4_18=f418, residual_4_16=res(f416), residual_4_17=res(f417),
        residual_4_18=sp.simplify(sp.expand_trig(res(f418))))


@dataclasses.dataclass(frozen=True)
class DampedFreeVibration:
    """Free damped vibration m ẍ = −cẋ − kx, (4.21)-(4.23)."""

    symbols: dict                     #: t, m, k, c, xi, C, phi, x0, v0
    characteristic_roots: list        #: roots of m s² + c s + k = 0
    critical_damping: sp.Expr         #: the c > 0 at which the discriminant vanishes (4.22)
    damped_frequency: sp.Expr         #: ω_d = ω_n √(1 − ξ²)
    book_4_23: sp.Expr                #: C e^{−ξω_n t} sin(ω_d t + φ)
    residual_4_23: sp.Expr            #: m x'' + c x' + k x for (4.23) with c = ξ c_c
    initial_conditions: tuple         #: (x(0), ẋ(0)) of (4.23) in terms of C and φ


def damped_free_vibration() -> DampedFreeVibration:
    """Critical damping from the characteristic equation; (4.23) substituted into (4.21)."""
    m, k, c, big_c = sp.symbols("m k c C", positive=True)
    xi = sp.Symbol("xi", positive=True)
    phi = sp.Symbol("phi", real=True)
    s = sp.Symbol("s")
    roots = sp.solve(m * s**2 + c * s + k, s)
    disc = sp.discriminant(m * s**2 + c * s + k, s)
    cc = [r for r in sp.solve(sp.Eq(disc, 0), c) if r.is_positive][0]
    wn = sp.sqrt(k / m)
    wd = wn * sp.sqrt(1 - xi**2)
    x = big_c * sp.exp(-xi * wn * t) * sp.sin(wd * t + phi)
    c_val = xi * cc
    residual = sp.simplify(m * x.diff(t, 2) + c_val * x.diff(t) + k * x)
    ics = (sp.simplify(x.subs(t, 0)), sp.simplify(x.diff(t).subs(t, 0)))
    return DampedFreeVibration(
        symbols=dict(t=t, m=m, k=k, c=c, xi=xi, C=big_c, phi=phi), characteristic_roots=roots,
        critical_damping=sp.simplify(cc), damped_frequency=wd, book_4_23=x,
        residual_4_23=residual, initial_conditions=ics)


@dataclasses.dataclass(frozen=True)
class ForcedVibration:
    """Steady response of m ẍ + cẋ + kx = F₀ sin ωt, (4.24)-(4.27), in r = ω/ω_n and ξ."""

    symbols: dict              #: t, m, k, xi, r, F0
    coefficients: dict         #: A, B of the particular solution A sin ωt + B cos ωt
    particular_solution: sp.Expr  #: A sin ωt + B cos ωt with the solved A, B
    amplitude_ratio: sp.Expr   #: x k / F0 = √(A² + B²) k / F0 (derived)
    tan_phase: sp.Expr         #: tan φ = −B/A with x = X sin(ωt − φ) (derived)
    book_4_27: sp.Expr         #: 1/√([1 − r²]² + [2ξr]²), the corrected (4.27)
    printed_4_27: sp.Expr      #: 1/√([1 − r²]² + [2ξr²]), as extracted
    residual_4_25: sp.Expr     #: (4.24) residual of the corrected (4.25) with (4.26)
    residual_printed_4_25: sp.Expr  #: (4.24) residual of the printed (4.25) (not zero)


def forced_vibration() -> ForcedVibration:
    """Particular solution of (4.24) by undetermined coefficients; (4.25) substituted back."""
    m, k, f0, r = sp.symbols("m k F_0 r", positive=True)
    xi = sp.Symbol("xi", positive=True)
    a, b = sp.symbols("A B", real=True)
    wn = sp.sqrt(k / m)
    w = r * wn
    c = 2 * xi * sp.sqrt(k * m)
    xp = a * sp.sin(w * t) + b * sp.cos(w * t)
    lhs = sp.expand(m * xp.diff(t, 2) + c * xp.diff(t) + k * xp - f0 * sp.sin(w * t))
    eqs = [lhs.coeff(sp.sin(w * t)), lhs.coeff(sp.cos(w * t))]
    coef = sp.solve(eqs, [a, b], dict=True)[0]
    # (x k/F0)^-2 = (F0/k)^2/(A^2 + B^2) is a polynomial in r and xi; the amplitude ratio is
    # its inverse square root.
    inv_sq = sp.expand(sp.simplify(f0**2 / (k**2 * (coef[a] ** 2 + coef[b] ** 2))))
    amp = 1 / sp.sqrt(inv_sq)
    tan_phi = sp.simplify(-coef[b] / coef[a])
    book = 1 / sp.sqrt((1 - r**2) ** 2 + (2 * xi * r) ** 2)
    printed = 1 / sp.sqrt((1 - r**2) ** 2 + (2 * xi * r**2))
    phi = sp.atan2(2 * xi * r, 1 - r**2)

    def residual(amplitude):
        x = f0 / k * amplitude * sp.sin(w * t - phi)
        expr = m * x.diff(t, 2) + c * x.diff(t) + k * x - f0 * sp.sin(w * t)
        expr = sp.expand_trig(sp.expand(expr))
        expr = expr.subs({sp.cos(phi): (1 - r**2) / sp.sqrt((1 - r**2) ** 2 + 4 * xi**2 * r**2),
                          sp.sin(phi): 2 * xi * r / sp.sqrt((1 - r**2) ** 2 + 4 * xi**2 * r**2)})
        return sp.simplify(expr)

    return ForcedVibration(
        symbols=dict(t=t, m=m, k=k, xi=xi, r=r, F0=f0), coefficients=coef,
        particular_solution=xp.subs(coef),
        amplitude_ratio=amp, tan_phase=tan_phi, book_4_27=book, printed_4_27=printed,
        residual_4_25=residual(book), residual_printed_4_25=residual(printed))


@dataclasses.dataclass(frozen=True)
class TorsionalVibration:
    """J θ̈ = −k_θ θ, (4.28), solved like (4.15)."""

    symbols: dict
    natural_frequency: sp.Expr
    dsolve_solution: sp.Expr
    residual: sp.Expr          #: J θ'' + k_θ θ for θ0 cos ω_n t + (θ̇0/ω_n) sin ω_n t


def torsional_vibration() -> TorsionalVibration:
    """Solve (4.28) with sympy; its free response has the form of (4.17)."""
    j, kt = sp.symbols("J k_theta", positive=True)
    th0, r0 = sp.symbols("theta_0 thetadot_0", real=True)
    th = sp.Function("theta")
    wn = sp.sqrt(kt / j)
    sol = sp.dsolve(sp.Eq(j * th(t).diff(t, 2), -kt * th(t)), th(t),
                    ics={th(0): th0, th(t).diff(t).subs(t, 0): r0}).rhs
    form = th0 * sp.cos(wn * t) + r0 / wn * sp.sin(wn * t)
    return TorsionalVibration(
        symbols=dict(t=t, J=j, k_theta=kt, theta0=th0, rate0=r0), natural_frequency=wn,
        dsolve_solution=sp.simplify(sol),
        residual=sp.simplify(j * form.diff(t, 2) + kt * form))
