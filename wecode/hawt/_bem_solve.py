"""The BEM solution methods on the element kernel (private to ``wecode.hawt``).

Every method works on a block of operating points (:data:`BLOCK_POINTS` element-points at a
time, so that memory does not grow with the sweep) and returns, per element, φ [rad], whether
it converged, the kernel branch that solved it and the method used.  :func:`assemble` turns
that into the element and rotor outputs, again through :func:`element_state`.
"""
from __future__ import annotations

import dataclasses
import functools

import numpy as np

from ..constants import BETZ_LIMIT
from .._roots import illinois, scan_refine, sign_changes
from ._bem_kernel import (HIGH_THRUST_SWITCH, _EPS, _values, base_terms, Branch, Method, Options,
                          Points, buhl_a_from_ct, consistent_triangle, element_residual,
                          element_state, element_terms, phi_grid)
from ._element_kernels import (_angle_of_attack_deg, _angular_induction, _axial_induction,
                       _axial_induction_high_thrust, _initial_angular_induction,
                       _initial_axial_induction, _local_thrust_coefficient, _power_coefficient,
                       _relative_wind_angle_deg, _relative_wind_angle_from_induction,
                       _required_lift_coefficient, _tip_loss_factor,
                       optimum_relative_wind_angle_kernel)
from .simplified import simplified_outside_bounds, simplified_rotor_solution

#: Element-operating points solved together (sized so the scan tables stay in cache).
BLOCK_POINTS = 8192
_WINDMILL, _BRAKE, _UPPER = phi_grid()
_SIN, _COS = np.sin(_WINDMILL), np.cos(_WINDMILL)
#: Largest |R|/(|first| + |second|) at a grid point where a hidden root pair is looked for
#: (three grid steps of 1° times a residual slope of order one per radian).
_PAIR_DEPTH = 0.05


@dataclasses.dataclass(frozen=True)
class Raw:
    """What a solution method returns for a block, shape (n_op, n_el)."""

    phi: np.ndarray
    converged: np.ndarray
    branch: np.ndarray
    method: np.ndarray
    a: np.ndarray | None = None        # the fixed point's own a and a′
    a_prime: np.ndarray | None = None


def points(rotor, lam, pitch):
    """The element data of every (operating point, element), shape (n_op, n_el)."""
    shape = (lam.size, rotor.n_elements)
    return Points(lr=lam[:, None] * rotor.r_over_R[None, :],
                  theta=rotor.twist_deg[None, :] + pitch[:, None],
                  sig=np.broadcast_to(rotor.solidity[None, :], shape),
                  x=np.broadcast_to(rotor.r_over_R[None, :], shape),
                  el=np.broadcast_to(np.arange(rotor.n_elements)[None, :], shape))


def _flat(P):
    return Points(*(np.ascontiguousarray(v).ravel() for v in _values(P)))


def _table_inputs(rotor, pitch, opts):
    """What the tables of both branches share: the distinct pitches, the table row of every
    operating point, the table points and their branch-free terms on the windmill grid."""
    u, inv = np.unique(pitch, return_inverse=True)
    T = Points(lr=None, theta=rotor.twist_deg[None, :, None] + u[:, None, None],
               sig=rotor.solidity[None, :, None], x=rotor.r_over_R[None, :, None],
               el=np.arange(rotor.n_elements)[None, :, None])
    phi = _WINDMILL[None, None, :]
    return u, inv, T, base_terms(phi, T, opts, rotor.airfoils, rotor.blades,
                                 (_SIN[None, None, :], _COS[None, None, :]))


def _tables(rotor, pitch, branch, opts, inputs=None):
    """λ-free kernel terms on the windmill grid per (distinct pitch, element).

    Returns (terms with rows (pitch, element) flattened, allowed, first table row of every
    flat point): ``allowed`` marks the grid cells where a root may be accepted (the branch
    defined and finite at both ends, its condition holding at one end at least).
    ``inputs``: :func:`_table_inputs` of the same pitch and options, if the caller has them.
    """
    u, inv, T, base = _table_inputs(rotor, pitch, opts) if inputs is None else inputs
    t = element_terms(_WINDMILL[None, None, :], T, branch, opts, rotor.airfoils, rotor.blades,
                      base=base)
    shape = (u.size, rotor.n_elements, _WINDMILL.size)
    t = type(t)(*(np.broadcast_to(v, shape).reshape(-1, shape[-1]) for v in _values(t)))
    ok = t.defined & np.isfinite(t.first) & np.isfinite(t.num)
    allowed = ok[:, :-1] & ok[:, 1:] & (t.valid[:, :-1] | t.valid[:, 1:])
    return t, allowed, (inv.ravel() * rotor.n_elements).repeat(rotor.n_elements)


def _dips(first, second, positive, alw):
    """Flat row and grid index of the grid points where R = first − second is positive,
    below 2 ``_PAIR_DEPTH`` first (``first`` is about half the residual's size near a root)
    and below its neighbours, in cells where a root may be accepted: where a hidden pair of
    roots may be.  ``second`` and ``positive`` (R > 0) have shape (..., G), ``first`` and
    ``alw`` (..., G − 1) broadcast against them.

    Only the few grid points near zero are gathered (no float array of the grid's size)."""
    shape = second.shape
    G = shape[-1]
    if first.shape[1:] != shape[1:] or first.shape[0] not in (1, shape[0]):
        raise ValueError("first must broadcast against second along the first axis only")
    near = np.greater(second, (1.0 - 2.0 * _PAIR_DEPTH) * first)
    near &= positive
    k = np.flatnonzero(near)
    j = k % G
    inner = (j > 0) & (j < G - 1)
    k, j = k[inner], j[inner]
    row = k // G                                  # flat row of ``second``
    fr = row if first.shape[0] == shape[0] else row % (first.size // G)   # row of ``first``
    f1, sec, a1 = first.reshape(-1), second.reshape(-1), alw.reshape(-1)
    at_f, at_a = fr * G + j, fr * (G - 1) + j

    def r_at(off):
        return f1.take(at_f + off) - sec.take(k + off)

    Rj = r_at(0)
    ok = (Rj < r_at(-1)) & (Rj <= r_at(1)) & a1.take(at_a - 1) & a1.take(at_a)
    return row[ok], j[ok]


def _branch_roots(rotor, P, rows, tab, branch, opts, pairs=False):
    """Largest-φ root of one branch for the flat points ``rows`` from the tabulated terms.

    The sign of the residual R = first − num/λ_r on the grid is found from the table (one
    comparison per grid point); R itself is evaluated only at the ends of the cells refined.
    Returns (root, found, cell, a function giving R on the grid of the rows it is given,
    formed only if called), and with ``pairs`` the (row, grid index) of the dips of R
    where a hidden pair of roots may be (:func:`_dips`).
    """
    t, allowed, tab_of = tab
    tr = tab_of[rows] + P.el[rows]                        # table row of every point
    y = 1.0 / P.lr[rows]
    n_el, G = int(P.el.max(initial=0)) + 1, t.first.shape[1]
    if rows.size == P.lr.size:        # every point: tables broadcast per operating point
        u = tab_of[::n_el] // n_el
        shape = (u.size, n_el, G)
        first, num = t.first.reshape(-1, n_el, G), t.num.reshape(-1, n_el, G)
        alw = allowed.reshape(-1, n_el, G - 1)
        if first.shape[0] > 1:
            first, num, alw = first[u], num[u], alw[u]
        second = num * y.reshape(shape[:2] + (1,))
        alw_all = alw
    else:
        first, second, alw_all = t.first[tr], t.num[tr] * y[:, None], allowed[tr]
    if pairs:
        with np.errstate(invalid="ignore", over="ignore"):
            le = second < first          # R > 0 on the grid (its changes are R's changes)
            dip = _dips(first, second, le, alw_all)
    else:
        le = first <= second                              # R ≤ 0 on the grid
    cells = ((le[..., :-1] != le[..., 1:]) & alw_all).reshape(-1, G - 1)
    del le, first, second

    def ends(r, cell):
        j, yr = tr[r], y[r]
        return (t.first[j, cell] - t.num[j, cell] * yr,
                t.first[j, cell + 1] - t.num[j, cell + 1] * yr)

    def state(x, sel):
        return element_state(x[:, None], P.take(rows[sel]), branch, opts, rotor.airfoils,
                             rotor.blades)

    def accept(x, sel):
        st = state(x, sel)
        return ((np.abs(st.residual[:, 0]) <= 1e-9 * np.maximum(st.scale[:, 0], 1.0))
                & st.valid[:, 0])

    root, found, cell = scan_refine(
        lambda x, sel: element_residual(x[:, None], P.take(rows[sel]), branch, opts,
                                        rotor.airfoils, rotor.blades)[:, 0],
        accept, _WINDMILL, ends, cells)
    def R(need):
        """R on the grid of the rows ``need`` (bool over ``rows``)."""
        sel = np.flatnonzero(need)
        j = tr[sel]
        with np.errstate(divide="ignore", invalid="ignore"):
            return np.where(t.defined[j], t.first[j] - t.num[j] * y[sel, None], np.nan)
    if pairs:
        pr, pj = dip
        keep = pj > np.where(found, cell, -1)[pr] + 1          # above the root found
        return root, found, cell, R, (pr[keep], pj[keep])
    return root, found, cell, R


@functools.lru_cache(maxsize=4)
def _unit_steps(n):
    """``np.linspace(0, 1, n + 1)``, read-only (made once per ``n``)."""
    t = np.linspace(0.0, 1.0, n + 1)
    t.flags.writeable = False
    return t


def _hidden_pairs(rotor, P, rows, branch, opts, root, found, cell, dips, levels=3, n_sub=16):
    """Roots above ``root`` that the grid hides: two roots inside one or two cells.

    At each dip of R on the grid above the root found (``dips`` from :func:`_branch_roots`:
    R positive, below its neighbours and small against its size), the two cells around it
    are scanned on ``n_sub`` sub-steps, and again around the least R, ``levels`` times (down
    to 2°/16³ ≈ 0.0005°).  Where R turns negative the dip holds a pair of roots: the upper
    one (the larger φ) is refined and, if accepted, replaces ``root`` (the documented
    largest-φ root).  Returns (root, found, cell).
    """
    pr, pj = dips
    if pr.size == 0:
        return root, found, cell
    at = rows.take(pr)
    pts = Points(*(v.take(at) for v in (P.lr, P.theta, P.sig, P.x, P.el)))   # one per dip
    lo, hi = _WINDMILL[pj - 1], _WINDMILL[pj + 1]
    t = _unit_steps(n_sub)[None, :]
    b_lo, b_hi = np.full(pr.size, np.nan), np.full(pr.size, np.nan)
    f_lo, f_hi = np.full(pr.size, np.nan), np.full(pr.size, np.nan)
    act = np.arange(pr.size)
    for _ in range(levels):
        xs = lo[act, None] + (hi[act] - lo[act])[:, None] * t
        fx = element_residual(xs, pts.take(act), branch, opts, rotor.airfoils, rotor.blades)
        with np.errstate(invalid="ignore"):
            neg = fx < 0
        got = neg.any(axis=1)
        if got.any():
            # the top sign change: the last negative sub-point and the next one up
            k = np.minimum(n_sub - np.argmax(neg[got, ::-1], axis=1), n_sub - 1)
            g = act[got]
            rr = np.arange(k.size)
            b_lo[g], f_lo[g] = xs[got][rr, k], fx[got][rr, k]
            b_hi[g], f_hi[g] = xs[got][rr, k + 1], fx[got][rr, k + 1]
        act, xs, fx = act[~got], xs[~got], fx[~got]
        if act.size == 0:
            break
        # the least R of each row (NaN never chosen), not at an end of the sub-grid
        k = np.minimum(np.maximum(np.argmin(np.where(np.isnan(fx), np.inf, fx), axis=1), 1),
                       n_sub - 1)
        rr = np.arange(act.size)
        lo, hi = lo.copy(), hi.copy()
        lo[act], hi[act] = xs[rr, k - 1], xs[rr, k + 1]
    pair = np.flatnonzero(np.isfinite(b_lo) & (f_hi > 0))
    if pair.size == 0:
        return root, found, cell

    def f(x, sel):
        return element_residual(x[:, None], pts.take(pair[sel]), branch, opts,
                                rotor.airfoils, rotor.blades)[:, 0]

    x = illinois(f, b_lo[pair], b_hi[pair], f_lo[pair], f_hi[pair], 60)
    st = element_state(x[:, None], pts.take(pair), branch, opts, rotor.airfoils, rotor.blades)
    ok = ((np.abs(st.residual[:, 0]) <= 1e-9 * np.maximum(st.scale[:, 0], 1.0))
          & st.valid[:, 0])
    root, found, cell = root.copy(), found.copy(), cell.copy()
    for k in np.flatnonzero(ok):                 # few: the largest accepted per row
        i = pr[pair[k]]
        if not found[i] or x[k] > root[i]:
            root[i], found[i], cell[i] = x[k], True, pj[pair[k]]
    return root, found, cell


def _last_valid_cell(tab, P, rows):
    """The highest grid cell where a root of the branch may be accepted (−1: none)."""
    t, allowed, tab_of = tab
    last = np.where(allowed.any(axis=1),
                    allowed.shape[1] - 1 - np.argmax(allowed[:, ::-1], axis=1), -1)
    return last[tab_of[rows] + P.el[rows]]


def _fallback(rotor, P, rows, opts):
    """Propeller brake range (−π/4, 0), then (π/2, π), for elements without a windmill root."""
    phi = np.full(rows.size, np.nan)
    branch = np.full(rows.size, Branch.AUTO)
    done = np.zeros(rows.size, bool)
    for grid, from_top, br in ((_BRAKE[::-1], True, Branch.PROPELLER_BRAKE),
                               (_UPPER, False, Branch.AUTO)):
        left = np.flatnonzero(~done)
        if left.size == 0:
            break
        sub = rows[left]

        def state(x, sel, sub=sub, br=br):
            return element_state(x, P.take(sub[sel]), br, opts, rotor.airfoils, rotor.blades)

        R = state(np.broadcast_to(grid, (sub.size, grid.size)), np.arange(sub.size))
        cells = sign_changes(R.residual) & _either_end(np.broadcast_to(R.valid, R.residual.shape))

        def accept(x, sel, state=state):
            st = state(x[:, None], sel)
            return ((np.abs(st.residual[:, 0]) <= 1e-9 * np.maximum(st.scale[:, 0], 1.0))
                    & np.broadcast_to(st.valid, st.residual.shape)[:, 0])

        root, ok, _ = scan_refine(lambda x, sel, state=state: state(x[:, None], sel).residual[:, 0],
                                  accept, grid, R.residual, cells, from_top)
        phi[left[ok]], branch[left[ok]], done[left[ok]] = root[ok], br, True
    return phi, done, branch


def _either_end(valid):
    """Grid cells with ``valid`` at one end at least."""
    return valid[..., :-1] | valid[..., 1:]


def bracketed(rotor, lam, pitch, opts, need=None):
    """Bracketed solve of the Method 2 equations (the default method) for one block.

    The momentum branch (3.131) and the high-thrust branch are scanned on the φ grid from
    tables of the λ-free terms (one per blade pitch and element), and the sign changes refined
    from the largest φ down; of the two branches the root of larger φ is taken.  The
    high-thrust branch is refined only where it can have a root above the momentum one.
    ``need`` (bool, (n_op, n_el)) restricts the solve to some elements.
    """
    P = _flat(points(rotor, lam, pitch))
    n = P.lr.size
    rows = np.arange(n) if need is None else np.flatnonzero(need.ravel())
    phi, conv = np.full(n, np.nan), np.zeros(n, bool)
    branch = np.full(n, Branch.MOMENTUM)
    inputs = _table_inputs(rotor, pitch, opts)
    tab_m = _tables(rotor, pitch, Branch.MOMENTUM, opts, inputs)
    phi_m, ok_m, cell_m, R_m, dips = _branch_roots(rotor, P, rows, tab_m, Branch.MOMENTUM,
                                                   opts, pairs=True)
    phi_m, ok_m, cell_m = _hidden_pairs(rotor, P, rows, Branch.MOMENTUM, opts, phi_m, ok_m,
                                        cell_m, dips)
    phi[rows] = phi_m
    conv[rows] = ok_m
    if not ok_m.all():      # no root: the grid point of least |R|, never NaN
        phi[rows[~ok_m]] = _least_residual(R_m(~ok_m))
    tab_h = _tables(rotor, pitch, Branch.HIGH_THRUST, opts, inputs)
    top = _last_valid_cell(tab_h, P, rows)
    hi_rows = np.flatnonzero((top >= 0) & (~ok_m | (top >= cell_m)))
    if hi_rows.size:
        hr = rows[hi_rows]
        phi_h, ok_h, cell_h, _, dips_h = _branch_roots(rotor, P, hr, tab_h, Branch.HIGH_THRUST,
                                                       opts, pairs=True)
        phi_h, ok_h, cell_h = _hidden_pairs(rotor, P, hr, Branch.HIGH_THRUST, opts, phi_h, ok_h,
                                            cell_h, dips_h)
        take = ok_h & (~ok_m[hi_rows] | (phi_h > phi_m[hi_rows]))
        phi[rows[hi_rows[take]]] = phi_h[take]
        branch[rows[hi_rows[take]]] = Branch.HIGH_THRUST
        conv[rows[hi_rows[take]]] = True
    bad = rows[~conv[rows]]
    if bad.size:
        phi_f, ok_f, br_f = _fallback(rotor, P, bad, opts)
        phi[bad[ok_f]], branch[bad[ok_f]], conv[bad[ok_f]] = phi_f[ok_f], br_f[ok_f], True
    shape = (lam.size, rotor.n_elements)
    return Raw(phi.reshape(shape), conv.reshape(shape), branch.reshape(shape),
               np.full(shape, Method.METHOD2))


def method1(rotor, lam, pitch, opts, max_iter=50, tol=1e-11):
    """Method 1: intersection of (3.117) with the airfoil C_l(α), F iterated (3.121)-(3.123).

    The airfoil's C_l on the φ grid is tabulated once per blade pitch and element; each
    iteration scans C_l − (3.117) at the current F and refines the right-hand (largest φ)
    intersection, for the elements whose φ has not settled yet.
    """
    P = _flat(points(rotor, lam, pitch))
    shape = (lam.size, rotor.n_elements)
    t, _, tab_of = _tables(rotor, pitch, Branch.MOMENTUM, Options(opts.tip_loss, False, "buhl"))
    phi = optimum_relative_wind_angle_kernel(P.lr)                    # (3.121)
    conv = np.zeros(phi.size, bool)
    active = np.arange(phi.size)
    for _ in range(max_iter):
        new, found = _method1_step(rotor, P, active, phi[active], t.cl[tab_of[active]
                                                                      + P.el[active]], opts)
        step = np.abs(new - phi[active])
        phi[active] = new
        done = found & (step < tol)                                   # (3.123)
        conv[active] = done
        active = active[~done]
        if not found[~done].any():
            break
    raw = Raw(phi.reshape(shape), conv.reshape(shape), np.full(shape, Branch.MOMENTUM),
              np.full(shape, Method.METHOD1))
    return _same_root(rotor, lam, pitch, dataclasses.replace(opts, induction_drag=False), raw)


def _method1_step(rotor, P, rows, phi, cl_grid, opts):
    """One step of Method 1 for the points ``rows``: F at ``phi`` (3.122), then the largest-φ
    intersection of C_l(α) with (3.117); the grid point of least |R| where there is none."""
    F = (_tip_loss_factor(rotor.blades, P.x[rows], np.sin(phi)) if opts.tip_loss   # (3.122)
         else np.ones(rows.size))
    lr, sig = P.lr[rows, None], P.sig[rows, None]
    R = cl_grid - _required_lift_coefficient(_SIN, _COS, lr, sig, F[:, None])   # (3.117)

    def resid(x, sel):
        pts = P.take(rows[sel])
        cl, _ = rotor.airfoils(_angle_of_attack_deg(np.degrees(x[:, None]), pts.theta), pts.el)
        req = _required_lift_coefficient(np.sin(x[:, None]), np.cos(x[:, None]), pts.lr,
                                         pts.sig, F[sel, None])
        return cl[:, 0] - req[:, 0], np.abs(cl[:, 0]) + np.abs(req[:, 0])

    def accept(x, sel):
        r, scale = resid(x, sel)
        return np.abs(r) <= 1e-9 * np.maximum(scale, 1.0)

    new, found, _ = scan_refine(lambda x, sel: resid(x, sel)[0], accept, _WINDMILL, R,
                                sign_changes(R))
    if not found.all():
        new[~found] = _least_residual(R[~found])
    # (3.123): φ_{j+1} = θ_p,i + α_j, α_j of the intersection (3.129)
    theta = P.theta[rows]
    new = np.radians(_relative_wind_angle_deg(_angle_of_attack_deg(np.degrees(new), theta),
                                              theta))
    return new, found


def _least_residual(R):
    """The windmill grid point of least |R| in each row (NaN never chosen): the placeholder φ
    of an element without a root (flagged)."""
    absR = np.abs(R)
    absR[np.isnan(absR)] = np.inf
    return _WINDMILL[np.argmin(absR, axis=1)]


#: The default relaxation of the fixed point: the stages (starting ω, adaptive) that an element
#: still without a solution is restarted from its start values with, and, for the adaptive
#: stage, the factor applied to ω when an update reverses the direction of the previous one
#: without having shrunk to half of it, and its floor.
_RELAX_STAGES = (tuple((w, False) for w in (1.0, 0.9, 0.8, 0.7, 0.6, 0.5, 0.4, 0.3, 0.2, 0.1, 0.05))
                 + ((0.5, True),))
_RELAX_CUT, _RELAX_MIN = 0.5, 1.0 / 64.0


def fixed_point(rotor, lam, pitch, opts, max_iter=2000, tol=1e-10, relaxation=None):
    """The book's Method 2 iteration (3.124)-(3.133), every element at once (the reference).

    Every step is the registered kernels: φ from (3.127), α (3.129), the airfoil, F (3.128),
    C_T,r (3.130) with the current a, then a from (3.131) or, above the switch, (3.132)
    (Buhl's relation by default), and a′ (3.133); ``relaxation`` under-relaxes both updates,
    x ← x + ω (G(x) − x).

    ``relaxation=None`` (the default) adapts ω.  Every element first runs the book's plain
    iteration (ω = 1).  An element that has not converged after ``max_iter`` steps (it
    oscillates, diverges, or is thrown by a long first step to the spurious a → 1, φ → 0 of
    momentum theory, as at the tip of the Section 3.10 rotor) is restarted from its start
    values with ω = 0.9, 0.8, … 0.1 and 0.05 in turn, and last with an
    adaptive ω from 1/2 that is halved, down to 1/64, whenever an update reverses the
    direction of the previous one without having shrunk to half of it.  A fixed point with
    G′ < 1 (G the update) is reached by a fixed ω < 2/(1 − G′): the stages cover G′ > −39,
    the adaptive one G′ > −127, and the several starting ω give the other basins a chance.  A
    float fixes ω for every element and step, without restarts (``relaxation=1`` is the
    book's iteration as printed).

    The start is (3.124)-(3.126).  (3.126), a′₁ = (1 − 3a₁)/(4a₁ − 1), is the optimum-rotor
    relation of Section 3.5 and holds only for 1/4 < a₁ ≤ 1/3; it is singular at a₁ = 1/4
    (a′₁ = 20.7 at a₁ = 0.2529, so that the first step lands at φ = 0.7° and a → 1, the
    spurious fixed point).  Where it gives a′₁ outside (−1, 1] the iteration starts from
    a′₁ = 0 instead.

    An element has converged where the iteration's own update, max(|G_a − a|, |G_a′ − a′|)
    (unrelaxed, so that a small ω cannot fake it), is below ``tol``, with a finite and
    physical velocity triangle: measured, not compared with another solver.  An element that
    converged on another root of the equations than the documented one is then flagged by
    :func:`_same_root`.
    """
    P = _flat(points(rotor, lam, pitch))
    cl_des = rotor.airfoils.design_lift_coefficients()[P.el]
    phi0 = optimum_relative_wind_angle_kernel(P.lr)                     # (3.124)
    # (3.125) with the design C_l; a section without a design point starts from a = 1/3
    a0 = np.where(np.isfinite(cl_des), _initial_axial_induction(
        np.sin(phi0), np.cos(phi0), P.sig, np.nan_to_num(cl_des)), 1.0 / 3.0)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        ap0 = _initial_angular_induction(a0)                            # (3.126)
    # (3.126) blows up at a₁ = 1/4: outside −1 < a′₁ ≤ 1 start without wake rotation
    ap0 = np.where(np.isfinite(ap0) & (ap0 > -1.0) & (ap0 <= 1.0), ap0, 0.0)
    a, ap = a0.copy(), ap0.copy()
    conv = np.zeros(a.shape, bool)
    stages = _RELAX_STAGES if relaxation is None else ((float(relaxation), False),)
    for w0, adaptive in stages:
        left = np.flatnonzero(~conv)
        if left.size == 0:
            break
        pts = Points(*(v.take(left) for v in _values(P)))
        a[left], ap[left], conv[left] = _iterate(rotor, pts, opts, a0[left], ap0[left], w0,
                                                 adaptive, max_iter, tol)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        phi = _relative_wind_angle_from_induction(a, ap, P.lr)
    phi = np.where(np.isfinite(phi), phi, np.arctan2(1.0, P.lr))
    shape = (lam.size, rotor.n_elements)
    raw = Raw(*(v.reshape(shape) for v in (phi, conv)), np.full(shape, Branch.AUTO),
              np.full(shape, Method.METHOD2), a.reshape(shape), ap.reshape(shape))
    return _same_root(rotor, lam, pitch, opts, raw)


def _iterate(rotor, P, opts, a, ap, omega, adaptive, max_iter, tol):
    """The iteration of :func:`fixed_point` from (a, a′) on the flat points ``P`` with the
    relaxation ``omega`` (halved on oscillation if ``adaptive``): (a, a′, converged)."""
    lr, sig = P.lr, P.sig
    conv = np.zeros(lr.shape, bool)
    cd_i = opts.induction_drag
    omega = np.full(lr.shape, omega)
    prev_da = prev_dap = np.zeros(lr.shape)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        for _ in range(max_iter):
            phi = _relative_wind_angle_from_induction(a, ap, lr)       # (3.127)
            alpha = _angle_of_attack_deg(np.degrees(phi), P.theta)      # (3.129)
            cl, cd = rotor.airfoils(alpha, P.el)
            s, c = np.sin(phi), np.cos(phi)
            F = (_tip_loss_factor(rotor.blades, P.x, s) if opts.tip_loss    # (3.128)
                 else np.ones(lr.shape))
            F = np.where(F > 0, F, 1.0)
            ct_loc = _local_thrust_coefficient(sig, a, s, c, cl, cd)   # (3.130)
            a_low = _axial_induction(s, c, sig, cl, F, cd if cd_i else 0.0)  # (3.131)
            if opts.high_induction == "book":
                a_new = np.where(ct_loc > HIGH_THRUST_SWITCH,
                                 _axial_induction_high_thrust(ct_loc, F), a_low)  # (3.132)
            else:
                a_new = np.where(ct_loc > HIGH_THRUST_SWITCH * F, buhl_a_from_ct(ct_loc, F),
                                 a_low)
            ap_new = _angular_induction(s, c, sig, cl, F, cd if cd_i else 0.0)  # (3.133)
            da, dap = a_new - a, ap_new - ap
            dif = np.maximum(np.abs(da), np.abs(dap))          # the unrelaxed update
            conv = np.isfinite(dif) & (dif < tol)
            if conv.all():
                break
            if adaptive:
                # an update that reverses the last one and has not halved: an oscillation
                flip = (((da * prev_da < 0) & (np.abs(da) > 0.5 * np.abs(prev_da)))
                        | ((dap * prev_dap < 0) & (np.abs(dap) > 0.5 * np.abs(prev_dap))))
                omega = np.where(flip, np.maximum(_RELAX_CUT * omega, _RELAX_MIN), omega)
                prev_da, prev_dap = da, dap
            a, ap = a + omega * da, ap + omega * dap
        phi = _relative_wind_angle_from_induction(a, ap, lr)
    # φ → 0 with a → 1 is the spurious limit of momentum theory (the residual is singular at
    # φ = 0, as in CCBlade): not a root, however small the update there
    conv &= (np.isfinite(phi) & (np.abs(phi) > _EPS)
             & consistent_triangle(np.sin(phi), np.cos(phi), a, ap))
    return a, ap, conv


#: φ difference [rad] above which a converged element of another method is on another root
#: than the bracketed one (far above the methods' own convergence, ~1e-10 rad: this tells
#: roots apart, it does not decide convergence).
ROOT_IDENTITY = 1e-5


def _same_root(rotor, lam, pitch, opts, raw, tol=ROOT_IDENTITY):
    """``raw`` with ``converged`` False where the method converged (by its own criterion) on
    another root of the same equations than the documented largest-φ one: every method
    returns the same root or none."""
    if not raw.converged.any():
        return raw
    ref = bracketed(rotor, lam, pitch, opts, need=raw.converged)
    same = raw.converged & ref.converged & (np.abs(raw.phi - ref.phi) <= tol)
    return dataclasses.replace(raw, converged=same)


def simplified(rotor, lam, pitch, opts):
    """Section 3.11's closed form for every element (needs linear airfoils)."""
    phi, conv = simplified_rotor_solution(rotor, lam, pitch, opts.tip_loss)
    shape = phi.shape
    return Raw(phi, conv, np.full(shape, Branch.MOMENTUM), np.full(shape, Method.METHOD1))


# ------------------------------------------------------------------ the solution

SOLVERS = {"bracketed": bracketed, "method1": method1, "fixed_point": fixed_point,
           "simplified": simplified}


def _element_outputs(rotor, lam, pitch, raw, opts, name):
    """φ, a, a′, C_l, C_d, F, converged, high and branch of every element (the kernel's state
    at the solution, with the methods' own a where they have one, and the tip node)."""
    P = points(rotor, lam, pitch)
    st = element_state(raw.phi, P, raw.branch, opts, rotor.airfoils, rotor.blades)
    a, high = st.a, st.high
    if name in ("method1", "simplified"):
        F = np.where(st.F > 0, st.F, 1.0)
        a = _axial_induction(np.sin(raw.phi), np.cos(raw.phi), P.sig, st.cl, F)  # (3.131), F
        need = (a > 0.4) if name == "method1" else ((a > 0.4) | ~raw.converged)
        high = np.zeros(a.shape, bool)
        if need.any():
            opts = dataclasses.replace(opts, induction_drag=False)
            r2 = bracketed(rotor, lam, pitch, opts, need=need)
            raw = Raw(np.where(need, r2.phi, raw.phi), np.where(need, r2.converged, raw.converged),
                      np.where(need, r2.branch, raw.branch),
                      np.where(need, Method.METHOD2, raw.method))
            st = element_state(raw.phi, P, raw.branch, opts, rotor.airfoils, rotor.blades)
            a, high = np.where(need, st.a, a), st.high & need
        if name == "simplified":
            # the elements it keeps must be within its small-angle, linear-lift bounds
            out = ~need & simplified_outside_bounds(st.alpha_deg, st.a_prime,
                                                    np.degrees(raw.phi))
            raw = dataclasses.replace(raw, converged=raw.converged & ~out)
    ap = st.a_prime
    phi, conv, cl, cd, F = raw.phi, raw.converged, st.cl, st.cd, st.F
    if raw.a is not None:
        a, ap = raw.a, raw.a_prime
        # the switch of the iteration itself: C_T,r > 0.96 (book), > 0.96F (Buhl)
        switch = HIGH_THRUST_SWITCH * (F if opts.high_induction == "buhl" else 1.0)
        with np.errstate(divide="ignore", invalid="ignore"):
            high = _local_thrust_coefficient(P.sig, a, np.sin(phi), np.cos(phi), cl,
                                             cd) > switch                           # (3.130)
    unloaded = F <= 0.0
    if unloaded.any():
        # The tip node (r = R with tip loss): F = 0, no load, no induction.
        phi_free = _relative_wind_angle_from_induction(0.0, 0.0, P.lr)            # (3.127)
        phi = np.where(unloaded, phi_free, phi)
        a, ap = np.where(unloaded, 0.0, a), np.where(unloaded, 0.0, ap)
        clf, cdf = rotor.airfoils(_angle_of_attack_deg(np.degrees(phi_free), P.theta), P.el)
        cl, cd = np.where(unloaded, clf, cl), np.where(unloaded, cdf, cd)
        conv, high = conv | unloaded, high & ~unloaded
    return dict(P=P, phi=phi, a=a, ap=ap, cl=cl, cd=cd, F=F, conv=conv, high=high,
                unloaded=unloaded, branch=raw.branch, method=raw.method)


def assemble(rotor, lam, pitch, raw, opts, name, fields=None):
    """The fields of :class:`~wecode.hawt.bem.BEMSolution` for one block, as a dict (only
    ``fields``, when given: a C_P sweep forms no element table).

    An element that did not converge is flagged (``converged`` False) and has NaN in every
    field; the rotor sums of an operating point with such an element are NaN too.  So is an
    element that only the propeller brake state (φ < 0, a > 1: beyond momentum theory) solves,
    with ``opts.propeller_brake == "flag"``; with ``"solve"`` that state is returned
    (CCBlade's C_T = 4Fa(a − 1)), marked in ``propeller_brake``.
    """
    want = (lambda k: True) if fields is None else frozenset(fields).__contains__
    e = _element_outputs(rotor, lam, pitch, raw, opts, name)
    P, phi, a, ap, cl, cd, F, unloaded = (e[k] for k in ("P", "phi", "a", "ap", "cl", "cd", "F",
                                                        "unloaded"))
    brake = (e["branch"] == Branch.PROPELLER_BRAKE) & ~unloaded
    conv = e["conv"] & ~brake if opts.propeller_brake == "flag" else e["conv"]
    for arr in (a, ap, phi):
        conv = conv & np.isfinite(arr)        # never a silent NaN: flagged
    s, c = np.sin(phi), np.cos(phi)
    conv = conv & (unloaded | consistent_triangle(s, c, a, ap))
    cT = np.where(unloaded, 0.0, cl * s - cd * c)
    w = np.sqrt((1.0 - a) ** 2 + ((1.0 + ap) * P.lr) ** 2)
    B, R = rotor.blades, rotor.radius
    if name == "simplified":
        # a backstop to its bounds (none was reached in a fuzz of 6,000 points): an operating
        # point above the Betz limit is outside the method, its own elements flagged
        with np.errstate(invalid="ignore"):
            cp = np.sum(B * lam[:, None] / (np.pi * R**3) * w**2 * rotor.chord * cT
                        * rotor.r * rotor.dr, axis=-1)
        over = (cp > BETZ_LIMIT) & conv.all(axis=-1)
        conv = conv & ~(over[:, None] & (e["method"] == Method.METHOD1))
    bad = ~conv
    all_ok = ~bad.any(axis=-1)
    nan = np.nan
    out = {}
    if want("cp") or want("cp_3_134"):
        torque_terms = B * lam[:, None] / (np.pi * R**3) * w**2 * rotor.chord * cT * \
            rotor.r * rotor.dr
    if want("cp"):
        out["cp"] = np.where(all_ok, np.sum(torque_terms, axis=-1), nan)
    if want("cp_3_134"):
        # (3.134) is built on the momentum relations of Method 1 (drag out of the
        # induction); on elements in another state (high thrust, φ outside (0, 90°), drag in
        # the induction) its term is the element's blade element torque, which (3.134)
        # equals where those relations hold.
        use134 = (~unloaded & ~e["high"] & (phi > 0) & (phi < 0.5 * np.pi)
                  & (not opts.induction_drag))
        with np.errstate(divide="ignore", invalid="ignore"):
            cp_134 = _power_coefficient(lam, P.lr, s, c, cl, cd, np.where(use134, F, 0.0),
                                        lam[:, None] * rotor.dr[None, :] / R) + \
                np.sum(np.where(use134, 0.0, torque_terms), axis=-1)              # (3.134)
        out["cp_3_134"] = np.where(all_ok, cp_134, nan)
    if want("ct") or want("c_normal"):
        cn = np.where(unloaded, 0.0, cl * c + cd * s)
    if want("ct"):
        out["ct"] = np.where(all_ok, B / (np.pi * R**2)
                             * np.sum(w**2 * rotor.chord * cn * rotor.dr, axis=-1), nan)
    if want("unconverged_elements"):
        out["unconverged_elements"] = bad.sum(axis=-1)
    element = dict(a=lambda: a, a_prime=lambda: ap, phi_deg=lambda: np.degrees(phi),
                   alpha_deg=lambda: _angle_of_attack_deg(np.degrees(phi), P.theta),  # (3.129)
                   cl=lambda: cl, cd=lambda: cd, F=lambda: F, ct_local=lambda: _ct_local(
                       P, a, s, c, cl, cd, unloaded),
                   c_normal=lambda: cn, c_tangential=lambda: cT, w=lambda: w)
    for k, v in element.items():
        if want(k):
            out[k] = np.where(bad, nan, v())
    for k, v in dict(tsr=lambda: lam, pitch_deg=lambda: pitch, local_tsr=lambda: P.lr,
                     solidity=lambda: np.array(P.sig), converged=lambda: conv,
                     high_induction=lambda: e["high"] & conv, propeller_brake=lambda: brake,
                     element_method=lambda: np.asarray(e["method"], int)).items():
        if want(k):
            out[k] = v()
    return out


def _ct_local(P, a, s, c, cl, cd, unloaded):
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(unloaded, 0.0, _local_thrust_coefficient(P.sig, a, s, c, cl, cd))


def solve(rotor, lam, pitch, name, opts, fields=None, **extra):
    """Solve in blocks of :data:`BLOCK_POINTS` element-points; the fields (all by default),
    concatenated over the blocks."""
    step = max(1, BLOCK_POINTS // rotor.n_elements)
    parts = []
    for i in range(0, lam.size, step):
        lb, pb = lam[i:i + step], pitch[i:i + step]
        out = assemble(rotor, lb, pb, SOLVERS[name](rotor, lb, pb, opts, **extra), opts, name,
                       fields)
        parts.append(out if fields is None else {k: out[k] for k in fields})
    if len(parts) == 1:
        return parts[0]
    return {k: np.concatenate([p[k] for p in parts]) for k in parts[0]}


_METHOD_NAMES = {"bracketed": "bracketed", 2: "bracketed", "method1": "method1", 1: "method1",
                 "fixed_point": "fixed_point", "simplified": "simplified"}


def check_propeller_brake(value):
    """``propeller_brake`` of ``Rotor.solve``, checked: "flag" or "solve"."""
    if not isinstance(value, str) or value not in ("flag", "solve"):
        raise ValueError(f"propeller_brake must be 'flag' or 'solve', got {value!r}")
    return value


def check_options(rotor, method, induction_drag, high_induction, max_iter, relaxation):
    """Validate the solver options before any solving; (method name, extra keyword arguments).

    ``ValueError`` names the option: an unknown method or high-induction relation, drag in the
    induction with Method 1 or the simplified method, ``max_iter``/``relaxation`` with a
    method other than the fixed point (or out of range), a simplified method without linear
    airfoils.
    """
    try:
        name = _METHOD_NAMES.get(method) if not isinstance(method, bool) else None
    except TypeError:
        name = None
    if name is None:
        raise ValueError("method must be 'bracketed' (or 2), 'method1' (or 1), 'fixed_point' or "
                         f"'simplified', got {method!r}")
    if high_induction not in ("book", "buhl"):
        raise ValueError(f"high_induction_model must be 'book' or 'buhl', got {high_induction!r}")
    if induction_drag and name in ("method1", "simplified"):
        raise ValueError(f"induction_drag must be False with method={method!r}: it neglects "
                         "drag in the induction")
    extra = {}
    for key, value in (("max_iter", max_iter), ("relaxation", relaxation)):
        if value is None:
            continue
        if name != "fixed_point":
            raise ValueError(f"{key} applies only to method='fixed_point', not {method!r}")
        extra[key] = value
    if "max_iter" in extra and (int(extra["max_iter"]) != extra["max_iter"]
                                or extra["max_iter"] < 1):
        raise ValueError(f"max_iter must be an integer >= 1, got {max_iter!r}")
    if "relaxation" in extra and not 0.0 < float(extra["relaxation"]) <= 1.0:
        raise ValueError(f"relaxation must be in (0, 1], got {relaxation!r}")
    if name == "simplified":
        rotor.airfoils.linear_groups()
    return name, extra
