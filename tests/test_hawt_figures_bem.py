"""Figures 3.30-3.32 draw, and show what their captions say."""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import wecode  # noqa: E402
from wecode.hawt.figures import example_design, wf1_element_curves  # noqa: E402


def test_figures_draw_and_are_registered():
    for number in ("3.30", "3.31", "3.32"):
        fig = wecode.figures.figure(number)
        assert fig.axes[0].get_xlabel() and fig.axes[0].get_ylabel()
        plt.close(fig)


def test_figure_3_30_marks_the_solver_alpha_on_the_intersection():
    d = example_design(linearize=True)
    g = wecode.hawt.method1_graphical_solution(d.rotor, 13, d.tsr, d.pitch_deg)
    sol = d.rotor.solve(d.tsr, d.pitch_deg)
    assert abs(g["alpha_i"] - sol.alpha_deg[13]) < 1e-8
    req = wecode.hawt.required_lift_coefficient(np.radians(sol.phi_deg[13]), sol.local_tsr[13],
                                                sol.solidity[13], sol.F[13])
    assert abs(req - g["cl_i"]) < 1e-8


def test_figure_3_31_peaks_a_little_under_one_half():
    d = example_design()
    tsr = np.linspace(0.1, 16, 160)
    cp = d.rotor.cp(tsr, d.pitch_deg)
    assert 0.42 < cp.max() < 0.5 and 6 < tsr[cp.argmax()] < 8


def test_figure_3_32_right_intersection_has_a_below_half():
    g = wf1_element_curves()
    cross = np.flatnonzero(np.diff(np.sign(g["cl_exact"] - g["cl_empirical"])))
    assert cross.size == 2
    a = g["a"][cross]
    assert a[0] > 0.5 > a[1]
    assert abs(g["alpha_deg"][cross[1]] - g["alpha_simplified"]) < 0.1
