"""Internals of the blade element momentum solver (private to ``wecode.hawt``).

One element kernel, :func:`element_state`, turns a trial angle of the relative wind φ and the
element/operating-point data into the element state (residual, a, a′, F, α, C_l, C_d, C_n,
C_t) by the book's Method 2 relations (3.128)-(3.133).  Everything that uses those relations
calls it: the bracketed solver (its scan tables and its refinement), the hand-over of Method 1
and of the simplified method to Method 2, the fixed-point reference and the assembly of the
solution.  The λ-free part, :func:`element_terms`, is what the scan tabulates once per element
and blade pitch (for a C_P–λ curve the scan then costs one multiply-add per grid point).

The residual (Ning 2014, written without division by 1 − a or cos φ)

.. math:: R(\\varphi) = \\frac{\\sin\\varphi}{1-a(\\varphi)}
          - \\frac{\\cos\\varphi - q\\,C_{t,i}}{\\lambda_r},
          \\qquad q = \\frac{\\sigma'}{4F\\sin\\varphi},

is zero exactly where the velocity triangle (3.127) holds with a and a′ of (3.131)/(3.132)
and (3.133).  :mod:`wecode.hawt.bem` documents the root choice (the largest φ).

References
----------
Manwell, J. F., McGowan, J. G., Rogers, A. L. (2009) *Wind Energy Explained*, 2nd ed., Wiley,
Section 3.10.1.3.  Ning, S. A. (2014) A simple solution method for the blade element momentum
equations with guaranteed convergence. *Wind Energy* 17, 1327-1345.  Buhl, M. L. (2005) A new
empirical relationship between thrust coefficient and induction factor for the turbulent
windmill state. NREL/TP-500-36834.
"""
from __future__ import annotations

import dataclasses
import enum

import numpy as np

from ._element_kernels import (_angle_of_attack_deg, _angular_induction, _axial_induction,
                       _local_thrust_coefficient, _tip_loss_factor,
                       optimum_relative_wind_angle_kernel)

#: Local thrust coefficient above which (3.132) replaces (3.131).
HIGH_THRUST_SWITCH = 0.96
_SWITCH_TOL = 1e-2
_EPS = 1e-6          # as CCBlade: the residual is singular at φ = 0 itself


def _values(record):
    """The fields of a dataclass record, in order (not copied, unlike ``astuple``)."""
    return [getattr(record, f.name) for f in dataclasses.fields(record)]


class Branch(enum.IntEnum):
    """Which relation gives a at a trial φ (the mode of the element kernel)."""

    PHYSICAL = 0         #: momentum (3.131) where C_T,r ≤ 0.96 and a ≤ 1/2
    HIGH_THRUST = 1      #: the high-thrust relation ((3.132) or Buhl's) where self-consistent
    MOMENTUM = 2         #: momentum (3.131), any a (continued beyond its range)
    AUTO = 3             #: whichever applies (momentum where it holds, else high thrust)
    PROPELLER_BRAKE = 4  #: φ < 0, a > 1: momentum C_T = 4Fa(a − 1) (CCBlade; not in the book)


class Method(enum.IntEnum):
    """Solution method of an element, as reported in ``BEMSolution.method``."""

    METHOD1 = 1
    METHOD2 = 2


@dataclasses.dataclass(frozen=True)
class Options:
    """Solver options shared by every method (see ``Rotor.solve``)."""

    tip_loss: bool = True
    induction_drag: bool = False
    high_induction: str = "buhl"
    propeller_brake: str = "flag"   #: "flag": brake-state elements NaN; "solve": returned


@dataclasses.dataclass(frozen=True)
class Points:
    """Flat element-operating-point data: λ_r, section pitch θ [deg], σ′, r/R, element index."""

    lr: np.ndarray
    theta: np.ndarray
    sig: np.ndarray
    x: np.ndarray
    el: np.ndarray

    def take(self, idx):
        """The points ``idx`` (integer indices; as a column, so that they broadcast against
        trial φ rows)."""
        return Points(self.lr.take(idx)[:, None], self.theta.take(idx)[:, None],
                      self.sig.take(idx)[:, None], self.x.take(idx)[:, None],
                      self.el.take(idx)[:, None])


@dataclasses.dataclass(frozen=True)
class ElementState:
    """Element state at a trial φ (every field broadcast to φ's shape)."""

    residual: np.ndarray    #: R(φ); NaN where the branch is not defined
    scale: np.ndarray       #: |first| + |second| (the residual's size, for the tolerance)
    valid: np.ndarray       #: True where a root is a solution of the chosen branch
    a: np.ndarray           #: axial induction factor [-]
    a_prime: np.ndarray     #: angular induction factor (3.133) [-]
    F: np.ndarray           #: tip loss factor (3.128) [-]
    alpha_deg: np.ndarray   #: angle of attack (3.129) [deg]
    cl: np.ndarray          #: lift coefficient [-]
    cd: np.ndarray          #: drag coefficient [-]
    cn: np.ndarray          #: C_l cos φ + C_d sin φ [-]
    ct: np.ndarray          #: C_l sin φ − C_d cos φ [-]
    high: np.ndarray        #: True where the high-thrust relation gives a


def phi_grid():
    """Scan grid of φ [rad]: windmill range (0, π/2] dense near 0, then the fallbacks."""
    k = np.arange(1, 37)
    # quadratic spacing resolves small φ (high λ_r); 1° steps to 60°, 2° above.  Two roots
    # closer than the spacing can be missed (the solver then returns the next one down).
    windmill = np.unique(np.concatenate([[_EPS], 0.5 * np.pi * (k / 36.0) ** 2,
                                         np.radians(np.arange(1.0, 60.0, 1.0)),
                                         np.radians(np.arange(60.0, 90.0, 2.0))]))
    brake = np.concatenate([[-_EPS], -0.25 * np.pi * (np.arange(1, 25) / 24.0) ** 2])
    upper = 0.5 * np.pi + (0.5 * np.pi - 1e-3) * np.arange(1, 25) / 24.0
    return windmill, brake, upper


#: Prandtl's factor (3.120)/(3.128) and the start (3.121)/(3.124): the registered kernels.
def tip_loss(b, x, phi):
    """Prandtl's F at φ (the kernel of (3.120)/(3.128) at sin φ)."""
    return _tip_loss_factor(b, x, np.sin(phi))


optimum_phi = optimum_relative_wind_angle_kernel


# ------------------------------------------------------------------ high-thrust relations

def momentum_branch_valid(a, ct_low, high_induction):
    """Where (3.131) holds under the high-induction switch, at the momentum ``a``.

    Book: C_T,r ≤ 0.96 within ``_SWITCH_TOL`` (the printed branches do not meet exactly, and
    (3.130) carries drag that (3.131) leaves out); Buhl: a ≤ 0.4.
    """
    if high_induction == "book":
        return ct_low <= HIGH_THRUST_SWITCH + _SWITCH_TOL
    return a <= 0.4


def high_thrust_branch(K, F, high_induction):
    """(a, defined, valid) of the high-thrust branch at ``K = σ'C_n/sin²φ``.

    a solves K(1 − a)² = C_T(a) with (3.132) (``"book"``: valid where C_T,r > 0.96 within
    ``_SWITCH_TOL``) or Buhl's relation (valid where a ≥ 0.4).
    """
    if high_induction == "book":
        a_h, ok = _glauert_root(K, F)
        return a_h, ok, ok & (K * (1.0 - a_h) ** 2 > HIGH_THRUST_SWITCH - _SWITCH_TOL)
    a_h, ok = _buhl_root(K, F)
    return a_h, ok, ok & (a_h >= 0.4)


def _glauert_root(K, F):
    """a with K(1-a)² = C_T and a = (1/F)[0.143 + √(0.0203 - 0.6427(0.889 - C_T))] (3.132).

    Eliminating C_T gives a quadratic in a; on [0.143/F, 1) at most one root.
    """
    A = F * F - 0.6427 * K
    Bq = -0.286 * F + 2.0 * 0.6427 * K
    C = 0.143**2 - 0.0203 + 0.6427 * 0.889 - 0.6427 * K
    with np.errstate(divide="ignore", invalid="ignore"):
        disc = Bq * Bq - 4.0 * A * C
        sq = np.sqrt(np.maximum(disc, 0.0))
        lin = np.abs(A) < 1e-14
        r1 = np.where(lin, -C / Bq, (-Bq + sq) / (2.0 * A))
        r2 = np.where(lin, np.nan, (-Bq - sq) / (2.0 * A))
    lo = 0.143 / F
    ok1 = (disc >= 0) & (r1 >= lo) & (r1 < 1.0)
    ok2 = (disc >= 0) & (r2 >= lo) & (r2 < 1.0)
    a = np.where(ok1, r1, np.where(ok2, r2, 0.0))
    return a, ok1 | ok2


def _buhl_root(K, F):
    """Root a < 1 of K(1-a)² = 8/9 + (4F - 40/9)a + (50/9 - 4F)a² (Buhl 2005).

    Continued below a = 0.4 so that the residual has no artificial end.  The quadratic
    equals 2 at a = 1 whatever K and F; the branch root is 2C/(−B − √D), finite as A → 0.
    """
    A = 50.0 / 9.0 - 4.0 * F - K
    Bq = 4.0 * F - 40.0 / 9.0 + 2.0 * K
    C = 8.0 / 9.0 - K
    disc = Bq * Bq - 4.0 * A * C
    with np.errstate(divide="ignore", invalid="ignore"):
        a = 2.0 * C / (-Bq - np.sqrt(np.maximum(disc, 0.0)))
    ok = (disc >= 0) & np.isfinite(a) & (a < 1.0)
    return np.where(ok, a, 0.0), ok


def buhl_a_from_ct(ct, F):
    """a from Buhl's C_T(a) = 8/9 + (4F − 40/9)a + (50/9 − 4F)a² (the root ≥ 0.4)."""
    A = 50.0 / 9.0 - 4.0 * F
    Bq = 4.0 * F - 40.0 / 9.0
    C = 8.0 / 9.0 - ct
    disc = np.maximum(Bq * Bq - 4.0 * A * C, 0.0)
    return (-Bq + np.sqrt(disc)) / (2.0 * A)


# ------------------------------------------------------------------ the element kernel

@dataclasses.dataclass(frozen=True)
class Terms:
    """The λ-free part of the element state at φ: R = first − num/λ_r."""

    first: np.ndarray      #: sin φ/(1 − a) of the branch
    num: np.ndarray        #: cos φ/(1 + a′)  (so that cos φ/(λ_r(1 + a′)) = num/λ_r)
    valid: np.ndarray
    defined: np.ndarray
    a: np.ndarray
    a_prime: np.ndarray    #: a′ (3.133)
    F: np.ndarray
    alpha_deg: np.ndarray
    cl: np.ndarray
    cd: np.ndarray
    cn: np.ndarray
    ct: np.ndarray
    high: np.ndarray


def element_terms(phi, pts, branch, opts, foils, blades, sin_cos=None, base=None):
    """The λ-free element relations at ``phi`` (broadcast against ``pts``), Eqs. (3.128)-(3.133).

    Composed of the registered kernels: α (3.129), the airfoil, F (3.128), a (3.131) or the
    high-thrust branch, a′ (3.133).  R = first − num/λ_r with first = sin φ/(1 − a) and
    num = cos φ/(1 + a′) is (3.127) written as a residual (Ning 2014).

    Parameters
    ----------
    phi : numpy.ndarray
        Trial φ [rad].
    pts : Points
        Element data (λ_r is not used).
    branch : Branch or array of Branch
        Relation for a (scalar, or broadcast against ``phi``).
    opts : Options
    foils : wecode.hawt.bem._Airfoils
    blades : float
        B.
    sin_cos : tuple of numpy.ndarray, optional
        (sin φ, cos φ) if the caller has them.
    base : tuple, optional
        :func:`base_terms` at the same φ and points, if the caller has them (the terms of
        another branch share them).

    Returns
    -------
    Terms
    """
    alpha, cl, cd, s, c, F, Fs, a_m, a_prime, cn, ct, num = (
        base_terms(phi, pts, opts, foils, blades, sin_cos) if base is None else base)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        one = _scalar_branch(branch)
        if one in (_MOMENTUM, _HIGH):
            first, a, valid, defined, high = _one_branch(one, c, s, a_m, cl, cd, cn,
                                                         Fs, pts.sig, opts.high_induction)
        else:
            first, a, valid, defined, high = _any_branch(np.asarray(branch), c, s, a_m, cl,
                                                         cd, cn, Fs, pts.sig,
                                                         opts.high_induction)
    return Terms(first=first, num=num, valid=valid, defined=defined, a=a, a_prime=a_prime,
                 F=F, alpha_deg=alpha, cl=cl, cd=cd, cn=cn, ct=ct, high=high)


def base_terms(phi, pts, opts, foils, blades, sin_cos=None):
    """The branch-free part of :func:`element_terms`: (α, C_l, C_d, sin φ, cos φ, F, F with
    the tip node's F = 0 replaced by 1, a of (3.131), a′ of (3.133), C_n, C_t,
    cos φ/(1 + a′)), composed of the registered kernels (3.129), (3.128), (3.131), (3.133)."""
    alpha = _angle_of_attack_deg(np.degrees(phi), pts.theta)                  # (3.129)
    cl, cd = foils(alpha, pts.el)
    s, c = (np.sin(phi), np.cos(phi)) if sin_cos is None else sin_cos
    F = _tip_loss_factor(blades, pts.x, s) if opts.tip_loss else np.ones(np.shape(phi))
    Fs = np.where(F > 0, F, 1.0)          # F = 0 (tip node) is handled by the caller
    cd_i = cd if opts.induction_drag else 0.0
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        a_m = _axial_induction(s, c, pts.sig, cl, Fs, cd_i)                      # (3.131)
        a_prime = _angular_induction(s, c, pts.sig, cl, Fs, cd_i)                # (3.133)
        cn = cl * c + cd * s
        num = c / (1.0 + a_prime)
    return alpha, cl, cd, s, c, F, Fs, a_m, a_prime, cn, cl * s - cd * c, num


_MOMENTUM, _HIGH, _AUTO, _BRAKE = (int(Branch.MOMENTUM), int(Branch.HIGH_THRUST),
                                   int(Branch.AUTO), int(Branch.PROPELLER_BRAKE))


def _scalar_branch(branch):
    """``branch`` as an int if it is one branch (an int, a Branch or a 0-d array), else None
    (cheaper than ``np.ndim``: this is asked at every evaluation of the residual)."""
    if isinstance(branch, (int, np.integer)):
        return int(branch)
    if isinstance(branch, np.ndarray) and branch.ndim == 0:
        return int(branch)
    return None


def _one_branch(branch, c, s, a_m, cl, cd, cn, Fs, sig, high_induction):
    """(first, a, valid, defined, high) of the momentum or the high-thrust branch alone."""
    if branch == _MOMENTUM:
        ct_low = (_local_thrust_coefficient(sig, a_m, s, c, cl, cd)
                  if high_induction == "book" else None)                     # (3.130)
        return (s / (1.0 - a_m), a_m, momentum_branch_valid(a_m, ct_low, high_induction),
                True, False)
    a_h, ok, high_ok = high_thrust_branch(sig * cn / (s * s), Fs, high_induction)
    return s / (1.0 - a_h), a_h, high_ok, ok, True


def _any_branch(br, c, s, a_m, cl, cd, cn, Fs, sig, high_induction):
    """(first, a, valid, defined, high) for a branch per entry (Branch codes in ``br``)."""
    ct_low = _local_thrust_coefficient(sig, a_m, s, c, cl, cd)     # (3.130) at the momentum a
    low_ok = momentum_branch_valid(a_m, ct_low, high_induction)
    first_low = s / (1.0 - a_m)
    a_h, ok, high_ok = high_thrust_branch(sig * cn / (s * s), Fs, high_induction)
    first_high = s / (1.0 - a_h)
    use_high = (br == _HIGH) | ((br == _AUTO) & ~low_ok & high_ok)
    first = np.where(use_high, first_high, first_low)
    a = np.where(use_high, a_h, a_m)
    if np.any(br == _BRAKE):
        # propeller brake (CCBlade): C_T = 4Fa(a − 1), i.e. a = k/(k − 1), k = a_m/(1 − a_m)
        brake = br == _BRAKE
        k = a_m / (1.0 - a_m)
        a = np.where(brake, np.where(k > 1.0, k / (k - 1.0), 0.0), a)
        first = np.where(brake, np.where(k > 1.0, s * (1.0 - k), s), first)
    valid = np.select([br == int(Branch.PHYSICAL), br == _HIGH, br == _MOMENTUM],
                      [low_ok & (a_m <= 0.5), high_ok, low_ok], True)
    return first, a, valid, np.where(br == _HIGH, ok, True), use_high


def element_residual(phi, pts, branch, opts, foils, blades):
    """R(φ) of :func:`element_state` alone (the root search's inner loop).

    For the momentum branch only the terms of R are formed, from the same kernels: (3.129),
    the airfoil, (3.128), (3.131), (3.133); other branches go through :func:`element_terms`.
    """
    if _scalar_branch(branch) != _MOMENTUM:
        t = element_terms(phi, pts, branch, opts, foils, blades)
        return np.where(t.defined, t.first - t.num / pts.lr, np.nan)
    cl, cd = foils(_angle_of_attack_deg(np.degrees(phi), pts.theta), pts.el)     # (3.129)
    s, c = np.sin(phi), np.cos(phi)
    F = _tip_loss_factor(blades, pts.x, s) if opts.tip_loss else 1.0              # (3.128)
    Fs = np.where(F > 0, F, 1.0)
    cd_i = cd if opts.induction_drag else 0.0
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        a = _axial_induction(s, c, pts.sig, cl, Fs, cd_i)                          # (3.131)
        a_prime = _angular_induction(s, c, pts.sig, cl, Fs, cd_i)                  # (3.133)
        return s / (1.0 - a) - c / (1.0 + a_prime) / pts.lr


def consistent_triangle(s, c, a, a_prime):
    """True where the velocity triangle of (3.127) is physical: sin φ (``s``) has the sign of
    1 − a and cos φ (``c``) that of 1 + a′ (the residual is also zero at φ + π with both
    flipped)."""
    return (s * (1.0 - a) > 0) & (c * (1.0 + a_prime) > 0)


def element_state(phi, pts, branch, opts, foils, blades) -> ElementState:
    """The element state at a trial φ: the one residual-and-outputs kernel of the solver.

    Parameters
    ----------
    phi : numpy.ndarray
        Trial angle of the relative wind φ [rad], broadcast against ``pts``.
    pts : Points
        λ_r, section pitch θ_p,i [deg], σ′, r/R and element index.
    branch : Branch or array of Branch
        Relation for a (see :class:`Branch`).
    opts : Options
    foils : wecode.hawt.bem._Airfoils
    blades : float

    Returns
    -------
    ElementState
        ``residual`` is zero where (3.127) holds with a from (3.131)/(3.132) and a′ from
        (3.133); outside the branch's range it is continued (``valid`` says where a root of it
        solves the chosen branch), NaN where the branch is undefined.
    """
    s, c = np.sin(phi), np.cos(phi)
    t = element_terms(phi, pts, branch, opts, foils, blades, (s, c))
    second = t.num / pts.lr
    return ElementState(residual=np.where(t.defined, t.first - second, np.nan),
                        scale=np.abs(t.first) + np.abs(second),
                        valid=t.valid & consistent_triangle(s, c, t.a, t.a_prime), a=t.a,
                        a_prime=t.a_prime, F=t.F, alpha_deg=t.alpha_deg, cl=t.cl, cd=t.cd,
                        cn=t.cn, ct=t.ct, high=t.high)
