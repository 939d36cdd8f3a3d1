"""Answers at the edges of the BEM solver (issue 27): root pairs on the high-thrust branch,
the propeller-brake state, Method 2's default, and the physics slips no test caught.

The propeller-brake check solves a designed rotor over a λ-pitch sweep and compares it,
element by element, with an independent residual written here (Ning 2014, as CCBlade's
``inductionFactors``), scanned on a fine φ grid and refined by bisection: no wecode code is
used for the roots.
"""
import numpy as np
import pytest

import wecode

H = wecode.hawt


# ----------------------------------------------------------------- an independent residual
def _ning_residual(phi, lr, sig, x, theta, foil, blades, drag=True):
    """R(φ) of Ning (2014) with Prandtl's tip loss, and (a, a′); with drag in the induction
    (CCBlade) or, ``drag=False``, without it in (3.131) and (3.133) (the book, wecode's
    default), where the high-thrust branch still takes the book's C_T,r (3.130) with drag.

    φ > 0: a = k/(1 + k) for k ≤ 2/3, else Buhl's relation with F (its root
    (g1 − √g2)/g3); φ < 0 (propeller brake): a = k/(k − 1) where k > 1 (no state else).
    """
    s, c = np.sin(phi), np.cos(phi)
    alpha = np.degrees(phi) - theta
    cl, cd = foil.cl(alpha), foil.cd(alpha)
    cn, ct = (cl * c + cd * s, cl * s - cd * c) if drag else (cl * c, cl * s)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        f = 0.5 * blades * (1.0 - x) / (x * np.abs(s))
        F = 2.0 / np.pi * np.arccos(np.exp(-f))
        k = sig * cn / (4.0 * F * s * s)
        kh = sig * (cl * c + cd * s) / (4.0 * F * s * s)       # C_T,r of (3.130) over 4F(1-a)²
        kp = sig * ct / (4.0 * F * s * c)
        g1 = 2.0 * F * kh - (10.0 / 9.0 - F)
        g2 = np.maximum(2.0 * F * kh - F * (4.0 / 3.0 - F), 0.0)
        g3 = 2.0 * F * kh - (25.0 / 9.0 - 2.0 * F)
        a_wind = np.where(k <= 2.0 / 3.0, k / (1.0 + k), (g1 - np.sqrt(g2)) / g3)
        a_brake = np.where(k > 1.0, k / (k - 1.0), np.nan)
        a = np.where(phi > 0, a_wind, a_brake)
        ap = kp / (1.0 - kp)
        R = s / (1.0 - a) - c * (1.0 - kp) / lr
    return R, a, ap


def _independent_roots(lr, sig, x, theta, foil, blades, drag=True):
    """All consistent roots of the independent residual, per element-point (rows):
    (largest windmill root, brake root nearest 0, any root at all), NaN where none."""
    grids = (np.linspace(1e-6, 0.5 * np.pi, 1200),              # windmill (0, 90°]
             -np.linspace(1e-6, 0.25 * np.pi, 300),               # brake (−45°, 0), from 0 down
             np.linspace(0.5 * np.pi + 1e-4, np.pi - 1e-3, 100))  # (90°, 180°)
    col = (lambda v: np.asarray(v, float)[:, None])
    args = (col(lr), col(sig), col(x), col(theta))
    found = []
    for g in grids:
        rows, cells = [], []
        for i in range(0, len(lr), 256):                 # blocks of rows: bounded memory
            R, _, _ = _ning_residual(g[None, :], *(v[i:i + 256] for v in args), foil, blades,
                                     drag)
            r_, c_ = np.nonzero(np.sign(R[:, :-1]) * np.sign(R[:, 1:]) < 0)
            rows.append(r_ + i)
            cells.append(c_)
        rows, cells = np.concatenate(rows), np.concatenate(cells)
        best = np.full(len(lr), np.nan)
        R = _ning_residual(g[cells], *(v[rows, 0] for v in args), foil, blades, drag)[0]
        lo, hi = g[cells], g[cells + 1]
        flo = R
        sub = [v[rows, 0] for v in args]
        for _ in range(60):                                          # bisection
            mid = 0.5 * (lo + hi)
            fm, _, _ = _ning_residual(mid, *sub, foil, blades, drag)
            left = np.sign(fm) == np.sign(flo)
            lo, flo, hi = np.where(left, mid, lo), np.where(left, fm, flo), np.where(left, hi, mid)
        root = 0.5 * (lo + hi)
        Rr, a, ap = _ning_residual(root, *sub, foil, blades, drag)
        ok = ((np.abs(Rr) < 1e-8) & (np.sin(root) * (1 - a) > 0)
              & (np.cos(root) * (1 + ap) > 0))
        # the largest windmill φ; the brake root nearest 0 (its grid runs downward)
        order = np.argsort(root[ok])
        r_ok, x_ok = rows[ok][order], root[ok][order]
        if g[1] > g[0]:
            best[r_ok] = x_ok                         # ascending: the last write is the largest
        else:
            best[r_ok[::-1]] = x_ok[::-1]             # the last write is the largest (nearest 0)
        found.append(best)
    return found


def _stalling_polar():
    """A tabulated polar over −20…30° that stalls at 12° (linear lift below it)."""
    al = np.arange(-20.0, 30.01, 1.0)
    cl = np.where(al <= 12, 0.25 + 0.1 * al, np.maximum(1.45 - 0.06 * (al - 12), 0.95))
    cl = np.where(al < -10, -0.75 + 0.02 * (al + 10), cl)
    cd = 0.008 + 0.0002 * al**2 + np.where(np.abs(al) > 12, 0.02 * (np.abs(al) - 12), 0.0)
    return H.Airfoil(al, cl, cd)


@pytest.fixture(scope="module")
def brake_sweep():
    foil = _stalling_polar()
    d = H.design_rotor(7.0, 3, 5.0, foil, n_elements=20, hub_radius=0.5)   # (3.111)-(3.112)
    lam, pitch = np.meshgrid(np.linspace(0.5, 20.0, 14), [-10.0, -5.0, -2.0, 0.0, 10.0, 30.0])
    lam, pitch = lam.ravel(), pitch.ravel()
    solve = d.rotor.solve(lam, pitch, propeller_brake="solve")
    flag = d.rotor.solve(lam, pitch)
    rot = d.rotor
    n = rot.n_elements
    lr = (lam[:, None] * rot.r_over_R[None, :]).ravel()
    theta = (rot.twist_deg[None, :] + pitch[:, None]).ravel()
    sig = np.tile(rot.solidity, lam.size)
    x = np.tile(rot.r_over_R, lam.size)
    wind, brake, upper = (v.reshape(-1, n) for v in
                          _independent_roots(lr, sig, x, theta, foil, rot.blades, False))
    return dict(solve=solve, flag=flag, wind=wind, brake=brake, upper=upper, lam=lam,
                pitch=pitch)


def test_propeller_brake_solve_leaves_no_hole_where_an_element_has_a_root(brake_sweep):
    s, f = brake_sweep["solve"], brake_sweep["flag"]
    wind, brake, upper = brake_sweep["wind"], brake_sweep["brake"], brake_sweep["upper"]
    has_root = np.isfinite(wind) | np.isfinite(brake) | np.isfinite(upper)
    # every element has a consistent root of the independent residual, but for one or two
    # at the switch to the high-thrust branch (a ≈ 0.4): the book's C_T,r (3.130) carries
    # drag that the momentum relation (3.131) leaves out, so this one-valued residual jumps
    # there; wecode solves that element on the high-thrust branch
    gap = ~has_root
    assert gap.sum() <= 2
    assert np.all(np.abs(s.a[gap] - 0.4) < 0.01) and s.high_induction[gap].all()
    # "solve": every element converged, every C_P finite (no hole in the table)
    assert s.converged.all() and np.isfinite(s.cp).all() and np.isfinite(s.ct).all()
    for v in (s.a, s.a_prime, s.phi_deg, s.cl, s.cd, s.F):
        assert np.isfinite(v).all()
    # the brake elements are the ones without a windmill root, and they are brake states
    np.testing.assert_array_equal(s.propeller_brake, ~np.isfinite(wind) & np.isfinite(brake))
    assert s.propeller_brake.sum() > 50
    pb = s.propeller_brake
    assert np.all(s.phi_deg[pb] < 0) and np.all(s.a[pb] > 1)
    # the same root as the independent residual: windmill largest φ, brake nearest 0
    w = ~pb & has_root
    assert w.sum() > 0.8 * w.size
    np.testing.assert_allclose(np.radians(s.phi_deg[w]), wind[w], rtol=0, atol=1e-7)
    np.testing.assert_allclose(np.radians(s.phi_deg[pb]), brake[pb], rtol=0, atol=1e-7)
    # CCBlade's brake momentum: blade element thrust (drag-free, as the induction here)
    # σ′(1 − a)² C_l cos φ / sin²φ = 4Fa(a − 1)
    phi = np.radians(s.phi_deg)
    ct_be = s.solidity * (1 - s.a) ** 2 * s.cl * np.cos(phi) / np.sin(phi) ** 2
    np.testing.assert_allclose(ct_be[pb], (4 * s.F * s.a * (s.a - 1))[pb], rtol=1e-8)
    # "flag": the same elements flagged, everything else identical
    np.testing.assert_array_equal(f.propeller_brake, pb)
    assert not f.converged[pb].any() and np.isnan(f.a[pb]).all()
    assert np.all(np.isnan(f.cp[pb.any(axis=1)]))
    ok = ~pb.any(axis=1)
    np.testing.assert_array_equal(f.cp[ok], s.cp[ok])


def test_propeller_brake_points_at_small_pitch_and_high_tsr_come_back(brake_sweep):
    # the lost points: pitch −2° and 0° at high λ, a well above 1
    s, f = brake_sweep["solve"], brake_sweep["flag"]
    lam, pitch = brake_sweep["lam"], brake_sweep["pitch"]
    sel = np.isin(pitch, (-2.0, 0.0)) & f.propeller_brake.any(axis=1)
    assert sel.sum() >= 5 and lam[sel].min() > 10
    assert np.isnan(f.cp[sel]).all() and np.isfinite(s.cp[sel]).all()
    a = s.a[sel][s.propeller_brake[sel]]
    assert a.min() > 1.0
    phi = np.radians(s.phi_deg[sel])
    assert np.all(np.sin(phi) * (1 - s.a[sel]) > 0)
    assert np.all(np.cos(phi) * (1 + s.a_prime[sel]) > 0)


def test_propeller_brake_option_is_checked_and_reaches_every_output():
    d = H.design_rotor(7.0, 3, 5.0, _stalling_polar(), n_elements=20, hub_radius=0.5)
    with pytest.raises(ValueError, match="propeller_brake"):
        d.rotor.solve(16.0, -5.0, propeller_brake="yes")
    with pytest.raises(ValueError, match="propeller_brake"):
        d.rotor.cp(16.0, -5.0, propeller_brake=True)
    sol = d.rotor.solve(16.0, -5.0, propeller_brake="solve")
    assert sol.propeller_brake.any() and np.isfinite(sol.cp)
    assert d.rotor.cp(16.0, -5.0, propeller_brake="solve") == pytest.approx(sol.cp, rel=1e-12)
    with pytest.warns(RuntimeWarning, match="did not converge"):
        assert np.isnan(d.rotor.cp(16.0, -5.0))
    u = 8.0
    op = d.rotor.operating_point(u, 16.0 * u / 5.0 * 30 / np.pi, -5.0, propeller_brake="solve")
    assert op.cp == pytest.approx(sol.cp, rel=1e-9)


# ----------------------------------------------------------------- a pair on the high branch
@pytest.mark.parametrize("model, phi_deg, a", [("buhl", 8.1543, 0.5535),
                                              ("book", 8.1569, 0.5534)])
def test_hidden_pair_on_the_high_thrust_branch_is_found(model, phi_deg, a):
    # issue 27: two roots of the high-thrust branch inside one grid cell (8.08° and 8.15°);
    # the solver returned the next root down (φ = 2.26°, a = 0.875).  The documented root is
    # the largest φ (least induction), the upper root of the pair.
    rot = H.Rotor(59.6, 5, [13.4], [2.867], [-1.07], H.s809_airfoil(), hub_radius=6.4)
    sol = rot.solve(13.486, -9.905, high_induction_model=model)
    assert sol.converged[0] and sol.high_induction[0]
    assert sol.phi_deg[0] == pytest.approx(phi_deg, abs=2e-4)
    assert sol.a[0] == pytest.approx(a, abs=2e-4)
    for method in ("method1", "fixed_point"):
        other = rot.solve(13.486, -9.905, method=method, high_induction_model=model)
        assert other.converged[0]
        assert other.phi_deg[0] == pytest.approx(sol.phi_deg[0], abs=1e-7)
    if model == "buhl":
        # the independent residual: a sign change on each side of the pair's middle, the
        # upper root equal to the solver's, and no root above it
        lr = 13.486 * 13.4 / 59.6
        args = (lr, rot.solidity[0], rot.r_over_R[0], -1.07 - 9.905, H.s809_airfoil(), 5)
        phi = np.radians(np.linspace(7.9, 90.0, 200001))
        R, _, _ = _ning_residual(phi, *args, drag=False)
        ch = np.flatnonzero(np.sign(R[1:]) != np.sign(R[:-1]))
        assert np.degrees(phi[ch]) == pytest.approx([8.08, 8.154], abs=0.01)
        assert np.degrees(phi[ch[-1]]) == pytest.approx(sol.phi_deg[0], abs=1e-3)


# ----------------------------------------------------------------- Method 2's default
@pytest.fixture(scope="module")
def design_3_10():
    d = H.design_rotor(7.0, 3, 5.0, H.s809_airfoil(), n_elements=20, hub_radius=0.5)
    return d.rotor, d.pitch_deg


def test_fixed_point_default_converges_on_the_3_10_example(design_3_10):
    rotor, pitch = design_3_10
    ref = rotor.solve(7.0, pitch)
    fp = rotor.solve(7.0, pitch, method="fixed_point")
    assert fp.converged.all()
    assert fp.cp == pytest.approx(ref.cp, rel=1e-9)
    assert round(fp.cp, 6) == 0.459674
    # the book's plain iteration does not settle at the two tip elements; relaxed it does
    plain = rotor.solve(7.0, pitch, method="fixed_point", relaxation=1.0)
    np.testing.assert_array_equal(np.flatnonzero(~plain.converged), [18, 19])
    assert np.isnan(plain.cp)
    for w in (0.7, 0.5, 0.3):
        assert rotor.solve(7.0, pitch, method="fixed_point", relaxation=w).cp == \
            pytest.approx(ref.cp, rel=1e-9)


def test_fixed_point_convergence_is_its_own_update(design_3_10):
    # converged means the iteration's own update is below 1e-10: then the element satisfies
    # the Method 2 equations to that level, whatever the relaxation (measured here by the
    # public element relations, not by comparison with the bracketed solver)
    rotor, pitch = design_3_10
    for kw in (dict(), dict(relaxation=0.3)):
        fp = rotor.solve(np.array([4.0, 7.0, 10.0]), pitch, method="fixed_point", **kw)
        c = fp.converged & ~fp.high_induction
        phi = np.radians(fp.phi_deg)
        a = H.axial_induction(phi[c], fp.solidity[c], fp.cl[c], fp.F[c])              # (3.131)
        ap = H.angular_induction(phi[c], fp.solidity[c], fp.cl[c], fp.F[c])           # (3.133)
        assert c.sum() > 40
        np.testing.assert_allclose(a, fp.a[c], rtol=0, atol=1e-9)
        np.testing.assert_allclose(ap, fp.a_prime[c], rtol=0, atol=1e-9)


def test_fixed_point_start_guard_keeps_cp_at_tsr_6(design_3_10):
    # (3.126) gives a′₁ = 20.8 near a₁ = 1/4: without the start guard (a′₁ in (−1, 1]) the
    # iteration is thrown to the spurious root and C_P at λ = 6 is NaN (issue 27 mutant)
    rotor, pitch = design_3_10
    ref = rotor.solve(6.0, pitch)
    for kw in (dict(), dict(relaxation=1.0)):
        fp = rotor.solve(6.0, pitch, method="fixed_point", **kw)
        assert fp.converged.all()
        assert fp.cp == pytest.approx(ref.cp, rel=1e-9)


# ----------------------------------------------------------------- Table 3.4
@pytest.mark.parametrize("tsr, blades", [(3.6, (3, 4)), (4.0, (3, 4)), (4.0001, (1, 3)),
                                         (4.3, (1, 3)), (4.49, (1, 3)), (4.5, (1, 3)),
                                         (7.0, (1, 3)), (3.49, (3, 6))])
def test_suggested_blade_number_follows_table_3_4_rows(tsr, blades):
    # Table 3.4: rows λ = 1, 2, 3, 4 and "> 4": every λ above 4 is the last row; below it
    # the nearest tabulated λ
    assert H.suggested_blade_number(tsr) == blades


def test_fixed_point_restart_ladder_settles_what_plain_and_adaptive_miss():
    # a random rotor of the fuzz (WF-1 line, B = 4, R = 54.4 m): element 4 at λ 13.84, pitch
    # 28.9° is settled neither by the plain iteration nor by the adaptive stage alone, but by
    # a restart with a fixed ω of the ladder; it then is the bracketed root
    R, hub, n = 54.425504679214605, 2.2799917725389127, 15
    dr = (R - hub) / n
    r = np.linspace(hub + dr / 2, R - dr / 2, n)
    chord = 3.835915695642783 - (3.835915695642783 - 1.3274470986749776) * (r - r[0]) / (
        r[-1] - r[0])
    twist = 6.265317670002105 - (6.265317670002105 - 0.2160454368966246) * (r - r[0]) / (
        r[-1] - r[0])
    rot = H.Rotor(R, 4, r, chord, twist, H.naca4415_wf1_airfoil(), hub_radius=hub)
    lam, pitch = 13.835141833560389, 28.93001823770706
    ref = rot.solve(lam, pitch)
    fp = rot.solve(lam, pitch, method="fixed_point")
    plain = rot.solve(lam, pitch, method="fixed_point", relaxation=1.0)
    assert not plain.converged[4] and fp.converged[4]
    assert fp.phi_deg[4] == pytest.approx(ref.phi_deg[4], abs=1e-8)
