"""Figures of Section 4.3.2.1, registered with :func:`wecode.figures.register_figure`."""
from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
from matplotlib import patches

from .._figures import register_figure
from .forced import amplitude_ratio
from .torsional import torsional_free_response, torsional_natural_frequency

__all__ = ["figure_4_5", "figure_4_6"]

#: Damping ratios drawn in Figure 4.5 of the book.
FIGURE_4_5_DAMPING = (0.10, 0.15, 0.25, 0.375, 0.5, 1.0)


@register_figure("4.5", "System responses to forced vibrations: non-dimensional amplitude "
                 "x k/F0 against frequency ratio for six damping ratios (Eq. 4.27)")
def figure_4_5(damping_ratios=FIGURE_4_5_DAMPING):
    """Figure 4.5: x k/F₀ against ω/ω_n from 0 to 5, Eq. (4.27).

    Parameters
    ----------
    damping_ratios : sequence of float, optional
        Damping ratios ξ to draw (default those of the book: 0.10, 0.15, 0.25, 0.375, 0.5, 1.0).

    Returns
    -------
    matplotlib.figure.Figure
    """
    r = np.linspace(0.0, 5.0, 1001)
    xi = np.asarray(damping_ratios, float)
    amp = amplitude_ratio(r[:, None], xi[None, :])
    fig, ax = plt.subplots(figsize=(7.0, 4.6))
    colors = plt.cm.viridis(np.linspace(0.0, 0.85, len(xi)))
    for j, (z, col) in enumerate(zip(xi, colors)):
        ax.plot(r, amp[:, j], color=col, lw=2, label=f"ξ = {z:g}")
    ax.axvline(1.0, color="0.5", lw=0.8, ls=":")
    ax.axhline(1.0, color="0.5", lw=0.8, ls=":")
    ax.set_xlim(0, 5)
    ax.set_ylim(0, 1.1 * float(np.max(amp)))
    ax.set_xlabel("Frequency ratio, ω/ω$_n$ [-]")
    ax.set_ylabel("Non-dimensional amplitude, $xk/F_0$ [-]")
    ax.set_title("Steady response to a harmonic force (Eq. 4.27)", fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend(title="Damping ratio", fontsize=9)
    return fig


def _draw_disc_on_shaft(ax):
    """Rigid support at the left, a shaft (torsional spring k_θ), a disc J at the right."""
    ax.set_aspect("equal")
    ax.axis("off")
    # Rigid support: a wall with hatching.
    ax.add_patch(patches.Rectangle((-0.35, -1.2), 0.35, 2.4, facecolor="0.85",
                                   edgecolor="0.2", hatch="///"))
    ax.text(-0.18, -1.45, "Rigid\nsupport", ha="center", va="top", fontsize=9)
    # Shaft: a slender cylinder drawn with a few twist lines to show it is the spring.
    x0, x1, rad = 0.0, 3.0, 0.12
    ax.add_patch(patches.Rectangle((x0, -rad), x1 - x0, 2 * rad, facecolor="0.7",
                                   edgecolor="0.2"))
    for xs in np.linspace(0.3, 2.7, 9):
        ax.plot([xs, xs + 0.18], [-rad, rad], color="0.35", lw=0.8)
    ax.text(1.5, 0.3, r"$k_\theta$ (torsional stiffness)", ha="center", va="bottom",
            fontsize=10)
    # Disc seen obliquely: an ellipse with its rim.
    ax.add_patch(patches.Ellipse((x1 + 0.12, 0.0), 0.55, 2.2, facecolor="C0", alpha=0.35,
                                 edgecolor="C0", lw=2))
    ax.add_patch(patches.Ellipse((x1 + 0.02, 0.0), 0.55, 2.2, facecolor="C0", alpha=0.6,
                                 edgecolor="C0", lw=2))
    ax.text(x1 + 0.1, -1.35, "J (polar mass moment\nof inertia)", ha="center", va="top",
            fontsize=10)
    # The twist angle theta: a curved arrow round the disc axis.
    arc = patches.FancyArrowPatch((x1 + 0.55, -0.75), (x1 + 0.55, 0.75),
                                  connectionstyle="arc3,rad=0.5", arrowstyle="-|>",
                                  mutation_scale=15, lw=1.5, color="C3")
    ax.add_patch(arc)
    ax.text(x1 + 1.05, 0.0, r"$\theta$", color="C3", fontsize=14, va="center")
    ax.set_xlim(-0.6, 4.5)
    ax.set_ylim(-2.1, 1.6)


@register_figure("4.6", "Rotational vibrating system: a disc of polar inertia J on a torsional "
                 "spring k_theta, and its free response (Eq. 4.28)")
def figure_4_6(polar_inertia=2.0, torsional_stiffness=800.0, angle0=np.deg2rad(2.0)):
    """Figure 4.6: diagram of the disc on a torsional spring, with its free response.

    Parameters
    ----------
    polar_inertia : float, default 2.0
        J [kg·m²].
    torsional_stiffness : float, default 800.0
        k_θ [N·m/rad].
    angle0 : float, default 2°
        Initial twist θ₀ [rad]; the disc is released from rest (solid) and, dashed, passes
        through θ = 0 with the same energy (θ̇₀ = ω_n θ₀).

    Returns
    -------
    matplotlib.figure.Figure
    """
    wn = torsional_natural_frequency(polar_inertia, torsional_stiffness)
    t = np.linspace(0.0, 3 * 2 * np.pi / wn, 600)
    # Stacked (diagram above, response below) so that both read at the width of a book page.
    fig, (ax_d, ax_r) = plt.subplots(2, 1, figsize=(7.0, 6.6),
                                     gridspec_kw={"height_ratios": [1.0, 1.05]})
    _draw_disc_on_shaft(ax_d)
    released = torsional_free_response(t, polar_inertia, torsional_stiffness, angle0)
    launched = torsional_free_response(t, polar_inertia, torsional_stiffness, 0.0, wn * angle0)
    ax_r.plot(t, np.rad2deg(released), lw=2, label=r"$\theta_0$, $\dot\theta_0 = 0$")
    ax_r.plot(t, np.rad2deg(launched), lw=1.5, ls="--",
              label=r"$\theta_0 = 0$, $\dot\theta_0 = \omega_n\theta_0$")
    ax_r.axhline(0.0, color="0.5", lw=0.8)
    ax_r.set_xlabel("Time, t [s]")
    ax_r.set_ylabel("Twist angle, θ [deg]")
    ax_r.set_title(f"Free response: J = {polar_inertia:g} kg·m², k$_θ$ = "
                   f"{torsional_stiffness:g} N·m/rad, ω$_n$ = {wn:.1f} rad/s", fontsize=10)
    ax_r.set_ylim(-1.7 * np.rad2deg(angle0), 1.7 * np.rad2deg(angle0))
    ax_r.grid(True, alpha=0.3)
    ax_r.legend(fontsize=9, loc="upper center", ncol=2)
    fig.tight_layout()
    return fig
