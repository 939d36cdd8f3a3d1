"""Section 3.10.1.3: blade element momentum theory, Methods 1 and 2, (3.117)-(3.136)."""
import numpy as np
import pytest
import sympy as sp
from scipy import optimize

import wecode
from wecode.derivations import method1_relations
from wecode.hawt import _bem_kernel as kernel
from wecode.validation import INGRAM_2011
from wecode.validation.hawt import ingram_2011_solution


def _kernel_state(rotor, element, phi, local_tsr, section_pitch_deg, branch, tip_loss=True,
                  high_induction_model="buhl"):
    """The documented element kernel of the solver at trial φ (1-D) for one element."""
    pts = kernel.Points(lr=np.asarray(local_tsr, float), theta=np.asarray(section_pitch_deg, float),
                        sig=rotor.solidity[element], x=rotor.r_over_R[element],
                        el=np.asarray(element))
    return kernel.element_state(phi, pts, branch,
                                kernel.Options(tip_loss, False, high_induction_model),
                                rotor.airfoils, rotor.blades)


# ----------------------------------------------------------------- fixtures
def _design_rotor(foil=None, lam=7.0, n=20, hub=0.5, R=5.0, B=3):
    foil = wecode.hawt.s809_airfoil() if foil is None else foil
    dp = foil.design_point()
    r = wecode.hawt.element_midpoints(R, n, hub)
    blade = wecode.hawt.optimum_blade(lam, blades=B, radius=R, r=r,
                                      cl_design=dp.cl, alpha_design_deg=dp.alpha_deg)
    return (wecode.hawt.Rotor(R, B, r, blade.chord, blade.twist_deg, foil, hub_radius=hub),
            blade.pitch_deg)


@pytest.fixture(scope="module")
def s809_rotor():
    return _design_rotor()


# ----------------------------------------------------------------- element equations
@pytest.mark.equation("3.118")
def test_local_solidity_is_blade_area_over_annulus_area():
    B, c, r, dr = 3, 0.4, 2.0, 1e-3
    annulus = np.pi * ((r + dr / 2) ** 2 - (r - dr / 2) ** 2)
    assert wecode.hawt.local_solidity(B, c, r) == pytest.approx(B * c * dr / annulus)


@pytest.mark.equation("3.117")
def test_required_lift_coefficient_matches_sympy_derivation():
    d = method1_relations()
    s = d.symbols
    f = sp.lambdify((s["phi"], s["lambda_r"], s["sigma"], s["F"]), d.lift_required)
    rng = np.random.default_rng(1)
    phi = rng.uniform(0.02, 1.2, 50)
    lr, sig, F = rng.uniform(0.2, 10, 50), rng.uniform(0.01, 0.5, 50), rng.uniform(0.1, 1, 50)
    np.testing.assert_allclose(wecode.hawt.required_lift_coefficient(phi, lr, sig, F),
                               f(phi, lr, sig, F), rtol=1e-12)


@pytest.mark.equation("3.120", "3.122", "3.128")
def test_tip_loss_factor_limits_and_identity():
    B = 3
    x = np.array([0.2, 0.5, 0.9, 0.99, 1.0])
    phi = np.radians(8.0)
    for n in ("3.120", "3.122", "3.128"):
        F = wecode.equation(n)(B, x, phi)
        # arccos(e^-f) = arctan(sqrt(e^(2f) - 1)): an independent form of Prandtl's factor
        f = B / 2 * (1 - x) / (x * np.sin(phi))
        np.testing.assert_allclose(F, 2 / np.pi * np.arctan(np.sqrt(np.expm1(2 * f))),
                                   rtol=1e-12)
        assert F[-1] == 0.0 and np.all(np.diff(F) < 0) and F[0] == pytest.approx(1.0)
    # more blades: less loss; sin(phi) -> 0: no loss
    assert wecode.hawt.tip_loss_factor(2, 0.9, phi) < wecode.hawt.tip_loss_factor(3, 0.9, phi)
    assert wecode.hawt.tip_loss_factor(3, 0.95, 1e-9) == pytest.approx(1.0)


@pytest.mark.equation("3.125", "3.126")
def test_initial_induction_is_glauert_optimum_at_the_design_point():
    # Independent: at the optimum blade (3.111)-(3.112) the starting values (3.125)-(3.126) are
    # Glauert's optimum a(lambda_r) and a' = (1-3a)/(4a-1), which satisfies the energy relation
    # a'(1+a') lambda_r^2 = a(1-a) of Section 3.5.
    R, B, cl = 5.0, 3, 1.0
    r = np.linspace(0.5, 5.0, 10)
    lr = wecode.hawt.local_speed_ratio(6.0, r, R)
    phi = wecode.hawt.optimum_relative_wind_angle(lr)
    sigma = wecode.hawt.local_solidity(B, wecode.hawt.optimum_chord(r, phi, B, cl), r)
    a = wecode.hawt.initial_axial_induction(phi, sigma, cl)
    np.testing.assert_allclose(a, wecode.hawt.ideal_rotor_induction(lr), rtol=1e-9)
    ap = wecode.hawt.initial_angular_induction(a)
    np.testing.assert_allclose(ap * (1 + ap) * lr**2, a * (1 - a), rtol=1e-9)


@pytest.mark.equation("3.127")
def test_relative_wind_angle_from_induction_limits_and_glauert_optimum():
    # Independent 1: without induction the relative wind is the sum of the wind U along the
    # axis and the blade speed Omega r in the rotor plane: at lambda_r = 1 it is at 45 deg,
    # and in the limits lambda_r -> 0 and -> infinity along the axis and in the plane.
    f = wecode.hawt.relative_wind_angle_from_induction
    assert f(0.0, 0.0, 1.0) == pytest.approx(np.pi / 4)
    assert f(0.0, 0.0, 1e-12) == pytest.approx(np.pi / 2)
    assert f(0.0, 0.0, 1e12) == pytest.approx(0.0, abs=1e-11)
    # Independent 2: Glauert's optimum rotor (Sec. 3.5), a from
    # lambda_r^2 = (1-a)(4a-1)^2/(1-3a) and a' = (1-3a)/(4a-1), has the published relative
    # wind angle phi = (2/3) arctan(1/lambda_r) of Section 3.7.
    lr = np.array([0.1, 0.5, 1.0, 3.0, 7.0, 15.0])
    a = np.array([optimize.brentq(lambda x, l=l: (1 - x) * (4 * x - 1) ** 2 / (1 - 3 * x)
                                  - l * l, 0.25 + 1e-12, 1 / 3 - 1e-12) for l in lr])
    ap = (1 - 3 * a) / (4 * a - 1)
    np.testing.assert_allclose(f(a, ap, lr), 2 / 3 * np.arctan(1 / lr), rtol=1e-9)
    # reversed axial flow through the disc (a > 1, propeller brake): the wind comes from behind
    assert f(1.2, 0.0, 2.0) < 0


@pytest.mark.equation("3.130", "3.131", "3.133")
def test_converged_elements_satisfy_momentum_and_blade_element_relations(s809_rotor):
    # Independent: on each converged (momentum-branch) element, the blade element thrust
    # (3.130) equals the momentum thrust 4aF(1-a) and the blade element torque equals the
    # angular momentum 4F a'(1-a) lambda_r (drag excluded from the induction, as in the book).
    rotor, tip = s809_rotor
    tsr = np.linspace(3.0, 10.0, 8)
    sol = rotor.solve(tsr, tip)
    ok = sol.converged & ~sol.high_induction & (sol.phi_deg > 0) & (sol.phi_deg < 90)
    assert ok.sum() > 0.7 * ok.size
    phi = np.radians(sol.phi_deg)
    s = np.sin(phi)
    # thrust with C_l only (drag not in the book's induction)
    ct_be = wecode.hawt.local_thrust_coefficient(sol.solidity, sol.a, phi, sol.cl, 0.0)
    np.testing.assert_allclose(ct_be[ok], (4 * sol.a * sol.F * (1 - sol.a))[ok], rtol=1e-8,
                               atol=1e-10)
    # (3.130) with drag is what the solver reports
    np.testing.assert_allclose(
        wecode.hawt.local_thrust_coefficient(sol.solidity, sol.a, phi, sol.cl, sol.cd)[ok],
        sol.ct_local[ok])
    np.testing.assert_allclose(wecode.hawt.axial_induction(phi, sol.solidity, sol.cl, sol.F)[ok],
                               sol.a[ok], rtol=1e-10, atol=1e-12)
    ap = wecode.hawt.angular_induction(phi, sol.solidity, sol.cl, sol.F)
    np.testing.assert_allclose(ap[ok], sol.a_prime[ok], rtol=1e-8, atol=1e-12)
    torque_be = sol.solidity * (1 - sol.a) ** 2 / s**2 * sol.cl * s
    torque_mom = 4 * sol.F * ap * (1 - sol.a) * sol.local_tsr
    np.testing.assert_allclose(torque_be[ok], torque_mom[ok], rtol=1e-8, atol=1e-12)
    # and the velocity triangle (3.127)
    np.testing.assert_allclose(
        wecode.hawt.relative_wind_angle_from_induction(sol.a, sol.a_prime, sol.local_tsr)[ok],
        phi[ok], atol=1e-9)


@pytest.mark.equation("3.132")
def test_high_thrust_branch_meets_momentum_and_reaches_ct_2():
    # Independent: with F = 1 Glauert's empirical relation meets momentum theory
    # C_T = 4a(1-a) at C_T = 0.96 (a = 0.4) and passes through C_T = 2 at a = 1.
    assert wecode.hawt.axial_induction_high_thrust(0.96) == pytest.approx(0.4, abs=3e-4)
    assert wecode.hawt.axial_induction_high_thrust(2.0) == pytest.approx(1.0, abs=2e-4)
    a = wecode.hawt.axial_induction_high_thrust(np.linspace(0.96, 2.0, 20))
    assert np.all(np.diff(a) > 0)
    # slope at the junction equals momentum theory's dC_T/da = 4(1 - 2a) = 0.8
    h = 1e-5
    dct_da = 2 * h / (wecode.hawt.axial_induction_high_thrust(0.96 + h)
                      - wecode.hawt.axial_induction_high_thrust(0.96 - h))
    assert dct_da == pytest.approx(0.8, rel=2e-3)
    # tip loss scales it as 1/F
    assert wecode.hawt.axial_induction_high_thrust(1.2, 0.8) == pytest.approx(
        wecode.hawt.axial_induction_high_thrust(1.2) / 0.8)
    with pytest.raises(ValueError, match="ct_local"):
        wecode.hawt.axial_induction_high_thrust(0.5)
    # Buhl's relation (the solver's default) is (3.132) at F = 1 to the printed digits
    ct = np.linspace(0.97, 2.0, 30)
    np.testing.assert_allclose(kernel.buhl_a_from_ct(ct, 1.0),
                               wecode.hawt.axial_induction_high_thrust(ct), atol=3e-4)


def test_book_switch_has_no_windmill_solution_at_the_design_tip():
    # With (3.132) as printed, the tip element of the rotor designed by Sec. 3.10.1 has no
    # windmill-state solution at the design point: neither branch of the book's switch has a
    # root that satisfies it (F ~ 0.5 there, momentum theory stays below C_T = 0.96).
    rotor, tip = _design_rotor()
    sol = rotor.solve(7.0, tip, high_induction_model="book")
    assert sol.propeller_brake[-1] and not sol.propeller_brake[:-1].any()
    sub = wecode.hawt.Rotor(rotor.radius, 3, rotor.r[-1:], rotor.chord[-1:], rotor.twist_deg[-1:],
                            rotor.airfoil)
    phi = np.linspace(1e-6, np.pi / 2, 100001)
    for branch in (kernel.Branch.MOMENTUM, kernel.Branch.HIGH_THRUST):
        st = _kernel_state(sub, 0, phi, sol.local_tsr[-1], rotor.twist_deg[-1] + tip, branch,
                           high_induction_model="book")
        R = st.residual
        ok = np.isfinite(R[1:]) & np.isfinite(R[:-1])
        cross = ok & (np.sign(R[1:]) != np.sign(R[:-1]))
        assert not (cross & st.valid[1:] & st.valid[:-1]).any()
    # Buhl's form (the default) solves it in the windmill state
    buhl = rotor.solve(7.0, tip)
    assert not buhl.propeller_brake.any() and buhl.converged.all()
    assert 0.4 < buhl.a[-1] < 1.0


def test_high_induction_elements_satisfy_3_132(s809_rotor):
    rotor, tip = s809_rotor
    sol = rotor.solve(np.linspace(8, 14, 7), tip - 3.0, tip_loss=False, high_induction_model="book")
    hi = sol.high_induction & sol.converged
    assert hi.any()
    assert np.all(sol.ct_local[hi] > 0.96)
    np.testing.assert_allclose(wecode.hawt.axial_induction_high_thrust(sol.ct_local[hi], sol.F[hi]),
                               sol.a[hi], rtol=1e-9)


# ----------------------------------------------------------------- power coefficient
@pytest.mark.equation("3.134")
def test_power_coefficient_sum_equals_element_torque_and_torque_integrand():
    # Independent 1: sympy shows that F a'(1-a) lambda_r^3 with a, a' of Method 1 is the
    # integrand of (3.134).
    d = method1_relations()
    assert sp.simplify(d.power_integrand - d.power_integrand_book) == 0
    # Independent 2: on a solution in the momentum branch, (3.134) equals the shaft power from
    # the blade element torque dQ = B 1/2 rho W^2 (C_l sin phi - C_d cos phi) c r dr.
    rotor, tip = _design_rotor()
    tsr = np.linspace(4, 7, 4)
    sol = rotor.solve(tsr, tip, tip_loss=False)
    assert not sol.high_induction.any() and sol.converged.all()
    np.testing.assert_allclose(sol.cp_3_134, sol.cp, rtol=1e-10)
    dlr = tsr[:, None] * rotor.dr / rotor.radius
    cp = wecode.hawt.power_coefficient(tsr, sol.local_tsr, np.radians(sol.phi_deg), sol.cl, sol.cd,
                                       sol.F, d_local_tsr=dlr)
    np.testing.assert_allclose(cp, sol.cp)


@pytest.mark.equation("3.134", "3.135", "3.136")
def test_cp_sum_converges_to_the_ideal_rotor():
    # Independent: the optimum rotor without drag or tip loss, with N equal elements from the
    # axis, approaches the ideal rotor with wake rotation (Sec. 3.5) as N grows (midpoint rule).
    foil = wecode.LinearAirfoil(0.0, 0.1, 0.0)
    lam, R = 6.0, 1.0
    errs = []
    for n in (10, 40, 160):
        r = wecode.hawt.element_midpoints(R, n)
        blade = wecode.hawt.optimum_blade(lam, blades=3, radius=R, r=r,
                                          cl_design=1.0, alpha_design_deg=10.0)
        rotor = wecode.hawt.Rotor(R, 3, r, blade.chord, blade.twist_deg, foil)
        sol = rotor.solve(lam, blade.pitch_deg, tip_loss=False)
        assert wecode.hawt.equal_element_local_speed_ratio_step(lam, n) == pytest.approx(
            sol.local_tsr[1] - sol.local_tsr[0])
        cp136 = wecode.hawt.power_coefficient_equal_elements(lam, sol.local_tsr,
                                                             np.radians(sol.phi_deg), sol.cl,
                                                             sol.cd, sol.F)
        assert cp136 == pytest.approx(sol.cp, rel=1e-12)
        errs.append(abs(cp136 - wecode.hawt.ideal_max_power_coefficient(lam)))
    assert errs[-1] < 1e-4 and errs[0] > errs[1] > errs[2]
    # k > 1: hub elements left out, N still counts them
    part = wecode.hawt.power_coefficient_equal_elements(lam, sol.local_tsr[16:],
                                                        np.radians(sol.phi_deg[16:]), sol.cl[16:],
                                                        sol.cd[16:], sol.F[16:], n_elements=160)
    assert 0 < part < cp136


# ----------------------------------------------------------------- the solver
def test_published_case_ingram_2011_reproduced():
    # Ingram, G. (2011) "Wind Turbine Blade Analysis using the Blade Element Momentum Method",
    # as converged by A. Ning for CCBlade.jl: the data, its source and CCBlade.jl's tolerances
    # (1e-4 on a and a', 1e-3 deg on beta = 90 - phi) are wecode.validation.INGRAM_2011, which
    # the validation page shows (tests/test_validation_cases.py asserts the same case).
    ref = INGRAM_2011
    sol = ingram_2011_solution()
    np.testing.assert_allclose(sol.a[1:], ref["a"], atol=ref["tolerance_a"])
    np.testing.assert_allclose(sol.a_prime[1:], ref["a_prime"], atol=ref["tolerance_a"])
    np.testing.assert_allclose(90.0 - sol.phi_deg[1:], ref["beta_deg"],
                               atol=ref["tolerance_beta_deg"])
    for m in (1, "fixed_point"):
        other = ingram_2011_solution(method=m)
        np.testing.assert_allclose(other.a[1:], sol.a[1:], atol=1e-9)


def test_fixed_point_reference_agrees_where_it_converges_unstalled(s809_rotor):
    # The book's iteration (3.124)-(3.133) is the reference: where it converges on unstalled
    # elements the bracketed solver gives the same solution.
    rotor, tip = s809_rotor
    tsr = np.linspace(3.0, 12.0, 19)
    for pitch in (tip, tip + 2.0):
        for tip_loss in (True, False):
            fp = rotor.solve(tsr, pitch, method="fixed_point", tip_loss=tip_loss)
            br = rotor.solve(tsr, pitch, method=2, tip_loss=tip_loss)
            # unstalled, clear of the switch to the high-thrust relation, and physical
            # (a < 1/2: near the tip the plain iteration can also settle on the momentum
            # root with a > 0.6, which the solver rejects)
            both = (fp.converged & br.converged & (np.abs(br.alpha_deg) < 10)
                    & (fp.ct_local < 0.9) & (fp.a < 0.5))
            # the plain iteration (no relaxation, as printed) converges on only part of these
            # elements (a sixth to three quarters); the rest oscillate or diverge
            assert both.sum() >= 50
            np.testing.assert_allclose(br.a[both], fp.a[both], atol=1e-8)
            np.testing.assert_allclose(br.a_prime[both], fp.a_prime[both], atol=1e-8)


def test_where_several_solutions_exist_the_fixed_point_flags_the_other_root(s809_rotor):
    # In stall the equations of Method 2 can have several solutions; the fixed point may land
    # on another one than the documented largest-phi root.  It then reports the element as
    # not converged (NaN), and wherever it converged it is the bracketed root (issue 22).
    rotor, _ = s809_rotor
    tsr = np.linspace(0.5, 20.0, 141)
    fp = rotor.solve(tsr, 0.0, method="fixed_point")
    br = rotor.solve(tsr, 0.0)
    assert fp.converged.sum() > 0.5 * fp.converged.size
    np.testing.assert_allclose(fp.a[fp.converged], br.a[fp.converged], rtol=0, atol=1e-6)
    assert np.all(br.converged[fp.converged])
    assert np.isnan(fp.a[~fp.converged]).all()
    # the elements it flags do have a root: the bracketed solver's
    assert br.converged[~fp.converged].mean() > 0.9


def test_naive_bracket_finds_the_spurious_root():
    # A lightly pitched, heavily loaded element: the residual in phi has two roots, the
    # physical one (a < 1/2) and, at small phi, the momentum-theory root near a = 1.
    foil = wecode.hawt.naca4415_wf1_airfoil()
    rotor = wecode.hawt.Rotor(5.0, 3, [3.5], [0.25], [2.0], foil, hub_radius=0.5)
    lam = 7.0
    phi = np.linspace(1e-4, np.pi / 2, 200001)
    st = _kernel_state(rotor, 0, phi, lam * 0.7, 2.0, kernel.Branch.MOMENTUM, tip_loss=False,
                       high_induction_model="book")
    res = st.residual
    cross = np.flatnonzero(np.sign(res[1:]) != np.sign(res[:-1]))
    assert cross.size == 2
    a_at = st.a[cross]
    naive = a_at[0]       # first sign change from small phi: what a naive bracket finds
    assert naive > 0.9
    sol = rotor.solve(lam, 0.0, tip_loss=False)
    assert sol.converged.all() and sol.a[0] < 0.3
    assert sol.a[0] == pytest.approx(a_at[1], abs=1e-3)
    assert sol.phi_deg[0] == pytest.approx(np.degrees(phi[cross[1]]), abs=1e-2)
    fp = rotor.solve(lam, 0.0, tip_loss=False, method="fixed_point")
    assert fp.a[0] == pytest.approx(sol.a[0], abs=1e-9)


def test_sweep_converges_everywhere(s809_rotor):
    # Sweep lambda 0.5-20, pitch -5 to 30 deg, stalled or not: every element converges, with
    # the book's high-induction switch (3.132) and with Buhl's form.
    rotor, _ = s809_rotor
    tsr = np.linspace(0.5, 20.0, 40)
    pitch = np.array([-5.0, 0.0, 10.0, 30.0])
    T, P = np.meshgrid(tsr, pitch)
    for hi in ("book", "buhl"):
        sol = rotor.solve(T.ravel(), P.ravel(), high_induction_model=hi)
        # every element converges, or is flagged as solved only by the propeller brake state
        # (beyond momentum theory: converged False, NaN)
        assert np.all(sol.converged | sol.propeller_brake)
        if hi == "buhl":
            assert not sol.propeller_brake[sol.tsr < 12].any()
        ok = sol.unconverged_elements == 0
        assert ok.mean() > (0.85 if hi == "buhl" else 0.8)
        assert ok[sol.tsr < 12].all() or hi == "book"
        assert np.isfinite(sol.cp[ok]).all() and np.all(sol.cp[ok] < 16 / 27)
        assert np.isnan(sol.cp[~ok]).all()
        # each accepted element solves the velocity triangle (3.127)
        np.testing.assert_allclose(
            np.arctan2(1 - sol.a, (1 + sol.a_prime) * sol.local_tsr)[sol.phi_deg < 90],
            np.radians(sol.phi_deg)[sol.phi_deg < 90], atol=1e-7)


def test_cp_bounded_continuous_and_no_nan(s809_rotor):
    rotor, tip = s809_rotor
    tsr = np.linspace(0.5, 16.0, 156)
    cp = rotor.cp(tsr, tip)
    assert np.isfinite(cp).all()
    assert cp.max() < 16 / 27
    jumps = np.abs(np.diff(cp))
    assert jumps.max() < 0.02   # step 0.1 in lambda
    sol = rotor.solve(tsr, tip)
    assert sol.converged.all()


def test_method1_agrees_with_method2_unstalled_and_switches_above_0_4():
    rotor, tip = _design_rotor(wecode.hawt.naca4415_wf1_airfoil(), n=10, hub=0.5)
    for lam in (5.0, 7.0, 9.0):
        for tl in (False, True):
            m1 = rotor.solve(lam, tip, method=1, tip_loss=tl)
            m2 = rotor.solve(lam, tip, method=2, tip_loss=tl)
            assert m1.converged.all()
            np.testing.assert_allclose(m1.alpha_deg, m2.alpha_deg, atol=1e-8)
            np.testing.assert_allclose(m1.a, m2.a, atol=1e-9)
            assert np.all((m1.element_method == 2) == (m2.a > 0.4))
    g = wecode.hawt.method1_graphical_solution(rotor, 6, 7.0, tip)
    i = np.argmin(np.abs(g["alpha_deg"] - g["alpha_i"]))
    assert g["cl_airfoil"][i] == pytest.approx(g["cl_required"][i], abs=0.02)
    assert g["cl_i"] == pytest.approx(rotor.airfoil.cl(g["alpha_i"]))


def test_method1_final_axial_induction_needs_tip_loss():
    # Erratum: the final a_i of Method 1 printed without F does not satisfy the velocity
    # triangle (3.127) with a' from (3.133) when F < 1; the form with F does.
    rotor, tip = _design_rotor(wecode.hawt.naca4415_wf1_airfoil(), n=10, hub=0.5)
    sol = rotor.solve(7.0, tip, method=1)
    phi = np.radians(sol.phi_deg)
    ap = wecode.hawt.angular_induction(phi, sol.solidity, sol.cl, sol.F)
    with_f = wecode.hawt.axial_induction(phi, sol.solidity, sol.cl, sol.F)
    printed = wecode.hawt.axial_induction(phi, sol.solidity, sol.cl, 1.0)
    m1 = sol.element_method == 1
    tip_el = (sol.F < 0.95) & m1
    assert tip_el.any()
    np.testing.assert_allclose(
        wecode.hawt.relative_wind_angle_from_induction(with_f, ap, sol.local_tsr)[m1], phi[m1],
        atol=1e-9)
    err = np.abs(wecode.hawt.relative_wind_angle_from_induction(printed, ap, sol.local_tsr) - phi)
    assert np.all(err[tip_el] > 1e-3)


def test_tip_node_and_hub_are_handled():
    foil = wecode.hawt.naca4415_wf1_airfoil()
    r = np.array([0.6, 2.0, 3.5, 5.0])     # last element at the tip: F = 0
    rotor = wecode.hawt.Rotor(5.0, 3, r, [0.5, 0.4, 0.3, 0.2], [8, 4, 1, 0], foil, hub_radius=0.5)
    assert rotor.dr[0] == pytest.approx(1.4 / 2 + 0.1) and rotor.dr.sum() == pytest.approx(4.5)
    sol = rotor.solve(np.array([3.0, 7.0]))
    assert sol.converged.all() and np.isfinite(sol.cp).all()
    assert np.all(sol.F[:, -1] == 0) and np.all(sol.a[:, -1] == 0)
    assert np.all(sol.c_normal[:, -1] == 0) and np.all(sol.c_tangential[:, -1] == 0)
    # the tip node: no load, no induction, phi of the undisturbed triangle atan(1/lambda)
    np.testing.assert_allclose(sol.phi_deg[:, -1], np.degrees(np.arctan(1.0 / sol.tsr)),
                               rtol=1e-14)
    assert np.all(sol.a_prime[:, -1] == 0)


def test_loads_are_dimensional_cp():
    rotor, tip = _design_rotor()
    U = np.array([6.0, 8.0])
    out = rotor.operating_point(U, 100.0, tip, air_density=1.2)
    omega = 100 * 2 * np.pi / 60
    np.testing.assert_allclose(out.tsr, omega * 5 / U)
    np.testing.assert_allclose(out.power, out.cp * 0.5 * 1.2 * np.pi * 25 * U**3)
    np.testing.assert_allclose(out.torque * omega, out.power)
    np.testing.assert_allclose(out.cp, rotor.cp(omega * 5 / U, tip, formula="torque"),
                               rtol=1e-12)
    assert np.all(out.thrust > 0) and out.converged.all()
    # the spellings of before the first release are gone (no deprecation layer)
    assert not hasattr(rotor, "loads")
    with pytest.raises(TypeError, match="rho"):
        rotor.operating_point(U, 100.0, tip, rho=1.2)


def test_shapes_scalar_and_arrays(s809_rotor):
    rotor, tip = s809_rotor
    one = rotor.solve(7.0, tip)
    assert one.a.shape == (20,) and isinstance(one.cp, float)
    many = rotor.solve([6.0, 7.0], tip)
    assert many.a.shape == (2, 20) and many.cp.shape == (2,)
    assert many.cp[1] == pytest.approx(one.cp)
    grid = rotor.cp(np.array([6.0, 7.0]), np.array([0.0, tip]))
    assert grid[1] == pytest.approx(one.cp)


@pytest.mark.parametrize("kwargs, name", [
    (dict(radius=0.0), "radius"), (dict(blades=0), "blades"),
    (dict(r=[0.5, 2.0, 6.0]), "r"), (dict(r=[3.0, 2.0, 4.0]), "r"),
    (dict(r=[0.2, 2.0, 4.0]), "r"), (dict(chord=[0.3, 0.0, 0.2]), "chord"),
    (dict(twist_deg=[1.0, np.nan, 0.0]), "twist_deg"), (dict(chord=[0.3, 0.2]), "same length"),
    (dict(airfoil=[wecode.hawt.naca4415_wf1_airfoil()] * 2), "airfoil"),
])
def test_bad_rotor_input(kwargs, name):
    args = dict(radius=5.0, blades=3, r=[1.0, 2.0, 4.0], chord=[0.3, 0.25, 0.2],
                twist_deg=[5.0, 2.0, 0.0], airfoil=wecode.hawt.naca4415_wf1_airfoil(),
                hub_radius=0.5)
    args.update(kwargs)
    with pytest.raises(ValueError, match=name):
        wecode.hawt.Rotor(**args)


def test_bad_operating_points():
    rotor, _ = _design_rotor(n=5)
    for tsr in (0.0, -1.0, np.nan):
        with pytest.raises(ValueError, match="tsr"):
            rotor.cp(tsr)
    with pytest.raises(ValueError, match="pitch_deg"):
        rotor.cp(7.0, np.nan)
    with pytest.raises(ValueError, match="method"):
        rotor.solve(7.0, method=3)
    for element in (-1, 5, 1.5):
        with pytest.raises(ValueError, match="element"):
            wecode.hawt.method1_graphical_solution(rotor, element, 7.0)


def test_one_airfoil_per_element_gives_the_same_solution():
    rotor, tip = _design_rotor(n=8)
    foil = rotor.airfoil
    copies = [wecode.Airfoil(foil.alpha_deg, foil.cl(foil.alpha_deg), foil.cd(foil.alpha_deg))
              for _ in range(8)]
    per = wecode.hawt.Rotor(rotor.radius, 3, rotor.r, rotor.chord, rotor.twist_deg, copies,
                            hub_radius=rotor.hub_radius)
    tsr = np.array([4.0, 7.0, 10.0])
    a, b = rotor.solve(tsr, tip), per.solve(tsr, tip)
    np.testing.assert_allclose(b.a, a.a, atol=1e-12)
    np.testing.assert_allclose(b.cp, a.cp, rtol=1e-12)


def test_fixed_point_starts_on_sections_without_lift():
    # A root cylinder (C_l = 0 everywhere) has no design point; the book's iteration must
    # still start there (from a = 1/3) and reach the same solution as the bracketed solver:
    # no lift, so no induction with drag left out of it (3.131), (3.133).
    cylinder = wecode.Airfoil([-180.0, 0.0, 180.0], [0.0, 0.0, 0.0], [0.5, 0.5, 0.5])
    with pytest.raises(ValueError):
        cylinder.design_point()

    class TableOnly:        # any object with cl() and cd() is an airfoil for the solver
        cl = staticmethod(wecode.hawt.s809_airfoil().cl)
        cd = staticmethod(wecode.hawt.s809_airfoil().cd)

    r = np.linspace(0.7, 4.9, 8)
    foils = [cylinder, cylinder] + [TableOnly()] * 2 + [wecode.hawt.s809_airfoil()] * 4
    rotor = wecode.hawt.Rotor(5.0, 3, r, 0.3, 8.0 * (1 - r / 5.0), foils, hub_radius=0.5)
    fp = rotor.solve([3.0, 5.0], method="fixed_point")
    ref = rotor.solve([3.0, 5.0])
    assert fp.converged.all() and ref.converged.all()
    np.testing.assert_array_equal(fp.a[:, :2], 0.0)
    np.testing.assert_array_equal(fp.a_prime[:, :2], 0.0)
    np.testing.assert_allclose(fp.a, ref.a, atol=1e-8)
    np.testing.assert_allclose(fp.a_prime, ref.a_prime, atol=1e-8)
    np.testing.assert_allclose(fp.cp_3_134, ref.cp_3_134, rtol=1e-8)
    # the tip element is in Buhl's high-induction state (C_T,r > 0.96F with F < 1): both
    # solvers must flag it, so that (3.134) is not applied where its momentum relations fail
    assert fp.high_induction[:, -1].any()
    np.testing.assert_array_equal(fp.high_induction, ref.high_induction)
    np.testing.assert_allclose(fp.cp, ref.cp, rtol=1e-8)


@pytest.mark.parametrize("kwargs, name", [
    (dict(method=3), "method"), (dict(method="Method2"), "method"), (dict(method=True), "method"),
    (dict(high_induction_model="glauert"), "high_induction_model"),
    (dict(max_iter=10), "max_iter"), (dict(relaxation=0.5), "relaxation"),
    (dict(method="method1", max_iter=10), "max_iter"),
    (dict(method="fixed_point", max_iter=0), "max_iter"),
    (dict(method="fixed_point", relaxation=1.5), "relaxation"),
    (dict(method="method1", induction_drag=True), "induction_drag"),
    (dict(method="simplified"), "LinearAirfoil"),
])
def test_options_are_checked_before_solving(s809_rotor, kwargs, name):
    rotor, tip = s809_rotor
    calls = []
    import wecode.hawt._bem_solve as solvers
    original = dict(solvers.SOLVERS)
    try:
        for key, f in original.items():
            solvers.SOLVERS[key] = lambda *a, f=f, **k: calls.append(1) or f(*a, **k)
        with pytest.raises(ValueError, match=name):
            rotor.solve(np.linspace(2, 12, 50), tip, **kwargs)
    finally:
        solvers.SOLVERS.update(original)
    assert not calls          # raised before any solving


def test_method_names_and_aliases_agree(s809_rotor):
    rotor, tip = s809_rotor
    tsr = np.array([4.0, 7.0, 10.0])
    np.testing.assert_array_equal(rotor.solve(tsr, tip, method=2).a,
                                  rotor.solve(tsr, tip, method="bracketed").a)
    np.testing.assert_array_equal(rotor.solve(tsr, tip, method=1).a,
                                  rotor.solve(tsr, tip, method="method1").a)


def test_results_are_frozen_and_scalars_are_floats(s809_rotor):
    import dataclasses
    rotor, tip = s809_rotor
    sol = rotor.solve(7.0, tip)
    with pytest.raises(dataclasses.FrozenInstanceError):
        sol.cp = 0.0
    op = rotor.operating_point(8.0, 100.0, tip)
    assert all(type(getattr(op, f)) is float for f in ("tsr", "torque", "power", "thrust",
                                                         "cp", "ct"))
    assert op.converged is True and op.unconverged_elements == 0
    assert op.torque == pytest.approx(rotor.torque(8.0, 100.0, tip))
    assert op.power == pytest.approx(rotor.power(8.0, 100.0, tip))
    frame = rotor.operating_points([8.0, 9.0], 100.0, tip)
    assert list(frame["torque_Nm"]) == pytest.approx(list(rotor.torque([8.0, 9.0], 100.0, tip)))
    # the methods belong to the class itself: nothing is attached at import time
    for name in ("torque", "power", "operating_points", "operating_point"):
        assert name in vars(wecode.hawt.Rotor)


def test_names_of_before_the_first_release_are_gone(s809_rotor):
    rotor, _ = s809_rotor
    for old in ("rotor_torque", "rotor_power", "rotor_operating_points", "relative_wind_angle",
                "angle_of_attack"):
        assert not hasattr(wecode.hawt, old), old
    for old in ("cn", "cp_torque", "ct_rotor", "method"):
        assert not hasattr(wecode.hawt.BEMSolution, old), old
    with pytest.raises(TypeError, match="high_induction"):
        rotor.solve(7.0, 0.0, high_induction="buhl")
