"""Section 3.14: the VAWT models take the HAWT code's airfoils, a table with stall
(``wecode.Airfoil``) and a linear fit (``wecode.LinearAirfoil``).

The table is the packaged S809 measured at Ohio State (NREL/TP-500-29955 Table A-6), extended to
±180° by Viterna's method (``wecode.hawt.nrel_phase_vi_polar("osu-viterna")``).  S809 is a HAWT airfoil
and **not symmetric** (C_l(0) ≈ 0.04, zero lift near −0.3°): it is used here because it is the
packaged table with real stall, not because a VAWT would use it; the closed forms must refuse it.

Checks, independent of the solvers' algebra: substitution of the solution into the momentum
balances (3.156) and (3.178), and energy conservation without drag (lift does no work in the
blade's frame, so C_P = 4a(1−a)² for any lift curve, symmetric or not).
"""
import warnings

import numpy as np
import pytest

import wecode
from wecode import vawt


def _s809(drag=True):
    t = wecode.hawt.nrel_phase_vi_polar("osu-viterna")
    cd = t["cd"].to_numpy() if drag else np.zeros(len(t))
    return wecode.Airfoil(t["alpha_deg"].to_numpy(), t["cl"].to_numpy(), cd, name="S809")


S809 = _s809()
S809_NO_DRAG = _s809(drag=False)
LAM = np.array([3.0, 4.0, 5.0, 6.0])
SIGMA = 0.1


def test_s809_table_is_asymmetric_and_stalls():
    alpha = np.array([2.0, 4.0, 8.0])
    assert S809.cl(np.array([0.0]))[0] > 0.02
    assert np.all(np.abs(S809.cl(alpha) + S809.cl(-alpha)) > 0.05)
    # stall: the lift stops growing between 10 and 20 degrees
    assert S809.cl(np.array([20.0]))[0] < S809.cl(np.array([15.0]))[0]


@pytest.mark.equation("3.156", "3.164")
def test_single_streamtube_with_the_s809_table():
    res = vawt.single_streamtube(LAM, SIGMA, S809)
    assert np.all((res.a > 0) & (res.a < 0.5)) and np.all(res.cp <= 16 / 27)
    np.testing.assert_allclose(vawt.blade_element_induction_term(LAM, res.a, SIGMA, S809),
                               res.a * (1 - res.a), rtol=1e-9)
    np.testing.assert_allclose(vawt.single_streamtube_power_coefficient(LAM, res.a, SIGMA, S809),
                               res.cp, rtol=1e-12)
    # energy: without drag the shaft power is the thrust times U(1 - a)
    nd = vawt.single_streamtube(LAM, SIGMA, S809_NO_DRAG)
    np.testing.assert_allclose(nd.cp, 4 * nd.a * (1 - nd.a) ** 2, rtol=1e-9)
    assert np.all(res.cp < nd.cp)


@pytest.mark.equation("3.178")
def test_multiple_streamtube_with_the_s809_table():
    res = vawt.multiple_streamtube(LAM, SIGMA, S809, n_tubes=24)
    assert np.all((res.a > 0) & (res.a < 0.5)) and np.all(res.cp <= 16 / 27)
    # asymmetric airfoil: each tube balances the mean of its two crossings
    phi = res.azimuth[:, None]
    mean = 0.5 * (vawt.streamtube_induction_term(phi, LAM, res.a, SIGMA, S809)
                  + vawt.streamtube_induction_term(np.pi - phi, LAM, res.a, SIGMA, S809))
    np.testing.assert_allclose(mean, res.a * (1 - res.a), rtol=1e-9, atol=1e-13)
    # energy, tube by tube, on each tube's share of the width 2R
    nd = vawt.multiple_streamtube(LAM, SIGMA, S809_NO_DRAG, n_tubes=24)
    w = np.cos(nd.azimuth)[:, None]
    expected = np.sum(4 * nd.a * (1 - nd.a) ** 2 * w, axis=0) / np.sum(w)
    np.testing.assert_allclose(nd.cp, expected, rtol=2e-3)
    # the two models agree to within a few per cent of C_P at this low solidity
    single = vawt.single_streamtube(LAM, SIGMA, S809)
    assert np.all(np.abs(res.cp - single.cp) < 0.03)


def test_s809_heavily_loaded_tip_speed_ratios_are_reported():
    with pytest.raises(vawt.NoMomentumSolutionError):
        vawt.single_streamtube(np.array([4.0, 8.0]), 0.2, S809, errors="raise")
    with pytest.raises(vawt.NoMomentumSolutionError):
        vawt.multiple_streamtube(np.array([4.0, 8.0]), 0.2, S809, errors="raise")


def test_closed_forms_refuse_the_asymmetric_table():
    with pytest.raises(ValueError, match="symmetric"):
        vawt.closed_form_performance(LAM, SIGMA, S809)


def test_linear_airfoil_runs_in_both_models():
    # a symmetric fit: C_l,0 = 0, slope 2π per radian, constant drag
    lin = wecode.LinearAirfoil(0.0, 2 * np.pi * np.pi / 180, 0.01)
    ref = vawt.SymmetricLinearAirfoil(2 * np.pi, 0.01)
    for solver in (vawt.single_streamtube, vawt.multiple_streamtube):
        got, exp = solver(LAM, SIGMA, lin), solver(LAM, SIGMA, ref)
        np.testing.assert_allclose(got.a, exp.a, rtol=1e-12)
        np.testing.assert_allclose(got.cp, exp.cp, rtol=1e-12)
    # a cambered fit (NACA 4415 of Section 3.11), without drag: energy conservation holds for
    # any lift curve
    cambered = wecode.LinearAirfoil(0.368, 0.0942, 0.0)
    s = vawt.single_streamtube(LAM, 0.05, cambered)
    np.testing.assert_allclose(s.cp, 4 * s.a * (1 - s.a) ** 2, rtol=1e-9)
    m = vawt.multiple_streamtube(LAM, 0.05, cambered, n_tubes=24)
    w = np.cos(m.azimuth)[:, None]
    np.testing.assert_allclose(m.cp, np.sum(4 * m.a * (1 - m.a) ** 2 * w, axis=0) / np.sum(w),
                               rtol=2e-3)
    # and with its quadratic drag the momentum balance still holds at the solution
    wf1 = wecode.hawt.naca4415_wf1_airfoil()
    s = vawt.single_streamtube(LAM, 0.05, wf1)
    np.testing.assert_allclose(vawt.blade_element_induction_term(LAM, s.a, 0.05, wf1),
                               s.a * (1 - s.a), rtol=1e-9)


@pytest.mark.equation("3.170", "3.173")
def test_closed_forms_take_a_symmetric_linear_airfoil_and_refuse_a_cambered_one():
    lin = wecode.LinearAirfoil(0.0, 0.1, 0.012)   # 0.1 per degree
    perf = vawt.closed_form_performance(LAM, SIGMA, lin)
    assert perf.cl_alpha_per_rad == pytest.approx(0.1 * 180 / np.pi, rel=1e-14)
    assert perf.cd0 == 0.012
    # the same numbers as the closed-form functions with the slope per radian
    np.testing.assert_allclose(perf.a, vawt.high_tsr_induction(LAM, SIGMA, 0.1 * 180 / np.pi))
    np.testing.assert_allclose(perf.cp, vawt.high_tsr_power_coefficient(
        LAM, perf.a, SIGMA, 0.012))
    # ... and as the same airfoil seen through its cl/cd methods only (sampled fit)
    class Sampled:
        cl = staticmethod(lin.cl)
        cd = staticmethod(lin.cd)

    sampled = vawt.closed_form_performance(LAM, SIGMA, Sampled())
    np.testing.assert_allclose(sampled.cp, perf.cp, rtol=1e-12)
    with pytest.raises(ValueError, match="C_l,0 = 0.368"):
        vawt.closed_form_performance(LAM, SIGMA, wecode.hawt.naca4415_wf1_airfoil())
    with pytest.raises(ValueError, match="symmetric"):
        vawt.linearize_airfoil(wecode.LinearAirfoil(0.0, 0.1, 0.01, cd_alpha1=0.001,
                                                     cd_alpha2=1e-4))
    # quadratic drag: only the constant-drag approximation (3.171) is at stake, so a warning
    with pytest.warns(UserWarning, match="constant drag"):
        perf = vawt.closed_form_performance(LAM, SIGMA, wecode.LinearAirfoil(0.0, 0.1, 0.01,
                                                                             0.0, 1e-4))
    assert perf.cd0 == 0.01


def test_symmetric_linear_airfoil_is_a_linear_airfoil():
    af = vawt.SymmetricLinearAirfoil(5.5, 0.02, alpha_stall_deg=12.0)
    assert isinstance(af, wecode.LinearAirfoil)
    assert af.cl0 == 0.0 and af.cl_alpha_per_rad == 5.5
    assert af.cl_alpha_per_deg == pytest.approx(5.5 * np.pi / 180, rel=1e-15)
    below = np.array([-11.0, -3.0, 0.0, 6.0, 11.9])
    # below stall it is the HAWT fit (3.137)-(3.138) with C_l,0 = 0 and constant drag
    np.testing.assert_allclose(af.cl(below), wecode.airfoils.linear_lift_coefficient(below, 0.0,
                                                                                     af.cl_alpha_per_deg),
                               rtol=1e-14, atol=1e-16)
    np.testing.assert_allclose(af.cd(below), wecode.airfoils.quadratic_drag_coefficient(below, 0.02,
                                                                                        0.0, 0.0))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert vawt.linearize_airfoil(af) == (5.5, 0.02)
    # its design point (greatest C_l/C_d) is at the stall angle, not in the flat-plate range
    angles = np.linspace(-5.0, 20.0, 2501)
    ratio = af.cl(angles) / af.cd(angles)
    dp = af.design_point()
    assert dp.alpha_deg == pytest.approx(angles[np.argmax(ratio)], abs=0.01)
    assert dp.lift_to_drag == pytest.approx(ratio.max(), rel=1e-3)
