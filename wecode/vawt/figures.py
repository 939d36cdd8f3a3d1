"""Figures of Section 3.14, registered with :func:`wecode.figures.register_figure`.

Figures 3.36-3.38 of the book are redrawn as diagrams from code; the others are new: C_P-λ of
the single and multiple stream tube models with the closed form (3.173), the induction factor
across the rotor from the multiple stream tube model, the error of the closed forms over λ and
solidity, and the comparison with the Sandia 5 m Darrieus measurement.
"""
from __future__ import annotations

import warnings

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.patches import Arc, FancyArrowPatch

from .._figures import register_figure
from ..constants import BETZ_LIMIT
from .airfoils import SymmetricLinearAirfoil
from .closed_forms import high_tsr_induction, high_tsr_power_coefficient
from .multiple_tube import multiple_streamtube
from .sandia import NACA0015_STAND_IN, compare_with_sandia
from .single_tube import single_streamtube
from . import _kernels

__all__ = ["figure_3_36", "figure_3_37", "figure_3_38", "figure_3_14_cp_tsr",
           "figure_3_14_induction_azimuth", "figure_3_14_closed_form_error",
           "figure_3_14_sandia"]

_BLUE, _RED, _GREEN, _GREY = "C0", "C3", "C2", "0.45"


def _arrow(ax, start, end, color="k", lw=1.6, **kw):
    ax.add_patch(FancyArrowPatch(start, end, arrowstyle="-|>", mutation_scale=14, color=color,
                                 lw=lw, shrinkA=0, shrinkB=0, **kw))


def _blade(ax, phi, radius=1.0, chord=0.32, color="k"):
    """A symmetric airfoil outline with its chord tangent to the circle at azimuth φ."""
    x = np.linspace(0.0, 1.0, 60)
    t = 0.15 * 5 * (0.2969 * np.sqrt(x) - 0.126 * x - 0.3516 * x**2 + 0.2843 * x**3
                    - 0.1015 * x**4)   # NACA 0015 thickness
    # chord along the direction of motion e_t = (-sin φ, cos φ), leading edge ahead,
    # quarter chord on the circle
    s = (0.25 - x) * chord
    pos = radius * np.array([np.cos(phi), np.sin(phi)])
    e_t = np.array([-np.sin(phi), np.cos(phi)])
    e_r = np.array([np.cos(phi), np.sin(phi)])
    upper = pos[:, None] + np.outer(e_t, s) + np.outer(e_r, t * chord)
    lower = pos[:, None] + np.outer(e_t, s) - np.outer(e_r, t * chord)
    ax.fill(np.r_[upper[0], lower[0][::-1]], np.r_[upper[1], lower[1][::-1]], color=color,
            zorder=5)
    return pos, e_t, e_r


def _diagram_axes(size=(6.0, 5.2)):
    fig, ax = plt.subplots(figsize=size)
    ax.set_aspect("equal")
    ax.axis("off")
    return fig, ax


@register_figure("3.36", "Geometry of a straight-blade vertical axis turbine seen from above: "
                 "wind U from the left, U(1-a) at the rotor, blade at azimuth φ on radius R, "
                 "turning counter-clockwise")
def figure_3_36(phi_deg=55.0):
    """Figure 3.36: top view of the rotor with one blade at azimuth φ.

    Parameters
    ----------
    phi_deg : float, default 55
        Azimuth of the drawn blade [deg], measured from the wind direction.

    Returns
    -------
    matplotlib.figure.Figure
    """
    phi = np.radians(phi_deg)
    fig, ax = _diagram_axes()
    th = np.linspace(0, 2 * np.pi, 200)
    ax.plot(np.cos(th), np.sin(th), color=_GREY, lw=1.0, ls="--")
    for yy in (-0.6, 0.0, 0.6):
        _arrow(ax, (-2.2, yy), (-1.45, yy), color=_BLUE)
        _arrow(ax, (1.3, yy), (1.85, yy), color=_BLUE, lw=1.0)
    ax.text(-1.85, 0.85, "$U$", color=_BLUE, fontsize=13, ha="center")
    ax.text(1.6, 0.85, "$U(1-a)$", color=_BLUE, fontsize=12, ha="center")
    pos, e_t, _ = _blade(ax, phi)
    ax.plot([0, pos[0]], [0, pos[1]], color="k", lw=1.2)
    ax.plot([0, 0.9], [0, 0], color="k", lw=0.8, ls=":")
    ax.add_patch(Arc((0, 0), 0.6, 0.6, theta1=0, theta2=phi_deg, color="k", lw=1))
    ax.text(0.38 * np.cos(phi / 2) + 0.02, 0.38 * np.sin(phi / 2), "$\\varphi$", fontsize=13)
    ax.text(0.5 * pos[0] - 0.12, 0.5 * pos[1] + 0.05, "$R$", fontsize=13)
    ax.add_patch(Arc((0, 0), 1.5, 1.5, theta1=100, theta2=150, color="k", lw=1.2))
    _arrow(ax, (0.75 * np.cos(np.radians(148)), 0.75 * np.sin(np.radians(148))),
           (0.75 * np.cos(np.radians(152)), 0.75 * np.sin(np.radians(152))))
    ax.text(-0.55, 0.62, "$\\Omega$", fontsize=13)
    ax.plot(0, 0, "ko", ms=4)
    ax.set_xlim(-2.3, 2.0)
    ax.set_ylim(-1.3, 1.3)
    ax.set_title("Straight-blade VAWT seen from above (Figure 3.36)", fontsize=10)
    return fig


@register_figure("3.37", "Velocity components at the blade: blade speed ΩR along the chord, "
                 "the wind at the rotor split into U(1-a) sin φ along and U(1-a) cos φ across "
                 "the chord, their resultant U_rel and the angle of attack α")
def figure_3_37(phi_deg=35.0, tsr=2.2, a=0.25):
    """Figure 3.37: the velocity triangle of a VAWT blade (drawn to scale).

    Parameters
    ----------
    phi_deg : float, default 35
        Azimuth [deg].
    tsr : float, default 2.2
        Tip speed ratio used for the drawing (small, so that α is visible).
    a : float, default 0.25
        Induction factor.

    Returns
    -------
    matplotlib.figure.Figure
    """
    phi = np.radians(phi_deg)
    fig, ax = _diagram_axes((6.4, 5.0))
    # local frame: chord (direction of the relative wind, i.e. -e_t) horizontal to the right
    scale = 1.0 / tsr
    across = (1 - a) * np.cos(phi)
    o = np.array([0.0, 0.0])
    # blade outline on the chord line (x-axis), leading edge facing the oncoming relative wind
    x = np.linspace(0.0, 1.0, 60)
    t = 5 * 0.15 * (0.2969 * np.sqrt(x) - 0.126 * x - 0.3516 * x**2 + 0.2843 * x**3
                    - 0.1015 * x**4)
    c = 0.5
    bx = 1.75 + x * c
    ax.fill(np.r_[bx, bx[::-1]], np.r_[t * c, -t[::-1] * c], color="k")
    ax.plot([-0.2, 2.3], [0, 0], color="k", lw=0.5, ls=":")
    p1 = o + scale * np.array([tsr, 0.0])
    p2 = p1 + scale * np.array([(1 - a) * np.sin(phi), 0.0])
    p3 = p2 + scale * np.array([0.0, across])
    _arrow(ax, o, p1, color=_GREY)
    ax.text(*(0.5 * (o + p1) + [0, -0.12]), "$\\Omega R$", ha="center", fontsize=12,
            color=_GREY)
    _arrow(ax, p1, p2, color=_BLUE)
    ax.text(*(0.5 * (p1 + p2) + [0, -0.12]), "$U(1-a)\\sin\\varphi$", ha="center",
            fontsize=10, color=_BLUE)
    _arrow(ax, p2, p3, color=_BLUE)
    ax.text(*(p2 + [0.05, 0.5 * scale * across]), "$U(1-a)\\cos\\varphi$", fontsize=10,
            color=_BLUE)
    _arrow(ax, o, p3, color=_RED, lw=2.2)
    ax.text(*(0.5 * (o + p3) + [-0.05, 0.1]), "$U_{rel}$", fontsize=13, color=_RED,
            ha="right")
    ang = np.degrees(_kernels.angle_of_attack(phi, tsr, a))   # (3.149)
    ax.add_patch(Arc(o, 0.9, 0.9, theta1=0, theta2=ang, color="k"))
    ax.text(0.5, 0.05, "$\\alpha$", fontsize=13)
    ax.text(2.0, -0.18, "blade, chord along\nthe direction of motion", fontsize=9, ha="center")
    ax.set_xlim(-0.2, 2.3)
    ax.set_ylim(-0.4, max(0.8, scale * across + 0.3))
    ax.set_title(f"Velocities at the blade, blade frame (φ = {phi_deg:g}°, λ = {tsr:g}, "
                 f"a = {a:g}; Figure 3.37)", fontsize=10)
    return fig


@register_figure("3.38", "Multiple stream tube geometry: stream tubes parallel to the wind, the "
                 "one at azimuth φ of width R cos φ Δφ, crossed by the blade twice per "
                 "revolution")
def figure_3_38(n_tubes=12, highlight=8):
    """Figure 3.38: the rotor cut into stream tubes parallel to the wind.

    Parameters
    ----------
    n_tubes : int, default 12
        Number of tubes drawn.
    highlight : int, default 8
        Index of the tube drawn shaded, with its width labelled.

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, ax = _diagram_axes((6.6, 5.0))
    th = np.linspace(0, 2 * np.pi, 200)
    ax.plot(np.cos(th), np.sin(th), color="k", lw=1.2)
    edges = -np.pi / 2 + np.arange(n_tubes + 1) * np.pi / n_tubes
    for e in edges:
        ax.plot([-2.0, 2.0], [np.sin(e)] * 2, color=_GREY, lw=0.7)
    lo, hi = edges[highlight], edges[highlight + 1]
    ax.fill_between([-2.0, 2.0], np.sin(lo), np.sin(hi), color=_BLUE, alpha=0.25)
    mid = 0.5 * (lo + hi)
    for p in (mid, np.pi - mid):
        ax.plot(np.cos(p), np.sin(p), "o", color=_RED, ms=6, zorder=6)
    ax.plot([0, np.cos(mid)], [0, np.sin(mid)], color="k", lw=1)
    ax.add_patch(Arc((0, 0), 0.5, 0.5, theta1=0, theta2=np.degrees(mid), color="k"))
    ax.text(0.3, 0.08, "$\\varphi$", fontsize=12)
    ax.annotate("", xy=(2.15, np.sin(hi)), xytext=(2.15, np.sin(lo)),
                arrowprops=dict(arrowstyle="<|-|>", lw=1, shrinkA=0, shrinkB=0,
                                mutation_scale=8))
    ax.text(2.25, np.sin(mid), "$R\\cos\\varphi\\,\\Delta\\varphi$", fontsize=11,
            va="center")
    _arrow(ax, (-2.4, 0.0), (-2.05, 0.0), color=_BLUE)
    ax.text(-2.3, 0.12, "$U$", color=_BLUE, fontsize=12)
    ax.text(0.0, -1.25, "blade crosses the shaded tube at φ (downwind) and π − φ (upwind)",
            ha="center", fontsize=9)
    ax.set_xlim(-2.5, 3.2)
    ax.set_ylim(-1.35, 1.2)
    ax.set_title("Multiple stream tubes (Figure 3.38)", fontsize=10)
    return fig


def _closed_form_cp(lam, sigma, cd0, cl_alpha_per_rad=2 * np.pi):
    """(3.173) with (3.170) where a < 1/2, NaN elsewhere (the closed form does not hold there)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)
        a = high_tsr_induction(lam, sigma, cl_alpha_per_rad)
    ok = a < 0.5
    cp = np.full(np.shape(lam), np.nan)
    cp[ok] = high_tsr_power_coefficient(lam[ok], a[ok], sigma, cd0)
    return cp


def _cp_axes(title):
    fig, ax = plt.subplots(figsize=(7.0, 4.6))
    ax.set_xlabel("Tip speed ratio, λ")
    ax.set_ylabel("Power coefficient on 2RH, $C_P$")
    ax.set_title(title, fontsize=10)
    ax.grid(True, alpha=0.3)
    return fig, ax


@register_figure("3.14-cp-tsr", "Power coefficient against tip speed ratio for three "
                 "solidities: single stream tube, multiple stream tube and the closed form "
                 "(3.173) with (3.170); symmetric airfoil, C_l,α = 2π, C_d,0 = 0.01, no stall")
def figure_3_14_cp_tsr(solidities=(0.1, 0.2, 0.3), cd0=0.01):
    """C_P-λ from the single and multiple stream tube models and the closed form (3.173).

    Curves stop where the model has no solution with a < 1/2 (closed form: where (3.170)
    gives a ≥ 1/2).

    Parameters
    ----------
    solidities : sequence of float, default (0.1, 0.2, 0.3)
        σ = Bc/R.
    cd0 : float, default 0.01
        Drag coefficient of the linear airfoil.

    Returns
    -------
    matplotlib.figure.Figure
    """
    airfoil = SymmetricLinearAirfoil(2 * np.pi, cd0)
    fig, ax = _cp_axes(f"Straight-blade VAWT, $C_{{l,\\alpha}} = 2\\pi$, $C_{{d,0}}$ = {cd0:g}, "
                       "no stall")
    lam = np.linspace(1.0, 12.0, 221)
    colors = ("C0", "C1", "C2", "C3")
    for sigma, color in zip(solidities, colors):
        s = single_streamtube(lam, sigma, airfoil, errors="flag")
        m = multiple_streamtube(lam, sigma, airfoil, errors="flag")
        ax.plot(lam, s.cp, color=color, lw=2.0)
        ax.plot(lam, m.cp, color=color, lw=1.6, ls="--")
        # open circles: the closed form lies almost on the single stream tube curve, and a
        # line style of its own would vanish under it
        ax.plot(lam, _closed_form_cp(lam, sigma, cd0), color=color, ls="none", marker="o",
                mfc="none", ms=4.5, mew=1.1, markevery=(4, 10), zorder=3)
    ax.axhline(BETZ_LIMIT, color="k", lw=0.8, ls="-.")
    handles = [plt.Line2D([], [], color=c, lw=2, label=f"σ = Bc/R = {sg:g}")
               for sg, c in zip(solidities, colors)]
    handles += [plt.Line2D([], [], color="k", lw=2, label="single stream tube"),
                plt.Line2D([], [], color="k", lw=1.6, ls="--", label="multiple stream tube"),
                plt.Line2D([], [], color="k", ls="none", marker="o", mfc="none", ms=4.5,
                           label="closed form (3.173)"),
                plt.Line2D([], [], color="k", lw=0.8, ls="-.", label="Betz limit 16/27")]
    ax.set_xlim(0, 12)
    ax.set_ylim(0, 0.75)
    ax.legend(handles=handles, fontsize=8, ncol=2, loc="upper right")
    ax.text(0.3, 0.02, "curves end where no solution with a < 1/2 exists", fontsize=8)
    return fig


@register_figure("3.14-induction-azimuth", "Induction factor across the rotor from the "
                 "multiple stream tube model for several tip speed ratios (solid), with the "
                 "uniform value of the single stream tube (dashed); σ = 0.15, C_l,α = 2π, "
                 "C_d,0 = 0.01, without stall and with stall at 12°")
def figure_3_14_induction_azimuth(solidity=0.15, tsrs=(2.0, 3.0, 4.0, 5.0),
                                  alpha_stall_deg=12.0):
    """a(φ) of the multiple stream tube model across the rotor, and the single stream tube a.

    Parameters
    ----------
    solidity : float, default 0.15
    tsrs : sequence of float, default (2, 3, 4, 5)
    alpha_stall_deg : float, default 12
        Stall angle of the lower panel's airfoil [deg].

    Returns
    -------
    matplotlib.figure.Figure
    """
    lam = np.asarray(tsrs, float)
    # Stacked, so that each panel is readable at the width of a book column.
    fig, axes = plt.subplots(2, 1, figsize=(7.0, 7.8), gridspec_kw={"hspace": 0.35})
    for ax, stall in zip(axes, (None, alpha_stall_deg)):
        airfoil = SymmetricLinearAirfoil(2 * np.pi, 0.01, alpha_stall_deg=stall)
        m = multiple_streamtube(lam, solidity, airfoil, n_tubes=72, errors="flag")
        s = single_streamtube(lam, solidity, airfoil, errors="flag")
        for j, color in enumerate(("C0", "C1", "C2", "C3", "C4", "C5")[:lam.size]):
            ax.plot(np.degrees(m.azimuth), m.a[:, j], color=color, lw=2,
                    label=f"λ = {lam[j]:g}")
            ax.axhline(s.a[j], color=color, lw=1, ls="--")
        ax.axhline(0.5, color="k", lw=0.8, ls=":")
        ax.set_ylabel("Induction factor, a")
        ax.set_ylim(0, 0.55)
        ax.set_xlabel("Stream tube azimuth φ [deg]")
        ax.set_xlim(-90, 90)
        ax.set_xticks(np.arange(-90, 91, 30))
        ax.grid(True, alpha=0.3)
        ax.set_title(("linear lift, no stall" if stall is None else f"stall at {stall:g}°")
                     + f", σ = {solidity:g}", fontsize=10)
    axes[0].legend(fontsize=9, loc="upper left", ncol=2)
    axes[1].text(0, 0.51, "a = 1/2", ha="center", fontsize=9)
    return fig


@register_figure("3.14-closed-form-error", "Where the closed forms hold: C_P of (3.173) with "
                 "(3.170) minus the single stream tube C_P over tip speed ratio and solidity, "
                 "for a linear airfoil without stall and with stall at 12° (C_l,α = 2π, "
                 "C_d,0 = 0.01); white where a model has no solution with a < 1/2")
def figure_3_14_closed_form_error(alpha_stall_deg=12.0, n_tsr=89, n_solidity=27):
    """Maps of C_P(3.173) − C_P(single stream tube) over λ and σ, without and with stall.

    Parameters
    ----------
    alpha_stall_deg : float, default 12
        Stall angle of the lower panel's airfoil [deg].
    n_tsr, n_solidity : int, default 89 and 27
        Grid points in λ (1 to 12) and σ (0.02 to 0.4).

    Returns
    -------
    matplotlib.figure.Figure
    """
    lam = np.linspace(1.0, 12.0, n_tsr)
    sig = np.linspace(0.02, 0.4, n_solidity)
    levels = np.array([-0.2, -0.1, -0.05, -0.02, -0.01, 0.01, 0.02, 0.05, 0.1, 0.2])
    # Stacked, so that each panel is readable at the width of a book column.
    fig, axes = plt.subplots(2, 1, figsize=(7.0, 8.4), gridspec_kw={"hspace": 0.3})
    for ax, stall in zip(axes, (None, alpha_stall_deg)):
        airfoil = SymmetricLinearAirfoil(2 * np.pi, 0.01, alpha_stall_deg=stall)
        err = np.full((sig.size, lam.size), np.nan)
        for i, sigma in enumerate(sig):
            s = single_streamtube(lam, sigma, airfoil, errors="flag")
            err[i] = _closed_form_cp(lam, sigma, 0.01) - s.cp
        cs = ax.contourf(lam, sig, np.clip(err, -0.2, 0.2), levels=levels, cmap="RdBu_r",
                         extend="both")
        ax.contour(lam, sig, err, levels=[-0.01, 0.01], colors="k", linewidths=0.8,
                   linestyles="solid")
        ax.plot(lam, 8 / (2 * np.pi * lam), color="k", ls="--", lw=1)
        ax.text(7.5, 8 / (2 * np.pi * 7.5) + 0.015, "(3.170): a = 1/2", fontsize=9)
        ax.set_ylim(sig[0], sig[-1])
        ax.set_ylabel("Solidity, σ = Bc/R")
        ax.set_xlabel("Tip speed ratio, λ")
        ax.set_title("linear lift, no stall" if stall is None else f"stall at {stall:g}°",
                     fontsize=10)
    cb = fig.colorbar(cs, ax=axes, shrink=0.9, pad=0.02)
    cb.set_label("$C_P$(3.173) − $C_P$(single stream tube); black: ±0.01")
    return fig


@register_figure("3.14-sandia", "Sandia 5 m Darrieus rotor, measured C_P (OWENSAero.jl data), "
                 "against the single and multiple stream tube models of a straight-blade "
                 "stand-in (equator radius, σ = 0.183, assumed NACA 0015 model)")
def figure_3_14_sandia():
    """Measured C_P-λ of the Sandia 5 m Darrieus and the two models of its straight-blade stand-in.

    Returns
    -------
    matplotlib.figure.Figure
    """
    s = compare_with_sandia("single")
    m = compare_with_sandia("multiple")
    airfoil = SymmetricLinearAirfoil(**NACA0015_STAND_IN)
    lam = np.linspace(1.0, 9.0, 321)
    sf = single_streamtube(lam, s_sigma := 3 * 0.1524 / 2.5, airfoil, errors="flag")
    mf = multiple_streamtube(lam, s_sigma, airfoil, errors="flag")
    fig, ax = _cp_axes("Sandia 5 m Darrieus (150 rpm) and a straight-blade stand-in")
    ax.plot(s.tsr, s.measured, "ko", ms=4, label="measured (Sandia 5 m, OWENSAero.jl data)")
    ax.plot(lam, sf.cp, color=_BLUE, lw=2, label=f"single stream tube (RMS {s.rms:.2f})")
    ax.plot(lam, mf.cp, color=_RED, lw=2, ls="--",
            label=f"multiple stream tube (RMS {m.rms:.2f})")
    ax.axhline(0, color="k", lw=0.6)
    ax.set_xlim(1, 9)
    ax.set_ylim(-0.2, 0.6)
    ax.legend(fontsize=8, loc="upper left")
    return fig
