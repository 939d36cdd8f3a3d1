"""Section 3.14: each equation written once, the solvers built of the registered kernels (issue 20).

Every registered equation (3.146)-(3.178) has a numpy kernel apart from its public function (the
function checks its inputs and calls the kernel); the stream tube solvers execute the kernels,
as a profiler over the registered code objects sees (``executed_equations`` of conftest.py).
"""
import warnings

import numpy as np
import pytest

import wecode
from conftest import executed_equations
from wecode import vawt

NUMBERS = [f"3.{i}" for i in range(146, 179)]


def _table_airfoil():
    # a table airfoil (not the linear one, whose cl/cd run (3.165) and (3.171) themselves), so
    # that the solvers' own equations are counted
    alpha = np.linspace(-180.0, 180.0, 721)
    rad = np.radians(alpha)
    cl = np.where(np.abs(alpha) <= 12.0, 2 * np.pi * rad, np.sin(2 * rad))
    return wecode.Airfoil(alpha, cl, 0.01 + 2 * np.sin(rad) ** 2 * (np.abs(alpha) > 12.0))


@pytest.mark.parametrize("number", NUMBERS)
def test_every_equation_has_a_kernel_apart_from_its_public_function(number):
    e = wecode.equation_info(number)
    assert e.implemented and e.function.__module__.startswith("wecode.vawt")
    assert e.kernel is not e.function and callable(e.kernel)
    assert not hasattr(e.function, "__wrapped__")
    assert e.kernel.__module__ in ("wecode.vawt._kernels", e.function.__module__)


@pytest.mark.parametrize("solver, expected", [
    (vawt.single_streamtube, {"3.147", "3.149", "3.154", "3.157", "3.158", "3.160", "3.164"}),
    (vawt.multiple_streamtube, {"3.147", "3.149", "3.160", "3.164", "3.175", "3.178"}),
])
def test_each_stream_tube_solver_executes_at_least_six_registered_equations(solver, expected):
    foil = _table_airfoil()
    with executed_equations() as seen:
        res = solver(np.array([2.0, 3.5, 5.0]), 0.15, foil)
    assert res.converged.all()
    ours = {n for n in seen if n in NUMBERS}
    assert len(ours) >= 6, sorted(ours)
    assert expected <= ours, sorted(expected - ours)


def test_the_solver_runs_the_registered_kernel_itself():
    # a change to the registered kernel of (3.164) changes what the solver returns
    from wecode.vawt import _kernels
    foil = vawt.SymmetricLinearAirfoil(2 * np.pi, 0.01)
    before = vawt.single_streamtube(4.0, 0.15, foil).cp
    original = _kernels.single_streamtube_power_coefficient
    _kernels.single_streamtube_power_coefficient = lambda *args: 2.0 * original(*args)
    try:
        after = vawt.single_streamtube(4.0, 0.15, foil).cp
    finally:
        _kernels.single_streamtube_power_coefficient = original
    assert after == pytest.approx(2.0 * before, rel=1e-14)


def test_thrust_coefficient_is_the_momentum_thrust_on_the_frontal_area():
    foil = vawt.SymmetricLinearAirfoil(2 * np.pi, 0.01)
    lam = np.array([2.0, 4.0, 6.0])
    s = vawt.single_streamtube(lam, 0.12, foil)
    # (3.154) over ½ρ(2R)U², by hand
    rho, radius, u = 1.1, 2.0, 7.0
    force = vawt.momentum_streamwise_force(radius, u, s.a, air_density=rho)
    np.testing.assert_allclose(s.ct, force / (0.5 * rho * 2 * radius * u**2), rtol=1e-14)
    m = vawt.multiple_streamtube(lam, 0.12, foil, n_tubes=36)
    centres, dphi = vawt.tube_azimuths(36)
    tubes = vawt.streamtube_momentum_force(centres[:, None], dphi, radius, u, m.a,
                                           air_density=rho)
    np.testing.assert_allclose(m.ct, tubes.sum(axis=0) / (rho * radius * u**2), rtol=1e-13)
    assert m.ct.shape == lam.shape
    # uniform induction across the tubes would give the single tube's 4a(1 − a) (to the
    # one-point rule's error in the tube widths)
    even = vawt.streamtube_momentum_force(centres[:, None], dphi, radius, u, s.a,
                                          air_density=rho).sum(axis=0) / (rho * radius * u**2)
    np.testing.assert_allclose(even, s.ct, rtol=2e-3)


def test_the_thrust_coefficient_is_nan_where_there_is_no_solution():
    foil = vawt.SymmetricLinearAirfoil(2 * np.pi, 0.01)
    for solver in (vawt.single_streamtube, vawt.multiple_streamtube):
        res = solver(np.array([3.0, 20.0]), 0.15, foil)
        assert res.converged.tolist() == [True, False]
        assert np.isfinite(res.ct[0]) and np.isnan(res.ct[1]) and np.isnan(res.cp[1])


def test_the_no_solution_error_has_one_base():
    assert vawt.NoMomentumSolutionError.__mro__[1:3] == (wecode.NoSolutionError, RuntimeError)
    assert not issubclass(vawt.NoMomentumSolutionError, ValueError)


# ------------------------------------------------------------------ no old spellings
@pytest.mark.parametrize("call, old", [
    (lambda kw: vawt.mass_flow_per_height(2.0, 8.0, 0.2, **kw), "density"),
    (lambda kw: vawt.straight_blade_power(10.0, 2.0, 5.0, 3, 0.2, 8.0, 0.2,
                                          vawt.SymmetricLinearAirfoil(6.0, 0.01), **kw),
     "density"),
    (lambda kw: vawt.symmetric_lift_coefficient(0.1, **kw), "cl_alpha"),
    (lambda kw: vawt.closed_form_optimum(0.1, **kw), "cl_alpha"),
    (lambda kw: vawt.SymmetricLinearAirfoil(6.0, 0.01, **kw), "stall_deg"),
])
def test_the_spellings_of_before_the_first_release_are_refused(call, old):
    with pytest.raises(TypeError, match=f"unexpected keyword argument '{old}'"):
        call({old: 1.1})


@pytest.mark.parametrize("name, args", [
    ("symmetric_lift_coefficient", (0.1,)),
    ("small_angle_induction_integral", (5.0, 0.1)),
    ("induction_closed_form", (5.0, 0.1)),
    ("high_tsr_induction", (5.0, 0.1)),
    ("closed_form_optimum", (0.1,)),
])
def test_the_lift_slope_is_required(name, args):
    f = getattr(vawt, name)
    assert f(*args, cl_alpha_per_rad=5.8) == f(*args, 5.8)
    with pytest.raises(TypeError, match="cl_alpha_per_rad"):
        f(*args)


def test_3_173_takes_tsr_then_a():
    lam, a = np.array([4.0, 6.0]), np.array([0.2, 0.3])
    new = vawt.high_tsr_power_coefficient(lam, a, 0.1, 0.01)
    assert new == pytest.approx(vawt.high_tsr_power_coefficient(a=a, tsr=lam, solidity=0.1,
                                                                cd0=0.01))
    # the old order (a, tsr) is no longer swapped: read as (tsr, a), a >= 1 is out of range
    with pytest.raises(ValueError, match="'a'|a must|\\ba\\b"):
        vawt.high_tsr_power_coefficient(a, lam, 0.1, 0.01)
    # the same order as small_angle_power_coefficient(tsr, a, ...)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        vawt.small_angle_power_coefficient(lam, a, 0.1, 5.8, 0.01)
    assert not hasattr(vawt.sandia_5m_darrieus(), "rpm")
    assert "stall_deg" not in vawt.NACA0015_STAND_IN
