"""Open design problems: any design that meets the constraints is right.

The checker evaluates the student's design with wecode and lists every constraint it misses,
with the design's own value and the limit (never a reference design).  ``answer`` gives one
feasible design, found by wecode (it is one of many).
"""
from __future__ import annotations

import functools
import warnings

import numpy as np

from ._core import Exercise, Part

# ------------------------------------------------------------------ 3.10: a blade to a target
R, HUB, N_ELEMENTS = 5.0, 0.5, 20
TSR_GRID = np.linspace(2.0, 14.0, 121)
MIN_CHORD = 0.1


def element_radii():
    """Radii of the 20 equal elements of the Section 3.10 rotor (hub 0.5 m, tip 5 m) [m]."""
    edges = np.linspace(HUB, R, N_ELEMENTS + 1)
    return 0.5 * (edges[1:] + edges[:-1])


def _blade_cp(chord, twist_deg, pitch_deg):
    """C_P,max over the grid, its lambda, and how many grid points have no converged solution
    (NaN, left out)."""
    from .. import hawt
    from ._core import _s809
    rotor = hawt.Rotor(R, 3, element_radii(), chord, twist_deg, _s809(), hub_radius=HUB)
    with warnings.catch_warnings():    # the NaN points are counted and reported instead
        warnings.simplefilter("ignore", RuntimeWarning)
        cp = np.asarray(rotor.cp(TSR_GRID, pitch_deg, formula="3.134"))
    if np.all(np.isnan(cp)):
        raise ValueError("no tip speed ratio of 2 to 14 has a converged solution")
    return float(np.nanmax(cp)), float(TSR_GRID[np.nanargmax(cp)]), int(np.isnan(cp).sum())


@functools.lru_cache(maxsize=32)
def _clipped_optimum(chord_limit):
    """One feasible design: the lambda = 7 optimum blade with its chord clipped at the limit."""
    from ._core import _design
    d = _design(7.0, 3)
    chord = np.clip(d.rotor.chord, MIN_CHORD, chord_limit)
    return chord, np.asarray(d.rotor.twist_deg), float(d.pitch_deg)


def _check_blade(p, got):
    chord = np.asarray(got["chord"], float)
    twist = np.asarray(got["twist_deg"], float)
    pitch = float(np.asarray(got["pitch_deg"], float))
    if chord.shape != (N_ELEMENTS,) or twist.shape != (N_ELEMENTS,):
        raise ValueError(f"chord and twist_deg must have {N_ELEMENTS} values, one per element")
    failed = []
    if chord.max() > p["chord_limit"] + 1e-9:
        i = int(chord.argmax())
        failed.append(f"chord limit: your chord is {chord.max():.3f} m at r = "
                      f"{element_radii()[i]:.2f} m, above the {p['chord_limit']} m limit")
    if chord.min() < MIN_CHORD - 1e-9:
        failed.append(f"smallest chord: {chord.min():.3f} m is below {MIN_CHORD} m")
    cp, at, n_nan = _blade_cp(chord, twist, pitch)
    unsolved = (f" ({n_nan} of {TSR_GRID.size} tip speed ratios without a converged solution "
                "left out)") if n_nan else ""
    if cp < p["cp_target"]:
        failed.append(f"power: your blade's C_P,max is {cp:.3f} (at lambda = {at:.1f}), below "
                      f"the target {p['cp_target']}{unsolved}")
    return failed, (f"C_P,max = {cp:.3f} at lambda = {at:.1f}, largest chord {chord.max():.3f} m"
                    + unsolved)


def _blade_answer(p):
    chord, twist, pitch = _clipped_optimum(p["chord_limit"])
    return dict(chord=chord, twist_deg=twist, pitch_deg=pitch)


def _vary_blade(rng):
    limit = round(float(rng.uniform(0.45, 0.7)), 2)
    chord, twist, pitch = _clipped_optimum(limit)
    cp = _blade_cp(chord, twist, pitch)[0]
    return dict(chord_limit=limit, cp_target=float(np.floor((cp - 0.004) * 100) / 100))


# ------------------------------------------------------------------ 4.3.2.1: a soft-stiff tower
STEEL_E = 210e9
STEEL_DENSITY = 7850.0


def _tower_fn_rpm(p, diameter, wall):
    from .. import vibrations
    inertia = np.pi / 64 * (diameter**4 - (diameter - 2 * wall) ** 4)
    k = 3 * STEEL_E * inertia / p["height"] ** 3
    return float(vibrations.undamped_natural_frequency(p["top_mass"], k) * 60 / (2 * np.pi))


def _window(p):
    return 1.1 * p["rpm_max"], 3 * p["rpm_min"] / 1.1


def _check_tower(p, got):
    d, t = float(got["diameter"]), float(got["wall"])
    if not (0 < 2 * t < d):
        raise ValueError("diameter must be > 0 and wall between 0 and diameter/2 (in m)")
    failed = []
    low, high = _window(p)
    f = _tower_fn_rpm(p, d, t)
    if f < low:
        failed.append(f"1P: f_n = {f:.1f} rpm is within 10 % of (or below) 1P at the top speed, "
                      f"{p['rpm_max']} rpm: stiffen the tower")
    if f > high:
        failed.append(f"3P: f_n = {f:.1f} rpm is within 10 % of (or above) 3P at the lowest "
                      f"speed, 3 x {p['rpm_min']} rpm: soften the tower")
    if d > p["max_diameter"]:
        failed.append(f"transport: the diameter {d:.2f} m exceeds {p['max_diameter']} m")
    if d / t > 300:
        failed.append(f"local buckling: d/t = {d / t:.0f} exceeds 300")
    mass = STEEL_DENSITY * np.pi / 4 * (d**2 - (d - 2 * t) ** 2) * p["height"]
    return failed, f"f_n = {f:.1f} rpm in the window {low:.1f}-{high:.1f} rpm, tube mass " \
                   f"{mass / 1e3:.0f} t"


def _tower_answer(p):
    """A tube with f_n at the geometric mean of the window: the first diameter from 3.5 m
    (down, then up to the limit) whose wall, between d/300 and d/10, can put it there."""
    from scipy.optimize import brentq
    low, high = _window(p)
    target = np.sqrt(low * high)
    for d in np.concatenate((np.arange(3.5, 0.99, -0.25), np.arange(3.75, p["max_diameter"]
                                                                     + 1e-9, 0.25))):
        gap = lambda t: _tower_fn_rpm(p, d, t) - target  # noqa: E731
        if gap(d / 300) < 0 < gap(d / 10):
            return dict(diameter=float(d), wall=float(brentq(gap, d / 300, d / 10)))
    raise ValueError("no steel tube of 1 m to the largest diameter fits the window")


def _vary_tower(rng):
    rpm_min = float(rng.integers(8, 14))
    return dict(top_mass=float(rng.integers(8, 16) * 1e4), height=float(rng.integers(60, 101)),
                rpm_min=rpm_min, rpm_max=float(rpm_min + rng.integers(5, 9)), max_diameter=4.3)


#: The full rubric of each design project: (criterion, points, what a top answer shows); 100
#: points in all.  ``rubric(label)`` prints it; the Instructor's guide shows it as a table.
RUBRICS = {
    "design-3-10": (
        ("The design meets every constraint", 30,
         "exercises.check says right: C_P,max at or above the target, every chord between "
         "0.1 m and the limit, a converged solution over the whole lambda grid"),
        ("Start from the optimum", 15,
         "the optimum blade of Section 3.10 (3.111-3.112) for the design lambda, its chord "
         "and twist shown, and where it breaks the chord limit"),
        ("A reasoned change of shape", 20,
         "the chord clipped or refitted inboard where the limit bites, the twist kept (or "
         "re-optimised) there, and the loss in C_P explained by the element's power share"),
        ("Performance evidence", 20,
         "the C_P-lambda curve of the final blade against the optimum blade, the best lambda "
         "and C_P,max, and the effect of the blade pitch"),
        ("Engineering judgement", 15,
         "the trade of chord (material, mould, loads) against power stated with numbers, and "
         "one limit of the BEM model named (tip loss, stall, 3-D effects)")),
    "design-4-3-2-1": (
        ("The design meets every constraint", 30,
         "exercises.check says right: f_n at least 10 % above 1P and 10 % below 3P over the "
         "whole speed range, d at most the limit, d/t <= 300"),
        ("The model set up", 15,
         "k = 3EI/L^3 with I of the thin tube, the top mass, omega_n = sqrt(k/m), and the 1P "
         "and 3P bands over the operating speeds computed"),
        ("A reasoned choice", 20,
         "why soft-stiff (lighter than stiff-stiff), and the lightest wall or the diameter "
         "chosen deliberately, with the mass of steel per metre"),
        ("Dynamic evidence", 20,
         "the amplification factor (4.27) at 1P and 3P for a realistic damping ratio "
         "(1-2 %), and a Campbell-style plot of f_n against 1P and 3P"),
        ("Engineering judgement", 15,
         "what the model leaves out (tower mass, foundation stiffness, the rotor's inertia), "
         "its direction of error, and the margin that covers it")),
}


def rubric_text(label: str) -> str:
    """The rubric of a design project as text (criteria, points, what a top answer shows)."""
    rows = RUBRICS[label]
    return " ".join(f"({i}) {name} [{pts} points]: {top}." for i, (name, pts, top)
                    in enumerate(rows, 1)) + f" Total {sum(r[1] for r in rows)} points."


DESIGNS = [
    Exercise(
        "design-3-10", "3.10", "design", "A blade under a chord limit",
        "Design the blade of the three-bladed, R = 5 m S809 rotor of Section 3.10 on its 20 "
        "elements (radii: wecode.exercises.design.element_radii()): any chord [m] and twist "
        "[deg] per element and a blade pitch [deg]. The chord may nowhere exceed {chord_limit} m "
        "(the mould) nor fall below 0.1 m, and the rotor's C_P,max over 2 <= lambda <= 14 must "
        "be at least {cp_target}.",
        (Part("chord", "20 chords [m]", "vector"), Part("twist_deg", "20 twists [deg]", "vector"),
         Part("pitch_deg", "blade pitch [deg]")),
        dict(chord_limit=0.6, cp_target=0.45), _blade_answer, vary=_vary_blade,
        design=_check_blade,
        rubric=rubric_text("design-3-10")),
    Exercise(
        "design-4-3-2-1", "4.3.2.1", "design", "A soft-stiff tower",
        "A three-bladed rotor runs from {rpm_min} to {rpm_max} rpm on a steel tube tower "
        "(E = 210 GPa) {height} m tall carrying {top_mass} kg at the top (tower mass neglected, "
        "k = 3EI/L^3). Choose the diameter and the wall [m] so that the natural frequency stays "
        "at least 10 % above 1P and 10 % below 3P over the whole range, with a diameter of at "
        "most {max_diameter} m and d/t <= 300.",
        (Part("diameter", "outer diameter [m]"), Part("wall", "wall thickness [m]")),
        dict(top_mass=110e3, height=80.0, rpm_min=10.0, rpm_max=18.0, max_diameter=4.3),
        _tower_answer, vary=_vary_tower, design=_check_tower,
        rubric=rubric_text("design-4-3-2-1")),
]
