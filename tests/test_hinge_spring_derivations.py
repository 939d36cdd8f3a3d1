"""Section 4.4.2: the sympy derivations of the hinge-spring model, and the functions against them."""
import numpy as np
import pytest
import sympy as sp

import wecode
from wecode.derivations import (flapping_equation_derivation, hinge_offset_derivation,
                                inertia_derivation, offset_derivation, yaw_moment_derivation)
from wecode.hinge_spring.errata import ERRATA


@pytest.mark.equation("4.50", "4.51")
def test_uniform_inertia_from_the_integral():
    d = inertia_derivation()
    s = d.symbols
    assert sp.simplify(d.no_offset - s["m_B"] * s["R"] ** 2 / 3) == 0
    # the numerical integral (4.50) of a uniform distribution, and the closed form (4.51)
    r = np.linspace(0.0, 20.0, 3)
    assert wecode.hinge_spring.flap_inertia(r, np.full(3, 1500.0 / 20.0)) == pytest.approx(
        float(d.no_offset.subs({s["m_B"]: 1500.0, s["R"]: 20.0})), rel=1e-14)
    assert wecode.hinge_spring.uniform_blade_flap_inertia(1500.0, 20.0) == pytest.approx(
        float(d.no_offset.subs({s["m_B"]: 1500.0, s["R"]: 20.0})), rel=1e-14)


@pytest.mark.equation("4.50")
def test_inertia_integral_exact_for_tapered_blade():
    # A linearly tapered blade: mu = mu0 (1 - 0.7 r/R); exact sympy integral of r^2 mu.
    rr, big_r, mu0 = sp.symbols("r R mu0", positive=True)
    exact = sp.integrate(rr**2 * mu0 * (1 - sp.Rational(7, 10) * rr / big_r), (rr, 0, big_r))
    val = float(exact.subs({big_r: 30.0, mu0: 200.0}))
    r = np.linspace(0.0, 30.0, 7)
    assert wecode.hinge_spring.flap_inertia(r, 200.0 * (1 - 0.7 * r / 30.0)) == pytest.approx(val, rel=1e-13)


@pytest.mark.equation("4.59", "4.74")
def test_offset_inertia_and_epsilon():
    d = inertia_derivation()
    o = offset_derivation()
    s = d.symbols
    e = s["e"]
    # The moment integral of a uniform blade of mass m_B hinged at eR:
    assert sp.simplify(o.flap_inertia - d.with_offset.subs(
        {s["m_B"]: o.symbols["m_B"], s["R"]: o.symbols["R"], e: o.symbols["e"]})) == 0
    assert sp.simplify(o.epsilon - 3 * o.symbols["e"] / (2 * (1 - o.symbols["e"]))) == 0
    # The printed (4.59) is inconsistent with (4.74)'s m_B e r_g R/I_b = 3e/[2(1-e)]:
    assert sp.simplify(d.epsilon_printed_pair - 3 * e / (2 * (1 - e))) != 0
    assert sp.simplify(d.printed_4_59 - d.full_blade_reading) == 0  # the other reading
    assert any(x.number == "4.59" for x in ERRATA)
    # Functions against the derivation and against element sums (an independent quadrature)
    m, big_r = 2200.0, 27.0
    for ev in (0.0, 0.05, 0.2):
        ib = wecode.hinge_spring.uniform_blade_flap_inertia(m, big_r, ev)
        assert ib == pytest.approx(float(d.with_offset.subs(
            {s["m_B"]: m, s["R"]: big_r, e: ev})), rel=1e-14)
        r, dm = wecode.hinge_spring.uniform_blade_elements(m, big_r, ev, n_elements=3)
        assert np.sum(r**2 * dm) == pytest.approx(ib, rel=1e-13)
        eps_elements = ev * big_r * wecode.hinge_spring.first_mass_moment(r, dm) / ib
        assert wecode.hinge_spring.offset_term(ev) == pytest.approx(eps_elements, rel=1e-13, abs=1e-15)


@pytest.mark.equation("4.68", "4.69", "4.70", "4.71", "4.72", "4.73")
def test_flapping_equation_4_70_to_4_73():
    d = flapping_equation_derivation()
    s = d.symbols
    b, bdd, om, psi, g, k, ib, mrg = (s[x] for x in ("beta", "betaddot", "Omega", "psi", "g",
                                                     "K_beta", "I_b", "m_Br_g"))
    printed_72 = (ib * bdd + ib * sp.cos(b) * om**2 * sp.sin(b)
                  + g * sp.cos(psi) * sp.sin(b) * mrg + k * b)
    assert sp.simplify(d.eq_4_72 - printed_72) == 0
    printed_73 = bdd + (om**2 + s["G"] * sp.cos(psi) + k / ib) * b
    assert sp.simplify(d.eq_4_73 - printed_73) == 0
    assert d.small_angle == {sp.sin(b): b, sp.cos(b): 1}
    # the neglected term is third order in beta
    assert sp.Poly(d.remainder, b).degree() == 3
    # Numerically: (4.72)/I_b from the function equals the derived expression, and its
    # linearisation is flap_acceleration (4.73) to O(beta^3).
    r, dm = wecode.hinge_spring.uniform_blade_elements(1800.0, 24.0)
    inertia = float(np.sum(r**2 * dm))
    vals = {om: 2.1, psi: 0.7, g: 9.80665, k: 3.0e5, ib: inertia}
    vals[mrg] = wecode.hinge_spring.first_mass_moment(r, dm)
    assert vals[mrg] == pytest.approx(1800.0 * 12.0, rel=1e-13)   # m_B R/2 (4.71)
    big_g = 9.80665 * vals[mrg] / vals[ib]
    for beta in (1e-3, 0.3):
        vals[b] = beta
        bdd_72 = float(sp.solve(d.eq_4_72.subs(vals), bdd)[0])
        got = wecode.hinge_spring.flap_acceleration_nonlinear(beta, 0.7, 2.1, 3.0e5 / inertia,
                                                              gravity_term=big_g)
        assert got == pytest.approx(bdd_72, rel=1e-12)
        # the element moments (4.68)-(4.70), summed over the blade, balance at this beta-ddot
        residual = wecode.hinge_spring.flap_moment_sum(beta, got, 0.7, 2.1, spring_constant=3.0e5, r=r,
                                                        dm=dm)
        assert abs(residual) < 1e-10 * inertia * abs(got)
        assert abs(wecode.hinge_spring.flap_moment_sum(beta, 1.01 * got, 0.7, 2.1,
                                                       spring_constant=3.0e5, r=r, dm=dm)) > (
            1e-3 * inertia * abs(got))
        lin = wecode.hinge_spring.flap_acceleration(beta, 0.7, 2.1, 3.0e5 / inertia, gravity_term=big_g)
        assert abs(lin - bdd_72) <= 1.2 * abs(float(d.remainder.subs(vals)))


@pytest.mark.equation("4.75", "4.61", "4.74")
def test_offset_flapping_equation_4_75():
    o = offset_derivation()
    s = o.symbols
    named = o.stiffness_named.subs({s["varepsilon"]: o.epsilon, s["G"]: o.gravity_term,
                                    s["I_b"]: o.flap_inertia})
    assert sp.simplify(o.stiffness - named) == 0
    assert o.inertia_coefficient == 1
    printed_75 = s["betaddot"] + (s["Omega"] ** 2 * (1 + s["varepsilon"])
                                  + s["G"] * sp.cos(s["psi"]) + s["K_beta"] / s["I_b"]) * s["beta"]
    assert sp.simplify(o.eq_4_75 - printed_75) == 0
    # G of a uniform blade hinged at eR: 3g/[2R(1-e)], as gravity_term gives
    assert sp.simplify(o.gravity_term - 3 * s["g"] / (2 * s["R"] * (1 - s["e"]))) == 0
    m, big_r, ev = 1500.0, 20.0, 0.1
    ib = wecode.hinge_spring.uniform_blade_flap_inertia(m, big_r, ev)
    gt = wecode.hinge_spring.gravity_term(m, big_r * (1 - ev) / 2, ib)
    assert gt == pytest.approx(3 * 9.80665 / (2 * big_r * (1 - ev)), rel=1e-14)
    # the function (4.75) against the derived linear balance, numerically
    vals = {s["e"]: ev, s["R"]: big_r, s["m_B"]: m, s["g"]: 9.80665, s["K_beta"]: 2.0e5,
            s["Omega"]: 2.5, s["psi"]: 2.0, s["beta"]: 0.01}
    bdd = -float(o.stiffness.subs(vals)) * 0.01
    got = wecode.hinge_spring.flap_acceleration(0.01, 2.0, 2.5, 2.0e5 / ib, wecode.hinge_spring.offset_term(ev), gt)
    assert got == pytest.approx(bdd, rel=1e-12)


@pytest.mark.equation("4.58", "4.57")
def test_hinge_offset_solved_from_z_and_round_trip():
    d = hinge_offset_derivation()
    assert sp.simplify(d.e_of_z - d.printed_4_58) == 0
    assert d.round_trip_z == d.symbols["Z"]
    assert d.round_trip_e == d.symbols["e"]
    # numerically, through the public functions: model frequencies built from e give back e
    e = np.array([0.0, 0.02, 0.1, 0.3])
    omega, wnr = 2.2, 5.0
    wr = wecode.hinge_spring.rotating_flap_frequency(wnr, omega, wecode.hinge_spring.offset_term(e))
    np.testing.assert_allclose(wecode.hinge_spring.hinge_offset(wr, wnr, omega), e, atol=1e-14)
    z = wecode.hinge_spring.rotational_stiffening_ratio(wr, wnr, omega)
    np.testing.assert_allclose(z, 1 + 3 * e / (2 * (1 - e)), rtol=1e-13)


@pytest.mark.equation("4.76")
def test_yaw_moment_from_element_kinematics():
    d = yaw_moment_derivation()
    s = d.symbols
    assert sp.simplify(d.acceleration_out_of_plane
                       - 2 * s["q"] * s["Omega"] * s["r"] * sp.cos(s["psi"])) == 0
    expected = d.moment
    q, om, ib = 0.05, 2.0, 3.0e4
    psi = np.linspace(0, 2 * np.pi, 7)
    fn = sp.lambdify((s["q"], s["Omega"], s["psi"], s["I_b"]), expected, "numpy")
    np.testing.assert_allclose(wecode.hinge_spring.yaw_gyroscopic_moment(q, om, azimuth=psi, flap_inertia=ib), fn(q, om, psi, ib),
                               rtol=1e-13, atol=1e-9)
