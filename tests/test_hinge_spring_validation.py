"""The hinge-spring model of a real (elastic) blade: constants from its flap frequencies, then
the model's rotating frequency at other rotor speeds against a beam calculation."""
import numpy as np
import pytest
from scipy import optimize

import wecode
from wecode.validation import HODGES_RUTKOWSKI_MODE1

# Hodges, D. H., Rutkowski, M. J. (1981), Table 1: first flapwise frequency of a uniform
# rotating cantilever (source and units in wecode.validation.references).

# A blade of about 20 m: 1500 kg uniform, EI so that its first flap frequency at rest is about
# 1.3 times a rated speed of 3 rad/s.
LENGTH, MU, EI = 20.0, 75.0, 1.5e7


def test_ritz_reference_against_euler_and_published_values():
    # non-rotating: beta L is the first root of cos(x) cosh(x) = -1 (Euler-Bernoulli)
    x1 = optimize.brentq(lambda x: np.cos(x) * np.cosh(x) + 1, 1.0, 3.0, xtol=1e-14)
    w = wecode.hinge_spring.rotating_cantilever_flap_frequencies(1.0, 1.0, 1.0, 0.0)[0]
    assert w == pytest.approx(x1**2, rel=1e-9)
    speeds = np.array(list(HODGES_RUTKOWSKI_MODE1))
    got = wecode.hinge_spring.rotating_cantilever_flap_frequencies(1.0, 1.0, 1.0, speeds)[:, 0]
    np.testing.assert_allclose(got, list(HODGES_RUTKOWSKI_MODE1.values()), atol=6e-5)


@pytest.mark.equation("4.56", "4.58", "4.59", "4.60", "4.74")
def test_hinge_spring_model_tracks_rotating_beam():
    match_speed = 3.0
    w_nr, w_r = wecode.hinge_spring.rotating_cantilever_flap_frequencies(
        EI, MU, LENGTH, [0.0, match_speed])[:, 0]
    c = wecode.hinge_spring.hinge_spring_constants(MU * LENGTH, LENGTH, w_r, w_nr, match_speed)
    # a uniform cantilever stiffens more than a blade hinged on the axis: Z > 1, e > 0
    assert 0.05 < c.hinge_offset < 0.2
    speeds = np.linspace(0.5, 6.0, 12)
    beam = wecode.hinge_spring.rotating_cantilever_flap_frequencies(EI, MU, LENGTH, speeds)[:, 0]
    model = c.rotating_frequency(speeds)
    np.testing.assert_allclose(model, beam, rtol=0.01)
    # it is much better than the model without offset (4.56), which under-predicts
    no_offset = wecode.hinge_spring.rotating_flap_frequency(w_nr, speeds)
    assert np.max(np.abs(model / beam - 1)) < 0.25 * np.max(np.abs(no_offset / beam - 1))
    assert np.all(no_offset[speeds > 1] < beam[speeds > 1])


@pytest.mark.equation("4.56", "4.58", "4.59", "4.60", "4.74")
def test_hinge_spring_constants_from_myklestad_track_myklestad():
    # The validation: first flap frequencies of the rotating and non-rotating blade
    # from Myklestad's method (Section 4.3) -> e, K_beta, I_b -> the model's rotating frequency
    # at other rotor speeds against Myklestad's.
    stations = wecode.beams.uniform_beam_stations(EI, MU, LENGTH, 100)
    speeds = np.concatenate([[0.0, 3.0], np.linspace(0.5, 6.0, 12)])
    myk = wecode.beams.myklestad_frequencies(*stations, rotor_speed=speeds, n_modes=1)[:, 0]
    # Myklestad agrees with the independent Rayleigh-Ritz solution (first-order lumping error)
    ritz = wecode.hinge_spring.rotating_cantilever_flap_frequencies(EI, MU, LENGTH, speeds)[:, 0]
    np.testing.assert_allclose(myk, ritz, rtol=3e-3)
    c = wecode.hinge_spring.hinge_spring_constants(MU * LENGTH, LENGTH, myk[1], myk[0], 3.0)
    assert c.spring_constant / c.flap_inertia == pytest.approx(myk[0] ** 2, rel=1e-12)
    np.testing.assert_allclose(c.rotating_frequency(speeds[2:]), myk[2:], rtol=0.01)


@pytest.mark.equation("4.56", "4.58", "4.60")
def test_model_of_a_tapered_blade_tracks_myklestad():
    # A non-uniform blade: mass and stiffness falling towards the tip (station 1 at the tip),
    # root 1 m from the axis.
    n = 80
    x = (np.arange(n) + 0.5) / n                     # 0 at the tip, 1 at the root
    seg = LENGTH / n
    masses = MU * seg * (0.4 + 1.2 * x)
    ei = EI * (0.15 + 1.7 * x**3)
    stations = (masses, ei, np.full(n, seg))
    speeds = np.concatenate([[0.0, 2.5], np.linspace(0.5, 5.0, 10)])
    myk = wecode.beams.myklestad_frequencies(*stations, rotor_speed=speeds, n_modes=1,
                                             hub_radius=1.0)[:, 0]
    e = wecode.hinge_spring.hinge_offset(myk[1], myk[0], 2.5)
    assert 0 < e < 0.5
    c = wecode.hinge_spring.hinge_spring_constants(masses.sum(), LENGTH + 1.0, myk[1], myk[0], 2.5)
    model = c.rotating_frequency(speeds[2:])
    np.testing.assert_allclose(model, myk[2:], rtol=0.01)
    no_offset = wecode.hinge_spring.rotating_flap_frequency(myk[0], speeds[2:])
    assert np.max(np.abs(model / myk[2:] - 1)) < np.max(np.abs(no_offset / myk[2:] - 1))
