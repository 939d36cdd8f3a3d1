"""Figures of Sections 3.10-3.13, registered with :func:`wecode.figures.register_figure`."""
from __future__ import annotations

import warnings

import matplotlib.pyplot as plt
import numpy as np

from .._figures import register_figure
from .._validation import as_float_array, check_positive, check_range
from .drag_and_blade_number import (BETZ_LIMIT, ideal_max_power_coefficient,
                                    wilson_max_power_coefficient)

__all__ = ["figure_3_33", "figure_3_34", "figure_3_30", "figure_3_31", "figure_3_32"]


_BLADE_WORDS = {1: "one-bladed", 2: "two-bladed", 3: "three-bladed", 4: "four-bladed"}


def _tsr_axis(tsr):
    if tsr is None:
        return np.linspace(0.05, 20.0, 400)
    tsr = np.atleast_1d(check_positive("tsr", tsr))
    if tsr.ndim != 1:
        raise ValueError("tsr must be a one-dimensional array of tip speed ratios > 0")
    return tsr


def _blade_numbers(name, blades, single=False):
    """Whole numbers (blades, elements) as a tuple of ints.

    ``ValueError`` naming ``name`` unless they are whole numbers >= 1 (one only if ``single``).
    """
    values = np.atleast_1d(as_float_array(name, blades))
    if values.ndim != 1 or values.size == 0 or (single and values.size != 1):
        what = "one whole number" if single else "one or more whole numbers"
        raise ValueError(f"{name} must be {what} >= 1, got {blades!r}")
    if np.any(values < 1) or np.any(values != np.round(values)):
        what = "a whole number" if single else "whole numbers"
        raise ValueError(f"{name} must be {what} >= 1, got {blades!r}")
    return tuple(int(v) for v in values)


def _optimum_cp_axes(title: str):
    fig, ax = plt.subplots(figsize=(7.0, 4.6))
    ax.set_xlim(0, 20)
    ax.set_ylim(0, 0.65)
    ax.set_xlabel("Tip speed ratio, λ")
    ax.set_ylabel("Maximum power coefficient, $C_{P,\\max}$")
    ax.set_title(title, fontsize=10)
    ax.grid(True, alpha=0.3)
    return fig, ax


def _references(ax, tsr):
    ax.plot(tsr, ideal_max_power_coefficient(tsr), color="0.3", lw=1.5, ls="--",
            label="Infinite number of blades, no drag")
    ax.axhline(BETZ_LIMIT, color="0.3", lw=1.0, ls=":", label="Betz limit, 16/27")


def _wilson(tsr, blades, lift_to_drag=np.inf):
    # The fit is drawn over the whole axis as in the book; below λ = 4 it is outside its stated
    # range (the warning is for users, not for the figure), and it is clipped at zero.
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)
        return np.clip(wilson_max_power_coefficient(tsr, blades, lift_to_drag), 0.0, None)


@register_figure("3.33", "Maximum achievable power coefficient as a function of the number of "
                 "blades, no drag (Eq. 3.145), with the ideal rotor with wake rotation and the "
                 "Betz limit")
def figure_3_33(tsr=None, blades=(1, 2, 3)):
    """Figure 3.33: C_P,max against λ for B = 1, 2, 3 with no drag, Eq. (3.145).

    Parameters
    ----------
    tsr : array_like, optional
        Tip speed ratios to draw (default 0.05 to 20).
    blades : sequence of int, default ``(1, 2, 3)``
        Blade numbers B to draw, one curve each (the textbook's figure: 1, 2 and 3).  Each
        a whole number ≥ 1; the fit is stated for B = 1-3.  Command line: ``--blades 1 2 3``.

    Returns
    -------
    matplotlib.figure.Figure

    Raises
    ------
    ValueError
        If ``blades`` is empty or holds a value that is not a whole number ≥ 1.
    """
    tsr = _tsr_axis(tsr)
    blades = _blade_numbers("blades", blades)
    fig, ax = _optimum_cp_axes("Optimum rotors with B blades, no drag (Wilson et al. fit, 3.145)")
    _references(ax, tsr)
    for i, b in enumerate(sorted(blades, reverse=True)):
        ax.plot(tsr, _wilson(tsr, b), color=f"C{i}", lw=2,
                label=f"{b} blade{'s' if b > 1 else ''}")
    ax.axvspan(0, 4, color="0.9", zorder=-1, label="λ < 4: outside the fit's stated range")
    ax.legend(loc="lower right", fontsize=8)
    return fig


@register_figure("3.34", "Maximum achievable power coefficient of a three-bladed optimum rotor "
                 "as a function of the lift to drag ratio C_l/C_d (Eq. 3.145)")
def figure_3_34(tsr=None, lift_to_drag=(np.inf, 100.0, 50.0, 25.0), blades=3):
    """Figure 3.34: C_P,max against λ for B = 3 and C_l/C_d = ∞, 100, 50, 25, Eq. (3.145).

    Parameters
    ----------
    tsr : array_like, optional
        Tip speed ratios to draw (default 0.05 to 20).
    lift_to_drag : sequence of float, default ``(inf, 100, 50, 25)``
        Lift-to-drag ratios C_l/C_d to draw, one curve each, > 0; ``numpy.inf`` for no drag
        (the textbook's figure: ∞, 100, 50 and 25; the fit is stated for 25 to ∞).  Command
        line: ``--lift-to-drag inf 100 50 25``.
    blades : int, default 3
        Number of blades B, a whole number ≥ 1 (the textbook's figure: 3).

    Returns
    -------
    matplotlib.figure.Figure

    Raises
    ------
    ValueError
        If ``lift_to_drag`` is empty or holds a value that is not > 0, or ``blades`` is not a
        whole number ≥ 1.
    """
    tsr = _tsr_axis(tsr)
    ratios = np.atleast_1d(check_positive("lift_to_drag", lift_to_drag, allow_inf=True))
    if ratios.ndim != 1 or ratios.size == 0:
        raise ValueError("lift_to_drag must be one or more ratios > 0 (inf for no drag)")
    (b,) = _blade_numbers("blades", blades, single=True)
    fig, ax = _optimum_cp_axes(f"{_BLADE_WORDS.get(b, f'{b}-bladed').capitalize()} optimum "
                               "rotors with drag (Wilson et al. fit, 3.145)")
    _references(ax, tsr)
    for i, ld in enumerate(sorted(ratios, reverse=True)):
        label = "$C_d = 0$" if np.isinf(ld) else f"$C_l/C_d = {ld:g}$"
        ax.plot(tsr, _wilson(tsr, b, ld), color=f"C{i}", lw=2, label=label)
    ax.axvspan(0, 4, color="0.9", zorder=-1, label="λ < 4: outside the fit's stated range")
    # Low, between the shaded band and λ ≈ 13: in the lower right corner the legend hid the
    # C_l/C_d = 25 curve at high λ.
    ax.legend(loc="lower left", bbox_to_anchor=(0.25, 0.01), fontsize=8)
    return fig


# ------------------------------------------------------------------ Sections 3.10-3.11

def example_design(linearize=False, *, tsr=7.0, blades=3, radius=5.0, hub_radius=0.5,
                   n_elements=20):
    """The worked example of Section 3.10: λ = 7, B = 3, R = 5 m, hub 0.5 m, 20 elements,
    S809 (FAST table), designed by :func:`wecode.hawt.design_rotor`.

    The keywords change the design inputs; the linear blade (``linearize``) is fitted over
    50 % to 90 % of the radius (2.5 m to 4.5 m for the example).
    """
    from .phase_vi import s809_airfoil
    from .design import design_rotor
    span = (0.5 * radius, 0.9 * radius) if linearize else None
    return design_rotor(tsr, blades, radius, s809_airfoil(), n_elements=n_elements,
                        hub_radius=hub_radius, linearize=linearize, span=span)


@register_figure("3.30", "Graphical solution of Method 1 for one blade element: the airfoil's "
                 "lift curve and the lift coefficient required by momentum theory, Eq. (3.117) "
                 "with (3.119); the solver's angle of attack is at the intersection")
def figure_3_30(element=13):
    """Figure 3.30: graphical solution for α and C_l of one element (Method 1).

    The element (default index 13, r/R = 0.71) of the linearised example rotor
    (``wecode.hawt.figures.example_design()``) at its design tip speed ratio λ = 7, with the
    tip loss factor of the converged solution.
    """
    from .bem import method1_graphical_solution
    d = example_design(linearize=True)
    g = method1_graphical_solution(d.rotor, element, d.tsr, d.pitch_deg,
                                   alpha_deg=np.linspace(-5.0, 20.0, 501))
    fig, ax = plt.subplots(figsize=(7.0, 4.6))
    ax.plot(g["alpha_deg"], g["cl_airfoil"], color="C0", lw=2, label="Airfoil $C_l(\\alpha)$ (S809)")
    req = np.where(g["cl_required"] > -0.5, g["cl_required"], np.nan)
    ax.plot(g["alpha_deg"], req, color="C1", lw=2,
            label="$C_l$ required by momentum theory, (3.117) with (3.119)")
    ax.plot([g["alpha_i"]], [g["cl_i"]], "o", ms=9, mfc="none", mec="k", mew=2,
            label=f"Solver: $\\alpha_i$ = {g['alpha_i']:.2f}°, $C_{{l,i}}$ = {g['cl_i']:.3f}")
    ax.axvline(g["alpha_i"], color="0.5", lw=0.8, ls=":")
    ax.axhline(g["cl_i"], color="0.5", lw=0.8, ls=":")
    r_over_R = d.rotor.r_over_R[element]
    ax.set_title(f"Element r/R = {r_over_R:.2f} of the linearised λ = 7, B = 3 rotor "
                 f"(λ_r = {g['local_tsr']:.2f}, F = {g['F']:.3f})", fontsize=10)
    ax.set_xlabel("Angle of attack, α (degrees)")
    ax.set_ylabel("Lift coefficient, $C_l$")
    ax.set_ylim(-0.5, 2.0)
    ax.set_xlim(-5, 20)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper left", fontsize=8)
    return fig


@register_figure("3.31", "C_P-λ curve of the three-bladed rotor designed for λ = 7 by the "
                 "procedure of Section 3.10.1 with the S809 airfoil (FAST table, stall "
                 "included), optimum and linearised blade, Method 2 with tip loss")
def figure_3_31(tsr=None, design_tsr=7.0, blades=3, radius=5.0, hub_radius=0.5,
                n_elements=20):
    """Figure 3.31: C_P against λ (0-16) of the worked example's rotor of Section 3.10.

    The rotor is designed by ``wecode.hawt.figures.example_design()``.

    Optimum blade (steps 5-6 of Section 3.10.1) and the linearised blade of step 7, solved by
    Method 2 with tip loss and the S809 table of the FAST model of the NREL Phase VI rotor
    (OSU measurements, Re = 0.75e6, extended by Viterna), blade pitch of the design.  The
    defaults are the design inputs of the worked example; the textbook's figure is a sample
    curve for a high tip speed ratio rotor.

    Parameters
    ----------
    tsr : array_like, optional
        Tip speed ratios at which C_P is computed (default 0.1 to 16), > 0.
    design_tsr : float, default 7.0
        Design tip speed ratio λ_design of step 2 [-], > 0.  Command line: ``--design-tsr 7``.
    blades : int, default 3
        Number of blades B of step 3 [-], a whole number ≥ 1.  Command line: ``--blades 3``.
    radius : float, default 5.0
        Rotor radius R of step 1 [m], > 0.  Command line: ``--radius 5``.
    hub_radius : float, default 0.5
        Radius where the blade starts [m], ≥ 0 and < ``radius``.  Command line:
        ``--hub-radius 0.5``.
    n_elements : int, default 20
        Number of equal blade elements of step 5 [-], a whole number ≥ 1.  Command line:
        ``--n-elements 20``.

    Returns
    -------
    matplotlib.figure.Figure

    Raises
    ------
    ValueError
        If a design input is outside the range given above (the message names it).
    """
    from .drag_and_blade_number import wilson_max_power_coefficient  # noqa: F401
    tsr = np.linspace(0.1, 16.0, 160) if tsr is None else _tsr_axis(tsr)
    design_tsr = float(check_positive("design_tsr", design_tsr))
    (blades,) = _blade_numbers("blades", blades, single=True)
    radius = float(check_positive("radius", radius))
    hub_radius = float(check_range("hub_radius", hub_radius, 0.0, radius, high_inclusive=False))
    (n_elements,) = _blade_numbers("n_elements", n_elements, single=True)
    design = dict(tsr=design_tsr, blades=blades, radius=radius, hub_radius=hub_radius,
                  n_elements=n_elements)
    fig, ax = plt.subplots(figsize=(7.0, 4.6))
    for lin, color, label in ((False, "C0", "Optimum blade (3.110)-(3.114)"),
                              (True, "C1", "Linearised blade (3.115)-(3.116)")):
        d = example_design(linearize=lin, **design)
        cp = d.rotor.cp(tsr, d.pitch_deg, formula="3.134")
        ax.plot(np.concatenate([[0.0], tsr]), np.concatenate([[0.0], cp]), color=color, lw=2,
                label=f"{label}: max {cp.max():.3f} at λ = {tsr[cp.argmax()]:.1f}")
    ax.axhline(BETZ_LIMIT, color="0.3", lw=1.0, ls=":", label="Betz limit, 16/27")
    ax.axhline(0.0, color="0.3", lw=0.8)
    ax.set_xlim(0, 16)
    ax.set_ylim(-0.1, 0.65)
    ax.set_xlabel("Tip speed ratio, λ")
    ax.set_ylabel("Power coefficient, $C_P$")
    ax.set_title(f"R = {radius:g} m, B = {blades}, designed for λ = {design_tsr:g}, "
                 "S809 airfoil (FAST table)", fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper right", fontsize=8)
    return fig


#: The blade element of Figure 3.32 (assumed; the book does not give it): UMass WF-1, three
#: blades, R = 5 m, element at r/R = 0.75 with the chord of the optimum blade for λ = 7 and
#: the NACA 4415 fit at its design point (3.112), section pitch θ_p = 0°, run at λ = 7, with
#: the tip loss factor.
WF1_ELEMENT = {"radius": 5.0, "blades": 3, "r_over_R": 0.75, "tsr": 7.0,
               "section_pitch_deg": 0.0}


def wf1_element_curves(alpha_deg=None):
    """Data of Figure 3.32: for the WF-1 element, against α, the lift line (3.137), the lift
    coefficient required by (3.117) with (3.119) ("exact"), its small-angle form
    ("simplified"), and the axial induction factor along the exact curve; and the two
    solutions of each method."""
    from .airfoil import naca4415_wf1_airfoil
    from .bem import required_lift_coefficient, tip_loss_factor
    from .design import local_speed_ratio, optimum_chord, optimum_relative_wind_angle
    from .simplified import simplified_element, simplified_required_lift_coefficient
    foil = naca4415_wf1_airfoil()
    dp = foil.design_point()
    R, B, x, lam = (WF1_ELEMENT[k] for k in ("radius", "blades", "r_over_R", "tsr"))
    r = x * R
    lr = float(local_speed_ratio(lam, r, R))
    phi_d = float(optimum_relative_wind_angle(lr))
    chord = float(optimum_chord(r, phi_d, B, dp.cl))
    theta = float(WF1_ELEMENT["section_pitch_deg"])
    sigma = B * chord / (2 * np.pi * r)
    alpha = np.linspace(0.0, 14.0, 561) if alpha_deg is None else np.asarray(alpha_deg, float)
    phi = np.radians(alpha + theta)
    F = tip_loss_factor(B, x, phi)
    exact = required_lift_coefficient(phi, lr, sigma, F)
    simple = simplified_required_lift_coefficient(alpha, lr, sigma, theta, F)
    # a of Method 1 along the exact curve: (3.131) with (3.117) reduces to
    # 1 - a = sinφ(sinφ + λ_r cosφ) (wecode.derivations.method1_relations), finite at φ = 0
    a = 1.0 - np.sin(phi) * (np.sin(phi) + lr * np.cos(phi))
    res = simplified_element(foil, lr, sigma, theta, B, x)
    return dict(alpha_deg=alpha, cl_empirical=foil.cl(alpha), cl_exact=exact,
                cl_simplified=simple, a=a, chord=chord, section_pitch_deg=theta,
                local_tsr=lr, solidity=sigma, alpha_simplified=float(res["alpha_deg"]),
                a_simplified=float(res["a"]), cl_simplified_solution=float(res["cl"]))


@register_figure("3.32", "Comparison of the calculation methods for one blade element of the "
                 "UMass WF-1 (NACA 4415 fit): empirical C_l, the exact and the simplified "
                 "required-lift curves, and the axial induction factor")
def figure_3_32():
    """Figure 3.32 for the element ``wecode.hawt.figures.WF1_ELEMENT``.

    The r/R, chord and twist are assumed: see ``wecode.hawt.figures.wf1_element_curves()``."""
    g = wf1_element_curves()
    al = g["alpha_deg"]
    fig, ax = plt.subplots(figsize=(7.0, 4.6))
    ax.plot(al, g["cl_empirical"], color="k", lw=2, label="Empirical $C_l$ = 0.368 + 0.0942α")
    ax.plot(al, g["cl_exact"], color="C0", lw=2, label="Exact, (3.117) with (3.119)")
    ax.plot(al, g["cl_simplified"], color="C1", lw=2, ls="--",
            label="Simplified (small angles)")
    ax.plot(al, g["a"], color="C2", lw=1.5, label="Axial induction factor a (exact curve)")
    cross = np.flatnonzero(np.diff(np.sign(g["cl_exact"] - g["cl_empirical"])))
    for i in cross:
        ai, ci = al[i], g["cl_empirical"][i]
        ax.plot([ai], [ci], "o", mfc="none", mec="C0", ms=9, mew=2)
        ax.annotate(f"a = {g['a'][i]:.2f}", (ai, g["a"][i]), textcoords="offset points",
                    xytext=(6, 8), fontsize=8, color="C2")
        ax.plot([ai], [g["a"][i]], "s", color="C2", ms=5)
    ax.plot([g["alpha_simplified"]], [g["cl_simplified_solution"]], "x", color="C1", ms=10,
            mew=2, label=f"Simplified solution (3.139): α = {g['alpha_simplified']:.2f}°")
    ax.axhline(0.5, color="C2", lw=0.8, ls=":")
    ax.set_xlim(0, 14)
    ax.set_ylim(-1.0, 2.0)
    ax.set_xlabel("Angle of attack, α (degrees)")
    ax.set_ylabel("Lift coefficient, axial induction factor")
    ax.set_title(f"WF-1 element: r/R = {WF1_ELEMENT['r_over_R']}, c = {g['chord']:.3f} m, "
                 f"θ_p = {g['section_pitch_deg']:.2f}°, λ = {WF1_ELEMENT['tsr']:g} "
                 f"(λ_r = {g['local_tsr']:.2f})", fontsize=10)
    ax.grid(True, alpha=0.3)
    # Upper left is empty; in the upper right the legend hid the empirical lift line.
    ax.legend(loc="upper left", fontsize=8)
    return fig


# Section 3.13 (NREL Phase VI comparison) figures live in their own module.
from .figures_phase_vi import *  # noqa: F401,F403,E402
from . import figures_phase_vi as _figures_phase_vi  # noqa: E402

__all__ += list(_figures_phase_vi.__all__)
