"""Section 4.4.2: the hinge-spring functions against kinematics, energy and time integration."""
import numpy as np
import pytest
from scipy import optimize

import wecode

G0 = 9.80665


def _frequency_from_zero_crossings(t, x):
    """Angular frequency from the mean spacing of the upward zero crossings (interpolated)."""
    s = np.sign(x)
    idx = np.nonzero((s[:-1] < 0) & (s[1:] >= 0))[0]
    tc = t[idx] - x[idx] * (t[idx + 1] - t[idx]) / (x[idx + 1] - x[idx])
    return 2 * np.pi / np.mean(np.diff(tc))


# --- element forces and moments, from vectors in the rotating frame --------------------------
# x'' along the unflapped blade, z'' the rotor axis (downwind), y'' = z'' x x''. Flapping by beta
# turns the blade from x'' towards z'' (a rotation about -y''), so a moment about +y''
# restores: M = (p x F) . y''.

def _element(r, beta):
    return r * np.array([np.cos(beta), 0.0, np.sin(beta)])


@pytest.mark.equation("4.62", "4.63")
def test_centrifugal_force_and_moment_from_vectors():
    omega_vec = np.array([0.0, 0.0, 2.3])
    for r, beta, dm in [(5.0, 0.1, 3.0), (17.0, -0.4, 1.5), (30.0, 1.2, 0.2)]:
        p = _element(r, beta)
        f = -dm * np.cross(omega_vec, np.cross(omega_vec, p))   # centrifugal force
        assert wecode.hinge_spring.centrifugal_force(r, beta, 2.3, dm) == pytest.approx(np.linalg.norm(f))
        assert wecode.hinge_spring.centrifugal_moment(r, beta, 2.3, dm) == pytest.approx(np.cross(p, f)[1])


@pytest.mark.equation("4.64", "4.65")
def test_gravity_force_and_moment_from_vectors():
    # Gravity points down the tower (+X'); the blade at azimuth psi points along
    # cos(psi) X' + sin(psi) Y', so in the rotating frame gravity is g (cos psi, -sin psi, 0).
    for r, beta, psi, dm in [(6.0, 0.2, 0.0, 2.0), (12.0, 0.3, 2.0, 1.0), (20.0, -0.1, 4.0, 0.5)]:
        f = dm * G0 * np.array([np.cos(psi), -np.sin(psi), 0.0])
        assert wecode.hinge_spring.gravity_force(psi, dm) == pytest.approx(f[0])
        assert wecode.hinge_spring.gravity_moment(r, beta, psi, dm) == pytest.approx(
            np.cross(_element(r, beta), f)[1])


@pytest.mark.equation("4.66", "4.67")
def test_spring_and_inertial_moments_from_energy_and_kinematics():
    k = 4.0e5
    # spring: moment = d/dbeta of the strain energy K beta^2/2 (central difference)
    for beta in (0.05, -0.2):
        h = 1e-6
        energy = [0.5 * k * (beta + d) ** 2 for d in (h, -h)]
        assert wecode.hinge_spring.spring_moment(k, beta) == pytest.approx((energy[0] - energy[1]) / (2 * h))
    # inertia: the element's acceleration for beta(t) = beta0 + bdd t^2/2 at t = 0 by finite
    # differences of its position; moment of the inertia force about the hinge
    r, dm, beta0, bdd = 14.0, 2.0, 0.3, 1.7
    h = 1e-4
    pos = [_element(r, beta0 + 0.5 * bdd * t**2) for t in (-h, 0.0, h)]
    acc = (pos[0] - 2 * pos[1] + pos[2]) / h**2
    assert wecode.hinge_spring.inertial_moment(r, bdd, dm) == pytest.approx(
        -np.cross(pos[1], dm * acc)[1], rel=1e-6)


@pytest.mark.equation("4.52", "4.53", "4.62", "4.63")
def test_centrifugal_restoring_moment_from_potential():
    # The centrifugal potential of the rotating frame, V = -Omega^2/2 int (r cos beta)^2 dm;
    # the restoring moment is -dV/dbeta, numerically.
    r, dm = wecode.hinge_spring.uniform_blade_elements(900.0, 15.0)
    omega = 3.0
    ib = float(np.sum(r**2 * dm))
    for beta in (0.01, 0.3, 1.0):
        h = 1e-6
        v = [-0.5 * omega**2 * np.sum((r * np.cos(beta + d)) ** 2 * dm) for d in (h, -h)]
        assert wecode.hinge_spring.centrifugal_flap_moment(beta, omega, r=r, dm=dm) == pytest.approx(
            -(v[0] - v[1]) / (2 * h), rel=1e-6)
    # small angle (4.53): the acceleration tends to -Omega^2 beta
    beta = 1e-5
    assert wecode.hinge_spring.centrifugal_flap_moment(beta, omega, r=r, dm=dm) / ib == pytest.approx(
        wecode.hinge_spring.flap_acceleration(beta, 0.0, omega, 0.0), rel=1e-9)
    assert wecode.hinge_spring.flap_acceleration(beta, 0.0, omega, 0.0) == pytest.approx(-omega**2 * beta)


@pytest.mark.equation("4.48", "4.49", "4.60")
def test_nonrotating_spring_blade_oscillates_at_sqrt_k_over_i():
    ib = wecode.hinge_spring.uniform_blade_flap_inertia(1200.0, 18.0)
    k = wecode.hinge_spring.flap_spring_constant(6.0, ib)
    wnr = wecode.hinge_spring.nonrotating_flap_frequency(k, ib)
    res = wecode.hinge_spring.simulate_flapping(0.02, 0.0, k / ib, t_end=10.0, n_points=4001)
    # the exact solution of (4.48) with beta(0) = 0.02, beta'(0) = 0
    np.testing.assert_allclose(res.beta, 0.02 * np.cos(6.0 * res.t), atol=1e-9)
    assert wnr == pytest.approx(6.0, rel=1e-14)
    assert _frequency_from_zero_crossings(res.t, res.beta) == pytest.approx(wnr, rel=1e-5)
    # (4.48): the function is the right side of the simulated equation
    np.testing.assert_allclose(wecode.hinge_spring.flap_acceleration(res.beta, 0.0, 0.0, k / ib),
                               -36.0 * res.beta, rtol=1e-14)


@pytest.mark.equation("4.53", "4.54", "4.55", "4.56")
def test_rotating_blade_frequencies_by_time_integration():
    omega = 2.5
    # no spring, no offset: omega = Omega (4.54)
    res = wecode.hinge_spring.simulate_flapping(0.01, omega, 0.0, revolutions=20)
    assert _frequency_from_zero_crossings(res.t, res.beta) == pytest.approx(
        wecode.hinge_spring.rotating_flap_frequency(0.0, omega), rel=1e-5)
    assert wecode.hinge_spring.rotating_flap_frequency(0.0, omega) == omega
    # spring and rotation: omega_R^2 = omega_NR^2 + Omega^2 (4.55, 4.56)
    res = wecode.hinge_spring.simulate_flapping(0.01, omega, 4.0**2, revolutions=20)
    measured = _frequency_from_zero_crossings(res.t, res.beta)
    assert measured == pytest.approx(wecode.hinge_spring.rotating_flap_frequency(4.0, omega), rel=1e-5)
    assert measured**2 == pytest.approx(16.0 + omega**2, rel=2e-5)


@pytest.mark.equation("4.75", "4.61", "4.56", "4.74")
def test_offset_blade_without_gravity_oscillates_at_model_frequency():
    omega, wnr = 2.0, 3.5
    for e in (0.05, 0.15):
        eps = wecode.hinge_spring.offset_term(e)
        res = wecode.hinge_spring.simulate_flapping([0.005, 0.02], omega, wnr**2, eps, revolutions=20)
        for j in range(2):
            f = _frequency_from_zero_crossings(res.t, res.beta[:, j])
            assert f == pytest.approx(np.sqrt(omega**2 * (1 + eps) + wnr**2), rel=1e-5)
            assert f == pytest.approx(wecode.hinge_spring.rotating_flap_frequency(wnr, omega, eps), rel=1e-5)
        # linear: the response scales with the initial angle
        np.testing.assert_allclose(res.beta[:, 1], 4 * res.beta[:, 0], rtol=1e-6, atol=1e-12)


@pytest.mark.equation("4.75")
def test_gravity_keeps_response_bounded_with_1p_sidebands():
    # A realistic blade: R = 20 m, e = 0.05, Omega = 3 rad/s (29 rpm), omega_NR = 1.3 Omega.
    omega = 3.0
    c = wecode.hinge_spring.hinge_spring_constants(1500.0, 20.0, np.sqrt((1.3 * omega) ** 2 + 1.1 * omega**2),
                                                   1.3 * omega, omega)
    assert 0 < c.gravity_term < 0.1 * omega**2          # G is small against Omega^2
    revs = 64
    res = wecode.hinge_spring.simulate_flapping(0.02, omega, c.spring_term, c.offset_term, c.gravity_term,
                                                revolutions=revs, points_per_revolution=64)
    assert np.max(np.abs(res.beta)) < 0.03               # bounded, no parametric growth
    # spectrum: peaks at omega_0 and omega_0 +- Omega (sidebands from the cos(psi) modulation)
    w0 = float(c.rotating_frequency(omega))
    beta = res.beta[:-1] * np.hanning(res.beta.size - 1)
    spec = np.abs(np.fft.rfft(beta))
    freq = 2 * np.pi * np.fft.rfftfreq(beta.size, res.t[1] - res.t[0])
    df = freq[1]

    def peak_near(w):
        sel = np.abs(freq - w) < 3 * df
        return freq[sel][np.argmax(spec[sel])], spec[sel].max()

    main_w, main_a = peak_near(w0)
    assert main_w == pytest.approx(w0, abs=1.5 * df)
    background = np.median(spec)
    for side in (w0 - omega, w0 + omega):
        w, a = peak_near(side)
        assert w == pytest.approx(side, abs=1.5 * df)
        assert a > 20 * background and a < main_a
    # without gravity there are no sidebands
    res0 = wecode.hinge_spring.simulate_flapping(0.02, omega, c.spring_term, c.offset_term, 0.0,
                                                 revolutions=revs, points_per_revolution=64)
    spec0 = np.abs(np.fft.rfft(res0.beta[:-1] * np.hanning(res0.beta.size - 1)))
    sel = np.abs(freq - (w0 + omega)) < 3 * df
    assert spec0[sel].max() < 0.05 * spec[sel].max()


@pytest.mark.equation("4.72", "4.73")
def test_linear_matches_nonlinear_at_small_beta_and_departs_at_large_beta():
    omega, k = 2.5, 9.0
    small_lin = wecode.hinge_spring.simulate_flapping(0.01, omega, k, gravity_term=0.6, revolutions=5)
    small_non = wecode.hinge_spring.simulate_flapping(0.01, omega, k, gravity_term=0.6, revolutions=5,
                                                      nonlinear=True)
    assert np.max(np.abs(small_lin.beta - small_non.beta)) < 1e-3 * 0.01   # 0.1 %
    big_lin = wecode.hinge_spring.simulate_flapping(0.8, omega, k, gravity_term=0.6, revolutions=5)
    big_non = wecode.hinge_spring.simulate_flapping(0.8, omega, k, gravity_term=0.6, revolutions=5,
                                                    nonlinear=True)
    assert np.max(np.abs(big_lin.beta - big_non.beta)) > 0.1
    # sin(b)cos(b) < b: the nonlinear blade is softer, oscillates more slowly
    f_lin = _frequency_from_zero_crossings(big_lin.t, big_lin.beta)
    f_non = _frequency_from_zero_crossings(big_non.t, big_non.beta)
    assert f_non < f_lin
    # and the functions themselves agree to O(beta^3)
    b = np.array([1e-3, 1e-2])
    diff = np.abs(wecode.hinge_spring.flap_acceleration_nonlinear(b, 0.3, omega, k, 0.1, 0.6)
                  - wecode.hinge_spring.flap_acceleration(b, 0.3, omega, k, 0.1, 0.6))
    assert diff[1] / diff[0] == pytest.approx(1000, rel=0.01)


@pytest.mark.equation("4.57", "4.58", "4.59", "4.60", "4.74")
def test_hinge_spring_constants_reproduce_both_frequencies():
    m, big_r, omega, wnr, wr = 2000.0, 25.0, 2.0, 4.0, 4.9
    c = wecode.hinge_spring.hinge_spring_constants(m, big_r, wr, wnr, omega)
    z = wecode.hinge_spring.rotational_stiffening_ratio(wr, wnr, omega)
    # e is the root of Z = 1 + eps(e), found here by bracketing
    e_root = optimize.brentq(lambda e: 1 + wecode.hinge_spring.offset_term(e) - z, 0.0, 0.99, xtol=1e-15)
    assert c.hinge_offset == pytest.approx(e_root, rel=1e-12)
    assert c.hinge_offset == pytest.approx(wecode.hinge_spring.hinge_offset_from_ratio(z), rel=1e-15)
    assert np.sqrt(c.spring_constant / c.flap_inertia) == pytest.approx(wnr, rel=1e-14)
    assert c.rotating_frequency(omega) == pytest.approx(wr, rel=1e-14)
    assert c.rotating_frequency(0.0) == pytest.approx(wnr, rel=1e-14)
    r, dm = wecode.hinge_spring.uniform_blade_elements(m, big_r, c.hinge_offset)
    assert c.flap_inertia == pytest.approx(np.sum(r**2 * dm), rel=1e-13)
    assert c.gravity_term == pytest.approx(G0 * wecode.hinge_spring.first_mass_moment(r, dm)
                                           / c.flap_inertia, rel=1e-13)
    # Z = 1 means no offset (4.56 holds); Z != 1 for a real blade (4.57)
    assert wecode.hinge_spring.hinge_offset(np.sqrt(wnr**2 + omega**2), wnr, omega) == pytest.approx(0.0,
                                                                                      abs=1e-15)


@pytest.mark.equation("4.76")
def test_yaw_moment_from_numerical_kinematics_and_forced_response():
    # The element at r on the unflapped blade, rotor turning at Omega, nacelle yawing at q
    # about X'; its earth-frame acceleration by finite differences, resolved on Z'.
    q, omega, r = 0.08, 2.2, 10.0

    def pos(t):
        c, s = np.cos(q * t), np.sin(q * t)
        rot = np.array([[1, 0, 0], [0, c, -s], [0, s, c]])
        return rot @ (r * np.array([np.cos(omega * t), np.sin(omega * t), 0.0])), rot

    for t0 in (0.0, 0.4, 1.3):
        h = 1e-4
        acc = (pos(t0 + h)[0] - 2 * pos(t0)[0] + pos(t0 - h)[0]) / h**2
        a_z = (pos(t0)[1].T @ acc)[2]
        # moment of the inertia force -a_z dm about the hinge, per unit r^2 dm (I_b = 1)
        assert wecode.hinge_spring.yaw_gyroscopic_moment(q, omega, azimuth=omega * t0,
                                                         flap_inertia=1.0) == pytest.approx(
            -a_z / r, rel=1e-5)
    # forced response: with a steady yaw rate the blade settles on a 1P cosine response of
    # amplitude 2 q Omega / (omega_0^2 - Omega^2) (undamped, so it adds to the free motion)
    k = 16.0
    res = wecode.hinge_spring.simulate_flapping(0.0, omega, k, yaw_rate=q, revolutions=10,
                                                beta_rate0=0.0)
    w0 = np.sqrt(k + omega**2)
    amp = 2 * q * omega / (w0**2 - omega**2)
    particular = -amp * np.cos(res.azimuth)
    free = amp * np.cos(w0 * res.t)   # makes beta(0) = 0
    np.testing.assert_allclose(res.beta, particular + free, atol=1e-8)


def test_bad_input_names_the_parameter_and_why():
    with pytest.raises(ValueError, match="rotor_speed must be > 0"):
        wecode.hinge_spring.hinge_offset(3.0, 2.0, 0.0)
    with pytest.raises(ValueError, match="rotor_speed must be > 0"):
        wecode.hinge_spring.rotational_stiffening_ratio(3.0, 2.0, -1.0)
    with pytest.raises(ValueError, match="omega_rotating.*negative hinge offset"):
        wecode.hinge_spring.hinge_offset(2.1, 2.0, 1.0)
    with pytest.raises(ValueError, match="omega_rotating.*negative hinge offset"):
        wecode.hinge_spring.hinge_spring_constants(1000.0, 20.0, 2.1, 2.0, 1.0)
    with pytest.raises(ValueError, match="z must be >= 1"):
        wecode.hinge_spring.hinge_offset_from_ratio(0.5)
    assert wecode.hinge_spring.hinge_offset_from_ratio(1.0) == 0.0
    with pytest.raises(ValueError, match="blade_mass"):
        wecode.hinge_spring.hinge_spring_constants(-1.0, 20.0, 3.0, 2.0, 1.5)
    with pytest.raises(ValueError, match="radius"):
        wecode.hinge_spring.hinge_spring_constants(1000.0, -20.0, 3.0, 2.0, 1.5)
    with pytest.raises(ValueError, match="rotor_speed"):
        wecode.hinge_spring.hinge_spring_constants(1000.0, 20.0, 3.0, 2.0, 0.0)
    with pytest.raises(ValueError, match="hinge_offset"):
        wecode.hinge_spring.offset_term(1.0)
    with pytest.raises(ValueError, match="blade_mass"):
        wecode.hinge_spring.uniform_blade_flap_inertia(-5.0, 10.0)
    with pytest.raises(ValueError, match="rotor_speed must be > 0"):
        wecode.hinge_spring.simulate_flapping(0.1, 0.0, 4.0)
    with pytest.raises(ValueError, match="spring_term"):
        wecode.hinge_spring.flap_acceleration(0.1, 0.0, 1.0, -1.0)
