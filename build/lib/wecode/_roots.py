"""Root finding shared by the topics: bisection and safeguarded regula falsi on many brackets at once."""
from __future__ import annotations

import numpy as np

__all__ = ["bisect_brackets", "illinois"]


def bisect_brackets(f, lo, hi, n_iter, f_lo=None):
    """Bisect every bracket [lo, hi] of ``f`` at once and return the midpoints.

    ``f`` maps an array of x to residuals of the same shape; each bracket must hold a sign
    change (the caller finds them).  ``n_iter`` halvings shrink each bracket by 2**-n_iter.

    Parameters
    ----------
    f : callable
        Residual, vectorised.
    lo, hi : array_like
        Bracket ends (same shape).
    n_iter : int
        Number of halvings.
    f_lo : array_like, optional
        ``f(lo)``, if the caller has it already.

    Returns
    -------
    numpy.ndarray
        The midpoints of the final brackets.
    """
    lo = np.array(lo, dtype=float)
    hi = np.array(hi, dtype=float)
    f_lo = f(lo) if f_lo is None else np.asarray(f_lo)
    for _ in range(n_iter):
        mid = 0.5 * (lo + hi)
        f_mid = f(mid)
        same = np.sign(f_mid) == np.sign(f_lo)
        lo = np.where(same, mid, lo)
        f_lo = np.where(same, f_mid, f_lo)
        hi = np.where(same, hi, mid)
    return 0.5 * (lo + hi)


def illinois(f, lo, hi, flo, fhi, n_iter, ftol=1e-13):
    """Safeguarded regula falsi (Illinois variant) on brackets [lo, hi], all at once.

    ``f(x, sel)`` evaluates the function at ``x`` for the brackets ``sel`` (indices).  The
    bracket is kept at every step, so a sign change is never lost; a bisection step is taken
    when the secant point is not finite or not inside the bracket.  A bracket is finished when
    |f| ≤ ``ftol`` or it has shrunk to rounding; only the unfinished ones are evaluated.
    """
    lo, hi, flo, fhi = (np.array(v, float) for v in (lo, hi, flo, fhi))
    side = np.zeros(lo.shape, int)
    x = 0.5 * (lo + hi)
    sel = np.flatnonzero(hi - lo > 4e-16 * np.maximum(1.0, np.abs(hi)))
    for _ in range(n_iter):
        if sel.size == 0:
            break
        l, h, fl, fh = lo[sel], hi[sel], flo[sel], fhi[sel]
        with np.errstate(divide="ignore", invalid="ignore"):
            xs = h - fh * (h - l) / (fh - fl)
        bad = ~np.isfinite(xs) | (xs <= l) | (xs >= h)
        xs = np.where(bad, 0.5 * (l + h), xs)
        fx = f(xs, sel)
        x[sel] = xs
        left = np.sign(fx) == np.sign(fl)              # root in [x, hi]
        sd = side[sel]
        # Illinois: halve the retained end's value when the same end is kept twice
        fh = np.where(left & (sd == 1), 0.5 * fh, fh)
        fl = np.where(~left & (sd == -1), 0.5 * fl, fl)
        lo[sel] = np.where(left, xs, l)
        flo[sel] = np.where(left, fx, fl)
        hi[sel] = np.where(left, h, xs)
        fhi[sel] = np.where(left, fh, fx)
        side[sel] = np.where(left, 1, -1)
        going = (np.abs(fx) > ftol) & (hi[sel] - lo[sel] > 4e-16 * np.maximum(1.0, np.abs(xs)))
        sel = sel[going]
    return x
