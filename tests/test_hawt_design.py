"""Section 3.10.1: blade design, Eqs. (3.110)-(3.116), Table 3.4."""
import dataclasses
import numpy as np
import pytest
import sympy as sp

import wecode
from wecode.derivations import method1_relations


@pytest.mark.equation("3.110")
def test_local_speed_ratio_is_blade_speed_over_wind_speed():
    # Independent: the dimensional blade speed of a rotor turning at n rpm, the distance
    # travelled per revolution 2 pi r over the time of one revolution 60/n s, over U.
    n_rpm, U, R = 71.9, 7.0, 5.029
    r = np.linspace(0.5, R, 7)
    blade_speed = 2 * np.pi * r / (60.0 / n_rpm)
    lam = blade_speed[-1] / U
    assert lam == pytest.approx(5.41, abs=0.005)   # the Phase VI rotor at 7 m/s
    np.testing.assert_allclose(wecode.hawt.local_speed_ratio(lam, r, R), blade_speed / U,
                               rtol=1e-12)
    assert wecode.hawt.local_speed_ratio(lam, 0.0, R) == 0.0


@pytest.mark.equation("3.111", "3.121", "3.124")
def test_optimum_relative_wind_angle_matches_glauert_optimum():
    # Independent: Glauert's optimum rotor (Sec. 3.5): a from lambda_r^2 = (1-a)(4a-1)^2/(1-3a),
    # a' = (1-3a)/(4a-1), and the velocity triangle tan(phi) = (1-a)/((1+a') lambda_r).
    lr = np.array([0.2, 0.5, 1.0, 2.0, 4.0, 7.0, 10.0])
    a = wecode.hawt.ideal_rotor_induction(lr)
    ap = (1 - 3 * a) / (4 * a - 1)
    phi_glauert = np.arctan2(1 - a, (1 + ap) * lr)
    for f in (wecode.equation("3.111"), wecode.equation("3.121"), wecode.equation("3.124")):
        np.testing.assert_allclose(f(lr), phi_glauert, rtol=1e-9)


@pytest.mark.equation("3.112")
def test_optimum_chord_gives_the_design_lift_by_momentum_theory():
    # Independent: the lift coefficient that momentum + blade element theory require at the
    # optimum phi (derived with sympy from the momentum relations, F = 1) equals C_l,design
    # when the chord is (3.112).
    d = method1_relations()
    s = d.symbols
    cl_req = sp.lambdify((s["phi"], s["lambda_r"], s["sigma"], s["F"]), d.lift_required)
    R, B, cl_design, lam = 5.0, 3, 1.1, 7.0
    r = np.linspace(0.5, 5.0, 10)
    lr = wecode.hawt.local_speed_ratio(lam, r, R)
    phi = wecode.hawt.optimum_relative_wind_angle(lr)
    c = wecode.hawt.optimum_chord(r, phi, B, cl_design)
    sigma = B * c / (2 * np.pi * r)
    np.testing.assert_allclose(cl_req(phi, lr, sigma, 1.0), cl_design, rtol=1e-10)


@pytest.mark.equation("3.113", "3.114", "3.119", "3.123", "3.129")
def test_designed_blade_runs_at_the_design_angle_of_attack():
    # A rotor built from the design table with blade pitch theta_p,0 solves (Method 2, no tip
    # loss, drag out of the induction) at alpha = alpha_design on every element.
    foil = wecode.hawt.naca4415_wf1_airfoil()
    dp = foil.design_point()
    r = wecode.hawt.element_midpoints(5.0, 12, 0.5)
    blade = wecode.hawt.optimum_blade(7.0, blades=3, radius=5.0, r=r,
                                      cl_design=dp.cl, alpha_design_deg=dp.alpha_deg)
    tip_pitch = blade.pitch_deg
    # (3.113) with (3.114): twist = phi - alpha_design - tip pitch, zero at the tip
    tw = wecode.hawt.twist_from_section_pitch_deg(wecode.hawt.section_pitch_deg(blade.phi_deg, dp.alpha_deg),
                                         tip_pitch)
    np.testing.assert_allclose(tw, blade.twist_deg)
    phi_tip = np.degrees(wecode.hawt.optimum_relative_wind_angle(7.0))
    assert wecode.hawt.section_pitch_deg(phi_tip, dp.alpha_deg) - tip_pitch == pytest.approx(0.0)
    rotor = wecode.hawt.Rotor(5.0, 3, r, blade.chord, blade.twist_deg, foil, hub_radius=0.5)
    sol = rotor.solve(7.0, tip_pitch, tip_loss=False)
    assert sol.converged.all()
    np.testing.assert_allclose(sol.alpha_deg, dp.alpha_deg, atol=1e-8)
    # (3.119) and (3.129) are inverse to each other on the solution
    np.testing.assert_allclose(
        wecode.hawt.relative_wind_angle_deg(sol.alpha_deg, rotor.twist_deg, tip_pitch), sol.phi_deg)
    np.testing.assert_allclose(
        wecode.hawt.angle_of_attack_deg(sol.phi_deg, rotor.twist_deg, tip_pitch), sol.alpha_deg)


def test_optimum_rotor_has_glauert_induction_and_cp_below_references():
    # Issue check: the optimum rotor analysed at its design point gives the optimum induction
    # (a -> 1/3 outboard; exactly Glauert's a(lambda_r) of the ideal rotor with wake rotation
    # without tip loss), and C_P below the ideal rotor and Wilson et al. (3.145).
    foil = wecode.hawt.s809_airfoil()
    dp = foil.design_point()
    R, B, lam = 5.0, 3, 7.0
    r = wecode.hawt.element_midpoints(R, 20)
    blade = wecode.hawt.optimum_blade(lam, blades=B, radius=R, r=r,
                                      cl_design=dp.cl, alpha_design_deg=dp.alpha_deg)
    rotor = wecode.hawt.Rotor(R, B, r, blade.chord, blade.twist_deg, foil)
    sol = rotor.solve(lam, blade.pitch_deg, tip_loss=False)
    np.testing.assert_allclose(sol.a, wecode.hawt.ideal_rotor_induction(blade.local_tsr), atol=1e-9)
    assert abs(sol.a[-1] - 1 / 3) < 1e-3
    with_tip = rotor.cp(lam, blade.pitch_deg)
    assert sol.cp < wecode.hawt.ideal_max_power_coefficient(lam)
    assert with_tip < wecode.hawt.wilson_max_power_coefficient(lam, B, dp.lift_to_drag)
    assert 0.4 < with_tip < 0.5


@pytest.mark.equation("3.115", "3.116")
def test_linearised_blade_recovers_a_linear_blade_and_fits_the_optimum():
    R = 10.0
    r = wecode.hawt.element_midpoints(R, 10, 1.0)
    blade = wecode.hawt.optimum_blade(6.0, blades=3, radius=R, r=r,
                                      cl_design=1.0, alpha_design_deg=6.0)
    # replace the optimum with an exactly linear blade: the fit must recover it
    lin = dataclasses.replace(blade, chord=0.9 - 0.05 * r, twist_deg=1.7 * (R - r))
    fit = wecode.hawt.linearize_blade(lin, span=(0.0, R))
    assert (fit.a1, fit.b1, fit.a2) == pytest.approx((-0.05, 0.9, 1.7))
    np.testing.assert_allclose(wecode.hawt.linear_chord(r, fit.a1, fit.b1), lin.chord)
    np.testing.assert_allclose(wecode.hawt.linear_twist_deg(r, R, fit.a2), lin.twist_deg)
    # on the real optimum blade the fit is the least-squares line over the outer half
    fit = wecode.hawt.linearize_blade(blade)
    sel = blade.r >= 0.5 * R
    res = blade.chord[sel] - fit.chord(blade.r[sel])
    assert abs(res.sum()) < 1e-10
    assert fit.twist_deg(R) == 0.0
    # the fit is over the chosen span: the inner half gives another line
    inner = wecode.hawt.linearize_blade(blade, span=(0.0, 0.5 * R))
    sel = blade.r <= 0.5 * R
    assert abs((blade.chord[sel] - inner.chord(blade.r[sel])).sum()) < 1e-10
    assert inner.a1 < fit.a1 < 0 and inner.span == (0.0, 0.5 * R)
    for span in ((6.0, 2.0), (np.nan, 5.0), (1.0,), (8.0, 9.0)):
        with pytest.raises(ValueError, match="span"):
            wecode.hawt.linearize_blade(blade, span=span)


def test_table_3_4_blade_number():
    assert wecode.hawt.suggested_blade_number(1) == (8, 24)
    assert wecode.hawt.suggested_blade_number(3) == (3, 6)
    assert wecode.hawt.suggested_blade_number(7) == (1, 3)
    assert list(wecode.hawt.TABLE_3_4.index) == ["1", "2", "3", "4", ">4"]


@pytest.mark.parametrize("kwargs, name", [
    (dict(tsr=0.0), "tsr"), (dict(blades=0.5), "blades"), (dict(radius=-1.0), "radius"),
    (dict(r=[0.5, 6.0]), "r"), (dict(r=[2.0, 1.0]), "r"), (dict(cl_design=0.0), "cl_design"),
    (dict(alpha_design_deg=np.nan), "alpha_design_deg"),
])
def test_bad_design_input(kwargs, name):
    args = dict(tsr=7.0, blades=3, radius=5.0, r=[1.0, 2.0, 3.0], cl_design=1.0,
                alpha_design_deg=6.0)
    args.update(kwargs)
    with pytest.raises(ValueError, match=name):
        wecode.hawt.optimum_blade(**args)


def test_optimum_blade_takes_keywords_after_tsr():
    """Issue 20: after tsr the arguments are keyword-only (Rotor takes radius, blades)."""
    r = wecode.hawt.element_midpoints(5.0, 8, 0.5)
    new = wecode.hawt.optimum_blade(7.0, blades=3, radius=5.0, r=r, cl_design=1.0,
                                    alpha_design_deg=6.0)
    assert not hasattr(new, "tip_pitch_deg")
    with pytest.raises(TypeError):
        wecode.hawt.optimum_blade(7.0, 3, 5.0, r, 1.0, 6.0)
    with pytest.raises(TypeError, match="radius"):
        wecode.hawt.optimum_blade(7.0, blades=3, r=r, cl_design=1.0, alpha_design_deg=6.0)


def test_twist_from_section_pitch_takes_pitch_deg():
    np.testing.assert_allclose(wecode.hawt.twist_from_section_pitch_deg([5.0, 3.0],
                                                                        pitch_deg=2.0), [3.0, 1.0])
    with pytest.raises(TypeError, match="tip_pitch_deg"):
        wecode.hawt.twist_from_section_pitch_deg([5.0, 3.0], tip_pitch_deg=2.0)
    with pytest.raises(TypeError, match="pitch"):
        wecode.hawt.twist_from_section_pitch_deg([5.0, 3.0], tip_pitch=2.0)
