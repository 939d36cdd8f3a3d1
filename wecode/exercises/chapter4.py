"""The exercises of Chapter 4 (Sections 4.3.1-4.4.2), computed by wecode.

Every ``solve`` calls the topic modules (``wecode.mechanics``, ``wecode.vibrations``,
``wecode.beams``, ``wecode.loads``, ``wecode.hinge_spring``); ``tests/test_exercises_ch4.py``
checks the same numbers independently.
"""
from __future__ import annotations

import functools

import numpy as np

from ._core import Exercise, Part, Slip, _choice
from .chapter3 import RISE_FALL, V

RPM = 2 * np.pi / 60


def _r(rng, lo, hi, digits=2):
    return round(float(rng.uniform(lo, hi)), digits)


# --------------------------------------------------------------------------- 4.3.1
def _solve_4_3_1_1(p):
    from .. import mechanics
    m = mechanics.max_bending_moment_uniform_load(p["load"], p["length"])
    return dict(moment=float(m),
                stress=float(mechanics.max_bending_stress(m, p["c"], p["inertia"])))


def _vary_4_3_1_1(rng):
    return dict(load=float(rng.integers(5, 13) * 100), length=float(rng.integers(20, 51)),
                inertia=round(float(rng.uniform(3, 8)), 1) * 1e-3, c=_r(rng, 0.4, 0.7))


def _solve_4_3_1_2(p):
    from .. import mechanics
    k = p["factor"]
    base = mechanics.max_bending_moment_uniform_load(p["load"], p["length"])
    same_w = mechanics.max_bending_moment_uniform_load(p["load"], k * p["length"])
    same_total = mechanics.max_bending_moment_uniform_load(p["load"] / k, k * p["length"])
    return dict(factor_same_load=float(same_w / base), factor_same_total=float(same_total / base))


def _solve_4_3_1_3(p):
    from .. import mechanics
    out = {}
    for key, rpm in (("old", p["generator_rpm_old"]), ("new", p["generator_rpm"])):
        n = rpm / p["rotor_rpm"]
        out[key] = (n, mechanics.refer_to_shaft(60.0, n),
                    mechanics.geared_system_natural_frequency(4e6, 2e8, 1.5e5, 60.0, n))
    return dict(ratio=float(out["new"][0]), referred_inertia=float(out["new"][1]),
                frequency=float(out["new"][2]),
                direction="rise" if out["new"][2] > out["old"][2] else "fall")


def _solve_4_3_1_4(p):
    from .. import mechanics
    q = mechanics.precession_rate(p["moment"], 1.0, p["inertia"], p["rpm"] * RPM)
    return dict(yaw_rate_deg=float(np.rad2deg(q)))


# --------------------------------------------------------------------------- 4.3.2.1
def _solve_4_3_2_1_1(p):
    from .. import vibrations
    wn = vibrations.undamped_natural_frequency(p["mass"], p["stiffness"])
    return dict(omega_n=float(wn), f_n=float(wn / (2 * np.pi)),
                critical_damping=float(vibrations.critical_damping(p["mass"], p["stiffness"])))


def _solve_4_3_2_1_2(p):
    from .. import vibrations
    out = {}
    for key, r in (("1", 1.0), ("r", p["r"])):
        out["amplification_" + key] = float(vibrations.amplitude_ratio(r, p["xi"]))
        out["lag_deg_" + key] = float(np.rad2deg(vibrations.phase_angle(r, p["xi"])))
    return dict(amplification_at_1=out["amplification_1"], lag_deg_at_1=out["lag_deg_1"],
                amplification_at_r=out["amplification_r"], lag_deg_at_r=out["lag_deg_r"])


def _solve_4_3_2_1_3(p):
    from scipy.optimize import brentq

    from .. import vibrations
    xi = brentq(lambda z: vibrations.amplitude_ratio(p["r"], z) - p["target"], 1e-6, 2.0)
    return dict(xi=float(xi))


def _vary_4_3_2_1_3(rng):
    r = _r(rng, 0.85, 0.95)
    return dict(r=r, target=float(rng.integers(2, int(1 / (1 - r * r)))))


def _solve_4_3_2_1_4(p):
    from .. import vibrations
    wn = vibrations.undamped_natural_frequency(2.5, 400.0)
    cycles = [np.log(2) / (z * wn) * vibrations.damped_natural_frequency(wn, z) / (2 * np.pi)
              for z in p["xi"]]
    return dict(cycles=np.array(cycles))


# --------------------------------------------------------------------------- 4.3.2.2
def _cantilever(ei, rho, length, n):
    from .. import beams
    return beams.cantilever_frequencies(ei, rho, length, n)


def _solve_4_3_2_2_1(p):
    w = _cantilever(p["EI"], p["mass_per_length"], p["length"], 3)
    return dict(omega=np.asarray(w), f=np.asarray(w) / (2 * np.pi))


def _solve_4_3_2_2_2(p):
    short = _cantilever(2.0e10, 1500.0, 30.0, 3)
    tall = _cantilever(2.0e10, 1500.0, p["height"], 3)
    return dict(factor=float(np.mean(tall / short)))


def _solve_4_3_2_2_3(p):
    from scipy.optimize import brentq
    f = lambda h: _cantilever(2.0e10, 1500.0, h, 1)[0] / (2 * np.pi) - p["f_min"]  # noqa: E731
    return dict(height=float(brentq(f, 1.0, 500.0)))


def _solve_4_3_2_2_4(p):
    from .. import beams
    from ..beams.figures import EXAMPLE_BLADE
    stations = beams.tapered_beam_stations(**EXAMPLE_BLADE, n_masses=100)
    pair = beams.myklestad_frequencies(*stations, np.array([0.0, p["rotor_speed"]]), 3)
    gain = 100 * (pair[1] / pair[0] - 1)
    return dict(increase_percent=gain, mode=float(np.argmax(gain) + 1))


# --------------------------------------------------------------------------- 4.4.1
def _solve_4_4_1_1(p):
    from .. import loads
    t = loads.rotor_thrust(p["wind_speed"], p["radius"])
    m = loads.root_flap_moment(t, p["radius"], 3)
    i_beta = np.pi * p["diameter"] ** 3 * p["wall"] / 8
    return dict(thrust=float(t), flap_moment=float(m),
                flap_shear=float(loads.root_flap_shear(t, 3)),
                stress=float(loads.root_flap_stress(m, p["diameter"] / 2, i_beta)))


def _slips_4_4_1_1(p, right):
    arm = dict(flap_moment=right["flap_moment"] * 0.75)
    return arm


def _vary_4_4_1_1(rng):
    return dict(radius=float(rng.integers(30, 61)), wind_speed=_r(rng, 9.0, 13.0, 1),
                diameter=_r(rng, 1.8, 3.0, 1), wall=_r(rng, 0.03, 0.07, 3))


def _ideal_ratios(p, keys, **change):
    from .. import loads
    old = loads.ideal_rotor_loads(p["wind_speed"], p["radius"], 7.0, 3)
    new = loads.ideal_rotor_loads(p["wind_speed"], p["radius"], change.get("tsr", 7.0),
                                  change.get("blades", 3))
    return {k: float(new[k] / old[k]) for k in keys}


def _solve_4_4_1_2(p):
    r = _ideal_ratios(p, ("thrust", "torque", "flap_moment", "edgewise_moment"),
                      blades=p["blades"])
    return {f"{k}_ratio": v for k, v in r.items()}


def _solve_4_4_1_3(p):
    r = _ideal_ratios(p, ("rotor_speed", "flap_moment", "torque", "edgewise_moment",
                          "edgewise_shear"), tsr=p["tsr"])
    return {f"{k}_ratio": v for k, v in r.items()}


# --------------------------------------------------------------------------- 4.4.2
@functools.lru_cache(maxsize=64)
def _constants(mass, radius, w_r, w_nr, speed):
    from .. import hinge_spring
    return hinge_spring.hinge_spring_constants(mass, radius, w_r, w_nr, speed)


def _big(p):
    return _constants(p["mass"], p["radius"], p["omega_r"], p["omega_nr"], p["rotor_speed"])


def _solve_4_4_2_1(p):
    from .. import hinge_spring
    c = _big(p)
    z = hinge_spring.rotational_stiffening_ratio(p["omega_r"], p["omega_nr"], p["rotor_speed"])
    return dict(Z=float(z), e=c.hinge_offset, epsilon=c.offset_term, I_b=c.flap_inertia,
                K_beta=c.spring_constant)


def _printed_4_59(p, right):
    """(4.59) as printed, I_b = m_B R^2 (1 - e)^3 / 3, and the K_beta that follows."""
    from .. import hinge_spring
    i_b = hinge_spring.uniform_blade_flap_inertia(p["mass"], p["radius"], 0.0) * \
        (1 - right["e"]) ** 3
    return dict(I_b=float(i_b), K_beta=float(p["omega_nr"] ** 2 * i_b))


def _printed_yaw(p, right):
    i_b = _printed_4_59(p, {"e": _big(p).hinge_offset})["I_b"]
    return dict(yaw_rate_deg=float(np.rad2deg(p["moment"] / (2 * p["rotor_speed"] * i_b))))


def _vary_4_4_2_1(rng):
    speed = _r(rng, 1.2, 2.0)
    w_nr = _r(rng, 2.0, 3.0)
    z = rng.uniform(1.03, 1.12)
    return dict(mass=float(rng.integers(50, 121) * 100), radius=float(rng.integers(30, 51)),
                omega_nr=w_nr, omega_r=round(float(np.sqrt(w_nr**2 + z * speed**2)), 2),
                rotor_speed=speed, moment=1e6, new_speed=_r(rng, 1.8, 2.6, 1))


def _solve_4_4_2_2(p):
    from .. import hinge_spring
    c = _big(p)
    with_offset = float(c.rotating_frequency(p["new_speed"]))
    on_axis = float(hinge_spring.rotating_flap_frequency(p["omega_nr"], p["new_speed"]))
    return dict(direction="higher" if with_offset > on_axis else "lower",
                with_offset=with_offset, on_axis=on_axis,
                percent=100 * (with_offset / on_axis - 1))


def _solve_4_4_2_3(p):
    from .. import hinge_spring
    from scipy.optimize import brentq
    c = _big(p)
    # the yaw rate at which the amplitude of (4.76) (at psi = 0) reaches the moment
    def excess(q):
        return abs(hinge_spring.yaw_gyroscopic_moment(q, p["rotor_speed"], azimuth=0.0,
                                                      flap_inertia=c.flap_inertia)) - p["moment"]
    q = brentq(excess, 0.0, 10.0)
    return dict(yaw_rate_deg=float(np.rad2deg(q)))


def _solve_4_4_2_4(p):
    from .. import hinge_spring
    from scipy.optimize import brentq
    c = _big(p)
    target = 2 * p["rotor_speed"]
    w_nr = brentq(lambda w: hinge_spring.rotating_flap_frequency(w, p["rotor_speed"],
                                                                 c.offset_term) - target,
                  0.0, target)
    return dict(omega_nr=float(w_nr), k_factor=float((w_nr / p["omega_nr"]) ** 2))


BLADE_4_4_2 = dict(mass=9000.0, radius=40.0, omega_r=3.0, omega_nr=2.5, rotor_speed=1.6,
                   moment=1e6, new_speed=2.2)
ERRATUM_4_59 = ("you used (4.59) as printed, with (1 - e)^3: that form is accepted from the "
                "textbook, but the derivation gives (1 - e)^2 (see the Errata page), which "
                "wecode and the worked solution use (an I_b about e larger)")
REFUSED_4_59 = ("you used (4.59) as printed, I_b = m_B R^2 (1 - e)^3 / 3: that is a misprint (see "
                "the Errata page), not accepted in this course. Integrating r^2 dm over the "
                "flapping part of a uniform blade (mass m_B, hinged at eR) gives I_b = m_B R^2 "
                "(1 - e)^2 / 3, the form with which (4.74) and G = g m_B r_g / I_b hold as "
                "printed")
HIGHER_LOWER = dict(higher="higher", lower="lower", up="higher", down="lower",
                    rises="higher", falls="lower")

EXERCISES = [
    Exercise(
        "ex-4-3-1-1", "4.3.1", "apply", "Root moment and stress",
        r"**Compute.** A {length} m blade carries a uniform flapwise load of {load} N/m. Its root "
        r"section has $I = {inertia:tex}$ m⁴ and the outer fibre is $c = {c}$ m from the neutral "
        r"axis. Find the root bending moment (4.2) and the largest bending stress (4.3).",
        (Part("moment", "root bending moment [N m]", rtol=0.005),
         Part("stress", "largest bending stress [Pa]", rtol=0.005)),
        dict(load=800.0, length=30.0, inertia=5e-3, c=0.5), _solve_4_3_1_1, vary=_vary_4_3_1_1,
        slips=(Slip("M = w L^2 / 2 for a uniform load: the resultant w L acts at L/2",
                    lambda p, r: dict(moment=2 * r["moment"], stress=2 * r["stress"])),)),
    Exercise(
        "ex-4-3-1-2", "4.3.1", "analyse", "A longer blade",
        r"**Predict, then check.** The blade of Exercise 4.3.1-1 is made {factor} times as long, "
        r"with the same root section. Predict by what factor the root moment grows (a) if the "
        r"load per unit length stays the same, (b) if instead the *total* load $W$ stays the "
        r"same. Then check with `wecode`.",
        (Part("factor_same_load", "(a) factor [-]", rtol=0.002),
         Part("factor_same_total", "(b) factor [-]", rtol=0.002)),
        dict(load=800.0, length=30.0, inertia=5e-3, c=0.5, factor=1.5), _solve_4_3_1_2,
        vary=lambda rng: dict(_vary_4_3_1_1(rng), factor=float(rng.choice([1.2, 1.3, 1.5,
                                                                           1.8]))),
        params_from="ex-4-3-1-1",
        rubric="M = w L^2/2 = W L/2: L^2 with w fixed, L with W fixed."),
    Exercise(
        "ex-4-3-1-3", "4.3.1", "design", "A different gearbox",
        r"**Change a design parameter.** The gearbox of the drive train of Section 4.3.1 (rotor "
        r"{rotor_rpm} rpm, $J_1 = 4\times10^6$ kg m², $K_1 = 2\times10^8$ N m/rad, generator $J_2 "
        r"= 60$ kg m² on $K_2 = 1.5\times10^5$ N m/rad) is replaced by one for a generator that "
        r"runs at {generator_rpm} rpm instead of {generator_rpm_old} rpm. What is the new ratio "
        r"$n$, what is the generator inertia referred to the rotor shaft, and what is the new "
        r"torsional natural frequency (rad/s): does it rise or fall? Explain why.",
        (Part("ratio", "gear ratio n [-]", rtol=0.002),
         Part("referred_inertia", "n^2 J2 [kg m^2]", rtol=0.005),
         Part("frequency", "torsional natural frequency [rad/s]", rtol=0.005),
         _choice("direction", "'rise' or 'fall'", "rise", "fall", **RISE_FALL)),
        dict(rotor_rpm=20.0, generator_rpm_old=1800.0, generator_rpm=1500.0), _solve_4_3_1_3,
        vary=lambda rng: dict(rotor_rpm=20.0, generator_rpm_old=1800.0,
                              generator_rpm=float(rng.choice([1000.0, 1200.0, 1500.0, 1600.0]))),
        slips=(Slip("the ratio is upside down: n = generator speed / rotor speed",
                    lambda p, r: dict(ratio=1 / r["ratio"])),),
        rubric="1/(n^2 J2) dominates the inertia bracket: the lighter referred generator wins "
               "over the softer referred shaft."),
    Exercise(
        "ex-4-3-1-4", "4.3.1", "apply", "The fastest yaw rate",
        r"**Compute a limit.** The gyroscopic moment on the rotor of Section 4.3.1 ($J = "
        r"{inertia:tex}$ kg m², {rpm} rpm) must not exceed {moment/1000} kN m. What is the "
        r"fastest allowed yaw rate, in degrees per second?",
        (Part("yaw_rate_deg", "yaw rate [deg/s]", rtol=0.005),),
        dict(inertia=4e6, rpm=20.0, moment=5e5), _solve_4_3_1_4,
        vary=lambda rng: dict(inertia=round(float(rng.uniform(2, 8)), 1) * 1e6,
                              rpm=float(rng.integers(12, 31)),
                              moment=float(rng.integers(3, 11)) * 1e5),
        slips=(Slip("the rotor speed must be in rad/s in (4.12), not rpm",
                    lambda p, r: dict(yaw_rate_deg=r["yaw_rate_deg"] * RPM)),)),
    Exercise(
        "ex-4-3-2-1-1", "4.3.2.1", "apply", "A tower-top mass",
        r"**Compute.** A nacelle and rotor of {mass/1000} t sit on top of a tower whose stiffness "
        r"at the top is $k = {stiffness/1e6}$ MN/m (the tower's own mass neglected). Find the "
        r"natural frequency $\omega_n$ in rad/s and in Hz, and the critical damping $c_c$ (4.22).",
        (Part("omega_n", "natural frequency [rad/s]", rtol=0.002),
         Part("f_n", "natural frequency [Hz]", rtol=0.002),
         Part("critical_damping", "c_c [N s/m]", rtol=0.005)),
        dict(mass=8e4, stiffness=1.2e6), _solve_4_3_2_1_1,
        vary=lambda rng: dict(mass=float(rng.integers(4, 16)) * 1e4,
                              stiffness=round(float(rng.uniform(0.6, 3.0)), 1) * 1e6),
        slips=(Slip("c_c = 2 sqrt(k m): the factor 2 is missing",
                    lambda p, r: dict(critical_damping=r["critical_damping"] / 2)),)),
    Exercise(
        "ex-4-3-2-1-2", "4.3.2.1", "analyse", "At resonance and far above",
        r"**Predict, then check.** A lightly damped structure, $\xi = {xi}$, is forced (a) "
        r"exactly at its natural frequency, $r = 1$, and (b) at $r = {r}$ times it (for $r = 3$: "
        r"a tower forced by the blade passing of a three-bladed rotor turning at the tower's "
        r"natural frequency). Predict the amplification $xk/F_0$ (4.27) and the phase lag (4.26) "
        r"in each case without a calculator, then check.",
        (Part("amplification_at_1", "x k/F0 at r = 1 [-]", rtol=0.005),
         Part("lag_deg_at_1", "lag at r = 1 [deg]", atol=0.1, rtol=0),
         Part("amplification_at_r", "x k/F0 at the second r [-]", rtol=0.01),
         Part("lag_deg_at_r", "lag at the second r [deg]", atol=0.1, rtol=0)),
        dict(xi=0.02, r=3.0), _solve_4_3_2_1_2,
        vary=lambda rng: dict(xi=_r(rng, 0.01, 0.05, 3), r=float(rng.choice([2.0, 3.0, 4.0]))),
        rubric="At r = 1 only damping limits the motion (1/(2 xi), 90 deg); far above, inertia "
               "dominates (about 1/(r^2 - 1), nearly antiphase)."),
    Exercise(
        "ex-4-3-2-1-3", "4.3.2.1", "design", "Damping for a given amplification",
        r"**Change a design parameter.** A component is forced at {r/0.01} % of its natural "
        r"frequency ($r = {r}$), and the designer wants the amplification below {target}. How "
        r"large must the damping ratio be? Solve (4.27) by hand, then check it with a root "
        r"finder.",
        (Part("xi", "damping ratio [-]", rtol=0.005),),
        dict(r=0.9, target=4.0), _solve_4_3_2_1_3, vary=_vary_4_3_2_1_3),
    Exercise(
        "ex-4-3-2-1-4", "4.3.2.1", "analyse", "Cycles to halve",
        r"**Explain a trend.** Released from a displacement, how many cycles does a damped "
        r"oscillator (4.23) take for its amplitude to halve, for $\xi$ = {xi:and}? Why does the "
        r"answer not depend on the mass or the stiffness?",
        (Part("cycles", "cycles for each xi [-]", V, rtol=0.005),),
        dict(xi=(0.005, 0.02, 0.05)), _solve_4_3_2_1_4,
        vary=lambda rng: dict(xi=tuple(sorted(float(x) for x in
                                              rng.choice([0.002, 0.005, 0.01, 0.02, 0.03, 0.05,
                                                          0.08], 3, replace=False)))),
        slips=(Slip("that is the time to fall to 1/e; the amplitude should halve (ln 2)",
                    lambda p, r: dict(cycles=r["cycles"] / np.log(2))),),
        rubric="omega_n scales decay and oscillation alike and cancels: cycles = ln 2 "
               "sqrt(1 - xi^2)/(2 pi xi)."),
    Exercise(
        "ex-4-3-2-2-1", "4.3.2.2", "apply", "A uniform blade",
        r"**Compute.** A uniform {length} m blade has $\tilde\rho = {mass_per_length}$ kg/m and "
        r"$EI = {EI:tex}$ N m². Treating it as a cantilever at rest, find its first three "
        r"flapwise natural frequencies (4.31) in rad/s and in Hz.",
        (Part("omega", "three frequencies [rad/s]", V, rtol=0.002),
         Part("f", "three frequencies [Hz]", V, rtol=0.002)),
        dict(EI=1.5e7, mass_per_length=75.0, length=20.0), _solve_4_3_2_2_1,
        vary=lambda rng: dict(EI=round(float(rng.uniform(0.8, 3.0)), 1) * 1e7,
                              mass_per_length=float(rng.integers(50, 121)),
                              length=float(rng.integers(15, 41)))),
    Exercise(
        "ex-4-3-2-2-2", "4.3.2.2", "analyse", "A taller tower",
        r"**Predict, then check.** The 30 m tower of Section 4.3.2.2 is made {height} m tall with "
        r"the same tube (same $EI = 2\times10^{10}$ N m² and $\tilde\rho = 1500$ kg/m). Predict "
        r"the factor by which each natural frequency changes, then check with `wecode`.",
        (Part("factor", "new / old frequency [-]", rtol=0.002),),
        dict(height=40.0), _solve_4_3_2_2_2,
        vary=lambda rng: dict(height=float(rng.choice([35.0, 40.0, 45.0, 50.0, 60.0]))),
        slips=(Slip("omega is proportional to 1/L^2, not 1/L",
                    lambda p, r: dict(factor=np.sqrt(r["factor"]))),
               Slip("the factor is upside down", lambda p, r: dict(factor=1 / r["factor"]))),
        rubric="(4.31): omega_i proportional to 1/L^2 for the same section."),
    Exercise(
        "ex-4-3-2-2-3", "4.3.2.2", "design", "How tall for 1 Hz",
        r"**Change a design parameter.** Keeping the tube of Section 4.3.2.2 ($EI = "
        r"2\times10^{10}$ N m², 1500 kg/m), how tall may the tower be for its first natural "
        r"frequency to stay at or above {f_min} Hz?",
        (Part("height", "largest height [m]", rtol=0.003),),
        dict(f_min=1.0), _solve_4_3_2_2_3,
        vary=lambda rng: dict(f_min=_r(rng, 0.8, 1.6, 1)),
        slips=(Slip("the frequency must be in Hz: you solved for omega = f_min rad/s",
                    lambda p, r: dict(height=r["height"] * np.sqrt(2 * np.pi))),
               Slip("omega is proportional to 1/L^2: take the square root",
                    lambda p, r: dict(height=30.0 * (r["height"] / 30.0) ** 2)))),
    Exercise(
        "ex-4-3-2-2-4", "4.3.2.2", "analyse", "Centrifugal stiffening by mode",
        r"**Explain a trend.** For the tapered example blade, compute the first three flapwise "
        r"frequencies at rest and at $\Omega = {rotor_speed}$ rad/s with 100 stations. By how "
        r"many per cent does each mode gain from centrifugal stiffening, which mode (1, 2 or 3) "
        r"gains most, and why?",
        (Part("increase_percent", "increase of modes 1-3 [%]", V, atol=0.05, rtol=0),
         Part("mode", "the mode that gains most (1, 2 or 3)", atol=0, rtol=0)),
        dict(rotor_speed=3.0), _solve_4_3_2_2_4,
        vary=lambda rng: dict(rotor_speed=_r(rng, 2.0, 4.0, 1)),
        rubric="K Omega^2 is added to omega^2; K grows with the mode but omega_0^2 grows far "
               "faster: a large share of the softest mode."),
    Exercise(
        "ex-4-4-1-1", "4.4.1", "apply", "Loads of an ideal rotor",
        r"**Compute.** A three-bladed ideal rotor of radius {radius} m runs at $\lambda = 7$ in a "
        r"wind of {wind_speed} m/s (air density 1.225 kg/m³). Find the rotor thrust, the root "
        r"flapwise moment and root shear force of one blade, and the root flapwise stress if the "
        r"root is a thin circular tube of diameter $d = {diameter}$ m and wall $t = {wall/0.001}$ "
        r"mm ($I_\beta \approx \pi d^3 t/8$, $c = d/2$).",
        (Part("thrust", "rotor thrust [N]", rtol=0.005),
         Part("flap_moment", "root flapwise moment of one blade [N m]", rtol=0.005),
         Part("flap_shear", "root flapwise shear of one blade [N]", rtol=0.005),
         Part("stress", "root flapwise stress [Pa]", rtol=0.005)),
        dict(radius=40.0, wind_speed=11.0, diameter=2.2, wall=0.05), _solve_4_4_1_1,
        vary=_vary_4_4_1_1,
        slips=(Slip("the ideal thrust acts at 2R/3 (4.41), not at R/2", _slips_4_4_1_1),
               Slip("C_T of the ideal rotor is 8/9, not 1",
                    lambda p, r: dict(thrust=r["thrust"] * 9 / 8)),
               Slip("one blade carries T/B: divide by the number of blades",
                    lambda p, r: dict(flap_shear=r["thrust"], flap_moment=3 * r["flap_moment"])))),
    Exercise(
        "ex-4-4-1-2", "4.4.1", "analyse", "Fewer blades",
        r"**Predict, then check.** The rotor of Exercise 4.4.1-1 is built with {blades} blades "
        r"instead of three, at the same radius, wind speed and tip speed ratio. Predict how the "
        r"thrust, the torque, and the root flapwise and edgewise moments *of one blade* change "
        r"(the ratios new/old), then check with `wecode.loads.ideal_rotor_loads`.",
        (Part("thrust_ratio", "thrust [-]", rtol=0.002),
         Part("torque_ratio", "torque [-]", rtol=0.002),
         Part("flap_moment_ratio", "flapwise moment of one blade [-]", rtol=0.002),
         Part("edgewise_moment_ratio", "edgewise moment of one blade [-]", rtol=0.002)),
        dict(radius=40.0, wind_speed=11.0, diameter=2.2, wall=0.05, blades=2), _solve_4_4_1_2,
        vary=lambda rng: dict(_vary_4_4_1_1(rng), blades=int(rng.choice([2, 4]))),
        params_from="ex-4-4-1-1",
        slips=(Slip("per blade the loads go as 1/B: your ratio is upside down",
                    lambda p, r: dict(flap_moment_ratio=1 / r["flap_moment_ratio"],
                                      edgewise_moment_ratio=1 / r["edgewise_moment_ratio"])),),
        rubric="The ideal rotor's thrust and torque do not depend on B; each blade carries 1/B."),
    Exercise(
        "ex-4-4-1-3", "4.4.1", "design", "A faster rotor",
        r"**Change a design parameter.** The designer raises the tip speed ratio of the rotor of "
        r"Exercise 4.4.1-1 from 7 to {tsr}. Which loads change, and by what factor (the ratios "
        r"new/old of the rotor speed, the flapwise moment, the torque, the edgewise moment and "
        r"shear)? Why does a faster rotor not lower the flapwise moment?",
        (Part("rotor_speed_ratio", "rotor speed [-]", rtol=0.002),
         Part("flap_moment_ratio", "flapwise moment [-]", rtol=0.002),
         Part("torque_ratio", "torque [-]", rtol=0.002),
         Part("edgewise_moment_ratio", "edgewise moment [-]", rtol=0.002),
         Part("edgewise_shear_ratio", "edgewise shear [-]", rtol=0.002)),
        dict(radius=40.0, wind_speed=11.0, diameter=2.2, wall=0.05, tsr=10.0), _solve_4_4_1_3,
        vary=lambda rng: dict(_vary_4_4_1_1(rng), tsr=float(rng.choice([8.0, 9.0, 10.0, 12.0]))),
        params_from="ex-4-4-1-1",
        rubric="C_T = 8/9 does not depend on lambda; the same power at a higher speed needs less "
               "torque; slender blades carry the same flapwise moment with a thinner root."),
    Exercise(
        "ex-4-4-2-1", "4.4.2", "apply", "Matching the hinge-spring model",
        r"**Compute.** A blade of {mass} kg on a rotor of radius $R = {radius}$ m has its first "
        r"flap frequency at {omega_nr} rad/s at rest and at {omega_r} rad/s when the rotor turns "
        r"at {rotor_speed} rad/s. Find the stiffening ratio $Z$, the hinge offset $e$ (4.58), the "
        r"offset term $\varepsilon$ (4.74), the flap inertia $I_b$ (4.59) and the hinge spring "
        r"$K_\beta$ (4.60) of the matching hinge–spring model." "\n\n"
        r"*Which (4.59)?* Use it with $(1-e)^2$, as this book gives it. The textbook prints "
        r"$(1-e)^3$ (an erratum, see the Errata); with the printed form $I_b$ and $K_\beta$ come "
        r"out smaller by the factor $1-e$, and $Z$, $e$ and $\varepsilon$ are the same.",
        (Part("Z", "stiffening ratio [-]", rtol=0.002),
         Part("e", "hinge offset e [-]", rtol=0.01),
         Part("epsilon", "offset term [-]", rtol=0.01),
         Part("I_b", "flap inertia [kg m^2]", rtol=0.005),
         Part("K_beta", "hinge spring [N m/rad]", rtol=0.005)),
        BLADE_4_4_2, _solve_4_4_2_1, vary=_vary_4_4_2_1,
        slips=(Slip(ERRATUM_4_59, _printed_4_59, accept=True, refused=REFUSED_4_59),),
        erratum="(4.59) prints I_b = m_B R^2 (1 - e)^3 / 3; the derivation gives (1 - e)^2.",
        rubric="Z from the two frequencies; e from Z; I_b of a uniform blade about the hinge."),
    Exercise(
        "ex-4-4-2-2", "4.4.2", "analyse", "The offset raises the frequency",
        r"**Predict, then check.** For the blade of Exercise 4.4.2-1, will the hinge–spring model "
        r"predict a higher or a lower flap frequency at $\Omega = {new_speed}$ rad/s than a blade "
        r"hinged on the axis with the same $\omega_{NR}$ (4.56)? By roughly how much, in per "
        r"cent? Check both.",
        (_choice("direction", "'higher' or 'lower'", "higher", "lower", **HIGHER_LOWER),
         Part("with_offset", "the model's frequency [rad/s]", rtol=0.002),
         Part("on_axis", "the frequency hinged on the axis [rad/s]", rtol=0.002),
         Part("percent", "difference [%]", atol=0.05, rtol=0)),
        BLADE_4_4_2, _solve_4_4_2_2, vary=_vary_4_4_2_1, params_from="ex-4-4-2-1",
        rubric="The offset adds epsilon Omega^2 to omega_R^2."),
    Exercise(
        "ex-4-4-2-3", "4.4.2", "apply", "Yaw rate for a flap moment",
        r"**Compute a limit.** At what steady yaw rate does the gyroscopic flap moment (4.76) on "
        r"the blade of Exercise 4.4.2-1, turning at {rotor_speed} rad/s, reach an amplitude of "
        r"{moment/1e6} MN m? Give the answer in degrees per second.",
        (Part("yaw_rate_deg", "yaw rate [deg/s]", rtol=0.005),),
        BLADE_4_4_2, _solve_4_4_2_3, vary=_vary_4_4_2_1, params_from="ex-4-4-2-1",
        slips=(Slip(ERRATUM_4_59, _printed_yaw, accept=True, refused=REFUSED_4_59),),
        erratum="Depends on I_b of (4.59): see ex-4-4-2-1."),
    Exercise(
        "ex-4-4-2-4", "4.4.2", "design", "A spring for 2P",
        r"**Change a design parameter.** Keeping the hinge offset of Exercise 4.4.2-1, how stiff "
        r"must the blade be at rest ($\omega_{NR}$) for its rotating flap frequency at "
        r"{rotor_speed} rad/s to be 2P, twice the rotor speed? By what factor must $K_\beta$ "
        r"grow?",
        (Part("omega_nr", "omega_NR [rad/s]", rtol=0.003),
         Part("k_factor", "factor on K_beta [-]", rtol=0.005)),
        BLADE_4_4_2, _solve_4_4_2_4, vary=_vary_4_4_2_1, params_from="ex-4-4-2-1",
        slips=(Slip("K_beta = omega_NR^2 I_b: square the frequency ratio",
                    lambda p, r: dict(k_factor=np.sqrt(r["k_factor"]))),)),
]


# ------------------------------------------------------ more exercises (issue 25, item 6)
RPM = 2 * np.pi / 60


def _solve_4_3_1_5(p):
    from .. import mechanics
    n2 = float(mechanics.gear_output_speed(p["rotor_rpm"], p["teeth_1"], p["teeth_2"]))
    q2 = float(mechanics.gear_output_torque(p["torque"], p["rotor_rpm"], n2))
    return dict(output_rpm=n2, output_torque=q2)


def _solve_4_3_1_6(p):
    from .. import mechanics
    omega = p["rotor_rpm"] * RPM
    energy = float(mechanics.rotational_kinetic_energy(p["inertia"], omega))
    moment = float(mechanics.gyroscopic_moment(p["inertia"], omega, np.radians(p["yaw_deg_s"])))
    return dict(energy=energy, moment=moment)


def _solve_4_3_2_1_5(p):
    from .. import vibrations
    wn = float(vibrations.undamped_natural_frequency(p["mass"], p["stiffness"]))
    xi = float(vibrations.damping_ratio(p["mass"], p["stiffness"], p["damping"]))
    return dict(omega_n=wn, xi=xi, omega_d=float(vibrations.damped_natural_frequency(wn, xi)))


def _solve_4_3_2_1_6(p):
    from .. import vibrations
    wn = float(vibrations.torsional_natural_frequency(p["inertia"], p["stiffness"]))
    return dict(omega_n=wn, f_n=wn / (2 * np.pi))


def _solve_4_3_2_2_5(p):
    from .. import beams
    w = beams.cantilever_frequencies(p["EI"], p["mass_per_length"], p["length"], 3)
    return dict(f=np.asarray(w, float) / (2 * np.pi))


def _solve_4_3_2_2_6(p):
    from .. import beams
    args = (p["EI"], p["mass_per_length"])
    w0 = float(beams.cantilever_frequencies(*args, p["length"], 1)[0])
    w1 = float(beams.cantilever_frequencies(*args, p["length"] * p["factor"], 1)[0])
    w_ei = float(beams.cantilever_frequencies(p["EI"] * p["factor"] ** 4, p["mass_per_length"],
                                              p["length"] * p["factor"], 1)[0])
    return dict(ratio_longer=w1 / w0, ratio_stiffer=w_ei / w0)


def _solve_4_4_1_4(p):
    from .. import loads
    q = float(loads.ideal_rotor_torque(p["wind_speed"], p["radius"], p["rotor_rpm"] * RPM))
    return dict(torque=q, edgewise_moment=float(loads.root_edgewise_moment(q, p["blades"])))


def _solve_4_4_1_5(p):
    from .. import loads
    out = []
    for u in p["wind_speeds"]:
        t = loads.rotor_thrust(u, p["radius"])
        out.append(float(loads.root_flap_moment(t, p["radius"], p["blades"])))
    return dict(flap_moment=np.array(out))


def _solve_4_4_1_6(p):
    from .. import loads
    t = loads.rotor_thrust(p["wind_speed"], p["radius"])
    m = float(loads.root_flap_moment(t, p["radius"], 3))
    d, t0 = p["diameter"], 0.01
    s0 = float(loads.root_flap_stress(m, d / 2, np.pi * d**3 * t0 / 8))
    return dict(wall=t0 * s0 / (p["allowed_mpa"] * 1e6))       # sigma proportional to 1/wall


def _solve_4_4_2_5(p):
    from .. import hinge_spring
    ib = p["mass"] * p["radius"] ** 2 / 3
    k = float(hinge_spring.flap_spring_constant(p["omega_nr"], ib))
    wr = float(hinge_spring.rotating_flap_frequency(p["omega_nr"], p["rotor_speed"]))
    return dict(I_b=ib, K_beta=k, omega_r=wr)


def _solve_4_4_2_6(p):
    from .. import hinge_spring
    return dict(e=float(hinge_spring.hinge_offset(p["omega_r"], p["omega_nr"], p["rotor_speed"])))


def _vary_4_4_2_6(rng):
    wn, speed = float(rng.choice([5.0, 6.0, 7.0])), float(rng.choice([2.0, 3.0, 4.0]))
    stiffening = float(rng.choice([1.1, 1.2, 1.3, 1.4]))       # (omega_R^2 - omega_NR^2)/Omega^2
    return dict(omega_nr=wn, omega_r=round(float(np.sqrt(wn**2 + stiffening * speed**2)), 3),
                rotor_speed=speed)


EXERCISES += [
    Exercise(
        "ex-4-3-1-5", "4.3.1", "apply", "Through the gearbox",
        r"**Compute.** A rotor turning at {rotor_rpm} rpm with a torque of {torque/1000} kN m "
        r"drives a gear of {teeth_1} teeth meshing with one of {teeth_2} teeth. Find the speed "
        r"of the second gear (4.11) and, for an ideal gear pair, the torque on its shaft (4.10).",
        (Part("output_rpm", "speed of gear 2 [rpm]", rtol=0.002),
         Part("output_torque", "torque on shaft 2 [N m]", rtol=0.005)),
        dict(rotor_rpm=30.0, torque=200e3, teeth_1=120, teeth_2=20), _solve_4_3_1_5,
        vary=lambda rng: dict(rotor_rpm=float(rng.choice([20.0, 25.0, 30.0, 40.0])),
                              torque=float(rng.choice([100e3, 150e3, 200e3, 300e3])),
                              teeth_1=int(rng.choice([96, 120, 144])),
                              teeth_2=int(rng.choice([16, 20, 24]))),
        slips=(Slip("the speeds go inversely to the numbers of teeth",
                    lambda p, r: dict(output_rpm=p["rotor_rpm"] * p["teeth_2"] / p["teeth_1"])),)),
    Exercise(
        "ex-4-3-1-6", "4.3.1", "apply", "Energy and gyroscopic moment of a rotor",
        r"**Compute.** A rotor of polar moment of inertia $J = {inertia:tex}$ kg m² turns at "
        r"{rotor_rpm} rpm. Compute its kinetic energy (4.8) and the gyroscopic moment (4.12) "
        r"when the nacelle yaws at {yaw_deg_s}°/s.",
        (Part("energy", "kinetic energy [J]", rtol=0.005),
         Part("moment", "gyroscopic moment [N m]", rtol=0.005)),
        dict(inertia=2.0e6, rotor_rpm=20.0, yaw_deg_s=0.5), _solve_4_3_1_6,
        vary=lambda rng: dict(inertia=float(rng.choice([1.0e6, 2.0e6, 5.0e6])),
                              rotor_rpm=float(rng.choice([15.0, 20.0, 25.0])),
                              yaw_deg_s=float(rng.choice([0.3, 0.5, 1.0]))),
        slips=(Slip("Omega and the yaw rate go in rad/s",
                    lambda p, r: dict(energy=0.5 * p["inertia"] * p["rotor_rpm"] ** 2,
                                      moment=p["inertia"] * p["rotor_rpm"] * p["yaw_deg_s"])),)),
    Exercise(
        "ex-4-3-2-1-5", "4.3.2.1", "apply", "A damped spring-mass system",
        r"**Compute.** A mass of {mass} kg on a spring of {stiffness/1000} kN/m has a damper of "
        r"{damping} N s/m. Find its undamped natural frequency, its damping ratio and the "
        r"frequency of its damped oscillation.",
        (Part("omega_n", "omega_n [rad/s]", rtol=0.002),
         Part("xi", "damping ratio [-]", rtol=0.005),
         Part("omega_d", "omega_d [rad/s]", rtol=0.002)),
        dict(mass=500.0, stiffness=2.0e5, damping=2000.0), _solve_4_3_2_1_5,
        vary=lambda rng: dict(mass=float(rng.choice([200.0, 500.0, 1000.0])),
                              stiffness=float(rng.choice([1e5, 2e5, 5e5])),
                              damping=float(rng.choice([1000.0, 2000.0, 4000.0]))),
        rubric="A light damping ratio barely lowers the frequency: omega_d = omega_n sqrt(1 - "
               "xi^2)."),
    Exercise(
        "ex-4-3-2-1-6", "4.3.2.1", "apply", "Torsional vibration of a drive train",
        r"**Compute.** A rotor of polar inertia $J = {inertia:tex}$ kg m² on a shaft of torsional "
        r"stiffness $k_\theta = {stiffness:tex}$ N m/rad (the generator held fixed). Find the "
        r"natural frequency in rad/s and in Hz.",
        (Part("omega_n", "omega_n [rad/s]", rtol=0.002),
         Part("f_n", "f_n [Hz]", rtol=0.002)),
        dict(inertia=3.0e6, stiffness=1.2e8), _solve_4_3_2_1_6,
        vary=lambda rng: dict(inertia=float(rng.choice([1e6, 2e6, 3e6, 5e6])),
                              stiffness=float(rng.choice([5e7, 1e8, 2e8]))),
        slips=(Slip("f = omega / (2 pi)", lambda p, r: dict(f_n=r["omega_n"] / np.pi)),)),
    Exercise(
        "ex-4-3-2-2-5", "4.3.2.2", "apply", "A uniform tower",
        r"**Compute.** A tower of height {length} m modelled as a uniform cantilever with $EI = "
        r"{EI:tex}$ N m² and {mass_per_length} kg/m: find its first three natural frequencies "
        r"(4.31) in Hz.",
        (Part("f", "first three frequencies [Hz]", V, rtol=0.003),),
        dict(EI=2.0e11, mass_per_length=4000.0, length=80.0), _solve_4_3_2_2_5,
        vary=lambda rng: dict(EI=float(rng.choice([1e11, 2e11, 4e11])),
                              mass_per_length=float(rng.choice([3000.0, 4000.0, 5000.0])),
                              length=float(rng.choice([60.0, 80.0, 100.0])))),
    Exercise(
        "ex-4-3-2-2-6", "4.3.2.2", "analyse", "A longer blade",
        r"**Explain a scaling.** Make the uniform cantilever of Exercise 4.3.2.2-5 {factor} times "
        r"longer. By what factor does its first frequency change with the same $EI$ and mass "
        r"per length? And if $EI$ also grows as the fourth power of the length factor?",
        (Part("ratio_longer", "omega_1 ratio, same EI [-]", rtol=0.002),
         Part("ratio_stiffer", "omega_1 ratio, EI times factor^4 [-]", rtol=0.002)),
        dict(EI=2.0e11, mass_per_length=4000.0, length=80.0, factor=1.2), _solve_4_3_2_2_6,
        vary=lambda rng: dict(EI=2.0e11, mass_per_length=4000.0, length=80.0,
                              factor=float(rng.choice([1.1, 1.2, 1.5, 2.0]))),
        rubric="omega_1 = (beta L)^2 sqrt(EI/(m L^4)): 1/factor^2, and 1 when EI grows as L^4."),
    Exercise(
        "ex-4-4-1-4", "4.4.1", "apply", "Torque of an ideal rotor",
        r"**Compute.** An ideal rotor of radius {radius} m with {blades} blades runs at "
        r"{rotor_rpm} rpm in a {wind_speed} m/s wind. Compute its torque (4.44) and the root "
        r"edgewise moment of one blade (4.46).",
        (Part("torque", "rotor torque [N m]", rtol=0.005),
         Part("edgewise_moment", "root edgewise moment [N m]", rtol=0.005)),
        dict(radius=40.0, blades=3, rotor_rpm=20.0, wind_speed=11.0), _solve_4_4_1_4,
        vary=lambda rng: dict(radius=float(rng.choice([30.0, 40.0, 50.0])), blades=3,
                              rotor_rpm=float(rng.choice([15.0, 18.0, 20.0])),
                              wind_speed=float(rng.choice([9.0, 10.0, 11.0, 12.0]))),
        slips=(Slip("Omega goes in rad/s", lambda p, r: dict(
            torque=r["torque"] * RPM, edgewise_moment=r["edgewise_moment"] * RPM)),)),
    Exercise(
        "ex-4-4-1-5", "4.4.1", "analyse", "The flap moment and the wind",
        r"**Explain a trend.** For the ideal rotor of radius {radius} m with {blades} blades, "
        r"compute the root flap moment (4.41) at {wind_speeds:and} m/s. How does it scale?",
        (Part("flap_moment", "root flap moment at each wind speed [N m]", V, rtol=0.005),),
        dict(radius=40.0, blades=3, wind_speeds=(8.0, 11.0, 14.0)), _solve_4_4_1_5,
        vary=lambda rng: dict(radius=float(rng.choice([30.0, 40.0, 50.0])),
                              blades=int(rng.choice([2, 3])), wind_speeds=(8.0, 11.0, 14.0)),
        rubric="M = (T/B)(2R/3) with T proportional to U^2: the moment grows as U^2."),
    Exercise(
        "ex-4-4-1-6", "4.4.1", "design", "A wall for a stress limit",
        r"**Size a part.** The blade root of the ideal rotor of radius {radius} m (three blades, "
        r"{wind_speed} m/s) is a thin tube of diameter {diameter} m, $I = \pi d^3 t/8$. What wall "
        r"thickness $t$ keeps the flapwise stress (4.42) at {allowed_mpa} MPa?",
        (Part("wall", "wall thickness [m]", rtol=0.005),),
        dict(radius=40.0, wind_speed=11.0, diameter=2.2, allowed_mpa=30.0), _solve_4_4_1_6,
        vary=lambda rng: dict(radius=float(rng.choice([30.0, 40.0, 50.0])),
                              wind_speed=float(rng.choice([10.0, 11.0, 12.0])),
                              diameter=float(rng.choice([1.8, 2.2, 2.6])),
                              allowed_mpa=float(rng.choice([20.0, 30.0, 40.0]))),
        slips=(Slip("c is half the diameter", lambda p, r: dict(wall=2 * r["wall"])),)),
    Exercise(
        "ex-4-4-2-5", "4.4.2", "apply", "A blade hinged on the axis",
        r"**Compute.** A uniform blade of {mass} kg and length {radius} m is hinged on the axis "
        r"($e = 0$, $I_b = m_B R^2/3$) with a spring that gives $\omega_{NR} = {omega_nr}$ rad/s. "
        r"Find $I_b$, the spring constant $K_\beta$ (4.60) and the rotating flap frequency (4.54) "
        r"at $\Omega = {rotor_speed}$ rad/s.",
        (Part("I_b", "flap inertia [kg m^2]", rtol=0.005),
         Part("K_beta", "hinge spring [N m/rad]", rtol=0.005),
         Part("omega_r", "rotating flap frequency [rad/s]", rtol=0.002)),
        dict(mass=1500.0, radius=20.0, omega_nr=4.0, rotor_speed=3.0), _solve_4_4_2_5,
        vary=lambda rng: dict(mass=float(rng.choice([1000.0, 1500.0, 3000.0])),
                              radius=float(rng.choice([15.0, 20.0, 30.0])),
                              omega_nr=float(rng.choice([3.0, 4.0, 5.0])),
                              rotor_speed=float(rng.choice([2.0, 3.0, 4.0]))),
        slips=(Slip("omega_R^2 = omega_NR^2 + Omega^2: add the squares",
                    lambda p, r: dict(omega_r=p["omega_nr"] + p["rotor_speed"])),)),
    Exercise(
        "ex-4-4-2-6", "4.4.2", "analyse", "The offset from two frequencies",
        r"**Infer a parameter.** A blade's flap frequency is {omega_nr} rad/s at rest and "
        r"{omega_r} rad/s at $\Omega = {rotor_speed}$ rad/s. What hinge offset $e$ (4.58) does "
        r"the matching hinge–spring model need?",
        (Part("e", "hinge offset e [-]", rtol=0.01),),
        dict(omega_nr=6.0, omega_r=7.0, rotor_speed=3.0), _solve_4_4_2_6,
        vary=_vary_4_4_2_6),
]
