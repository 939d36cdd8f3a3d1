"""Section 4.4.1: loads on the ideal rotor, Eqs. (4.39)-(4.47), checked independently."""
import numpy as np
import pytest
import sympy as sp
from scipy import integrate

import wecode
from wecode.derivations import (betz_limit, edgewise_derivation, root_flap_moment_derivation,
                                torque_derivation)
from wecode.loads.errata import ERRATA

RHO = 1.225


@pytest.mark.equation("4.39")
def test_thrust_is_momentum_thrust_of_the_betz_disc():
    # Independent: the actuator disc's C_T = 4a(1-a) at the Betz optimum a = 1/3 (sympy), and
    # thrust = mass flow times the velocity drop U - U(1-2a), integrated numerically.
    d = betz_limit()
    ct = float(d.thrust_coefficient.subs(d.a, d.a_optimum))
    assert ct == pytest.approx(8 / 9, rel=1e-15)
    u = np.array([4.0, 8.0, 12.0])
    r = np.array([10.0, 20.0, 40.0])[:, None]
    a = 1 / 3
    mdot = RHO * np.pi * r**2 * u * (1 - a)
    momentum_thrust = mdot * (u - u * (1 - 2 * a))
    np.testing.assert_allclose(wecode.loads.rotor_thrust(u, r), momentum_thrust, rtol=1e-13)
    # quadratic in U, quadratic in R
    assert wecode.loads.rotor_thrust(20.0, 10.0) == pytest.approx(4 * wecode.loads.rotor_thrust(10.0, 10.0))
    assert wecode.loads.rotor_thrust(10.0, 20.0) == pytest.approx(4 * wecode.loads.rotor_thrust(10.0, 10.0))


@pytest.mark.equation("4.40", "4.41")
def test_root_moment_integral_equals_closed_form():
    d = root_flap_moment_derivation()
    assert sp.simplify(d.moment_integral - d.closed_form) == 0
    assert d.lever_arm == sp.Rational(2, 3) * d.symbols["R"]
    u = np.linspace(3.0, 25.0, 12)[:, None, None]
    r = np.array([5.0, 20.0, 60.0])[None, :, None]
    b = np.array([1, 2, 3])
    closed = wecode.loads.root_flap_moment(wecode.loads.rotor_thrust(u, r), r, b)
    numeric = wecode.loads.root_flap_moment_integral(u, r, b)
    assert closed.shape == (12, 3, 3)
    np.testing.assert_allclose(numeric, closed, rtol=1e-13)
    # and a third method: adaptive quadrature of r dT at one point
    quad, _ = integrate.quad(lambda x: x * (8 / 9) * 0.5 * RHO * 11.0**2 * 2 * np.pi * x, 0, 30.0)
    assert wecode.loads.root_flap_moment_integral(11.0, 30.0, 3) == pytest.approx(quad / 3, rel=1e-12)
    assert wecode.loads.root_flap_moment(wecode.loads.rotor_thrust(11.0, 30.0), 30.0, 3) == pytest.approx(
        quad / 3, rel=1e-12)


@pytest.mark.equation("4.40")
def test_root_moment_integral_with_any_thrust_coefficient_and_nodes():
    # Exact for the quadratic integrand from 2 nodes up; one node (midpoint) is not exact.
    ref = wecode.loads.root_flap_moment_integral(9.0, 15.0, 2, thrust_coefficient=0.5, n_points=24)
    assert wecode.loads.root_flap_moment_integral(9.0, 15.0, 2, thrust_coefficient=0.5,
                                                  n_points=2) == pytest.approx(ref, rel=1e-14)
    assert wecode.loads.root_flap_moment_integral(9.0, 15.0, 2, thrust_coefficient=0.5,
                                                  n_points=1) != pytest.approx(ref, rel=1e-3)
    with pytest.raises(ValueError, match="n_points"):
        wecode.loads.root_flap_moment_integral(9.0, 15.0, 2, n_points=0)


@pytest.mark.equation("4.42")
def test_root_stress_of_rectangular_section_is_six_m_over_b_h_squared():
    # Independent: a rectangular b x h section has section modulus b h^2/6; and the stress
    # obtained by integrating sigma(y) y dA over the section recovers the moment.
    width, height, moment = 0.4, 0.12, 2.5e5
    inertia = width * height**3 / 12
    sigma = wecode.loads.root_flap_stress(moment, height / 2, inertia)
    assert sigma == pytest.approx(6 * moment / (width * height**2), rel=1e-14)
    y = np.linspace(-height / 2, height / 2, 2001)
    stress = wecode.loads.root_flap_stress(moment, np.abs(y), inertia) * np.sign(y)
    assert integrate.trapezoid(stress * y * width, y) == pytest.approx(moment, rel=1e-6)


@pytest.mark.equation("4.43")
def test_root_shear_is_blade_share_of_integrated_thrust():
    u, r, b = 10.0, 25.0, 3
    total, _ = integrate.quad(lambda x: (8 / 9) * 0.5 * RHO * u**2 * 2 * np.pi * x, 0, r)
    assert wecode.loads.root_flap_shear(wecode.loads.rotor_thrust(u, r), b) == pytest.approx(total / b)
    # B blades carry the whole thrust
    t = wecode.loads.rotor_thrust(u, r)
    np.testing.assert_allclose(wecode.loads.root_flap_shear(t, np.arange(1, 5)) * np.arange(1, 5), t)


@pytest.mark.equation("4.44")
def test_ideal_torque_times_speed_is_betz_power():
    d = torque_derivation()
    s = d.symbols
    assert sp.simplify(d.ideal_torque - sp.Rational(8, 27) * s["rho"] * sp.pi * s["R"] ** 2
                       * s["U"] ** 3 / s["Omega"]) == 0
    assert d.torque_dimensions == sp.Symbol("M", positive=True) * sp.Symbol(
        "L", positive=True) ** 2 / sp.Symbol("T", positive=True) ** 2
    cp = float(betz_limit().cp_max)
    u = np.array([5.0, 10.0, 15.0])
    omega = np.array([1.0, 2.0, 3.0])
    q = wecode.loads.ideal_rotor_torque(u, 30.0, omega)
    np.testing.assert_allclose(q * omega, cp * 0.5 * RHO * np.pi * 30.0**2 * u**3, rtol=1e-14)
    with pytest.raises(ValueError, match="rotor_speed must be > 0"):
        wecode.loads.ideal_rotor_torque(10.0, 30.0, 0.0)


@pytest.mark.equation("4.45", "4.44")
def test_torque_coefficient_form_and_dimensions():
    d = torque_derivation()
    s = d.symbols
    # Q = C_P (1/2) rho pi R^2 U^3 / Omega with C_P = C_Q lambda, lambda = Omega R/U:
    assert sp.simplify(d.torque_from_cq - d.corrected_4_45) == 0
    assert sp.simplify(d.torque_from_cq - d.printed_4_45) != 0
    assert d.corrected_dimensions == d.torque_dimensions
    assert d.printed_dimensions == d.torque_dimensions / s["R"].subs(s["R"], sp.Symbol(
        "L", positive=True))
    # numerically: C_Q = C_P/lambda of the ideal rotor gives the ideal torque at Omega = lambda U/R
    u, r = np.array([6.0, 9.0, 12.0]), np.array([12.0, 35.0, 60.0])
    lam = np.array([4.0, 7.0, 10.0])
    cq = wecode.loads.torque_coefficient(16 / 27, lam)
    np.testing.assert_allclose(wecode.loads.torque_from_coefficient(cq, u, r),
                               wecode.loads.ideal_rotor_torque(u, r, lam * u / r), rtol=1e-14)
    assert any(e.number == "4.45" for e in ERRATA)


@pytest.mark.equation("4.46", "4.47")
def test_edgewise_moment_and_shear_from_tangential_load():
    d = edgewise_derivation()
    s = d.symbols
    assert sp.simplify(d.shear_over_moment - 2 / s["R"]) == 0
    u, r, omega, b = 11.0, 40.0, 1.8, 3
    f = wecode.loads.ideal_tangential_force_per_length(u, omega, b)
    # moment of the tangential force about the axis, by adaptive quadrature, is Q/B (4.46)
    m_quad, _ = integrate.quad(lambda x: x * f, 0, r)
    q = wecode.loads.ideal_rotor_torque(u, r, omega)
    assert wecode.loads.root_edgewise_moment(q, b) == pytest.approx(m_quad, rel=1e-12)
    # its integral is the root edgewise shear (4.47): uniform load -> f R
    stations = np.linspace(0, r, 5)
    assert wecode.loads.root_edgewise_shear(stations, np.full(5, f)) == pytest.approx(f * r)
    assert wecode.loads.root_edgewise_shear(stations, np.full(5, f)) == pytest.approx(
        2 * wecode.loads.root_edgewise_moment(q, b) / r, rel=1e-12)


@pytest.mark.equation("4.47")
def test_edgewise_shear_integrates_any_distribution():
    r = np.linspace(2.0, 30.0, 4001)
    f = 50 + 3 * r - 0.05 * r**2
    exact, _ = integrate.quad(lambda x: 50 + 3 * x - 0.05 * x**2, 2.0, 30.0)
    assert wecode.loads.root_edgewise_shear(r, f) == pytest.approx(exact, rel=1e-7)
    # several operating points at once (leading axis)
    two = wecode.loads.root_edgewise_shear(r, np.stack([f, 2 * f]))
    np.testing.assert_allclose(two, [exact, 2 * exact], rtol=1e-7)
    with pytest.raises(ValueError, match="strictly increasing"):
        wecode.loads.root_edgewise_shear([0.0, 2.0, 1.0], [1.0, 1.0, 1.0])
    with pytest.raises(ValueError, match="same length"):
        wecode.loads.root_edgewise_shear([0.0, 1.0], [1.0, 1.0, 1.0])


@pytest.mark.equation("4.39", "4.41", "4.43", "4.44", "4.46", "4.47")
def test_ideal_rotor_loads_sweep_scales_as_u_squared():
    u = np.array([5.0, 10.0, 20.0])[:, None]
    r = np.array([10.0, 40.0])[None, :]
    out = wecode.loads.ideal_rotor_loads(u, r, 7.0, 3)
    for key in ("thrust", "flap_moment", "flap_shear", "torque", "edgewise_moment",
                "edgewise_shear"):
        assert np.shape(out[key]) == (3, 2)
        # at fixed tip speed ratio every load goes as U^2 (the book's statement)
        np.testing.assert_allclose(out[key][1] / out[key][0], 4.0, rtol=1e-12)
    np.testing.assert_allclose(out["rotor_speed"] * r / u, 7.0)
    np.testing.assert_allclose(out["torque_coefficient"], 16 / 27 / 7.0)


def test_bad_input_names_the_parameter():
    with pytest.raises(ValueError, match="radius"):
        wecode.loads.rotor_thrust(10.0, -1.0)
    with pytest.raises(ValueError, match="wind_speed"):
        wecode.loads.rotor_thrust(-1.0, 10.0)
    with pytest.raises(ValueError, match="blades"):
        wecode.loads.root_flap_moment(1e5, 10.0, 0)
    with pytest.raises(ValueError, match="rotor_speed"):
        wecode.loads.ideal_tangential_force_per_length(10.0, -2.0, 3)
    with pytest.raises(ValueError, match="tsr"):
        wecode.loads.torque_coefficient(0.4, 0.0)
    with pytest.raises(ValueError, match="area_moment"):
        wecode.loads.root_flap_stress(1.0, 0.1, 0.0)


@pytest.mark.equation("4.41", "4.46")
def test_flap_to_edgewise_moment_ratio_is_tip_speed_ratio():
    # (8/9)(2/3) / (16/(27 lambda)) = lambda, for any wind speed, radius and blade number
    lam = np.array([3.0, 7.0, 11.0])
    out = wecode.loads.ideal_rotor_loads(9.0, 25.0, lam, 2)
    np.testing.assert_allclose(out["flap_moment"] / out["edgewise_moment"], lam, rtol=1e-13)
