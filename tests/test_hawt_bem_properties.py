"""Property-based checks of the BEM solver over random rotors, polars, λ and pitch (issue 12).

For every rotor Hypothesis draws (blade count, radius, hub, chord and twist distributions, a
linear or a tabulated airfoil) and every operating point:

* each element converges or is flagged, and every output is finite where it converged;
* C_P stays below the Betz limit;
* at the returned φ, momentum and blade element theory balance: the induction factors of
  (3.131) and (3.133) put the velocity triangle (3.127) back at φ (momentum-state elements);
* the root is the largest-φ one: on a fine φ grid above it, the residual of the element kernel
  has no sign change where its branch holds.
"""
import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import wecode
from wecode.constants import BETZ_LIMIT
from wecode.hawt import _bem_kernel as kernel


@st.composite
def rotors(draw):
    n = draw(st.integers(3, 10))
    R = draw(st.floats(2.0, 40.0))
    hub = draw(st.floats(0.0, 0.2)) * R
    x = np.linspace(0.0, 1.0, n + 2)[1:-1]
    r = hub + (R - hub) * x
    c_root = draw(st.floats(0.03, 0.15)) * R
    chord = c_root * (1.0 - draw(st.floats(0.0, 0.8)) * x)
    twist = draw(st.floats(0.0, 25.0)) * (1.0 - x) + draw(st.floats(-3.0, 3.0))
    if draw(st.booleans()):
        foil = wecode.LinearAirfoil(draw(st.floats(0.0, 0.5)), draw(st.floats(0.08, 0.11)),
                                    draw(st.floats(0.005, 0.02)), 0.0,
                                    draw(st.floats(0.0, 3e-4)))
    else:
        base = wecode.hawt.s809_airfoil()
        scale = draw(st.floats(0.7, 1.3))
        foil = wecode.Airfoil(base.alpha_deg, scale * base.cl(base.alpha_deg),
                              base.cd(base.alpha_deg) * draw(st.floats(0.5, 2.0)))
    return wecode.hawt.Rotor(R, draw(st.integers(1, 4)), r, chord, twist, foil, hub_radius=hub)


def _largest_root_violations(rotor, sol, i, j, high_induction):
    """Valid sign changes of the kernel residual above the returned φ (should be none)."""
    phi0 = np.radians(sol.phi_deg[i, j])
    fine = np.linspace(phi0 + 1e-3, 0.5 * np.pi, 2000)
    pts = kernel.Points(lr=np.asarray(sol.local_tsr[i, j]),
                        theta=np.asarray(rotor.twist_deg[j] + sol.pitch_deg[i]),
                        sig=rotor.solidity[j], x=rotor.r_over_R[j], el=np.asarray(j))
    opts = kernel.Options(True, False, high_induction)
    bad = 0
    for branch in (kernel.Branch.MOMENTUM, kernel.Branch.HIGH_THRUST):
        s = kernel.element_state(fine, pts, branch, opts, rotor.airfoils, rotor.blades)
        R = s.residual
        ok = np.isfinite(R[1:]) & np.isfinite(R[:-1]) & s.valid[1:] & s.valid[:-1]
        bad += int(np.sum(ok & (np.sign(R[1:]) * np.sign(R[:-1]) < 0)))
    return bad


def _check_solution(rotor, sol, high_induction):
    conv = sol.converged
    assert conv.dtype == bool and conv.shape == (sol.tsr.size, rotor.n_elements)
    # converged => finite outputs and a physical velocity triangle; flagged => NaN
    for f in (sol.a, sol.a_prime, sol.phi_deg, sol.cl, sol.cd, sol.F, sol.ct_local):
        assert np.all(np.isfinite(f[conv]))
        assert np.all(np.isnan(f[~conv]))
    phi = np.radians(sol.phi_deg)
    assert np.all(np.sin(phi[conv]) * (1 - sol.a[conv]) > 0)
    assert np.all(np.cos(phi[conv]) * (1 + sol.a_prime[conv]) > 0)
    # C_P below Betz at every point whose elements all converged, NaN (flagged) elsewhere
    ok = sol.unconverged_elements == 0
    assert np.all(np.isfinite(sol.cp[ok])) and np.all(sol.cp[ok] <= BETZ_LIMIT)
    assert np.all(sol.cp_3_134[ok] <= BETZ_LIMIT)
    assert np.all(np.isnan(sol.cp[~ok]))
    return conv, phi


@settings(max_examples=12, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow])
@given(rotor=rotors(), tsr=st.lists(st.floats(0.5, 20.0), min_size=1, max_size=3),
       pitch=st.floats(-10.0, 30.0), high_induction=st.sampled_from(["buhl", "book"]))
def test_random_rotors(rotor, tsr, pitch, high_induction):
    sol = rotor.solve(np.array(tsr), pitch, high_induction_model=high_induction)
    conv, phi = _check_solution(rotor, sol, high_induction)
    # momentum-blade element balance at the returned phi (momentum-state elements)
    mom = conv & ~sol.high_induction & (sol.F > 0) & (phi > 0) & (phi < 0.5 * np.pi)
    F = np.where(sol.F[mom] > 0, sol.F[mom], 1.0)
    a = wecode.hawt.axial_induction(phi[mom], sol.solidity[mom], sol.cl[mom], F)
    ap = wecode.hawt.angular_induction(phi[mom], sol.solidity[mom], sol.cl[mom], F)
    np.testing.assert_allclose(a, sol.a[mom], atol=1e-9)
    np.testing.assert_allclose(
        wecode.hawt.relative_wind_angle_from_induction(a, ap, sol.local_tsr[mom]), phi[mom],
        atol=1e-8)
    # largest-phi root, checked on a fine grid (windmill elements)
    for i, j in zip(*np.nonzero(mom)):
        assert _largest_root_violations(rotor, sol, i, j, high_induction) == 0, (i, j)


@settings(max_examples=8, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow])
@given(rotor=rotors(), tsr=st.lists(st.floats(0.5, 20.0), min_size=1, max_size=3),
       pitch=st.floats(-10.0, 30.0),
       method=st.sampled_from(["method1", "fixed_point"]))
def test_random_rotors_every_method_gives_the_same_root(rotor, tsr, pitch, method):
    ref = rotor.solve(np.array(tsr), pitch)
    sol = rotor.solve(np.array(tsr), pitch, method=method)
    conv, _ = _check_solution(rotor, sol, "buhl")
    assert np.all(ref.converged[conv])
    np.testing.assert_allclose(sol.a[conv], ref.a[conv], rtol=0, atol=1e-6)
    np.testing.assert_allclose(sol.a_prime[conv], ref.a_prime[conv], rtol=0, atol=1e-6)
