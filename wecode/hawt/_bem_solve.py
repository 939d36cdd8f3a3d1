"""The BEM solution methods on the element kernel (private to ``wecode.hawt``).

Every method works on a block of operating points (:data:`BLOCK_POINTS` element-points at a
time, so that memory does not grow with the sweep) and returns, per element, φ [rad], whether
it converged, the kernel branch that solved it and the method used.  :func:`assemble` turns
that into the element and rotor outputs, again through :func:`element_state`.
"""
from __future__ import annotations

import dataclasses

import numpy as np

from .._roots import scan_refine, sign_changes
from ._bem_kernel import (HIGH_THRUST_SWITCH, _values, Branch, Method, Options, Points, buhl_a_from_ct,
                          element_residual, element_state, element_terms, optimum_phi, phi_grid, tip_loss)

#: Element-operating points solved together (sized so the scan tables stay in cache).
BLOCK_POINTS = 8192
_WINDMILL, _BRAKE, _UPPER = phi_grid()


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


def _tables(rotor, pitch, branch, opts):
    """λ-free kernel terms on the windmill grid per (distinct pitch, element).

    Returns (terms with rows (pitch, element) flattened, allowed, first table row of every
    flat point): ``allowed`` marks the grid cells where a root may be accepted (the branch
    defined and finite at both ends, its condition holding at one end at least).
    """
    u, inv = np.unique(pitch, return_inverse=True)
    T = Points(lr=None, theta=rotor.twist_deg[None, :, None] + u[:, None, None],
               sig=rotor.solidity[None, :, None], x=rotor.r_over_R[None, :, None],
               el=np.arange(rotor.n_elements)[None, :, None])
    t = element_terms(_WINDMILL[None, None, :], T, branch, opts, rotor.airfoils, rotor.blades)
    shape = (u.size, rotor.n_elements, _WINDMILL.size)
    t = type(t)(*(np.broadcast_to(v, shape).reshape(-1, shape[-1]) for v in _values(t)))
    ok = t.defined & np.isfinite(t.first) & np.isfinite(t.num)
    allowed = ok[:, :-1] & ok[:, 1:] & (t.valid[:, :-1] | t.valid[:, 1:])
    return t, allowed, (inv.ravel() * rotor.n_elements).repeat(rotor.n_elements)


def _branch_roots(rotor, P, rows, tab, branch, opts):
    """Largest-φ root of one branch for the flat points ``rows`` from the tabulated terms.

    The sign of the residual R = first − num/λ_r on the grid is found from the table (one
    comparison per grid point); R itself is evaluated only at the ends of the cells refined.
    Returns (root, found, cell, R(rows_without_root) on the grid).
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
        le = first <= num * y.reshape(shape[:2] + (1,))  # R ≤ 0 on the grid
        cells = ((le[..., :-1] != le[..., 1:]) & alw).reshape(-1, G - 1)
    else:
        le = t.first[tr] <= t.num[tr] * y[:, None]
        cells = (le[:, :-1] != le[:, 1:]) & allowed[tr]
    del le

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
    miss = ~found
    with np.errstate(divide="ignore", invalid="ignore"):
        R = np.where(t.defined[tr[miss]], t.first[tr[miss]] - t.num[tr[miss]] * y[miss, None],
                     np.nan)
    return root, found, cell, R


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
    tab_m = _tables(rotor, pitch, Branch.MOMENTUM, opts)
    phi_m, ok_m, cell_m, R_m = _branch_roots(rotor, P, rows, tab_m, Branch.MOMENTUM, opts)
    phi[rows] = phi_m
    conv[rows] = ok_m
    if not ok_m.all():      # no root: the grid point of least |R|, never NaN
        absR = np.abs(R_m)
        absR[np.isnan(absR)] = np.inf
        phi[rows[~ok_m]] = _WINDMILL[np.argmin(absR, axis=1)]
    tab_h = _tables(rotor, pitch, Branch.HIGH_THRUST, opts)
    top = _last_valid_cell(tab_h, P, rows)
    hi_rows = np.flatnonzero((top >= 0) & (~ok_m | (top >= cell_m)))
    if hi_rows.size:
        phi_h, ok_h, _, _ = _branch_roots(rotor, P, rows[hi_rows], tab_h, Branch.HIGH_THRUST,
                                          opts)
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
    phi = optimum_phi(P.lr)                                           # (3.121)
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
    return Raw(phi.reshape(shape), conv.reshape(shape), np.full(shape, Branch.MOMENTUM),
               np.full(shape, Method.METHOD1))


def _method1_step(rotor, P, rows, phi, cl_grid, opts):
    """One step of Method 1 for the points ``rows``: F at ``phi`` (3.122), then the largest-φ
    intersection of C_l(α) with (3.117); the grid point of least |R| where there is none."""
    F = tip_loss(rotor.blades, P.x[rows], phi) if opts.tip_loss else np.ones(rows.size)
    s, c = np.sin(_WINDMILL), np.cos(_WINDMILL)
    lr, sig = P.lr[rows, None], P.sig[rows, None]
    R = cl_grid - 4.0 * F[:, None] * s * (c - lr * s) / (sig * (s + lr * c))      # (3.117)

    def resid(x, sel):
        pts = P.take(rows[sel])
        cl, _ = rotor.airfoils(np.degrees(x[:, None]) - pts.theta, pts.el)
        sx, cx = np.sin(x[:, None]), np.cos(x[:, None])
        req = 4.0 * F[sel, None] * sx * (cx - pts.lr * sx) / (pts.sig * (sx + pts.lr * cx))
        return cl[:, 0] - req[:, 0], np.abs(cl[:, 0]) + np.abs(req[:, 0])

    def accept(x, sel):
        r, scale = resid(x, sel)
        return np.abs(r) <= 1e-9 * np.maximum(scale, 1.0)

    new, found, _ = scan_refine(lambda x, sel: resid(x, sel)[0], accept, _WINDMILL, R,
                                sign_changes(R))
    if not found.all():
        absR = np.abs(R[~found])
        absR[np.isnan(absR)] = np.inf
        new[~found] = _WINDMILL[np.argmin(absR, axis=1)]
    return new, found


def fixed_point(rotor, lam, pitch, opts, max_iter=2000, tol=1e-10, relaxation=1.0):
    """The book's Method 2 iteration (3.124)-(3.133), every element at once (the reference).

    The airfoil data, tip loss and force coefficients at each φ come from the element kernel;
    the update of a and a′ is the book's: (3.130) with the current a, then (3.131) or (3.132)
    by the local thrust coefficient, and (3.133).
    """
    P = points(rotor, lam, pitch)
    lr, sig = P.lr, P.sig
    cl_des = rotor.airfoils.design_lift_coefficients()
    phi = optimum_phi(lr)                                               # (3.124)
    # (3.125) with the design C_l; a section without a design point starts from a = 1/3
    num = sig * np.nan_to_num(cl_des)[None, :] * np.cos(phi)
    a = np.where(np.isfinite(cl_des)[None, :], num / (num + 4.0 * np.sin(phi) ** 2), 1.0 / 3.0)
    ap = (1.0 - 3.0 * a) / (4.0 * a - 1.0)                              # (3.126)
    conv = np.zeros(lr.shape, bool)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        for _ in range(max_iter):
            phi = np.arctan2(1.0 - a, (1.0 + ap) * lr)                  # (3.127)
            t = element_terms(phi, P, Branch.MOMENTUM, opts, rotor.airfoils, rotor.blades)
            F, cl, cd = t.F, t.cl, t.cd
            s, c = np.sin(phi), np.cos(phi)
            ct_loc = sig * (1.0 - a) ** 2 * (cl * c + cd * s) / s**2   # (3.130)
            cn_i = cl * c + cd * s if opts.induction_drag else cl * c
            cT_i = cl * s - cd * c if opts.induction_drag else cl * s
            a_low = sig * cn_i / (sig * cn_i + 4.0 * F * s**2)         # (3.131)
            if opts.high_induction == "book":
                arg = np.maximum(0.0203 - 0.6427 * (0.889 - ct_loc), 0.0)
                a_new = np.where(ct_loc > HIGH_THRUST_SWITCH, (0.143 + np.sqrt(arg)) / F,
                                 a_low)                                 # (3.132)
            else:
                a_new = np.where(ct_loc > HIGH_THRUST_SWITCH * F, buhl_a_from_ct(ct_loc, F),
                                 a_low)
            ap_new = sig * cT_i / (4.0 * F * s * c - sig * cT_i)       # (3.133)
            a_new = a + relaxation * (a_new - a)
            ap_new = ap + relaxation * (ap_new - ap)
            dif = np.maximum(np.abs(a_new - a), np.abs(ap_new - ap))
            a, ap = a_new, ap_new
            # a' = -1 (φ = 90°, λ_r(1 + a') = 0) is a degenerate fixed point, not a solution
            conv = np.isfinite(dif) & (dif < tol) & (np.abs(1.0 + ap) > 1e-6)
            if conv.all():
                break
        phi = np.arctan2(1.0 - a, (1.0 + ap) * lr)
    conv &= np.isfinite(phi)
    phi = np.where(np.isfinite(phi), phi, np.arctan2(1.0, lr))
    shape = lr.shape
    return Raw(phi, conv, np.full(shape, Branch.AUTO), np.full(shape, Method.METHOD2),
               np.where(conv, a, 0.0), np.where(conv, ap, 0.0))


def simplified(rotor, lam, pitch, opts):
    """Section 3.11's closed form for every element (needs linear airfoils)."""
    from .simplified import simplified_rotor_solution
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
        num = P.sig * st.cl * np.cos(raw.phi)
        a = num / (num + 4.0 * F * np.sin(raw.phi) ** 2)  # (3.131) with F: Method 1's final a
        need = (a > 0.4) if name == "method1" else ((a > 0.4) | ~raw.converged)
        high = np.zeros(a.shape, bool)
        if need.any():
            opts = Options(opts.tip_loss, False, opts.high_induction)
            r2 = bracketed(rotor, lam, pitch, opts, need=need)
            raw = Raw(np.where(need, r2.phi, raw.phi), np.where(need, r2.converged, raw.converged),
                      np.where(need, r2.branch, raw.branch),
                      np.where(need, Method.METHOD2, raw.method))
            st = element_state(raw.phi, P, raw.branch, opts, rotor.airfoils, rotor.blades)
            a, high = np.where(need, st.a, a), st.high & need
    ap = st.a_prime
    phi, conv, cl, cd, F = raw.phi, raw.converged, st.cl, st.cd, st.F
    if raw.a is not None:
        a, ap = raw.a, raw.a_prime
        # the switch of the iteration itself: C_T,r > 0.96 (book), > 0.96F (Buhl)
        switch = HIGH_THRUST_SWITCH * (F if opts.high_induction == "buhl" else 1.0)
        with np.errstate(divide="ignore", invalid="ignore"):
            high = _local_thrust(P.sig, a, phi, cl, cd) > switch
    unloaded = F <= 0.0
    if unloaded.any():
        # The tip node (r = R with tip loss): F = 0, no load, no induction.
        phi_free = np.arctan2(1.0, P.lr)
        phi = np.where(unloaded, phi_free, phi)
        a, ap = np.where(unloaded, 0.0, a), np.where(unloaded, 0.0, ap)
        clf, cdf = rotor.airfoils(np.degrees(phi_free) - P.theta, P.el)
        cl, cd = np.where(unloaded, clf, cl), np.where(unloaded, cdf, cd)
        conv, high = conv | unloaded, high & ~unloaded
    return dict(P=P, phi=phi, a=a, ap=ap, cl=cl, cd=cd, F=F, conv=conv, high=high,
                unloaded=unloaded, branch=raw.branch, method=raw.method)


def _local_thrust(sig, a, phi, cl, cd):
    """(3.130) without input checks."""
    s, c = np.sin(phi), np.cos(phi)
    return sig * (1.0 - a) ** 2 * (cl * c + cd * s) / s**2


def assemble(rotor, lam, pitch, raw, opts, name):
    """The fields of :class:`~wecode.hawt.bem.BEMSolution` for one block, as a dict."""
    from .bem import power_coefficient
    e = _element_outputs(rotor, lam, pitch, raw, opts, name)
    P, phi, a, ap, cl, cd, unloaded = (e[k] for k in ("P", "phi", "a", "ap", "cl", "cd",
                                                        "unloaded"))
    s, c = np.sin(phi), np.cos(phi)
    cn = np.where(unloaded, 0.0, cl * c + cd * s)
    cT = np.where(unloaded, 0.0, cl * s - cd * c)
    w = np.sqrt((1.0 - a) ** 2 + ((1.0 + ap) * P.lr) ** 2)
    with np.errstate(divide="ignore", invalid="ignore"):
        ct_loc = np.where(unloaded, 0.0, _local_thrust(P.sig, a, phi, cl, cd))
    B, R = rotor.blades, rotor.radius
    torque_terms = B * lam[:, None] / (np.pi * R**3) * w**2 * rotor.chord * cT * rotor.r * \
        rotor.dr
    # (3.134) is built on the momentum relations of Method 1 (drag out of the induction); on
    # elements in another state (high thrust, propeller brake, φ outside (0, 90°), drag in the
    # induction) its term is the element's blade element torque, which (3.134) equals where
    # those relations hold.
    brake = (e["branch"] == Branch.PROPELLER_BRAKE) & ~unloaded
    use134 = (~unloaded & ~e["high"] & ~brake & (phi > 0) & (phi < 0.5 * np.pi)
              & (not opts.induction_drag))
    cp = np.asarray(power_coefficient(lam, P.lr, phi, cl, cd, np.where(use134, e["F"], 0.0),
                                      d_local_tsr=lam[:, None] * rotor.dr[None, :] / R)) + \
        np.sum(np.where(use134, 0.0, torque_terms), axis=-1)
    conv = e["conv"]
    for arr in (a, ap, phi):
        conv = conv & np.isfinite(arr)        # never a silent NaN: flagged
    if not np.all(np.isfinite(cp)):
        raise RuntimeError("BEM: non-finite power coefficient")
    return dict(tsr=lam, pitch_deg=pitch, local_tsr=P.lr, solidity=np.array(P.sig), a=a,
                a_prime=ap, phi_deg=np.degrees(phi), alpha_deg=np.degrees(phi) - P.theta,
                cl=cl, cd=cd, F=e["F"], ct_local=ct_loc, converged=conv,
                high_induction=e["high"], propeller_brake=brake, method=np.asarray(e["method"], int),
                cn=cn, ct=cT, w=w, cp=cp, cp_torque=np.sum(torque_terms, axis=-1),
                ct_rotor=B / (np.pi * R**2) * np.sum(w**2 * rotor.chord * cn * rotor.dr, axis=-1))


def solve(rotor, lam, pitch, name, opts, fields=None, **extra):
    """Solve in blocks of :data:`BLOCK_POINTS` element-points; the fields (all by default),
    concatenated over the blocks."""
    step = max(1, BLOCK_POINTS // rotor.n_elements)
    parts = []
    for i in range(0, lam.size, step):
        lb, pb = lam[i:i + step], pitch[i:i + step]
        out = assemble(rotor, lb, pb, SOLVERS[name](rotor, lb, pb, opts, **extra), opts, name)
        parts.append(out if fields is None else {k: out[k] for k in fields})
    if len(parts) == 1:
        return parts[0]
    return {k: np.concatenate([p[k] for p in parts]) for k in parts[0]}


_METHOD_NAMES = {"bracketed": "bracketed", 2: "bracketed", "method1": "method1", 1: "method1",
                 "fixed_point": "fixed_point", "simplified": "simplified"}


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
        raise ValueError(f"high_induction must be 'book' or 'buhl', got {high_induction!r}")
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
