"""Limits of validity and known failure modes of each model, and what the code does there.

The numbers in the text are taken from the code (its constants and thresholds) or computed
here, so that the book's validation page cannot state a limit the code does not have.
"""
from __future__ import annotations

import dataclasses
import functools

import numpy as np

from ._annulus import annulus_power, best_annulus_power, optimum_rotor_power  # noqa: F401
from ._format import pct

__all__ = ["Limit", "LIMITS", "limits_of_validity", "BadInput", "bad_inputs"]


@dataclasses.dataclass(frozen=True)
class Limit:
    """One limit of a model: where it stops being valid and what the code does there."""

    model: str      #: the model, as in the validation table
    section: str    #: textbook section of the chapter page that discusses it
    limit: str      #: where the model stops being valid, or how it fails
    behaviour: str  #: what wecode does there
    action: str     #: "raises", "flags", "warns", "returns" (documented, no signal)

    @property
    def label(self) -> str:
        return "sec-" + self.section.replace(".", "-")


def _exc(cls) -> str:
    """An exception class and its documented base: ``NoMomentumSolutionError (ValueError)``."""
    base = cls.__mro__[1].__name__
    return f"`{cls.__name__}` (a `{base}`)" if cls.__module__ != "builtins" else f"`{cls.__name__}`"


@functools.lru_cache(maxsize=None)
def _phase_vi_stall():
    import wecode.hawt as wecode_hawt
    m = wecode_hawt.nrel_phase_vi_measured()
    m = m[m["wind_speed_ms"] == 15.0].reset_index(drop=True)
    keys = ["fast-outboard", "osu-viterna"]
    pred = wecode_hawt.phase_vi_predictions(m["wind_speed_ms"].to_numpy(), m["rpm"].to_numpy(),
                                       m["rho_kg_m3"].to_numpy(), models=keys)
    return {k: float(100 * g["torque_Nm"].to_numpy()[0] / m["torque_Nm"].to_numpy()[0])
            for k, g in pred.groupby("model", sort=False)}


def sandia_comparison_converged(model):
    """The ``converged`` mask of the Sandia comparison of ``model``."""
    from .vawt import sandia_comparison
    return sandia_comparison(model).converged


def _sandia_converged_max(model):
    from .vawt import sandia_comparison
    c = sandia_comparison(model)
    return float(c.tsr[c.converged].max()), float(c.tsr.max())


def _simplified_low_tsr_error():
    import wecode.hawt as h
    foil = h.naca4415_wf1_airfoil()
    r = h.element_midpoints(5.0, 10, 0.5)
    dp = foil.design_point()
    blade = h.optimum_blade(7.0, blades=3, radius=5.0, r=r, cl_design=dp.cl,
                            alpha_design_deg=dp.alpha_deg)
    rotor = h.Rotor(5.0, 3, r, blade.chord, blade.twist_deg, foil, hub_radius=0.5)
    tip = blade.pitch_deg
    m1 = rotor.solve(4.0, tip, method=1)
    sm = rotor.solve(4.0, tip, method="simplified")
    ok = m1.element_method == 1
    return float(np.abs(sm.alpha_deg - m1.alpha_deg)[ok].max()), float(m1.alpha_deg[ok].max())


def stalling_polar():
    """A tabulated polar over −20…30° that stalls at 12° (linear lift below it): the polar of
    the propeller-brake row (issue 27)."""
    from ..hawt import Airfoil
    al = np.arange(-20.0, 30.01, 1.0)
    cl = np.where(al <= 12, 0.25 + 0.1 * al, np.maximum(1.45 - 0.06 * (al - 12), 0.95))
    cl = np.where(al < -10, -0.75 + 0.02 * (al + 10), cl)
    cd = 0.008 + 0.0002 * al**2 + np.where(np.abs(al) > 12, 0.02 * (np.abs(al) - 12), 0.0)
    return Airfoil(al, cl, cd)


@functools.lru_cache(maxsize=None)
def bem_propeller_brake_sweep():
    """(brake-state elements, operating points with one, operating points) of the 3.10 design
    rotor with :func:`stalling_polar` over λ 0.5-20 and pitch −10…30°."""
    import wecode.hawt as h
    d = h.design_rotor(7.0, 3, 5.0, stalling_polar(), n_elements=20, hub_radius=0.5)
    lam, pitch = np.meshgrid(np.linspace(0.5, 20.0, 40), np.arange(-10.0, 30.1, 5.0))
    sol = d.rotor.solve(lam.ravel(), pitch.ravel(), propeller_brake="solve")
    pb = sol.propeller_brake
    return int(pb.sum()), int(pb.any(axis=1).sum()), int(lam.size)


@functools.lru_cache(maxsize=None)
def fixed_point_at_the_3_10_design():
    """(elements the plain iteration leaves unconverged, C_P of the default fixed point) at
    the 3.10 design point (S809, λ 7, 20 elements, hub 0.5 m)."""
    import wecode.hawt as h
    d = h.design_rotor(7.0, 3, 5.0, h.s809_airfoil(), n_elements=20, hub_radius=0.5)
    plain = d.rotor.solve(7.0, d.pitch_deg, method="fixed_point", relaxation=1.0)
    default = d.rotor.solve(7.0, d.pitch_deg, method="fixed_point")
    return [int(i) for i in np.flatnonzero(~plain.converged)], float(default.cp)


def flap_frequency_shift(amplitudes=(0.1, 0.2, 0.3, 0.8), rotor_speed=2.5, spring_term=9.0,
                         revolutions=20):
    """Relative change of the free flap frequency, nonlinear (4.72) against linear (4.75).

    Both equations integrated by :func:`wecode.hinge_spring.simulate_flapping` from rest at
    β₀ (no gravity, no offset), the frequency from the mean spacing of the upward zero
    crossings.  Returns {β₀: ω_nonlinear/ω_linear − 1}.
    """
    import wecode.hinge_spring as hs
    from .dynamics import frequency_from_zero_crossings as freq
    out = {}
    for b0 in amplitudes:
        kw = dict(revolutions=revolutions, points_per_revolution=720)
        lin = hs.simulate_flapping(b0, rotor_speed, spring_term, **kw)
        non = hs.simulate_flapping(b0, rotor_speed, spring_term, nonlinear=True, **kw)
        out[b0] = float(freq(non.t, non.beta) / freq(lin.t, lin.beta) - 1)
    return out


def myklestad_station_error(stations=(20, 200)):
    """Largest relative error of Myklestad's method on the uniform cantilever, by station count.

    Returns {n: (rotating mode 1, rotating modes 1-3, at rest modes 1-3)}: rotating against
    Wright et al. (1982) for Ω√(ρ̃L⁴/EI) = 0-12, at rest against the Euler frequencies.
    """
    import wecode.beams as b
    ref = b.rotating_uniform_beam_reference()
    out = {}
    for n in stations:
        st = b.uniform_beam_stations(1.0, 1.0, 1.0, n)
        rot = np.abs(b.myklestad_frequencies(*st, ref["rotor_speed"], 3)
                     / ref["frequencies"] - 1)
        rest = np.abs(b.myklestad_frequencies(*st, 0.0, 3)
                      / b.cantilever_frequencies(1.0, 1.0, 1.0, 3) - 1)
        out[n] = (float(rot[:, 0].max()), float(rot.max()), float(rest.max()))
    return out


def rotating_cantilever_chebyshev(rotor_speed, n_modes=1, n=48):
    """Flap frequencies of the uniform rotating cantilever (EI = ρ̃ = L = 1, no hub) by
    Chebyshev collocation, a method independent of Myklestad's lumped masses.

    (EI y″)″ − (F y′)′ = ρ̃ω² y with F = ρ̃Ω²(L² − x²)/2, clamped at x = 0 (y = y′ = 0) and
    free at x = L (y″ = y‴ = 0), on ``n`` + 1 Chebyshev points; spectrally accurate (about
    1e-8 relative at n = 48 for Ω up to 100: beyond, rounding in the fourth derivative grows).
    """
    import scipy.linalg
    k = np.arange(n + 1)
    t = np.cos(np.pi * k / n)
    c = np.r_[2.0, np.ones(n - 1), 2.0] * (-1.0) ** k
    d = np.outer(c, 1 / c) / (t[:, None] - t[None, :] + np.eye(n + 1))
    d -= np.diag(d.sum(axis=1))
    x, d = (t + 1) / 2, 2 * d                  # x in [0, 1]: index 0 the tip, n the root
    d2 = d @ d
    d3, d4 = d2 @ d, d2 @ d2
    om2 = float(rotor_speed) ** 2
    a = d4 - (np.diag(om2 * (1 - x**2) / 2) @ d2 + np.diag(-om2 * x) @ d)
    b = np.eye(n + 1)
    for i, row in ((n, np.eye(n + 1)[n]), (n - 1, d[n]), (0, d2[0]), (1, d3[0])):
        a[i], b[i] = row, 0.0
    lam = scipy.linalg.eigvals(a, b)
    lam = np.sort(np.real(lam[np.isfinite(lam) & (np.real(lam) > 0)]))
    return np.sqrt(lam[:n_modes])


@functools.lru_cache(maxsize=None)
def myklestad_convergence(rotor_speed=50.0, stations=None):
    """Mode 1 of the uniform rotating cantilever by Myklestad's method at station counts up
    to :data:`wecode.beams.MAX_MASSES` (default MAX/4, MAX/2, MAX), and the exact value by
    :func:`rotating_cantilever_chebyshev`: ({n: ω₁}, exact)."""
    import wecode.beams as b
    stations = stations or tuple(b.MAX_MASSES // k for k in (4, 2, 1))
    out = {n: float(b.myklestad_frequencies(*b.uniform_beam_stations(1.0, 1.0, 1.0, n),
                                            rotor_speed, 1)[0]) for n in stations}
    return out, float(rotating_cantilever_chebyshev(rotor_speed)[0])


@functools.lru_cache(maxsize=None)
def buhl_power_above_momentum(tsr=7.0, blades=3, r_over_R=(0.95, 0.97, 0.99)):
    """The best annulus on Buhl's branch against the momentum optimum, at each r/R.

    Returns {r/R: (C_P momentum optimum, its a, C_P Buhl optimum, its a)}: the largest of
    :func:`annulus_power` over a in (0, 0.95], on a grid of 1e-3 refined by a grid of 1e-6
    around its best point.
    """
    a = np.arange(1, 951) * 1e-3
    out = {}
    for x in r_over_R:
        best = []
        for branch in ("momentum", "buhl"):
            i = int(np.argmax(annulus_power(a, tsr, x, blades, branch)[0]))
            fine = np.linspace(a[max(i - 1, 0)], a[min(i + 1, a.size - 1)], 2001)
            cp = annulus_power(fine, tsr, x, blades, branch)[0]
            best += [float(cp.max()), float(fine[np.argmax(cp)])]
        out[x] = tuple(best)
    return out


def hinge_offset_conditioning(omega_nonrotating=50.0, rotor_speed=1.0, offset=0.112,
                              change=1e-4):
    """How far e moves when ω_R changes by ``change`` (relative), at Z giving ``offset``.

    Z = (ω_R² − ω_NR²)/Ω² is a small difference of two large squares when ω_NR ≫ Ω.  Returns
    (ω_R, e at ω_R, e at ω_R(1 + change), e at ω_R(1 − change) or NaN if Z < 1 there).
    """
    import wecode.hinge_spring as hs
    z = 1.0 + 3.0 * offset / (2.0 * (1.0 - offset))      # (4.58) solved for Z
    w_r = float(np.sqrt(omega_nonrotating**2 + z * rotor_speed**2))
    e0 = float(hs.hinge_offset(w_r, omega_nonrotating, rotor_speed))
    up = float(hs.hinge_offset(w_r * (1 + change), omega_nonrotating, rotor_speed))
    lo_z = ((w_r * (1 - change)) ** 2 - omega_nonrotating**2) / rotor_speed**2
    down = (float(hs.hinge_offset(w_r * (1 - change), omega_nonrotating, rotor_speed))
            if lo_z >= 1 else float("nan"))
    return w_r, e0, up, down


def vawt_tube_roots(tsr=3.5, n_tubes=36, n_grid=4001):
    """Roots in [0, 1/2) of the stream tube balance (3.178) of the Sandia stand-in, by a fine
    scan refined by ``brentq``: {tube azimuth φ: sorted roots} for the tubes with more than
    one root at ``tsr`` (sign changes across the stall jump of the airfoil are not roots)."""
    import wecode.vawt as v
    from ..vawt.sandia import NACA0015_STAND_IN
    foil = v.SymmetricLinearAirfoil(**NACA0015_STAND_IN)
    from ..vawt.sandia import sandia_5m_darrieus
    sigma = sandia_5m_darrieus().solidity
    from scipy.optimize import brentq
    a = np.linspace(0.0, 0.5, n_grid)[:-1]
    out = {}
    for phi in v.tube_azimuths(n_tubes)[0]:
        def balance(x):
            return x * (1 - x) - v.streamtube_induction_term(phi, tsr, x, sigma, foil)
        res = balance(a)
        idx = np.nonzero(np.sign(res[1:]) != np.sign(res[:-1]))[0]
        # a sign change is a root only where the balance is continuous (not a stall jump)
        rts = [x for x in (brentq(balance, a[i], a[i + 1], xtol=1e-14) for i in idx)
               if abs(balance(x)) < 1e-9]
        if len(rts) > 1:
            out[float(phi)] = [float(x) for x in rts]
    return out


def vawt_dynamic_stall_tsr(alpha_stall_deg=None):
    """The λ below which a VAWT blade passes its stall angle every revolution (a = 0):
    the largest angle of attack of (3.149) over φ is arcsin(1/λ), so λ < 1/sin α_s."""
    from ..vawt.sandia import NACA0015_STAND_IN
    alpha_s = (NACA0015_STAND_IN["alpha_stall_deg"] if alpha_stall_deg is None
               else alpha_stall_deg)
    return float(1.0 / np.sin(np.radians(alpha_s))), float(alpha_s)


def ideal_rotor_against_optimum_bem(tsr=7.0, n=100):
    """The ideal rotor's thrust coefficient and flap lever arm against an optimum 3-blade rotor.

    The optimum blade (3.112) for ``tsr``, no drag, solved by BEM with Prandtl's tip loss:
    C_T and the lever arm Σ r dT / Σ dT / R at the design λ, and C_T at 1.5 λ (overspeed).
    Returns (C_T design, lever arm / R, C_T at 1.5 λ).
    """
    import wecode.hawt as h
    r = h.element_midpoints(1.0, n)
    blade = h.optimum_blade(tsr, blades=3, radius=1.0, r=r, cl_design=1.0,
                            alpha_design_deg=10.0)
    rotor = h.Rotor(1.0, 3, r, blade.chord, blade.twist_deg, h.LinearAirfoil(0.0, 0.1, 0.0))
    pitch = blade.pitch_deg
    sol = rotor.solve(tsr, pitch)
    d_t = sol.ct_local * r * rotor.dr
    over = rotor.solve(1.5 * tsr, pitch)
    over_ct = float(2.0 * np.sum(over.ct_local * r * rotor.dr))
    return float(2.0 * d_t.sum()), float(np.sum(r * d_t) / d_t.sum()), over_ct


def limits_of_validity() -> list[Limit]:
    """Every limit, with its numbers computed from the code (a few tenths of a second)."""
    from .. import vawt
    from ..hawt import bem
    from ..hawt.drag_and_blade_number import WILSON_VALIDITY
    from ..vawt.closed_forms import LINEAR_LIFT_TOLERANCE
    from ..beams.myklestad import MyklestadConvergenceError

    sw = bem.HIGH_THRUST_SWITCH
    stall = _phase_vi_stall()
    s_single, s_max = _sandia_converged_max("single")
    s_multi, _ = _sandia_converged_max("multiple")
    simp_err, simp_alpha = _simplified_low_tsr_error()
    from ..hawt.simplified import SIMPLIFIED_BOUNDS as sb
    brake_n, brake_pts, brake_tot = bem_propeller_brake_sweep()
    fp_plain, fp_default = fixed_point_at_the_3_10_design()
    shift = flap_frequency_shift()
    myk = myklestad_station_error()
    buhl = buhl_power_above_momentum()
    conv, conv_exact = myklestad_convergence()
    from ..beams.myklestad import MAX_MASSES
    w_r, e0, e_up, _ = hinge_offset_conditioning()
    roots = vawt_tube_roots(3.5)
    stall_tsr, alpha_s = vawt_dynamic_stall_tsr()
    ct_opt, arm_opt, ct_over = ideal_rotor_against_optimum_bem()
    from .hawt import (wilson_closest_prandtl_optimum, wilson_fit_against_optimum_bem,
                       wilson_fit_against_prandtl_optima)
    w_tsr, w_bem, w_fit = wilson_fit_against_optimum_bem()
    w_opt = wilson_fit_against_prandtl_optima()
    w_gap = w_opt["fit"] / w_opt["optimum_3_122"] - 1
    w_close, w_close_at = wilson_closest_prandtl_optimum()
    w_dev = np.abs(w_fit / w_bem - 1)
    n_single = int((~sandia_comparison_converged("single")).sum())
    n_multi = int((~sandia_comparison_converged("multiple")).sum())
    lo, hi = WILSON_VALIDITY["tsr"]
    bmin, bmax = WILSON_VALIDITY["blades"]
    bem_model = "BEM (wecode.hawt.Rotor.solve)"
    return [
        Limit(bem_model, "3.10",
              f"Heavily loaded elements: momentum theory fails beyond a ≈ 0.4; the book's "
              f"switch to (3.132) at C_T,r > {sw:g} leaves no solution where F < {sw:g} "
              "(tip elements)",
              "uses Buhl's high-thrust relation by default (high_induction=\"buhl\"), which "
              "meets momentum theory for every F; `high_induction=\"book\"` is (3.132) as "
              "printed; each such element is flagged in `high_induction`, an element that only "
              "a propeller-brake state solves in `propeller_brake`", "flags"),
        Limit(bem_model, "3.10",
              "Buhl's high-thrust relation is a fit to measured thrust, not a momentum "
              "balance: with it an element can give more power than momentum theory allows. "
              "Best annulus, λ = 7, B = 3, no drag: "
              + "; ".join((f"r/R = {x:g}: C_P = {cb:.3f} at a = {ab:.2f} against the "
                           f"momentum optimum {cm:.3f} (a = {am:.2f}), +{pct(cb / cm - 1)}")
                          if cb > cm * (1 + 1e-6) else
                          f"r/R = {x:g}: no gain (the optimum has a = {am:.2f} ≤ 0.4)"
                          for x, (cm, am, cb, ab) in buhl.items())
              + ". A blade optimiser that maximises this BEM's power drives its tip elements "
              "into the turbulent-wake state (a > 0.4) for power that is not there",
              "returns the element's power and flags it in `high_induction`; a design should "
              "keep `high_induction` False at its design point", "flags"),
        Limit(bem_model, "3.10",
              "Several roots of the residual in φ (stall, heavy loading), one of them the "
              "spurious momentum root near a ≈ 1; two roots closer than the scan's grid step "
              "leave no sign change on it",
              "returns the root of largest φ (least induction), with a finer scan wherever "
              "the residual dips towards zero between grid points, on every branch it takes "
              "roots from (momentum (3.131), Buhl's relation, (3.132) as printed); every "
              "method returns that root or flags the element; an element without a root is "
              "flagged in `converged`, never returned as a silent NaN", "flags"),
        Limit(bem_model, "3.10",
              "Propeller brake state (φ < 0, a > 1: the far wake would flow upstream): beyond "
              "the book's momentum theory; CCBlade continues momentum theory into it with "
              "C_T = 4Fa(a − 1)",
              f"flags by default (`propeller_brake=\"flag\"`): a C_P that rests on {brake_n} "
              f"such elements ({brake_pts} of {brake_tot} operating points of the 3.10 design "
              "rotor with a stalling polar, λ 0.5-20, pitch −10…30°) is not an answer of the "
              "book's theory, so a design review sees the hole; `propeller_brake=\"solve\"` "
              "returns that state, marked in `propeller_brake`, for a C_P(λ, pitch) table "
              "without holes (a controller, a simulation)", "flags"),
        Limit(bem_model + ", method=\"fixed_point\"", "3.10",
              "The book's Method 2 iteration (relaxation 1) need not settle: at the 3.10 design "
              f"point it leaves elements {', '.join(map(str, fp_plain))} unconverged (C_P NaN); "
              "it can also settle on another root than the documented one",
              "restarts an element the plain iteration cannot settle with ω = 0.9, 0.8, … 0.05, "
              f"then an adaptive ω (there: C_P = {fp_default:.6f}, the bracketed value); "
              "converged means its own unrelaxed update is below 1e-10; an element on another "
              "root is flagged", "flags"),
        Limit(bem_model, "3.13",
              "Stall: steady 2-D airfoil tables without stall delay under-predict a rotating "
              f"blade (NREL Phase VI at 15 m/s: {stall['fast-outboard']:.0f} % and "
              f"{stall['osu-viterna']:.0f} % of the measured torque with the two untuned "
              "tables); no dynamic stall, dynamic inflow, yaw or tower shadow",
              "returns the steady answer of the tables it is given; the choice of tables is the "
              "user's (`nrel_phase_vi(polars=...)`)", "returns"),
        Limit(bem_model, "3.10",
              "Inputs outside their physical range (radius, blades, chord, twist, element "
              "positions, λ, pitch), booleans or strings where a count, a number or a switch "
              "is expected, empty sweeps",
              "raises `ValueError` naming the parameter and the range, before any solving "
              "(one call of each kind in the bad-input table below)", "raises"),
        Limit("simplified method", "3.11",
              f"Small angles and a linear lift line: at λ = 4 (α up to {simp_alpha:.0f}°) the "
              f"angle of attack departs from Method 1 by up to {simp_err:.1f}°; used only "
              f"within |α| ≤ {sb['alpha_deg']:g}°, |a′| ≤ {sb['a_prime']:g} and "
              f"{sb['phi_deg'][0]:g}° < φ < {sb['phi_deg'][1]:g}°",
              "flags (NaN) an element outside those bounds, and an operating point above the "
              "Betz limit; hands an element with a > 0.4, or whose quadratic (3.139) has no "
              "real root, to Method 2 (as Method 1 does); raises `ValueError` for an airfoil "
              "that is not a `LinearAirfoil`", "flags"),
        Limit("Wilson et al. fit (3.145)", "3.12",
              f"Fitted for {lo:g} ≤ λ ≤ {hi:g}, C_l/C_d ≥ {WILSON_VALIDITY['lift_to_drag'][0]:g}, "
              f"B = {bmin:g}-{bmax:g}. It is a fit to optimum rotors with wake rotation (a′) and "
              "tip loss, whose tip-loss model is not known: against the true optimum with "
              f"Prandtl's (3.122) it is {pct(w_gap[0], 2)} high at λ = {w_opt['tsr'][0]:g}, and "
              "no Prandtl optimum computed here reproduces it to 0.5 % below λ = 15 (closest "
              f"{pct(w_close)} at λ = {w_close_at:g}); against wecode's BEM of the (3.112) "
              f"blade it differs by {pct(w_dev.max())} at λ = {w_tsr[np.argmax(w_dev)]:g} and "
              f"by {pct(w_dev[w_tsr >= 10].max())} or less for λ ≥ 10",
              "warns (`UserWarning`) outside the fitted range and still returns the value",
              "warns"),
        Limit("VAWT stream tube models", "3.14",
              "Momentum theory has no solution for a ≥ 1/2: the Sandia stand-in has a solution "
              f"only up to λ = {s_single:.1f} (single tube) and {s_multi:.1f} (multiple), while "
              f"the measured rotor runs to λ = {s_max:.1f}; straight blades only (a curved "
              "Darrieus blade is modelled by a stand-in at its equator radius)",
              "returns NaN there with `converged = False` (`errors=\"flag\"`, the default); "
              f"with `errors=\"raise\"` raises {_exc(vawt.NoMomentumSolutionError)} naming the "
              "λ values", "flags"),
        Limit("VAWT closed forms (3.165)-(3.174)", "3.14",
              "High λ, light loading and linear lift: they assume small angles and "
              "C_l = C_l,α α",
              "warns when a ≥ 1/2, and when the airfoil's lift departs from linear by more than "
              f"{LINEAR_LIFT_TOLERANCE:.0%} of C_l,α α_max over the angles the blade sees; "
              "raises `ValueError` for an airfoil that is not symmetric", "warns"),
        Limit("Myklestad's method", "4.3.2.2",
              "Lumped masses: the error falls as the square of the spacing at rest and only "
              "linearly when rotating (see the Wright et al. row); the top modes of a lumped "
              "model are ill-conditioned",
              "raises `ValueError` when n_modes exceeds the masses, or the rotor speed is too "
              "high for the spacing (1 − F l²/2EI ≤ 0 in (4.35)); raises "
              f"{_exc(MyklestadConvergenceError)} when it cannot bracket the requested "
              "frequencies", "raises"),
        Limit("hinge–spring flap model", "4.4.2",
              "Small flap angles (sin β ≈ β, cos β ≈ 1): the nonlinear equation (4.72) flaps "
              "at a lower frequency than the linear one, by "
              + ", ".join(f"{pct(-v)} at {b:g} rad" for b, v in shift.items())
              + " (Ω = 2.5 rad/s, K_β/I_b = 9 s⁻², no gravity); one mode, rigid blade",
              "`simulate_flapping(..., nonlinear=True)` integrates (4.72) instead; "
              "`hinge_spring_constants` raises `ValueError` when the two frequencies imply "
              "Z < 1 (no real hinge offset)", "raises"),
        Limit(bem_model, "3.13",
              "Not modelled: hub loss (only Prandtl's tip loss (3.122) acts, so the root "
              "elements carry full load), yaw and the skewed wake of a yawed rotor, tilt, "
              "cone, shear, tower shadow, dynamic inflow",
              "returns the axial-flow, uniform-inflow answer; `Rotor.solve` has no yaw or "
              "hub-loss input", "returns"),
        Limit("VAWT stream tube models", "3.14",
              "Several roots: near stall the tube balance (3.178) of the Sandia stand-in has "
              f"up to {max(len(v) for v in roots.values()) if roots else 1} roots in "
              f"[0, 1/2) (λ = 3.5: {len(roots)} of 36 tubes)",
              "returns the smallest root a in each tube (the least induced state)", "returns"),
        Limit("VAWT stream tube models", "3.14",
              "Dynamic stall at low λ: the angle of attack (3.149) reaches arcsin((1 − a)/λ), "
              f"so below λ = {stall_tsr:.1f} (1/sin α_s, α_s = {alpha_s:g}°) the blade passes "
              "the stall angle twice every revolution; flow curvature (virtual camber and "
              "incidence, set by c/R) is not modelled: only σ = Bc/R enters",
              "returns the quasi-steady answer of the airfoil it is given", "returns"),
        Limit("VAWT stream tube models", "3.14",
              "No high-induction correction: there is no empirical branch (like Glauert's or "
              "Buhl's for the HAWT) for a ≥ 1/2, so heavily loaded points have no answer "
              f"(Sandia stand-in: {n_single} of 28 points dropped by the single tube, "
              f"{n_multi} by the multiple tube)",
              "returns NaN with `converged = False` (`errors=\"flag\"`, the default); with "
              f"`errors=\"raise\"` raises {_exc(vawt.NoMomentumSolutionError)}", "flags"),
        Limit("Myklestad's method", "4.3.2.2",
              "Station count against error (uniform cantilever, Ω√(ρ̃L⁴/EI) = 0-12 against "
              "Wright et al.): rotating, "
              + "; ".join(f"{n} stations {pct(v[0])} on mode 1, {pct(v[1])} on modes 1-3"
                          for n, v in myk.items())
              + "; at rest " + " and ".join(pct(v[2]) for v in myk.values()),
              "returns the lumped model's frequencies; the user chooses the station count "
              "(`n_masses`)", "returns"),
        Limit("Myklestad's method", "4.3.2.2",
              f"Largest station count: {MAX_MASSES} masses. Up to it the frequencies "
              "converge monotonically, first order in the spacing (uniform cantilever at "
              "Ω√(ρ̃L⁴/EI) = 50, mode 1 against Chebyshev collocation, "
              f"{conv_exact:.6f}: "
              + ", ".join(f"{n} masses {v:.6f}" for n, v in conv.items())
              + "); the two passes are orthonormalised every few stations, so a high "
              "centrifugal tension (passes growing like e^28 at Ω√(ρ̃L⁴/EI) = 50) does not "
              "cancel in the frequency determinant",
              f"raises `ValueError` for more than {MAX_MASSES} masses (`n_masses` of "
              "`uniform_beam_stations`, or the length of `masses`), at once", "raises"),
        Limit("hinge–spring flap model", "4.4.2",
              "Z = (ω_R² − ω_NR²)/Ω² is ill-conditioned when ω_NR ≫ Ω: at ω_NR = 50 rad/s and "
              f"Ω = 1 rad/s a change of 0.01 % in ω_R ({w_r:.4f} rad/s) moves e from "
              f"{e0:.3f} to {e_up:.3f}",
              "returns e from the two frequencies as given: match at a rotor speed where "
              "ω_R² − ω_NR² is well above the frequencies' uncertainty", "returns"),
        Limit("ideal-rotor loads (4.39)-(4.47)", "4.4.1",
              "The Betz rotor: a = 1/3, uniform C_T = 8/9, no wake rotation, drag or tip loss, "
              "steady uniform wind, no gravity or inertial loads. An optimum 3-blade rotor "
              f"(BEM with tip loss, λ = 7) has C_T = {ct_opt:.3f} and a flap lever arm of "
              f"{arm_opt:.3f} R (ideal: 0.889 and 0.667 R), but {ct_over:.2f} at 1.5 times "
              "its design λ; the edgewise moment Q/B leaves out the blade weight",
              "returns the ideal rotor's steady loads; a design load needs the rotor's own "
              "thrust (BEM) and the load cases of Chapter 7", "returns"),
    ]


#: Names of the models that have a limit entry (the entries themselves are computed).
LIMITS = ("BEM", "simplified method", "Wilson et al. fit", "VAWT stream tube models",
          "VAWT closed forms", "Myklestad's method", "hinge–spring flap model",
          "ideal-rotor loads")


# ------------------------------------------------------------------ the bad-input table
@dataclasses.dataclass(frozen=True)
class BadInput:
    """One row of the bad-input table: a call with one bad argument, and the same call with a
    value just inside the allowed range.  ``call(bad)`` must raise ``ValueError`` naming
    ``argument``; ``call(good)`` must not raise."""

    function: str       #: the function or method, as a reader would call it
    argument: str       #: the argument that is bad (and that the message names)
    bad: object         #: the bad value
    good: object        #: a value just inside the allowed range
    allowed: str        #: the allowed range, in words
    base: dict = dataclasses.field(repr=False, compare=False)  #: the other arguments
    target: object = dataclasses.field(repr=False, compare=False)  #: the callable

    def call(self, value):
        """Call the function with ``argument=value`` and the other arguments of ``base``."""
        return self.target(**{**self.base, self.argument: value})

    def call_text(self) -> str:
        """The bad call as a reader would type it, after ``import wecode``:
        ``hawt.Rotor(blades=True)``, ``Rotor.solve(tsr=[])``."""
        return f"{self.function.removeprefix('wecode.')}({self.argument}={_shown(self.bad)})"

    def message(self) -> str:
        """The ``ValueError`` message of the bad call ("" if it does not raise one)."""
        try:
            self.call(self.bad)
        except ValueError as exc:
            return str(exc)
        return ""


def _shown(value) -> str:
    """A value as it would be typed: a list for a short array, its size for a long one."""
    if isinstance(value, np.ndarray):
        return repr(value.tolist()) if value.size <= 4 else f"<{value.size} values>"
    return repr(value)


def bad_inputs() -> list[BadInput]:
    """The bad-input table: each row a bad argument of a public function and what it raises.

    Booleans and strings where a count, a number or a flag is expected, empty sweeps, counts
    that are not whole numbers and values outside their physical range.  The book's validation
    page prints each row with the message of the exception, computed when it is built;
    ``tests/test_validation_bad_input.py`` calls every row, bad and just inside.
    """
    import wecode
    import wecode.beams as beams
    import wecode.hawt as hawt
    import wecode.hinge_spring as hs
    import wecode.vawt as vawt
    from ..beams.myklestad import MAX_MASSES

    foil = wecode.LinearAirfoil(0.368, 0.0942, 0.00994, 0.000259, 0.0001055)
    r = np.linspace(0.75, 4.75, 9)
    rotor_args = dict(radius=5.0, blades=3, r=r, chord=0.3, twist_deg=10 * (1 - r / 5),
                      airfoil=foil)
    rotor = hawt.Rotor(**rotor_args)
    lin = dict(cl0=0.368, cl_alpha_per_deg=0.0942, cd0=0.01)
    blade = dict(tsr=7.0, blades=3, radius=5.0, r=r, cl_design=1.0, alpha_design_deg=7.0)
    design = dict(tsr=7.0, blades=3, radius=5.0, airfoil=hawt.s809_airfoil(), n_elements=5)
    stations = dict(zip(("masses", "EI", "lengths"), beams.uniform_beam_stations(1.0, 1.0, 1.0,
                                                                                   20)))
    flap = dict(beta0=0.1, rotor_speed=2.5, spring_term=9.0, revolutions=1.0,
                points_per_revolution=8)
    mts = hawt.MAX_TSR

    def row(function, target, base, argument, bad, good, allowed):
        return BadInput(function, argument, bad, good, allowed, base, target)

    empty = np.array([])
    return [
        row("wecode.LinearAirfoil", wecode.LinearAirfoil, lin, "cd0", -0.05, 0.0, "≥ 0"),
        row("wecode.LinearAirfoil", wecode.LinearAirfoil, {**lin, "cd_alpha2": 1e-4},
            "cd_alpha1", 0.0021, 0.0019, "|C_d,α1| ≤ 2√(C_d,0 C_d,α2): C_d ≥ 0 at every α"),
        row("wecode.LinearAirfoil", wecode.LinearAirfoil, lin, "cd_alpha1", 0.001, 0.0,
            "0 when C_d,α2 = 0 (a sloping line turns negative)"),
        row("wecode.LinearAirfoil", wecode.LinearAirfoil, lin, "cd_alpha2", -1e-4, 0.0, "≥ 0"),
        row("wecode.Airfoil", wecode.Airfoil, dict(alpha_deg=[0.0, 10.0], cl=[0.0, 1.0]),
            "cd", [0.01, -0.001], [0.01, 0.0], "≥ 0 at every angle"),
        row("wecode.hawt.Rotor", hawt.Rotor, rotor_args, "blades", True, 1,
            "a whole number ≥ 1 (not a bool)"),
        row("wecode.hawt.Rotor", hawt.Rotor, rotor_args, "blades", 2.5, 3.0,
            "a whole number ≥ 1"),
        row("wecode.hawt.Rotor", hawt.Rotor, rotor_args, "blades", "3", 3,
            "a number (not a string)"),
        row("Rotor.solve", rotor.solve, {}, "tsr", empty, [7.0], "at least one value"),
        row("Rotor.solve", rotor.solve, dict(tsr=7.0), "pitch_deg", empty, [0.0],
            "at least one value"),
        row("Rotor.solve", rotor.solve, {}, "tsr", mts * 1.001, mts, f"(0, {mts:g}]"),
        row("Rotor.solve", rotor.solve, dict(tsr=7.0), "pitch_deg", 180.5, 180.0,
            "[−180, 180] (not wrapped)"),
        row("Rotor.solve", rotor.solve, dict(tsr=7.0), "tip_loss", "no", False,
            "True or False (\"no\" is truthy)"),
        row("Rotor.solve", rotor.solve, dict(tsr=7.0), "tip_loss", 0, False, "True or False"),
        row("Rotor.solve", rotor.solve, dict(tsr=7.0), "induction_drag", "yes", True,
            "True or False"),
        row("Rotor.cp", rotor.cp, {}, "tsr", [], [7.0], "at least one value"),
        row("Rotor.cp", rotor.cp, dict(tsr=7.0), "tip_loss", "no", False, "True or False"),
        row("Rotor.operating_point", rotor.operating_point, dict(rotor_speed_rpm=100.0),
            "wind_speed", empty, [8.0], "at least one value"),
        row("Rotor.operating_point", rotor.operating_point,
            dict(wind_speed=8.0, rotor_speed_rpm=100.0), "tip_loss", "off", True,
            "True or False"),
        row("wecode.hawt.optimum_blade", hawt.optimum_blade, blade, "blades", 2.5, 2,
            "a whole number ≥ 1"),
        row("wecode.hawt.optimum_blade", hawt.optimum_blade, blade, "blades", True, 1,
            "a whole number ≥ 1 (not a bool)"),
        row("wecode.hawt.optimum_chord", hawt.optimum_chord,
            dict(r=r, phi=0.1, cl_design=1.0), "blades", 2.5, 2, "whole numbers ≥ 1"),
        row("wecode.hawt.design_rotor", hawt.design_rotor, design, "blades", 2.5, 2,
            "a whole number ≥ 1"),
        row("wecode.hawt.design_rotor", hawt.design_rotor, design, "n_elements", True, 1,
            "a whole number ≥ 1"),
        row("wecode.hawt.design_rotor", hawt.design_rotor, design, "linearize", "no", False,
            "True or False"),
        row("wecode.hawt.element_midpoints", hawt.element_midpoints, dict(radius=5.0),
            "n_elements", 2.5, 2, "a whole number ≥ 1"),
        row("wecode.hawt.wilson_max_power_coefficient", hawt.wilson_max_power_coefficient,
            dict(tsr=7.0), "blades", 2.5, 2, "whole numbers ≥ 1"),
        row("wecode.beams.uniform_beam_stations", beams.uniform_beam_stations,
            dict(EI=1.0, mass_per_length=1.0, length=1.0), "n_masses", MAX_MASSES + 1,
            MAX_MASSES, f"a whole number in [1, {MAX_MASSES}]"),
        row("wecode.beams.myklestad_frequencies", beams.myklestad_frequencies, stations,
            "n_modes", True, 1, "a whole number ≥ 1 (and ≤ the masses)"),
        row("wecode.beams.myklestad_frequencies", beams.myklestad_frequencies,
            dict(EI=1.0, lengths=0.05), "masses", np.ones(MAX_MASSES + 1), np.ones(20),
            f"at most {MAX_MASSES} masses"),
        row("wecode.beams.fem_beam_frequencies", beams.fem_beam_frequencies,
            dict(EI=1.0, mass_per_length=1.0, length=1.0), "n_elements", True, 2,
            "a whole number ≥ 1"),
        row("wecode.hinge_spring.simulate_flapping", hs.simulate_flapping, flap, "nonlinear",
            "yes", True, "True or False"),
        row("wecode.hinge_spring.simulate_flapping", hs.simulate_flapping, flap,
            "points_per_revolution", 7.5, 8, "a whole number ≥ 1"),
        row("wecode.hinge_spring.rotating_cantilever_flap_frequencies",
            hs.rotating_cantilever_flap_frequencies,
            dict(EI=1.0, mass_per_length=1.0, length=1.0, rotor_speed=1.0), "n_terms", 11, 10,
            "a whole number in [2, 10]"),
        row("wecode.vawt.tube_azimuths", vawt.tube_azimuths, {}, "n_tubes", "36", 36,
            "a whole number ≥ 2"),
    ]
