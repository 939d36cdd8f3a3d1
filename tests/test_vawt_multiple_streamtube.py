"""Section 3.14.2.2: multiple stream tube theory, Eqs. (3.175)-(3.178), and its solver."""
import numpy as np
import pytest

import wecode
from wecode import vawt
from wecode.derivations import vawt_streamtube_derivation



def _s809_osu():
    """S809 measured at OSU, clean, Re = 0.75e6 (NREL/TP-500-29955 Table A-6), packaged.

    ``wecode.hawt.nrel_phase_vi_polar("osu")``: C_d is the wake-rake drag where the report has it and
    the pressure drag elsewhere; as a ``wecode.Airfoil`` it is held constant beyond the measured
    range, -20.1 to 26.2 deg.
    """
    t = wecode.hawt.nrel_phase_vi_polar("osu")
    return wecode.Airfoil(t["alpha_deg"].to_numpy(), t["cl"].to_numpy(), t["cd"].to_numpy(),
                          name="S809 OSU measured")


LINEAR = vawt.SymmetricLinearAirfoil(2 * np.pi, 0.0)
STALL = vawt.SymmetricLinearAirfoil(2 * np.pi, 0.01, alpha_stall_deg=12.0)


@pytest.mark.equation("3.175", "3.154")
def test_tube_momentum_forces_add_up_to_the_single_tube():
    radius, u, a = 2.0, 9.0, 0.2
    phi, dphi = vawt.tube_azimuths(400)
    total = np.sum(vawt.streamtube_momentum_force(phi, dphi, radius, u, a))
    # the tubes cover the width 2R: a uniform a gives the single stream tube force (3.154)
    assert total == pytest.approx(vawt.momentum_streamwise_force(radius, u, a), rel=1e-5)


@pytest.mark.equation("3.176", "3.155")
def test_tube_blade_forces_add_up_to_the_whole_revolution():
    u, lam, a, blades, chord = 8.0, 3.0, 0.15, 3, 0.2
    edges = np.linspace(-np.pi / 2, np.pi / 2, 13)[:-1]
    dphi = np.pi / 12
    total = np.sum(vawt.streamtube_blade_force(edges, dphi, u, lam, a, blades, chord, LINEAR,
                                               n_gauss=12))
    # two passes per tube (factor 2 of 3.176) = both halves of the circle, for a symmetric
    # airfoil: the full-revolution integral (3.155)
    full = vawt.blade_element_streamwise_force(u, lam, a, blades, chord, LINEAR, n_azimuth=512)
    assert total == pytest.approx(full, rel=1e-10)


@pytest.mark.equation("3.177", "3.176")
def test_one_point_rule_converges_to_the_integral_at_first_order():
    u, lam, a, blades, chord = 8.0, 3.0, 0.15, 3, 0.2
    phi0 = 0.3
    errs = []
    for dphi in (0.2, 0.1, 0.05, 0.025):
        exact = vawt.streamtube_blade_force(phi0, dphi, u, lam, a, blades, chord, LINEAR)
        est = 2 * blades / (2 * np.pi) * vawt.blade_pass_force_estimate(
            phi0, dphi, u, lam, a, chord, LINEAR)
        errs.append(abs(est - exact) / exact)
    ratios = np.array(errs[:-1]) / np.array(errs[1:])
    # O(Δφ) at the interval's lower end: halving Δφ halves the error, asymptotically
    assert np.all(ratios > 1.8) and ratios[-1] == pytest.approx(2.0, rel=0.05)


@pytest.mark.equation("3.178", "3.175", "3.177")
def test_3_178_is_momentum_equal_to_blade_force():
    assert vawt_streamtube_derivation()["agree"]
    # numerically: equate (3.175) and 2(B/2π)·(3.177) and solve for a(1 − a)
    radius, u, blades, chord = 2.5, 7.0, 3, 0.15
    sigma = blades * chord / radius
    phi, dphi = np.array([-1.2, -0.4, 0.1, 0.9]), 0.01
    lam, a = 4.0, 0.2
    blade = 2 * blades / (2 * np.pi) * vawt.blade_pass_force_estimate(phi, dphi, u, lam, a,
                                                                      chord, STALL)
    per_unit_q = vawt.streamtube_momentum_force(phi, dphi, radius, u, 0.5) / 0.25
    np.testing.assert_allclose(vawt.streamtube_induction_term(phi, lam, a, sigma, STALL),
                               blade / per_unit_q, rtol=1e-12)


@pytest.mark.equation("3.178")
def test_both_crossings_of_a_tube_give_the_same_term_for_a_symmetric_airfoil():
    phi = np.linspace(-1.5, 1.5, 13)
    for airfoil in (LINEAR, STALL):
        down = vawt.streamtube_induction_term(phi, 3.0, 0.2, 0.2, airfoil)
        up = vawt.streamtube_induction_term(np.pi - phi, 3.0, 0.2, 0.2, airfoil)
        np.testing.assert_allclose(up, down, rtol=1e-12)


@pytest.mark.equation("3.178", "3.156")
def test_uniform_induction_reduces_to_the_single_stream_tube():
    # If every tube had the single stream tube's a, the width-weighted mean of the tube
    # balances (3.178) is the single stream tube balance (3.156).
    sigma, lam = 0.15, np.array([2.0, 4.0, 6.0])
    sst = vawt.single_streamtube(lam, sigma, STALL, n_azimuth=720)
    phi, dphi = vawt.tube_azimuths(360)
    term = vawt.streamtube_induction_term(phi[:, None], lam, sst.a, sigma, STALL)
    weighted = np.sum(term * np.abs(np.cos(phi[:, None])) * dphi, axis=0) / 2.0
    np.testing.assert_allclose(weighted, sst.a * (1 - sst.a), rtol=2e-4)
    np.testing.assert_allclose(
        vawt.blade_element_induction_term(lam, sst.a, sigma, STALL, n_azimuth=720),
        sst.a * (1 - sst.a), rtol=1e-9)


@pytest.mark.equation("3.178")
def test_solver_satisfies_every_tube_balance():
    sigma = 0.15
    lam = np.linspace(1.5, 5.0, 8)
    res = vawt.multiple_streamtube(lam, sigma, STALL, n_tubes=24)
    assert res.a.shape == (24, 8) and res.cp.shape == (8,)
    term = vawt.streamtube_induction_term(res.azimuth[:, None], lam, res.a, sigma, STALL)
    np.testing.assert_allclose(term, res.a * (1 - res.a), rtol=1e-9, atol=1e-13)


def test_without_drag_cp_is_the_width_weighted_actuator_disc_power():
    # Energy conservation in each tube: C_P = Σ 4a(1-a)² R|cos φ|Δφ / 2R (tube share of 2R),
    # evaluated with the tube quadrature used by the solver (midpoint in φ)
    lam = np.linspace(2.0, 9.0, 8)
    res = vawt.multiple_streamtube(lam, 0.1, LINEAR, n_tubes=48)
    phi, dphi = vawt.tube_azimuths(48)
    w = np.cos(phi)[:, None] * dphi / 2.0
    expected = np.sum(4 * res.a * (1 - res.a) ** 2 * w, axis=0) / np.sum(w)
    np.testing.assert_allclose(res.cp, expected, rtol=1e-3)
    assert np.all(res.cp <= 16 / 27)


def test_low_solidity_agrees_with_single_stream_tube_to_first_order():
    lam = np.array([3.0, 5.0, 7.0])
    diffs = []
    for sigma in (0.04, 0.02, 0.01):
        m = vawt.multiple_streamtube(lam, sigma, LINEAR, n_tubes=72)
        s = vawt.single_streamtube(lam, sigma, LINEAR)
        diffs.append(np.max(np.abs(m.cp - s.cp) / s.cp))
    # C_P ≈ 4a at first order in both; the relative difference shrinks like σ
    ratios = np.array(diffs[:-1]) / np.array(diffs[1:])
    assert np.all(ratios > 1.7)


def test_induction_peaks_in_the_middle_tubes_at_high_tsr():
    # closed form of (3.178) at high λ: a ≈ σ C_l,α λ cos φ / (4π), largest at φ = 0
    lam, sigma = 8.0, 0.04
    res = vawt.multiple_streamtube(lam, sigma, LINEAR, n_tubes=36)
    approx = sigma * 2 * np.pi * lam * np.cos(res.azimuth) / (4 * np.pi)
    np.testing.assert_allclose(res.a, approx, rtol=0.05)
    assert np.argmax(res.a) in (17, 18)


def test_heavily_loaded_tubes_are_reported():
    with pytest.raises(vawt.NoMomentumSolutionError, match="every stream tube"):
        vawt.multiple_streamtube(np.array([3.0, 9.0]), 0.2, LINEAR, errors="raise")
    res = vawt.multiple_streamtube(np.array([3.0, 9.0]), 0.2, LINEAR, errors="flag")
    assert res.converged.tolist() == [True, False]
    assert np.all(np.isnan(res.a[:, 1])) and np.isnan(res.cp[1])
    assert np.all(res.a[:, 0] < 0.5)


def test_asymmetric_table_airfoil_runs_and_keeps_the_balance():
    """S809 (NOT symmetric: C_l(0.1°) = 0.05, C_l(-2.1°) = -0.21), the packaged OSU table.

    The solver uses the mean of the two crossings of each tube; it must still satisfy it.
    """
    af = _s809_osu()
    with pytest.raises(ValueError, match="symmetric"):
        vawt.linearize_airfoil(af)
    lam = np.array([3.0, 4.0, 5.0])
    res = vawt.multiple_streamtube(lam, 0.1, af, n_tubes=24)
    mean = 0.5 * (vawt.streamtube_induction_term(res.azimuth[:, None], lam, res.a, 0.1, af)
                  + vawt.streamtube_induction_term(np.pi - res.azimuth[:, None], lam, res.a,
                                                   0.1, af))
    np.testing.assert_allclose(mean, res.a * (1 - res.a), rtol=1e-9, atol=1e-13)
    s = vawt.single_streamtube(lam, 0.1, af)
    assert np.all(np.abs(res.cp - s.cp) < 0.1)
