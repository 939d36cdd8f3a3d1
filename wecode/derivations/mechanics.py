"""sympy derivations for the basic mechanics of Section 4.3.1 (Eqs. 4.1-4.14)."""
from __future__ import annotations

import dataclasses

import sympy as sp

__all__ = ["CantileverUniformLoad", "cantilever_uniform_load", "RotationalWorkEnergy",
           "rotational_work_energy", "GearedSystemReferral", "geared_system_referral",
           "GyroscopicPrecession", "gyroscopic_precession"]


@dataclasses.dataclass(frozen=True)
class CantileverUniformLoad:
    """Statics of a cantilever under uniform load w, fixed at x = 0, free at x = L."""

    symbols: dict       #: x, s, w, L
    moment: sp.Expr     #: M(x) = ∫_x^L w (s − x) ds, the moment of the load outboard of x
    shear: sp.Expr      #: V(x) = ∫_x^L w ds
    moment_max: sp.Expr  #: M(0)
    total_load: sp.Expr  #: W = wL


def cantilever_uniform_load() -> CantileverUniformLoad:
    """(4.1)-(4.2) from the free body of the part of the beam outboard of x."""
    x, s, w, length = sp.symbols("x s w L", positive=True)
    moment = sp.factor(sp.integrate(w * (s - x), (s, x, length)))
    shear = sp.integrate(w, (s, x, length))
    return CantileverUniformLoad(symbols=dict(x=x, s=s, w=w, L=length), moment=moment,
                                 shear=sp.factor(shear), moment_max=moment.subs(x, 0),
                                 total_load=sp.integrate(w, (s, 0, length)))


@dataclasses.dataclass(frozen=True)
class RotationalWorkEnergy:
    """Work-energy for a rotating body: d/dt(½JΩ²) with JΩ̇ = Q (4.7) is QΩ (4.9)."""

    symbols: dict
    energy: sp.Expr          #: (4.8) ½JΩ(t)²
    energy_rate: sp.Expr     #: dE/dt with Ω̇ = Q/J substituted
    power: sp.Expr           #: (4.9) QΩ


def rotational_work_energy() -> RotationalWorkEnergy:
    """Differentiate (4.8) and substitute Newton's law (4.7)."""
    j, q = sp.symbols("J Q", positive=True)
    omega = sp.Function("Omega")(sp.Symbol("t"))
    energy = sp.Rational(1, 2) * j * omega**2
    rate = energy.diff(sp.Symbol("t")).subs(omega.diff(sp.Symbol("t")), q / j)
    return RotationalWorkEnergy(symbols=dict(J=j, Q=q, Omega=omega), energy=energy,
                                energy_rate=sp.simplify(rate), power=q * omega)


@dataclasses.dataclass(frozen=True)
class GearedSystemReferral:
    """Equations of motion of the geared system of Figure 4.1 and of its equivalent (Fig. 4.2).

    Coordinates: θ₁ of J₁, φ of gear 1 (gear 2 turns at nφ), θ₂ of J₂.  The gears are massless
    so φ is eliminated by its (static) equilibrium.  The equivalent system has J₁, K₁, n²K₂,
    n²J₂ with ψ₂ = θ₂/n the angle of J₂ referred to shaft 1.
    """

    symbols: dict
    kinetic_energy: sp.Expr        #: T of the original system
    potential_energy: sp.Expr      #: V of the original system
    original_equations: list       #: Lagrange's equations for θ₁, θ₂ after eliminating φ,
                                   #: with θ₂ = nψ₂ and the θ₂ equation multiplied by n
    equivalent_equations: list     #: Lagrange's equations of the n²-scaled chain in θ₁, ψ₂


def geared_system_referral() -> GearedSystemReferral:
    """Show by Lagrange's equations that referral multiplies K₂ and J₂ by n²."""
    tt = sp.Symbol("t")
    j1, j2, k1, k2, n = sp.symbols("J_1 J_2 K_1 K_2 n", positive=True)
    th1, ph, th2, psi2 = (sp.Function(name)(tt) for name in ("theta_1", "phi", "theta_2",
                                                             "psi_2"))

    def lagrange(lag, q):
        return sp.expand(lag.diff(q.diff(tt)).diff(tt) - lag.diff(q))

    kin = sp.Rational(1, 2) * (j1 * th1.diff(tt) ** 2 + j2 * th2.diff(tt) ** 2)
    pot = sp.Rational(1, 2) * (k1 * (th1 - ph) ** 2 + k2 * (n * ph - th2) ** 2)
    lag = kin - pot
    phi_static = sp.solve(lagrange(lag, ph), ph)[0]
    e1 = lagrange(lag, th1).subs(ph, phi_static)
    e2 = lagrange(lag, th2).subs(ph, phi_static)
    sub = {th2: n * psi2}
    original = [sp.simplify(e1.subs(sub).doit()), sp.simplify((n * e2).subs(sub).doit())]

    chi = sp.Function("chi")(tt)  # twist point between K1 and n^2 K2 (massless)
    kin_eq = sp.Rational(1, 2) * (j1 * th1.diff(tt) ** 2 + n**2 * j2 * psi2.diff(tt) ** 2)
    pot_eq = sp.Rational(1, 2) * (k1 * (th1 - chi) ** 2 + n**2 * k2 * (chi - psi2) ** 2)
    lag_eq = kin_eq - pot_eq
    chi_static = sp.solve(lagrange(lag_eq, chi), chi)[0]
    equivalent = [sp.simplify(lagrange(lag_eq, th1).subs(chi, chi_static)),
                  sp.simplify(lagrange(lag_eq, psi2).subs(chi, chi_static))]
    return GearedSystemReferral(
        symbols=dict(J1=j1, J2=j2, K1=k1, K2=k2, n=n, theta1=th1, theta2=th2, psi2=psi2),
        kinetic_energy=kin, potential_energy=pot, original_equations=original,
        equivalent_equations=equivalent)


@dataclasses.dataclass(frozen=True)
class GyroscopicPrecession:
    """A spin vector JΩ carried round a perpendicular axis at rate ω (Figure 4.3)."""

    symbols: dict
    angular_momentum: sp.Matrix   #: H(t) = JΩ (cos ωt, sin ωt, 0), precessing about z
    moment: sp.Matrix             #: dH/dt, the moment needed (4.5)
    cross_product: sp.Matrix      #: ω ẑ × JΩ (4.14)
    magnitude: sp.Expr            #: magnitude of dH/dt, JΩω (4.12)


def gyroscopic_precession() -> GyroscopicPrecession:
    """(4.12)-(4.14) from ΣM = dH/dt (4.5) for a precessing spin axis."""
    tt = sp.Symbol("t", real=True)
    j, spin, prec = sp.symbols("J Omega omega", positive=True)
    axis = sp.Matrix([sp.cos(prec * tt), sp.sin(prec * tt), 0])
    h = j * spin * axis
    moment = h.diff(tt)
    cross = sp.Matrix([0, 0, prec]).cross(j * spin * axis)
    return GyroscopicPrecession(symbols=dict(t=tt, J=j, Omega=spin, omega=prec),
                                angular_momentum=h, moment=moment, cross_product=cross,
                                magnitude=sp.simplify(sp.sqrt(moment.dot(moment))))
