"""Section 3.14: bad input gives clear errors (or a warning where only an approximation is at stake)."""
import warnings

import numpy as np
import pytest

import wecode
from wecode import vawt

AF = vawt.SymmetricLinearAirfoil(2 * np.pi, 0.01)


@pytest.mark.parametrize("solver", [vawt.single_streamtube, vawt.multiple_streamtube])
def test_solvers_reject_bad_tsr_solidity_and_airfoil(solver):
    with pytest.raises(ValueError, match="solidity must be in"):
        solver(4.0, 0.0, AF)
    with pytest.raises(ValueError, match="solidity must be in"):
        solver(4.0, -0.1, AF)
    with pytest.raises(ValueError, match="tsr must be in"):
        solver(np.array([3.0, 0.0]), 0.1, AF)
    with pytest.raises(ValueError, match="tsr must not be NaN"):
        solver(np.array([3.0, np.nan]), 0.1, AF)
    with pytest.raises(ValueError, match="solidity must not be NaN"):
        solver(3.0, np.nan, AF)
    with pytest.raises(ValueError, match="solidity must be a scalar"):
        solver(3.0, [0.1, 0.2], AF)
    with pytest.raises(TypeError, match="cl\\(alpha_deg\\)"):
        solver(3.0, 0.1, object())
    with pytest.raises(ValueError, match="errors must be"):
        solver(3.0, 0.1, AF, errors="ignore")


def test_counts_must_be_integers():
    with pytest.raises(ValueError, match="n_azimuth"):
        vawt.single_streamtube(3.0, 0.1, AF, n_azimuth=4)
    with pytest.raises(ValueError, match="n_tubes"):
        vawt.multiple_streamtube(3.0, 0.1, AF, n_tubes=2.5)


def test_airfoil_with_gaps_is_reported():
    class Gappy:
        def cl(self, alpha_deg):
            return np.where(np.abs(alpha_deg) < 20, 0.1 * alpha_deg, np.nan)

        def cd(self, alpha_deg):
            return np.full(np.shape(alpha_deg), 0.01)

    with pytest.raises(ValueError, match="non-finite cl at alpha"):
        vawt.single_streamtube(1.5, 0.1, Gappy())


def test_closed_forms_reject_bad_values_and_warn_when_heavily_loaded():
    with pytest.raises(ValueError, match="solidity"):
        vawt.high_tsr_induction(5.0, 0.0, 6.0)
    with pytest.raises(ValueError, match="cd0"):
        vawt.high_tsr_power_coefficient(5.0, 0.2, 0.1, -0.01)
    with pytest.raises(ValueError, match="tsr"):
        vawt.high_tsr_induction(np.nan, 0.1, 6.0)
    with pytest.warns(UserWarning, match="a >= 1/2"):
        vawt.closed_form_performance(np.array([5.0, 20.0]), 0.1, AF)


def test_airfoil_parameters_are_checked():
    with pytest.raises(ValueError, match="cl_alpha_per_rad"):
        vawt.SymmetricLinearAirfoil(0.0, 0.01)
    with pytest.raises(ValueError, match="stall_deg"):
        vawt.SymmetricLinearAirfoil(6.0, 0.01, alpha_stall_deg=95.0)
    with pytest.raises(ValueError, match="symmetric"):
        vawt.linearize_airfoil(type("Cambered", (), {
            "cl": lambda self, a: 0.2 + 0.1 * np.asarray(a),
            "cd": lambda self, a: np.full(np.shape(a), 0.01)})())


def test_closed_form_performance_warns_where_the_lift_is_not_linear():
    stall = vawt.SymmetricLinearAirfoil(2 * np.pi, 0.01, alpha_stall_deg=12.0)
    # at λ = 2 the blade sees up to sin⁻¹((1 − a)/λ) ≈ 27°, far beyond the 12° stall: only the
    # approximation is at stake, so a warning (naming λ) and the numbers
    with pytest.warns(UserWarning, match=r"not linear .* tsr = 2\b"):
        perf = vawt.closed_form_performance(np.array([2.0, 8.0]), 0.1, stall)
    assert np.all(np.isfinite(perf.cp))
    # at λ = 8 (|α| ≤ 6°) the same airfoil is linear: no warning
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        vawt.closed_form_performance(8.0, 0.1, stall)
    with pytest.raises(ValueError, match="solidity must be a scalar"):
        vawt.closed_form_performance(8.0, [0.1, 0.2], stall)


@pytest.mark.parametrize("solver", [vawt.single_streamtube, vawt.multiple_streamtube])
def test_table_airfoil_narrower_than_the_angles_seen_warns(solver):
    # the packaged OSU S809 table covers -20.1..26.2 deg; at λ = 2 the blade sees about
    # ±sin⁻¹((1 - a)/λ) ≈ 30 deg: end values are held there, only an approximation -> warning
    t = wecode.hawt.nrel_phase_vi_polar("osu")
    table = wecode.Airfoil(t["alpha_deg"], t["cl"], t["cd"])
    with pytest.warns(UserWarning, match=r"covers -20.1 to 26.2 deg.* tsr = 2\b"):
        res = solver(np.array([2.0, 5.0]), 0.1, table)
    assert np.all(np.isfinite(res.cp))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        solver(np.array([4.0, 5.0]), 0.1, table)   # |α| <= 13 deg: inside the table
        t = wecode.hawt.nrel_phase_vi_polar("osu-viterna")   # ±180 deg: never
        solver(np.array([1.0, 2.0]), 0.1, wecode.Airfoil(t["alpha_deg"], t["cl"], t["cd"]))
