"""Root finding shared by the topics: bisection and safeguarded regula falsi on many brackets at once."""
from __future__ import annotations

import numpy as np

__all__ = ["bisect_brackets", "illinois", "sign_change_cells", "scan_refine"]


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


def sign_change_cells(values, allowed=None):
    """Cells [j, j+1] of a tabulated function where it changes sign, row by row.

    A cell counts when one end is ≤ 0 and the other ≥ 0 (so a zero at a grid point is found);
    a non-finite end never counts.

    Parameters
    ----------
    values : array_like, shape (..., m)
        The function on a grid (last axis).
    allowed : array_like of bool, shape (..., m), optional
        Where a root may be accepted: a cell counts only if ``allowed`` holds at one end.

    Returns
    -------
    numpy.ndarray of bool, shape (..., m - 1)
    """
    v = np.where(np.isfinite(values), values, np.nan)
    neg = v <= 0
    pos = v >= 0
    cells = (neg[..., :-1] & pos[..., 1:]) | (pos[..., :-1] & neg[..., 1:])
    if allowed is not None:
        cells &= allowed[..., :-1] | allowed[..., 1:]
    return cells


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
        Candidate cells (:func:`sign_change_cells`).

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
