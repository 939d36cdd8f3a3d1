"""Section 4.3.1.2: Eqs. (4.1)-(4.3), checked by statics integrated independently."""
import numpy as np
import pytest
import sympy as sp
from scipy import integrate

import wecode
from wecode.derivations import cantilever_uniform_load


def test_derivation_gives_printed_moment():
    d = cantilever_uniform_load()
    x, w, length = d.symbols["x"], d.symbols["w"], d.symbols["L"]
    assert sp.simplify(d.moment - w / 2 * (length - x) ** 2) == 0
    # Equilibrium of a beam element: dM/dx = -V and dV/dx = -w, with M = V = 0 at the free end.
    assert sp.simplify(d.moment.diff(x) + d.shear) == 0
    assert sp.simplify(d.shear.diff(x) + w) == 0
    assert d.moment.subs(x, length) == 0 and d.shear.subs(x, length) == 0
    assert sp.simplify(d.moment_max - d.total_load * length / 2) == 0


@pytest.mark.equation("4.1")
def test_moment_equals_quadrature_of_outboard_load():
    w, length = 350.0, 12.0
    x = np.linspace(0.0, length, 13)
    expected = [integrate.quad(lambda s: w * (s - xi), xi, length)[0] for xi in x]
    np.testing.assert_allclose(wecode.mechanics.uniform_load_bending_moment(x, w, length), expected,
                               rtol=1e-12, atol=1e-9)


@pytest.mark.equation("4.1")
def test_moment_is_vectorised_and_zero_at_tip():
    x = np.linspace(0, 1, 5)[:, None]
    w = np.array([1.0, 2.0, 3.0])[None, :]
    m = wecode.mechanics.uniform_load_bending_moment(x, w, 1.0)
    assert m.shape == (5, 3)
    np.testing.assert_array_equal(m[-1], 0.0)
    np.testing.assert_allclose(m[:, 1], 2 * m[:, 0])


@pytest.mark.equation("4.1", "4.2")
def test_max_moment_at_root_and_from_total_load():
    w, length = np.array([10.0, 200.0]), np.array([3.0, 40.0])
    mmax = wecode.mechanics.max_bending_moment_uniform_load(w, length)
    x = np.linspace(0, 1, 101)[:, None] * length
    assert np.all(wecode.mechanics.uniform_load_bending_moment(x, w, length) <= mmax * (1 + 1e-15))
    np.testing.assert_allclose(wecode.mechanics.uniform_load_bending_moment(0.0, w, length), mmax)
    total = np.array([integrate.quad(lambda s: wi, 0, li)[0] for wi, li in zip(w, length)])
    np.testing.assert_allclose(mmax, total * length / 2, rtol=1e-12)


@pytest.mark.equation("4.3")
def test_stress_matches_integrated_linear_stress_of_rectangle():
    # A rectangle b x h with a linear stress distribution sigma(y) = sigma_max y / c carries
    # the moment M = int sigma(y) y b dy; (4.3) must give back sigma_max.
    b, h, moment = 0.3, 0.12, 4.0e4
    inertia, c = b * h**3 / 12.0, h / 2.0
    sigma = wecode.mechanics.max_bending_stress(moment, c, inertia)
    carried, _ = integrate.quad(lambda y: sigma * y / c * y * b, -h / 2, h / 2)
    assert carried == pytest.approx(moment, rel=1e-12)


@pytest.mark.equation("4.3")
def test_stress_sign_and_broadcast():
    # Linear in the moment (sign kept), inversely proportional to I, broadcast over arrays.
    s = wecode.mechanics.max_bending_stress(np.array([-1.0, 2.0])[:, None], 0.5, np.array([2.0, 4.0]))
    assert s.shape == (2, 2)
    np.testing.assert_allclose(s[1], -2.0 * s[0], rtol=1e-15)
    np.testing.assert_allclose(s[:, 1], 0.5 * s[:, 0], rtol=1e-15)
    assert s[0, 0] < 0 < s[1, 0]


@pytest.mark.bad_input("4.1", "4.2", "4.3")
@pytest.mark.parametrize("call, name", [
    (lambda: wecode.mechanics.uniform_load_bending_moment(0.5, 1.0, -1.0), "length"),
    (lambda: wecode.mechanics.uniform_load_bending_moment(0.5, 1.0, 0.0), "length"),
    (lambda: wecode.mechanics.uniform_load_bending_moment(2.0, 1.0, 1.0), "x"),
    (lambda: wecode.mechanics.uniform_load_bending_moment(-0.1, 1.0, 1.0), "x"),
    (lambda: wecode.mechanics.uniform_load_bending_moment(0.5, -1.0, 1.0), "load_per_length"),
    (lambda: wecode.mechanics.uniform_load_bending_moment([0.1, 0.2], 1.0, [1.0, 2.0, 3.0]), "length"),
    (lambda: wecode.mechanics.max_bending_moment_uniform_load(1.0, 0.0), "length"),
    (lambda: wecode.mechanics.max_bending_stress(1.0, 0.0, 1.0), "distance_from_neutral_axis"),
    (lambda: wecode.mechanics.max_bending_stress(1.0, 1.0, -1.0), "area_moment_of_inertia"),
    (lambda: wecode.mechanics.max_bending_stress("x", 1.0, 1.0), "moment"),
])
def test_bending_bad_input(call, name):
    wecode.mechanics.uniform_load_bending_moment(0.5, 1.0, 1.0)
    wecode.mechanics.max_bending_moment_uniform_load(1.0, 1.0)
    wecode.mechanics.max_bending_stress(1.0, 1.0, 1.0)
    with pytest.raises(ValueError, match=name):
        call()
