"""The BEM solver keeps only physical roots and every method answers the same question
(issue 22), and the solvers run the registered equations (issue 20).

Cases from issue 22: the two published linear-airfoil rotors that gave C_P above 16/27 with a
flipped velocity triangle reported as converged; the S809 design rotor at λ = 5.95, whose
largest-φ root at the root element hid between two grid points; the fixed point and Method 1
against the bracketed root for several relaxations; bad input; the propeller-brake switch;
and tests for the physics slips that no test caught (thrust, blocks, joined tables, the
no-root placeholder, Viterna's α).
"""

import numpy as np
import pytest

import wecode
from wecode.hawt import _bem_solve
from wecode.constants import BETZ_LIMIT
from conftest import executed_equations

H = wecode.hawt
ELEMENT_EQUATIONS = {f"3.{i}" for i in range(117, 137)}


@pytest.fixture(scope="module")
def s809_design():
    d = H.design_rotor(7.0, 3, 5.0, H.s809_airfoil(), n_elements=20, hub_radius=0.5)
    return d.rotor, d.pitch_deg


@pytest.fixture(scope="module")
def phase_vi():
    return H.nrel_phase_vi()


def _consistent(sol):
    phi = np.radians(sol.phi_deg)
    c = sol.converged
    return (np.all(np.sin(phi[c]) * (1 - sol.a[c]) > 0)
            and np.all(np.cos(phi[c]) * (1 + sol.a_prime[c]) > 0))


# ----------------------------------------------------------------- registered equations run
def test_rotor_solve_executes_the_registered_element_equations(s809_design):
    rotor, pitch = s809_design
    wf1 = H.design_rotor(7.0, 3, 5.0, H.naca4415_wf1_airfoil(), n_elements=10, hub_radius=0.5)
    seen_all = set()
    counts = {}
    for method, r, p in (("bracketed", rotor, pitch), ("method1", rotor, pitch),
                         ("fixed_point", rotor, pitch), ("simplified", wf1.rotor, wf1.pitch_deg)):
        for model in ("buhl", "book"):
            with executed_equations() as seen:
                r.solve(np.array([4.0, 7.0, 10.0]), p, method=method, high_induction_model=model)
            got = seen & ELEMENT_EQUATIONS
            counts[method] = max(counts.get(method, 0), len(got))
            seen_all |= got
    assert all(n >= 6 for n in counts.values()), counts
    assert len(seen_all) >= 16, sorted(ELEMENT_EQUATIONS - seen_all)


def test_registered_kernels_are_the_solver_code():
    # the kernel recorded for each element equation is the function the solver modules import
    from wecode.hawt import _bem_kernel, _element_kernels
    for number in ("3.127", "3.130", "3.131", "3.133", "3.134"):
        k = wecode.equation_info(number).kernel
        assert k.__module__ == _element_kernels.__name__
        assert getattr(_bem_solve, k.__name__, None) is k or getattr(_bem_kernel, k.__name__,
                                                                        None) is k


# ----------------------------------------------------------------- only physical roots
@pytest.mark.parametrize("case", ["design_pitch", "no_drag_double_chord"])
def test_published_linear_airfoil_cases_have_no_flipped_triangle(case):
    n, chord_factor, cd, pitches, tsr = ((20, 1.0, 0.01, None, np.linspace(3.25, 3.5, 6))
                                         if case == "design_pitch" else
                                         (40, 2.0, 0.0, -7.5, np.array([20.0])))
    r = H.element_midpoints(1.0, n)
    blade = H.optimum_blade(2.0, blades=3, radius=1.0, r=r,
                            cl_design=1.0, alpha_design_deg=10.0)
    pitch = blade.pitch_deg if pitches is None else pitches
    rotor = H.Rotor(1.0, 3, r, chord_factor * blade.chord, blade.twist_deg,
                    H.LinearAirfoil(0.0, 0.1, cd))
    sol = rotor.solve(tsr, pitch)
    assert _consistent(sol)
    ok = sol.unconverged_elements == 0
    assert np.all(sol.cp[ok] <= BETZ_LIMIT) and np.all(np.isnan(sol.cp[~ok]))
    assert np.all(sol.cp_3_134[ok] <= BETZ_LIMIT)
    with pytest.warns(RuntimeWarning, match="did not converge"):
        cp = rotor.cp(tsr, pitch)
    assert np.all(np.isnan(cp[~ok]))
    if (~ok).any():
        with pytest.raises(wecode.NoSolutionError):
            rotor.cp(tsr, pitch, errors="raise")


def test_largest_phi_root_found_when_two_roots_share_a_grid_cell(s809_design):
    rotor, pitch = s809_design
    sol = rotor.solve(5.95, pitch)
    assert sol.converged[0]
    assert sol.a[0] == pytest.approx(0.1357, abs=5e-4)
    assert sol.phi_deg[0] == pytest.approx(44.995, abs=0.01)
    # the two lower roots (38.45°, 44.68°) exist: the residual changes sign below the root
    from wecode.hawt import _bem_kernel as k
    phi = np.radians(np.linspace(38.0, 44.9, 6901))
    pts = k.Points(lr=np.asarray(sol.local_tsr[0]), theta=np.asarray(rotor.twist_deg[0] + pitch),
                   sig=rotor.solidity[0], x=rotor.r_over_R[0], el=np.asarray(0))
    R = k.element_state(phi, pts, k.Branch.MOMENTUM, k.Options(), rotor.airfoils,
                        rotor.blades).residual
    assert np.count_nonzero(np.sign(R[1:]) != np.sign(R[:-1])) == 2


# ----------------------------------------------------------------- every method, same root
@pytest.mark.parametrize("kw", [dict(), dict(relaxation=0.5), dict(relaxation=0.7),
                                dict(relaxation=0.9), dict(max_iter=50),
                                dict(relaxation=0.5, max_iter=5000)])
@pytest.mark.parametrize("which", ["s809", "phase_vi_7ms"])
def test_fixed_point_gives_the_bracketed_root_where_it_converges(kw, which, s809_design,
                                                                 phase_vi):
    if which == "s809":
        rotor, pitch = s809_design
        tsr = np.linspace(1.0, 14.0, 27)
    else:
        rotor, pitch = phase_vi, 0.0
        tsr = np.array([71.9 * np.pi / 30 * phase_vi.radius / 7.0])
    ref = rotor.solve(tsr, pitch)
    fp = rotor.solve(tsr, pitch, method="fixed_point", **kw)
    c = fp.converged
    assert c.mean() > 0.5
    assert np.all(ref.converged[c])
    np.testing.assert_allclose(fp.a[c], ref.a[c], rtol=0, atol=1e-6)
    np.testing.assert_allclose(fp.a_prime[c], ref.a_prime[c], rtol=0, atol=1e-6)
    # unconverged: NaN fields and NaN rotor sums, counted
    assert np.isnan(fp.a[~c]).all() and np.isnan(fp.phi_deg[~c]).all()
    bad = (~c).any(axis=-1)
    assert np.isnan(fp.cp[bad]).all() and np.isfinite(fp.cp[~bad]).all()
    np.testing.assert_array_equal(fp.unconverged_elements, (~c).sum(axis=-1))


@pytest.mark.parametrize("which", ["s809", "phase_vi_7ms"])
def test_method1_gives_the_bracketed_root_where_it_converges(which, s809_design, phase_vi):
    rotor, pitch = s809_design if which == "s809" else (phase_vi, 0.0)
    tsr = (np.linspace(1.0, 14.0, 27) if which == "s809"
           else np.array([71.9 * np.pi / 30 * phase_vi.radius / 7.0]))
    ref = rotor.solve(tsr, pitch)
    m1 = rotor.solve(tsr, pitch, method="method1")
    c = m1.converged
    assert c.mean() > 0.8
    np.testing.assert_allclose(m1.a[c], ref.a[c], rtol=0, atol=1e-6)


def test_fixed_point_start_value_is_finite_near_a_quarter():
    # (3.126) is singular at a = 1/4; the public function refuses it, the solver starts from
    # a' = 0 where (3.126) leaves (-1, 1]
    with pytest.raises(ValueError, match="1/4"):
        H.initial_angular_induction(0.25)
    assert H.initial_angular_induction(0.2529) == pytest.approx(20.8, abs=0.05)


# ----------------------------------------------------------------- bad input
@pytest.mark.parametrize("make, name", [
    (lambda r: H.Rotor(5.0, 2.5, r, 0.3, 0.0, H.s809_airfoil()), "blades"),
    (lambda r: H.Rotor(5.0, 3, r, 0.3, 500.0, H.s809_airfoil()), "twist_deg"),
    (lambda r: H.Rotor(5.0, 3, r, 0.3, 0.0, H.s809_airfoil()).solve(7.0, 400.0), "pitch_deg"),
    (lambda r: H.Rotor(5.0, 3, r, 0.3, 0.0, H.s809_airfoil()).solve(1e4), "tsr"),
    (lambda r: H.Rotor(5.0, 3, r, 0.3, 0.0, H.s809_airfoil()).cp(7.0, -181.0), "pitch_deg"),
    (lambda r: H.Rotor(5.0, 3, r, 0.3, 0.0, H.s809_airfoil()).operating_point(
        7.0, 72.0, 400.0), "pitch_deg"),
    (lambda r: H.local_solidity(2.5, 0.3, 1.0), "blades"),
    (lambda r: H.tip_loss_factor(2.5, 0.5, 0.1), "blades"),
])
def test_bad_input_is_refused_naming_the_parameter(make, name):
    with pytest.raises(ValueError, match=name):
        make(np.linspace(1.0, 5.0, 5))


# ----------------------------------------------------------------- no silent jump
def test_no_unflagged_jump_at_the_propeller_brake_switch(s809_design):
    rotor, _ = s809_design
    tsr = np.arange(10.0, 11.0 + 1e-9, 0.01)
    sol = rotor.solve(tsr, -10.0)
    ok = sol.unconverged_elements == 0
    step = np.abs(np.diff(sol.cp))
    both = ok[1:] & ok[:-1]
    assert np.all(step[both] <= 0.03)
    # the brake-state elements are the flagged ones
    assert np.array_equal(~sol.converged, sol.propeller_brake | ~sol.converged)
    # and no point at all jumps silently over the whole range λ 5-20
    tsr = np.arange(5.0, 20.0 + 1e-9, 0.01)
    sol = rotor.solve(tsr, -10.0)
    ok = sol.unconverged_elements == 0
    step = np.abs(np.diff(sol.cp))
    assert np.all(step[ok[1:] & ok[:-1]] <= 0.03)


# ----------------------------------------------------------------- slips no test caught
def test_thrust_blade_element_sum_equals_momentum_and_dimensional_thrust(s809_design):
    rotor, pitch = s809_design
    sol = rotor.solve(6.0, pitch, induction_drag=True)
    assert sol.converged.all()
    m = ~sol.high_induction              # momentum-state elements (the tip is Buhl's)
    assert m.sum() >= 15
    R = rotor.radius
    # blade element thrust per element against momentum dT/(½ρU²πR²) = 8Fa(1-a) r dr / R²
    be = rotor.blades * rotor.chord * sol.w ** 2 * sol.c_normal * rotor.dr / (np.pi * R ** 2)
    mom = 8.0 * sol.F * sol.a * (1 - sol.a) * rotor.r * rotor.dr / R ** 2
    np.testing.assert_allclose(be[m], mom[m], rtol=1e-9, atol=1e-15)
    assert sol.ct == pytest.approx(be.sum(), rel=1e-12)
    # T = C_T ½ρπR²U², and OperatingPoint's cp and ct are BEMSolution's
    u, rho = 8.0, 1.2
    n = 6.0 * u / R * 30 / np.pi
    op = rotor.operating_point(u, n, pitch, rho, induction_drag=True)
    assert op.thrust == pytest.approx(sol.ct * 0.5 * rho * np.pi * R ** 2 * u ** 2, rel=1e-12)
    assert op.ct == pytest.approx(sol.ct, rel=1e-12)
    assert op.cp == pytest.approx(sol.cp, rel=1e-12)
    assert op.cp_3_134 == pytest.approx(sol.cp_3_134, rel=1e-12)
    assert 0.5 < sol.ct < 1.0


def test_sweep_longer_than_one_block_equals_points_one_by_one(s809_design):
    rotor, pitch = s809_design
    step = _bem_solve.BLOCK_POINTS // rotor.n_elements
    tsr = np.linspace(2.0, 12.0, 1000)
    assert tsr.size > 2 * step
    sweep = rotor.solve(tsr, pitch)
    assert sweep.a.shape == (1000, rotor.n_elements) and sweep.cp.shape == (1000,)
    picks = sorted({0, step - 1, step, step + 1, 2 * step - 1, 2 * step, 999, 517})
    for i in picks:
        one = rotor.solve(tsr[i], pitch)
        np.testing.assert_allclose(sweep.a[i], one.a, rtol=0, atol=1e-12)
        assert sweep.cp[i] == pytest.approx(one.cp, rel=1e-12)
    cp = rotor.cp(tsr, pitch)
    np.testing.assert_allclose(cp, sweep.cp, rtol=1e-14)


def test_multi_table_rotor_beyond_each_table_equals_per_element_lookups():
    base = H.s809_airfoil()
    a1 = np.linspace(-10.0, 20.0, 31)
    a2 = np.linspace(-5.0, 30.0, 36)
    f1 = H.Airfoil(a1, base.cl(a1), base.cd(a1))
    f2 = H.Airfoil(a2, 1.1 * base.cl(a2), base.cd(a2))
    r = np.linspace(1.0, 4.8, 6)
    foils = [f1, f1, f2, f2, f1, f2]
    rotor = H.Rotor(5.0, 3, r, 0.4, 12.0 * (1 - r / 5), foils, hub_radius=0.5)
    alpha = np.array([-90.0, -12.0, -7.0, 0.0, 19.9, 25.0, 45.0, 170.0])
    for j, foil in enumerate(foils):
        cl, cd = rotor.airfoils(alpha, np.full(alpha.shape, j))
        np.testing.assert_array_equal(cl, foil.cl(alpha))
        np.testing.assert_array_equal(cd, foil.cd(alpha))
    # and the solution at λ = 2 (α beyond both tables inboard) uses each element's own table
    sol = rotor.solve(2.0)
    c = sol.converged
    for j, foil in enumerate(foils):
        if c[j]:
            assert sol.cl[j] == pytest.approx(float(foil.cl(sol.alpha_deg[j])), rel=1e-12)


def test_no_root_placeholder_is_the_grid_point_of_least_residual():
    grid = _bem_solve._WINDMILL
    R = np.vstack([np.abs(grid - grid[7]) + 0.1, np.abs(grid - grid[40]) + 0.2])
    R[0, 3] = np.nan
    np.testing.assert_array_equal(_bem_solve._least_residual(R), grid[[7, 40]])


def test_viterna_extension_alpha_strictly_increasing():
    # a measured table reaching below -alpha_s: no duplicate rows
    alpha = np.linspace(-25.0, 20.0, 46)
    cl = 0.1 * alpha
    cd = 0.01 + 1e-4 * alpha ** 2
    ext = H.extend_polar_viterna(alpha, cl, cd, aspect_ratio=10.0, alpha_stall_deg=15.0)
    a = np.asarray(ext["alpha_deg"] if isinstance(ext, dict) or hasattr(ext, "columns")
                   else ext[0], float)
    assert np.all(np.diff(a) > 0)
    assert a[0] >= -180.0 and a[-1] <= 180.0
