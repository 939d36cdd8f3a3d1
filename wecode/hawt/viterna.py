"""Extrapolation of a measured airfoil polar to all angles of attack (Viterna and Corrigan).

Wind-tunnel polars stop a few degrees past stall, but a rotor element can meet any angle of
attack: near the root of a stall-regulated rotor at high wind, when the blade is pitched, or
while the rotor starts.  A blade element momentum code therefore needs the lift and drag
coefficients from -180 to 180 degrees.  Viterna and Corrigan (1982) gave the post-stall
model most engineering codes use; it is how the S809 tables of the NREL Phase VI model in
FAST were extended beyond the measured data (their header says "Viterna used aspect
ratio=11").

From a matching point at the stall angle :math:`\\alpha_s` (the last measured angle that is
kept, with :math:`C_{l,s}` and :math:`C_{d,s}` measured there), for
:math:`\\alpha_s < \\alpha \\le 90°`:

.. math::

    C_d = B_1 \\sin^2\\alpha + B_2 \\cos\\alpha, \\qquad
    C_l = A_1 \\sin 2\\alpha + A_2 \\frac{\\cos^2\\alpha}{\\sin\\alpha},

    B_1 = C_{d,\\max}, \\quad B_2 = \\frac{C_{d,s} - C_{d,\\max}\\sin^2\\alpha_s}{\\cos\\alpha_s},
    \\quad A_1 = \\frac{B_1}{2}, \\quad
    A_2 = (C_{l,s} - C_{d,\\max}\\sin\\alpha_s\\cos\\alpha_s)\\frac{\\sin\\alpha_s}{\\cos^2\\alpha_s},

with the flat-plate drag :math:`C_{d,\\max} = 1.11 + 0.018\\,AR` for a blade of aspect ratio
:math:`AR \\le 50` (2.01 above).  The two formulas pass through the matching point, and at
90° give :math:`C_l = 0`, :math:`C_d = C_{d,\\max}`.

The rest of the circle is filled by symmetry, as the NREL AirfoilPrep worksheet does and as
the FAST Phase VI tables show (see :func:`extend_polar_viterna`): drag is mirrored about
90° and about 0°; lift is mirrored with its sign changed and scaled by a factor 0.7 (the
"trailing edge first" and negative-angle sides of a thick airfoil lift less), and goes
linearly to zero at ±180°.

The Section 3.13 lesson is that these numbers are a modelling choice, not data: the model has
no Reynolds number, no rotation, and its lift at 30°-50° is set by the choice of
:math:`AR`.

References
----------
Viterna, L. A., Corrigan, R. D. (1982) Fixed pitch rotor performance of large horizontal axis
wind turbines. *DOE/NASA Workshop on Large Horizontal Axis Wind Turbines*, NASA CP-2230,
pp. 69-85.

Hansen, C. (2012) *AirfoilPrep v2.02* worksheet documentation, NREL NWTC (the 0.7 factor and
the mirroring used for the back side of the polar).

FAST certification test 10 airfoil tables, ``CertTest/UAE_VI/Airfoils/Mod_S809_Outboard.dat``
(github.com/old-NWTC/FAST, commit 0badc8d0); see ``wecode/data/nrel_phase_vi/PROVENANCE.md``.
"""
from __future__ import annotations

import numpy as np
from .._lazy import pandas as pd

from .._validation import as_float_array, check_positive, check_range
from ..airfoils import check_polar

__all__ = ["viterna_cd_max", "viterna_coefficients", "viterna_lift_drag",
           "extend_polar_viterna"]


def viterna_cd_max(aspect_ratio):
    """Flat-plate drag coefficient at 90° of Viterna and Corrigan (1982) for a blade.

    Parameters
    ----------
    aspect_ratio : array_like
        Blade aspect ratio AR = (blade length)/(mean chord) [-], > 0.

    Returns
    -------
    numpy.ndarray or float
        :math:`C_{d,\\max} = 1.11 + 0.018\\,AR` for AR ≤ 50, and 2.01 (the value at 50) above.
    """
    ar = check_positive("aspect_ratio", aspect_ratio)
    out = np.where(ar <= 50.0, 1.11 + 0.018 * ar, 2.01)
    return out if out.ndim else float(out)


def viterna_coefficients(alpha_stall_deg, cl_stall, cd_stall, cd_max):
    """Constants A1, A2, B1, B2 of the Viterna-Corrigan post-stall model.

    Parameters
    ----------
    alpha_stall_deg : float
        Matching angle of attack α_s [deg], 0 < α_s < 90.
    cl_stall, cd_stall : float
        Lift and drag coefficients at α_s [-] (cd_stall > 0).
    cd_max : float
        Drag coefficient at 90° [-], > 0 (e.g. :func:`viterna_cd_max`).

    Returns
    -------
    dict
        ``{"A1", "A2", "B1", "B2"}`` as floats.
    """
    a_s = np.deg2rad(float(check_range("alpha_stall_deg", alpha_stall_deg, 0.0, 90.0,
                                       low_inclusive=False, high_inclusive=False)))
    cl_s = float(as_float_array("cl_stall", cl_stall))
    cd_s = float(check_positive("cd_stall", cd_stall))
    b1 = float(check_positive("cd_max", cd_max))
    s, c = np.sin(a_s), np.cos(a_s)
    return {"A1": b1 / 2.0, "A2": (cl_s - b1 * s * c) * s / c ** 2,
            "B1": b1, "B2": (cd_s - b1 * s ** 2) / c}


def viterna_lift_drag(alpha_deg, alpha_stall_deg, cl_stall, cd_stall, cd_max):
    """Viterna-Corrigan lift and drag coefficients on 0 < α ≤ 90° (the formulas themselves).

    Parameters
    ----------
    alpha_deg : array_like
        Angle of attack α [deg], in (0, 90].
    alpha_stall_deg, cl_stall, cd_stall, cd_max : float
        The matching point and the drag at 90°, as in :func:`viterna_coefficients`.

    Returns
    -------
    cl, cd : numpy.ndarray
        :math:`C_l = A_1\\sin 2\\alpha + A_2\\cos^2\\alpha/\\sin\\alpha` and
        :math:`C_d = B_1\\sin^2\\alpha + B_2\\cos\\alpha`.
    """
    a = np.deg2rad(check_range("alpha_deg", alpha_deg, 0.0, 90.0, low_inclusive=False))
    k = viterna_coefficients(alpha_stall_deg, cl_stall, cd_stall, cd_max)
    cl = k["A1"] * np.sin(2.0 * a) + k["A2"] * np.cos(a) ** 2 / np.sin(a)
    cd = k["B1"] * np.sin(a) ** 2 + k["B2"] * np.cos(a)
    return cl, cd


def _viterna_folded(theta_deg, k):
    """Formulas at folded angles θ in [0, 90] (θ = 0 only for drag)."""
    t = np.deg2rad(theta_deg)
    with np.errstate(divide="ignore", invalid="ignore"):
        cl = k["A1"] * np.sin(2.0 * t) + k["A2"] * np.cos(t) ** 2 / np.sin(t)
    cd = k["B1"] * np.sin(t) ** 2 + k["B2"] * np.cos(t)
    return cl, cd


def extend_polar_viterna(alpha_deg, cl, cd, aspect_ratio=None, *, cd_max=None,
                         alpha_stall_deg=None, lift_reflection=0.7, step_deg=10.0):
    """Extend a measured polar to -180°...180° with the Viterna-Corrigan model.

    The measured rows up to the matching angle α_s are kept unchanged; the rest of the circle
    is filled at the angles ``k * step_deg`` outside the measured range as follows, with
    :math:`V_l, V_d` the Viterna formulas of :func:`viterna_lift_drag` matched at α_s and
    r = ``lift_reflection``:

    ======================  =====================================  ==================
    α range                 C_l                                    C_d
    ======================  =====================================  ==================
    (α_s, 90°]              V_l(α)                                 V_d(α)
    (90°, 180° − α_s]       −r V_l(180° − α)                       V_d(180° − α)
    (180° − α_s, 180°]      −r C_l,s (180° − α)/α_s (to 0)         V_d(180° − α)
    [−180°, −180° + α_s)    r C_l,s (180° + α)/α_s                 V_d(180° + α)
    [−180° + α_s, −90°]     r V_l(180° + α)                        V_d(180° + α)
    (−90°, −α_s]            −r V_l(−α)                             V_d(−α)
    ======================  =====================================  ==================

    Angles between −α_s and the lowest measured angle get no rows (a table lookup
    interpolates across).  This is the construction of the outboard S809 table of the FAST
    Phase VI model on its negative and back sides (matched at the OSU point α_s = 20.1°,
    AR = 11; ``tests/test_hawt_viterna.py`` shows it); FAST's rows from 25° to 90° were
    changed by a step the file does not document and do not follow any single Viterna curve.

    Parameters
    ----------
    alpha_deg, cl, cd : array_like
        The measured polar: angle of attack [deg], strictly increasing, spanning α_s; lift and
        drag coefficients [-] (drag > 0 at α_s).
    aspect_ratio : float, optional
        Blade aspect ratio for :func:`viterna_cd_max`.  Give this or ``cd_max``.
    cd_max : float, optional
        Drag at 90° directly [-].
    alpha_stall_deg : float, optional
        Matching angle α_s [deg], 0 < α_s < 90, inside the table; default the largest
        measured angle.  Rows above it are replaced by the model.
    lift_reflection : float, default 0.7
        Factor r on the mirrored lift (AirfoilPrep's value); 1 mirrors it unchanged.
    step_deg : float, default 10
        Spacing of the added angles [deg]; ±180° are always included.

    Returns
    -------
    pandas.DataFrame
        Columns ``alpha_deg`` (strictly increasing, −180 to 180), ``cl``, ``cd`` and
        ``source`` (``"measured"`` or ``"viterna"``).

    Raises
    ------
    ValueError
        Angles not strictly increasing, arrays of different length, α_s outside the table or
        outside (0, 90), neither or both of ``aspect_ratio`` and ``cd_max``.
    """
    alpha, cl, cd, a_s, r, step, k = _viterna_inputs(alpha_deg, cl, cd, aspect_ratio, cd_max,
                                                     alpha_stall_deg, lift_reflection, step_deg)
    cl_s, cd_s = np.interp(a_s, alpha, cl), np.interp(a_s, alpha, cd)

    keep = alpha <= a_s
    m_alpha, m_cl, m_cd = alpha[keep], cl[keep], cd[keep]
    if m_alpha[-1] < a_s:  # the matching point itself, interpolated
        m_alpha, m_cl, m_cd = (np.append(m_alpha, a_s), np.append(m_cl, cl_s),
                               np.append(m_cd, cd_s))
    grid = np.arange(np.ceil(-180.0 / step), np.floor(180.0 / step) + 1) * step
    grid = np.unique(np.concatenate([[-180.0], grid, [180.0]]))
    tol = 1e-9
    grid = grid[(grid > a_s + tol) | ((grid <= -a_s + tol) & (grid < m_alpha[0] - tol))]

    g_cl, g_cd = _viterna_fill(grid, a_s, cl_s, k, r, tol)

    out_alpha = np.concatenate([m_alpha, grid])
    order = np.argsort(out_alpha, kind="stable")
    frame = pd.DataFrame({
        "alpha_deg": out_alpha[order],
        "cl": np.concatenate([m_cl, g_cl])[order],
        "cd": np.concatenate([m_cd, g_cd])[order],
        "source": np.array(["measured"] * m_alpha.size + ["viterna"] * grid.size)[order],
    })
    return frame.reset_index(drop=True)


def _viterna_inputs(alpha_deg, cl, cd, aspect_ratio, cd_max, alpha_stall_deg, lift_reflection,
                    step_deg):
    """Checked inputs of :func:`extend_polar_viterna` and its Viterna coefficients."""
    alpha, cl, cd = check_polar(alpha_deg, cl, cd)
    check_range("alpha_deg", alpha, -180.0, 180.0)
    if (aspect_ratio is None) == (cd_max is None):
        raise ValueError("give exactly one of aspect_ratio and cd_max")
    b1 = viterna_cd_max(aspect_ratio) if cd_max is None else float(check_positive("cd_max",
                                                                                  cd_max))
    a_s = alpha[-1] if alpha_stall_deg is None else float(as_float_array("alpha_stall_deg",
                                                                         alpha_stall_deg))
    if not (0.0 < a_s < 90.0):
        raise ValueError(f"alpha_stall_deg must be in (0, 90), got {a_s:g}")
    if not (alpha[0] <= a_s <= alpha[-1]):
        raise ValueError(f"alpha_stall_deg must lie inside the table "
                         f"[{alpha[0]:g}, {alpha[-1]:g}], got {a_s:g}")
    r = float(check_range("lift_reflection", lift_reflection, 0.0, 1.0))
    step = float(check_range("step_deg", step_deg, 0.0, 90.0, low_inclusive=False))
    cl_s, cd_s = np.interp(a_s, alpha, cl), np.interp(a_s, alpha, cd)
    k = viterna_coefficients(a_s, cl_s, cd_s, b1)
    return alpha, cl, cd, a_s, r, step, k


def _viterna_fill(grid, a_s, cl_s, k, r, tol):
    """C_l and C_d of the model at the added angles ``grid`` (the table's rows)."""
    pos = grid > 0.0
    # fold every angle to θ in [0, 90] and the sign/scale of its lift
    theta = np.where(pos, np.where(grid <= 90.0, grid, 180.0 - grid),
                     np.where(grid >= -90.0, -grid, 180.0 + grid))
    v_cl, v_cd = _viterna_folded(theta, k)
    ramp = theta < a_s - tol  # the last α_s before ±180°
    lift = np.where(ramp, cl_s * theta / a_s, v_cl)
    front = pos & (grid <= 90.0)
    back_pos = pos & (grid > 90.0)
    back_neg = ~pos & (grid < -90.0)
    g_cl = np.select([front, back_pos, back_neg], [v_cl, -r * lift, r * lift], -r * lift)
    g_cd = v_cd
    return g_cl, g_cd
