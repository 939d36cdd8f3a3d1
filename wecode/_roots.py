"""Root finding shared by the topics: scan for sign changes, then refine, on many brackets at once.

* :func:`scan_brackets` finds the first (or last) sign changes of a function sampled on a grid,
  for every row of a batch at once;
* :func:`bisect_brackets` (plain bisection, a fixed number of halvings) and :func:`illinois`
  (safeguarded regula falsi, superlinear) refine the brackets it returns;
* :func:`first_root` is the two together: the first root of ``f`` in [lo, hi], element-wise;
* :func:`scan_refine` tries the sign changes of each row in order (the last first, say) and
  refines them until one passes the caller's test (the BEM's largest-φ root).

Used by the BEM solver (Illinois), the VAWT stream tube solvers (first root), the cantilever
frequency equation, the ideal-rotor check and Myklestad's natural frequencies.
"""
from __future__ import annotations

from typing import NamedTuple

import numpy as np

__all__ = ["Brackets", "sign_changes", "scan_brackets", "bisect_brackets", "illinois",
           "first_root", "scan_refine"]


class Brackets(NamedTuple):
    """Brackets of sign changes found by :func:`scan_brackets`, shape ``batch + (n_roots,)``."""

    lo: np.ndarray      #: left ends
    hi: np.ndarray      #: right ends
    f_lo: np.ndarray    #: f at the left ends
    f_hi: np.ndarray    #: f at the right ends
    count: np.ndarray   #: number of sign changes found in each row (shape ``batch``)


def sign_changes(fs, axis=-1):
    """True for each grid interval of ``fs`` (along ``axis``) that holds a root.

    An interval holds a root where f changes sign across it (strictly) or where f is zero at its
    left end; NaN never counts.  The result has one entry fewer than ``fs`` along ``axis``.
    """
    f = np.moveaxis(np.asarray(fs, dtype=float), axis, -1)
    left, right = f[..., :-1], f[..., 1:]
    change = (left == 0.0) | (np.sign(left) * np.sign(right) < 0)
    return np.moveaxis(change, -1, axis)


def scan_brackets(xs, fs, n_roots=1, *, last=False, axis=-1):
    """Brackets of the first (or last) ``n_roots`` roots of a sampled function, row by row.

    Parameters
    ----------
    xs, fs : array_like
        Grid points and f there (broadcastable); the grid runs along ``axis``, increasing, and
        every other axis is a batch axis (one root search per batch entry).
    n_roots : int
        How many roots to bracket per batch entry.
    last : bool
        Bracket the last ``n_roots`` roots instead of the first (in increasing order either way).
    axis : int
        The grid axis.

    Returns
    -------
    Brackets
        ``lo``, ``hi``, ``f_lo``, ``f_hi`` with shape ``batch + (n_roots,)`` and ``count``, the
        number of roots found in each batch entry.  Where ``count < n_roots`` the missing
        brackets are meaningless (the caller checks ``count``).
    """
    xs, fs = np.broadcast_arrays(np.asarray(xs, dtype=float), np.asarray(fs, dtype=float))
    xs, fs = np.moveaxis(xs, axis, -1), np.moveaxis(fs, axis, -1)
    change = sign_changes(fs)
    cum = np.cumsum(change, axis=-1)
    count = cum[..., -1] if cum.shape[-1] else np.zeros(cum.shape[:-1], int)
    j = np.arange(1, n_roots + 1)
    target = (count[..., None] - n_roots + j) if last else np.broadcast_to(j, count.shape + j.shape)
    target = np.maximum(target, 1)
    # index of the interval where the running count first reaches each target
    k = np.argmax(cum[..., None, :] >= target[..., :, None], axis=-1)
    take = lambda a, off: np.take_along_axis(a, k + off, axis=-1)  # noqa: E731
    return Brackets(take(xs, 0), take(xs, 1), take(fs, 0), take(fs, 1), count)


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


def illinois(f, lo, hi, flo, fhi, n_iter, ftol=1e-13, rel_width=4e-16):
    """Safeguarded regula falsi (Illinois variant) on brackets [lo, hi], all at once.

    ``f(x, sel)`` evaluates the function at ``x`` for the brackets ``sel`` (indices into the
    flattened brackets).  The bracket is kept at every step, so a sign change is never lost; a
    bisection step is taken when the secant point is not finite or not inside the bracket.  A
    bracket is finished when |f| ≤ ``ftol`` or its width is below ``rel_width`` × max(1, |x|)
    (rounding, by default); only the unfinished ones are evaluated.
    """
    lo, hi, flo, fhi = (np.array(v, float) for v in (lo, hi, flo, fhi))
    side = np.zeros(lo.shape, int)
    x = 0.5 * (lo + hi)
    sel = np.flatnonzero(hi - lo > rel_width * np.maximum(1.0, np.abs(hi)))
    for _ in range(n_iter):
        if sel.size == 0:
            break
        l, h, fl, fh = lo.take(sel), hi.take(sel), flo.take(sel), fhi.take(sel)
        with np.errstate(divide="ignore", invalid="ignore"):
            xs = h - fh * (h - l) / (fh - fl)
        bad = ~np.isfinite(xs) | (xs <= l) | (xs >= h)
        xs = np.where(bad, 0.5 * (l + h), xs)
        fx = f(xs, sel)
        x[sel] = xs
        left = np.sign(fx) == np.sign(fl)              # root in [x, hi]
        sd = side.take(sel)
        # Illinois: halve the retained end's value when the same end is kept twice
        fh = np.where(left & (sd == 1), 0.5 * fh, fh)
        fl = np.where(~left & (sd == -1), 0.5 * fl, fl)
        lo[sel] = np.where(left, xs, l)
        flo[sel] = np.where(left, fx, fl)
        hi[sel] = np.where(left, h, xs)
        fhi[sel] = np.where(left, fh, fx)
        side[sel] = np.where(left, 1, -1)
        going = ((np.abs(fx) > ftol)
                 & (hi[sel] - lo[sel] > rel_width * np.maximum(1.0, np.abs(xs))))
        sel = sel[going]
    return x


def first_root(f, lo, hi, n_scan=10, n_iter=55):
    """First root of ``f`` in [lo, hi], for all elements at once: a scan, then bisection.

    ``f`` maps an array of x (shape ``(k,) + lo.shape`` or ``lo.shape``) to residuals of the
    same shape.  The interval is scanned on ``n_scan`` equal steps from ``lo``
    (:func:`scan_brackets`); the first step with a root is then bisected ``n_iter`` times
    (:func:`bisect_brackets`), or taken as is where f is zero at its left end.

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
    b = scan_brackets(xs, f(xs), axis=0)
    a, bb, fa = b.lo[..., 0], b.hi[..., 0], b.f_lo[..., 0]
    found = b.count > 0
    x = np.where(fa == 0.0, a, bisect_brackets(f, a, bb, n_iter, f_lo=fa))
    return np.where(found, x, np.nan), found


def scan_refine(f, accept, grid, values, cells, from_top=True, n_try=4, n_iter=60):
    """Refine, row by row, the first acceptable root among a tabulated function's sign changes.

    Each row's sign-change cells are tried in order (the largest x first when ``from_top``,
    else the smallest), at most ``n_try`` per row; each is refined by :func:`illinois` and
    kept if ``accept`` says so (a sign change across a jump is not a root).  Only the rows
    still without a root go on to their next cell.

    Parameters
    ----------
    f : callable
        ``f(x, rows)``: the function at ``x`` (1-D) for the rows ``rows`` (indices).
    accept : callable
        ``accept(x, rows)``: bool array, True where ``x`` is a root to keep.
    grid : numpy.ndarray, shape (m,)
        The grid, increasing.
    values : numpy.ndarray, shape (n, m), or callable
        The function on the grid, or ``values(rows, cell) -> (f(grid[cell]),
        f(grid[cell + 1]))`` for the rows ``rows``.
    cells : numpy.ndarray of bool, shape (n, m - 1)
        Candidate cells (e.g. :func:`sign_changes`).

    Returns
    -------
    root : numpy.ndarray
        The accepted root of each row, NaN where none.
    found : numpy.ndarray of bool
    cell : numpy.ndarray of int
        The cell of each accepted root, −1 where none.
    """
    n, m1 = cells.shape
    root = np.full(n, np.nan)
    cell_out = np.full(n, -1)
    rows = np.arange(n)
    sub = cells
    for _ in range(n_try):
        cell = (m1 - 1 - np.argmax(sub[:, ::-1], axis=1)) if from_top else np.argmax(sub, axis=1)
        has = sub[np.arange(rows.size), cell]
        rows, cell = rows[has], cell[has]
        if rows.size == 0:
            break
        f_lo, f_hi = (values(rows, cell) if callable(values) else
                      (values[rows, cell], values[rows, cell + 1]))
        x = illinois(lambda xs, sel, r=rows: f(xs, r[sel]), grid[cell], grid[cell + 1],
                     f_lo, f_hi, n_iter)
        ok = accept(x, rows)
        root[rows[ok]] = x[ok]
        cell_out[rows[ok]] = cell[ok]
        rows, cell = rows[~ok], cell[~ok]
        sub = cells[rows]                  # a copy: the tried cells are struck off
        sub[np.arange(rows.size), cell] = False
    return root, cell_out >= 0, cell_out
