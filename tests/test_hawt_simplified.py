"""Section 3.11: the simplified method, (3.139)-(3.144), derived and checked against Method 1."""
import numpy as np
import pytest
import sympy as sp

import wecode
from wecode.derivations import simplified_method

FOIL = wecode.hawt.naca4415_wf1_airfoil()


@pytest.mark.equation("3.140", "3.141", "3.142", "3.143", "3.144")
def test_derived_coefficients_equal_the_printed_ones():
    # sympy derives q1, q2, q3 from (3.117), (3.119), (3.137) and small alpha; the registered
    # functions (3.140)-(3.142) with (3.143)-(3.144) must give the same numbers.
    d = simplified_method()
    s = d.symbols
    args = (s["theta_p"], s["lambda_r"], s["sigma"], s["F"], s["C_l0"], s["C_lalpha"])
    q = [sp.lambdify(args, e) for e in (d.q1, d.q2, d.q3)]
    rng = np.random.default_rng(7)
    tp = rng.uniform(-0.1, 0.5, 40)
    lr, sig = rng.uniform(0.5, 10, 40), rng.uniform(0.01, 0.3, 40)
    F, cl0, cla = rng.uniform(0.3, 1.0, 40), rng.uniform(-0.2, 0.6, 40), rng.uniform(4, 7, 40)
    d1 = wecode.hawt.small_angle_d1(tp, lr)
    d2 = wecode.hawt.small_angle_d2(tp, lr)
    np.testing.assert_allclose(d1, sp.lambdify(args, d.d1)(tp, lr, sig, F, cl0, cla))
    np.testing.assert_allclose(d2, sp.lambdify(args, d.d2)(tp, lr, sig, F, cl0, cla))
    np.testing.assert_allclose(wecode.hawt.simplified_q1(cl0, d1, d2, tp, sig, F),
                               q[0](tp, lr, sig, F, cl0, cla), rtol=1e-11)
    np.testing.assert_allclose(wecode.hawt.simplified_q2(cl0, cla, d1, d2, tp, sig, F),
                               q[1](tp, lr, sig, F, cl0, cla), rtol=1e-11)
    np.testing.assert_allclose(wecode.hawt.simplified_q3(cla, d1, d2, tp, sig, F),
                               q[2](tp, lr, sig, F, cl0, cla), rtol=1e-11)
    # the derivation leaves a quadratic, so (3.139) is its closed-form root
    assert sp.Poly(d.quadratic, s["alpha"]).degree() == 2
    assert len(d.roots) == 2


@pytest.mark.equation("3.139")
def test_closed_form_alpha_solves_the_quadratic_and_right_root_has_a_below_half():
    lr, sig, tp, F = 4.9, 0.034, np.radians(2.0), 1.0
    d1, d2 = wecode.hawt.small_angle_d1(tp, lr), wecode.hawt.small_angle_d2(tp, lr)
    q1 = wecode.hawt.simplified_q1(FOIL.cl0, d1, d2, tp, sig, F)
    q2 = wecode.hawt.simplified_q2(FOIL.cl0, FOIL.cl_alpha_per_rad, d1, d2, tp, sig, F)
    q3 = wecode.hawt.simplified_q3(FOIL.cl_alpha_per_rad, d1, d2, tp, sig, F)
    left, right = wecode.hawt.simplified_angle_of_attack(q1, q2, q3, root="both")
    for al in (left, right):
        assert q3 * al**2 + q2 * al + q1 == pytest.approx(0.0, abs=1e-12)
    a = [wecode.hawt.axial_induction(al + tp, sig, FOIL.cl(np.degrees(al)), F) for al in (left, right)]
    assert a[1] < 0.5 < a[0]
    assert wecode.hawt.simplified_angle_of_attack(q1, q2, q3) == right


def test_simplified_agrees_with_method1_on_unstalled_elements():
    # The book: "very close to those of the more detailed method for many operating
    # conditions".  Measured: within 0.06 deg in alpha and 0.002 in a at lambda = 7 (alpha
    # about 6 deg), within 0.9 deg at lambda = 4 (alpha up to 18 deg, where the small-angle
    # approximation degrades), on elements where Method 1 applies (a < 0.4).
    R = 5.0
    r = wecode.hawt.element_midpoints(R, 10, 0.5)
    dp = FOIL.design_point()
    blade = wecode.hawt.optimum_blade(7.0, blades=3, radius=R, r=r,
                                      cl_design=dp.cl, alpha_design_deg=dp.alpha_deg)
    rotor = wecode.hawt.Rotor(R, 3, r, blade.chord, blade.twist_deg, FOIL, hub_radius=0.5)
    tip = blade.pitch_deg
    for lam, tol_alpha, tol_a in ((7.0, 0.06, 0.002), (4.0, 0.9, 0.006)):
        for tl in (False, True):
            m1 = rotor.solve(lam, tip, method=1, tip_loss=tl)
            sm = rotor.solve(lam, tip, method="simplified", tip_loss=tl)
            ok = m1.element_method == 1
            assert ok.sum() >= 8 and sm.converged[ok].all()
            assert np.abs(sm.alpha_deg - m1.alpha_deg)[ok].max() < tol_alpha
            assert np.abs(sm.a - m1.a)[ok].max() < tol_a
    # the element function directly, with tip loss iterated
    res = wecode.hawt.simplified_element(FOIL, m1.local_tsr, m1.solidity,
                                         rotor.twist_deg + tip, 3, rotor.r_over_R)
    np.testing.assert_allclose(res["alpha_deg"], sm.alpha_deg)


def test_simplified_flags_elements_without_a_real_root():
    res = wecode.hawt.simplified_element(FOIL, 6.0, 0.1, -2.0, tip_loss=False)   # overloaded
    assert not res["converged"] and np.isfinite(res["alpha_deg"])
    with pytest.raises(ValueError, match="LinearAirfoil"):
        wecode.hawt.simplified_element(wecode.hawt.s809_airfoil(), 6.0, 0.05, 0.0, tip_loss=False)


# ----------------------------------------------------------------- within its validity (issue 27)
from hypothesis import HealthCheck, given, settings, strategies as st  # noqa: E402

from wecode.constants import BETZ_LIMIT  # noqa: E402
from wecode.hawt.simplified import SIMPLIFIED_BOUNDS  # noqa: E402

ISSUE_FOIL = wecode.LinearAirfoil(0.368, 0.0942, 0.00994, 0.000259, 0.0001055)


def _issue_rotor():
    r = np.linspace(0.75, 4.75, 9)
    return wecode.hawt.Rotor(5.0, 3, r, 0.3, 10 * (1 - r / 5), ISSUE_FOIL)


def test_simplified_flags_the_issue_case_outside_its_bounds():
    # issue 27: C_P = 19.79 reported as converged, α up to 71°, a′ up to 75
    rotor = _issue_rotor()
    sm = rotor.solve(3.0, -9.0, method="simplified")
    assert np.isnan(sm.cp) and np.isnan(sm.cp_3_134)
    kept = sm.converged & (sm.element_method == 1)
    assert (~sm.converged).sum() >= 7
    b = SIMPLIFIED_BOUNDS
    assert np.all(np.abs(sm.alpha_deg[kept]) <= b["alpha_deg"])
    # the flagged elements are the ones outside: the same state by Method 1's equations
    m1 = rotor.solve(3.0, -9.0, method="method1")
    out = ~sm.converged & (m1.element_method == 1)
    assert np.all((np.abs(m1.alpha_deg[out]) > 0.9 * b["alpha_deg"])
                  | (np.abs(m1.a_prime[out]) > 0.9 * b["a_prime"]))
    # the bracketed solver still answers (0.364): the flag is the simplified method's
    assert rotor.solve(3.0, -9.0).cp == pytest.approx(0.364, abs=1e-3)


def test_simplified_bounds_at_their_edges():
    from wecode.hawt.simplified import simplified_outside_bounds as out
    b = SIMPLIFIED_BOUNDS
    A, P = b["alpha_deg"], b["a_prime"]
    assert not out(A, 0.1, 30.0) and out(A * (1 + 1e-9), 0.1, 30.0)
    assert not out(-A, 0.1, 30.0) and out(-A * (1 + 1e-9), 0.1, 30.0)
    assert not out(5.0, P, 30.0) and out(5.0, P * (1 + 1e-9), 30.0)
    assert out(5.0, 0.1, 0.0) and not out(5.0, 0.1, 1e-9)
    assert out(5.0, 0.1, 90.0) and not out(5.0, 0.1, 90.0 - 1e-9)
    assert out(np.nan, 0.1, 30.0)


def test_betz_backstop_flags_a_point_the_bounds_would_let_through(monkeypatch):
    # without the bounds the issue's case is 19.79; the backstop still flags it
    import wecode.hawt.simplified as simp
    monkeypatch.setitem(simp.SIMPLIFIED_BOUNDS, "alpha_deg", 1e9)
    monkeypatch.setitem(simp.SIMPLIFIED_BOUNDS, "a_prime", 1e9)
    monkeypatch.setitem(simp.SIMPLIFIED_BOUNDS, "phi_deg", (-1e9, 1e9))
    sm = _issue_rotor().solve(3.0, -9.0, method="simplified")
    own = sm.element_method == 1
    assert np.isnan(sm.cp) and own.sum() >= 7 and not sm.converged[own].any()
    # its elements pass the bounds now, so only the backstop can have flagged them
    monkeypatch.undo()
    assert _issue_rotor().solve(3.0, -9.0, method="simplified").converged.sum() == 1


@st.composite
def linear_rotors(draw):
    cd0, cd2 = draw(st.floats(0.002, 0.02)), draw(st.floats(1e-5, 3e-4))
    cd1 = draw(st.floats(-0.9, 0.9)) * 2.0 * np.sqrt(cd0 * cd2)    # drag > 0 at every α
    foil = wecode.LinearAirfoil(draw(st.floats(-0.2, 0.6)), draw(st.floats(0.05, 0.12)),
                                cd0, cd1, cd2)
    R = draw(st.floats(1.0, 60.0))
    n = draw(st.integers(3, 12))
    hub = draw(st.floats(0.02, 0.25)) * R
    r = np.linspace(hub + (R - hub) / (2 * n), R - (R - hub) / (2 * n), n)
    chord = draw(st.floats(0.02, 0.15)) * R * (1 - draw(st.floats(0.0, 0.7)) * r / R)
    twist = draw(st.floats(-5.0, 25.0)) * (1 - r / R)
    return wecode.hawt.Rotor(R, draw(st.integers(1, 4)), r, chord, twist, foil, hub_radius=hub)


@settings(max_examples=25, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow])
@given(rotor=linear_rotors(), tsr=st.lists(st.floats(0.5, 20.0), min_size=4, max_size=4),
       pitch=st.floats(-10.0, 30.0), tip_loss=st.booleans())
def test_random_linear_airfoils_no_converged_simplified_point_above_betz(rotor, tsr, pitch,
                                                                         tip_loss):
    sm = rotor.solve(np.array(tsr), pitch, method="simplified", tip_loss=tip_loss)
    ok = sm.unconverged_elements == 0
    assert np.all(sm.cp[ok] <= BETZ_LIMIT) and np.all(sm.cp_3_134[ok] <= BETZ_LIMIT)
    assert np.all(np.isnan(sm.cp[~ok]))
    # every element it keeps is within its bounds, with a consistent velocity triangle
    kept = sm.converged & (sm.element_method == 1)
    b = SIMPLIFIED_BOUNDS
    assert np.all(np.abs(sm.alpha_deg[kept]) <= b["alpha_deg"])
    assert np.all(np.abs(sm.a_prime[kept]) <= b["a_prime"])
    assert np.all((sm.phi_deg[kept] > 0) & (sm.phi_deg[kept] < 90))
    phi = np.radians(sm.phi_deg[sm.converged])
    assert np.all(np.sin(phi) * (1 - sm.a[sm.converged]) > 0)
    # flagged elements have NaN fields
    assert np.isnan(sm.a[~sm.converged]).all()
