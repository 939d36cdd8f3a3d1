"""Figures of Section 4.4.2, registered with :func:`wecode.figures.register_figure`."""
from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from .._figures import register_figure
from .flapping import (hinge_offset_from_ratio, hinge_spring_constants, offset_term,
                       rotating_flap_frequency, simulate_flapping, uniform_blade_flap_inertia,
                       gravity_term)
from .rotating_beam import rotating_cantilever_flap_frequencies
from ..beams.myklestad import myklestad_frequencies, uniform_beam_stations

__all__ = ["figure_4_11", "figure_4_4_flap_azimuth", "figure_4_4_frequency_vs_speed",
           "figure_4_4_hinge_offset"]

#: Example blade used by the figures: uniform, 20 m, 1500 kg, flapwise EI = 1.5e7 N m².
EXAMPLE_BLADE = {"length": 20.0, "mass_per_length": 75.0, "bending_stiffness": 1.5e7}


def _arrow(ax, start, vec, color, label, lw=2.0, offset=1.08, fontsize=11):
    start = np.asarray(start, float)
    vec = np.asarray(vec, float)
    ax.quiver(*start, *vec, color=color, lw=lw, arrow_length_ratio=0.12)
    ax.text(*(start + offset * vec), label, color=color, fontsize=fontsize, ha="center",
            va="center")


def _arc(ax, center, u, v, angle, radius, color, label, n=40, label_scale=1.18):
    t = np.linspace(0.0, angle, n)
    pts = (np.asarray(center)[:, None] + radius * (np.outer(u, np.cos(t)) +
                                                   np.outer(v, np.sin(t))))
    ax.plot(*pts, color=color, lw=1.3)
    mid = np.asarray(center) + label_scale * radius * (u * np.cos(angle / 2) + v * np.sin(angle / 2))
    ax.text(*mid, label, color=color, fontsize=12, ha="center", va="center")


@register_figure("4.11", "Coordinate systems of the hinge–spring model (after Eggleston and "
                 "Stoddard 1987), drawn by code: the nacelle axes X′ (down the tower, the "
                 "yaw axis), Y′, Z′ (rotor axis, downwind), the rotating axes X″ (the blade's "
                 "direction in the plane of rotation) and Y″, the azimuth ψ from X′ and the "
                 "flap angle β out of the plane of rotation")
def figure_4_11(azimuth_deg=130.0, flap_deg=20.0, view=(16.0, -28.0)):
    """Figure 4.11 as a code-made diagram of the model's coordinate systems.

    Parameters
    ----------
    azimuth_deg : float, default 130
        Azimuth ψ of the drawn blade [deg] (0: blade pointing down).
    flap_deg : float, default 20
        Flap angle β of the drawn blade [deg] (positive downwind).
    view : (float, float), default (16, -28)
        Elevation and azimuth of the camera [deg] (matplotlib ``view_init``).

    Returns
    -------
    matplotlib.figure.Figure
    """
    psi, beta = np.radians(azimuth_deg), np.radians(flap_deg)
    # plotting coordinates: x crosswind, y downwind, z up
    xp = np.array([0.0, 0.0, -1.0])        # X': down the tower
    zp = np.array([0.0, 1.0, 0.0])         # Z': rotor axis, downwind
    yp = np.cross(zp, xp)                  # Y' completes X' Y' Z' right-handed
    xpp = np.cos(psi) * xp + np.sin(psi) * yp
    ypp = -np.sin(psi) * xp + np.cos(psi) * yp
    blade = np.cos(beta) * xpp + np.sin(beta) * zp
    hub = np.zeros(3)
    fig = plt.figure(figsize=(7.0, 6.2))
    ax = fig.add_subplot(projection="3d")
    # tower, rotor disc, upwind nacelle stub
    ax.plot([0, 0], [-0.55, -0.55], [-0.1, -2.2], color="0.55", lw=6, solid_capstyle="butt")
    ax.plot([0, 0], [-0.8, 0.0], [0, 0], color="0.4", lw=9, solid_capstyle="round")
    t = np.linspace(0, 2 * np.pi, 200)
    disc = np.outer(xp, np.cos(t)) + np.outer(yp, np.sin(t))
    ax.plot(*(1.6 * disc), color="0.6", ls="--", lw=1)
    # nacelle (yawing) axes and rotating axes
    _arrow(ax, hub, 1.6 * xp, "C0", "X′")
    _arrow(ax, hub, 1.6 * yp, "C0", "Y′")
    _arrow(ax, hub, 1.9 * zp, "C0", "Z′, Z″\n(rotor axis)", offset=1.3)
    _arrow(ax, hub, 1.5 * xpp, "C2", "X″")
    _arrow(ax, hub, 1.1 * ypp, "C2", "Y″")
    # the blade, flapped out of the plane of rotation
    ax.plot(*np.stack([0.15 * blade, 1.75 * blade], axis=1), color="k", lw=5,
            solid_capstyle="round")
    ax.plot(*np.stack([hub, 1.6 * xpp], axis=1), color="C2", lw=1, ls=":")
    _arc(ax, hub, xp, yp, psi, 0.6, "C3", "ψ")
    _arc(ax, hub, xpp, zp, beta, 0.95, "C1", "β")
    # rotation, wind, yaw rate
    _arc(ax, 1.05 * zp, xp, yp, np.radians(300), 0.3, "C4", "Ω", label_scale=1.5)
    _arrow(ax, -2.3 * zp - 1.9 * xp, 1.0 * zp, "C9", "U (wind)", offset=1.6)
    _arc(ax, np.array([0.0, -0.55, -2.0]), yp, zp, np.radians(270), 0.25, "C5", "q (yaw rate)",
         label_scale=3.2)
    ax.text2D(0.02, 0.02, "Earth axes X, Y, Z coincide with X′, Y′, Z′ at zero yaw angle.\n"
              "Seen looking downwind the rotor turns clockwise (right-handed\n"
              "about Z′); the tower axis is the yaw axis, parallel to X′.", transform=ax.transAxes, fontsize=9)
    lim = 1.9
    ax.set_xlim(-lim, lim)
    ax.set_ylim(-lim, lim)
    ax.set_zlim(-2.2, lim - 0.3)
    ax.set_box_aspect((1, 1, 0.95))
    ax.view_init(elev=view[0], azim=view[1])
    ax.set_axis_off()
    ax.set_title("Hinge–spring model: coordinate systems", fontsize=12)
    fig.subplots_adjust(left=0, right=1, bottom=0, top=0.95)
    return fig


@register_figure("4.4-flap-azimuth", "Free flapping of a hinge–spring blade against azimuth "
                 "over several revolutions, from an initial flap of 0.05 rad: rotation alone "
                 "(ω = Ω, one cycle per revolution), with a spring, with spring and hinge "
                 "offset, and with gravity added (the 1P modulation of the stiffness)")
def figure_4_4_flap_azimuth(revolutions=6.0, rotor_speed=3.0):
    """Flap angle against azimuth for the rotation, spring, offset and gravity cases of (4.75).

    Parameters
    ----------
    revolutions : float, default 6
        Number of revolutions drawn.
    rotor_speed : float, default 3
        Ω [rad/s].

    Returns
    -------
    matplotlib.figure.Figure
    """
    omega = float(rotor_speed)
    radius, mass, e = 20.0, 1500.0, 0.1
    ib = float(uniform_blade_flap_inertia(mass, radius, e))
    g_term = float(gravity_term(mass, radius * (1 - e) / 2, ib))
    spring = (1.2 * omega) ** 2
    eps = float(offset_term(e))
    cases = [("Rotation only: K$_\\beta$ = 0, e = 0", 0.0, 0.0, 0.0),
             ("Spring: $\\omega_{NR}$ = 1.2 Ω, e = 0", spring, 0.0, 0.0),
             (f"Spring and offset e = {e:g}", spring, eps, 0.0),
             (f"Spring, offset and gravity (G = {g_term:.2f} s$^{{-2}}$)", spring, eps, g_term)]
    fig, axes = plt.subplots(len(cases), 1, figsize=(7.0, 8.4), sharex=True, sharey=True)
    previous = None
    for ax, (label, k, ep, g) in zip(axes, cases):
        res = simulate_flapping(0.05, omega, k, ep, g, revolutions=revolutions,
                                points_per_revolution=240)
        ax.plot(np.degrees(res.azimuth), res.beta, lw=1.6, color="C0", label="β")
        if g > 0 and previous is not None:
            ax.plot(np.degrees(res.azimuth), 10 * (res.beta - previous), lw=1.0, color="C3",
                    label="10 × (β with gravity − β without)")
            # Below the panel (inside, every corner is crossed by β; above, the title is).
            ax.legend(fontsize=9, loc="upper center", bbox_to_anchor=(0.5, -0.42), ncol=2,
                      frameon=False, borderaxespad=0.2)
        previous = res.beta
        w = float(rotating_flap_frequency(np.sqrt(k), omega, ep))
        ax.set_title(f"{label}:  $\\omega_R/\\Omega$ = {w / omega:.3f}", fontsize=10,
                     loc="left")
        ax.axhline(0, color="0.6", lw=0.8)
        ax.grid(True, alpha=0.3)
        ax.set_ylabel("β (rad)")
    ticks = 360 * np.arange(0, int(revolutions) + 1)
    axes[-1].set_xticks(ticks)
    axes[-1].set_xlabel("Azimuth ψ (deg)")
    fig.tight_layout()
    return fig


@register_figure("4.4-frequency-vs-speed", "First flap natural frequency against rotor speed "
                 "for a uniform 20 m blade: Myklestad's method (Section 4.3) and the "
                 "hinge–spring model matched to it at rest and at 3 rad/s, with an independent "
                 "Rayleigh–Ritz solution and the model without offset (4.56)")
def figure_4_4_frequency_vs_speed(match_speed=3.0, blade=None, n_stations=100):
    """Rotating flap frequency: hinge–spring model against Myklestad's method.

    The model's e and K_β/I_b are found from the first flap frequencies that Myklestad's
    method (``wecode.beams.myklestad_frequencies``, ``n_stations`` lumped masses) gives at rest and
    at ``match_speed``; the Rayleigh–Ritz solution
    :func:`rotating_cantilever_flap_frequencies` is drawn as an independent check.

    Parameters
    ----------
    match_speed : float, default 3
        Rotor speed at which the model is matched to the beam [rad/s].
    blade : dict, optional
        ``length`` [m], ``mass_per_length`` [kg/m], ``bending_stiffness`` [N m²]
        (default ``wecode.hinge_spring.figures.EXAMPLE_BLADE``, a uniform 20 m blade).
    n_stations : int, default 100
        Number of lumped masses in the Myklestad model.

    Returns
    -------
    matplotlib.figure.Figure
    """
    b = dict(EXAMPLE_BLADE if blade is None else blade)
    speeds = np.linspace(0.0, 6.0, 61)
    ritz = rotating_cantilever_flap_frequencies(b["bending_stiffness"], b["mass_per_length"],
                                                b["length"], speeds)[:, 0]
    myk = _myklestad_curve(b, np.concatenate([[0.0, match_speed], speeds]), n_stations)
    fig, ax = plt.subplots(figsize=(7.0, 4.8))
    (w_nr, w_r), reference = myk[:2], myk[2:]
    ax.plot(speeds, reference, color="k", lw=2.5,
            label=f"Elastic beam, Myklestad ({n_stations} masses)")
    ax.plot(speeds[::3], ritz[::3], "s", color="C3", ms=5, mfc="none",
            label="Elastic beam, Rayleigh–Ritz (independent)")
    c = hinge_spring_constants(b["mass_per_length"] * b["length"], b["length"], w_r, w_nr,
                               match_speed)
    ax.plot(speeds, c.rotating_frequency(speeds), color="C0", lw=2, ls="--",
            label=f"Hinge–spring model, e = {c.hinge_offset:.3f}")
    ax.plot(speeds, rotating_flap_frequency(w_nr, speeds), color="C1", lw=1.5, ls=":",
            label="Hinge at the axis, no offset (4.56)")
    ax.plot(speeds, speeds, color="0.6", lw=1, label="1P (ω = Ω)")
    ax.plot([0, match_speed], [w_nr, w_r], "o", color="C0", ms=7,
            label="Matching points (ω$_{NR}$, ω$_R$)")
    ax.set_xlabel("Rotor speed Ω (rad/s)")
    ax.set_ylabel("First flap natural frequency ω (rad/s)")
    ax.set_title("Uniform blade: L = {length:g} m, $\\tilde{{\\rho}}$ = {mass_per_length:g} kg/m, "
                 "EI = {bending_stiffness:.3g} N m²".format(**b), fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=9, loc="upper left")
    return fig


def _myklestad_curve(blade, speeds, n_stations):
    """Myklestad's first flap frequency of the uniform blade at ``speeds`` [rad/s]."""
    masses, ei, lengths = uniform_beam_stations(blade["bending_stiffness"],
                                                blade["mass_per_length"], blade["length"],
                                                n_stations)
    return myklestad_frequencies(masses, ei, lengths, rotor_speed=np.asarray(speeds, float),
                                 n_modes=1)[..., 0]


@register_figure("4.4-hinge-offset", "Hinge offset e of the hinge–spring model (4.58) against "
                 "the rotational stiffening ratio Z = (ω_R² − ω_NR²)/Ω², with the offset term "
                 "ε (4.74); Z = 1 is a blade hinged on the axis")
def figure_4_4_hinge_offset(z_max=3.0):
    """Hinge offset e and offset term ε against Z, Eqs. (4.58) and (4.74).

    Parameters
    ----------
    z_max : float, default 3
        Largest Z drawn.

    Returns
    -------
    matplotlib.figure.Figure
    """
    z = np.linspace(1.0, float(z_max), 300)
    e = hinge_offset_from_ratio(z)
    fig, ax = plt.subplots(figsize=(7.0, 4.5))
    ax.plot(z, e, lw=2.2, color="C0", label="Hinge offset e (4.58)")
    ax2 = ax.twinx()
    ax2.plot(z, offset_term(e), lw=1.6, ls="--", color="C1", label="Offset term ε = Z − 1 (4.74)")
    ax.axvspan(1.1, 1.3, color="0.9", zorder=-1)
    ax.text(1.2, 0.58, "uniform\ncantilever", ha="center", va="top", fontsize=8)
    ax.set_xlabel("Z = (ω$_R^2$ − ω$_{NR}^2$)/Ω$^2$")
    ax.set_ylabel("Hinge offset e (fraction of R)")
    ax2.set_ylabel("Offset term ε")
    ax.set_xlim(1.0, float(z_max))
    ax.set_ylim(0, 0.6)
    ax2.set_ylim(0, None)
    ax.grid(True, alpha=0.3)
    h1, l1 = ax.get_legend_handles_labels()
    h2, l2 = ax2.get_legend_handles_labels()
    ax.legend(h1 + h2, l1 + l2, loc="lower right", fontsize=9)
    return fig
