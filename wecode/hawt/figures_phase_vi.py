"""Figures of Section 3.13: the NREL Phase VI rotor, measured and predicted (Figure 3.35)."""
from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from .._figures import register_figure
from .phase_vi import (PHASE_VI_MODELS, nrel_phase_vi_measured, nrel_phase_vi_polar,
                       phase_vi_predictions)

__all__ = ["figure_3_35", "figure_3_13_s809_polars"]

_STYLES = {
    "fast": dict(color="C0", ls="-"),
    "fast-outboard": dict(color="C1", ls="-"),
    "osu-viterna": dict(color="C2", ls="-"),
    "fast-no-tip-loss": dict(color="C3", ls="--"),
    "fast-fixed-point": dict(color="C4", ls=":"),
}


@register_figure("3.35", "Low-speed shaft torque of the NREL Phase VI rotor (upwind, zero yaw, "
                 "71.9 rpm, 3° tip pitch) against wind speed: NASA Ames measurements (thick "
                 "line; Sequence S and Sequence H marked apart) and wecode's BEM predictions "
                 "for five modelling choices (thin lines)")
def figure_3_35(wind_speed=None):
    """Figure 3.35: measured and predicted low-speed shaft torque of the NREL Phase VI rotor.

    Thin lines, one per entry of :data:`wecode.hawt.phase_vi.PHASE_VI_MODELS` (71.9 rpm,
    ρ = 1.246 kg/m³): FAST's element-wise tables with stall delay (the standard choice),
    FAST's outboard table everywhere, the measured OSU table with Viterna extrapolation, the
    standard choice without tip loss, and the standard choice solved by the book's fixed-point
    Method 2 (points where an element did not converge have no value: crosses on the zero line).  The
    thick line with symbols is the measured mean torque: the open square is the Sequence S
    record at 7 m/s, the circles are Sequence H.

    Parameters
    ----------
    wind_speed : array_like, optional
        Wind speeds of the predictions [m/s] (default 5 to 25 m/s, every 0.5 m/s).

    Returns
    -------
    matplotlib.figure.Figure
    """
    u = np.arange(5.0, 25.01, 0.5) if wind_speed is None else np.asarray(wind_speed, float)
    pred = phase_vi_predictions(u)
    meas = nrel_phase_vi_measured()
    fig, ax = plt.subplots(figsize=(8.0, 6.6))
    for key, g in pred.groupby("model", sort=False):
        style = _STYLES.get(key, {})
        ax.plot(g["wind_speed_ms"], g["torque_Nm"], lw=1.3, label=PHASE_VI_MODELS[key][0],
                **style)
        bad = ~g["converged"].to_numpy()
        if bad.any():
            # a flagged prediction has no value (NaN): its wind speeds are marked on the zero line
            ax.plot(g["wind_speed_ms"][bad], np.zeros(bad.sum()), "x", ms=6, mew=1.5,
                    color=style.get("color", "k"),
                    label=f"  (not converged, no value, at {bad.sum()} wind speed"
                          f"{'s' if bad.sum() > 1 else ''})")
    h = meas[meas["sequence"] == "H"]
    s = meas[meas["sequence"] == "S"]
    ax.plot(h["wind_speed_ms"], h["torque_Nm"], "-o", color="k", lw=3.0, ms=7,
            label="Measured, Sequence H (NASA Ames)", zorder=5)
    ax.plot(s["wind_speed_ms"], s["torque_Nm"], "s", color="k", mfc="white", mew=2.0, ms=9,
            label="Measured, Sequence S (7 m/s)", zorder=6)
    ax.set_xlim(5, 25)
    low = min(0.0, float(np.nanmin(pred["torque_Nm"])) * 1.1)
    ax.set_ylim(low, max(1800.0, float(np.nanmax(pred["torque_Nm"])) * 1.1))
    ax.axhline(0.0, color="0.5", lw=0.8)
    ax.set_xlabel("Wind speed (m/s)")
    ax.set_ylabel("Low-speed shaft torque (N·m)")
    ax.set_title("NREL Phase VI rotor, upwind, zero yaw: measured and BEM torque", fontsize=10)
    ax.grid(True, alpha=0.3)
    # Below the axes: inside, the legend would hide the low-wind-speed curves; beside them, it
    # would shrink the plot to an unreadable size at the width of a book page.
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.12), ncol=1, fontsize=9,
              borderaxespad=0.0)
    fig.tight_layout()
    return fig


@register_figure("3.13-s809-polars", "The S809 lift and drag tables behind the Phase VI "
                 "predictions: measured OSU data, its Viterna extension, FAST's outboard table "
                 "and one of FAST's inboard tables raised for stall delay")
def figure_3_13_s809_polars():
    """Lift and drag coefficients of the S809 tables used for the Phase VI rotor, -10°...60°.

    Returns
    -------
    matplotlib.figure.Figure
    """
    tables = [("osu-viterna", "OSU measured + Viterna (AR 11)", dict(color="C2", ls="-")),
              ("outboard", "FAST outboard (r > 4.5 m)", dict(color="C1", ls="-")),
              ("410", "FAST inboard, stall delay at r/R 0.41", dict(color="C0", ls="--")),
              ("185", "FAST inboard, stall delay at r/R 0.185", dict(color="C0", ls=":"))]
    osu = nrel_phase_vi_polar("osu")
    # Stacked, so that each panel is readable at the width of a book column.
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(7.0, 7.6), sharex=True)
    for key, label, style in tables:
        t = nrel_phase_vi_polar(key)
        t = t[(t["alpha_deg"] >= -10) & (t["alpha_deg"] <= 60)]
        ax1.plot(t["alpha_deg"], t["cl"], lw=1.5, label=label, **style)
        ax2.plot(t["alpha_deg"], t["cd"], lw=1.5, label=label, **style)
    ax1.plot(osu["alpha_deg"], osu["cl"], "k.", ms=6, label="OSU measured points")
    ax2.plot(osu["alpha_deg"], osu["cd"], "k.", ms=6, label="OSU measured points")
    for ax, name in ((ax1, "Lift coefficient, $C_l$"), (ax2, "Drag coefficient, $C_d$")):
        ax.set_xlim(-10, 60)
        ax.set_ylabel(name)
        ax.grid(True, alpha=0.3)
        ax.axvspan(-10, 26.2, color="0.93", zorder=-1)
    ax2.set_xlabel("Angle of attack, α (°)")
    ax2.legend(loc="upper left", fontsize=9)
    ax1.set_title("Shaded: range of the OSU measurements", fontsize=9)
    fig.tight_layout()
    return fig
