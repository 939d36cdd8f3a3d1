"""Section 4.3.1.5: Eqs. (4.12)-(4.14), checked against the rate of change of a numerically
rotated angular momentum vector and the bicycle-wheel example of Figure 4.3."""
import numpy as np
import pytest
import sympy as sp
from scipy.spatial.transform import Rotation

import wecode
from wecode.derivations import gyroscopic_precession


def _numerical_dhdt(j, spin_vec, prec_vec, dt=1e-5):
    # Carry H = J*spin round the precession axis by +-dt with a rotation (Rodrigues) and take
    # the central difference.
    h = j * np.asarray(spin_vec, float)
    rot = lambda s: Rotation.from_rotvec(np.asarray(prec_vec, float) * s).apply(h)
    return (rot(dt) - rot(-dt)) / (2 * dt)


def test_derivation_moment_is_cross_product():
    d = gyroscopic_precession()
    assert sp.simplify(d.moment - d.cross_product) == sp.zeros(3, 1)
    j, om, w = d.symbols["J"], d.symbols["Omega"], d.symbols["omega"]
    assert sp.simplify(d.magnitude - j * om * w) == 0


@pytest.mark.equation("4.14")
def test_moment_vector_is_rate_of_rotated_momentum():
    rng = np.random.default_rng(14)
    for _ in range(5):
        spin, prec = rng.normal(size=3) * 30, rng.normal(size=3)
        j = rng.uniform(1e3, 1e6)
        np.testing.assert_allclose(wecode.mechanics.gyroscopic_moment_vector(prec, j, spin),
                                   _numerical_dhdt(j, spin, prec), rtol=1e-8,
                                   atol=1e-8 * j * np.linalg.norm(spin) * np.linalg.norm(prec))


@pytest.mark.equation("4.12", "4.13", "4.14")
def test_bicycle_wheel_of_figure_4_3():
    # Axle along +x from the string, spin about +x (counter-clockwise seen from the free end),
    # weight W down at arm a.  The moment of the weight about the string is a x (-W z) = W a y;
    # the wheel precesses about +z (counter-clockwise seen from above) at W a/(J Omega).
    j, spin, weight, arm = 0.12, 40.0, 25.0, 0.15
    omega = wecode.mechanics.precession_rate(weight, arm, j, spin)
    moment_weight = np.cross([arm, 0, 0], [0, 0, -weight])
    m = wecode.mechanics.gyroscopic_moment_vector([0, 0, omega], j, [spin, 0, 0])
    np.testing.assert_allclose(m, moment_weight, atol=1e-12)
    assert wecode.mechanics.gyroscopic_moment(j, spin, omega) == pytest.approx(weight * arm, rel=1e-14)


@pytest.mark.equation("4.12", "4.14")
def test_yawing_rotor_moment_magnitude():
    # Yaw (about vertical z) a rotor spinning about horizontal x: perpendicular axes, so the
    # vector magnitude equals the scalar J Omega omega.
    j, spin, yaw = np.array([1e6, 4e6]), 2.0, np.array([0.01, 0.05])
    vec = wecode.mechanics.gyroscopic_moment_vector(np.stack([0 * yaw, 0 * yaw, yaw], -1), j,
                                                    np.array([spin, 0, 0]))
    np.testing.assert_allclose(np.linalg.norm(vec, axis=-1), wecode.mechanics.gyroscopic_moment(j, spin, yaw))


@pytest.mark.bad_input("4.12", "4.13", "4.14")
@pytest.mark.parametrize("call, name", [
    (lambda: wecode.mechanics.gyroscopic_moment(0.0, 1.0, 1.0), "polar_inertia"),
    (lambda: wecode.mechanics.gyroscopic_moment(1.0, -1.0, 1.0), "spin_speed"),
    (lambda: wecode.mechanics.precession_rate(1.0, 0.0, 1.0, 1.0), "arm"),
    (lambda: wecode.mechanics.precession_rate(1.0, 1.0, 1.0, 0.0), "spin_speed"),
    (lambda: wecode.mechanics.precession_rate(-1.0, 1.0, 1.0, 1.0), "weight"),
    (lambda: wecode.mechanics.gyroscopic_moment_vector([0, 1], 1.0, [1, 0, 0]), "precession_rate"),
    (lambda: wecode.mechanics.gyroscopic_moment_vector([0, 0, 1], -1.0, [1, 0, 0]), "polar_inertia"),
])
def test_gyroscope_bad_input(call, name):
    wecode.mechanics.gyroscopic_moment(1.0, 1.0, 1.0)
    wecode.mechanics.precession_rate(1.0, 1.0, 1.0, 1.0)
    wecode.mechanics.gyroscopic_moment_vector([0, 0, 1], 1.0, [1, 0, 0])
    with pytest.raises(ValueError, match=name):
        call()
