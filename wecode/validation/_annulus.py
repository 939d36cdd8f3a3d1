"""The optimum annulus of momentum theory with wake rotation and Prandtl's tip loss (no drag).

Used by the limits table (Buhl's high-thrust branch against the momentum optimum) and by the
Wilson rows of the validation cases (the true per-annulus optimum with F).  Private.
"""
from __future__ import annotations

import numpy as np

__all__ = ["annulus_power", "optimum_rotor_power", "best_annulus_power"]


def annulus_power(a, tsr, r_over_R, blades=3, branch="buhl", tip_loss="3.122"):
    """Power coefficient of one annulus with induction ``a`` (no drag), 4Fa′(1 − a)λ_r².

    The blade element without drag makes dQ/(r dT) = tan φ, so a′(1 + a′) = C_T/(4Fλ_r²), with
    C_T = 4Fa(1 − a) (``branch="momentum"``, every a) or, for a > 0.4, Buhl's
    8/9 + (4F − 40/9)a + (50/9 − 4F)a² (``"buhl"``, as ``Rotor.solve`` by default); F is
    Prandtl's tip factor at the angle tan φ = (1 − a)/(λ_r(1 + a′)), solved together (by
    bisection in φ).  ``tip_loss``: ``"3.122"``, F = (2/π) cos⁻¹ exp(−(B/2)(1 − r/R)/((r/R)
    sin φ)) as in the book and ``Rotor.solve``; ``"no r/R"``, the same without the r/R in the
    denominator (an older form of Prandtl's factor); ``"none"``, F = 1.  ``a`` and
    ``r_over_R`` broadcast.
    Returns (C_P of the annulus, F, a′, φ [rad]).
    """
    a, x = np.broadcast_arrays(np.asarray(a, float), np.asarray(r_over_R, float))
    lr = float(tsr) * x
    denom = x if tip_loss == "3.122" else 1.0

    def state(phi):
        F = (np.ones_like(phi) if tip_loss == "none" else
             2 / np.pi * np.arccos(np.exp(-blades / 2 * (1 - x) / (denom * np.sin(phi)))))
        ap = (1 - a) / (lr * np.tan(phi)) - 1          # the velocity triangle
        ct = 4 * F * a * (1 - a)
        if branch == "buhl":
            ct = np.where(a <= 0.4, ct, 8 / 9 + (4 * F - 40 / 9) * a + (50 / 9 - 4 * F) * a**2)
        return F, ap, 4 * F * ap * (1 + ap) * lr**2 - ct

    # the residual is < 0 where a' = 0 (φ = atan((1 − a)/λ_r)) and > 0 as φ → 0: bisect in φ
    lo, hi = np.full(a.shape, 1e-9), np.arctan((1 - a) / lr)
    for _ in range(48):                                # φ to 2e-15 rad
        mid = 0.5 * (lo + hi)
        up = state(mid)[2] > 0
        lo, hi = np.where(up, mid, lo), np.where(up, hi, mid)
    phi = 0.5 * (lo + hi)
    F, ap, _ = state(phi)
    return 4 * F * ap * (1 - a) * lr**2, F, ap, phi


def optimum_rotor_power(tsr, blades=3, tip_loss="3.122", n=80):
    """C_P of the optimum rotor with wake rotation and Prandtl's tip loss, no drag: every
    annulus at its own best a (momentum branch), C_P = ∫₀¹ max_a C_P,annulus 2(r/R) d(r/R)
    by Gauss-Legendre on ``n`` radii; a found on a grid of 2.5e-3 in [0.2, 0.45] refined to
    2.5e-5 (C_P to about 1e-9).  The blade that gives it is not the (3.112) blade, designed without tip loss."""
    xg, wg = np.polynomial.legendre.leggauss(n)
    x, w = (xg + 1) / 2, wg / 2
    return float(np.sum(best_annulus_power(tsr, x, blades, tip_loss) * 2 * x * w))


def best_annulus_power(tsr, r_over_R, blades=3, tip_loss="3.122"):
    """The largest :func:`annulus_power` on the momentum branch at each r/R (no drag)."""
    x = np.atleast_1d(np.asarray(r_over_R, float))[None, :]
    a = np.linspace(0.2, 0.45, 101)[:, None]
    cp = annulus_power(a, tsr, x, blades, "momentum", tip_loss)[0]
    i = np.argmax(cp, axis=0)
    fine = a[np.maximum(i - 1, 0), 0] + np.linspace(0.0, 5e-3, 201)[:, None]
    return annulus_power(fine, tsr, x, blades, "momentum", tip_loss)[0].max(axis=0)
