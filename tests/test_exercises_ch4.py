"""The numeric answers of the Chapter 4 exercises (book pages and classroom notebooks).

Each test recomputes an exercise's answer by calling the package directly, independently of
the page, and compares it with the number the worked solution states; where it can, it also
checks the answer against a hand calculation (closed form, scaling law) so that a change in the
package that moved the answer would fail here before a reader saw a wrong solution.
"""
import numpy as np
import pytest
from scipy.optimize import brentq

import wecode

RPM = 2 * np.pi / 60


# --- 4.3.1 Selected topics from basic mechanics -----------------------------------------------

def test_ex_4_3_1_1_root_moment_and_stress():
    m_root = wecode.mechanics.max_bending_moment_uniform_load(800.0, 30.0)
    assert m_root == pytest.approx(800.0 * 30.0**2 / 2)          # 360 kN m
    assert m_root / 1e3 == pytest.approx(360.0)
    assert wecode.mechanics.max_bending_stress(m_root, 0.5, 5e-3) / 1e6 == pytest.approx(36.0)


def test_ex_4_3_1_2_longer_blade():
    base = wecode.mechanics.max_bending_moment_uniform_load(800.0, 30.0)
    assert wecode.mechanics.max_bending_moment_uniform_load(800.0, 45.0) / base == pytest.approx(2.25)
    assert wecode.mechanics.max_bending_moment_uniform_load(800.0 / 1.5, 45.0) / base == pytest.approx(1.5)


def test_ex_4_3_1_3_gearbox_ratio_and_torsional_mode():
    n_old, n_new = 1800.0 / 20.0, 1500.0 / 20.0
    assert n_new == pytest.approx(75.0)
    assert wecode.mechanics.refer_to_shaft(60.0, n_new) == pytest.approx(3.375e5)
    w_old = wecode.mechanics.geared_system_natural_frequency(4e6, 2e8, 1.5e5, 60.0, n_old)
    w_new = wecode.mechanics.geared_system_natural_frequency(4e6, 2e8, 1.5e5, 60.0, n_new)
    assert round(w_old, 2) == pytest.approx(19.91)
    assert round(w_new, 2) == pytest.approx(22.79)
    # The solution's explanation: K_eq falls about 6 %, the inertia bracket grows about 39 %.
    def keq(n):
        return 2e8 * n**2 * 1.5e5 / (2e8 + n**2 * 1.5e5)

    def bracket(n):
        return 1 / 4e6 + 1 / (n**2 * 60.0)

    assert 1 - keq(n_new) / keq(n_old) == pytest.approx(0.06, abs=0.01)
    assert bracket(n_new) / bracket(n_old) - 1 == pytest.approx(0.39, abs=0.01)


def test_ex_4_3_1_4_yaw_rate_limit():
    omega = 20 * RPM
    q_max = wecode.mechanics.precession_rate(5e5, 1.0, 4e6, omega)
    assert q_max == pytest.approx(5e5 / (4e6 * omega))
    assert np.rad2deg(q_max) == pytest.approx(3.42, abs=0.005)
    assert wecode.mechanics.gyroscopic_moment(4e6, omega, q_max) == pytest.approx(5e5)


# --- 4.3.2.1 Single degree of freedom systems -------------------------------------------------

def test_ex_4_3_2_1_1_tower_top_mass():
    wn = wecode.vibrations.undamped_natural_frequency(8e4, 1.2e6)
    assert wn == pytest.approx(np.sqrt(15.0))
    assert wn / (2 * np.pi) == pytest.approx(0.616, abs=5e-4)
    assert wecode.vibrations.critical_damping(8e4, 1.2e6) == pytest.approx(6.20e5, rel=1e-3)


def test_ex_4_3_2_1_2_resonance_and_far_above():
    assert wecode.vibrations.amplitude_ratio(1.0, 0.02) == pytest.approx(25.0)
    assert np.rad2deg(wecode.vibrations.phase_angle(1.0, 0.02)) == pytest.approx(90.0)
    assert wecode.vibrations.amplitude_ratio(3.0, 0.02) == pytest.approx(1 / 8, rel=2e-3)
    assert np.rad2deg(wecode.vibrations.phase_angle(3.0, 0.02)) == pytest.approx(179.1, abs=0.05)


def test_ex_4_3_2_1_3_damping_for_amplification_four():
    xi = brentq(lambda z: wecode.vibrations.amplitude_ratio(0.9, z) - 4.0, 1e-4, 0.5)
    assert xi == pytest.approx(np.sqrt(1 / 16 - 0.19**2) / 1.8)    # by hand
    assert xi == pytest.approx(0.0903, abs=1e-4)
    assert wecode.vibrations.amplitude_ratio(0.9, 0.0) == pytest.approx(1 / 0.19)


def test_ex_4_3_2_1_4_cycles_to_halve():
    wn = wecode.vibrations.undamped_natural_frequency(2.5, 400.0)
    cycles = []
    for z in (0.005, 0.02, 0.05):
        wd = wecode.vibrations.damped_natural_frequency(wn, z)
        cycles.append(np.log(2) / (z * wn) * wd / (2 * np.pi))
    np.testing.assert_allclose(cycles, [22.06, 5.51, 2.20], atol=0.006)
    # Independent: the decaying response itself halves its peaks after that many cycles.
    t = np.linspace(0.0, 60.0 / wn * 2 * np.pi, 200001)
    x = wecode.vibrations.damped_free_response(t, 2.5, 400.0, 0.05 * wecode.vibrations.critical_damping(2.5, 400.0),
                                               1.0)
    peaks = np.flatnonzero((x[1:-1] > x[:-2]) & (x[1:-1] > x[2:])) + 1
    ratio_per_cycle = x[peaks[1]] / x[peaks[0]]
    assert np.log(0.5) / np.log(ratio_per_cycle) == pytest.approx(cycles[2], rel=1e-3)


# --- 4.3.2.2 Vibration of cantilevered beams --------------------------------------------------

def test_ex_4_3_2_2_1_uniform_blade():
    w = wecode.beams.cantilever_frequencies(1.5e7, 75.0, 20.0, 3)
    np.testing.assert_allclose(w, np.array([3.5160, 22.0345, 61.6972]) * np.sqrt(2e5) / 400,
                               rtol=2e-5)
    assert w[0] == pytest.approx(3.931, abs=5e-4)


def test_ex_4_3_2_2_2_taller_tower():
    short = wecode.beams.cantilever_frequencies(2.0e10, 1500.0, 30.0, 3)
    tall = wecode.beams.cantilever_frequencies(2.0e10, 1500.0, 40.0, 3)
    np.testing.assert_allclose(tall / short, 0.5625)


def test_ex_4_3_2_2_3_height_for_one_hertz():
    f30 = wecode.beams.cantilever_frequencies(2.0e10, 1500.0, 30.0, 1)[0] / (2 * np.pi)
    assert f30 == pytest.approx(2.270, abs=5e-4)
    height = 30.0 * np.sqrt(f30)
    assert height == pytest.approx(45.2, abs=0.05)
    f = wecode.beams.cantilever_frequencies(2.0e10, 1500.0, height, 1)[0] / (2 * np.pi)
    assert f == pytest.approx(1.0)


def test_ex_4_3_2_2_4_centrifugal_stiffening_by_mode():
    from wecode.beams.figures import EXAMPLE_BLADE

    stations = wecode.beams.tapered_beam_stations(**EXAMPLE_BLADE, n_masses=100)
    pair = wecode.beams.myklestad_frequencies(*stations, np.array([0.0, 3.0]), 3)
    gain = 100 * (pair[1] / pair[0] - 1)
    np.testing.assert_allclose(gain, [19.70, 4.12, 1.61], atol=0.01)
    assert gain[0] > gain[1] > gain[2]
    # The solution's explanation: the added stiffness K Omega^2, K = (w^2 - w0^2)/Omega^2,
    # grows with the mode (about 1.2, 5.2, 12.5), but much more slowly than w0^2 does.
    k = (pair[1] ** 2 - pair[0] ** 2) / 9.0
    np.testing.assert_allclose(k, [1.25, 5.16, 12.52], atol=0.01)
    assert np.all(np.diff(k) > 0) and np.all(np.diff(k / pair[0] ** 2) < 0)


# --- 4.4.1 Loads in an ideal rotor ------------------------------------------------------------

def test_ex_4_4_1_1_loads_of_a_40_m_rotor():
    thrust = wecode.loads.rotor_thrust(11.0, 40.0)
    assert thrust == pytest.approx(8 / 9 * 0.5 * 1.225 * np.pi * 40.0**2 * 11.0**2)
    assert thrust / 1e3 == pytest.approx(331.1, abs=0.05)
    moment = wecode.loads.root_flap_moment(thrust, 40.0, 3)
    assert moment / 1e6 == pytest.approx(2.943, abs=5e-4)
    assert wecode.loads.root_flap_shear(thrust, 3) / 1e3 == pytest.approx(110.4, abs=0.05)
    sigma = wecode.loads.root_flap_stress(moment, 1.1, np.pi * 2.2**3 * 0.05 / 8)
    assert sigma / 1e6 == pytest.approx(15.5, abs=0.05)


def test_ex_4_4_1_2_two_blades():
    three = wecode.loads.ideal_rotor_loads(11.0, 40.0, 7.0, 3)
    two = wecode.loads.ideal_rotor_loads(11.0, 40.0, 7.0, 2)
    assert two["thrust"] == pytest.approx(three["thrust"])
    assert two["torque"] == pytest.approx(three["torque"])
    assert two["flap_moment"] / three["flap_moment"] == pytest.approx(1.5)
    assert two["edgewise_moment"] / three["edgewise_moment"] == pytest.approx(1.5)


def test_ex_4_4_1_3_faster_rotor():
    slow = wecode.loads.ideal_rotor_loads(11.0, 40.0, 7.0, 3)
    fast = wecode.loads.ideal_rotor_loads(11.0, 40.0, 10.0, 3)
    assert fast["rotor_speed"] / slow["rotor_speed"] == pytest.approx(10 / 7)
    assert fast["flap_moment"] == pytest.approx(slow["flap_moment"])
    for key in ("torque", "edgewise_moment", "edgewise_shear"):
        assert fast[key] / slow[key] == pytest.approx(0.7)


# --- 4.4.2 The linearized hinge-spring blade model --------------------------------------------

BIG = dict(blade_mass=9000.0, radius=40.0, omega_rotating=3.0, omega_nonrotating=2.5,
           rotor_speed=1.6)


def _big():
    return wecode.hinge_spring.hinge_spring_constants(*BIG.values())


def test_ex_4_4_2_1_matching_a_40_m_blade():
    z = wecode.hinge_spring.rotational_stiffening_ratio(3.0, 2.5, 1.6)
    assert z == pytest.approx((9.0 - 6.25) / 2.56)
    assert z == pytest.approx(1.074, abs=5e-4)
    c = _big()
    assert c.hinge_offset == pytest.approx(2 * (z - 1) / (3 + 2 * (z - 1)))
    assert c.hinge_offset == pytest.approx(0.047, abs=5e-4)
    assert c.offset_term == pytest.approx(z - 1)
    assert c.flap_inertia == pytest.approx(9000.0 * 40.0**2 / 3 * (1 - c.hinge_offset) ** 2)
    assert c.spring_constant == pytest.approx(2.5**2 * c.flap_inertia)


def test_ex_4_4_2_2_offset_raises_the_frequency():
    c = _big()
    with_offset = c.rotating_frequency(2.2)
    on_axis = wecode.hinge_spring.rotating_flap_frequency(2.5, 2.2)
    assert with_offset == pytest.approx(np.sqrt(6.25 + 2.2**2 * (1 + c.offset_term)))
    assert 100 * (with_offset / on_axis - 1) == pytest.approx(1.6, abs=0.05)


def test_ex_4_4_2_3_yaw_rate_for_one_meganewton_metre():
    c = _big()
    q = 1e6 / (2 * 1.6 * c.flap_inertia)
    assert abs(wecode.hinge_spring.yaw_gyroscopic_moment(q, 1.6, azimuth=0.0,
                                                         flap_inertia=c.flap_inertia)) == pytest.approx(1e6)
    assert np.rad2deg(q) == pytest.approx(4.11, abs=0.01)


def test_ex_4_4_2_4_spring_for_2p():
    c = _big()
    w_nr = 1.6 * np.sqrt(3.0 - c.offset_term)
    assert wecode.hinge_spring.rotating_flap_frequency(w_nr, 1.6, c.offset_term) == pytest.approx(3.2)
    assert w_nr == pytest.approx(2.74, abs=0.005)
    assert (w_nr / 2.5) ** 2 == pytest.approx(1.20, abs=0.005)
