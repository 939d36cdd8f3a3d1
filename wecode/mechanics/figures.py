"""Figures of Section 4.3.1, registered with :func:`wecode.figures.register_figure`."""
from __future__ import annotations

import matplotlib.pyplot as plt
from matplotlib import patches

from .._figures import register_figure

__all__ = ["figure_4_1", "figure_4_2"]


def _disc(ax, x, label, height=1.6, color="C0"):
    ax.add_patch(patches.Rectangle((x - 0.2, -height / 2), 0.4, height, facecolor=color,
                                   alpha=0.6, edgecolor=color, lw=1.5))
    ax.text(x, -height / 2 - 0.25, label, ha="center", va="top", fontsize=11)


def _shaft(ax, x0, x1, y, label):
    ax.plot([x0, x1], [y, y], color="0.25", lw=4, solid_capstyle="butt")
    ax.text(0.5 * (x0 + x1), y + 0.2, label, ha="center", va="bottom", fontsize=11)


def _axes(width):
    fig, ax = plt.subplots(figsize=(width, 0.4 * width))
    ax.set_aspect("equal")
    ax.axis("off")
    return fig, ax


@register_figure("4.1", "Geared system: inertias J1, J2 on shafts of stiffness K1, K2 joined by "
                 "a gear pair with speed ratio 1 : n")
def figure_4_1(speed_ratio_drawn=2.0):
    """Figure 4.1: the geared system (diagram).

    Parameters
    ----------
    speed_ratio_drawn : float, default 2
        Ratio of the gear diameters drawn (gear 2 smaller, turning n times as fast).

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, ax = _axes(7.0)
    r1 = 0.9
    r2 = r1 / speed_ratio_drawn
    y1, y2 = 0.0, -(r1 + r2)
    _disc(ax, 0.0, "$J_1$")
    _shaft(ax, 0.2, 3.0, y1, "$K_1$")
    ax.add_patch(patches.Circle((3.1, y1), r1, facecolor="0.85", edgecolor="0.2", lw=1.5))
    ax.add_patch(patches.Circle((3.1, y2), r2, facecolor="0.85", edgecolor="0.2", lw=1.5))
    ax.text(3.1, y1 + r1 + 0.1, "gear 1, speed Ω₁", ha="center", va="bottom", fontsize=10)
    ax.text(3.1, y2 - r2 - 0.1, "gear 2, speed nΩ₁", ha="center", va="top", fontsize=10)
    _shaft(ax, 3.2, 6.0, y2, "$K_2$")
    ax.add_patch(patches.Rectangle((6.0, y2 - 0.8), 0.4, 1.6, facecolor="C1", alpha=0.6,
                                   edgecolor="C1", lw=1.5))
    ax.text(6.2, y2 - 1.05, "$J_2$", ha="center", va="top", fontsize=11)
    ax.set_xlim(-0.6, 6.9)
    ax.set_ylim(y2 - 1.6, r1 + 0.6)
    ax.set_title("Geared system: shaft 2 turns n times as fast as shaft 1", fontsize=10)
    return fig


@register_figure("4.2", "System equivalent to the geared system, referred to shaft 1: "
                 "K1, n^2 K2, J1, n^2 J2")
def figure_4_2():
    """Figure 4.2: the equivalent system on one shaft (diagram).

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, ax = _axes(7.0)
    _disc(ax, 0.0, "$J_1$")
    _shaft(ax, 0.2, 3.0, 0.0, "$K_1$")
    ax.plot([3.0], [0.0], "o", color="0.25", ms=6)
    _shaft(ax, 3.0, 5.8, 0.0, "$n^2K_2$")
    _disc(ax, 6.0, "$n^2J_2$", color="C1")
    ax.set_xlim(-0.6, 6.9)
    ax.set_ylim(-1.6, 1.4)
    ax.set_title("Equivalent system referred to shaft 1 (massless shafts and gears)",
                 fontsize=10)
    return fig
