"""Shared kernels of the VAWT models: unvalidated numpy kernels and the bracketed root finder.

Azimuth φ is measured, as in the book's Figure 3.36, between the blade's radius and the wind
direction; the blade turns counter-clockwise seen from above with the wind from the left.  With
this convention the chordwise relative wind is ΩR + U(1−a) sin φ and the normal one U(1−a) cos φ;
φ = 0 is the downwind-most point of the circle and φ = π the upwind-most point.
"""
from __future__ import annotations

import warnings

import numpy as np

from .._roots import bisect_brackets
from .._validation import scalar_or_array  # noqa: F401  (the package's return rule)


def w2(phi, tsr, a):
    """(U_rel/U)² from (3.147), any broadcastable shapes."""
    s = tsr + (1.0 - a) * np.sin(phi)
    n = (1.0 - a) * np.cos(phi)
    return s * s + n * n


def alpha(phi, tsr, a):
    """Angle of attack (3.149) [rad]; ``arctan2`` so that it stays right where λ + (1−a)sin φ < 0."""
    return np.arctan2((1.0 - a) * np.cos(phi), tsr + (1.0 - a) * np.sin(phi))


def _checked(values, deg, name):
    values = np.asarray(values, dtype=float)
    if values.size != deg.size:
        raise ValueError(f"airfoil.{name} must return one value per angle of attack")
    if not np.isfinite(values.sum()):   # one reduction; NaN or inf anywhere makes it so
        bad = deg[~np.isfinite(values.ravel())][0]
        raise ValueError(f"airfoil returned a non-finite {name} at alpha = {bad:.3g} deg; the "
                         "vertical axis rotor sees angles of attack far beyond stall at low tip "
                         "speed ratio, so the airfoil must cover them (e.g. -180..180 deg)")
    return values


_DEG = 180.0 / np.pi


def lift(airfoil, alpha_rad):
    """C_l of a duck-typed airfoil at ``alpha_rad`` [rad], any shape; ValueError if not finite."""
    alpha_rad = np.asarray(alpha_rad, dtype=float)
    deg = (alpha_rad * _DEG).ravel()
    return _checked(airfoil.cl(deg), deg, "cl").reshape(alpha_rad.shape)


def lift_inplace(airfoil, alpha_rad):
    """Like :func:`lift`, but converts ``alpha_rad`` (a float array the caller owns) in place."""
    alpha_rad *= _DEG
    deg = alpha_rad.ravel()
    return _checked(airfoil.cl(deg), deg, "cl").reshape(alpha_rad.shape)


def coefficients(airfoil, alpha_rad):
    """(C_l, C_d) of a duck-typed airfoil at ``alpha_rad`` [rad], any shape; ValueError if not finite."""
    alpha_rad = np.asarray(alpha_rad, dtype=float)
    deg = (alpha_rad * _DEG).ravel()
    cl = _checked(airfoil.cl(deg), deg, "cl")
    cd = _checked(airfoil.cd(deg), deg, "cd")
    return cl.reshape(alpha_rad.shape), cd.reshape(alpha_rad.shape)


def periodic_azimuth(n):
    """Midpoints of n equal intervals of [0, 2π): nodes of the periodic trapezoidal rule."""
    return (np.arange(n) + 0.5) * (2.0 * np.pi / n)


def check_count(name, value, minimum):
    """An integer ≥ ``minimum``; ValueError naming ``name`` otherwise."""
    if isinstance(value, bool) or not float(value).is_integer() or int(value) < minimum:
        raise ValueError(f"{name} must be an integer >= {minimum}, got {value!r}")
    return int(value)


def first_root(f, lo, hi, n_scan=10, n_iter=55):
    """First root of ``f`` in [lo, hi], for all elements at once.

    ``f`` maps an array of x (shape ``(k,) + lo.shape`` or ``lo.shape``) to residuals of the same
    shape.  The interval is scanned on ``n_scan`` equal steps from ``lo``; the first step whose ends
    differ in sign (or whose lower end is a root) is then bisected ``n_iter`` times.

    Returns
    -------
    x : numpy.ndarray
        Root where found, NaN elsewhere.
    found : numpy.ndarray of bool
    """
    lo = np.asarray(lo, float)
    hi = np.asarray(hi, float)
    t = np.linspace(0.0, 1.0, n_scan + 1).reshape((-1,) + (1,) * lo.ndim)
    xs = lo + t * (hi - lo)
    fs = f(xs)
    change = (fs[:-1] == 0.0) | (np.sign(fs[:-1]) * np.sign(fs[1:]) < 0)
    found = change.any(axis=0)
    k = np.argmax(change, axis=0)
    a = np.take_along_axis(xs, k[None], axis=0)[0]
    b = np.take_along_axis(xs, (k + 1)[None], axis=0)[0]
    fa = np.take_along_axis(fs, k[None], axis=0)[0]
    exact = fa == 0.0
    x = np.where(exact, a, bisect_brackets(f, a, b, n_iter, f_lo=fa))
    return np.where(found, x, np.nan), found


def largest_angle_of_attack(tsr, a):
    """Largest |α| [rad] over a revolution from (3.149): sin⁻¹((1−a)/λ), or π where λ ≤ 1 − a."""
    ratio = (1.0 - a) / tsr
    return np.where(ratio < 1.0, np.arcsin(np.minimum(ratio, 1.0)), np.pi)


def warn_if_table_too_narrow(airfoil, max_alpha_rad, tsr, where):
    """Warn if a table airfoil (one with ``alpha_deg``, e.g. ``wecode.Airfoil``) does not cover
    the angles of attack ±``max_alpha_rad`` that the blade sees at the tip speed ratios ``tsr``.

    ``wecode.Airfoil`` holds its end values beyond the table, so the result is then only an
    approximation: a warning, not an error.
    """
    table = getattr(airfoil, "alpha_deg", None)
    if table is None or np.ndim(table) != 1 or np.size(table) < 2 or np.size(max_alpha_rad) == 0:
        return
    lo, hi = float(np.min(table)), float(np.max(table))
    need = np.degrees(np.asarray(max_alpha_rad, float))
    bad = (need > hi) | (-need < lo)
    if np.any(bad):
        lam = np.asarray(tsr, float)[bad]
        listed = ", ".join(f"{x:.3g}" for x in lam[:8]) + (", ..." if lam.size > 8 else "")
        warnings.warn(
            f"{where}: the airfoil table covers {lo:g} to {hi:g} deg, but the blade sees angles "
            f"of attack up to ±{need[bad].max():.3g} deg at tsr = {listed}; beyond the table the "
            "airfoil's end values are used (an approximation). Extend the table to ±180 deg, "
            "e.g. with wecode.extend_polar_viterna.", UserWarning, stacklevel=3)
