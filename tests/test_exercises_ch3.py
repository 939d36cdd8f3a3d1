"""The answers of the Chapter 3 exercises (book/hawt/*.md, book/vawt/*.md), recomputed.

Each test calls the package on its own (it does not read the book) and checks the number the
worked solution on the page states, to the digits stated there; where cheap, it also checks
that number by an independent route.  If a package change moves an answer, this fails and the
page's solution text must be revisited.
"""
from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import brentq

import wecode
from wecode.hawt.figures import wf1_element_curves


# --- Section 3.11 ---------------------------------------------------------------------------

@pytest.fixture(scope="module")
def wf1():
    foil = wecode.hawt.naca4415_wf1_airfoil()
    g = wf1_element_curves()
    return foil, g


def _exact_alpha_deg(foil, lr, sigma, theta_deg):
    """The right-hand intersection of (3.117) (F = 1) with the lift line, by brentq on the
    exact trigonometric form: an independent route to the simplified method's answer."""
    def gap(alpha_deg):
        phi = np.radians(alpha_deg + theta_deg)
        req = 4 * np.sin(phi) * (np.cos(phi) - lr * np.sin(phi)) / (
            sigma * (np.sin(phi) + lr * np.cos(phi)))
        return float(foil.cl(alpha_deg)) - req
    return brentq(gap, 3.0, 12.0)


def test_ex_3_11_1_no_tip_loss(wf1):
    foil, g = wf1
    res = wecode.hawt.simplified_element(foil, g["local_tsr"], g["solidity"], 0.0, tip_loss=False)
    assert float(res["alpha_deg"]) == pytest.approx(6.74, abs=0.005)
    assert float(res["cl"]) == pytest.approx(1.003, abs=0.0005)
    assert float(res["a"]) == pytest.approx(0.376, abs=0.0005)
    # small angles: the exact intersection is within about a twentieth of a degree
    exact = _exact_alpha_deg(foil, g["local_tsr"], g["solidity"], 0.0)
    assert abs(exact - float(res["alpha_deg"])) < 0.1
    # the values with tip loss quoted in the exercise
    assert g["alpha_simplified"] == pytest.approx(6.70, abs=0.005)
    assert g["a_simplified"] == pytest.approx(0.381, abs=0.0005)


def test_ex_3_11_2_section_pitch(wf1):
    foil, g = wf1
    res = wecode.hawt.simplified_element(foil, g["local_tsr"], g["solidity"], 2.0, blades=3,
                                         r_over_R=0.75)
    alpha, phi, a = float(res["alpha_deg"]), float(res["phi_deg"]), float(res["a"])
    assert alpha == pytest.approx(5.52, abs=0.005)
    assert phi == pytest.approx(7.52, abs=0.005)
    assert a == pytest.approx(0.303, abs=0.0005)
    assert phi == pytest.approx(alpha + 2.0)
    # the answer to "by how much": less than the 2 degrees of extra pitch
    assert 0 < g["alpha_simplified"] - alpha < 2.0


def test_ex_3_11_3_difference_grows(wf1):
    foil, _ = wf1
    design = wecode.hawt.design_rotor(7.0, 3, 5.0, foil, n_elements=10, hub_radius=0.5)
    got = []
    for tsr in (7.0, 6.0, 5.0):
        m1 = design.rotor.solve(tsr, design.pitch_deg, method="method1")
        sm = design.rotor.solve(tsr, design.pitch_deg, method="simplified")
        ok = m1.element_method == 1
        got.append((m1.alpha_deg[ok].max(), np.abs(sm.alpha_deg - m1.alpha_deg)[ok].max()))
    (a7, d7), (a6, d6), (a5, d5) = got
    assert (round(d7, 2), round(d6, 2), round(d5, 2)) == (0.05, 0.12, 0.32)
    assert a5 == pytest.approx(12.5, abs=0.05)
    assert 6 < d5 / d7 < 8          # "multiplies the error by about seven"
    # and at lambda = 4 the lift line is far past any real stall (the page's warning)
    m1 = design.rotor.solve(4.0, design.pitch_deg, method="method1")
    amax = m1.alpha_deg[m1.element_method == 1].max()
    assert amax == pytest.approx(17.7, abs=0.05)
    assert float(foil.cl(amax)) == pytest.approx(2.0, abs=0.05)


# --- Section 3.10 ---------------------------------------------------------------------------

@pytest.fixture(scope="module")
def s809():
    return wecode.hawt.s809_airfoil()


def _design(foil, tsr, blades, **kw):
    return wecode.hawt.design_rotor(tsr, blades, 5.0, foil, n_elements=20, hub_radius=0.5, **kw)


def test_ex_3_10_1_design_tip_speed_ratio(s809):
    got = {}
    for tsr in (7.0, 6.0):
        d = _design(s809, tsr, 3)
        got[tsr] = (d.rotor.solve(tsr, d.pitch_deg).cp,
                    d.rotor.solve(tsr, d.pitch_deg, tip_loss=False).cp)
    assert round(got[7.0][0], 3) == round(got[6.0][0], 3) == 0.460
    assert (round(got[7.0][1], 3), round(got[6.0][1], 3)) == (0.502, 0.509)
    ideal = wecode.hawt.ideal_max_power_coefficient(np.array([7.0, 6.0]))
    assert ideal[0] - ideal[1] == pytest.approx(0.004, abs=0.0005)


def test_ex_3_10_2_two_blades(s809):
    d3, d2 = _design(s809, 7.0, 3), _design(s809, 7.0, 2)
    ratio = d2.blade.chord / d3.blade.chord
    np.testing.assert_allclose(ratio, 1.5, rtol=1e-12)      # (3.112): c proportional to 1/B
    cp = [d.rotor.solve(7.0, d.pitch_deg).cp for d in (d3, d2)]
    cp0 = [d.rotor.solve(7.0, d.pitch_deg, tip_loss=False).cp for d in (d3, d2)]
    assert (round(cp[0], 3), round(cp[1], 3)) == (0.460, 0.440)
    assert cp0[0] == pytest.approx(cp0[1], abs=1e-9)         # same solidity, same answer
    assert round(cp0[0], 3) == 0.502


def test_ex_3_10_3_linearisation_span(s809):
    tsr = np.linspace(2.0, 14.0, 241)
    out = []
    for span in ((2.5, 4.5), (1.5, 4.5)):
        b = _design(s809, 7.0, 3, linearize=True, span=span)
        cp = b.rotor.cp(tsr, b.pitch_deg)
        out.append((cp.max(), tsr[cp.argmax()], b.linear.a1))
    assert (round(out[0][0], 3), round(out[1][0], 3)) == (0.409, 0.438)
    assert out[0][1] == pytest.approx(7.55) and out[1][1] == pytest.approx(7.55)
    assert (round(out[0][2], 3), round(out[1][2], 3)) == (-0.080, -0.119)


# --- Section 3.12 ---------------------------------------------------------------------------

def _wilson_by_hand(tsr, blades, lift_to_drag):
    """(3.145) typed from the textbook, independently of the package."""
    first = 16 / 27 * tsr / (tsr + (1.32 + ((tsr - 8) / 20) ** 2) / blades ** (2 / 3))
    return first - 0.57 * tsr ** 2 / (lift_to_drag * (tsr + 1 / (2 * blades)))


def test_ex_3_12_1_two_or_three_blades():
    cp2 = wecode.hawt.wilson_max_power_coefficient(10.0, 2, 85)
    cp3 = wecode.hawt.wilson_max_power_coefficient(7.0, 3, 85)
    assert cp2 == pytest.approx(_wilson_by_hand(10.0, 2, 85), rel=1e-12)
    assert cp3 == pytest.approx(_wilson_by_hand(7.0, 3, 85), rel=1e-12)
    assert (round(cp2, 3), round(cp3, 3)) == (0.481, 0.497)
    assert round(100 * (cp3 - cp2) / cp2, 1) == 3.3


def test_ex_3_12_2_drag_moves_the_optimum():
    tsr = np.linspace(4.0, 20.0, 1601)
    best = {}
    for ld in (100, 50):
        cp = wecode.hawt.wilson_max_power_coefficient(tsr, 3, ld)
        best[ld] = (tsr[cp.argmax()], cp.max())
    assert best[100][0] == pytest.approx(7.54) and best[50][0] == pytest.approx(5.30)
    assert (round(best[100][1], 3), round(best[50][1], 3)) == (0.505, 0.470)
    # independent: the stationary point of the hand-typed fit
    from scipy.optimize import minimize_scalar
    opt = minimize_scalar(lambda x: -_wilson_by_hand(x, 3, 50), bounds=(4, 20),
                          method="bounded")
    assert opt.x == pytest.approx(5.3, abs=0.01)


def test_ex_3_12_3_lift_to_drag_to_match():
    cp3 = wecode.hawt.wilson_max_power_coefficient(7.0, 3, 85)
    needed = brentq(lambda ld: wecode.hawt.wilson_max_power_coefficient(10.0, 2, ld) - cp3,
                    25, 1e6)
    assert round(needed) == 113
    assert _wilson_by_hand(10.0, 2, needed) == pytest.approx(cp3, abs=1e-10)


# --- Section 3.13 ---------------------------------------------------------------------------

@pytest.fixture(scope="module")
def phase_vi():
    return wecode.hawt.nrel_phase_vi()


def test_ex_3_13_1_tip_loss_at_7_ms(phase_vi):
    q = phase_vi.torque(7.0, 71.9, air_density=1.246)
    q0 = phase_vi.torque(7.0, 71.9, air_density=1.246, tip_loss=False)
    assert (round(q), round(q0)) == (830, 943)
    assert round(100 * (q0 / q - 1), 1) == 13.6
    measured = wecode.hawt.nrel_phase_vi_measured()
    at7 = measured.loc[measured["wind_speed_ms"] == 7.0, "torque_Nm"]
    assert 1.03 < q / at7.max() and q / at7.min() < 1.06        # "4-5 % above"
    assert 1.17 < q0 / at7.max() and q0 / at7.min() < 1.20       # "almost 20 % above"


def test_ex_3_13_2_torque_proportional_to_density(phase_vi):
    q = phase_vi.torque(7.0, 71.9, air_density=1.246)
    q_std = phase_vi.torque(7.0, 71.9, air_density=1.225)
    assert q_std / q == pytest.approx(1.225 / 1.246, rel=1e-10)
    assert round(q_std / q, 4) == 0.9831


def test_ex_3_13_3_stalled_fraction(phase_vi):
    blade = wecode.hawt.nrel_phase_vi_blade()
    on_s809 = (blade["polar_csv"] != "cylinder_root.csv").to_numpy()
    omega = 71.9 * np.pi / 30.0
    fractions, largest = [], []
    for u in (7.0, 10.0, 15.0):
        alpha = np.asarray(phase_vi.solve(omega * phase_vi.radius / u).alpha_deg)[on_s809]
        fractions.append(round(100 * (alpha > 15).mean()))
        largest.append(alpha.max())
    assert fractions == [0, 42, 95]
    assert largest[0] < 8.5


# --- Section 3.14 ---------------------------------------------------------------------------

def test_ex_3_14_1_angle_of_attack_swing():
    from wecode import vawt
    phi = np.linspace(0.0, 2 * np.pi, 3601)
    got = []
    for lam in (3.0, 5.0):
        exact = np.degrees(vawt.angle_of_attack(phi, lam, 0.2)).max()
        approx = np.degrees(vawt.angle_of_attack_high_tsr(phi, lam, 0.2)).max()
        # independent: the maximum of atan(0.8 cos(phi) / (lam + 0.8 sin(phi)))
        closed = np.degrees(np.arctan(0.8 / np.sqrt(lam ** 2 - 0.8 ** 2)))
        assert exact == pytest.approx(closed, abs=1e-3)
        assert approx == pytest.approx(np.degrees(0.8 / lam), abs=1e-3)
        got.append((round(exact, 1), round(approx, 1)))
    assert got == [(15.5, 15.3), (9.2, 9.2)]


def test_ex_3_14_2_drag_lowers_the_optimum():
    from wecode import vawt
    o1 = vawt.closed_form_optimum(0.15, 2 * np.pi, 0.01)
    o2 = vawt.closed_form_optimum(0.15, 2 * np.pi, 0.02)
    assert (round(o1.tsr, 2), round(o2.tsr, 2)) == (4.31, 3.73)
    assert (round(o1.cp, 3), round(o2.cp, 3)) == (0.505, 0.457)
    assert (round(o1.a, 3), round(o2.a, 3)) == (0.254, 0.220)
    # independent: maximise (3.173) with a = sigma C_l,alpha lambda / 16 numerically
    from scipy.optimize import minimize_scalar
    k = 0.15 * 2 * np.pi / 16
    cp = lambda lam: -(4 * k * lam * (1 - k * lam) ** 2 - 0.5 * 0.15 * 0.02 * lam ** 3)
    opt = minimize_scalar(cp, bounds=(1, 8), method="bounded")
    assert opt.x == pytest.approx(o2.tsr, abs=1e-4)


def test_ex_3_14_3_solidity():
    from wecode import vawt
    tsr = np.linspace(2.0, 12.0, 501)
    foil = vawt.SymmetricLinearAirfoil(2 * np.pi, 0.01)
    out = []
    for sigma in (0.1, 0.2):
        opt = vawt.closed_form_optimum(sigma, 2 * np.pi, 0.01)
        sst = vawt.single_streamtube(tsr, sigma, foil, errors="flag")
        cp = np.where(sst.converged, sst.cp, -np.inf)
        out.append((opt.tsr, opt.cp, tsr[cp.argmax()], cp.max()))
        assert abs(opt.cp - cp.max()) < 0.001 and abs(opt.tsr - tsr[cp.argmax()]) < 0.03
    assert (round(out[0][0], 1), round(out[1][0], 1)) == (5.4, 3.5)
    assert (round(out[0][1], 3), round(out[1][1], 3)) == (0.448, 0.535)


# --- The pages themselves -------------------------------------------------------------------

import pathlib  # noqa: E402
import re  # noqa: E402

CH3_PAGES = sorted((pathlib.Path(__file__).resolve().parents[1] / "book").glob(
    "[hv]awt/3_1*.md"))


@pytest.mark.parametrize("page", CH3_PAGES, ids=[p.name for p in CH3_PAGES])
def test_page_has_three_exercises_with_executed_solutions(page):
    text = page.read_text("utf-8")
    exercises = re.findall(r"^```\{wecode-exercise\} (\S+)$", text, re.M)
    assert len(exercises) >= 3, f"{page.name}: {len(exercises)} exercises"
    for label in exercises:
        m = re.search(r"```\{solution-start\} " + re.escape(label) + r"\n(.*?)```\{solution-end\}",
                      text, re.S)
        assert m, f"{label}: no gated solution"
        assert ":class: dropdown" in m.group(1), f"{label}: solution not hidden"
        assert "```{code-cell}" in m.group(1), f"{label}: solution without executed code"
    assert "## References" in text and "{footbibliography}" in text
    # the links to its notebook, student edition first (tests/test_course_pages.py)
    assert re.search(r"^```\{course-notebook\} \w+$", text, re.M)
