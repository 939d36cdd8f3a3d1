"""Section 4.3.2.1, rotational vibration: Eq. (4.28), by sympy and solve_ivp."""
import numpy as np
import pytest
import sympy as sp
from scipy import integrate

import wecode
from wecode.derivations import torsional_vibration


@pytest.mark.equation("4.28")
def test_torsional_free_response_solves_428():
    d = torsional_vibration()
    assert d.residual == 0
    s = d.symbols
    form = sp.lambdify([s["t"], s["J"], s["k_theta"], s["theta0"], s["rate0"]],
                       d.dsolve_solution)
    j, kt = 40.0, 2.0e4
    t = np.linspace(0, 1.5, 301)
    rhs = lambda tt, y: [y[1], wecode.vibrations.torsional_acceleration(y[0], j, kt)]
    for th0, r0 in [(0.01, 0.0), (-0.02, 0.7)]:
        sol = integrate.solve_ivp(rhs, (0, t[-1]), [th0, r0], t_eval=t, method="DOP853",
                                  rtol=1e-11, atol=1e-13)
        theta = wecode.vibrations.torsional_free_response(t, j, kt, th0, r0)
        np.testing.assert_allclose(theta, sol.y[0], atol=1e-10)
        np.testing.assert_allclose(theta, form(t, j, kt, th0, r0), atol=1e-14)


@pytest.mark.equation("4.15", "4.28")
def test_torsional_is_the_analogue_of_the_translational_system():
    # Same numbers, same motion: J <-> m, k_theta <-> k.
    t = np.linspace(0, 2, 50)
    np.testing.assert_allclose(wecode.vibrations.torsional_free_response(t, 3.0, 75.0, 0.1, -0.5),
                               wecode.vibrations.undamped_free_response(t, 3.0, 75.0, 0.1, -0.5))
    assert wecode.vibrations.torsional_natural_frequency(3.0, 75.0) == 5.0
    assert (wecode.vibrations.torsional_acceleration(0.2, 3.0, 75.0)
            == wecode.vibrations.spring_mass_acceleration(0.2, 0.0, 3.0, 75.0))


@pytest.mark.bad_input("4.28")
@pytest.mark.parametrize("call, name", [
    (lambda: wecode.vibrations.torsional_acceleration(0.1, 0.0, 1.0), "polar_inertia"),
    (lambda: wecode.vibrations.torsional_acceleration(0.1, 1.0, -1.0), "torsional_stiffness"),
    (lambda: wecode.vibrations.torsional_acceleration([0.1, 0.2], [1.0, 2.0, 3.0], 1.0), "angle"),
    (lambda: wecode.vibrations.torsional_natural_frequency(-1.0, 1.0), "polar_inertia"),
    (lambda: wecode.vibrations.torsional_free_response(0.0, 1.0, 0.0, 0.1), "torsional_stiffness"),
])
def test_torsional_bad_input(call, name):
    wecode.vibrations.torsional_acceleration(0.1, 1.0, 1.0)
    with pytest.raises(ValueError, match=name):
        call()
