"""The classroom notebooks' extra exercises (not in the book), checkable like the book's.

Labels ``extra-<section>-<letter>`` follow the notebooks' headings ("Extra exercise 3.10-A").
Their numbers are the notebooks' own; each ``solve`` recomputes them with the topic modules.
They are not seeded (problem sets use the book's exercises and the design problems).
"""
from __future__ import annotations

import functools
import warnings

import numpy as np

from ._core import Exercise, Part, Slip, _choice, _design
from .chapter3 import RISE_FALL
from .chapter4 import ERRATUM_4_59, REFUSED_4_59

V = "vector"
RPM = 2 * np.pi / 60


def _x(label, section, level, title, parts, solve, **kw):
    return Exercise(label, section, level, title, STATEMENTS[label].strip(), parts, {}, solve,
                    **kw)


# ----------------------------------------------------------------------------- Chapter 3
def _solve_3_10_a(p):
    rotor = _design(7.0, 3, (2.5, 4.5)).rotor
    tsr = np.linspace(2.0, 14.0, 241)
    with warnings.catch_warnings():     # at -4 deg a few points have no solution (NaN)
        warnings.simplefilter("ignore", RuntimeWarning)
        best = max((float(np.nanmax(rotor.cp(tsr, pitch, formula="3.134"))), float(pitch))
                   for pitch in np.arange(-4.0, 4.5, 0.5))
    return dict(pitch_deg=best[1], cp_max=best[0])


def _solve_3_12_a(p):
    from .. import hawt
    cp = np.array([float(hawt.wilson_max_power_coefficient(8.0, b)) for b in (1, 2, 3)])
    return dict(cp_max=cp, gains=np.diff(cp))


@functools.lru_cache(maxsize=None)
def _viterna_torques():
    from .. import hawt
    from ..airfoils import Airfoil
    osu = hawt.nrel_phase_vi_polar("osu")
    out = {}
    for ar in (11.0, 5.0):
        ext = hawt.extend_polar_viterna(osu["alpha_deg"], osu["cl"], osu["cd"], aspect_ratio=ar)
        foil = Airfoil(ext["alpha_deg"], ext["cl"], ext["cd"])
        out[ar] = np.asarray(hawt.nrel_phase_vi(foil).torque([7.0, 20.0], 71.9,
                                                              air_density=1.246))
    return out


def _solve_3_13_a(p):
    t = _viterna_torques()
    return dict(torque_ar11=t[11.0], torque_ar5=t[5.0], affected="20")


def _solve_3_14_a(p):
    from .. import vawt
    sigma = 2 * 0.2 / 2.0
    opt = vawt.closed_form_optimum(sigma, 2 * np.pi, 0.012)
    num = vawt.single_streamtube(opt.tsr, sigma, vawt.SymmetricLinearAirfoil(2 * np.pi, 0.012))
    return dict(tsr_opt=float(opt.tsr), cp_max=float(opt.cp), cp_numerical=float(num.cp))


# ----------------------------------------------------------------------------- 4.3.1
def _solve_4_3_1_a(p):
    from .. import mechanics
    length = 25.0
    x = np.linspace(0.0, length, 101)
    moment = mechanics.uniform_load_bending_moment(x, 600.0, length)
    shape = 1 - 0.8 * x / length
    stress = mechanics.max_bending_stress(moment, 0.4 * shape, 3e-3 * shape**3)
    return dict(max_stress=float(stress.max()), x_max=float(x[np.argmax(stress)]))


def _solve_4_3_1_b(p):
    from .. import mechanics
    omega = 18 * RPM
    alpha = omega / 10.0                                         # constant deceleration
    torque = float(3e6 * alpha)                                  # (4.7): Q = J alpha
    return dict(braking_torque=torque,
                energy=float(mechanics.rotational_kinetic_energy(3e6, omega)))


def _solve_4_3_1_c(p):
    from .. import mechanics
    omega = mechanics.gear_output_speed(15 * RPM, 80, 1)
    return dict(generator_rpm=float(omega / RPM),
                inertia_factor=float(mechanics.refer_to_shaft(50.0, 80.0)
                                     / mechanics.refer_to_shaft(50.0, 100.0)))


# ----------------------------------------------------------------------------- 4.3.2.1
E_STEEL, D_OUT, WALL, HEIGHT, TOP_MASS = 210e9, 3.5, 0.020, 80.0, 110e3


def _tower_wn(wall, mass=TOP_MASS):
    from .. import vibrations
    inertia = np.pi / 64 * (D_OUT**4 - (D_OUT - 2 * wall) ** 4)
    return float(vibrations.undamped_natural_frequency(mass, 3 * E_STEEL * inertia / HEIGHT**3))


def _solve_4_3_2_1_a(p):
    from scipy.optimize import brentq

    from .. import vibrations
    low, high = 1.1 * 18.0, 3 * 10.0 / 1.1
    target = np.sqrt(low * high) * RPM
    wall = brentq(lambda w: _tower_wn(w) - target, 0.005, 0.2)
    omega = np.linspace(10, 18, 801) * RPM
    amp3 = vibrations.amplitude_ratio(3 * omega / _tower_wn(wall), 0.02).max()
    return dict(window_rpm=np.array([low, high]), wall=float(wall),
                amplification_3p=float(amp3))


def _solve_4_3_2_1_b(p):
    area = np.pi / 4 * (D_OUT**2 - (D_OUT - 2 * WALL) ** 2)
    m_eff = TOP_MASS + 0.25 * 7850.0 * area * HEIGHT
    wn, wn_eff = _tower_wn(WALL), _tower_wn(WALL, m_eff)
    return dict(direction="fall", f_n=wn_eff / (2 * np.pi), percent=100 * (wn_eff / wn - 1))


def _solve_4_3_2_1_c(p):
    from .. import vibrations
    wn = _tower_wn(WALL)
    wd = vibrations.damped_natural_frequency(wn, 0.005)
    return dict(amplification=float(vibrations.amplitude_ratio(1.0, 0.005)),
                cycles=float(np.log(10) / (0.005 * wn) * wd / (2 * np.pi)))


# ----------------------------------------------------------------------------- 4.3.2.2
def _example_blade(**change):
    from ..beams.figures import EXAMPLE_BLADE
    return dict(EXAMPLE_BLADE, **change)


def _crossing(p_harmonic, blade):
    from scipy.optimize import brentq

    from .. import beams
    st = beams.tapered_beam_stations(**blade, n_masses=100)
    def gap(rpm):
        return beams.myklestad_frequencies(*st, rpm * RPM, 1)[0] - p_harmonic * rpm * RPM
    return brentq(gap, 1.0, 200.0, xtol=1e-6)


@functools.lru_cache(maxsize=None)
def _crossings():
    blade = _example_blade()
    return _crossing(3, blade), _crossing(2, blade)


def _solve_4_3_2_2_a(p):
    rpm3, rpm2 = _crossings()
    # (EI y'')'' - (F y')' = rho omega^2 y is unchanged by EI -> k EI, omega, Omega -> sqrt(k)
    return dict(rpm_3p=rpm3, rpm_2p=rpm2, ei_factor=(33.75 / rpm2) ** 2)


def _myklestad_error(n):
    from .. import beams
    euler = beams.cantilever_frequencies(1.05e7, 75.0, 20.0, 3)
    st = beams.uniform_beam_stations(1.05e7, 75.0, 20.0, n)
    return 100 * (beams.myklestad_frequencies(*st, rotor_speed=0.0, n_modes=3) / euler - 1)


def _solve_4_3_2_2_b(p):
    n3 = next(n for n in range(10, 200, 5) if abs(_myklestad_error(n)[2]) < 0.1)
    return dict(error_40=_myklestad_error(40), stations=float(n3))


def _solve_4_3_2_2_c(p):
    from .. import beams
    heavy = beams.tapered_beam_stations(**_example_blade(mass_per_length_tip=45.0),
                                        n_masses=100)
    rest = beams.tapered_beam_stations(**_example_blade(), n_masses=100)
    f_heavy = beams.myklestad_frequencies(*heavy, rotor_speed=0.0, n_modes=1)[0] / (2 * np.pi)
    f_rest = beams.myklestad_frequencies(*rest, rotor_speed=0.0, n_modes=1)[0] / (2 * np.pi)
    return dict(direction="fall" if f_heavy < f_rest else "rise", f_heavy=float(f_heavy))


# ----------------------------------------------------------------------------- 4.4
def _solve_4_4_2_a(p):
    from .. import hinge_spring
    c = hinge_spring.hinge_spring_constants(1500.0, 20.0, 5.1, 4.0, 3.0)
    w4 = float(c.rotating_frequency(4.0))
    return dict(Z=float(hinge_spring.rotational_stiffening_ratio(5.1, 4.0, 3.0)),
                e=c.hinge_offset, omega_r=w4, ratio_to_1p=w4 / 4.0)


def _solve_4_4_1_a(p):
    from .. import loads
    small = loads.ideal_rotor_loads(12.0, 35.0, 7.0, 3)
    large = loads.ideal_rotor_loads(12.0, 70.0, 7.0, 3)
    return {f"{k}_factor": float(large[k] / small[k])
            for k in ("thrust", "flap_moment", "torque", "rotor_speed")}


def _section_2_blade():
    from .. import hinge_spring
    return hinge_spring.hinge_spring_constants(6000.0, 35.0, 5.6, 5.0, 2.4)


def _solve_4_4_2_b(p):
    from scipy.optimize import brentq

    from .. import hinge_spring, loads
    target = 0.1 * loads.ideal_rotor_loads(12.0, 35.0, 7.0, 3)["flap_moment"]
    ib = _section_2_blade().flap_inertia
    q = brentq(lambda q: abs(hinge_spring.yaw_gyroscopic_moment(q, 2.4, azimuth=0.0,
                                                                flap_inertia=ib)) - target,
               0.0, 10.0)
    return dict(yaw_rate_deg=float(np.degrees(q)))


def _printed_4_4_2_b(p, right):
    return dict(yaw_rate_deg=right["yaw_rate_deg"] / (1 - _section_2_blade().hinge_offset))


TWENTY = {"20 m/s": "20", "7": "7", "7 m/s": "7", "twenty": "20", "seven": "7"}

#: The statements (Markdown), shown by the notebooks (notebooks/sync_exercises.py writes them).
STATEMENTS = {
    "extra-3-10-a": r"""
Pitching the blades changes the curve. Using the **linear blade**, find the blade pitch
(between −4° and +4°, in steps of 0.5°) that gives the largest maximum $C_P$, and that
maximum. *Hint:* `built.cp(tsr, p)` for each pitch `p`.""",
    "extra-3-12-a": r"""
At λ = 8 and without drag, how much does each added blade gain, from one to two and from two
to three blades? Why does the gain shrink?""",
    "extra-3-13-a": r"""
The Viterna–Corrigan extension needs an aspect ratio, which sets the drag of the blade at
90° ($C_{d,\max} = 1.11 + 0.018\,AR$). FAST used AR = 11. Build a rotor whose S809 elements
use the measured OSU table extended with **AR = 5** instead (hint:
`wecode.hawt.nrel_phase_vi_polar("osu")`, `wecode.hawt.extend_polar_viterna`, `wecode.Airfoil`, and
`wecode.hawt.nrel_phase_vi(polars=<an airfoil>)`), and compare its torque at 7 m/s and 20 m/s with
the AR = 11 version. Which wind speed is affected, and why?""",
    "extra-3-14-a": r"""
A straight-blade rotor has two blades of chord 0.2 m on a radius of 2 m, with the linear
airfoil above (C_l,α = 2π, C_d,0 = 0.012, no stall).

1. Use the closed forms to find its best tip speed ratio and its maximum power coefficient.
2. Solve the single stream tube model at that tip speed ratio. How far is the closed-form C_P
   from it?

Work it out before you run the next cells.""",
    "extra-4-3-1-a": r"""
The blade of Section 1 tapers, so its section properties fall towards the tip. Suppose
$I(x) = 3\times10^{-3}\,(1 - 0.8\,x/L)^3$ m⁴ and $c(x) = 0.4\,(1 - 0.8\,x/L)$ m. **Predict**
whether the largest stress is still at the root, then compute the stress along the blade and
find where it is largest.""",
    "extra-4-3-1-b": r"""
The rotor of Section 2 runs at 18 rpm. A mechanical brake must stop it within 10 s. What
constant braking torque is needed, and how much energy does the brake absorb?""",
    "extra-4-3-1-c": r"""
With a ratio of 1:80 instead of 1:100, at what speed does the generator of Section 3 run, and
by what factor does its inertia referred to the rotor shaft change? **Predict** the factor first
from Eq. (4.11).""",
    "extra-4-3-2-1-a": r"""
Designers usually keep the natural frequency at least 10 % away from the forcing frequencies over
the whole operating range. For this rotor (10–18 rpm, three blades) a soft-stiff tower therefore
needs $1.1 \times 18\ \text{rpm} \le f_n \le 3 \times 10\ \text{rpm} / 1.1$.

**(a)** Is this window open at all? **(b)** Keeping the diameter of 3.5 m and the height, which
wall thickness puts $f_n$ in the middle of the window (geometric mean of its ends)? **(c)** What
is then the largest 3P amplification in the operating range with $\xi = 0.02$?

Work it out before you run the next cells.""",
    "extra-4-3-2-1-b": r"""
The model above ignores the tower's own mass. A common first estimate adds about a quarter of
it to the top mass. The original tube (3.5 m diameter, 20 mm wall, 80 m) is steel of density
7850 kg/m³. **Predict** whether the natural frequency rises or falls and by roughly how much,
then compute it.""",
    "extra-4-3-2-1-c": r"""
With the rotor parked, the aerodynamic damping is gone and the damping ratio may be as low as
$\xi = 0.005$. A gust excites the original tower at its natural frequency. **Predict** the
amplification $xk/F_0$ at resonance, and how many cycles it takes for a free vibration to decay
to a tenth of its amplitude; then check with `wecode`.""",
    "extra-4-3-2-2-a": r"""
A three-bladed rotor with the example blades is to run at a fixed speed of **27 rpm**.

1. At what rotor speed (rpm) does the first flapwise mode cross 3P, and at what speed 2P?
   Is 27 rpm at least 10 % away from each crossing?
2. The designer stiffens the blade (EI at root and tip multiplied by the same factor, the mass
   unchanged). By what factor must EI grow to put the 2P crossing 25 % above the operating
   speed, at 33.75 rpm?
3. Check the answer to 2 with a scaling argument: multiplying EI by k and every frequency —
   natural frequencies and the rotor speed alike — by √k leaves the rotating beam equation
   $(EI\,y'')'' - (F y')' = \tilde\rho\,\omega^2 y$ (with $F \propto \Omega^2$) unchanged.""",
    "extra-4-3-2-2-b": r"""
The error of the Myklestad method for a beam at rest falls with the square of the station
spacing (Section 2). With 10 stations the first frequency of the uniform beam is off by the
amount printed there. **Predict** the error with 40 stations, then check. How many stations are
needed to get mode 3 within 0.1 %?""",
    "extra-4-3-2-2-c": r"""
A tip brake adds mass near the tip. Increase the tip mass per length of the example blade from
30 to 45 kg/m, keeping everything else. **Predict** whether the first flap frequency at rest
rises or falls, then check, and say what happens to the 3P crossing speed.""",
    "extra-4-4-1-a": r"""
The rotor of Section 1 (35 m, 12 m/s, λ = 7, three blades) is scaled up to 70 m at the same wind
speed and tip speed ratio. **Predict** the factors by which the thrust, the root flapwise moment
and the rotor speed change, then check with `wecode.loads.ideal_rotor_loads`.""",
    "extra-4-4-2-a": r"""
A two-bladed rotor has blades of 20 m and 1500 kg. Their first flap frequency is 4.0 rad/s at
rest and 5.1 rad/s at 3.0 rad/s.

1. What are $Z$ and the hinge offset $e$?
2. What does the model predict for the rotating flap frequency at 4.0 rad/s?
3. Is the blade's flap frequency above 1P at that speed, and by how much?

*Work it out before you run the next cells.*""",
    "extra-4-4-2-b": r"""
For the 35 m blade of Section 2 at 2.4 rad/s, what steady yaw rate makes the amplitude of the
gyroscopic flap moment (4.76) equal to 10 % of the steady root flapwise moment of Section 1?

The answer depends on $I_b$: use the $(1-e)^2$ of (4.59) (with the textbook's printed
$(1-e)^3$ the yaw rate comes out larger by $1/(1-e)$).""",
}

EXTRAS = [
    _x("extra-3-10-a", "3.10", "design", "The best blade pitch of the linear blade",
       (Part("pitch_deg", "best pitch [deg]", atol=0.01, rtol=0),
        Part("cp_max", "its largest C_P [-]", atol=0.002, rtol=0)), _solve_3_10_a),
    _x("extra-3-12-a", "3.12", "analyse", "What each blade gains",
       (Part("cp_max", "C_P,max for B = 1, 2, 3 at lambda = 8 [-]", V, atol=0.001, rtol=0),
        Part("gains", "gains 1 -> 2 and 2 -> 3 [-]", V, atol=0.001, rtol=0)), _solve_3_12_a,
       rubric="The tip-loss term falls as B^(-2/3): each blade removes less of what remains."),
    _x("extra-3-13-a", "3.13", "analyse", "The Viterna aspect ratio",
       (Part("torque_ar11", "torque at 7 and 20 m/s with AR = 11 [N m]", V, rtol=0.005),
        Part("torque_ar5", "torque at 7 and 20 m/s with AR = 5 [N m]", V, rtol=0.005),
        _choice("affected", "the wind speed affected: '7' or '20'", "7", "20", **TWENTY)),
       _solve_3_13_a,
       rubric="At 7 m/s every element is inside the measured table; at 20 m/s the extension "
              "(its C_d,max) sets the post-stall drag."),
    _x("extra-3-14-a", "3.14", "apply", "Closed forms against the stream tube",
       (Part("tsr_opt", "closed-form best lambda [-]", atol=0.01, rtol=0),
        Part("cp_max", "closed-form C_P,max [-]", atol=0.002, rtol=0),
        Part("cp_numerical", "stream tube C_P at that lambda [-]", atol=0.002, rtol=0)),
       _solve_3_14_a),
    _x("extra-4-3-1-a", "4.3.1", "analyse", "Where the stress is largest",
       (Part("max_stress", "largest stress [Pa]", rtol=0.005),
        Part("x_max", "where it is [m]", atol=0.13, rtol=0)), _solve_4_3_1_a),
    _x("extra-4-3-1-b", "4.3.1", "apply", "Stopping the rotor",
       (Part("braking_torque", "constant braking torque [N m]", rtol=0.005),
        Part("energy", "energy absorbed [J]", rtol=0.005)), _solve_4_3_1_b),
    _x("extra-4-3-1-c", "4.3.1", "apply", "A smaller gearbox ratio",
       (Part("generator_rpm", "generator speed [rpm]", rtol=0.002),
        Part("inertia_factor", "factor on the referred inertia [-]", rtol=0.002)),
       _solve_4_3_1_c,
       slips=(Slip("(4.11): the referred inertia goes as n^2", lambda p, r: dict(
           inertia_factor=np.sqrt(r["inertia_factor"]))),)),
    _x("extra-4-3-2-1-a", "4.3.2.1", "design", "A soft-stiff tower",
       (Part("window_rpm", "the window's ends [rpm]", V, rtol=0.002),
        Part("wall", "wall thickness [m]", rtol=0.005),
        Part("amplification_3p", "largest 3P amplification [-]", rtol=0.01)),
       _solve_4_3_2_1_a),
    _x("extra-4-3-2-1-b", "4.3.2.1", "analyse", "The tower's own mass",
       (_choice("direction", "'rise' or 'fall'", "rise", "fall", **RISE_FALL),
        Part("f_n", "natural frequency with a quarter of the tower mass [Hz]", rtol=0.003),
        Part("percent", "change [%]", atol=0.1, rtol=0)), _solve_4_3_2_1_b),
    _x("extra-4-3-2-1-c", "4.3.2.1", "analyse", "A parked rotor",
       (Part("amplification", "x k/F0 at resonance [-]", rtol=0.005),
        Part("cycles", "cycles to decay to a tenth [-]", rtol=0.01)), _solve_4_3_2_1_c,
       slips=(Slip("that is the decay to a half: a tenth needs ln 10",
                   lambda p, r: dict(cycles=r["cycles"] * np.log(2) / np.log(10))),)),
    _x("extra-4-3-2-2-a", "4.3.2.2", "design", "Keeping clear of 2P and 3P",
       (Part("rpm_3p", "3P crossing [rpm]", rtol=0.003),
        Part("rpm_2p", "2P crossing [rpm]", rtol=0.003),
        Part("ei_factor", "factor on EI for the 2P crossing at 33.75 rpm [-]", rtol=0.005)),
       _solve_4_3_2_2_a,
       slips=(Slip("frequencies scale as sqrt(EI): the factor on EI is the square of the "
                   "speed ratio", lambda p, r: dict(ei_factor=np.sqrt(r["ei_factor"]))),)),
    _x("extra-4-3-2-2-b", "4.3.2.2", "analyse", "How many stations",
       (Part("error_40", "errors of modes 1-3 with 40 stations [%]", V, atol=0.002, rtol=0.02),
        Part("stations", "stations for mode 3 within 0.1 % (multiples of 5)", atol=0, rtol=0)),
       _solve_4_3_2_2_b),
    _x("extra-4-3-2-2-c", "4.3.2.2", "analyse", "A heavier tip",
       (_choice("direction", "'rise' or 'fall'", "rise", "fall", **RISE_FALL),
        Part("f_heavy", "first flap frequency at rest [Hz]", rtol=0.002)), _solve_4_3_2_2_c),
    _x("extra-4-4-2-a", "4.4.2", "apply", "Matching a two-bladed rotor",
       (Part("Z", "stiffening ratio [-]", rtol=0.002), Part("e", "hinge offset [-]", rtol=0.01),
        Part("omega_r", "rotating flap frequency at 4 rad/s [rad/s]", rtol=0.002),
        Part("ratio_to_1p", "omega_R / Omega [-]", rtol=0.002)), _solve_4_4_2_a),
    _x("extra-4-4-1-a", "4.4.1", "analyse", "A bigger rotor",
       (Part("thrust_factor", "thrust [-]", rtol=0.002),
        Part("flap_moment_factor", "flapwise moment [-]", rtol=0.002),
        Part("torque_factor", "torque [-]", rtol=0.002),
        Part("rotor_speed_factor", "rotor speed [-]", rtol=0.002)), _solve_4_4_1_a),
    _x("extra-4-4-2-b", "4.4.2", "apply", "Yawing the blade of Section 2",
       (Part("yaw_rate_deg", "yaw rate [deg/s]", rtol=0.005),), _solve_4_4_2_b,
       slips=(Slip(ERRATUM_4_59, _printed_4_4_2_b, accept=True, refused=REFUSED_4_59),)),
]
