"""BEM predictions of the NREL Phase VI rotor against the NASA Ames measurements (Section 3.13).

Independent references: the measured mean low-speed shaft torque (NREL WDH archive), the
angular momentum balance of the converged solution, and the recorded rotor power.
"""
import numpy as np
import pytest

import wecode

RPM = 71.9
RHO = 1.246


@pytest.fixture(scope="module")
def standard():
    return wecode.hawt.nrel_phase_vi()


@pytest.fixture(scope="module")
def comparison():
    return wecode.hawt.phase_vi_comparison()


def test_rotor_as_tested(standard):
    facts = wecode.hawt.nrel_phase_vi_facts()
    assert standard.blades == 2
    assert standard.radius == pytest.approx(5.029)
    assert standard.hub_radius == pytest.approx(0.432)
    # pitch_deg = 0 is the test: the section pitch at the outermost element is 3.1 deg, and
    # extrapolated to the tip 3.0 deg (the experiment's tip pitch)
    r, tw = standard.r, standard.twist_deg
    tip = tw[-1] + (tw[-1] - tw[-2]) / (r[-1] - r[-2]) * (standard.radius - r[-1])
    assert tip == pytest.approx(facts["tip_pitch_deg"], abs=0.02)
    np.testing.assert_allclose(standard.dr, wecode.hawt.nrel_phase_vi_blade()["dr_m"])


def test_attached_flow_point_within_10_percent(comparison):
    # Section 3.13: at 7 m/s no part of the blade is stalled.  The standard modelling choice
    # (FAST's element-wise tables, tip loss, robust solver) is within 10 % of both records.
    col = wecode.hawt.PHASE_VI_MODELS["fast"][0] + " (%)"
    at7 = comparison.xs(7.0, level="wind speed (m/s)")[col]
    assert set(at7.index) == {"S", "H"}
    assert np.all(np.abs(at7 - 100.0) < 10.0), at7


def test_airfoil_treatments_agree_in_attached_flow_and_spread_in_stall(comparison):
    cols = [wecode.hawt.PHASE_VI_MODELS[k][0] + " (%)" for k in ("fast", "fast-outboard",
                                                                 "osu-viterna")]
    at7 = comparison.xs((7.0, "S"))[cols]
    at15 = comparison.xs((15.0, "H"))[cols]
    assert at7.max() - at7.min() < 10.0
    assert at15.max() - at15.min() > 30.0


def test_torque_times_rotor_speed_is_the_solver_power(standard):
    u = np.array([5.0, 7.0, 10.0, 15.0, 25.0])
    q = standard.torque(u, RPM, air_density=RHO)
    p = standard.power(u, RPM, air_density=RHO)
    omega = RPM * np.pi / 30.0
    np.testing.assert_allclose(q * omega, p, rtol=1e-12)
    # and the power the solver reports as C_P (blade element torque form), dimensionalised here
    tsr = omega * standard.radius / u
    cp = standard.cp(tsr, formula="torque")
    np.testing.assert_allclose(p, cp * 0.5 * RHO * np.pi * standard.radius ** 2 * u ** 3,
                               rtol=1e-12)
    # the book's sum (3.134) of the same solution agrees to its discretisation (<1 %)
    frame = standard.operating_points(u, RPM, air_density=RHO)
    np.testing.assert_allclose(frame["cp_3_134"], frame["cp"], rtol=1e-2)
    # with either high-induction relation, the torque is the solver's C_P dimensionalised
    for mode in ("book", "buhl"):
        q_mode = standard.torque(u, RPM, air_density=RHO, high_induction_model=mode)
        cp_mode = standard.cp(tsr, formula="torque", high_induction_model=mode)
        np.testing.assert_allclose(q_mode * omega, cp_mode * 0.5 * RHO * np.pi
                                   * standard.radius ** 2 * u ** 3, rtol=1e-10)


def test_torque_matches_angular_momentum_balance(standard):
    # With drag in the induction, each converged element's blade-element torque equals the
    # angular momentum flux 4 pi r^3 rho U Omega a'(1-a) F dr: summed, the torque of
    # rotor_torque must equal the momentum torque built from a, a', F alone.
    u = np.array([6.0, 7.0, 8.0, 10.0, 13.0])
    omega = RPM * np.pi / 30.0
    tsr = omega * standard.radius / u
    sol = standard.solve(tsr, induction_drag=True)
    assert sol.converged.all()
    q_mom = np.sum(4.0 * np.pi * standard.r ** 3 * RHO * u[:, None] * omega
                   * sol.a_prime * (1.0 - sol.a) * sol.F * standard.dr, axis=1)
    q = standard.torque(u, RPM, air_density=RHO, induction_drag=True)
    np.testing.assert_allclose(q, q_mom, rtol=1e-6)


def test_predictions_are_continuous_in_wind_speed(standard):
    # halving the wind-speed step halves the largest torque step: no jumps anywhere
    steps = []
    for h in (0.2, 0.1):
        u = np.arange(5.0, 25.0 + 1e-9, h)
        steps.append(np.abs(np.diff(standard.torque(u, RPM, air_density=RHO))).max())
    assert steps[1] / steps[0] == pytest.approx(0.5, abs=0.1)


def test_every_element_converges_or_is_flagged():
    pred = wecode.hawt.phase_vi_predictions(np.arange(5.0, 25.01, 1.0))
    # NaN exactly where an element was flagged, never silently
    assert np.array_equal(np.isfinite(pred["torque_Nm"]), pred["converged"])
    robust = pred[[wecode.hawt.PHASE_VI_MODELS[m][3] == "robust" for m in pred["model"]]]
    assert robust["converged"].all()
    flagged = pred[~pred["converged"]]
    assert np.all(flagged["unconverged_elements"] > 0)
    assert np.all(pred.loc[pred["converged"], "unconverged_elements"] == 0)


def test_fixed_point_agrees_with_robust_solver_where_it_converges():
    pred = wecode.hawt.phase_vi_predictions(np.arange(5.0, 25.01, 1.0),
                                            models=["fast", "fast-fixed-point"])
    a = pred[pred["model"] == "fast"].reset_index(drop=True)
    b = pred[pred["model"] == "fast-fixed-point"].reset_index(drop=True)
    ok = b["converged"].to_numpy()
    assert ok.any()
    np.testing.assert_allclose(b.loc[ok, "torque_Nm"], a.loc[ok, "torque_Nm"], rtol=1e-5)


def test_tip_loss_lowers_the_torque():
    pred = wecode.hawt.phase_vi_predictions([7.0], models=["fast", "fast-no-tip-loss"])
    q = pred.set_index("model")["torque_Nm"]
    assert q["fast-no-tip-loss"] > q["fast"]


def test_comparison_table(comparison):
    m = wecode.hawt.nrel_phase_vi_measured()
    assert len(comparison) == len(m)
    assert comparison["measured (N·m)"].tolist() == m["torque_Nm"].tolist()
    assert len(comparison.columns) == 1 + len(wecode.hawt.PHASE_VI_MODELS)
    assert wecode.hawt.BOOK_SPREAD_7MS_PERCENT == (25.0, 175.0)


@pytest.mark.parametrize("kwargs, name", [
    (dict(wind_speed=0.0, rotor_speed_rpm=RPM), "wind_speed"),
    (dict(wind_speed=[5.0, -1.0], rotor_speed_rpm=RPM), "wind_speed"),
    (dict(wind_speed=7.0, rotor_speed_rpm=0.0), "rotor_speed_rpm"),
    (dict(wind_speed=7.0, rotor_speed_rpm=-71.9), "rotor_speed_rpm"),
    (dict(wind_speed=7.0, rotor_speed_rpm=RPM, air_density=0.0), "air_density"),
    (dict(wind_speed=np.nan, rotor_speed_rpm=RPM), "wind_speed"),
])
def test_bad_operating_point(standard, kwargs, name):
    with pytest.raises(ValueError, match=name):
        standard.torque(**kwargs)
    with pytest.raises(ValueError, match=name):
        standard.power(**kwargs)


def test_scalar_and_array_shapes(standard):
    q = standard.torque(7.0, RPM)
    assert isinstance(q, float)
    qa = standard.torque(np.array([[7.0, 8.0], [9.0, 10.0]]), RPM)
    assert qa.shape == (2, 2)
    assert qa[0, 0] == pytest.approx(q)
    # a rotor speed per wind speed broadcasts
    qb = standard.torque([7.0, 7.0], [RPM, 2 * RPM])
    assert qb[0] == pytest.approx(q)


def test_figure_3_35_draws():
    import matplotlib.pyplot as plt
    fig = wecode.figures.figure("3.35", wind_speed=np.arange(5.0, 25.01, 2.5))
    ax = fig.axes[0]
    labels = [line.get_label() for line in ax.get_lines()]
    assert any("Sequence S" in s for s in labels) and any("Sequence H" in s for s in labels)
    for key in wecode.hawt.PHASE_VI_MODELS:
        assert wecode.hawt.PHASE_VI_MODELS[key][0] in labels
    plt.close(fig)
