"""Section 4.3.1.4: Eqs. (4.10)-(4.11) and the referral of a geared system to one shaft
(Figures 4.1-4.2), checked against rolling contact, power balance, Lagrange's equations and a
numerical eigen-analysis and integration of the original geared system."""
import numpy as np
import pytest
import sympy as sp
from scipy import integrate, linalg

import wecode
from wecode.derivations import geared_system_referral


@pytest.mark.equation("4.11")
def test_speed_from_rolling_contact_of_pitch_circles():
    # Teeth are proportional to pitch diameter (same module m): N = d/m.  Without slip the
    # pitch-line speeds are equal, Omega1 d1/2 = Omega2 d2/2.
    module = 0.008
    d1, d2 = np.array([0.4, 0.8]), np.array([2.0, 0.2])
    omega1 = np.array([2.1, 150.0])
    omega2 = wecode.mechanics.gear_output_speed(omega1, d1 / module, d2 / module)
    np.testing.assert_allclose(omega1 * d1 / 2, omega2 * d2 / 2, rtol=1e-14)


@pytest.mark.equation("4.10", "4.11")
def test_two_stage_gearbox_conserves_power():
    # Rotor at 20 rpm through 1:5 and 1:9 stages: power in = power out at each mesh (4.9).
    omega_rotor = 20 * 2 * np.pi / 60
    q_rotor = 1.5e6
    omega_mid = wecode.mechanics.gear_output_speed(omega_rotor, 100, 20)
    omega_gen = wecode.mechanics.gear_output_speed(omega_mid, 90, 10)
    assert omega_gen / omega_rotor == pytest.approx(45.0)
    q_mid = wecode.mechanics.gear_output_torque(q_rotor, omega_rotor, omega_mid)
    q_gen = wecode.mechanics.gear_output_torque(q_mid, omega_mid, omega_gen)
    p = [wecode.mechanics.rotational_power(q, w) for q, w in
         ((q_rotor, omega_rotor), (q_mid, omega_mid), (q_gen, omega_gen))]
    np.testing.assert_allclose(p, p[0], rtol=1e-14)
    assert q_gen == pytest.approx(q_rotor / 45.0)


def test_referral_derivation_lagrange():
    d = geared_system_referral()
    for orig, equiv in zip(d.original_equations, d.equivalent_equations):
        assert sp.simplify(orig - equiv) == 0


def _condensed_original_frequency(j1, k1, k2, j2, n):
    # Original coordinates (theta1, phi, theta2), gear 2 at n*phi, massless gears: the
    # stiffness matrix from V = K1(theta1-phi)^2/2 + K2(n phi - theta2)^2/2, phi condensed out.
    kmat = np.array([[k1, -k1, 0.0],
                     [-k1, k1 + n**2 * k2, -n * k2],
                     [0.0, -n * k2, k2]])
    keep, drop = [0, 2], [1]
    kc = (kmat[np.ix_(keep, keep)]
          - kmat[np.ix_(keep, drop)] @ np.linalg.solve(kmat[np.ix_(drop, drop)],
                                                      kmat[np.ix_(drop, keep)]))
    w2 = linalg.eigh(kc, np.diag([j1, j2]), eigvals_only=True)
    return np.sqrt(np.max(w2)), kc


def test_refer_to_shaft_keeps_kinetic_and_strain_energy():
    # Independent of the n^2 rule: a generator inertia behind a 1:n gearbox (speed from the
    # numbers of teeth, (4.11)) has the kinetic energy (4.8) at its own speed that the
    # referred inertia has at the rotor speed; likewise the strain energy of a shaft twist.
    omega_rotor, teeth_rotor, teeth_gen = 1.8, np.array([90.0, 120.0]), np.array([10.0, 60.0])
    omega_gen = wecode.mechanics.gear_output_speed(omega_rotor, teeth_rotor, teeth_gen)
    n = omega_gen / omega_rotor
    j_gen, k_gen, twist_rotor = 55.0, 4.0e5, 0.002
    np.testing.assert_allclose(
        wecode.mechanics.rotational_kinetic_energy(wecode.mechanics.refer_to_shaft(j_gen, n), omega_rotor),
        wecode.mechanics.rotational_kinetic_energy(j_gen, omega_gen), rtol=1e-14)
    strain = lambda k, twist: 0.5 * k * twist**2
    np.testing.assert_allclose(strain(wecode.mechanics.refer_to_shaft(k_gen, n), twist_rotor),
                               strain(k_gen, n * twist_rotor), rtol=1e-14)


@pytest.mark.parametrize("j1, k1, k2, j2, n", [
    (4.0e6, 2.0e8, 5.0e5, 60.0, 50.0),   # rotor, low-speed shaft, high-speed shaft, generator
    (1.0, 3.0, 2.0, 5.0, 0.4),
])
def test_geared_frequency_against_original_system(j1, k1, k2, j2, n):
    w_eq = wecode.mechanics.geared_system_natural_frequency(j1, k1, k2, j2, n)
    w_orig, kc = _condensed_original_frequency(j1, k1, k2, j2, n)
    assert w_eq == pytest.approx(w_orig, rel=1e-10)
    # Integrate the original system from its vibration mode: it returns after one period.
    w2, vecs = linalg.eigh(kc, np.diag([j1, j2]))
    mode = vecs[:, np.argmax(w2)]
    mass = np.array([j1, j2])
    rhs = lambda t, y: np.concatenate([y[2:], -(kc @ y[:2]) / mass])
    period = 2 * np.pi / w_eq
    sol = integrate.solve_ivp(rhs, (0, period), np.concatenate([mode, [0, 0]]),
                              rtol=1e-11, atol=1e-13 * np.abs(mode).max())
    np.testing.assert_allclose(sol.y[:2, -1], mode, atol=1e-7 * np.abs(mode).max())


@pytest.mark.parametrize("call, name", [
    (lambda: wecode.mechanics.refer_to_shaft(-1.0, 2.0), "value"),
    (lambda: wecode.mechanics.refer_to_shaft(1.0, 0.0), "speed_ratio"),
    (lambda: wecode.mechanics.geared_system_natural_frequency(0.0, 1, 1, 1, 1), "inertia_1"),
    (lambda: wecode.mechanics.geared_system_natural_frequency(1, -1, 1, 1, 1), "stiffness_1"),
    (lambda: wecode.mechanics.geared_system_natural_frequency([1, 2], 1, 1, 1, [1, 2, 3]), "inertia_1"),
])
def test_referral_bad_input(call, name):
    with pytest.raises(ValueError, match=name):
        call()


@pytest.mark.bad_input("4.10", "4.11")
@pytest.mark.parametrize("call, name", [
    (lambda: wecode.mechanics.gear_output_torque(1.0, 0.0, 1.0), "speed_1"),
    (lambda: wecode.mechanics.gear_output_torque(1.0, 1.0, -1.0), "speed_2"),
    (lambda: wecode.mechanics.gear_output_speed(1.0, 0.0, 10.0), "teeth_1"),
    (lambda: wecode.mechanics.gear_output_speed(1.0, 10.0, -3.0), "teeth_2"),
    (lambda: wecode.mechanics.gear_output_speed([1.0, 2.0], [10.0, 20.0, 30.0], 5.0), "speed_1"),
])
def test_gears_bad_input(call, name):
    wecode.mechanics.gear_output_torque(1.0, 1.0, 1.0)
    wecode.mechanics.gear_output_speed(1.0, 1.0, 1.0)
    with pytest.raises(ValueError, match=name):
        call()
