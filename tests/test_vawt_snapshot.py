"""The VAWT code gives the answers it gave before it was rebuilt on registered kernels (issue 20).

``tests/data/vawt_snapshot.npz`` holds what Section 3.14 of the book, its classroom notebook and
its figures print, computed from ``main`` before the change: the single and multiple stream tube
solutions at the book's, the notebook's and the exercises' cases, the data of Figures W3.2-W3.5
(the closed-form error maps, the C_P-λ curves, a(φ) across the rotor, the Sandia comparison),
and every registered function (3.146)-(3.178) on a grid of inputs.  It was written by
``python tests/test_vawt_snapshot.py --write``; every value must agree to 1e-12 relative, and a
point without a solution then (NaN) must be one now.

The cases call the functions by keyword wherever a name or an order changed in the rebuild
(``high_tsr_power_coefficient(tsr=..., a=...)``), and pass ``errors="flag"``, so that the same
code ran before and after.
"""
from __future__ import annotations

import pathlib
import sys
import warnings

import numpy as np
import pytest

import wecode
from wecode import vawt

SNAPSHOT = pathlib.Path(__file__).resolve().parent / "data" / "vawt_snapshot.npz"
RTOL = 1e-12

TWO_PI = 2 * np.pi


def _foil(cd0=0.01, stall=None):
    return vawt.SymmetricLinearAirfoil(TWO_PI, cd0, stall)


def _solve(model, tsr, sigma, foil, **kw):
    f = vawt.single_streamtube if model == "single" else vawt.multiple_streamtube
    r = f(np.asarray(tsr, float), sigma, foil, errors="flag", **kw)
    return {"a": r.a, "cp": r.cp, "converged": r.converged}


def _s809():
    t = wecode.hawt.nrel_phase_vi_polar("osu-viterna")
    return wecode.Airfoil(t["alpha_deg"], t["cl"], t["cd"], name="S809")


def _solver_cases():
    stall, linear = _foil(0.01, 12.0), _foil(0.01)
    out = {}
    tsr = [2.0, 3.0, 4.0, 5.0, 6.0, 7.0]
    # the book's page
    out["book/single_stall"] = _solve("single", tsr, 0.15, stall)
    out["book/single_s809"] = _solve("single", tsr, 0.1, _s809())
    out["book/single_no_drag"] = _solve("single", tsr, 0.15, _foil(0.0))
    out["book/single_no_drag_3_5_8"] = _solve("single", [3.0, 5.0, 8.0], 0.1, _foil(0.0))
    out["book/multiple_stall"] = _solve("multiple", [2.0, 3.0, 4.0, 5.0], 0.15, stall,
                                        n_tubes=36)
    for sigma in (0.1, 0.2):   # exercise 3.14-3
        out[f"book/exercise_single_{sigma}"] = _solve("single", np.linspace(2, 12, 501), sigma,
                                                      linear)
    # Figure W3.4 (C_P-λ, three solidities)
    lam = np.linspace(1.0, 12.0, 221)
    for sigma in (0.1, 0.2, 0.3):
        out[f"fig_cp_tsr/single_{sigma}"] = _solve("single", lam, sigma, linear)
        out[f"fig_cp_tsr/multiple_{sigma}"] = _solve("multiple", lam, sigma, linear)
    # Figure W3.3 (a across the rotor)
    for name, foil in (("linear", linear), ("stall", stall)):
        out[f"fig_induction/multiple_{name}"] = _solve("multiple", [2.0, 3.0, 4.0, 5.0], 0.15,
                                                       foil, n_tubes=72)
        out[f"fig_induction/single_{name}"] = _solve("single", [2.0, 3.0, 4.0, 5.0], 0.15, foil)
    # Figure W3.2 (closed form minus single stream tube over λ and σ)
    lam = np.linspace(1.0, 12.0, 89)
    for name, foil in (("linear", linear), ("stall", stall)):
        cps = [_solve("single", lam, s, foil)["cp"] for s in np.linspace(0.02, 0.4, 27)]
        out[f"fig_closed_form_error/{name}"] = {"cp": np.array(cps)}
    # Figure W3.5 and the Sandia comparison
    sandia = _foil(0.02, 12.0)
    lam = np.linspace(1.0, 9.0, 321)
    for model in ("single", "multiple"):
        out[f"fig_sandia/{model}"] = _solve(model, lam, 3 * 0.1524 / 2.5, sandia)
        c = vawt.compare_with_sandia(model)
        out[f"sandia/{model}"] = {"predicted": c.predicted, "converged": c.converged,
                                  "rms": np.array(c.rms), "max_abs": np.array(c.max_abs),
                                  "predicted_peak": np.array(c.predicted_peak),
                                  "measured_peak": np.array(c.measured_peak)}
    # the classroom notebook
    sigma = 3 * 0.25 / 3.0
    nb_foil = vawt.SymmetricLinearAirfoil(TWO_PI, 0.012, 12.0)
    nb_linear = vawt.SymmetricLinearAirfoil(TWO_PI, 0.012)
    lam = np.linspace(1.0, 8.0, 141)
    out["notebook/single"] = _solve("single", lam, sigma, nb_foil)
    out["notebook/multiple"] = _solve("multiple", lam, sigma, nb_foil)
    out["notebook/single_linear"] = _solve("single", [2.0, 3.0, 4.0, 5.0], sigma, nb_linear)
    out["notebook/multiple_linear"] = _solve("multiple", [2.0, 3.0], sigma, nb_linear,
                                             n_tubes=36)
    opt = vawt.closed_form_optimum(0.2, TWO_PI, 0.012)
    out["notebook/single_at_optimum"] = _solve("single", [opt.tsr], 0.2, nb_linear)
    return out


def _equation_cases():
    """Every registered function of (3.146)-(3.178) on a grid of inputs."""
    out = {}
    phi = np.linspace(0.0, TWO_PI, 25)[:, None, None]
    lam = np.array([0.5, 2.0, 5.0])[:, None]
    a = np.array([0.0, 0.2, 0.45])
    foil, stall = _foil(0.01), _foil(0.012, 12.0)
    kin = {
        "relative_velocity": vawt.relative_velocity(phi, 8.0 * lam, 8.0, a),
        "relative_velocity_ratio": vawt.relative_velocity_ratio(phi, lam, a),
        "relative_velocity_ratio_high_tsr": vawt.relative_velocity_ratio_high_tsr(phi, lam, a),
        "angle_of_attack": vawt.angle_of_attack(phi, lam, a),
        "angle_of_attack_high_tsr": vawt.angle_of_attack_high_tsr(phi, lam, a),
    }
    out["eq/kinematics"] = kin
    mdot = vawt.mass_flow_per_height(2.0, 8.0, a, air_density=1.1)
    du = vawt.velocity_change(8.0, a)
    out["eq/momentum"] = {
        "velocity_change": du, "mass_flow_per_height": mdot,
        "streamwise_force_from_momentum": vawt.streamwise_force_from_momentum(mdot, du),
        "momentum_streamwise_force": vawt.momentum_streamwise_force(2.0, 8.0, a,
                                                                    air_density=1.1),
        "blade_element_streamwise_force": vawt.blade_element_streamwise_force(
            8.0, lam, a, 3, 0.2, stall, air_density=1.1),
        "blade_element_induction_term": vawt.blade_element_induction_term(lam, a, 0.15, stall),
        "induction_from_y": vawt.induction_from_y(np.array([0.7, 2.5, 6.0, 9.0]), 0.15, stall),
        "tsr_from_y": vawt.tsr_from_y(np.array([2.5, 6.0]), np.array([0.1, 0.3])),
    }
    q = np.cos(np.linspace(0, TWO_PI, 12, endpoint=False)) + 3.0
    w = vawt.relative_velocity(phi[:, 0, 0], 40.0, 8.0, 0.2)
    al = vawt.angle_of_attack(phi[:, 0, 0], 5.0, 0.2)
    ft = vawt.tangential_force_per_length(w, 0.2, al, stall.cl(np.degrees(al)),
                                          stall.cd(np.degrees(al)), air_density=1.1)
    out["eq/power"] = {
        "mean_power": vawt.mean_power(12.0, q),
        "tangential_force_per_length": ft,
        "torque_from_tangential_force": vawt.torque_from_tangential_force(ft, 2.0, 5.0, 3),
        "straight_blade_power": vawt.straight_blade_power(
            np.array([10.0, 20.0]), 2.0, 5.0, 3, 0.2, 8.0, np.array([0.1, 0.25]), stall,
            air_density=1.1),
        "power_coefficient_from_power": vawt.power_coefficient_from_power(
            np.array([1e3, 5e3]), 2.0, 5.0, 8.0, air_density=1.1),
        "single_streamtube_power_coefficient": vawt.single_streamtube_power_coefficient(
            lam, a, 0.15, stall),
    }
    y = np.array([1.5, 4.0, 10.0])
    sig = np.array([0.1, 0.3])[:, None]
    tsr = np.array([3.0, 5.0, 8.0])
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)
        a_cf = vawt.high_tsr_induction(tsr, sig, cl_alpha_per_rad=5.8)
        out["eq/closed_forms"] = {
            "symmetric_lift_coefficient": vawt.symmetric_lift_coefficient(
                np.radians([-8.0, 0.0, 3.0, 11.0]), cl_alpha_per_rad=5.8),
            "constant_drag_coefficient": vawt.constant_drag_coefficient(np.zeros(3), 0.013),
            "small_angle_induction_integral": vawt.small_angle_induction_integral(
                y, sig, cl_alpha_per_rad=5.8),
            "expanded_induction_integral": vawt.expanded_induction_integral(
                y, sig, cl_alpha_per_rad=5.8),
            "reduced_induction_integral": vawt.reduced_induction_integral(
                y, sig, cl_alpha_per_rad=5.8),
            "induction_closed_form": vawt.induction_closed_form(y, sig, cl_alpha_per_rad=5.8),
            "induction_closed_form_high_tsr": vawt.induction_closed_form(
                y, sig, cl_alpha_per_rad=5.8, high_tsr=True),
            "high_tsr_induction": a_cf,
            "small_angle_power_coefficient": vawt.small_angle_power_coefficient(
                tsr=tsr, a=a_cf, solidity=sig, cl_alpha_per_rad=5.8, cd0=0.01),
            "high_tsr_power_coefficient": vawt.high_tsr_power_coefficient(
                tsr=tsr, a=a_cf, solidity=sig, cd0=0.01),
        }
        perf = vawt.closed_form_performance(np.linspace(2.0, 9.0, 8), 0.15, stall)
    out["eq/closed_form_performance"] = {"a": perf.a, "cp": perf.cp,
                                         "cl_alpha_per_rad": np.array(perf.cl_alpha_per_rad),
                                         "cd0": np.array(perf.cd0)}
    for sigma, cd0 in ((0.15, 0.0), (0.15, 0.01), (0.15, 0.02), (0.1, 0.01), (0.2, 0.01),
                       (0.25, 0.012), (0.2, 0.012)):
        o = vawt.closed_form_optimum(sigma, TWO_PI, cd0)
        out[f"eq/closed_form_optimum_{sigma}_{cd0}"] = {"tsr": np.array(o.tsr),
                                                        "a": np.array(o.a), "cp": np.array(o.cp)}
    centres, dphi = vawt.tube_azimuths(12)
    phi_t = centres[:, None]
    lam_t = np.array([2.0, 4.0])
    out["eq/multiple"] = {
        "streamtube_momentum_force": vawt.streamtube_momentum_force(
            phi_t, dphi, 2.0, 8.0, np.array([0.1, 0.3]), air_density=1.1),
        "streamtube_blade_force": vawt.streamtube_blade_force(
            phi_t, dphi, 8.0, lam_t, np.array([0.1, 0.3]), 3, 0.2, stall, air_density=1.1),
        "blade_pass_force_estimate": vawt.blade_pass_force_estimate(
            phi_t, dphi, 8.0, lam_t, np.array([0.1, 0.3]), 0.2, stall, air_density=1.1),
        "streamtube_induction_term": vawt.streamtube_induction_term(
            np.concatenate([centres, np.pi - centres])[:, None], lam_t, np.array([0.1, 0.3]),
            0.15, stall),
    }
    del foil
    return out


def compute() -> dict[str, np.ndarray]:
    """Every value of the snapshot, as ``{"case/field": array}``."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)
        cases = _solver_cases() | _equation_cases()
    return {f"{case}/{field}": np.asarray(value)
            for case, fields in cases.items() for field, value in fields.items()}


@pytest.fixture(scope="module")
def computed():
    return compute()


SNAP = np.load(SNAPSHOT) if SNAPSHOT.exists() else None


def test_snapshot_covers_every_case(computed):
    assert SNAP is not None, f"{SNAPSHOT} is missing"
    assert set(SNAP.files) == set(computed)
    # it holds solutions and points without one (a >= 1/2), and all 33 equations' functions
    conv = np.concatenate([SNAP[k].ravel() for k in SNAP.files if k.endswith("/converged")])
    assert conv.size > 3000 and 0.5 < conv.mean() < 1.0
    assert sum(k.startswith("eq/") for k in SNAP.files) >= 33


@pytest.mark.parametrize("key", sorted(SNAP.files) if SNAP is not None else [])
def test_value_equals_the_snapshot(computed, key):
    old, new = SNAP[key], computed[key]
    assert new.shape == old.shape
    if old.dtype == bool:
        np.testing.assert_array_equal(new, old)
        return
    np.testing.assert_array_equal(np.isnan(new), np.isnan(old))
    np.testing.assert_allclose(new, old, rtol=RTOL, atol=0.0)


if __name__ == "__main__":
    if "--write" not in sys.argv:
        sys.exit("usage: python tests/test_vawt_snapshot.py --write")
    values = compute()
    np.savez_compressed(SNAPSHOT, **values)
    print(f"wrote {len(values)} arrays to {SNAPSHOT}")
