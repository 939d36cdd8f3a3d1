"""Figures of Section 4.4.1, registered with :func:`wecode.figures.register_figure`."""
from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from .._figures import register_figure
from .ideal_rotor import ideal_rotor_loads

__all__ = ["figure_4_4_ideal_rotor_loads"]


@register_figure("4.4-ideal-rotor-loads", "Steady root loads of one blade of an ideal "
                 "three-bladed rotor (λ = 7) against wind speed for three rotor radii: the "
                 "flapwise moment (4.41) and the edgewise moment (4.46), both growing as U²")
def figure_4_4_ideal_rotor_loads(radii=(10.0, 20.0, 40.0), tsr=7.0, blades=3):
    """Root flapwise and edgewise moments of the ideal rotor against wind speed.

    Parameters
    ----------
    radii : sequence of float, default (10, 20, 40)
        Rotor radii [m].
    tsr : float, default 7
        Tip speed ratio.
    blades : int, default 3
        Number of blades.

    Returns
    -------
    matplotlib.figure.Figure
    """
    u = np.linspace(3.0, 25.0, 100)
    radii = np.asarray(radii, float)
    loads = ideal_rotor_loads(u[:, None], radii[None, :], tsr, blades)
    # Stacked, sharing the wind-speed axis, so that both panels read at the width of a page.
    fig, axes = plt.subplots(2, 1, figsize=(7.0, 7.0), sharex=True)
    for j, r in enumerate(radii):
        axes[0].plot(u, loads["flap_moment"][:, j] / 1e6, lw=2, label=f"R = {r:g} m")
        axes[1].plot(u, loads["edgewise_moment"][:, j] / 1e6, lw=2, label=f"R = {r:g} m")
    axes[0].set_ylabel("Root flapwise moment $M_\\beta$ (MN m)")
    axes[1].set_ylabel("Root edgewise moment $M_\\zeta$ (MN m)")
    axes[0].set_title("Flapwise: $(T/B)\\,(2R/3)$", fontsize=10)
    axes[1].set_title(f"Edgewise: $Q/B$ at λ = {tsr:g}", fontsize=10)
    axes[1].set_xlabel("Wind speed U (m/s)")
    for ax in axes:
        ax.set_yscale("log")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=9)
    fig.tight_layout()
    return fig
