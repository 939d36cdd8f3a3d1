"""Section 4.3.1.3: Eqs. (4.4)-(4.9), checked against a body made of point masses and against
work-energy with a numerical integration."""
import numpy as np
import pytest
import sympy as sp
from scipy import integrate

import wecode
from wecode.derivations import rotational_work_energy

RNG = np.random.default_rng(4)
# A rigid body of point masses in the plane turning about z.
MASSES = RNG.uniform(1.0, 5.0, 40)
RADII = RNG.uniform(0.1, 2.0, 40)
ANGLES = RNG.uniform(0.0, 2 * np.pi, 40)
J_BODY = np.sum(MASSES * RADII**2)


def _positions():
    return np.stack([RADII * np.cos(ANGLES), RADII * np.sin(ANGLES), 0 * RADII], axis=-1)


@pytest.mark.equation("4.4")
def test_angular_momentum_of_point_masses():
    omega = 3.7
    r = _positions()
    v = np.cross([0.0, 0.0, omega], r)
    h = np.sum(MASSES[:, None] * np.cross(r, v), axis=0)
    assert wecode.mechanics.angular_momentum(J_BODY, omega) == pytest.approx(h[2], rel=1e-12)
    np.testing.assert_allclose(wecode.mechanics.angular_momentum(J_BODY, [0.0, 0.0, omega]), h,
                               rtol=1e-12, atol=1e-12)


@pytest.mark.equation("4.8")
def test_kinetic_energy_of_point_masses():
    omega = np.array([0.5, 2.0, 10.0])
    speeds = RADII[None, :] * omega[:, None]
    expected = 0.5 * np.sum(MASSES * speeds**2, axis=1)
    np.testing.assert_allclose(wecode.mechanics.rotational_kinetic_energy(J_BODY, omega), expected,
                               rtol=1e-12)


@pytest.mark.equation("4.5")
def test_net_moment_is_rate_of_angular_momentum_with_varying_inertia():
    # H(t) = J(t) Omega(t) with J = 2 + sin t, Omega = 1 + t^2: dH/dt = cos t (1+t^2) + 2t J.
    t = np.linspace(0.0, 3.0, 3001)
    j, om = 2 + np.sin(t), 1 + t**2
    m = wecode.mechanics.net_moment_from_momentum(j * om, t)
    np.testing.assert_allclose(m, np.cos(t) * om + 2 * t * j, rtol=1e-5, atol=1e-5)


@pytest.mark.equation("4.6", "4.7", "4.8", "4.9")
def test_spin_up_work_energy():
    # Spin a rotor up under a torque that varies with speed; integrate Omega-dot = alpha from
    # (4.6)/(4.7) and the power (4.9) together: the work done equals the kinetic energy (4.8).
    j = 3.5e6
    def rhs(t, y):
        omega = y[0]
        torques = np.array([2.0e5 * (1 + 0.3 * np.sin(t)), -4.0e4 * omega, -1.0e4])
        return [wecode.mechanics.angular_acceleration(torques, j, axis=0),
                wecode.mechanics.rotational_power(torques.sum(), omega)]
    sol = integrate.solve_ivp(rhs, (0, 200.0), [0.2, 0.0], rtol=1e-10, atol=1e-8)
    om_end, work = sol.y[:, -1]
    e_gain = wecode.mechanics.rotational_kinetic_energy(j, om_end) - wecode.mechanics.rotational_kinetic_energy(j, 0.2)
    assert work == pytest.approx(e_gain, rel=1e-7)


def test_work_energy_derivation():
    d = rotational_work_energy()
    assert sp.simplify(d.energy_rate - d.power) == 0


@pytest.mark.equation("4.6", "4.7")
def test_balanced_torques_mean_constant_speed():
    # Rotor torque equals generator torque plus losses: no angular acceleration.
    torques = np.array([[1.2e5, -1.1e5, -1.0e4], [5.0e4, -4.0e4, -1.0e4]])
    np.testing.assert_allclose(wecode.mechanics.angular_acceleration(torques, 2.0e6, axis=1), 0.0)
    assert wecode.mechanics.angular_acceleration(10.0, 4.0) == 2.5


@pytest.mark.bad_input("4.4", "4.5", "4.6", "4.8", "4.9")
@pytest.mark.parametrize("call, name", [
    (lambda: wecode.mechanics.angular_momentum(0.0, 1.0), "polar_inertia"),
    (lambda: wecode.mechanics.angular_momentum(-1.0, 1.0), "polar_inertia"),
    (lambda: wecode.mechanics.angular_momentum([1.0, 2.0], [1.0, 2.0, 3.0]), "polar_inertia"),
    (lambda: wecode.mechanics.net_moment_from_momentum([1, 2, 3], [0, 1]), "angular_momentum"),
    (lambda: wecode.mechanics.net_moment_from_momentum([1, 2, 3], [0, 2, 1]), "time"),
    (lambda: wecode.mechanics.angular_acceleration(1.0, 0.0), "polar_inertia"),
    (lambda: wecode.mechanics.rotational_kinetic_energy(-2.0, 1.0), "polar_inertia"),
    (lambda: wecode.mechanics.rotational_power([1.0, 2.0], [1.0, 2.0, 3.0]), "torque"),
    (lambda: wecode.mechanics.rotational_power(np.nan, 1.0), "torque"),
])
def test_rotation_bad_input(call, name):
    wecode.mechanics.angular_momentum(1.0, 1.0)
    wecode.mechanics.net_moment_from_momentum([0.0, 1.0, 4.0], [0.0, 1.0, 2.0])
    wecode.mechanics.angular_acceleration(1.0, 1.0)
    wecode.mechanics.rotational_kinetic_energy(1.0, 1.0)
    wecode.mechanics.rotational_power(1.0, 1.0)
    with pytest.raises(ValueError, match=name):
        call()
