"""Benchmark: vectorised ``Rotor.cp`` against a plain scalar Python loop of the same algorithm.

The rotor is the worked example of Section 3.10 (20 elements, S809 table, λ = 7 design), at
141 tip speed ratios (1.0 to 15.0 in steps of 0.1).  The scalar version below re-implements,
element by element with the ``math`` module, the solver of ``wecode.hawt.bem``: the same
residual (momentum branch and Buhl's high-thrust branch, tip loss, drag out of the induction),
the same φ grid, the largest-φ root, the same safeguarded regula falsi (with the same
shortcuts: one grid pass for the momentum branch, the high-thrust root only where it can hold),
then the (3.134) sum.
Both are run in the same process and must give the same C_P.
"""
from __future__ import annotations

import bisect
import math
import statistics
import time

import numpy as np

from wecode.hawt._bem_kernel import phi_grid as _phi_grid
from wecode.hawt.figures import example_design

REQUIRED_RATIO = 50.0


def _interp(x, xs, ys):
    if x <= xs[0]:
        return ys[0]
    if x >= xs[-1]:
        return ys[-1]
    j = bisect.bisect_right(xs, x)
    t = (x - xs[j - 1]) / (xs[j] - xs[j - 1])
    return ys[j - 1] + t * (ys[j] - ys[j - 1])


def _residuals(phi, lr, sig, theta, x, B, xs, cls, cds, want_high=True):
    """Both branch residuals at φ, as the vectorised code computes them:
    (R_low, valid_low, R_high or None, valid_high, scale_low, scale_high, K >= 8F/3)."""
    alpha = math.degrees(phi) - theta
    cl = _interp(alpha, xs, cls)
    cd = _interp(alpha, xs, cds)
    s, c = math.sin(phi), math.cos(phi)
    f = B / 2 * (1 - x) / (x * abs(s))
    F = 2 / math.pi * math.acos(math.exp(-f))
    q = sig / (4 * F * s)
    second = (c - q * cl * s) / lr
    k = q * cl * c / s
    first_low = s + q * cl * c
    a_low = k / (1 + k)
    K = sig * (cl * c + cd * s) / (s * s)
    r_high, v_high, first_high = None, False, 0.0
    if want_high:
        A = 50 / 9 - 4 * F - K
        Bq = 4 * F - 40 / 9 + 2 * K
        C = 8 / 9 - K
        disc = Bq * Bq - 4 * A * C
        if disc >= 0:
            den = -Bq - math.sqrt(disc)
            a_h = 2 * C / den if den != 0 else math.inf
            if a_h < 1.0:
                first_high = s / (1 - a_h)
                r_high, v_high = first_high - second, a_h >= 0.4
    return (first_low - second, a_low <= 0.4, r_high, v_high,
            abs(first_low) + abs(second), abs(first_high) + abs(second), K >= 8 / 3 * F)


def _branch(phi, mode, *args):
    r = _residuals(phi, *args, want_high=(mode == 1))
    return (r[0], r[4], r[1]) if mode == 2 else (r[2], r[5], r[3])


def _illinois(f, lo, hi, flo, fhi, n_iter=60):
    side = 0
    x = 0.5 * (lo + hi)
    for _ in range(n_iter):
        x = hi - fhi * (hi - lo) / (fhi - flo) if fhi != flo else 0.5 * (lo + hi)
        w = hi - lo
        if not (lo + 1e-3 * w < x < hi - 1e-3 * w):
            x = 0.5 * (lo + hi)
        fx = f(x)
        if (fx > 0) == (flo > 0) and fx != 0:
            if side == 1:
                fhi *= 0.5
            lo, flo, side = x, fx, 1
        else:
            if side == -1:
                flo *= 0.5
            hi, fhi, side = x, fx, -1
        if abs(fx) <= 1e-13 or hi - lo <= 4e-16 * max(1.0, abs(x)):
            break
    return x


def _solve_element(lr, sig, theta, x, B, xs, cls, cds, grid):
    args = (lr, sig, theta, x, B, xs, cls, cds)
    # one pass for the momentum branch; the high-thrust root only where it can be valid
    # (K >= 8F/3) and at the neighbours, as in the vectorised code
    table = [_residuals(p, *args, want_high=False) for p in grid]
    need = [t[6] for t in table]
    for i in range(len(grid)):
        if need[i] or (i > 0 and need[i - 1]) or (i + 1 < len(grid) and need[i + 1]):
            table[i] = _residuals(grid[i], *args)
    best = None
    for mode, ri, vi in ((2, 0, 1), (1, 2, 3)):
        tried = 0
        for i in range(len(grid) - 2, -1, -1):       # largest phi first
            r0, r1 = table[i][ri], table[i + 1][ri]
            if r0 is None or r1 is None or ((r0 > 0) == (r1 > 0) and r0 != 0 and r1 != 0):
                continue
            if not (table[i][vi] or table[i + 1][vi]):
                continue
            tried += 1
            root = _illinois(lambda p: _branch(p, mode, *args)[0] or 0.0,
                             grid[i], grid[i + 1], r0, r1)
            R, scale, valid = _branch(root, mode, *args)
            if R is not None and abs(R) <= 1e-9 * max(scale, 1.0) and valid:
                if best is None or root > best:
                    best = root
                break
            if tried == 4:
                break
    return best


def scalar_cp(rotor, tsr, pitch):
    foil = rotor.airfoils.foil(0)
    xs, cls, cds = list(foil.alpha_deg), list(foil._cl), list(foil._cd)
    grid = list(_phi_grid()[0])
    out = []
    for lam in tsr:
        total = 0.0
        for i in range(rotor.n_elements):
            x = rotor.r_over_R[i]
            lr = lam * x
            sig = rotor.solidity[i]
            theta = rotor.twist_deg[i] + pitch
            phi = _solve_element(lr, sig, theta, x, rotor.blades, xs, cls, cds, grid)
            alpha = math.degrees(phi) - theta
            cl, cd = _interp(alpha, xs, cls), _interp(alpha, xs, cds)
            s, c = math.sin(phi), math.cos(phi)
            F = 2 / math.pi * math.acos(math.exp(-rotor.blades / 2 * (1 - x) / (x * s)))
            dlr = lam * rotor.dr[i] / rotor.radius
            k = sig * cl * c / (4 * F * s * s)
            if k / (1 + k) <= 0.4:      # momentum state: the (3.134) term
                total += 8 / lam**2 * dlr * F * s * s * (c - lr * s) * (s + lr * c) * \
                    (1 - cd / cl * c / s) * lr * lr
            else:                       # high-thrust state: the element's torque
                a_h = 1 - s / (_branch(phi, 1, lr, sig, theta, x, rotor.blades, xs, cls,
                                       cds)[0] + (c - sig * cl / (4 * F * c) * c) / lr)
                kp = sig * cl / (4 * F * c)
                ap = kp / (1 - kp)
                w2 = (1 - a_h) ** 2 + ((1 + ap) * lr) ** 2
                total += rotor.blades * lam / (math.pi * rotor.radius**3) * w2 * \
                    rotor.chord[i] * (cl * s - cd * c) * rotor.r[i] * rotor.dr[i]
        out.append(total)
    return np.array(out)


def run(n_tsr=141, scalar_stride=1, repeats=7, scalar_repeats=3):
    """Time ``rotor.cp`` for the 20-element rotor at ``n_tsr`` tip speed ratios against the
    scalar loop (on every ``scalar_stride``-th tip speed ratio, to keep tests short).

    Returns
    -------
    dict
        ``name``, ``ratio`` (scalar time per element-operating point over vectorised time per
        element-operating point, best of repeated runs, as timeit does), ``ratio_of_medians``,
        ``required_ratio``, best and median times
        per element-operating point [µs], the largest |ΔC_P| between the two, and the
        problem size.
    """
    d = example_design()
    rotor = d.rotor
    tsr = np.round(np.linspace(1.0, 15.0, n_tsr), 10)
    vec_times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        cp_vec = rotor.cp(tsr, d.pitch_deg)
        vec_times.append(time.perf_counter() - t0)
    sub = tsr[::scalar_stride]
    sc_times = []
    for _ in range(scalar_repeats):
        t0 = time.perf_counter()
        cp_sc = scalar_cp(rotor, sub, d.pitch_deg)
        sc_times.append(time.perf_counter() - t0)
    n_vec = tsr.size * rotor.n_elements
    n_sc = sub.size * rotor.n_elements
    per_vec = min(vec_times) / n_vec
    per_sc = min(sc_times) / n_sc
    med_vec = statistics.median(vec_times) / n_vec
    med_sc = statistics.median(sc_times) / n_sc
    return {"name": "bem_rotor_cp_20_elements",
            "ratio": per_sc / per_vec,
            "ratio_of_medians": med_sc / med_vec,
            "required_ratio": REQUIRED_RATIO,
            "vectorised_us_per_element_point": per_vec * 1e6,
            "scalar_us_per_element_point": per_sc * 1e6,
            "vectorised_median_us_per_element_point": med_vec * 1e6,
            "scalar_median_us_per_element_point": med_sc * 1e6,
            "max_abs_cp_difference": float(np.max(np.abs(cp_vec[::scalar_stride] - cp_sc))),
            "n_tsr": int(tsr.size), "n_elements": int(rotor.n_elements)}


if __name__ == "__main__":
    print(run())
