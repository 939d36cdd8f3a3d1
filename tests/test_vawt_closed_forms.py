"""Section 3.14.2.1: the closed forms (3.165)-(3.174), their sympy derivations, and where they
hold against the numerical single stream tube."""
import warnings

import numpy as np
import pytest
import sympy as sp
from scipy import integrate, optimize

import wecode
from wecode import vawt
from wecode.derivations import vawt_induction_derivation, vawt_power_derivation
from wecode.vawt.errata import ERRATA

CLA = 2 * np.pi
LINEAR = vawt.SymmetricLinearAirfoil(CLA, 0.0)


@pytest.mark.equation("3.165", "3.171")
def test_linear_airfoil_and_its_linearisation():
    # a table of a symmetric airfoil with slope 5.7/rad and drag 0.012 below 10°
    alpha = np.linspace(-10, 10, 21)
    table = wecode.Airfoil(alpha, 5.7 * np.radians(alpha), np.full(alpha.shape, 0.012))
    cla, cd0 = vawt.linearize_airfoil(table)
    assert cla == pytest.approx(5.7, rel=1e-12) and cd0 == pytest.approx(0.012, rel=1e-12)
    test_alpha = np.radians([-7.0, -1.0, 0.0, 3.5, 9.0])
    np.testing.assert_allclose(vawt.symmetric_lift_coefficient(test_alpha, cla),
                               table.cl(np.degrees(test_alpha)), rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(vawt.constant_drag_coefficient(test_alpha, cd0),
                               table.cd(np.degrees(test_alpha)), rtol=1e-12)
    # (3.165) and (3.171) are the HAWT fit (3.137)-(3.138), in degrees, with C_l,0 = 0 and
    # C_d,alpha1 = C_d,alpha2 = 0: an independent implementation
    deg = np.degrees(test_alpha)
    np.testing.assert_allclose(vawt.symmetric_lift_coefficient(test_alpha, 5.7),
                               wecode.airfoils.linear_lift_coefficient(deg, 0.0, 5.7 * np.pi / 180),
                               rtol=1e-13, atol=1e-16)
    np.testing.assert_allclose(vawt.constant_drag_coefficient(test_alpha, 0.012),
                               wecode.airfoils.quadratic_drag_coefficient(deg, 0.012, 0.0, 0.0))
    # the wecode class is that airfoil below stall
    af = vawt.SymmetricLinearAirfoil(5.7, 0.012, alpha_stall_deg=11.0)
    np.testing.assert_allclose(af.cl(np.degrees(test_alpha)),
                               vawt.symmetric_lift_coefficient(test_alpha, 5.7), rtol=1e-12)


def test_induction_derivation_steps_follow():
    d = vawt_induction_derivation()
    assert all(d.steps_agree.values()), d.steps_agree
    s = d.symbols
    assert sp.simplify(d.a_3_170 - s["sigma"] * s["C_l_alpha"] * s["lambda"] / 16) == 0
    assert len(d.approximations) == 4


@pytest.mark.equation("3.166", "3.167", "3.168", "3.169")
def test_printed_steps_agree_numerically_and_with_sympy():
    y = np.array([1.5, 3.0, 8.0, 20.0])
    sigma, cla = 0.2, 5.9
    s166 = vawt.small_angle_induction_integral(y, sigma, cla)
    s167 = vawt.expanded_induction_integral(y, sigma, cla)
    s168 = vawt.reduced_induction_integral(y, sigma, cla)
    s169 = vawt.induction_closed_form(y, sigma, cla)
    np.testing.assert_allclose(s167, s166, rtol=1e-13)
    np.testing.assert_allclose(s168, s166, rtol=1e-13)
    np.testing.assert_allclose(s169, s166, rtol=1e-13)
    # against the sympy closed form, evaluated independently
    d = vawt_induction_derivation()
    f = sp.lambdify(d.symbols["y"], d.rhs_3_169.subs({d.symbols["sigma"]: sigma,
                                                      d.symbols["C_l_alpha"]: cla}))
    np.testing.assert_allclose(s169, f(y), rtol=1e-13)
    # the y >> 1 form: relative difference of the induction terms is 1/y^2
    hi = vawt.induction_closed_form(y, sigma, cla, high_tsr=True)
    np.testing.assert_allclose((s169 - hi) / (hi - 1), 1 / y**2, rtol=1e-12)


@pytest.mark.equation("3.166", "3.157")
def test_small_angle_integral_tends_to_the_full_one_at_high_y():
    sigma = 0.1
    errs = []
    for y in (3.0, 6.0, 12.0, 24.0):
        a_full = vawt.induction_from_y(y, sigma, LINEAR)
        a_small = 1 - 1 / vawt.small_angle_induction_integral(y, sigma, CLA)
        errs.append(abs(a_small - a_full) / a_full)
    assert np.all(np.diff(errs) < 0) and errs[-1] < 0.01


@pytest.mark.equation("3.170")
def test_closed_form_induction_holds_at_high_tsr_and_small_solidity():
    for sigma in (0.05, 0.1):
        lam = np.array([3.0, 5.0, 8.0])
        res = vawt.single_streamtube(lam, sigma, LINEAR)
        rel = np.abs(vawt.high_tsr_induction(lam, sigma, CLA) - res.a) / res.a
        assert np.all(rel < 0.015)
        assert rel[-1] < 0.002 and np.all(np.diff(rel) < 0)
        # keeping 1/y in (3.169) (the sympy quadratic root) is *worse*: the approximations
        # before it (small angles, cos(φ + α) = cos φ) err the other way, and y + 1/y = y
        # partly cancels them
        d = vawt_induction_derivation()
        s = d.symbols
        f = sp.lambdify(s["lambda"], d.a_with_inverse_y.subs({s["sigma"]: sigma,
                                                              s["C_l_alpha"]: CLA}))
        rel_inv = np.abs(f(lam) - res.a) / res.a
        assert np.all(rel_inv > rel)
    # where the approximations fail: a stalling airfoil at low λ (angles far beyond stall)
    stall = vawt.SymmetricLinearAirfoil(CLA, 0.0, alpha_stall_deg=10.0)
    res = vawt.single_streamtube(np.array([2.0]), 0.2, stall)
    assert abs(vawt.high_tsr_induction(2.0, 0.2, CLA) - res.a[0]) / res.a[0] > 0.5


@pytest.mark.bad_input("3.170")
def test_closed_form_induction_warns_beyond_a_half():
    with pytest.warns(UserWarning, match="a >= 1/2"):
        vawt.high_tsr_induction(15.0, 0.1, CLA)


def test_power_derivation_and_the_erratum():
    d = vawt_power_derivation()
    assert all(d.steps_agree.values()), d.steps_agree
    assert d.printed_3_172_is_wrong
    assert d.a_optimum == sp.Rational(1, 3) and d.cp_max == sp.Rational(16, 27)
    assert {e.number for e in ERRATA} == {"3.161", "3.172"}


@pytest.mark.equation("3.172")
def test_3_172_is_the_small_angle_integral_of_3_164():
    # scipy quadrature of (3.164) with C_l = C_l,α α, α = cos φ / y, sin α = α, cos α = 1
    sigma, cd0 = 0.15, 0.01
    for lam, a in [(4.0, 0.1), (6.0, 0.25), (9.0, 0.3)]:
        y = lam / (1 - a)

        def integrand(phi):
            al = np.cos(phi) / y
            w2 = (1 - a) ** 2 * ((y + np.sin(phi)) ** 2 + np.cos(phi) ** 2)
            return w2 * (CLA * al * al - cd0)

        quad = lam / (4 * np.pi) * sigma * integrate.quad(integrand, 0, 2 * np.pi)[0]
        got = vawt.small_angle_power_coefficient(lam, a, sigma, CLA, cd0)
        assert got == pytest.approx(quad, rel=1e-12)
        # the printed 1/(4π) is a factor π off in the lift term
        printed = (1 / (4 * np.pi) * sigma * CLA / lam * (1 - a) ** 4 * (y**2 + 1)
                   - 0.5 * sigma * cd0 * lam * (1 - a) ** 2 * (y**2 + 1))
        assert abs(printed - quad) > 0.1 * abs(quad)


@pytest.mark.equation("3.172", "3.173")
def test_closed_form_power_against_the_numerical_model():
    sigma = 0.08
    lam = np.array([4.0, 6.0, 8.0, 10.0])
    res = vawt.single_streamtube(lam, sigma, vawt.SymmetricLinearAirfoil(CLA, 0.01))
    a = vawt.high_tsr_induction(lam, sigma, CLA)
    cp173 = vawt.high_tsr_power_coefficient(lam, a, sigma, 0.01)
    cp172 = vawt.small_angle_power_coefficient(lam, res.a, sigma, CLA, 0.01)
    # at high λ and small solidity the closed forms are within 0.02 of the numerical C_P, and
    # closer the higher λ
    # (3.172) with the numerical a isolates the small-angle approximation: within 0.02 and
    # closer the higher λ
    err = np.abs(cp172 - res.cp)
    assert np.all(err < 0.02) and np.all(np.diff(err) < 0)
    # (3.173) with (3.170) is closer still (its two further approximations partly cancel the
    # small-angle error): within 0.002
    assert np.all(np.abs(cp173 - res.cp) < 0.002)
    # and with no drag (3.173) is the actuator disc, which the numerical model is exactly
    res0 = vawt.single_streamtube(lam, sigma, LINEAR)
    cp0 = vawt.high_tsr_power_coefficient(lam, a, sigma, 0.0)
    np.testing.assert_allclose(cp0, 4 * a * (1 - a) ** 2, rtol=1e-14)
    assert np.all(np.abs(cp0 - res0.cp) < 0.004)


@pytest.mark.equation("3.174")
def test_optimum_without_drag_is_betz_and_with_drag_maximises_3_173():
    opt = vawt.closed_form_optimum(0.1, CLA)
    assert opt.a == pytest.approx(1 / 3, rel=1e-14)
    assert opt.cp == pytest.approx(16 / 27, rel=1e-14)
    assert opt.cp == pytest.approx(float(vawt_power_derivation().cp_max), rel=1e-14)
    for sigma, cd0 in [(0.1, 0.01), (0.2, 0.02), (0.05, 0.005)]:
        opt = vawt.closed_form_optimum(sigma, CLA, cd0)

        def neg(lam):
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", UserWarning)
                return -vawt.high_tsr_power_coefficient(lam, vawt.high_tsr_induction(lam, sigma,
                                                                                     CLA),
                                                        sigma, cd0)

        best = optimize.minimize_scalar(neg, bounds=(0.5, 8 / (sigma * CLA)), method="bounded",
                                        options={"xatol": 1e-10})
        assert opt.tsr == pytest.approx(best.x, rel=1e-6)
        assert opt.cp == pytest.approx(-best.fun, rel=1e-10)
        assert opt.a < 1 / 3


def test_closed_form_performance_requires_a_symmetric_airfoil():
    perf = vawt.closed_form_performance(np.array([6.0, 8.0]), 0.1,
                                        vawt.SymmetricLinearAirfoil(5.5, 0.01, alpha_stall_deg=12))
    assert perf.cl_alpha_per_rad == pytest.approx(5.5) and perf.cd0 == pytest.approx(0.01)
    cambered = wecode.Airfoil([-10, 0, 10], [-0.8, 0.3, 1.4], [0.01, 0.01, 0.02])
    with pytest.raises(ValueError, match="symmetric"):
        vawt.closed_form_performance(4.0, 0.1, cambered)
