"""Each row of the limits table (wecode.validation.limits) tested against what it claims.

The numbers on the limits page are computed by the helpers of ``wecode.validation.limits``;
these tests check each claim by a route of their own (a perturbation series, a closed form,
the public functions called directly), and that the page quotes the computed numbers.
"""
from __future__ import annotations

import inspect

import numpy as np
import pytest

import wecode.beams
import wecode.hawt
import wecode.hinge_spring
import wecode.loads
import wecode.vawt
from wecode.validation import limits as L
from wecode.validation._format import pct


@pytest.fixture(scope="module")
def limits_text():
    return {(lim.model, lim.limit): lim for lim in L.limits_of_validity()}


def _row(limits_text, model_start, words):
    rows = [lim for (model, text), lim in limits_text.items()
            if model.startswith(model_start) and words in text]
    assert len(rows) == 1, (model_start, words, [r.limit for r in rows])
    return rows[0]


# ------------------------------------------------------------------ BEM: what is not modelled
def test_bem_has_no_hub_loss_and_no_yaw_input(limits_text):
    row = _row(limits_text, "BEM", "hub loss")
    assert row.action == "returns"
    params = set(inspect.signature(wecode.hawt.Rotor.solve).parameters)
    assert not {p for p in params if "yaw" in p or "hub" in p or "skew" in p}
    # the root element's loss factor is Prandtl's tip factor alone (no hub factor multiplied)
    r = wecode.hawt.element_midpoints(5.0, 10, 1.0)
    rotor = wecode.hawt.Rotor(5.0, 3, r, 0.3, 8 * (1 - r / 5), wecode.hawt.LinearAirfoil(0.0, 0.1, 0.01),
                              hub_radius=1.0)
    sol = rotor.solve(6.0, 2.0)
    phi = np.radians(sol.phi_deg)
    f_tip = 2 / np.pi * np.arccos(np.exp(-3 * (5.0 - r) / (2 * r * np.sin(phi))))
    np.testing.assert_allclose(sol.F, f_tip, rtol=1e-9)
    f_hub = 2 / np.pi * np.arccos(np.exp(-3 * (r - 1.0) / (2 * 1.0 * np.sin(phi))))
    assert f_hub[0] < 0.9          # a hub factor would have lowered the root element


# ------------------------------------------------------------------ VAWT
def test_vawt_tube_balance_has_several_roots_and_the_smallest_is_returned(limits_text):
    row = _row(limits_text, "VAWT", "Several roots")
    roots = L.vawt_tube_roots(3.5)
    assert roots and max(len(v) for v in roots.values()) >= 2
    assert f"up to {max(len(v) for v in roots.values())} roots" in row.limit
    data = wecode.vawt.sandia_5m_darrieus()
    from wecode.vawt.sandia import NACA0015_STAND_IN
    foil = wecode.vawt.SymmetricLinearAirfoil(**NACA0015_STAND_IN)
    res = wecode.vawt.multiple_streamtube(np.array([3.5]), data.solidity, foil, errors="flag")
    phis = wecode.vawt.tube_azimuths(36)[0]
    for phi, rts in roots.items():
        i = int(np.argmin(np.abs(phis - phi)))
        # each scanned root solves the balance (the scan is not fooled by a jump)
        for a in rts:
            resid = a * (1 - a) - wecode.vawt.streamtube_induction_term(phi, 3.5, a,
                                                                         data.solidity, foil)
            assert abs(resid) < 1e-3
        assert res.a[i, 0] == pytest.approx(min(rts), abs=1e-3)


def test_vawt_blade_passes_stall_below_one_over_sin_alpha_s(limits_text):
    row = _row(limits_text, "VAWT", "Dynamic stall")
    lam_s, alpha_s = L.vawt_dynamic_stall_tsr()
    assert lam_s == pytest.approx(1 / np.sin(np.radians(12.0)))
    assert f"λ = {lam_s:.1f}" in row.limit
    phi = np.linspace(-np.pi, np.pi, 20001)
    for lam in (1.5, 3.0, lam_s, 8.0):
        alpha = np.degrees(np.max(np.abs(wecode.vawt.angle_of_attack(phi, lam, 0.0))))
        assert alpha == pytest.approx(np.degrees(np.arcsin(1 / lam)), abs=1e-3)
        assert (alpha > alpha_s + 1e-6) == (lam < lam_s - 1e-6)
    # flow curvature: chord and radius enter only through the solidity
    for f in (wecode.vawt.single_streamtube, wecode.vawt.multiple_streamtube):
        params = set(inspect.signature(f).parameters)
        assert "solidity" in params and not params & {"chord", "radius"}


def test_vawt_has_no_high_induction_branch(limits_text):
    row = _row(limits_text, "VAWT", "No high-induction")
    data = wecode.vawt.sandia_5m_darrieus()
    from wecode.vawt.sandia import NACA0015_STAND_IN
    foil = wecode.vawt.SymmetricLinearAirfoil(**NACA0015_STAND_IN)
    for model, f in (("single", wecode.vawt.single_streamtube),
                     ("multiple", wecode.vawt.multiple_streamtube)):
        c = wecode.vawt.compare_with_sandia(model)
        dropped = c.tsr[~c.converged]
        assert f"{dropped.size} " in row.limit
        with pytest.raises(wecode.vawt.NoMomentumSolutionError):
            f(dropped[:1], data.solidity, foil, errors="raise")
        flagged = f(dropped, data.solidity, foil, errors="flag")
        assert not flagged.converged.any() and np.isnan(flagged.cp).all()
    assert row.action == "flags"


# ------------------------------------------------------------------ Myklestad
def test_myklestad_error_against_station_count(limits_text):
    row = _row(limits_text, "Myklestad", "Station count")
    err = L.myklestad_station_error((20, 200))
    # first order in the spacing when rotating, second order at rest
    assert err[20][1] / err[200][1] == pytest.approx(10, rel=0.1)
    assert err[20][2] / err[200][2] == pytest.approx(100, rel=0.1)
    assert 0.005 < err[20][0] < 0.02 and 0.001 < err[200][1] < 0.002
    for n, (m1, m13, _) in err.items():
        assert f"{n} stations {pct(m1)} on mode 1, {pct(m13)} on modes 1-3" in row.limit
    assert row.action == "returns"


# ------------------------------------------------------------------ hinge-spring
def test_hinge_offset_is_ill_conditioned_when_omega_nr_is_far_above_omega(limits_text):
    row = _row(limits_text, "hinge", "ill-conditioned")
    w_r, e0, up, down = L.hinge_offset_conditioning()
    # by hand: Z = (w_R^2 - w_NR^2)/Omega^2, e = 2(Z-1)/(3 + 2(Z-1))  (4.58)

    def e_of(w):
        z = (w**2 - 50.0**2) / 1.0**2
        return 2 * (z - 1) / (3 + 2 * (z - 1))
    assert e0 == pytest.approx(0.112, abs=1e-9) == e_of(w_r)
    assert up == pytest.approx(e_of(w_r * 1.0001), rel=1e-9)
    assert up == pytest.approx(0.315, abs=1e-3)
    assert np.isnan(down)          # 0.01 % lower: Z < 1, no hinge offset at all
    with pytest.raises(ValueError, match="omega_rotating"):
        wecode.hinge_spring.hinge_offset(w_r * 0.9999, 50.0, 1.0)
    assert f"from {e0:.3f} to {up:.3f}" in row.limit


def test_flap_frequency_shift_matches_the_lindstedt_estimate(limits_text):
    row = _row(limits_text, "hinge", "Small flap angles")
    shift = L.flap_frequency_shift()
    # beta'' + (Omega^2 + K) beta - (2/3) Omega^2 beta^3 = 0 to third order, so
    # omega/omega_0 - 1 = -(3/8)(2/3) Omega^2 A^2 / omega_0^2 = -Omega^2 A^2 / (4 omega_0^2)
    w0sq = 2.5**2 + 9.0
    for amp in (0.1, 0.2, 0.3):
        assert shift[amp] == pytest.approx(-2.5**2 * amp**2 / (4 * w0sq), rel=0.02)
    assert shift[0.8] == pytest.approx(-0.061, abs=0.001)
    for amp, v in shift.items():
        assert f"{pct(-v)} at {amp:g} rad" in row.limit
    assert "parts by" not in row.limit


# ------------------------------------------------------------------ ideal-rotor loads
def test_ideal_rotor_loads_row_against_an_optimum_rotor(limits_text):
    row = _row(limits_text, "ideal-rotor loads", "Betz rotor")
    ct, arm, ct_over = L.ideal_rotor_against_optimum_bem()
    # the ideal rotor itself: C_T = 8/9 and the lever arm 2R/3 of the loads module
    thrust = wecode.loads.rotor_thrust(10.0, 20.0, air_density=1.2)
    assert thrust == pytest.approx(8 / 9 * 0.5 * 1.2 * np.pi * 20.0**2 * 10.0**2)
    assert wecode.loads.root_flap_moment(thrust, 20.0, 3) == pytest.approx(thrust / 3 * 2 * 20.0 / 3)
    assert 0.8 < ct < 8 / 9 and 0.6 < arm < 2 / 3       # tip loss unloads the tip
    assert ct_over > 8 / 9                               # overspeed: above the ideal thrust
    assert f"C_T = {ct:.3f}" in row.limit and f"{ct_over:.2f}" in row.limit


# ------------------------------------------------------------------ Wilson fit
def test_wilson_row_says_the_fit_includes_wake_rotation(limits_text):
    row = _row(limits_text, "Wilson", "Fitted for")
    assert "leaves out" not in row.limit and "wake rotation" in row.limit
    # with drag 0 and B = 3 the fit stays below Glauert's ideal rotor with wake rotation and
    # approaches it as B grows: it carries the wake-rotation loss
    import warnings
    lam = np.array([4.0, 7.0, 10.0])
    ideal = wecode.hawt.ideal_max_power_coefficient(lam)
    assert np.all(wecode.hawt.wilson_max_power_coefficient(lam, 3, np.inf) < ideal)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)
        many = wecode.hawt.wilson_max_power_coefficient(lam, 1e6, np.inf)
    assert np.all(many > ideal)          # the fit's B -> infinity limit is Betz, not Glauert


# ------------------------------------------------------------------ BEM edges (issue 27)
def test_propeller_brake_row_default_and_numbers(limits_text):
    row = _row(limits_text, "BEM", "Propeller brake state")
    assert row.action == "flags"
    for f in (wecode.hawt.Rotor.solve, wecode.hawt.Rotor.cp, wecode.hawt.Rotor.operating_point):
        assert inspect.signature(f).parameters["propeller_brake"].default == "flag"
    n, pts, tot = L.bem_propeller_brake_sweep()
    assert f"{n} such elements ({pts} of {tot} operating points" in row.behaviour
    d = wecode.hawt.design_rotor(7.0, 3, 5.0, L.stalling_polar(), n_elements=20,
                                 hub_radius=0.5)
    lam, pitch = np.meshgrid(np.linspace(0.5, 20.0, 40), np.arange(-10.0, 30.1, 5.0))
    flag = d.rotor.solve(lam.ravel(), pitch.ravel())
    solve = d.rotor.solve(lam.ravel(), pitch.ravel(), propeller_brake="solve")
    # the default leaves exactly the brake points without C_P; "solve" fills every one
    assert int(np.isnan(flag.cp).sum()) == pts and np.isfinite(solve.cp).all()
    assert int((~flag.converged).sum()) == n and 0 < pts < tot


def test_fixed_point_row_against_the_solver(limits_text):
    row = _row(limits_text, "BEM", "Method 2 iteration")
    plain, cp = L.fixed_point_at_the_3_10_design()
    assert plain == [18, 19] and "elements 18, 19 unconverged" in row.limit
    d = wecode.hawt.design_rotor(7.0, 3, 5.0, wecode.hawt.s809_airfoil(), n_elements=20,
                                 hub_radius=0.5)
    assert cp == pytest.approx(d.rotor.solve(7.0, d.pitch_deg).cp, rel=1e-9)
    assert f"C_P = {cp:.6f}" in row.behaviour


def test_simplified_row_quotes_the_bounds_the_code_applies(limits_text):
    from wecode.hawt.simplified import SIMPLIFIED_BOUNDS as b
    row = _row(limits_text, "simplified", "Small angles")
    assert f"|α| ≤ {b['alpha_deg']:g}°" in row.limit and f"|a′| ≤ {b['a_prime']:g}" in row.limit
    assert f"{b['phi_deg'][0]:g}° < φ < {b['phi_deg'][1]:g}°" in row.limit
    # an element just outside the α bound is flagged, one just inside is kept
    foil = wecode.LinearAirfoil(0.368, 0.0942, 0.00994, 0.000259, 0.0001055)
    rotor = wecode.hawt.Rotor(5.0, 3, [2.75], [0.2], [0.0], foil, hub_radius=0.5)
    alpha = []
    for tsr in np.linspace(2.0, 10.0, 41):
        sm = rotor.solve(tsr, 0.0, method="simplified", tip_loss=False)
        m1 = rotor.solve(tsr, 0.0, method="method1", tip_loss=False)
        if m1.element_method[0] == 1:
            alpha.append((float(m1.alpha_deg[0]), bool(sm.converged[0])))
    # (Method 1's α: the simplified α differs from it by up to 2° near the bound)
    inside = [c for a, c in alpha if a < b["alpha_deg"] - 3.0]
    outside = [c for a, c in alpha if a > b["alpha_deg"] + 3.0]
    assert inside and outside and all(inside) and not any(outside)


def test_myklestad_converges_monotonically_up_to_max_masses_and_refuses_more(limits_text):
    row = _row(limits_text, "Myklestad", "Largest station count")
    conv, exact = L.myklestad_convergence()
    n_max = wecode.beams.MAX_MASSES
    assert max(conv) == n_max and len(conv) == 3
    # the exact value by an independent method: collocation converged in its own resolution,
    # below the Rayleigh-Ritz upper bound of the hinge-spring module
    assert exact == pytest.approx(L.rotating_cantilever_chebyshev(50.0, n=40)[0], rel=1e-7)
    ritz = wecode.hinge_spring.rotating_cantilever_flap_frequencies(1.0, 1.0, 1.0, 50.0,
                                                                    n_terms=10)[0]
    assert exact <= ritz < exact * (1 + 1e-4)
    ns = sorted(conv)
    errors = [conv[n] - exact for n in ns]
    assert all(e > 0 for e in errors)                       # from above, every count
    assert errors[0] > errors[1] > errors[2]                # monotone up to MAX_MASSES
    # first order in the spacing: halving it halves the error (to 1 %)
    for e_coarse, e_fine in zip(errors, errors[1:]):
        assert e_coarse / e_fine == pytest.approx(2.0, rel=0.01)
    assert errors[-1] / exact < 5e-5                        # "within 4e-5" of the message
    for n, v in conv.items():
        assert f"{n} masses {v:.6f}" in row.limit
    assert f"{exact:.6f}" in row.limit and row.action == "raises"
    # beyond it: a ValueError naming the count, raised by the input checks before any array
    # is formed (before: 12,000 stations ran ~7 min into MyklestadConvergenceError)
    with pytest.raises(ValueError, match=rf"n_masses must be a whole number in \[1, {n_max}\]"):
        wecode.beams.uniform_beam_stations(1.0, 1.0, 1.0, n_max + 1)
    with pytest.raises(ValueError, match=f"at most {n_max}"):
        wecode.beams.myklestad_frequencies(np.ones(n_max + 1), 1.0, 1.0 / (n_max + 1), 50.0)
    wecode.beams.uniform_beam_stations(1.0, 1.0, 1.0, n_max)          # just inside


def test_myklestad_solves_at_high_tension_where_the_plain_passes_cancelled():
    # Omega-bar = 100: the plain passes grow like e^55, beyond double precision; the old search
    # raised MyklestadConvergenceError at every station count.  Now the three modes converge
    # to the collocation values, first order in the spacing.
    st = [wecode.beams.uniform_beam_stations(1.0, 1.0, 1.0, n) for n in (200, 400)]
    w200, w400 = (wecode.beams.myklestad_frequencies(*s, 100.0, 3) for s in st)
    exact = L.rotating_cantilever_chebyshev(100.0, 3)
    assert np.all(w200 > w400) and np.all(w400 > exact)
    np.testing.assert_allclose((w200 - exact) / (w400 - exact), 2.0, rtol=0.05)
    np.testing.assert_allclose(w400, exact, rtol=2.5e-3)          # mode 3: 2.0e-3
    modes = wecode.beams.myklestad_modes(*st[1], 100.0, 3)
    nodes = np.sum(np.diff(np.sign(modes.deflection[:, :-1]), axis=-1) != 0, axis=-1)
    np.testing.assert_array_equal(nodes, [0, 1, 2])


# ------------------------------------------------------------------ BEM: Buhl's branch
def test_buhl_branch_gives_an_element_more_power_than_the_momentum_optimum(limits_text):
    row = _row(limits_text, "BEM", "fit to measured thrust")
    assert row.action == "flags"
    best = L.buhl_power_above_momentum()
    cm, am, cb, ab = best[0.99]
    assert am < 0.4 < ab and cb / cm - 1 > 0.2           # the tip: turbulent-wake state pays
    assert best[0.95][2] == best[0.95][0]                 # inboard: no gain
    # the solver itself: a one-element rotor built for the Buhl optimum at r/R = 0.99
    # (C_l = 1 at α = 10°, chord from C_T = σ'(W/U)²C_l cos φ) lands on it, and its blade
    # element torque gives the annulus power of the momentum-side formula
    _, F, ap, phi = (float(v[0]) for v in L.annulus_power(np.array([ab]), 7.0, 0.99))
    ct = 8 / 9 + (4 * F - 40 / 9) * ab + (50 / 9 - 4 * F) * ab**2
    sigma = ct * np.sin(phi) ** 2 / ((1 - ab) ** 2 * np.cos(phi))
    rotor = wecode.hawt.Rotor(1.0, 3, [0.99], [sigma * 2 * np.pi * 0.99 / 3],
                              [np.degrees(phi) - 10.0], wecode.hawt.LinearAirfoil(0.0, 0.1, 0.0),
                              dr=[0.01])
    sol = rotor.solve(7.0, 0.0)
    assert sol.converged[0] and sol.high_induction[0]
    assert sol.a[0] == pytest.approx(ab, abs=1e-8) and sol.F[0] == pytest.approx(F, rel=1e-8)
    be_power = sol.solidity[0] * sol.w[0] ** 2 * sol.c_tangential[0] * sol.local_tsr[0]
    assert be_power == pytest.approx(cb, rel=1e-8)
    assert be_power > 1.2 * cm
    for x, (cm_, am_, cb_, ab_) in best.items():
        if cb_ > cm_ * (1 + 1e-6):
            assert f"C_P = {cb_:.3f} at a = {ab_:.2f}" in row.limit
            assert f"optimum {cm_:.3f} (a = {am_:.2f}), +{pct(cb_ / cm_ - 1)}" in row.limit


def test_annulus_momentum_optimum_is_glauerts_where_there_is_no_tip_loss():
    # many blades (F = 1 to rounding): the optimum annulus is the ideal rotor with wake
    # rotation, a from lambda_r^2 = (1-a)(4a-1)^2/(1-3a) and a' = (1-3a)/(4a-1)
    best = L.buhl_power_above_momentum(7.0, 300, (0.4,))[0.4]
    a = wecode.hawt.ideal_rotor_induction(2.8)
    ap = (1 - 3 * a) / (4 * a - 1)
    assert best[1] == pytest.approx(a, abs=2e-6)
    assert best[0] == pytest.approx(4 * ap * (1 - a) * 2.8**2, rel=1e-9)
    assert best[2] == best[0]


# ------------------------------------------------------------------ the Wilson row (issue 27)
def test_wilson_row_is_a_comparison_of_two_models_with_a_computed_tolerance():
    import wecode.validation as validation
    from wecode.validation import hawt as vh
    case = validation.run_case("wilson-optimum-bem")
    assert case.kind == "self-consistency" and "not a reference" in case.reference
    assert "not known" in case.reference
    t = vh.wilson_fit_against_prandtl_optima()
    gap = np.max(np.abs(t["fit"] / t["optimum_3_122"] - 1))
    assert 0.045 < gap <= case.tolerance < gap + 0.005      # the gap, rounded up to 0.5 %
    assert case.passed and case.value < case.tolerance
    assert validation.run_case("prandtl-optimum-bound").passed


def test_the_prandtl_optimum_is_glauerts_ideal_rotor_when_f_is_one():
    # F = 1: the per-annulus optimum is the ideal rotor with wake rotation, which wecode.hawt
    # integrates by its own quadrature of a closed form; many blades approach it
    for lam in (2.0, 7.0):
        ideal = wecode.hawt.ideal_max_power_coefficient(lam)
        assert L.optimum_rotor_power(lam, 3, "none") == pytest.approx(ideal, rel=1e-6)
        assert L.optimum_rotor_power(lam, 3) < L.optimum_rotor_power(lam, 300) < ideal


def test_no_prandtl_optimum_reproduces_the_fit_to_half_a_percent_below_lambda_15():
    from wecode.validation import hawt as vh
    t = vh.wilson_fit_against_prandtl_optima()
    lam = t["tsr"]
    for key in ("optimum_3_122", "optimum_no_r"):
        dev = np.abs(t["fit"] / t[key] - 1)
        assert np.all(dev[lam < 15] > 0.005), (key, dev)
    # the audit's figure: the per-annulus optimum with F is 4.9 % below the fit at λ = 4
    assert t["fit"][0] / t["optimum_3_122"][0] - 1 == pytest.approx(0.049, abs=5e-4)
    # and at λ = 15 the (3.122) optimum does come within 0.5 %: "below 15" is the edge
    assert abs(t["fit"][lam == 15] / t["optimum_3_122"][lam == 15] - 1) < 0.005
    closest, at = vh.wilson_closest_prandtl_optimum()
    assert 0.005 < closest < 0.011 and at == 10.0
    # the older form of F (no r/R) is the book's F at r = R ... and smaller inboard
    _, f_no, _, phi = L.annulus_power(np.array([0.3]), 7.0, 0.5, 3, "momentum", "no r/R")
    assert f_no[0] == pytest.approx(2 / np.pi * np.arccos(np.exp(-1.5 * 0.5 / np.sin(phi[0]))))


def test_the_3_112_blade_touches_the_optimum_mid_span_and_beats_it_only_on_buhls_branch():
    from wecode.validation import hawt as vh
    per = vh.blade_3_112_against_annulus_optimum()
    for lam, (momentum, buhl, n_buhl) in per.items():
        assert -1e-12 < momentum < 1e-8          # at the optimum where F = 1, never above
        assert n_buhl >= 1 and buhl > 0.1         # the overloaded tip: above it
    t = vh.wilson_fit_against_prandtl_optima()
    assert np.all(t["blade_3_112"] > t["optimum_3_122"])
