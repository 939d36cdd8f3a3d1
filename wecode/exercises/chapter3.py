"""The exercises of Sections 3.10-3.14, computed by wecode (the book's numbers or seeded ones).

Every ``solve`` calls the topic modules (``wecode.hawt``, ``wecode.vawt``) with the exercise's
parameters; nothing here is a stored result.  The book's pages state the same numbers, which
``tests/test_exercises_ch3.py`` checks independently.
"""
from __future__ import annotations

import functools

import numpy as np

from ..constants import AIR_DENSITY
from ._core import Exercise, Part, Slip, _choice, _design, _design_cp

V = "vector"


RISE_FALL = dict(rises="rise", up="rise", higher="rise", increases="rise", falls="fall",
                 down="fall", lower="fall", decreases="fall", drops="fall")


# --------------------------------------------------------------------------- 3.10
def _solve_3_10_1(p):
    cp, cp0 = _design_cp(p["tsr"], 3), _design_cp(p["tsr"], 3, False)
    worse = "yes" if cp < _design_cp(7.0, 3) - 0.005 else "no"
    return dict(cp=cp, cp_no_tip_loss=cp0, worse=worse)


def _solve_3_10_2(p):
    d3, dn = _design(p["tsr"], 3), _design(p["tsr"], p["blades"])
    ratio = dn.blade.chord / d3.blade.chord
    return dict(chord_ratio=float(ratio.mean()), cp_new=_design_cp(p["tsr"], p["blades"]),
                cp_three=_design_cp(p["tsr"], 3),
                cp_no_tip_loss=_design_cp(p["tsr"], p["blades"], False))


def _solve_3_10_3(p):
    tsr = np.linspace(2.0, 14.0, 241)
    b = _design(7.0, 3, (p["r_start"], 4.5))
    cp = b.rotor.cp(tsr, b.pitch_deg, formula="3.134")
    return dict(cp_max=float(cp.max()), tsr_at_max=float(tsr[cp.argmax()]),
                chord_slope=float(b.linear.a1))


# --------------------------------------------------------------------------- 3.11
@functools.lru_cache(maxsize=None)
def _wf1():
    """The WF-1 element of Figure 3.32: the NACA 4415 fit, its lambda_r and sigma'.

    The element of ``wecode.hawt.figures.WF1_ELEMENT`` (r/R = 0.75 of a three-bladed 5 m
    rotor designed for lambda = 7), built here without importing the figures (matplotlib).
    """
    from .. import hawt
    foil = hawt.naca4415_wf1_airfoil()
    r = 0.75 * 5.0
    lr = float(hawt.local_speed_ratio(7.0, r, 5.0))
    chord = float(hawt.optimum_chord(r, hawt.optimum_relative_wind_angle(lr), 3,
                                     foil.design_point().cl))
    return foil, lr, 3 * chord / (2 * np.pi * r)


def _simplified(pitch_deg, tip_loss=True):
    from .. import hawt
    foil, lr, sigma = _wf1()
    res = hawt.simplified_element(foil, lr, sigma, pitch_deg, blades=3, r_over_R=0.75,
                                  tip_loss=tip_loss)
    return {k: float(np.asarray(res[k])) for k in ("alpha_deg", "phi_deg", "cl", "a")}


def _solve_3_11_1(p):
    res = _simplified(p["pitch_deg"], tip_loss=False)
    return dict(alpha_deg=res["alpha_deg"], cl=res["cl"], a=res["a"])


def _solve_3_11_2(p):
    base, res = _simplified(0.0), _simplified(p["pitch_deg"])
    drop = base["alpha_deg"] - res["alpha_deg"]
    return dict(falls_by="less" if drop < p["pitch_deg"] else "more",
                alpha_deg=res["alpha_deg"], phi_deg=res["phi_deg"], a=res["a"])


@functools.lru_cache(maxsize=None)
def _wf1_rotor():
    from .. import hawt
    foil = _wf1()[0]
    return hawt.design_rotor(7.0, 3, 5.0, foil, n_elements=10, hub_radius=0.5)


def _solve_3_11_3(p):
    design = _wf1_rotor()
    diffs, largest = [], []
    for tsr in p["tsr"]:
        m1 = design.rotor.solve(tsr, design.pitch_deg, method="method1")
        sm = design.rotor.solve(tsr, design.pitch_deg, method="simplified")
        ok = m1.element_method == 1
        diffs.append(np.abs(sm.alpha_deg - m1.alpha_deg)[ok].max())
        largest.append(m1.alpha_deg[ok].max())
    return dict(largest_difference_deg=np.array(diffs), largest_alpha_deg=np.array(largest))


# --------------------------------------------------------------------------- 3.12
def _wilson(tsr, blades, ld):
    from .. import hawt
    return hawt.wilson_max_power_coefficient(tsr, blades, ld)


def _wilson_dropped(tsr, blades, ld):
    """(3.145) with the 1/(2B) of its drag term dropped: the slip a student may make."""
    tsr = np.asarray(tsr, float)
    return _wilson(tsr, blades, ld) + 0.57 * tsr**2 / (ld * (tsr + 1 / (2 * blades))) \
        - 0.57 * tsr / ld


DROPPED_HALF_B = ("you dropped the 1/(2B) of the drag term of (3.145): it is 0.57 lambda^2 / "
                  "((C_l/C_d)(lambda + 1/(2B)))")


def _dropped_3_12_1(p, right):
    cp2 = float(_wilson_dropped(p["tsr_two"], 2, p["lift_to_drag"]))
    cp3 = float(_wilson_dropped(p["tsr_three"], 3, p["lift_to_drag"]))
    lo, hi = sorted((cp2, cp3))
    return dict(cp_two=cp2, cp_three=cp3, percent=100 * (hi - lo) / lo)


def _dropped_3_12_2(p, right):
    tsr = np.linspace(4.0, 20.0, 1601)
    cps = [_wilson_dropped(tsr, p["blades"], ld) for ld in (p["lift_to_drag"],
                                                           p["lift_to_drag"] / 2)]
    return dict(best_tsr=np.array([tsr[c.argmax()] for c in cps]),
                cp_max=np.array([c.max() for c in cps]))


def _dropped_3_12_3(p, right):
    from scipy.optimize import brentq
    cp3 = _wilson_dropped(p["tsr_three"], 3, p["lift_to_drag"])
    return dict(lift_to_drag=float(brentq(lambda ld: _wilson_dropped(p["tsr_two"], 2, ld) - cp3,
                                          25.0, 1e7)))


def _solve_3_12_1(p):
    cp2 = float(_wilson(p["tsr_two"], 2, p["lift_to_drag"]))
    cp3 = float(_wilson(p["tsr_three"], 3, p["lift_to_drag"]))
    lo, hi = sorted((cp2, cp3))
    return dict(cp_two=cp2, cp_three=cp3, better="three" if cp3 > cp2 else "two",
                percent=100 * (hi - lo) / lo)


def _slips_3_12_1(p, right):
    lo, hi = sorted((right["cp_two"], right["cp_three"]))
    return dict(percent=100 * (hi - lo) / hi)


def _solve_3_12_2(p):
    tsr = np.linspace(4.0, 20.0, 1601)
    best, cps = [], []
    for ld in (p["lift_to_drag"], p["lift_to_drag"] / 2):
        cp = _wilson(tsr, p["blades"], ld)
        best.append(tsr[cp.argmax()])
        cps.append(cp.max())
    return dict(direction="fall" if best[1] < best[0] else "rise", best_tsr=np.array(best),
                cp_max=np.array(cps))


def _solve_3_12_3(p):
    from scipy.optimize import brentq
    cp3 = _wilson(p["tsr_three"], 3, p["lift_to_drag"])
    needed = brentq(lambda ld: _wilson(p["tsr_two"], 2, ld) - cp3, 25.0, 1e7)
    return dict(lift_to_drag=float(needed))


def _vary_3_12_1(rng):
    return dict(tsr_two=round(float(rng.uniform(8.5, 12.0)), 1),
                tsr_three=round(float(rng.uniform(6.0, 8.0)), 1),
                lift_to_drag=int(rng.integers(60, 121)))


# --------------------------------------------------------------------------- 3.13
@functools.lru_cache(maxsize=None)
def _phase_vi():
    from .. import hawt
    return hawt.nrel_phase_vi()


def _solve_3_13_1(p):
    rotor = _phase_vi()
    q = rotor.torque(7.0, 71.9, air_density=p["air_density"])
    q0 = rotor.torque(7.0, 71.9, air_density=p["air_density"], tip_loss=False)
    from .. import hawt
    measured = hawt.nrel_phase_vi_measured()
    at7 = measured.loc[measured["wind_speed_ms"] == 7.0, "torque_Nm"].mean()
    closer = "with" if abs(q - at7) < abs(q0 - at7) else "without"
    return dict(torque=float(q), torque_no_tip_loss=float(q0),
                percent=float(100 * (q0 / q - 1)), closer=closer)


def _solve_3_13_2(p):
    rotor = _phase_vi()
    q = rotor.torque(7.0, 71.9, air_density=p["air_density"])
    q_new = rotor.torque(7.0, 71.9, air_density=p["new_density"])
    return dict(ratio=float(q_new / q))


def _solve_3_13_3(p):
    from .. import hawt
    rotor = _phase_vi()
    blade = hawt.nrel_phase_vi_blade()
    on_s809 = (blade["polar_csv"] != "cylinder_root.csv").to_numpy()
    omega = 71.9 * np.pi / 30.0
    out = []
    for u in p["wind_speeds"]:
        alpha = np.asarray(rotor.solve(omega * rotor.radius / u).alpha_deg)[on_s809]
        out.append(100 * (alpha > 15).mean())
    return dict(percent_stalled=np.array(out))


# --------------------------------------------------------------------------- 3.14
def _solve_3_14_1(p):
    from .. import vawt
    phi = np.linspace(0.0, 2 * np.pi, 3601)
    exact = [np.degrees(vawt.angle_of_attack(phi, lam, p["a"])).max() for lam in p["tsr"]]
    approx = [np.degrees(vawt.angle_of_attack_high_tsr(phi, lam, p["a"])).max()
              for lam in p["tsr"]]
    return dict(alpha_exact_deg=np.array(exact), alpha_estimate_deg=np.array(approx))


def _solve_3_14_2(p):
    from .. import vawt
    opts = [vawt.closed_form_optimum(p["solidity"], 2 * np.pi, cd)
            for cd in (p["cd0"], 2 * p["cd0"])]
    return dict(direction="fall" if opts[1].tsr < opts[0].tsr else "rise",
                tsr_opt=np.array([o.tsr for o in opts]), a=np.array([o.a for o in opts]),
                cp_max=np.array([o.cp for o in opts]))


def _solve_3_14_3(p):
    from .. import vawt
    tsr = np.linspace(2.0, 12.0, 201)
    foil = vawt.SymmetricLinearAirfoil(2 * np.pi, 0.01)
    closed_tsr, closed_cp, best = [], [], []
    for sigma in (p["solidity"], 2 * p["solidity"]):
        opt = vawt.closed_form_optimum(sigma, 2 * np.pi, 0.01)
        sst = vawt.single_streamtube(tsr, sigma, foil, errors="flag")
        closed_tsr.append(opt.tsr)
        closed_cp.append(opt.cp)
        best.append(np.where(sst.converged, sst.cp, -np.inf).max())
    holds = "yes" if np.all(np.abs(np.array(closed_cp) - best) < 0.005) else "no"
    return dict(tsr_opt=np.array(closed_tsr), cp_max=np.array(closed_cp),
                cp_numerical=np.array(best), holds=holds)


YES_NO = dict(y="yes", true="yes", n="no", false="no")

EXERCISES = [
    Exercise(
        "ex-3-10-1", "3.10", "design", "A lower design tip speed ratio",
        r"**Change a design parameter.** Design the rotor of Section 3.10 (three blades, $R = 5$ "
        r"m, S809, 20 elements, hub 0.5 m) for $\lambda = {tsr}$ instead of 7. Compute its power "
        r"coefficient at its design point, with and without tip loss, and compare with the "
        r"$\lambda = 7$ design. Is the new design worse, by more than 0.005 in $C_P$? (The ideal "
        r"rotor with wake rotation would suggest that a lower $\lambda$ is.)",
        (Part("cp", "C_P at the design point, with tip loss [-]", atol=0.002, rtol=0),
         Part("cp_no_tip_loss", "C_P at the design point, without tip loss [-]", atol=0.002,
              rtol=0),
         _choice("worse", "worse than the lambda = 7 design?", "yes", "no", **YES_NO)),
        dict(tsr=6.0), _solve_3_10_1,
        vary=lambda rng: dict(tsr=float(rng.choice([5.0, 5.5, 6.0, 6.5, 8.0, 8.5, 9.0]))),
        rubric="Drag costs a fraction of the power that grows with the local speed ratio "
               "(about (C_d/C_l) lambda_r), wake rotation one that falls with it: between 6 and "
               "7 the two balance. Full marks for naming both losses and their trends."),
    Exercise(
        "ex-3-10-2", "3.10", "analyse", "Two blades instead of three",
        r"**Predict, then check.** Design the $\lambda = {tsr}$ rotor with **{blades}** blades "
        r"instead of three. Predict first: by what factor does the chord change, and does the "
        r"power coefficient at the design point change without tip loss? With tip loss? Then "
        r"compute the chord ratio $c(B = {blades})/c(B = 3)$, the power coefficients with tip "
        r"loss of the new rotor and of the three-bladed one, and the new rotor's without tip "
        r"loss.",
        (Part("chord_ratio", "c(B)/c(B = 3) [-]", rtol=0.002),
         Part("cp_new", "C_P of the new rotor, with tip loss [-]", atol=0.002, rtol=0),
         Part("cp_three", "C_P of the three-bladed rotor, with tip loss [-]", atol=0.002,
              rtol=0),
         Part("cp_no_tip_loss", "C_P of the new rotor without tip loss [-]", atol=0.002,
              rtol=0)),
        dict(tsr=7.0, blades=2), _solve_3_10_2,
        vary=lambda rng: dict(tsr=float(rng.choice([6.0, 7.0, 8.0])),
                              blades=int(rng.choice([2, 4]))),
        slips=(Slip("the ratio is upside down: by (3.112) the chord is proportional to 1/B",
                    lambda p, r: dict(chord_ratio=1 / r["chord_ratio"])),),
        rubric="Chord proportional to 1/B (3.112) keeps the solidity; without tip loss only the "
               "solidity enters, so C_P is the same; F depends on B."),
    Exercise(
        "ex-3-10-3", "3.10", "design", "Where to fit the linear blade",
        r"**Change a design parameter.** Step 7 of Section 3.10 fitted the straight blade over $r "
        r"= 2.5$ to 4.5 m. Fit it over $r = {r_start}$ to 4.5 m instead. Find the maximum power "
        r"coefficient of the new blade over $2 \le \lambda \le 14$ (241 points), the tip speed "
        r"ratio where it occurs, and the chord slope $a_1$ of the fit. Why does it change?",
        (Part("cp_max", "largest C_P over 2 <= lambda <= 14 [-]", atol=0.002, rtol=0),
         Part("tsr_at_max", "lambda of the largest C_P [-]", atol=0.11, rtol=0),
         Part("chord_slope", "chord slope a1 of (3.115) [-]", atol=0.002, rtol=0)),
        dict(r_start=1.5), _solve_3_10_3,
        vary=lambda rng: dict(r_start=float(rng.choice([1.0, 1.5, 2.0, 3.0]))),
        rubric="A fit further inboard follows the optimum blade where it is widest: steeper "
               "chord line, more twist, closer to the optimum inboard; the price is material."),
    Exercise(
        "ex-3-11-1", "3.11", "apply", "The simplified method without tip loss",
        r"**Compute.** Solve the WF-1 element of Figure 3.32 (section pitch {pitch_deg}°) by the "
        r"simplified method *without* tip loss ($F = 1$, no iteration at all). Give $\alpha$, "
        r"$C_l$ and the axial induction factor $a$, and compare with the values with tip loss "
        r"at 0° ($\alpha = 6.70°$, $a = 0.38$).",
        (Part("alpha_deg", "angle of attack [deg]", atol=0.02, rtol=0),
         Part("cl", "lift coefficient [-]", atol=0.003, rtol=0),
         Part("a", "axial induction factor [-]", atol=0.002, rtol=0)),
        dict(pitch_deg=0.0), _solve_3_11_1,
        vary=lambda rng: dict(pitch_deg=round(float(rng.uniform(-1.0, 1.5)), 1)),
        slips=(Slip("this is the value with tip loss: set F = 1 (no iteration)",
                    lambda p, r: {k: v for k, v in _simplified(p["pitch_deg"]).items()}),
               Slip("you took the other root of (3.139): the right-hand intersection is the "
                    "one with a < 1/2", lambda p, r: _left_root(p["pitch_deg"]))),
        rubric="F = 1 needs slightly more lift for the same momentum balance: alpha up, a down."),
    Exercise(
        "ex-3-11-2", "3.11", "analyse", "More section pitch",
        r"**Predict, then check.** Pitch the WF-1 element further towards feather (leading edge "
        r"into the wind): set the section pitch to $\theta_p = {pitch_deg}°$ (tip loss included). "
        r"Before computing: does the angle of attack fall by {pitch_deg}°, by more, or by less? "
        r"Then compute $\alpha$, $\varphi$ and $a$.",
        (_choice("falls_by", "by 'more' or 'less' than theta_p?", "more", "less", "exactly"),
         Part("alpha_deg", "angle of attack [deg]", atol=0.02, rtol=0),
         Part("phi_deg", "angle of the relative wind [deg]", atol=0.02, rtol=0),
         Part("a", "axial induction factor [-]", atol=0.002, rtol=0)),
        dict(pitch_deg=2.0), _solve_3_11_2,
        vary=lambda rng: dict(pitch_deg=round(float(rng.uniform(1.0, 3.0)), 1)),
        slips=(Slip("alpha does not simply fall by theta_p: solve the element again",
                    lambda p, r: dict(alpha_deg=_simplified(0.0)["alpha_deg"] - p["pitch_deg"])),
               Slip("phi = alpha + theta_p: you gave alpha, or forgot theta_p",
                    lambda p, r: dict(phi_deg=r["alpha_deg"]))),
        rubric="Less lift, less induction, faster flow through the element: phi grows and takes "
               "back part of the pitch."),
    Exercise(
        "ex-3-11-3", "3.11", "analyse", "Where the simplified method drifts",
        r"**Explain a trend.** For the ten-element WF-1 rotor of Section 3.11, compute the "
        r"largest difference in $\alpha$ between the simplified method and Method 1 (on the "
        r"elements that Method 1 solves) at $\lambda$ = {tsr:and}, together with the largest "
        r"angle of attack of Method 1. Why does the difference grow as $\lambda$ falls, and at "
        r"which $\lambda$ does the comparison stop meaning anything for the real rotor?",
        (Part("largest_difference_deg", "three differences [deg]", V, atol=0.01, rtol=0),
         Part("largest_alpha_deg", "three largest angles of attack [deg]", V, atol=0.05,
              rtol=0)),
        dict(tsr=(7.0, 6.0, 5.0)), _solve_3_11_3,
        rubric="The neglected terms are of order alpha^2: the error grows faster than alpha. "
               "Near lambda = 4 (alpha about 18 deg) neither method describes the real rotor."),
    Exercise(
        "ex-3-12-1", "3.12", "apply", "Two or three blades",
        r"**Compute.** A designer can choose between a two-bladed rotor at $\lambda = {tsr_two}$ "
        r"and a three-bladed rotor at $\lambda = {tsr_three}$, both with an airfoil of $C_l/C_d = "
        r"{lift_to_drag}$ (the LS(1) at $4°$). Give both maximum achievable power coefficients "
        r"(3.145). Which is higher, and by how many per cent (relative to the lower one)?",
        (Part("cp_two", "C_P,max of the two-bladed rotor [-]", atol=0.001, rtol=0),
         Part("cp_three", "C_P,max of the three-bladed rotor [-]", atol=0.001, rtol=0),
         _choice("better", "'two' or 'three'", "two", "three", **{"2": "two", "3": "three"}),
         Part("percent", "difference relative to the lower one [%]", atol=0.1, rtol=0)),
        dict(tsr_two=10.0, tsr_three=7.0, lift_to_drag=85), _solve_3_12_1, vary=_vary_3_12_1,
        slips=(Slip("per cent of which? take the difference relative to the lower C_P",
                    _slips_3_12_1),
               Slip(DROPPED_HALF_B, _dropped_3_12_1)),
        rubric="The higher tip speed ratio recovers the extra tip loss of two blades but pays "
               "in drag, which grows with lambda."),
    Exercise(
        "ex-3-12-2", "3.12", "analyse", "Drag moves the optimum",
        r"**Predict, then check.** Halve the lift-to-drag ratio of a {blades}-bladed optimum "
        r"rotor from {lift_to_drag} to {lift_to_drag/2}. Predict first: does its best tip speed "
        r"ratio rise or fall? Then find the best $\lambda$ and $C_{P,\max}$ for both on $4 \le "
        r"\lambda \le 20$ (1601 points), the original first.",
        (_choice("direction", "'rise' or 'fall'", "rise", "fall", **RISE_FALL),
         Part("best_tsr", "best lambda, both [-]", V, atol=0.02, rtol=0),
         Part("cp_max", "C_P,max, both [-]", V, atol=0.001, rtol=0)),
        dict(blades=3, lift_to_drag=100), _solve_3_12_2,
        slips=(Slip(DROPPED_HALF_B, _dropped_3_12_2),),
        vary=lambda rng: dict(blades=int(rng.choice([2, 3])),
                              lift_to_drag=int(rng.choice([60, 80, 100, 120, 150]))),
        rubric="The drag term of (3.145) grows about as lambda, the tip-loss term approaches one "
               "slowly: more drag moves the balance to a lower lambda."),
    Exercise(
        "ex-3-12-3", "3.12", "design", "A better airfoil for two blades",
        r"**Change a design parameter.** How large must the lift-to-drag ratio of the two-bladed "
        r"rotor of Exercise 3.12-1 ($\lambda = {tsr_two}$) be for it to match the three-bladed "
        r"one at $\lambda = {tsr_three}$ with $C_l/C_d = {lift_to_drag}$?",
        (Part("lift_to_drag", "C_l/C_d needed [-]", rtol=0.01),),
        dict(tsr_two=10.0, tsr_three=7.0, lift_to_drag=85), _solve_3_12_3,
        vary=_vary_3_12_1, params_from="ex-3-12-1",
        slips=(Slip(DROPPED_HALF_B, _dropped_3_12_3),),
        rubric="A third better airfoil closes the gap: the choice of B is made on loads, noise, "
               "appearance."),
    Exercise(
        "ex-3-13-1", "3.13", "apply", "Tip loss at 7 m/s",
        r"**Compute.** With the standard model (`wecode.hawt.nrel_phase_vi()`, FAST's "
        r"element-wise tables), compute the low-speed shaft torque at 7 m/s, 71.9 rpm and $\rho = "
        r"{air_density}$ kg/m³ with and without tip loss. By how many per cent does leaving tip "
        r"loss out raise it, and which is closer to the measured 790–801 N·m, with or without tip "
        r"loss?",
        (Part("torque", "torque with tip loss [N m]", rtol=0.005),
         Part("torque_no_tip_loss", "torque without tip loss [N m]", rtol=0.005),
         Part("percent", "(without / with - 1) [%]", atol=0.2, rtol=0),
         _choice("closer", "'with' or 'without'", "with", "without")),
        dict(air_density=1.246), _solve_3_13_1,
        vary=lambda rng: dict(air_density=round(float(rng.uniform(1.20, 1.25)), 3)),
        rubric="One modelling option moves the prediction by more than the accuracy wanted."),
    Exercise(
        "ex-3-13-2", "3.13", "analyse", "Air density",
        r"**Predict, then check.** Repeat the 7 m/s prediction (71.9 rpm, with tip loss) with the "
        r"standard air density $\rho = {new_density}$ kg/m³ instead of {air_density} kg/m³. "
        r"Predict the ratio of the new torque to the old before computing it. Why is it so "
        r"simple?",
        (Part("ratio", "torque(new) / torque(old) [-]", rtol=2e-4),),
        dict(air_density=1.246, new_density=AIR_DENSITY), _solve_3_13_2,
        vary=lambda rng: dict(air_density=round(float(rng.uniform(1.20, 1.26)), 3),
                              new_density=AIR_DENSITY),
        slips=(Slip("the ratio is upside down", lambda p, r: dict(ratio=1 / r["ratio"])),),
        rubric="At fixed wind and rotor speed lambda is fixed and nothing else depends on rho."),
    Exercise(
        "ex-3-13-3", "3.13", "analyse", "How much of the blade is stalled",
        r"**Explain a trend.** For the standard model at 71.9 rpm, compute the angle of attack of "
        r"every S809 element at {wind_speeds:and} m/s and the per cent of them beyond the 2-D "
        r"stall angle of about 15°. Use it to explain the shape of the measured torque curve of "
        r"Figure 3.35 and why the 2-D tables fail above 10 m/s.",
        (Part("percent_stalled", "per cent at each wind speed [%]", V, atol=1.5, rtol=0),),
        dict(wind_speeds=(7.0, 10.0, 15.0)), _solve_3_13_3,
        rubric="No stall at 7 m/s; inboard stall from 10 m/s; past it the 2-D tables set the "
               "torque (lift stops, drag rises), while the real blade keeps lift (stall delay)."),
    Exercise(
        "ex-3-14-1", "3.14", "apply", "The swing of the angle of attack",
        r"**Compute.** For $a = {a}$, find the largest angle of attack over a revolution at "
        r"$\lambda$ = {tsr:and}, in degrees, from the exact relation (3.149), and compare it with "
        r"the high-$\lambda$ estimate $(1-a)/\lambda$ of (3.150). Which airfoils would stall?",
        (Part("alpha_exact_deg", "largest alpha by (3.149), both lambda [deg]", V, atol=0.05,
              rtol=0),
         Part("alpha_estimate_deg", "largest alpha by (3.150), both lambda [deg]", V,
              atol=0.05, rtol=0)),
        dict(a=0.2, tsr=(3.0, 5.0)), _solve_3_14_1,
        vary=lambda rng: dict(a=round(float(rng.uniform(0.1, 0.3)), 2),
                              tsr=(float(rng.choice([2.5, 3.0, 3.5])),
                                   float(rng.choice([4.0, 5.0, 6.0])))),
        rubric="At low lambda the swing passes the stall of most airfoils; at higher lambda it "
               "stays in the attached range."),
    Exercise(
        "ex-3-14-2", "3.14", "analyse", "Drag lowers the optimum",
        r"**Predict, then check.** With the closed forms, $\sigma = {solidity}$ and $C_{l,\alpha} "
        r"= 2\pi$, double the profile drag from $C_{d,0} = {cd0}$ to {cd0/0.5}. Predict first: "
        r"does the optimum tip speed ratio rise or fall? Then compute $\lambda_{opt}$, $a$ and "
        r"$C_{P,\max}$ for both (the original first).",
        (_choice("direction", "'rise' or 'fall'", "rise", "fall", **RISE_FALL),
         Part("tsr_opt", "lambda_opt, both [-]", V, atol=0.01, rtol=0),
         Part("a", "induction factor at the optimum, both [-]", V, atol=0.002, rtol=0),
         Part("cp_max", "C_P,max, both [-]", V, atol=0.002, rtol=0)),
        dict(solidity=0.15, cd0=0.01), _solve_3_14_2,
        vary=lambda rng: dict(solidity=round(float(rng.uniform(0.1, 0.2)), 2),
                              cd0=round(float(rng.uniform(0.006, 0.012)), 3)),
        rubric="The drag loss grows as lambda^3, the actuator-disc part more slowly."),
    Exercise(
        "ex-3-14-3", "3.14", "design", "Doubling the solidity",
        r"**Change a design parameter.** Double the solidity from $\sigma = {solidity}$ to "
        r"{solidity/0.5} ($C_{l,\alpha} = 2\pi$, $C_{d,0} = 0.01$, no stall). Compute the "
        r"closed-form optimum ($\lambda_{opt}$, $C_{P,\max}$) and the best $C_P$ of the numerical "
        r"single stream tube on $2 \le \lambda \le 12$ for both. Does the closed form still hold "
        r"at the higher solidity (within 0.005 in $C_P$)?",
        (Part("tsr_opt", "closed-form lambda_opt, both [-]", V, atol=0.02, rtol=0),
         Part("cp_max", "closed-form C_P,max, both [-]", V, atol=0.002, rtol=0),
         Part("cp_numerical", "best numerical C_P, both [-]", V, atol=0.002, rtol=0),
         _choice("holds", "'yes' or 'no'", "yes", "no", **YES_NO)),
        dict(solidity=0.1), _solve_3_14_3,
        vary=lambda rng: dict(solidity=round(float(rng.uniform(0.06, 0.12)), 2)),
        rubric="The optimum loading is reached at lower lambda, where the drag loss is smaller."),
]


def _left_root(pitch_deg):
    """The parts the smaller root of (3.139) would give (F = 1)."""
    from .. import hawt
    foil, lr, sigma = _wf1()
    tp = np.radians(pitch_deg)
    d1, d2 = hawt.small_angle_d1(tp, lr), hawt.small_angle_d2(tp, lr)
    q = (hawt.simplified_q1(foil.cl0, d1, d2, tp, sigma),
         hawt.simplified_q2(foil.cl0, foil.cl_alpha_per_rad, d1, d2, tp, sigma),
         hawt.simplified_q3(foil.cl_alpha_per_rad, d1, d2, tp, sigma))
    alpha = float(np.degrees(hawt.simplified_angle_of_attack(*q, root="left")))
    cl = float(foil.cl(alpha))
    a = float(hawt.axial_induction(np.radians(alpha) + tp, sigma, cl))
    return dict(alpha_deg=alpha, cl=cl, a=a)


# ------------------------------------------------------ more exercises (issue 25, item 6)
def _solve_3_10_4(p):
    from .. import hawt
    lr = float(hawt.local_speed_ratio(p["tsr"], p["r"], 5.0))
    phi = float(hawt.optimum_relative_wind_angle(lr))
    chord = float(hawt.optimum_chord(p["r"], phi, 3, p["cl_design"]))
    return dict(local_tsr=lr, phi_deg=float(np.degrees(phi)), chord=chord)


def _solve_3_10_5(p):
    from .. import hawt
    f = [float(hawt.tip_loss_factor(p["blades"], x, np.radians(p["phi_deg"])))
         for x in p["r_over_R"]]
    return dict(F=np.array(f))


def _solve_3_10_6(p):
    from .. import hawt
    opt = _solve_3_10_4(p)
    phi = np.radians(opt["phi_deg"])
    sigma = float(hawt.local_solidity(3, opt["chord"], p["r"]))
    cl = float(hawt.required_lift_coefficient(phi, opt["local_tsr"], sigma))
    a = float(hawt.axial_induction(phi, sigma, p["cl_design"]))
    return dict(solidity=sigma, cl_required=cl, a=a)


def _vary_3_10_4(rng):
    return dict(tsr=float(rng.choice([6.0, 7.0, 8.0])), r=float(rng.choice([2.5, 3.0, 3.5, 4.0])),
                cl_design=round(float(rng.uniform(0.8, 1.2)), 2))


def _solve_3_11_4(p):
    from .. import hawt
    phi = np.radians(p["phi_deg"])
    kw = dict(tip_loss_factor=p["F"])
    return dict(a=float(hawt.axial_induction(phi, p["solidity"], p["cl"], **kw)),
                a_prime=float(hawt.angular_induction(phi, p["solidity"], p["cl"], **kw)))


def _solve_3_11_5(p):
    from .. import hawt
    phi = np.radians(p["phi_deg"])
    return dict(cl=np.array([float(hawt.required_lift_coefficient(phi, p["local_tsr"],
                                                                  p["solidity"], f))
                             for f in (1.0, p["F"])]))


def _solve_3_11_6(p):
    from .. import hawt
    phi = float(np.degrees(hawt.relative_wind_angle_from_induction(p["a"], p["a_prime"],
                                                                   p["local_tsr"])))
    return dict(phi_deg=phi, alpha_deg=float(hawt.angle_of_attack_deg(phi, p["twist_deg"])))


def _vary_3_11_4(rng):
    return dict(phi_deg=round(float(rng.uniform(6.0, 10.0)), 1),
                solidity=round(float(rng.uniform(0.03, 0.05)), 3),
                cl=round(float(rng.uniform(0.8, 1.1)), 2), F=round(float(rng.uniform(0.85, 1.0)), 2))


def _solve_3_12_4(p):
    return dict(cp=np.array([float(_wilson(p["tsr"], b, np.inf)) for b in (1, 2, 3)]))


def _solve_3_12_5(p):
    from .. import hawt
    ideal = float(hawt.ideal_max_power_coefficient(p["tsr"]))
    finite = float(_wilson(p["tsr"], p["blades"], p["lift_to_drag"]))
    return dict(cp_ideal=ideal, cp=finite, percent=100 * (1 - finite / ideal))


def _solve_3_12_6(p):
    from scipy.optimize import brentq
    needed = brentq(lambda ld: float(_wilson(p["tsr"], 3, ld)) - p["target"], 25.0, 1e7)
    return dict(lift_to_drag=float(needed))


def _solve_3_13_4(p):
    from .. import hawt
    return dict(cd_max=np.array([float(hawt.viterna_cd_max(ar)) for ar in p["aspect_ratio"]]))


def _solve_3_13_5(p):
    from .. import hawt
    t = hawt.unsteady_time_scales(p["r"], p["chord"], p["rpm"], radius=p["radius"],
                                  wind_speed=p["wind_speed"])
    return dict(chord_time=float(np.asarray(t[0])), inflow_time=float(np.asarray(t[1])))


def _solve_3_13_6(p):
    rotor = _phase_vi()
    q = [float(rotor.torque(u, 71.9, air_density=p["air_density"])) for u in (7.0, p["wind_speed"])]
    return dict(torque=q[1], ratio=q[1] / q[0], square_law=(p["wind_speed"] / 7.0) ** 2)


def _solve_3_14_4(p):
    from .. import vawt
    theta = np.radians(np.array(p["azimuth_deg"], float))
    return dict(w_over_u=np.asarray(vawt.relative_velocity_ratio(theta, p["tsr"], p["a"]), float))


def _solve_3_14_5(p):
    from .. import vawt
    opt = vawt.closed_form_optimum(p["solidity"], 2 * np.pi, 0.0)
    return dict(tsr_opt=float(opt.tsr), a=float(opt.a), cp_max=float(opt.cp))


def _solve_3_14_6(p):
    from .. import vawt
    alpha = [float(np.degrees(vawt.angle_of_attack(0.0, lam, p["a"]))) for lam in p["tsr"]]
    return dict(alpha_deg=np.array(alpha))


EXERCISES += [
    Exercise(
        "ex-3-10-4", "3.10", "apply", "One station of the optimum blade",
        r"**Compute.** For the optimum blade of Section 3.10 (three blades, $R = 5$ m) designed "
        r"for $\lambda = {tsr}$ with a design lift coefficient $C_{l,design} = {cl_design}$, find "
        r"at $r = {r}$ m the local speed ratio $\lambda_r$ (3.110), the angle of the relative "
        r"wind $\varphi$ (3.111) and the chord $c$ (3.112).",
        (Part("local_tsr", "local speed ratio [-]", rtol=0.002),
         Part("phi_deg", "angle of the relative wind [deg]", atol=0.02, rtol=0),
         Part("chord", "chord [m]", rtol=0.005)),
        dict(tsr=7.0, r=3.75, cl_design=1.0), _solve_3_10_4, vary=_vary_3_10_4,
        slips=(Slip("(3.111) takes two thirds of arctan(1/lambda_r): you left out the 2/3",
                    lambda p, r: dict(phi_deg=1.5 * r["phi_deg"])),)),
    Exercise(
        "ex-3-10-5", "3.10", "apply", "How the tip loss factor falls",
        r"**Compute.** Evaluate Prandtl's tip loss factor $F$ (3.122) of a {blades}-bladed rotor "
        r"at $\varphi = {phi_deg}°$ for $r/R$ = {r_over_R:and}. Where along the blade does tip "
        r"loss start to matter?",
        (Part("F", "F at each r/R [-]", V, atol=0.002, rtol=0),),
        dict(blades=3, phi_deg=6.0, r_over_R=(0.75, 0.9, 0.95, 0.99)), _solve_3_10_5,
        vary=lambda rng: dict(blades=int(rng.choice([2, 3])),
                              phi_deg=round(float(rng.uniform(4.0, 9.0)), 1),
                              r_over_R=(0.75, 0.9, 0.95, 0.99)),
        slips=(Slip("the angle goes in radians into sin(phi)",
                    lambda p, r: dict(F=[float(__import__("wecode").hawt.tip_loss_factor(
                        p["blades"], x, p["phi_deg"])) for x in p["r_over_R"]])),),
        rubric="F stays near 1 over most of the blade and falls steeply over the last few per "
               "cent of the radius: more steeply with more blades and a smaller phi."),
    Exercise(
        "ex-3-10-6", "3.10", "analyse", "The optimum blade satisfies both theories",
        r"**Explain a result.** At the station of Exercise 3.10-4, compute the local solidity "
        r"$\sigma'$ (3.118), the lift coefficient that blade element and momentum theory require "
        r"there by (3.117) with $F = 1$, and the axial induction factor by (3.131) with $C_l = "
        r"{cl_design}$. "
        r"Why is the required lift coefficient the design one, and why is $a$ not 1/3?",
        (Part("solidity", "local solidity [-]", rtol=0.005),
         Part("cl_required", "required C_l [-]", atol=0.003, rtol=0),
         Part("a", "axial induction factor [-]", atol=0.002, rtol=0)),
        dict(tsr=7.0, r=3.75, cl_design=1.0), _solve_3_10_6, vary=_vary_3_10_4,
        params_from="ex-3-10-4",
        rubric="The chord (3.112) was chosen so that the lift line meets the momentum curve at "
               "the design C_l; with wake rotation the optimum a lies between 1/4 and 1/3, "
               "nearer 1/3 at a large lambda_r."),
    Exercise(
        "ex-3-11-4", "3.11", "apply", "Both induction factors of an element",
        r"**Compute.** An element works at $\varphi = {phi_deg}°$ with local solidity $\sigma' = "
        r"{solidity}$, lift coefficient $C_l = {cl}$ and tip loss factor $F = {F}$. Compute its "
        r"axial induction factor $a$ (3.131) and its angular induction factor $a'$ (3.133).",
        (Part("a", "axial induction factor [-]", atol=0.002, rtol=0),
         Part("a_prime", "angular induction factor [-]", rtol=0.01)),
        dict(phi_deg=7.5, solidity=0.04, cl=0.9, F=0.95), _solve_3_11_4, vary=_vary_3_11_4,
        slips=(Slip("this is the value without tip loss: F multiplies the momentum side",
                    lambda p, r: _solve_3_11_4(dict(p, F=1.0))),)),
    Exercise(
        "ex-3-11-5", "3.11", "apply", "The lift the momentum balance asks for",
        r"**Compute.** For an element with $\lambda_r = {local_tsr}$ and $\sigma' = {solidity}$ at "
        r"$\varphi = {phi_deg}°$, compute the lift coefficient that satisfies both momentum and "
        r"blade element theory (3.117), first without tip loss and then with $F = {F}$.",
        (Part("cl", "required C_l without and with tip loss [-]", V, atol=0.003, rtol=0),),
        dict(local_tsr=5.25, solidity=0.06, phi_deg=7.0, F=0.9), _solve_3_11_5,
        vary=lambda rng: dict(local_tsr=round(float(rng.uniform(4.0, 6.5)), 2),
                              solidity=round(float(rng.uniform(0.04, 0.08)), 3),
                              phi_deg=round(float(rng.uniform(5.5, 8.0)), 1),
                              F=round(float(rng.uniform(0.8, 0.95)), 2)),
        rubric="The momentum side is multiplied by F: less lift is needed where tip loss acts."),
    Exercise(
        "ex-3-11-6", "3.11", "apply", "The velocity triangle",
        r"**Compute.** An element at $\lambda_r = {local_tsr}$ has $a = {a}$ and $a' = {a_prime}$. "
        r"Find the angle of the relative wind $\varphi$ (3.127) and, with a total section pitch "
        r"$\theta_p = {twist_deg}°$, the angle of attack (3.129).",
        (Part("phi_deg", "angle of the relative wind [deg]", atol=0.02, rtol=0),
         Part("alpha_deg", "angle of attack [deg]", atol=0.02, rtol=0)),
        dict(local_tsr=5.25, a=0.33, a_prime=0.012, twist_deg=1.0), _solve_3_11_6,
        vary=lambda rng: dict(local_tsr=round(float(rng.uniform(3.0, 7.0)), 2),
                              a=round(float(rng.uniform(0.25, 0.36)), 3),
                              a_prime=round(float(rng.uniform(0.005, 0.03)), 3),
                              twist_deg=round(float(rng.uniform(-1.0, 3.0)), 1)),
        slips=(Slip("(1 + a') divides: you multiplied, or left a' out",
                    lambda p, r: dict(phi_deg=float(np.degrees(np.arctan(
                        (1 - p["a"]) / p["local_tsr"]))))),)),
    Exercise(
        "ex-3-12-4", "3.12", "apply", "Tip loss alone",
        r"**Compute.** With no drag ($C_l/C_d \to \infty$), evaluate (3.145) at $\lambda = {tsr}$ "
        r"for one, two and three blades. How much does each added blade gain?",
        (Part("cp", "C_P,max for B = 1, 2, 3 [-]", V, atol=0.001, rtol=0),),
        dict(tsr=8.0), _solve_3_12_4,
        vary=lambda rng: dict(tsr=float(rng.choice([4.0, 6.0, 8.0, 10.0, 12.0]))),
        rubric="Each blade gains less than the one before: the tip loss term falls as B^(-2/3)."),
    Exercise(
        "ex-3-12-5", "3.12", "analyse", "Against the ideal rotor",
        r"**Compare.** At $\lambda = {tsr}$, compare the maximum power coefficient of the ideal "
        r"rotor with wake rotation (infinitely many blades, no drag; Section 3.7) with that of "
        r"(3.145) for {blades} blades and $C_l/C_d = {lift_to_drag}$. What share of the ideal "
        r"rotor's power, in per cent, do tip loss and drag take together?",
        (Part("cp_ideal", "ideal C_P,max [-]", atol=0.001, rtol=0),
         Part("cp", "C_P,max of (3.145) [-]", atol=0.001, rtol=0),
         Part("percent", "share lost [%]", atol=0.2, rtol=0)),
        dict(tsr=7.0, blades=3, lift_to_drag=100), _solve_3_12_5,
        vary=lambda rng: dict(tsr=float(rng.choice([5.0, 6.0, 7.0, 8.0, 9.0])),
                              blades=int(rng.choice([2, 3])),
                              lift_to_drag=int(rng.choice([50, 75, 100, 150]))),
        rubric="Tip loss and drag together cost several per cent of the ideal rotor's power."),
    Exercise(
        "ex-3-12-6", "3.12", "design", "An airfoil for a target",
        r"**Change a design parameter.** A three-bladed rotor at $\lambda = {tsr}$ must reach "
        r"$C_{P,\max} = {target}$ by (3.145). What lift-to-drag ratio must its airfoil have?",
        (Part("lift_to_drag", "C_l/C_d needed [-]", rtol=0.01),),
        dict(tsr=7.0, target=0.47), _solve_3_12_6,
        vary=lambda rng: dict(tsr=float(rng.choice([6.0, 7.0, 8.0])),
                              target=round(float(rng.uniform(0.45, 0.48)), 3)),
        slips=(Slip(DROPPED_HALF_B, lambda p, r: dict(lift_to_drag=0.57 * p["tsr"] / (
            float(_wilson(p["tsr"], 3, np.inf)) - p["target"]))),),
        rubric="The drag term of (3.145) is linear in C_d/C_l: the airfoil is found in closed "
               "form."),
    Exercise(
        "ex-3-13-4", "3.13", "apply", "Viterna's flat plate",
        r"**Compute.** The Viterna–Corrigan extension of a polar beyond stall needs the drag "
        r"coefficient at 90°, $C_{d,\max}$, which depends on the blade's aspect ratio. Compute it "
        r"for aspect ratios {aspect_ratio:and}.",
        (Part("cd_max", "C_d,max for each aspect ratio [-]", V, atol=0.002, rtol=0),),
        dict(aspect_ratio=(5.0, 11.0, 20.0)), _solve_3_13_4,
        vary=lambda rng: dict(aspect_ratio=tuple(float(x) for x in sorted(
            rng.choice(np.arange(4.0, 31.0), 3, replace=False)))),
        rubric="C_d,max grows slowly with aspect ratio towards the 2D flat plate's 2."),
    Exercise(
        "ex-3-13-5", "3.13", "apply", "Two time scales",
        r"**Compute.** For an element at $r = {r}$ m of chord {chord} m on a rotor of radius "
        r"{radius} m turning at {rpm} rpm in a wind of {wind_speed} m/s, compute the two time "
        r"scales of Section 3.13.3: the chord transit time $c/(\Omega r)$ and the inflow time "
        r"$D/U$. How many chord transits fit into one inflow time?",
        (Part("chord_time", "chord transit time [s]", rtol=0.005),
         Part("inflow_time", "inflow time [s]", rtol=0.005)),
        dict(r=3.8, chord=0.457, rpm=71.9, radius=5.029, wind_speed=7.0), _solve_3_13_5,
        vary=lambda rng: dict(r=round(float(rng.uniform(2.0, 4.8)), 2), chord=0.457,
                              rpm=71.9, radius=5.029,
                              wind_speed=float(rng.choice([5.0, 7.0, 10.0, 15.0]))),
        slips=(Slip("Omega is in rad/s: 1 rpm is 2 pi / 60 rad/s",
                    lambda p, r: dict(chord_time=p["chord"] / (p["rpm"] * p["r"]))),),
        rubric="Dynamic stall acts on the chord's time scale, dynamic inflow on the rotor's: "
               "two orders of magnitude apart."),
    Exercise(
        "ex-3-13-6", "3.13", "analyse", "Does the torque follow U squared?",
        r"**Predict, then check.** With the standard model at 71.9 rpm and $\rho = {air_density}$ "
        r"kg/m³, compute the torque at {wind_speed} m/s and its ratio to the torque at 7 m/s, "
        r"together with the square-law ratio $(U/7)^2$. Why does the rotor fall short of it?",
        (Part("torque", "torque [N m]", rtol=0.005),
         Part("ratio", "torque ratio to 7 m/s [-]", rtol=0.005),
         Part("square_law", "(U/7)^2 [-]", rtol=0.002)),
        dict(air_density=1.246, wind_speed=10.0), _solve_3_13_6,
        vary=lambda rng: dict(air_density=1.246, wind_speed=float(rng.choice([9.0, 10.0, 11.0]))),
        rubric="At constant speed the angles of attack grow with U: the blade stalls inboard "
               "and the torque grows less than U^2."),
    Exercise(
        "ex-3-14-4", "3.14", "apply", "The relative wind around the circle",
        r"**Compute.** For a Darrieus rotor at $\lambda = {tsr}$ with induction factor $a = {a}$, "
        r"compute $W/U$ (3.147) at the azimuths {azimuth_deg:and}°. Where is the relative wind "
        r"largest?",
        (Part("w_over_u", "W/U at each azimuth [-]", V, atol=0.002, rtol=0),),
        dict(tsr=4.0, a=0.2, azimuth_deg=(0.0, 90.0, 180.0, 270.0)), _solve_3_14_4,
        vary=lambda rng: dict(tsr=float(rng.choice([3.0, 4.0, 5.0, 6.0])),
                              a=round(float(rng.uniform(0.1, 0.3)), 2),
                              azimuth_deg=(0.0, 90.0, 180.0, 270.0)),
        rubric="The blade's own speed dominates; the wind adds or subtracts (1 - a)U."),
    Exercise(
        "ex-3-14-5", "3.14", "apply", "The optimum without drag",
        r"**Compute a limit.** Without drag, the closed-form optimum of Section 3.14, (3.170) "
        r"and (3.174), of a rotor of solidity $\sigma = {solidity}$ with $C_{l,\alpha} = 2\pi$: give "
        r"its optimum tip speed ratio, its induction factor and its $C_{P,\max}$.",
        (Part("tsr_opt", "optimum lambda [-]", atol=0.01, rtol=0),
         Part("a", "induction factor [-]", atol=0.002, rtol=0),
         Part("cp_max", "C_P,max [-]", atol=0.002, rtol=0)),
        dict(solidity=0.2), _solve_3_14_5,
        vary=lambda rng: dict(solidity=round(float(rng.uniform(0.1, 0.4)), 2)),
        rubric="Without drag the single stream tube gives the Betz limit at a = 1/3: lambda "
               "only sets where it is reached, inversely to the solidity."),
    Exercise(
        "ex-3-14-6", "3.14", "analyse", "Angle of attack across the path",
        r"**Explain a trend.** At the azimuth $\theta = 0$ (the wind across the blade's path), "
        r"compute the angle of attack (3.149) with $a = {a}$ at $\lambda$ = {tsr:and}. Why must a "
        r"Darrieus rotor run at a high tip speed ratio?",
        (Part("alpha_deg", "angle of attack at theta = 0 [deg]", V, atol=0.05, rtol=0),),
        dict(a=0.2, tsr=(2.0, 4.0, 6.0)), _solve_3_14_6,
        vary=lambda rng: dict(a=round(float(rng.uniform(0.1, 0.3)), 2), tsr=(2.0, 4.0, 6.0)),
        rubric="At a low lambda the angle of attack exceeds stall over much of the circle."),
]


# ------------------------------------------- week 1: revision of Sections 3.1-3.9 (no registry)
def _disc(a):
    """The actuator disc of Section 3.2 in closed form: C_P = 4a(1-a)^2, C_T = 4a(1-a)."""
    return 4 * a * (1 - a) ** 2, 4 * a * (1 - a)


def _solve_3_1_1(p):
    from .. import loads
    cp, ct = _disc(p["a"])
    power = cp * 0.5 * AIR_DENSITY * np.pi * p["radius"] ** 2 * p["wind_speed"] ** 3
    thrust = float(loads.rotor_thrust(p["wind_speed"], p["radius"], ct))
    return dict(cp=cp, ct=ct, power_kw=power / 1e3, thrust_kn=thrust / 1e3)


def _solve_3_1_2(p):
    from scipy.optimize import minimize_scalar
    opt = minimize_scalar(lambda a: -_disc(a)[0], bounds=(0.0, 0.5), method="bounded",
                          options=dict(xatol=1e-10))
    cp = _disc(opt.x)[0]
    power = cp * 0.5 * AIR_DENSITY * np.pi * p["radius"] ** 2 * p["wind_speed"] ** 3
    return dict(a=float(opt.x), cp=float(cp), power_kw=float(power / 1e3))


def _solve_3_1_3(p):
    a = p["a"]
    return dict(wake_speed_ratio=1 - 2 * a, area_ratio=(1 - a) / (1 - 2 * a))


def _solve_3_1_4(p):
    from .. import hawt
    a = np.asarray(hawt.ideal_rotor_induction(np.array(p["local_tsr"], float)), float)
    return dict(a=a, a_prime=(1 - 3 * a) / (4 * a - 1))


def _solve_3_1_5(p):
    from .. import hawt
    cp = np.asarray(hawt.ideal_max_power_coefficient(np.array(p["tsr"], float)), float)
    return dict(cp=cp, percent_of_betz=100 * cp / hawt.BETZ_LIMIT)


def _solve_3_1_6(p):
    from scipy.optimize import brentq

    from .. import hawt
    target = p["percent"] / 100 * hawt.BETZ_LIMIT
    tsr = brentq(lambda lam: float(hawt.ideal_max_power_coefficient(lam)) - target, 0.1, 50.0,
                 xtol=1e-10)
    return dict(tsr=float(tsr))


EXERCISES += [
    Exercise(
        "ex-3-1-1", "3.1-3.9", "apply", "An actuator disc",
        r"**Compute.** An actuator disc of radius {radius} m slows the wind with an axial "
        r"induction factor $a = {a}$ in a wind of {wind_speed} m/s ($\rho = 1.225$ kg/m³). Give "
        r"its power coefficient $C_P = 4a(1-a)^2$, its thrust coefficient $C_T = 4a(1-a)$, its "
        r"power in kW and its thrust in kN.",
        (Part("cp", "power coefficient [-]", atol=0.002, rtol=0),
         Part("ct", "thrust coefficient [-]", atol=0.002, rtol=0),
         Part("power_kw", "power [kW]", rtol=0.005),
         Part("thrust_kn", "thrust [kN]", rtol=0.005)),
        dict(a=0.25, radius=40.0, wind_speed=10.0), _solve_3_1_1,
        vary=lambda rng: dict(a=round(float(rng.uniform(0.1, 0.45)), 2),
                              radius=float(rng.choice([20.0, 30.0, 40.0, 50.0])),
                              wind_speed=float(rng.choice([8.0, 10.0, 12.0]))),
        slips=(Slip("the power goes with the cube of the wind speed and the disc area pi R^2",
                    lambda p, r: dict(power_kw=r["power_kw"] / p["wind_speed"])),)),
    Exercise(
        "ex-3-1-2", "3.1-3.9", "apply", "The Betz limit",
        r"**Find an optimum.** Maximise $C_P = 4a(1-a)^2$ over $a$: give the optimum induction "
        r"factor, the largest power coefficient and the power of an ideal disc of radius "
        r"{radius} m at {wind_speed} m/s ($\rho = 1.225$ kg/m³), in kW.",
        (Part("a", "optimum induction factor [-]", atol=0.002, rtol=0),
         Part("cp", "largest power coefficient [-]", atol=0.001, rtol=0),
         Part("power_kw", "power [kW]", rtol=0.005)),
        dict(radius=40.0, wind_speed=10.0), _solve_3_1_2,
        vary=lambda rng: dict(radius=float(rng.choice([20.0, 30.0, 40.0, 50.0])),
                              wind_speed=float(rng.choice([8.0, 10.0, 12.0]))),
        rubric="dC_P/da = 4(1-a)(1-3a) = 0 at a = 1/3; C_P = 16/27."),
    Exercise(
        "ex-3-1-3", "3.1-3.9", "analyse", "The wake behind the disc",
        r"**Explain a limit.** Behind a disc with $a = {a}$, how fast is the far wake, as a "
        r"fraction of the free stream ($1-2a$), and how much larger is the wake's cross-section "
        r"than the disc's (continuity)? What happens to both as $a \to 1/2$?",
        (Part("wake_speed_ratio", "U_wake / U [-]", atol=0.002, rtol=0),
         Part("area_ratio", "A_wake / A_disc [-]", rtol=0.005)),
        dict(a=1 / 3), _solve_3_1_3,
        vary=lambda rng: dict(a=round(float(rng.uniform(0.1, 0.4)), 2)),
        slips=(Slip("the disc sees (1 - a) U; the far wake (1 - 2a) U",
                    lambda p, r: dict(wake_speed_ratio=1 - p["a"])),),
        rubric="At a = 1/2 the far wake stops and its area grows without bound: the momentum "
               "theory breaks down before."),
    Exercise(
        "ex-3-1-4", "3.1-3.9", "apply", "Induction of the ideal rotor with wake rotation",
        r"**Compute.** For the ideal rotor with wake rotation, find the optimum axial induction "
        r"factor $a$ at the local speed ratios $\lambda_r$ = {local_tsr:and}, and the angular "
        r"induction factor $a' = (1-3a)/(4a-1)$ there.",
        (Part("a", "a at each lambda_r [-]", V, atol=0.001, rtol=0),
         Part("a_prime", "a' at each lambda_r [-]", V, rtol=0.01)),
        dict(local_tsr=(0.5, 1.0, 2.0, 5.0)), _solve_3_1_4,
        vary=lambda rng: dict(local_tsr=tuple(float(x) for x in sorted(
            rng.choice([0.25, 0.5, 1.0, 1.5, 2.0, 3.0, 5.0, 8.0], 4, replace=False)))),
        rubric="a runs from 1/4 near the hub to 1/3 at the tip; a' is large only inboard."),
    Exercise(
        "ex-3-1-5", "3.1-3.9", "analyse", "What wake rotation costs",
        r"**Explain a trend.** Compute the maximum power coefficient of the ideal rotor with "
        r"wake rotation at the tip speed ratios $\lambda$ = {tsr:and}, and each as a per cent "
        r"of the Betz limit. Why does a slow rotor lose more?",
        (Part("cp", "C_P,max at each lambda [-]", V, atol=0.001, rtol=0),
         Part("percent_of_betz", "per cent of 16/27 [%]", V, atol=0.2, rtol=0)),
        dict(tsr=(1.0, 3.0, 7.0)), _solve_3_1_5,
        vary=lambda rng: dict(tsr=tuple(float(x) for x in sorted(
            rng.choice([0.5, 1.0, 2.0, 3.0, 4.0, 6.0, 8.0, 10.0], 3, replace=False)))),
        rubric="A slow rotor must deliver its power with a large torque; the reaction is a "
               "strongly rotating wake, whose kinetic energy is lost."),
    Exercise(
        "ex-3-1-6", "3.1-3.9", "design", "A tip speed ratio for a share of Betz",
        r"**Choose a design parameter.** What is the smallest tip speed ratio at which the ideal "
        r"rotor with wake rotation reaches {percent} % of the Betz limit?",
        (Part("tsr", "tip speed ratio [-]", rtol=0.005),),
        dict(percent=95.0), _solve_3_1_6,
        vary=lambda rng: dict(percent=float(rng.choice([85.0, 90.0, 95.0, 97.0]))),
        rubric="Wake rotation alone argues for a fast rotor; drag (Section 3.12) argues against."),
]
