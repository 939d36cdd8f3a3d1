"""Section 4.3.2.1, free vibration: Eqs. (4.15)-(4.23), checked by sympy substitution into the
equations of motion and by numerical integration (scipy solve_ivp) of the same systems."""
import numpy as np
import pytest
import sympy as sp
from scipy import integrate

import wecode
from wecode.derivations import damped_free_vibration, undamped_free_vibration

M, K = 2.5, 400.0                    # kg, N/m: omega_n = sqrt(160)
T = np.linspace(0.0, 3.0, 301)


def _integrate(mass, stiffness, damping, x0, v0, t=T, force=lambda t: 0.0):
    rhs = lambda tt, y: [y[1], wecode.vibrations.spring_mass_acceleration(y[0], y[1], mass, stiffness,
                                                                          damping, force(tt))]
    sol = integrate.solve_ivp(rhs, (t[0], t[-1]), [x0, v0], t_eval=t, method="DOP853",
                              rtol=1e-11, atol=1e-13)
    return sol.y[0]


# --- sympy ----------------------------------------------------------------------------------

@pytest.mark.equation("4.16", "4.17", "4.18", "4.19", "4.20")
def test_undamped_closed_forms_solve_the_ode():
    d = undamped_free_vibration()
    s = d.symbols
    assert d.residual_4_16 == 0 and d.residual_4_17 == 0 and d.residual_4_18 == 0
    # (4.17) is sympy's own solution of (4.15) with the two initial conditions ...
    assert sp.simplify(d.dsolve_solution - d.book_4_17) == 0
    # ... and (4.16) is its special case released from rest.
    assert sp.simplify(d.book_4_17.subs(s["v0"], 0) - d.book_4_16) == 0
    # The package's (4.16)-(4.17) agree with sympy's solution, and (4.18) with (4.19)-(4.20)
    # is the same function: compare numerically on a grid of initial conditions.
    f18 = sp.lambdify([s["t"], s["m"], s["k"], s["x0"], s["v0"]], d.book_4_18)
    f_ds = sp.lambdify([s["t"], s["m"], s["k"], s["x0"], s["v0"]], d.dsolve_solution)
    np.testing.assert_allclose(wecode.vibrations.undamped_free_response(T, M, K, 0.02), f_ds(T, M, K, 0.02, 0),
                               atol=1e-14)
    for x0, v0 in [(0.02, 0.5), (0.02, -0.5), (-0.01, 0.0), (0.0, -1.0)]:
        np.testing.assert_allclose(wecode.vibrations.undamped_free_response(T, M, K, x0, v0),
                                   f_ds(T, M, K, x0, v0), atol=1e-14)
        wn = wecode.vibrations.undamped_natural_frequency(M, K)
        c = wecode.vibrations.free_vibration_amplitude(x0, v0, wn)
        phi = wecode.vibrations.free_vibration_phase(x0, v0, wn)
        np.testing.assert_allclose(wecode.vibrations.harmonic_motion(T, c, wn, phi), f18(T, M, K, x0, v0),
                                   atol=1e-14)


@pytest.mark.equation("4.22", "4.23")
def test_damped_closed_form_solves_the_ode_and_critical_damping():
    d = damped_free_vibration()
    assert d.residual_4_23 == 0
    m, k = d.symbols["m"], d.symbols["k"]
    assert sp.simplify(d.critical_damping - 2 * sp.sqrt(k * m)) == 0
    assert sp.simplify(d.critical_damping - 2 * m * sp.sqrt(k / m)) == 0
    # At c = c_c the characteristic equation m s^2 + c s + k has a double root (numpy).
    cc = wecode.vibrations.critical_damping(M, K)
    roots = np.roots([M, cc, K])
    assert abs(roots[0] - roots[1]) < 1e-6 * abs(roots[0])
    assert cc == pytest.approx(2 * M * wecode.vibrations.undamped_natural_frequency(M, K), rel=1e-15)
    # The initial conditions of (4.23) in C, phi are what damped_free_amplitude_phase inverts.
    x0, v0, xi = 0.03, -0.4, 0.2
    wn = wecode.vibrations.undamped_natural_frequency(M, K)
    c, phi = wecode.vibrations.damped_free_amplitude_phase(x0, v0, wn, xi)
    ic = [sp.lambdify([d.symbols["C"], d.symbols["phi"], m, k, d.symbols["xi"]], e)(
        c, phi, M, K, xi) for e in d.initial_conditions]
    np.testing.assert_allclose(ic, [x0, v0], rtol=1e-12)
    x = wecode.vibrations.damped_free_response(T, M, K, xi * cc, x0, v0)
    wd = wecode.vibrations.damped_natural_frequency(wn, xi)
    np.testing.assert_allclose(x, c * np.exp(-xi * wn * T) * np.sin(wd * T + phi), atol=1e-14)


# --- numerical integration ------------------------------------------------------------------

@pytest.mark.equation("4.15", "4.16", "4.17")
@pytest.mark.parametrize("x0, v0", [(0.05, 0.0), (0.05, 1.2), (-0.02, -0.7)])
def test_undamped_response_matches_solve_ivp(x0, v0):
    x_num = _integrate(M, K, 0.0, x0, v0)
    np.testing.assert_allclose(wecode.vibrations.undamped_free_response(T, M, K, x0, v0), x_num,
                               atol=1e-9)


@pytest.mark.equation("4.21", "4.23")
@pytest.mark.parametrize("xi", [0.0, 0.02, 0.3, 0.999, 1.0, 1.001, 2.5])
def test_damped_response_matches_solve_ivp_for_all_damping(xi):
    c = xi * wecode.vibrations.critical_damping(M, K)
    x_num = _integrate(M, K, c, 0.05, -0.8)
    np.testing.assert_allclose(wecode.vibrations.damped_free_response(T, M, K, c, 0.05, -0.8), x_num,
                               atol=1e-9)


@pytest.mark.equation("4.23")
def test_damped_response_logarithmic_decrement_and_period():
    # Independent property: successive peaks are one damped period 2 pi/omega_d apart and
    # shrink by exp(2 pi xi/sqrt(1-xi^2)) (the logarithmic decrement), measured on solve_ivp.
    xi = 0.08
    wn = wecode.vibrations.undamped_natural_frequency(M, K)
    t = np.linspace(0, 2.0, 200001)
    x = wecode.vibrations.damped_free_response(t, M, K, xi * wecode.vibrations.critical_damping(M, K), 0.05, 0.0)
    peaks = np.flatnonzero((x[1:-1] > x[:-2]) & (x[1:-1] > x[2:])) + 1
    td = np.diff(t[peaks])
    np.testing.assert_allclose(td, 2 * np.pi / (wn * np.sqrt(1 - xi**2)), rtol=1e-4)
    np.testing.assert_allclose(np.log(x[peaks][:-1] / x[peaks][1:]),
                               2 * np.pi * xi / np.sqrt(1 - xi**2), rtol=1e-4)


@pytest.mark.equation("4.23")
def test_critically_damped_does_not_cross_zero_underdamped_does():
    c_c = wecode.vibrations.critical_damping(M, K)
    t = np.linspace(0, 5, 2001)
    assert np.all(wecode.vibrations.damped_free_response(t, M, K, c_c, 0.05, 0.0) > 0)
    assert np.all(wecode.vibrations.damped_free_response(t, M, K, 2 * c_c, 0.05, 0.0) > 0)
    assert np.any(wecode.vibrations.damped_free_response(t, M, K, 0.5 * c_c, 0.05, 0.0) < 0)


@pytest.mark.equation("4.23")
def test_damped_response_is_continuous_through_critical_damping():
    # The three closed forms meet at xi = 1: the limit of the under- and overdamped solutions.
    cc = wecode.vibrations.critical_damping(M, K)
    crit = wecode.vibrations.damped_free_response(T, M, K, cc, 0.05, -0.8)
    for eps in (1e-13, 1e-9, 1e-6):
        below = wecode.vibrations.damped_free_response(T, M, K, cc * (1 - eps), 0.05, -0.8)
        above = wecode.vibrations.damped_free_response(T, M, K, cc * (1 + eps), 0.05, -0.8)
        # One-sided differences are O(eps); their mean matches to O(eps^2) (plus rounding).
        np.testing.assert_allclose(below, crit, atol=1e-14 + 0.05 * eps)
        np.testing.assert_allclose(above, crit, atol=1e-14 + 0.05 * eps)
        np.testing.assert_allclose(0.5 * (below + above), crit, atol=1e-14 + 0.05 * eps**2)
    # Long times stay finite (no overflow of cosh/sinh) for heavy damping.
    assert np.isfinite(wecode.vibrations.damped_free_response(1e4, M, K, 5 * cc, 0.05, 0.1))


@pytest.mark.equation("4.18", "4.19", "4.20")
def test_phase_420_quadrant_matters():
    # sin(phi) = x0/C and cos(phi) = v0/(wn C): with v0 < 0 the principal tan^-1 is off by pi.
    wn = wecode.vibrations.undamped_natural_frequency(M, K)
    x0, v0 = 0.03, -0.9
    c = wecode.vibrations.free_vibration_amplitude(x0, v0, wn)
    phi = wecode.vibrations.free_vibration_phase(x0, v0, wn)
    assert wecode.vibrations.harmonic_motion(0.0, c, wn, phi) == pytest.approx(x0, rel=1e-12)
    x = wecode.vibrations.harmonic_motion(T, c, wn, phi)
    np.testing.assert_allclose(x, _integrate(M, K, 0.0, x0, v0), atol=1e-9)
    principal = np.arctan(x0 * wn / v0)
    assert wecode.vibrations.harmonic_motion(0.0, c, wn, principal) == pytest.approx(-x0, rel=1e-12)


@pytest.mark.equation("4.19")
def test_amplitude_is_the_maximum_displacement():
    wn = wecode.vibrations.undamped_natural_frequency(M, K)
    t = np.linspace(0, 2 * np.pi / wn, 100001)
    for x0, v0 in [(0.01, 2.0), (-0.04, 0.3)]:
        x = _integrate(M, K, 0.0, x0, v0, t=t)
        assert np.abs(x).max() == pytest.approx(wecode.vibrations.free_vibration_amplitude(x0, v0, wn),
                                                rel=1e-8)


@pytest.mark.equation("4.17", "4.23")
def test_free_responses_broadcast():
    t = np.linspace(0, 1, 11)[:, None]
    x0 = np.array([0.01, 0.02, 0.03])
    assert wecode.vibrations.undamped_free_response(t, M, K, x0).shape == (11, 3)
    c = np.array([0.0, 1.0, 1e3])
    assert wecode.vibrations.damped_free_response(t, M, K, c, 0.01).shape == (11, 3)


@pytest.mark.bad_input("4.15", "4.17", "4.19", "4.20", "4.22", "4.23")
@pytest.mark.parametrize("call, name", [
    (lambda: wecode.vibrations.undamped_natural_frequency(0.0, 1.0), "mass"),
    (lambda: wecode.vibrations.undamped_natural_frequency(1.0, -1.0), "stiffness"),
    (lambda: wecode.vibrations.spring_mass_acceleration(0.1, 0, -1.0, 1.0), "mass"),
    (lambda: wecode.vibrations.spring_mass_acceleration(0.1, 0, 1.0, 1.0, damping=-0.1), "damping"),
    (lambda: wecode.vibrations.spring_mass_acceleration([0.1, 0.2], [0, 0, 0], 1.0, 1.0), "displacement"),
    (lambda: wecode.vibrations.undamped_free_response(1.0, 1.0, 0.0, 0.1), "stiffness"),
    (lambda: wecode.vibrations.undamped_free_response([0, 1], 1.0, 1.0, [0.1, 0.2, 0.3]), "x0"),
    (lambda: wecode.vibrations.free_vibration_amplitude(0.1, 0.2, 0.0), "natural_frequency"),
    (lambda: wecode.vibrations.free_vibration_phase(0.1, np.nan, 1.0), "v0"),
    (lambda: wecode.vibrations.critical_damping(-1.0, 1.0), "mass"),
    (lambda: wecode.vibrations.damping_ratio(1.0, 1.0, -1.0), "damping"),
    (lambda: wecode.vibrations.damped_natural_frequency(1.0, -0.1), "damping_ratio"),
    (lambda: wecode.vibrations.damped_natural_frequency(1.0, 1.0), "damping_ratio"),
    (lambda: wecode.vibrations.damped_free_response(1.0, 1.0, 1.0, -0.5, 0.1), "damping"),
    (lambda: wecode.vibrations.damped_free_response(-1.0, 1.0, 1.0, 0.5, 0.1), "t"),
    (lambda: wecode.vibrations.damped_free_response(1.0, 0.0, 1.0, 0.5, 0.1), "mass"),
])
def test_free_bad_input(call, name):
    wecode.vibrations.spring_mass_acceleration(0.1, 0.0, 1.0, 1.0)
    wecode.vibrations.undamped_free_response(1.0, 1.0, 1.0, 0.1)
    wecode.vibrations.free_vibration_amplitude(0.1, 0.2, 1.0)
    wecode.vibrations.free_vibration_phase(0.1, 0.2, 1.0)
    wecode.vibrations.critical_damping(1.0, 1.0)
    wecode.vibrations.damped_free_response(1.0, 1.0, 1.0, 0.5, 0.1)
    with pytest.raises(ValueError, match=name):
        call()
