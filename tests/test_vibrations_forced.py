"""Section 4.3.2.1, forced vibration: Eqs. (4.24)-(4.27), checked by undetermined coefficients
(sympy), substitution into (4.24) and numerical integration (solve_ivp)."""
import numpy as np
import pytest
import sympy as sp
from scipy import integrate, optimize

import wecode
from wecode.derivations import forced_vibration

M, K, F0 = 2.0, 800.0, 30.0          # omega_n = 20 rad/s


def _integrate_from_rest(c, w, t_end, n_out=4001):
    rhs = lambda t, y: [y[1], wecode.vibrations.spring_mass_acceleration(y[0], y[1], M, K, c,
                                                                         F0 * np.sin(w * t))]
    t = np.linspace(t_end - 4 * 2 * np.pi / w, t_end, n_out)
    sol = integrate.solve_ivp(rhs, (0.0, t_end), [0.0, 0.0], t_eval=t, method="DOP853",
                              rtol=1e-11, atol=1e-13)
    return t, sol.y[0]


def _fit_sinusoid(t, x, w):
    # Least squares x = A sin(wt) + B cos(wt) = X sin(wt - phi): X = hypot(A, B), phi = atan2(-B, A).
    basis = np.stack([np.sin(w * t), np.cos(w * t)], axis=1)
    (a, b), *_ = np.linalg.lstsq(basis, x, rcond=None)
    return np.hypot(a, b), np.arctan2(-b, a)


@pytest.mark.equation("4.27")
def test_amplitude_ratio_derived_by_sympy():
    d = forced_vibration()
    r, xi = d.symbols["r"], d.symbols["xi"]
    assert sp.simplify(d.amplitude_ratio**2 - d.book_4_27**2) == 0
    assert sp.simplify(d.amplitude_ratio**2 - d.printed_4_27**2) != 0
    f = sp.lambdify([r, xi], d.amplitude_ratio)
    rr, zz = np.meshgrid(np.linspace(0, 5, 51), [0.05, 0.1, 0.375, 1.0, 2.0])
    np.testing.assert_allclose(wecode.vibrations.amplitude_ratio(rr, zz), f(rr, zz), rtol=1e-13)


@pytest.mark.equation("4.25", "4.26")
def test_steady_response_solves_the_ode_sympy():
    d = forced_vibration()
    assert d.residual_4_25 == 0
    r, xi = d.symbols["r"], d.symbols["xi"]
    # tan(phi) from undetermined coefficients matches (4.26) in both regimes.
    f = sp.lambdify([r, xi], d.tan_phase)
    for rv in (0.3, 0.9, 1.4, 4.0):
        assert np.tan(wecode.vibrations.phase_angle(rv, 0.2)) == pytest.approx(f(rv, 0.2), rel=1e-12)
    # The package's (4.25) is the particular solution A sin(wt) + B cos(wt) found by sympy.
    m, k, f0, t = (d.symbols[s] for s in ("m", "k", "F0", "t"))
    xp = sp.lambdify([t, m, k, f0, r, xi], d.particular_solution)
    tt = np.linspace(0, 1, 101)
    for rv, z in [(0.3, 0.2), (1.0, 0.05), (2.5, 0.7)]:
        c = 2 * z * np.sqrt(K * M)
        np.testing.assert_allclose(wecode.vibrations.forced_response(tt, M, K, c, F0, rv * 20.0),
                                   xp(tt, M, K, F0, rv, z), rtol=1e-12, atol=1e-15)


@pytest.mark.equation("4.25")
def test_printed_425_fails_ode():
    d = forced_vibration()
    assert d.residual_printed_4_25 != 0
    m, k, f0, r, xi, t = (d.symbols[s] for s in ("m", "k", "F0", "r", "xi", "t"))
    res = sp.lambdify([t, m, k, f0, r, xi], d.residual_printed_4_25)
    assert abs(res(0.1, M, K, F0, 1.3, 0.1)) > 1.0  # N: not a rounding residue
    # The corrected form is what the integration settles to (and the printed one is not).
    c = 2 * 0.1 * np.sqrt(K * M)
    w = 1.3 * 20.0
    t, x = _integrate_from_rest(c, w, 12.0)
    amp, _ = _fit_sinusoid(t, x, w)
    np.testing.assert_allclose(x, wecode.vibrations.forced_response(t, M, K, c, F0, w), atol=1e-8 * amp)
    printed = F0 / K / np.sqrt((1 - 1.3**2) ** 2 + 2 * 0.1 * 1.3**2)
    assert abs(printed - amp) > 0.1 * amp


@pytest.mark.equation("4.24", "4.25", "4.26", "4.27")
@pytest.mark.parametrize("ratio", [0.25, 1.0, 1.25, 3.0])
@pytest.mark.parametrize("xi", [0.15, 0.5])
def test_steady_response_matches_solve_ivp(ratio, xi):
    # Integrate (4.24) from rest until the transient has died out (exp(-xi wn t) < 1e-10) and
    # compare the tail with (4.25): amplitude with (4.27), lag with (4.26).
    wn = wecode.vibrations.undamped_natural_frequency(M, K)
    c = xi * wecode.vibrations.critical_damping(M, K)
    w = ratio * wn
    t_end = 23.0 / (xi * wn) + 8 * np.pi / w
    t, x = _integrate_from_rest(c, w, t_end)
    amp, lag = _fit_sinusoid(t, x, w)
    assert amp * K / F0 == pytest.approx(wecode.vibrations.amplitude_ratio(ratio, xi), rel=1e-7)
    assert lag == pytest.approx(wecode.vibrations.phase_angle(ratio, xi), abs=1e-7)
    np.testing.assert_allclose(wecode.vibrations.forced_response(t, M, K, c, F0, w), x, atol=1e-7 * amp)


@pytest.mark.equation("4.26")
def test_phase_angle_above_resonance():
    r = np.array([0.0, 0.5, 1.0, 1.5, 5.0, 50.0])
    phi = wecode.vibrations.phase_angle(r, 0.1)
    assert phi[0] == 0.0 and phi[2] == pytest.approx(np.pi / 2)
    assert np.all(np.diff(phi) > 0) and phi[-1] < np.pi and phi[-1] > 0.99 * np.pi
    # The principal value of tan^-1 would be negative above resonance ...
    principal = np.arctan(2 * 0.1 * r[3:] / (1 - r[3:] ** 2))
    assert np.all(principal < 0)
    # ... and it does not give the lag of the integrated response (see the matches_solve_ivp
    # test); undamped limits are 0 below and pi above resonance.
    np.testing.assert_allclose(wecode.vibrations.phase_angle([0.5, 1.0, 2.0], 0.0), [0, np.pi / 2, np.pi])


@pytest.mark.equation("4.27")
def test_amplitude_ratio_limits_and_peak():
    xi = np.array([0.1, 0.15, 0.25, 0.375, 0.5, 1.0])
    assert np.all(wecode.vibrations.amplitude_ratio(0.0, xi) == 1.0)
    np.testing.assert_allclose(wecode.vibrations.amplitude_ratio(1.0, xi), 1 / (2 * xi))
    np.testing.assert_allclose(wecode.vibrations.amplitude_ratio(1e4, xi) * 1e8, 1.0, rtol=1e-7)
    assert wecode.vibrations.amplitude_ratio(1.0, 0.0) == np.inf
    # Peak of the resonance curve (Thomson and Dahleh 1997, Sec. 3.1): at r = sqrt(1 - 2 xi^2),
    # height 1/(2 xi sqrt(1 - xi^2)), for xi < 1/sqrt(2); found here by a bounded minimisation.
    for z in xi[xi < 2**-0.5]:
        res = optimize.minimize_scalar(lambda r: -wecode.vibrations.amplitude_ratio(r, z), bounds=(0, 2),
                                       method="bounded", options={"xatol": 1e-10})
        assert res.x == pytest.approx(np.sqrt(1 - 2 * z**2), abs=1e-6)
        assert -res.fun == pytest.approx(1 / (2 * z * np.sqrt(1 - z**2)), rel=1e-10)
    # More damping gives a smaller amplitude at every forcing frequency.
    for rv in (0.3, 1.2, 2.0, 5.0):
        assert np.all(np.diff(wecode.vibrations.amplitude_ratio(rv, xi)) < 0)


@pytest.mark.equation("4.26", "4.27")
def test_vectorised_over_ratio_and_damping():
    r = np.linspace(0, 5, 501)[:, None]
    xi = np.array([0.1, 0.15, 0.25, 0.375, 0.5, 1.0])[None, :]
    assert wecode.vibrations.amplitude_ratio(r, xi).shape == (501, 6)
    assert wecode.vibrations.phase_angle(r, xi).shape == (501, 6)
    assert isinstance(wecode.vibrations.amplitude_ratio(0.5, 0.1), float)


@pytest.mark.bad_input("4.25", "4.26", "4.27")
@pytest.mark.parametrize("call, name", [
    (lambda: wecode.vibrations.amplitude_ratio(-0.1, 0.1), "freq_ratio"),
    (lambda: wecode.vibrations.amplitude_ratio(0.5, -0.1), "damping_ratio"),
    (lambda: wecode.vibrations.amplitude_ratio(np.nan, 0.1), "freq_ratio"),
    (lambda: wecode.vibrations.amplitude_ratio([0.5, 1.0], [0.1, 0.2, 0.3]), "freq_ratio"),
    (lambda: wecode.vibrations.phase_angle(0.5, -1.0), "damping_ratio"),
    (lambda: wecode.vibrations.phase_angle("x", 0.1), "freq_ratio"),
    (lambda: wecode.vibrations.phase_angle([0.5, 1.0, 2.0], [0.1, 0.2]), "damping_ratio"),
    (lambda: wecode.vibrations.forced_response(0.0, 0.0, 1.0, 0.1, 1.0, 1.0), "mass"),
    (lambda: wecode.vibrations.forced_response(0.0, 1.0, 1.0, -0.1, 1.0, 1.0), "damping"),
    (lambda: wecode.vibrations.forced_response(0.0, 1.0, 1.0, 0.1, 1.0, -1.0), "forcing_frequency"),
    (lambda: wecode.vibrations.forced_response(0.0, 1.0, 1.0, 0.0, 1.0, 1.0), "forcing_frequency"),
    (lambda: wecode.vibrations.forced_response([0, 1], 1.0, 1.0, 0.1, [1, 2, 3], 1.0), "force_amplitude"),
])
def test_forced_bad_input(call, name):
    wecode.vibrations.amplitude_ratio(0.5, 0.1)
    wecode.vibrations.phase_angle(0.5, 0.1)
    wecode.vibrations.forced_response(0.0, 1.0, 1.0, 0.1, 1.0, 2.0)
    with pytest.raises(ValueError, match=name):
        call()
