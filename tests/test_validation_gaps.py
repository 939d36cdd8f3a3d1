"""Tests for slips that no other test caught (issue 22, "What the tests do not catch").

Each test here was written against a hand-made mutant of the code that the whole suite let
through: the station stiffness of a tapered Myklestad beam, the azimuth offset ψ₀, yaw and
gravity terms and the duration of ``simulate_flapping``, and the constants of the Wilson fit.
"""
from __future__ import annotations

import warnings

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import wecode.beams
import wecode.hawt
import wecode.hinge_spring


# ------------------------------------------------------------------ tapered Myklestad beam
def test_tapered_beam_station_properties_by_hand():
    # L = 20 m, four sections of l = 5 m; from the free end the masses sit at 17.5, 12.5, 7.5
    # and 2.5 m from the root; the connection inboard of each mass has its midpoint at 15,
    # 10 and 5 m, and the last (half-length, root) connection at l/4 = 1.25 m.
    m, ei, lengths = wecode.beams.tapered_beam_stations(20.0, 120.0, 30.0, 2.0e7, 1.0e6, 4)

    def lin(root, tip, x):
        return root + (tip - root) * x / 20.0

    np.testing.assert_allclose(m, [lin(120, 30, x) * 5.0 for x in (17.5, 12.5, 7.5, 2.5)],
                               rtol=1e-14)
    np.testing.assert_allclose(ei, [lin(2.0e7, 1.0e6, x) for x in (15.0, 10.0, 5.0, 1.25)],
                               rtol=1e-14)
    np.testing.assert_allclose(lengths, [5.0, 5.0, 5.0, 2.5])
    # the mass is the integral of the linear taper: (120 + 30)/2 * 20 kg
    assert m.sum() == pytest.approx(1500.0, rel=1e-14)


def test_tapered_beam_with_equal_ends_is_the_uniform_beam():
    tap = wecode.beams.tapered_beam_stations(10.0, 50.0, 50.0, 3.0e6, 3.0e6, 7)
    uni = wecode.beams.uniform_beam_stations(3.0e6, 50.0, 10.0, 7)
    for a, b in zip(tap, uni):
        np.testing.assert_allclose(a, b, rtol=1e-14)


def test_tapered_root_stiffness_sets_the_first_frequency_as_the_fem_does():
    # EI near the root dominates mode 1: a 2.4 % error in the root station's EI must show.
    blade = dict(length=20.0, mass_per_length_root=120.0, mass_per_length_tip=30.0,
                 EI_root=2.0e7, EI_tip=1.0e6)
    m, ei, lengths = wecode.beams.tapered_beam_stations(**blade, n_masses=200)
    f = wecode.beams.myklestad_frequencies(m, ei, lengths, 0.0, 1)[0]
    ei_bad = ei.copy()
    ei_bad[-1] *= 1.024
    f_bad = wecode.beams.myklestad_frequencies(m, ei_bad, lengths, 0.0, 1)[0]
    ne = 200
    x = (np.arange(ne) + 0.5) / ne
    fem = wecode.beams.fem_beam_frequencies(2.0e7 + (1.0e6 - 2.0e7) * x, 120.0 - 90.0 * x,
                                            20.0, rotor_speed=0.0, n_modes=1)[0]
    assert abs(f / fem - 1) < 2e-4          # the lumped model at 200 stations
    assert f_bad != pytest.approx(f, rel=1e-6)


# ------------------------------------------------------------------ simulate_flapping
def _flap_ivp(beta0, rate0, omega, k, eps, g, psi0, q, t):
    """(4.75) with the yaw moment (4.76) over I_b, written out here and integrated by RK45."""
    def rhs(tt, y):
        psi = psi0 + omega * tt
        return [y[1], -(omega**2 * (1 + eps) + g * np.cos(psi) + k) * y[0]
                - 2 * q * omega * np.cos(psi)]
    sol = solve_ivp(rhs, (0.0, t[-1]), [beta0, rate0], t_eval=t, method="RK45",
                    rtol=1e-11, atol=1e-13)
    return sol.y[0], sol.y[1]


@pytest.mark.equation("4.75")
@pytest.mark.parametrize("psi0, q, g", [(0.9, 0.0, 0.0), (0.0, 0.05, 0.6), (1.3, 0.05, 0.6),
                                        (np.pi, -0.02, 1.5)])
def test_simulate_flapping_against_an_independent_integration(psi0, q, g):
    omega, k, eps, beta0, rate0 = 2.2, 7.0, 0.08, 0.03, -0.01
    res = wecode.hinge_spring.simulate_flapping(beta0, omega, k, eps, g, beta_rate0=rate0,
                                                azimuth0=psi0, yaw_rate=q, revolutions=6)
    beta, rate = _flap_ivp(beta0, rate0, omega, k, eps, g, psi0, q, res.t)
    np.testing.assert_allclose(res.beta, beta, atol=1e-8)
    np.testing.assert_allclose(res.beta_rate, rate, atol=1e-8)
    np.testing.assert_allclose(res.azimuth, psi0 + omega * res.t, rtol=1e-14)


def test_simulate_flapping_azimuth_offset_changes_the_answer_with_yaw():
    # psi0 enters through the yaw and gravity terms only: the same start at another azimuth
    # must give another history once either acts
    kw = dict(revolutions=4, yaw_rate=0.05, gravity_term=0.6)
    a = wecode.hinge_spring.simulate_flapping(0.0, 2.0, 5.0, 0.05, azimuth0=0.0, **kw)
    b = wecode.hinge_spring.simulate_flapping(0.0, 2.0, 5.0, 0.05, azimuth0=np.pi / 2, **kw)
    assert np.max(np.abs(a.beta - b.beta)) > 1e-3


@pytest.mark.parametrize("revolutions, omega", [(5.0, 2.0), (2.5, 0.7), (12.0, 3.1)])
def test_simulate_flapping_lasts_the_requested_revolutions(revolutions, omega):
    res = wecode.hinge_spring.simulate_flapping(0.01, omega, 4.0, revolutions=revolutions,
                                                points_per_revolution=36)
    assert res.t[0] == 0.0
    assert res.t[-1] == pytest.approx(revolutions * 2 * np.pi / omega, rel=1e-12)
    assert res.t.size == int(round(revolutions * 36)) + 1
    assert res.azimuth[-1] == pytest.approx(2 * np.pi * revolutions, rel=1e-12)
    t = wecode.hinge_spring.simulate_flapping(0.01, omega, 4.0, t_end=3.7, n_points=11).t
    assert t[-1] == pytest.approx(3.7, rel=1e-14) and t.size == 11


# ------------------------------------------------------------------ Wilson fit (3.145)
#: C_P,max of the Wilson et al. fit (3.145), evaluated by hand from the printed equation,
#: C_P,max = (16/27) λ [λ + (1.32 + ((λ − 8)/20)²)/B^(2/3)]⁻¹ − 0.57 λ²/((C_l/C_d)(λ + 1/(2B))),
#: in plain arithmetic, rounded to 6 decimals.  Keys (B, λ, C_l/C_d).  The values at B = 3,
#: no drag, λ = 4/7/10 agree with the independent audit of issue 22 (0.5093/0.5433/0.5570).
WILSON_TABLE = {
    (1, 4.0, np.inf): 0.442233, (1, 4.0, 100.0): 0.421967, (1, 4.0, 25.0): 0.361167,
    (1, 10.0, np.inf): 0.523030, (1, 10.0, 100.0): 0.468744, (1, 10.0, 25.0): 0.305887,
    (1, 20.0, np.inf): 0.546672, (1, 20.0, 100.0): 0.435453, (1, 20.0, 25.0): 0.101794,
    (2, 4.0, np.inf): 0.488057, (2, 4.0, 100.0): 0.466598, (2, 4.0, 25.0): 0.402222,
    (2, 10.0, np.inf): 0.546781, (2, 10.0, 100.0): 0.491171, (2, 10.0, 25.0): 0.324342,
    (2, 20.0, np.inf): 0.562811, (2, 20.0, 100.0): 0.450218, (2, 20.0, 25.0): 0.112440,
    (3, 4.0, np.inf): 0.509339, (3, 4.0, 100.0): 0.487451, (3, 4.0, 25.0): 0.421787,
    (3, 10.0, np.inf): 0.556979, (3, 10.0, 100.0): 0.500914, (3, 10.0, 25.0): 0.332717,
    (3, 20.0, np.inf): 0.569591, (3, 20.0, 100.0): 0.456533, (3, 20.0, 25.0): 0.117359,
}
AUDIT_B3_NO_DRAG = {4.0: 0.5093, 7.0: 0.5433, 10.0: 0.5570}


@pytest.mark.equation("3.145")
@pytest.mark.parametrize("key", list(WILSON_TABLE))
def test_wilson_fit_tabulated_values(key):
    blades, lam, ld = key
    got = wecode.hawt.wilson_max_power_coefficient(lam, blades, ld)
    assert got == pytest.approx(WILSON_TABLE[key], abs=6e-7)


@pytest.mark.equation("3.145")
def test_wilson_fit_against_the_audit_and_in_arrays():
    lam = np.array(list(AUDIT_B3_NO_DRAG))
    got = wecode.hawt.wilson_max_power_coefficient(lam, 3, np.inf)
    np.testing.assert_allclose(got, list(AUDIT_B3_NO_DRAG.values()), atol=5e-5)
    # broadcasting over blades and lift-to-drag gives the table's entries too
    b = np.array([1, 2, 3])[:, None]
    with warnings.catch_warnings():
        warnings.simplefilter("error")          # every entry is inside the fitted range
        grid = wecode.hawt.wilson_max_power_coefficient(10.0, b, np.array([100.0, 25.0]))
    want = [[WILSON_TABLE[(int(bb), 10.0, ld)] for ld in (100.0, 25.0)] for bb in (1, 2, 3)]
    np.testing.assert_allclose(grid, want, atol=6e-7)


# ------------------------------------------------------------------ Rayleigh-Ritz basis
@pytest.mark.parametrize("omega, r0", [(0.0, 0.0), (3.0, 0.0), (3.0, 0.5), (8.0, 1.5)])
def test_two_term_ritz_by_hand(omega, r0):
    # Found by a mutant that added one polynomial to the basis (exponents 2..n+2): with
    # n_terms = 2 the basis is xi^2, xi^3, and the 2x2 problem is solved here by hand for a
    # uniform beam (EI = mu = L = 1) rotating at omega with hub radius r0.
    # K_ij = int phi_i'' phi_j'', M_ij = int phi_i phi_j, G_ij = int T phi_i' phi_j' with the
    # tension per Omega^2  T = r0 (1 - xi) + (1 - xi^2)/2.
    k = np.array([[4.0, 6.0], [6.0, 12.0]])
    m = np.array([[1 / 5, 1 / 6], [1 / 6, 1 / 7]])
    g = (np.array([[4 / 15, 1 / 4], [1 / 4, 9 / 35]])
         + r0 * np.array([[1 / 3, 0.3], [0.3, 0.3]]))
    a = k + omega**2 * g
    # det(a - w^2 m) = 0: a quadratic in w^2
    qa = np.linalg.det(m)
    qb = -(a[0, 0] * m[1, 1] + a[1, 1] * m[0, 0] - 2 * a[0, 1] * m[0, 1])
    qc = np.linalg.det(a)
    w2 = np.sort(np.roots([qa, qb, qc]).real)
    got = wecode.hinge_spring.rotating_cantilever_flap_frequencies(
        1.0, 1.0, 1.0, omega, hub_radius=r0, n_modes=2, n_terms=2)
    np.testing.assert_allclose(got, np.sqrt(w2), rtol=1e-10)
    if omega == 0.0:
        # the classic two-term polynomial Ritz values of the clamped-free beam
        np.testing.assert_allclose(got, [3.5327, 34.8069], atol=5e-5)


# ------------------------------------------------------------------ VAWT multiple stream tube
def test_multiple_streamtube_power_by_hand_from_its_tube_inductions():
    # Found by a mutant that put the upwind crossing of each tube at pi + phi instead of
    # pi - phi.  C_P = (lambda sigma / 4 pi) dphi sum over both crossings of
    # (U_rel/U)^2 (C_l sin alpha - C_d cos alpha), each at its tube's a; the kinematics
    # (3.147)/(3.149) are written here: s = lambda + (1-a) sin psi, n = (1-a) cos psi.
    import wecode.vawt as v
    foil = v.SymmetricLinearAirfoil(2 * np.pi, 0.01)
    lam, sigma = np.array([3.0, 5.0]), 0.15
    res = v.multiple_streamtube(lam, sigma, foil, n_tubes=24)
    phi, dphi = v.tube_azimuths(24)
    for j, x in enumerate(lam):
        a = res.a[:, j]
        total = 0.0
        for psi in (phi, np.pi - phi):
            s = x + (1 - a) * np.sin(psi)
            n = (1 - a) * np.cos(psi)
            al = np.arctan2(n, s)
            cl, cd = 2 * np.pi * al, 0.01
            total += np.sum((s**2 + n**2) * (cl * np.sin(al) - cd * np.cos(al)))
        assert res.cp[j] == pytest.approx(x * sigma / (4 * np.pi) * dphi * total, rel=1e-9)


def test_vawt_warns_when_a_table_misses_the_negative_angles():
    # Found by a mutant that dropped the sign in the table-coverage check of the negative side.
    import wecode
    import wecode.vawt as v
    alpha = np.linspace(-4.0, 40.0, 45)
    table = wecode.Airfoil(alpha, 0.1 * alpha, np.full_like(alpha, 0.01))
    with pytest.warns(UserWarning, match="table covers -4 to 40 deg"):
        v.single_streamtube(np.array([3.0]), 0.1, table)
