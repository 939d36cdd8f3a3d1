"""Section 3.14.2.1: momentum, blade elements, power and the single stream tube solver,
Eqs. (3.151)-(3.164), checked against vector geometry, scipy quadrature and energy conservation."""
import numpy as np
import pytest
from scipy import integrate

from wecode import vawt
from wecode.derivations import betz_limit, vawt_energy_identity

LINEAR = vawt.SymmetricLinearAirfoil(2 * np.pi, 0.0)
DRAG = vawt.SymmetricLinearAirfoil(2 * np.pi, 0.015)
STALL = vawt.SymmetricLinearAirfoil(2 * np.pi, 0.01, alpha_stall_deg=12.0)


def _lift_drag_vectors(phi, lam, a, u, airfoil, rho, chord):
    """Lift and drag force vectors per unit length from plain vector geometry.

    Wind along +x, blade at R(cos φ, sin φ) turning counter-clockwise (Figure 3.36).  Lift is
    perpendicular to the relative wind, drag along it, and both are found without the book's
    projected forms cos(α + φ) or C_l sin α − C_d cos α.
    """
    e_t = np.array([-np.sin(phi), np.cos(phi)])
    e_r = np.array([np.cos(phi), np.sin(phi)])
    rel = np.array([u * (1 - a), 0.0]) - lam * u * e_t
    speed = np.linalg.norm(rel)
    along = -rel @ e_t
    alpha = np.arctan2(rel @ e_r, along)
    cl = float(airfoil.cl(np.array([np.degrees(alpha)]))[0])
    cd = float(airfoil.cd(np.array([np.degrees(alpha)]))[0])
    q = 0.5 * rho * speed**2 * chord
    drag_dir = rel / speed
    # lift: the relative wind's direction turned by +90° (counter-clockwise, the rotor's sense),
    # which points outwards (+e_r) at α = 0 on the chord line
    lift_dir = np.array([-drag_dir[1], drag_dir[0]])
    return q * cl * lift_dir, q * cd * drag_dir, e_t


@pytest.mark.equation("3.151", "3.152", "3.153", "3.154")
def test_momentum_chain_matches_the_actuator_disc_thrust():
    radius, u, rho = 3.0, 9.0, 1.2
    a = np.linspace(0.0, 0.5, 11)
    du = vawt.velocity_change(u, a)
    np.testing.assert_allclose(du, 2 * a * u, rtol=1e-14, atol=1e-14)
    force = vawt.streamwise_force_from_momentum(vawt.mass_flow_per_height(radius, u, a, rho), du)
    np.testing.assert_allclose(force, vawt.momentum_streamwise_force(radius, u, a, rho),
                               rtol=1e-13)
    # independent: actuator disc thrust coefficient (sympy, Section 3.2) on the width 2R
    betz = betz_limit()
    ct = np.array([float(betz.thrust_coefficient.subs(betz.a, x)) for x in a])
    np.testing.assert_allclose(force, 0.5 * rho * 2 * radius * u**2 * ct, rtol=1e-13)


@pytest.mark.equation("3.155")
def test_blade_element_force_matches_quadrature_of_vector_lift():
    u, lam, a, blades, chord, rho = 7.0, 4.0, 0.15, 3, 0.2, 1.225

    def fx(phi):
        lift, _, _ = _lift_drag_vectors(phi, lam, a, u, STALL, rho, chord)
        return lift[0]

    expected = blades / (2 * np.pi) * integrate.quad(fx, 0, 2 * np.pi, limit=200,
                                                     points=np.linspace(0, 2 * np.pi, 30))[0]
    # stall makes the integrand jump: the trapezoidal rule converges like O(h) there
    got = vawt.blade_element_streamwise_force(u, lam, a, blades, chord, STALL, rho,
                                              n_azimuth=4000)
    assert got == pytest.approx(expected, rel=2e-3)

    def fx_smooth(phi):
        return _lift_drag_vectors(phi, lam, a, u, DRAG, rho, chord)[0][0]

    expected = blades / (2 * np.pi) * integrate.quad(fx_smooth, 0, 2 * np.pi, limit=200)[0]
    got = vawt.blade_element_streamwise_force(u, lam, a, blades, chord, DRAG, rho)
    assert got == pytest.approx(expected, rel=1e-10)


@pytest.mark.equation("3.156", "3.157", "3.158")
def test_book_scheme_in_y_satisfies_the_momentum_balance():
    sigma = 0.15
    y = np.array([2.0, 4.0, 7.0, 11.0])
    for airfoil in (LINEAR, STALL):
        a = vawt.induction_from_y(y, sigma, airfoil)
        lam = vawt.tsr_from_y(y, a)
        np.testing.assert_allclose(lam / (1 - a), y, rtol=1e-14)
        # substitute into (3.156), evaluated in λ and a: it must balance
        rhs = vawt.blade_element_induction_term(lam, a, sigma, airfoil)
        np.testing.assert_allclose(rhs, a * (1 - a), rtol=1e-10)


@pytest.mark.equation("3.156", "3.154", "3.155")
def test_solver_balances_momentum_and_blade_element_forces():
    radius, u, blades, sigma = 2.0, 8.0, 3, 0.2
    chord = sigma * radius / blades
    lam = np.linspace(1.5, 6.0, 10)
    res = vawt.single_streamtube(lam, sigma, STALL)
    np.testing.assert_allclose(vawt.blade_element_induction_term(lam, res.a, sigma, STALL),
                               res.a * (1 - res.a), rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(
        vawt.blade_element_streamwise_force(u, lam, res.a, blades, chord, STALL),
        vawt.momentum_streamwise_force(radius, u, res.a), rtol=1e-9)


@pytest.mark.equation("3.159")
def test_mean_power_of_a_known_torque_signal():
    phi = np.arange(72) * 2 * np.pi / 72
    q = 120.0 + 80.0 * np.cos(3 * phi) + 15.0 * np.sin(phi)   # three-bladed ripple
    # analytic mean of Q over a revolution is 120 N m
    assert vawt.mean_power(10.0, q) == pytest.approx(1200.0, rel=1e-12)
    # several rotors at once along the first axis
    np.testing.assert_allclose(vawt.mean_power(np.array([1.0, 2.0]), np.stack([q, 2 * q])),
                               [120.0, 480.0])


@pytest.mark.equation("3.160")
def test_tangential_force_is_the_chordwise_projection_of_lift_and_drag():
    u, a, chord, rho = 6.0, 0.2, 0.3, 1.1
    for lam, phi in [(3.0, 0.4), (1.2, 2.5), (0.6, 4.4), (5.0, 5.9)]:
        lift, drag, e_t = _lift_drag_vectors(phi, lam, a, u, STALL, rho, chord)
        alpha = vawt.angle_of_attack(phi, lam, a)
        cl = STALL.cl(np.degrees(alpha))
        cd = STALL.cd(np.degrees(alpha))
        w = vawt.relative_velocity(phi, lam * u, u, a)
        got = vawt.tangential_force_per_length(w, chord, alpha, cl, cd, rho)
        assert got == pytest.approx((lift + drag) @ e_t, rel=1e-12, abs=1e-12)


@pytest.mark.equation("3.161", "3.162", "3.159", "3.163", "3.164")
def test_torque_and_power_chain_reproduces_3_162():
    """Q = B R H F_T (3.161, corrected), averaged (3.159), equals (3.162); C_P (3.163) = (3.164).

    With the printed Q = B H F_T the power would be short by the factor R (here 2.5).
    """
    radius, height, blades, chord, u, a = 2.5, 5.0, 3, 0.15, 8.0, 0.12
    omega = 16.0   # rad/s: λ = 5
    n = 360
    phi = (np.arange(n) + 0.5) * 2 * np.pi / n
    lam = omega * radius / u
    alpha = vawt.angle_of_attack(phi, lam, a)
    ft = vawt.tangential_force_per_length(vawt.relative_velocity(phi, omega * radius, u, a),
                                          chord, alpha, DRAG.cl(np.degrees(alpha)),
                                          DRAG.cd(np.degrees(alpha)))
    torque = vawt.torque_from_tangential_force(ft, radius, height, blades)
    p_from_torque = vawt.mean_power(omega, torque)
    p = vawt.straight_blade_power(omega, radius, height, blades, chord, u, a, DRAG, n_azimuth=n)
    assert p_from_torque == pytest.approx(p, rel=1e-12)
    assert p_from_torque / (blades * height * np.mean(ft) * omega) == pytest.approx(radius)
    cp = vawt.power_coefficient_from_power(p, radius, height, u)
    assert cp == pytest.approx(vawt.single_streamtube_power_coefficient(
        lam, a, blades * chord / radius, DRAG, n_azimuth=n), rel=1e-12)


@pytest.mark.equation("3.164")
def test_power_coefficient_against_scipy_quadrature_of_the_printed_integrand():
    lam, a, sigma = 3.0, 0.18, 0.25

    def integrand(phi):
        al = np.arctan2((1 - a) * np.cos(phi), lam + (1 - a) * np.sin(phi))
        w2 = (lam + (1 - a) * np.sin(phi)) ** 2 + ((1 - a) * np.cos(phi)) ** 2
        cl = float(DRAG.cl(np.array([np.degrees(al)]))[0])
        cd = float(DRAG.cd(np.array([np.degrees(al)]))[0])
        # the printed form C_l sin α (1 − C_d/(C_l tan α))
        return w2 * cl * np.sin(al) * (1 - cd / (cl * np.tan(al)))

    # the printed form is 0/0 where α = 0 (φ = π/2, 3π/2); the integrand is periodic, so the
    # interval is shifted to keep those points off quad's nodes
    quad = lam / (4 * np.pi) * sigma * integrate.quad(integrand, 0.1, 0.1 + 2 * np.pi,
                                                      limit=400)[0]
    got = vawt.single_streamtube_power_coefficient(lam, a, sigma, DRAG)
    assert got == pytest.approx(quad, rel=1e-10)


class _ZeroDragStall:
    """Stalling lift (linear to 10°, flat plate beyond) and no drag at all."""

    _lift = vawt.SymmetricLinearAirfoil(5.5, 0.0, alpha_stall_deg=10.0)

    def cl(self, alpha_deg):
        return self._lift.cl(alpha_deg)

    def cd(self, alpha_deg):
        return np.zeros(np.shape(alpha_deg))


@pytest.mark.equation("3.164")
def test_without_drag_the_power_is_thrust_times_rotor_wind_speed():
    # Energy conservation, independent of the model's algebra: lift does no work in the
    # blade's frame, so C_P = C_T (1 - a) = 4a(1-a)^2 at the solution (sympy identity too).
    assert vawt_energy_identity() == 0
    for airfoil in (LINEAR, _ZeroDragStall()):
        lam = np.linspace(1.0, 8.0, 15)
        res = vawt.single_streamtube(lam, 0.12, airfoil, errors="flag")
        ok = res.converged
        assert ok.sum() >= 10
        np.testing.assert_allclose(res.cp[ok], 4 * res.a[ok] * (1 - res.a[ok]) ** 2, rtol=1e-9)
        direct = vawt.single_streamtube_power_coefficient(lam[ok], res.a[ok], 0.12, airfoil)
        np.testing.assert_allclose(direct, res.cp[ok], rtol=1e-12)


def test_solver_keeps_a_below_half_and_cp_below_betz():
    for sigma in (0.05, 0.1, 0.2, 0.4):
        lam = np.linspace(0.5, 14.0, 60)
        for airfoil in (LINEAR, STALL):
            res = vawt.single_streamtube(lam, sigma, airfoil, errors="flag")
            ok = res.converged
            assert np.all((res.a[ok] >= 0) & (res.a[ok] < 0.5))
            assert np.all(res.cp[ok] <= 16 / 27 + 1e-12)
            assert np.all(np.isnan(res.a[~ok])) and np.all(np.isnan(res.cp[~ok]))


def test_unsolvable_tip_speed_ratios_are_reported():
    lam = np.array([3.0, 6.0, 12.0, 20.0])
    with pytest.raises(vawt.NoMomentumSolutionError, match="12, 20") as info:
        vawt.single_streamtube(lam, 0.15, LINEAR, errors="raise")
    assert list(info.value.tsr) == [12.0, 20.0]
    res = vawt.single_streamtube(lam, 0.15, LINEAR)   # errors="flag", the default
    assert list(res.converged) == [True, True, False, False]
    assert np.isnan(res.a[2:]).all() and np.isnan(res.cp[2:]).all() and np.isnan(res.ct[2:]).all()
    assert info.value.result.converged.tolist() == res.converged.tolist()
    # independently: at λ = 12 the largest thrust the blades can give with a < 1/2 is below
    # what momentum theory needs at a = 1/2 ... i.e. the residual has no root in [0, 1/2)
    a = np.linspace(0.0, 0.4999, 400)
    r = a * (1 - a) - vawt.blade_element_induction_term(12.0, a, 0.15, LINEAR)
    assert np.all(r < 0)


def test_solver_matches_scipy_brentq_per_point():
    from scipy import optimize
    sigma = 0.2
    lam = np.array([1.5, 2.5, 3.5, 5.0])
    res = vawt.single_streamtube(lam, sigma, STALL)
    for lam_i, a_i in zip(lam, res.a):
        f = lambda a: a * (1 - a) - vawt.blade_element_induction_term(lam_i, a, sigma, STALL)
        grid = np.linspace(0, 0.5, 11)
        vals = [f(x) for x in grid]
        k = next(i for i in range(10) if np.sign(vals[i]) != np.sign(vals[i + 1]))
        root = optimize.brentq(f, grid[k], grid[k + 1], xtol=1e-14)
        assert a_i == pytest.approx(root, abs=1e-10)


def test_result_shapes_follow_tsr():
    res = vawt.single_streamtube(4.0, 0.1, LINEAR)
    assert np.ndim(res.a) == 0 and np.ndim(res.cp) == 0 and bool(res.converged)
    res = vawt.single_streamtube(np.full((2, 3), 4.0), 0.1, LINEAR)
    assert res.a.shape == res.cp.shape == (2, 3)
    np.testing.assert_allclose(res.ct, 4 * res.a * (1 - res.a))
