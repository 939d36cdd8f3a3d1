"""Figures of Section 4.3.2.2, registered with :func:`wecode.figures.register_figure`."""
from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from .._figures import register_figure
from .cantilever import cantilever_mode_shape
from .myklestad import myklestad_frequencies, tapered_beam_stations

__all__ = ["figure_4_7", "figure_4_3_fan_plot", "EXAMPLE_BLADE"]

#: The tapered example blade of the fan plot: a 20 m blade, ρ̃ from 120 kg/m at the root to
#: 30 kg/m at the tip, flapwise EI from 2e7 N m² to 1e6 N m² (linear tapers), no hub offset.
EXAMPLE_BLADE = dict(length=20.0, mass_per_length_root=120.0, mass_per_length_tip=30.0,
                     EI_root=2.0e7, EI_tip=1.0e6)


@register_figure("4.7", "Vibration modes of a uniform cantilevered beam: the first three mode "
                 "shapes of Eq. (4.29), normalised to 1 at the free end")
def figure_4_7(n_points: int = 201):
    """Figure 4.7: the first three mode shapes (4.29) of the uniform cantilever against x/L.

    Returns
    -------
    matplotlib.figure.Figure
    """
    x = np.linspace(0.0, 1.0, n_points)
    fig, ax = plt.subplots(figsize=(7.0, 4.4))
    for mode, style in zip((1, 2, 3), ("-", "--", "-.")):
        ax.plot(x, cantilever_mode_shape(mode, x), style, lw=2, label=f"Mode {mode}")
    ax.axhline(0.0, color="0.5", lw=0.8)
    ax.set_xlim(0, 1)
    ax.set_ylim(-1.05, 1.05)
    ax.set_xlabel("Length along beam, x/L (clamped at 0, free at 1)")
    ax.set_ylabel("Deflection (1 at the free end)")
    ax.set_title("Uniform cantilevered beam: first three mode shapes (4.29)", fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="lower left")
    return fig


@register_figure("4.3-fan-plot", "Fan plot: flapwise natural frequencies of a rotating tapered "
                 "blade against rotor speed (Myklestad method), with the 1P, 2P and 3P lines")
def figure_4_3_fan_plot(max_rpm: float = 60.0, n_speeds: int = 61, n_masses: int = 100):
    """Flapwise frequencies of the example blade against rotor speed, with 1P, 2P, 3P.

    The blade is :data:`EXAMPLE_BLADE`, lumped into ``n_masses`` stations; the frequencies
    come from :func:`wecode.beams.myklestad_frequencies` for all rotor speeds at once.  Where a
    frequency curve crosses a per-rev line, excitation at that multiple of the rotor speed
    can resonate with the mode.

    Returns
    -------
    matplotlib.figure.Figure
    """
    rpm = np.linspace(0.0, max_rpm, n_speeds)
    speed = rpm * 2.0 * np.pi / 60.0
    masses, ei, lengths = tapered_beam_stations(**EXAMPLE_BLADE, n_masses=n_masses)
    freqs_hz = myklestad_frequencies(masses, ei, lengths, speed, n_modes=3) / (2.0 * np.pi)
    fig, ax = plt.subplots(figsize=(7.0, 5.2))
    for k, color in zip(range(3), ("C0", "C1", "C2")):
        ax.plot(rpm, freqs_hz[:, k], color=color, lw=2.2, label=f"Flap mode {k + 1}")
    for p, style in zip((1, 2, 3), (":", "--", "-.")):
        ax.plot(rpm, p * rpm / 60.0, color="0.35", ls=style, lw=1.2, label=f"{p}P")
    # Mark the resonance crossings: a mode frequency equal to p times the rotor speed.
    first = True
    for k in range(3):
        for p in (1, 2, 3):
            gap = freqs_hz[:, k] - p * rpm / 60.0
            for j in np.nonzero(np.diff(np.sign(gap)))[0]:
                r = rpm[j] - gap[j] * (rpm[j + 1] - rpm[j]) / (gap[j + 1] - gap[j])
                ax.plot(r, p * r / 60.0, "o", ms=8, mfc="none", mec="C3", mew=1.8,
                        label="Resonance crossing" if first else None)
                first = False
    ax.set_xlim(0, max_rpm)
    ax.set_ylim(0, 1.1 * freqs_hz[:, 2].max())
    ax.set_xlabel("Rotor speed (rpm)")
    ax.set_ylabel("Frequency (Hz)")
    ax.set_title("Rotating 20 m tapered blade: flapwise frequencies (Myklestad, "
                 f"{n_masses} stations)", fontsize=10)
    ax.grid(True, alpha=0.3)
    # Below the axes: inside, it would cover the curve of the third mode.
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.14), fontsize=9, ncol=3,
              frameon=False)
    fig.tight_layout()
    return fig
