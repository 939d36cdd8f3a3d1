"""Derivations for Section 4.3.2.2: the uniform cantilever and the Myklestad sequence equations.

* :func:`euler_cantilever_derivation`: the mode shape (4.29) solves the Euler beam equation and
  the four cantilever boundary conditions exactly when (βL) solves (4.32); (4.30) ⇒ (4.31); the
  dimensions of (4.30)-(4.31).
* :func:`myklestad_sequence_derivation`: the sequence equations (4.33b)-(4.37) from the free
  body of one section of a rotating lumped beam (Figure 4.9), with small angles.
"""
from __future__ import annotations

import dataclasses

import sympy as sp
from sympy.physics.units import length as _length, mass as _mass, time as _time
from sympy.physics.units.systems.si import dimsys_SI

__all__ = ["EulerCantileverDerivation", "euler_cantilever_derivation",
           "MyklestadSequenceDerivation", "myklestad_sequence_derivation"]


@dataclasses.dataclass(frozen=True)
class EulerCantileverDerivation:
    """The uniform cantilever, checked symbolically."""

    x: sp.Symbol
    L: sp.Symbol
    beta: sp.Symbol
    mode_shape: sp.Expr            #: (4.29) with A = 1
    beam_equation_residual: sp.Expr  #: y'''' - β⁴ y, simplified (0)
    y_at_root: sp.Expr             #: y(0) (0)
    slope_at_root: sp.Expr         #: y'(0) (0)
    moment_at_tip: sp.Expr         #: y''(L) = 2β²(1 + cosh βL cos βL)/(cosh βL + cos βL)
    moment_at_tip_check: sp.Expr   #: y''(L) minus that closed form, simplified (0)
    shear_at_tip: sp.Expr          #: y'''(L), simplified (0)
    frequency: sp.Expr             #: ω solved from (4.30): (4.31)
    dimension_of_beta_l4: dict     #: dimensions of ρ̃ω²L⁴/(EI) ({}: dimensionless)
    dimension_of_beta_l4_extracted: dict  #: dimensions of ρ̃ω²/(EIL⁴) as extracted
    dimension_of_frequency: dict   #: dimensions of (4.31) ({time: -1})


def _dims(expr_of_dims) -> dict:
    return {str(k): v for k, v in
            dimsys_SI.get_dimensional_dependencies(expr_of_dims).items()}


def euler_cantilever_derivation() -> EulerCantileverDerivation:
    """Check (4.29)-(4.32) of the uniform cantilever with sympy.

    The free-vibration beam equation EI y'''' = ρ̃ω² y has solutions cosh, cos, sinh, sin of
    βx with β⁴ = ρ̃ω²/EI.  With the coefficient σ = (sinh βL - sin βL)/(cosh βL + cos βL) of
    (4.29), y(0) = y'(0) = 0 (clamped root) and y'''(L) = 0 (no shear at the tip) hold
    identically, and the last condition y''(L) = 0 (no moment at the tip) reduces to
    2β²(1 + cosh βL cos βL)/(cosh βL + cos βL) = 0, i.e. the frequency equation (4.32).

    Returns
    -------
    EulerCantileverDerivation
    """
    x, L, beta = sp.symbols("x L beta", positive=True)
    omega, rho, EI = sp.symbols("omega rho_tilde EI", positive=True)
    b = beta * L
    sigma = (sp.sinh(b) - sp.sin(b)) / (sp.cosh(b) + sp.cos(b))
    y = sp.cosh(beta * x) - sp.cos(beta * x) - sigma * (sp.sinh(beta * x) - sp.sin(beta * x))
    residual = sp.simplify(sp.diff(y, x, 4) - beta**4 * y)
    d = [sp.diff(y, x, k) for k in range(4)]
    # y''(L) = 2β²(1 + cosh βL cos βL)/(cosh βL + cos βL): check by clearing the denominator.
    moment_tip = 2 * beta**2 * (1 + sp.cosh(b) * sp.cos(b)) / (sp.cosh(b) + sp.cos(b))
    check = sp.expand(sp.cancel(d[2].subs(x, L) * (sp.cosh(b) + sp.cos(b)))
                      - 2 * beta**2 * (1 + sp.cosh(b) * sp.cos(b)))
    moment_tip_check = sp.simplify(check.rewrite(sp.exp))
    shear_tip = sp.simplify(sp.together(d[3].subs(x, L)))
    # (4.30) corrected: (βL)^4 = ρ̃ ω² L⁴ / EI; solve for ω > 0.
    beta_l = sp.Symbol("beta_L", positive=True)
    freq = sp.solve(sp.Eq(beta_l**4, rho * omega**2 * L**4 / EI), omega)[0]
    # Dimensions: EI [kg m³ s⁻²], ρ̃ [kg m⁻¹], L [m], ω [s⁻¹].
    dEI, drho, dL, dw = _mass * _length**3 / _time**2, _mass / _length, _length, 1 / _time
    return EulerCantileverDerivation(
        x=x, L=L, beta=beta, mode_shape=y, beam_equation_residual=residual,
        y_at_root=sp.simplify(d[0].subs(x, 0)), slope_at_root=sp.simplify(d[1].subs(x, 0)),
        moment_at_tip=moment_tip, moment_at_tip_check=moment_tip_check,
        shear_at_tip=shear_tip, frequency=freq,
        dimension_of_beta_l4=_dims(drho * dw**2 * dL**4 / dEI),
        dimension_of_beta_l4_extracted=_dims(drho * dw**2 / (dEI * dL**4)),
        dimension_of_frequency=_dims(sp.sqrt(dEI / drho) / dL**2),
    )


@dataclasses.dataclass(frozen=True)
class MyklestadSequenceDerivation:
    """The sequence equations derived from the free body of one section (Figure 4.9)."""

    symbols: dict                 #: the symbols used, by name
    tension: sp.Expr              #: F_{i+1}   (4.33b)
    shear: sp.Expr                #: S_{i+1}   (4.34)
    moment: sp.Expr               #: M_{i+1}   (4.35)
    slope: sp.Expr                #: θ_{i+1}   (4.36)
    deflection: sp.Expr           #: y_{i+1}   (4.37)
    printed_shear: sp.Expr        #: (4.34) as the extraction shows it
    printed_moment: sp.Expr       #: (4.35) as printed (reconstructed from the extraction)
    printed_slope: sp.Expr        #: (4.36) as printed
    printed_deflection: sp.Expr   #: (4.37) as printed


def myklestad_sequence_derivation() -> MyklestadSequenceDerivation:
    """Derive (4.33b)-(4.37) from equilibrium and bending of one section, small angles.

    Section i runs from station i (mass m_i, outboard) to station i + 1; s is measured from
    station i towards the attachment.  Forces on the outboard part at a cut: S, perpendicular
    to the undeflected axis, and the centrifugal tension F, parallel to it; the bending moment
    M = EI d²y/ds².  The equations are:

    1. the centrifugal force of mass m_i at radius x_i adds to the tension:
       F_{i+1} = F_i + Ω² m_i x_i;
    2. vertical equilibrium of mass m_i, whose inertia load in harmonic motion at ω is
       m_i ω² y_i: S_{i+1} = S_i - m_i ω² y_i (F is parallel to the undeflected axis, so it has
       no vertical component: no F θ term);
    3. moment equilibrium of the section about station i + 1: the shear arm is l_i and the
       tension arm is the rise y_{i+1} - y_i: M_{i+1} = M_i - S_{i+1} l_i + F_{i+1}(y_{i+1} - y_i);
    4. bending of the massless section with the moment M(s) = M_{i+1} + S_{i+1}(l_i - s)
       (shear constant along it, the moment taken linear as in the book): θ and y at station
       i + 1 by integrating M/EI once and twice.

    Solving 3 together with 4 (y_{i+1} appears in 3) gives (4.35).

    Returns
    -------
    MyklestadSequenceDerivation
    """
    names = "y_i theta_i M_i S_i F_i m_i omega Omega x_i l_i EI_i s"
    y, th, M, S, F, m, w, Om, x, l, EI, s = sp.symbols(names, real=True)
    S1, M1, th1, y1 = sp.symbols("S_next M_next theta_next y_next", real=True)
    F1 = F + Om**2 * m * x
    moment_s = M1 + S1 * (l - s)
    eqs = [
        sp.Eq(S1, S - m * w**2 * y),
        sp.Eq(M1, M - S1 * l + F1 * (y1 - y)),
        sp.Eq(th1, th + sp.integrate(moment_s / EI, (s, 0, l))),
        sp.Eq(y1, y + th * l + sp.integrate((l - s) * moment_s / EI, (s, 0, l))),
    ]
    sol = sp.solve(eqs, [S1, M1, th1, y1], dict=True)[0]
    shear = sp.simplify(sol[S1])
    moment = sp.simplify(sol[M1])
    slope = sp.simplify(sol[th1])
    defl = sp.simplify(sol[y1])
    printed_shear = S - m * w**2 * y - F1 * th
    printed_moment = ((M - S1 * (l - F1 * l**3 / (3 * EI)) + F1 * th * l)
                      / (1 - F1 * l**2 / (2 * EI))).subs(S1, shear)
    printed_slope = th + M1 * l / EI + S1 * l**2 / (2 * EI)
    printed_defl = y + th * l + M1 * l**2 / (2 * EI) + S1 * l**3 / (3 * EI)
    sub = {S1: shear, M1: moment}
    symbols = dict(zip(names.split(), (y, th, M, S, F, m, w, Om, x, l, EI, s)))
    return MyklestadSequenceDerivation(
        symbols=symbols, tension=F1, shear=shear, moment=moment, slope=slope, deflection=defl,
        printed_shear=printed_shear, printed_moment=printed_moment,
        printed_slope=printed_slope.subs(sub), printed_deflection=printed_defl.subs(sub))
