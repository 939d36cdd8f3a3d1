"""Shared helpers of the VAWT models: airfoil look-ups, azimuth nodes, results and errors.

The equations' kernels are in :mod:`wecode.vawt._kernels`.

Azimuth φ is measured, as in the book's Figure 3.36, between the blade's radius and the wind
direction; the blade turns counter-clockwise seen from above with the wind from the left.  With
this convention the chordwise relative wind is ΩR + U(1−a) sin φ and the normal one U(1−a) cos φ;
φ = 0 is the downwind-most point of the circle and φ = π the upwind-most point.
"""
from __future__ import annotations

import dataclasses
import warnings

import numpy as np

from .._errors import NoSolutionError
from .._roots import first_root  # noqa: F401  (the solvers' root search)
from .._validation import check_positive, scalar_or_array  # noqa: F401  (the return rule)
from .._validation import check_count as _check_count
from ..airfoils import check_airfoil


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
    return _check_count(name, value, minimum)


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
            "e.g. with wecode.hawt.extend_polar_viterna.", UserWarning, stacklevel=3)


# --------------------------------------------------------------------------- results and errors
class NoMomentumSolutionError(NoSolutionError):
    """No induction factor a < 1/2 satisfies the momentum balance at some tip speed ratios.

    A :class:`wecode.NoSolutionError` (one base; it was also a ``ValueError`` before 0.2).

    Attributes
    ----------
    tsr : numpy.ndarray
        The tip speed ratios without a solution.
    result : StreamtubeResult
        The whole result, with ``converged`` False (and NaN) at those tip speed ratios.
    """

    def __init__(self, message, tsr, result):
        super().__init__(message)
        self.tsr = tsr
        self.result = result


@dataclasses.dataclass(frozen=True)
class StreamtubeResult:
    """Solution of a stream tube model over an array of tip speed ratios.

    Attributes
    ----------
    model : str
        ``"single"`` or ``"multiple"``.
    tsr : numpy.ndarray
        Tip speed ratios λ [-] as requested.
    solidity : float
        σ = Bc/R [-].
    a : numpy.ndarray
        Induction factor: shape of ``tsr`` (single stream tube), or ``(n_tubes,) + tsr.shape``
        (multiple stream tube; row i is the tube at ``azimuth[i]``).
    cp : numpy.ndarray
        Power coefficient on the projected area 2RH, shape of ``tsr``.
    ct : numpy.ndarray
        Thrust coefficient on 2RH, the streamwise force of momentum theory over ½ρ(2RH)U²,
        shape of ``tsr``: 4a(1−a) from (3.154) for the single stream tube, the sum of (3.175)
        over the tubes for the multiple stream tube.  The same quantity as ``ct`` of the HAWT
        results.
    converged : numpy.ndarray of bool
        True where a solution with 0 ≤ a < 1/2 was found (in every tube); ``a``, ``cp`` and
        ``ct`` are NaN where it is False (returned with ``errors="flag"``, the default).
    azimuth : numpy.ndarray or None
        Multiple stream tube: azimuth φ [rad] of each tube's centre, in (−π/2, π/2); the
        blade crosses the tube there (downwind half) and at π − φ (upwind half).
    """

    model: str
    tsr: np.ndarray
    solidity: float
    a: np.ndarray
    cp: np.ndarray
    ct: np.ndarray
    converged: np.ndarray
    azimuth: np.ndarray | None = None


def streamtube_inputs(tsr, solidity, airfoil, errors):
    lam = check_positive("tsr", tsr)
    sigma = check_positive("solidity", solidity)
    if sigma.ndim:
        raise ValueError("solidity must be a scalar (one rotor per call)")
    check_airfoil(airfoil)
    if errors not in ("flag", "raise"):
        raise ValueError(f"errors must be 'flag' or 'raise', got {errors!r}")
    return lam, float(sigma)


def report_unconverged(result, errors, what):
    if errors == "raise" and not np.all(result.converged):
        bad = np.atleast_1d(result.tsr)[~np.atleast_1d(result.converged)]
        listed = ", ".join(f"{x:.4g}" for x in bad[:8]) + (", ..." if bad.size > 8 else "")
        raise NoMomentumSolutionError(
            f"{result.model} stream tube, solidity {result.solidity:g}: no induction factor "
            f"0 <= a < 1/2 {what} at tsr = {listed}. Momentum theory does not hold there "
            "(the rotor is too heavily loaded, or the lift gives no thrust); with "
            "errors='flag' (the default) the other tip speed ratios are returned, with "
            "result.converged marking these.",
            bad, result)
    return result
