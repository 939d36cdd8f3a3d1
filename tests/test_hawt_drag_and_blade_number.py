"""Section 3.12: Eq. (3.145) and the ideal rotor with wake rotation, checked independently."""
import warnings

import numpy as np
import pytest
import sympy as sp
from scipy import optimize

import wecode
from wecode.derivations import betz_limit
from wecode.validation import TABLE_3_2
from wecode.validation.hawt import ideal_cp_by_integral_over_a

# Manwell et al. (2009), Table 3.2 (Section 3.5): C_P,max of the ideal rotor with wake rotation,
# as printed to three decimals, is wecode.validation.TABLE_3_2 (shown on the validation page).


def test_betz_derivation():
    d = betz_limit()
    assert sp.simplify(d.power_coefficient - 4 * d.a * (1 - d.a) ** 2) == 0
    assert d.a_optimum == sp.Rational(1, 3)
    assert d.cp_max == sp.Rational(16, 27)


@pytest.mark.equation("3.145")
def test_wilson_tends_to_betz_for_many_blades_and_no_drag():
    # Independent: the symbolic limit B -> oo of the printed fit is 16/27 at every lambda, and
    # the numerical function approaches it.
    lam, b = sp.symbols("lambda B", positive=True)
    first = sp.Rational(16, 27) * lam / (lam + (sp.Rational(132, 100) + ((lam - 8) / 20) ** 2)
                                         / b ** sp.Rational(2, 3))
    assert sp.limit(first, b, sp.oo) == sp.Rational(16, 27)
    tsr = np.linspace(4, 20, 9)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)
        cp = wecode.hawt.wilson_max_power_coefficient(tsr, 1e12)
    np.testing.assert_allclose(cp, 16 / 27, rtol=1e-6)


@pytest.mark.equation("3.145")
def test_wilson_below_ideal_rotor_and_ordered_in_blades_and_drag():
    tsr = np.linspace(4, 20, 81)
    ideal = wecode.hawt.ideal_max_power_coefficient(tsr)
    by_blades = [wecode.hawt.wilson_max_power_coefficient(tsr, b) for b in (1, 2, 3)]
    assert np.all(by_blades[0] < by_blades[1]) and np.all(by_blades[1] < by_blades[2])
    # Finite blades lose more than wake rotation alone, over the fit's whole range ...
    assert np.all(by_blades[2] < 16 / 27)
    # ... and below the infinite-blade curve at the low end, where wake rotation dominates the
    # comparison (at high lambda both approach the Betz limit from below).
    assert np.all(by_blades[2][tsr <= 10] < ideal[tsr <= 10])
    by_drag = [wecode.hawt.wilson_max_power_coefficient(tsr, 3, ld) for ld in (np.inf, 100, 50, 25)]
    for hi, lo in zip(by_drag, by_drag[1:]):
        assert np.all(lo < hi)


@pytest.mark.equation("3.145")
def test_wilson_drag_loss_is_linear_in_drag_to_lift():
    # The drag term is proportional to C_d/C_l: a finite-difference in 1/(C_l/C_d) recovers
    # 0.57 lambda^2/(lambda + 1/(2B)) independently of how the function groups it.
    tsr, b = 8.0, 3
    cp0 = wecode.hawt.wilson_max_power_coefficient(tsr, b)
    cp1 = wecode.hawt.wilson_max_power_coefficient(tsr, b, 100.0)
    cp2 = wecode.hawt.wilson_max_power_coefficient(tsr, b, 50.0)
    assert (cp0 - cp2) == pytest.approx(2 * (cp0 - cp1), rel=1e-12)
    assert (cp0 - cp1) * 100 == pytest.approx(0.57 * 64 / (8 + 1 / 6), rel=1e-12)


@pytest.mark.equation("3.145")
def test_wilson_optimum_tip_speed_ratio_falls_with_drag():
    # Figure 3.34's message: with more drag the best tip speed ratio is lower.
    best = []
    for ld in (100, 50, 25):
        res = optimize.minimize_scalar(lambda x: -wecode.hawt.wilson_max_power_coefficient(x, 3, ld),
                                       bounds=(4, 20), method="bounded")
        best.append(res.x)
    assert best[0] > best[1] > best[2]


@pytest.mark.equation("3.145")
def test_wilson_vectorised_over_all_arguments():
    tsr = np.array([5.0, 10.0])[:, None, None]
    blades = np.array([1, 2, 3])[None, :, None]
    ld = np.array([np.inf, 50.0])[None, None, :]
    cp = wecode.hawt.wilson_max_power_coefficient(tsr, blades, ld)
    assert cp.shape == (2, 3, 2)
    assert cp[1, 2, 0] == wecode.hawt.wilson_max_power_coefficient(10.0, 3)


@pytest.mark.bad_input("3.145")
def test_wilson_warns_outside_stated_range():
    with pytest.warns(UserWarning, match="tsr in"):
        wecode.hawt.wilson_max_power_coefficient(2.0, 3)
    with pytest.warns(UserWarning, match="lift_to_drag"):
        wecode.hawt.wilson_max_power_coefficient(8.0, 3, 10.0)
    with pytest.warns(UserWarning, match="blades"):
        wecode.hawt.wilson_max_power_coefficient(8.0, 5)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        wecode.hawt.wilson_max_power_coefficient(8.0, 3, 25.0)


@pytest.mark.bad_input("3.145")
@pytest.mark.parametrize("kwargs, name", [
    (dict(tsr=0.0, blades=3), "tsr"), (dict(tsr=-1.0, blades=3), "tsr"),
    (dict(tsr=np.nan, blades=3), "tsr"), (dict(tsr="fast", blades=3), "tsr"),
    (dict(tsr=7.0, blades=0.5), "blades"), (dict(tsr=7.0, blades=3, lift_to_drag=0.0), "lift_to_drag"),
    (dict(tsr=7.0, blades=3, lift_to_drag=-5.0), "lift_to_drag"),
])
def test_wilson_bad_input(kwargs, name):
    wecode.hawt.wilson_max_power_coefficient(7.0, 3)  # the function itself is exercised
    with pytest.raises(ValueError, match=name):
        wecode.hawt.wilson_max_power_coefficient(**kwargs)


def test_ideal_rotor_matches_table_3_2():
    tsr = np.array(list(TABLE_3_2))
    np.testing.assert_allclose(wecode.hawt.ideal_max_power_coefficient(tsr), list(TABLE_3_2.values()),
                               atol=1.5e-3)


def test_ideal_rotor_against_the_books_integral_over_a():
    # Independent method: adaptive quadrature of the book's form (Section 3.5),
    # C_P,max = (24/lambda^2) int_{1/4}^{a2} [(1-a)(1-2a)(1-4a)/(1-3a)]^2 da, from 1/4
    # to the tip's a2, with a2 found by brentq (in the package, for the validation page).
    tsr = np.array([0.3, 1.0, 2.0, 4.0, 7.0, 12.0, 20.0])
    np.testing.assert_allclose(wecode.hawt.ideal_max_power_coefficient(tsr),
                               [ideal_cp_by_integral_over_a(x) for x in tsr], rtol=2e-6)


def test_ideal_rotor_limits():
    assert wecode.hawt.ideal_max_power_coefficient(1e-4) < 1e-3
    assert wecode.hawt.ideal_max_power_coefficient(500.0) == pytest.approx(16 / 27, abs=1e-4)
    cp = wecode.hawt.ideal_max_power_coefficient(np.linspace(0.1, 30, 300))
    assert np.all(np.diff(cp) > 0) and np.all(cp < 16 / 27)


def test_ideal_rotor_induction_solves_its_equation():
    lr = np.array([0.0, 0.1, 1.0, 5.0, 50.0])
    a = wecode.hawt.ideal_rotor_induction(lr)
    np.testing.assert_allclose((1 - a) * (4 * a - 1) ** 2 / (1 - 3 * a), lr**2, rtol=1e-9, atol=1e-14)
    assert np.all((a >= 0.25) & (a < 1 / 3))


def test_ideal_rotor_induction_closed_form_matches_bisection():
    # independent check of the closed form a = cos φ/(1 + 2 cos φ): bisect the cubic
    # λ_r² = (1-a)(4a-1)²/(1-3a) on [1/4, 1/3) (the documented kernel wecode._roots)
    from wecode._roots import bisect_brackets

    lr = np.concatenate([[0.0], np.geomspace(1e-3, 1e3, 61)])
    lr2 = lr**2
    a_bisect = bisect_brackets(lambda a: (1 - a) * (4 * a - 1) ** 2 / (1 - 3 * a) - lr2,
                               np.full_like(lr, 0.25), np.full_like(lr, 1 / 3), 60)
    np.testing.assert_allclose(wecode.hawt.ideal_rotor_induction(lr), a_bisect, rtol=0, atol=1e-15)


@pytest.mark.parametrize("bad", [0.0, -2.0, np.nan, "x"])
def test_ideal_rotor_bad_input(bad):
    with pytest.raises(ValueError, match="tsr"):
        wecode.hawt.ideal_max_power_coefficient(bad)
