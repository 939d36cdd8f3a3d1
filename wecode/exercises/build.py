"""Build it yourself: the student writes a core algorithm, wecode checks it on random cases.

Each :class:`Implementation` has random cases, the expected output computed by wecode's
registered functions (``wecode.equation(number)``, the topic modules), a model answer
(:func:`reference`, the function a notebook's solution cell shows) and known slips: the output
a typical mistake produces, so that a failure can say what went wrong ("your a ignores F",
"you took the root a > 1/2", "radians vs degrees").
"""
from __future__ import annotations

import dataclasses
import inspect
from typing import Callable

import numpy as np

from ._core import Result


@dataclasses.dataclass(frozen=True)
class Implementation:
    name: str
    title: str
    equations: tuple
    cases: Callable          #: numpy Generator -> list of keyword dicts
    expected: Callable       #: case -> output computed by wecode
    reference: Callable      #: the model answer
    slips: tuple = ()        #: (hint, case -> output of the slip)
    rtol: float = 1e-6
    atol: float = 1e-9
    run: Callable | None = None   #: (student function, case) -> output (default: fn(**case))
    advice: str = ""


# ====================================================================== 1. BEM element
def bem_element(local_tsr, solidity, twist_deg, r_over_R, blades, cl0, cl_alpha_per_deg):
    """Axial and angular induction (a, a') of one blade element, Method 2 of Section 3.10.

    Linear lift C_l = cl0 + cl_alpha_per_deg * alpha [deg], drag left out of the induction
    (as in the book); iterate (3.127)-(3.133) with the tip loss factor (3.128).
    """
    a, a_prime = 1 / 3, 0.0
    for _ in range(500):
        phi = np.arctan2(1 - a, (1 + a_prime) * local_tsr)                  # (3.127) [rad]
        F = 2 / np.pi * np.arccos(np.exp(-(blades / 2) * (1 - r_over_R)
                                         / (r_over_R * np.sin(phi))))      # (3.128)
        cl = cl0 + cl_alpha_per_deg * (np.degrees(phi) - twist_deg)        # (3.129), lift line
        a_new = 1 / (1 + 4 * F * np.sin(phi) ** 2 / (solidity * cl * np.cos(phi)))   # (3.131)
        ap_new = 1 / (4 * F * np.cos(phi) / (solidity * cl) - 1)           # (3.133)
        if abs(a_new - a) < 1e-12 and abs(ap_new - a_prime) < 1e-12:
            break
        a, a_prime = 0.5 * (a + a_new), 0.5 * (a_prime + ap_new)           # relaxed
    return a_new, ap_new


def _bem_variant(case, *, no_f=False, ap_plus=False):
    """The model answer with a slip switched on (the output a typical mistake gives)."""
    lr, sig, th, x, b = (case[k] for k in ("local_tsr", "solidity", "twist_deg", "r_over_R",
                                            "blades"))
    a, ap = 1 / 3, 0.0
    for _ in range(2000):
        phi = np.arctan2(1 - a, (1 + ap) * lr)
        F = 1.0 if no_f else 2 / np.pi * np.arccos(np.exp(-(b / 2) * (1 - x) / (x * np.sin(phi))))
        cl = case["cl0"] + case["cl_alpha_per_deg"] * (np.degrees(phi) - th)
        a_new = 1 / (1 + 4 * F * np.sin(phi) ** 2 / (sig * cl * np.cos(phi)))
        ap_new = 1 / (4 * F * np.cos(phi) / (sig * cl) + (1 if ap_plus else -1))
        if abs(a_new - a) < 1e-13 and abs(ap_new - ap) < 1e-13:
            break
        a, ap = 0.5 * (a + a_new), 0.5 * (ap + ap_new)
    return np.array([a_new, ap_new])


def _bem_cases(rng, n=8):
    from .. import hawt
    out = []
    while len(out) < n:
        x = float(rng.uniform(0.3, 0.9))
        lr = float(rng.uniform(1.5, 7.0))
        b = int(rng.choice([2, 3]))
        cl_design = float(rng.uniform(0.8, 1.1))
        phi = float(hawt.optimum_relative_wind_angle(lr))
        chord = float(hawt.optimum_chord(x, phi, b, cl_design))   # R = 1 m
        sig = float(b * chord / (2 * np.pi * x)) * float(rng.uniform(0.7, 1.3))
        cl_alpha = float(rng.uniform(0.09, 0.11))
        cl0 = float(rng.uniform(0.2, 0.45))
        alpha_d = (cl_design - cl0) / cl_alpha
        twist = float(np.degrees(phi) - alpha_d + rng.uniform(-1.5, 1.5))
        case = dict(local_tsr=lr, solidity=sig, twist_deg=twist, r_over_R=x, blades=b,
                    cl0=cl0, cl_alpha_per_deg=cl_alpha)
        a, ap = _bem_expected(case)
        if np.isfinite(a) and 0.05 < a < 0.38:       # momentum branch, no high-thrust switch
            out.append(case)
    return out


def _bem_expected(case):
    """a and a' from wecode's BEM solver (a one-element rotor of radius 1 m)."""
    from .. import hawt
    from ..airfoils import LinearAirfoil
    x, b = case["r_over_R"], case["blades"]
    chord = case["solidity"] * 2 * np.pi * x / b
    foil = LinearAirfoil(case["cl0"], case["cl_alpha_per_deg"], 0.0)
    rotor = hawt.Rotor(1.0, b, np.array([x]), np.array([chord]), np.array([case["twist_deg"]]),
                       foil, hub_radius=0.0, dr=np.array([0.01]))
    sol = rotor.solve(case["local_tsr"] / x, 0.0)
    if not bool(np.all(sol.converged)) or bool(np.any(sol.high_induction)):
        return np.array([np.nan, np.nan])
    return np.array([float(np.asarray(sol.a)[0]), float(np.asarray(sol.a_prime)[0])])


# ====================================================================== 2. simplified method
def simplified_alpha(local_tsr, solidity, section_pitch_deg, cl0, cl_alpha_per_rad,
                     tip_loss=1.0):
    """Angle of attack [rad] of the simplified method, the right root of (3.139)."""
    tp = np.radians(section_pitch_deg)
    d1 = np.cos(tp) - local_tsr * np.sin(tp)                              # (3.143)
    d2 = np.sin(tp) + local_tsr * np.cos(tp)                              # (3.144)
    k = 4 * tip_loss / solidity
    q1 = cl0 * d2 - k * np.sin(tp) * d1                                   # (3.140)
    q2 = cl_alpha_per_rad * d2 + cl0 * d1 - k * (d1 * np.cos(tp) - d2 * np.sin(tp))  # (3.141)
    q3 = cl_alpha_per_rad * d1 + k * d2 * np.cos(tp)                      # (3.142)
    return (-q2 + np.sqrt(q2**2 - 4 * q1 * q3)) / (2 * q3)               # (3.139), a < 1/2


def _simplified_q(case, *, tip_loss=None, pitch_rad=None):
    from .. import equation
    tp = np.radians(case["section_pitch_deg"]) if pitch_rad is None else pitch_rad
    lr, sig = case["local_tsr"], case["solidity"]
    f = case["tip_loss"] if tip_loss is None else tip_loss
    d1, d2 = equation("3.143")(tp, lr), equation("3.144")(tp, lr)
    return (equation("3.140")(case["cl0"], d1, d2, tp, sig, f),
            equation("3.141")(case["cl0"], case["cl_alpha_per_rad"], d1, d2, tp, sig, f),
            equation("3.142")(case["cl_alpha_per_rad"], d1, d2, tp, sig, f))


def _simplified_expected(case, root="right", **kw):
    from .. import equation
    return float(equation("3.139")(*_simplified_q(case, **kw), root=root))


def _simplified_cases(rng, n=10):
    out = []
    while len(out) < n:
        case = dict(local_tsr=float(rng.uniform(2.0, 8.0)), solidity=float(rng.uniform(0.02, 0.12)),
                    section_pitch_deg=float(rng.uniform(-2.0, 6.0)),
                    cl0=float(rng.uniform(0.2, 0.5)),
                    cl_alpha_per_rad=float(rng.uniform(5.0, 6.3)),
                    tip_loss=float(rng.uniform(0.6, 0.98)))
        lo, hi = (_simplified_expected(case, root=r) for r in ("left", "right"))
        if np.isfinite(hi) and abs(hi - lo) > 1e-3:
            out.append(case)
    return out


# ====================================================================== 3. single stream tube
def streamtube(tsr, solidity, cl_alpha_per_rad, cd0, n_azimuth=144):
    """Induction a and C_P of the single stream tube (3.156), (3.164), symmetric linear airfoil."""
    phi = 2 * np.pi * np.arange(n_azimuth) / n_azimuth          # periodic trapezoidal rule

    def thrust_side(a):                                       # right side of (3.156)
        alpha = np.arctan2((1 - a) * np.cos(phi), tsr + (1 - a) * np.sin(phi))   # (3.149)
        w2 = (tsr + (1 - a) * np.sin(phi)) ** 2 + ((1 - a) * np.cos(phi)) ** 2    # (U_rel/U)^2
        return solidity / 8 * np.mean(w2 * cl_alpha_per_rad * alpha * np.cos(alpha + phi))

    lo, hi = 0.0, 0.5                                         # a < 1/2: bisection on the balance
    for _ in range(80):
        mid = 0.5 * (lo + hi)
        if mid * (1 - mid) - thrust_side(mid) < 0:
            lo = mid
        else:
            hi = mid
    a = 0.5 * (lo + hi)
    alpha = np.arctan2((1 - a) * np.cos(phi), tsr + (1 - a) * np.sin(phi))
    w2 = (tsr + (1 - a) * np.sin(phi)) ** 2 + ((1 - a) * np.cos(phi)) ** 2
    cp = tsr * solidity / 2 * np.mean(w2 * (cl_alpha_per_rad * alpha * np.sin(alpha)
                                            - cd0 * np.cos(alpha)))                 # (3.164)
    return a, cp


def _streamtube_cases(rng, n=6):
    out = []
    while len(out) < n:
        case = dict(tsr=float(rng.uniform(3.0, 7.0)), solidity=float(rng.uniform(0.05, 0.2)),
                    cl_alpha_per_rad=float(rng.uniform(5.5, 6.5)),
                    cd0=float(rng.uniform(0.005, 0.02)))
        if np.all(np.isfinite(_streamtube_expected(case))) and \
                _streamtube_expected(case)[0] < 0.45:
            out.append(case)
    return out


def _streamtube_expected(case):
    from .. import vawt
    foil = vawt.SymmetricLinearAirfoil(case["cl_alpha_per_rad"], case["cd0"])
    res = vawt.single_streamtube(case["tsr"], case["solidity"], foil, errors="flag")
    return np.array([float(np.asarray(res.a)), float(np.asarray(res.cp))])


def _streamtube_closed_form(case):
    from .. import vawt
    a = float(vawt.high_tsr_induction(case["tsr"], case["solidity"], case["cl_alpha_per_rad"]))
    return np.array([a, np.nan])


# ====================================================================== 4. Myklestad
def myklestad_determinant(omega, masses, EI, lengths, rotor_speed=0.0):
    """Frequency determinant of the Myklestad method (4.34)-(4.38): zero at a natural frequency.

    Stations from the free end (index 0) to the root; ``lengths[i]`` and ``EI[i]`` belong to
    the section inboard of mass i.  Two passes (y, theta) = (1, 0) and (0, 1) at the tip; the
    determinant y_1 theta_2 - y_2 theta_1 at the root has the roots of (4.38) and no poles.
    """
    m, ei, ln = (np.broadcast_to(np.asarray(v, float), np.shape(masses)) for v in
                 (masses, EI, lengths))
    radius = np.cumsum(ln[::-1])[::-1]                       # r of each mass, hub at r = 0
    tension = np.cumsum(m * rotor_speed**2 * radius)                    # (4.33): outboard sum
    ends = []
    for y, theta in ((1.0, 0.0), (0.0, 1.0)):
        M, S = 0.0, 0.0
        for i in range(m.size):
            F = tension[i]
            S = S - m[i] * omega**2 * y                                              # (4.34)
            M = (M - S * (ln[i] - F * ln[i]**3 / (3 * ei[i])) + F * theta * ln[i]) \
                / (1 - F * ln[i]**2 / (2 * ei[i]))                                     # (4.35)
            # (4.37) and (4.36), both with the slope theta_i of the station before
            y = y + theta * ln[i] + M * ln[i]**2 / (2 * ei[i]) + S * ln[i]**3 / (3 * ei[i])
            theta = theta + M * ln[i] / ei[i] + S * ln[i]**2 / (2 * ei[i])
        ends.append((y, theta))
    (y1, t1), (y2, t2) = ends
    return y1 * t2 - y2 * t1


def _myklestad_variant(omega, masses, EI, lengths, rotor_speed=0.0, *, printed_434=False):
    """(4.34) as printed, with the extra -F theta term: the erratum a student may follow."""
    m, ei, ln = (np.broadcast_to(np.asarray(v, float), np.shape(masses)) for v in
                 (masses, EI, lengths))
    radius = np.cumsum(ln[::-1])[::-1]
    tension = np.cumsum(m * rotor_speed**2 * radius)
    ends = []
    for y, theta in ((1.0, 0.0), (0.0, 1.0)):
        M, S = 0.0, 0.0
        for i in range(m.size):
            F = tension[i]
            S = S - m[i] * omega**2 * y - (F * theta if printed_434 else 0.0)
            M = (M - S * (ln[i] - F * ln[i]**3 / (3 * ei[i])) + F * theta * ln[i]) \
                / (1 - F * ln[i]**2 / (2 * ei[i]))
            y = y + theta * ln[i] + M * ln[i]**2 / (2 * ei[i]) + S * ln[i]**3 / (3 * ei[i])
            theta = theta + M * ln[i] / ei[i] + S * ln[i]**2 / (2 * ei[i])
        ends.append((y, theta))
    (y1, t1), (y2, t2) = ends
    return y1 * t2 - y2 * t1


def _myklestad_cases(rng, n=3):
    from .. import beams
    out = []
    for i in range(n):
        n_st = int(rng.integers(8, 14))
        if i == 0:       # a uniform beam at rest: (4.31) is the limit
            masses, ei, ln = beams.uniform_beam_stations(float(rng.uniform(1e6, 2e7)),
                                                         float(rng.uniform(40, 120)),
                                                         float(rng.uniform(10, 30)), n_st)
            speed = 0.0
        else:
            masses, ei, ln = beams.tapered_beam_stations(
                float(rng.uniform(10, 30)), float(rng.uniform(80, 150)),
                float(rng.uniform(20, 50)), float(rng.uniform(1e7, 4e7)),
                float(rng.uniform(5e5, 2e6)), n_masses=n_st)
            speed = float(rng.uniform(1.0, 4.0))
        out.append(dict(masses=np.asarray(masses), EI=np.asarray(ei), lengths=np.asarray(ln),
                        rotor_speed=speed))
    return out


def _myklestad_expected(case):
    from .. import beams
    return np.asarray(beams.myklestad_frequencies(case["masses"], case["EI"], case["lengths"],
                                                  case["rotor_speed"], 3), float)


def _roots(fn, case, upper):
    """The first three roots of ``fn(omega, **case)`` on (0, upper]; poles are skipped."""
    from scipy.optimize import brentq
    grid = np.linspace(1e-3 * upper, upper, 160)
    vals = np.array([float(fn(w, **case)) for w in grid])
    roots = []
    for a, b, fa, fb in zip(grid[:-1], grid[1:], vals[:-1], vals[1:]):
        if np.sign(fa) != np.sign(fb) and np.isfinite(fa) and np.isfinite(fb):
            x = brentq(lambda w: float(fn(w, **case)), a, b, xtol=1e-12, rtol=1e-12)
            if abs(float(fn(x, **case))) <= abs(fa) + abs(fb):      # a root, not a pole
                roots.append(x)
        if len(roots) == 3:
            break
    return np.array(roots + [np.nan] * (3 - len(roots)))


def _myklestad_run(fn, case):
    upper = 1.25 * _myklestad_expected(case)[2]
    return _roots(fn, case, upper)


# ====================================================================== 5. flap ODE
def flap_rhs(t, state, rotor_speed, spring_term, offset_term, gravity_term):
    """Right side of the linearized flap equation (4.75) as a first-order system.

    ``state`` = (beta [rad], d beta/dt [rad/s]); azimuth psi = Omega t (0 with the blade down).
    """
    beta, rate = state
    psi = rotor_speed * t
    accel = -(rotor_speed**2 * (1 + offset_term) + gravity_term * np.cos(psi)
              + spring_term) * beta
    return np.array([rate, accel])


def _flap_cases(rng, n=12):
    return [dict(t=float(rng.uniform(0, 20)),
                 state=np.array([float(rng.uniform(-0.1, 0.1)), float(rng.uniform(-0.3, 0.3))]),
                 rotor_speed=float(rng.uniform(0.5, 4.0)), spring_term=float(rng.uniform(0, 20)),
                 offset_term=float(rng.uniform(0.01, 0.2)), gravity_term=float(rng.uniform(0.1, 2)))
            for _ in range(n)]


def _flap_expected(case, **change):
    from .. import hinge_spring
    c = dict(case, **change)
    beta, rate = c["state"]
    accel = hinge_spring.flap_acceleration(beta, c["rotor_speed"] * c["t"], c["rotor_speed"],
                                           c["spring_term"], c["offset_term"], c["gravity_term"])
    return np.array([rate, float(accel)])


def _flap_psi_deg(case):
    out = _flap_expected(case)
    beta = case["state"][0]
    psi = np.degrees(case["rotor_speed"] * case["t"])
    out[1] = -(case["rotor_speed"]**2 * (1 + case["offset_term"])
               + case["gravity_term"] * np.cos(psi) + case["spring_term"]) * beta
    return out


IMPLEMENTATIONS = {
    impl.name: impl for impl in [
        Implementation(
            "bem_element", "The BEM element solution (Method 2 with tip loss)",
            ("3.127", "3.128", "3.129", "3.131", "3.133"), _bem_cases, _bem_expected,
            bem_element,
            slips=(("your a ignores F: the tip loss factor (3.128) belongs in (3.131) and "
                    "(3.133)", lambda c: _bem_variant(c, no_f=True)),
                   ("your a' has the wrong sign in (3.133): a' = 1/(4F cos(phi)/(sigma' C_l) - 1)",
                    lambda c: _bem_variant(c, ap_plus=True))),
            rtol=1e-5, atol=1e-7,
            advice="Return (a, a_prime). Angles: numpy's trigonometry takes radians; twist_deg "
                   "and the lift line are in degrees."),
        Implementation(
            "simplified_alpha", "The simplified method's quadratic (3.139)",
            ("3.139", "3.140", "3.141", "3.142", "3.143", "3.144"), _simplified_cases,
            _simplified_expected, simplified_alpha,
            slips=(("you took the other root of (3.139): the larger one is the right-hand "
                    "intersection of Figure 3.32, with a < 1/2",
                    lambda c: _simplified_expected(c, root="left")),
                   ("your q's ignore F: the tip loss factor multiplies 4/sigma' in (3.140)-(3.142)",
                    lambda c: _simplified_expected(c, tip_loss=1.0)),
                   ("you returned degrees: return alpha in radians",
                    lambda c: np.degrees(_simplified_expected(c))),
                   ("radians vs degrees: section_pitch_deg must be converted before np.sin/np.cos",
                    lambda c: _simplified_expected(c, pitch_rad=c["section_pitch_deg"]))),
            rtol=1e-9, atol=1e-12,
            advice="Return alpha in radians, the larger root."),
        Implementation(
            "streamtube", "The single stream tube balance (3.156) and C_P (3.164)",
            ("3.149", "3.156", "3.164"), _streamtube_cases, _streamtube_expected, streamtube,
            slips=(("that is the closed-form estimate (3.170); solve the balance (3.156) "
                    "itself", _streamtube_closed_form),),
            rtol=1e-5, atol=1e-7,
            advice="Return (a, cp) with a < 1/2; average over the revolution with the periodic "
                   "trapezoidal rule (144 azimuths)."),
        Implementation(
            "myklestad_determinant", "The Myklestad recursion (4.33)-(4.38)",
            ("4.33b", "4.34", "4.35", "4.36", "4.37", "4.38"), _myklestad_cases,
            _myklestad_expected, myklestad_determinant,
            slips=(("your tension ignores the rotation: F_i of (4.33) is the centrifugal force "
                    "of every mass outboard of station i",
                    lambda c: _myklestad_expected(dict(c, rotor_speed=0.0))),
                   ("you used (4.34) as printed, with the extra -F theta term: that is an "
                    "erratum (see the Errata page); S_{i+1} = S_i - m_i omega^2 y_i",
                    lambda c: _roots(lambda w, **k: _myklestad_variant(w, **k, printed_434=True),
                                     c, 1.25 * _myklestad_expected(c)[2]))),
            rtol=2e-6, atol=1e-9, run=_myklestad_run,
            advice="Station 0 is the free end (the tip); the roots are found from your "
                   "function's sign changes, so any scaling of the determinant works (poles are "
                   "skipped)."),
        Implementation(
            "flap_rhs", "The linearized flap equation (4.75)",
            ("4.75",), _flap_cases, _flap_expected, flap_rhs,
            slips=(("your centrifugal term ignores the offset: Omega^2 (1 + epsilon)",
                    lambda c: _flap_expected(c, offset_term=0.0)),
                   ("your equation has no gravity term G cos(psi)",
                    lambda c: _flap_expected(c, gravity_term=0.0)),
                   ("radians vs degrees: psi = Omega t is in radians",
                    _flap_psi_deg)),
            rtol=1e-9, atol=1e-12,
            advice="Return [d beta/dt, d^2 beta/dt^2]; the restoring terms carry a minus sign."),
    ]
}


def implementations() -> list[str]:
    """Names of the functions of the build-it-yourself track."""
    return list(IMPLEMENTATIONS)


def _impl(name) -> Implementation:
    try:
        return IMPLEMENTATIONS[name]
    except KeyError:
        raise KeyError(f"unknown implementation {name!r}; implementations() lists "
                       f"{', '.join(IMPLEMENTATIONS)}") from None


def reference(name: str) -> Callable:
    """The model answer of ``name`` (a plain numpy function, as a notebook's solution shows)."""
    return _impl(name).reference


def _show(case) -> str:
    parts = []
    for k, v in case.items():
        arr = np.asarray(v)
        parts.append(f"{k}={float(v):.6g}" if arr.ndim == 0 else f"{k}=<{arr.size} values>")
    return ", ".join(parts)


def _close(impl, got, want) -> bool:
    got, want = np.asarray(got, float), np.asarray(want, float)
    if got.shape != want.shape:
        return False
    ok = np.isclose(got, want, rtol=impl.rtol, atol=impl.atol) | (np.isnan(got) & np.isnan(want))
    return bool(np.all(ok))


#: A near miss: every output within this many times the tolerance (a loose stopping rule, a
#: rounded constant), not a slip of the formula.
NEAR_MISS = 30.0


def _near_miss(impl, got, want) -> bool:
    got, want = np.asarray(got, float), np.asarray(want, float)
    if got.shape != want.shape or not np.all(np.isfinite(got) == np.isfinite(want)):
        return False
    fin = np.isfinite(want)
    return bool(np.all(np.abs(got[fin] - want[fin])
                       <= NEAR_MISS * (impl.atol + impl.rtol * np.abs(want[fin]))))


def _is_wecodes(fn) -> bool:
    """``fn`` is one of wecode's own functions (its model answers, its topic functions)."""
    import functools
    while isinstance(fn, functools.partial):
        fn = fn.func
    module = getattr(fn, "__module__", None) or ""
    return module == "wecode" or module.startswith("wecode.")


def _matches(impl, slip, case, got) -> bool:
    try:
        alt = np.asarray(slip(case), float)
    except (ValueError, ArithmeticError):
        return False
    return _close(impl, got, alt) or (alt.shape == got.shape and bool(np.all(
        np.isnan(alt) | np.isclose(got, alt, rtol=impl.rtol, atol=impl.atol))))


#: A known slip is named when it explains at least this share of the differing cases (one
#: case may fit two slips, e.g. F close to 1 inboard; a degenerate case may fit none).
SLIP_SHARE = 0.75


def _slip_hint(impl, cases, outcomes, bad) -> str | None:
    """The known slip that explains the most differing cases, if it explains enough."""
    best, text = 0, None
    for hint, slip in impl.slips:
        n = sum(_matches(impl, slip, cases[i], outcomes[i][1]) for i in bad)
        if n > best:
            best, text = n, hint
    return text if best >= SLIP_SHARE * len(bad) else None


def _outcome(impl, run, fn, case):
    """(wecode's output, the student's output or the exception raised)."""
    want = np.asarray(impl.expected(case), float)
    try:
        got = np.asarray(run(fn, case), float)
    except Exception as exc:   # the student's code: reported, never raised
        return want, exc
    if got.shape != want.shape and got.size == want.size:
        got = got.reshape(want.shape)
    return want, got


def _unknown_slip(impl, cases, outcomes, first) -> str:
    """The hint for a difference that no known slip explains: which cases and outputs differ."""
    bad = [i for i, (w, g) in enumerate(outcomes)
           if not isinstance(g, Exception) and not _close(impl, g, w)]
    want, got = outcomes[first]
    which = ""
    if want.size > 1 and got.shape == want.shape:
        off = ~np.isclose(got, want, rtol=impl.rtol, atol=impl.atol)
        which = (f"; output{'s' if off.sum() > 1 else ''} "
                 f"{', '.join(str(j + 1) for j in np.flatnonzero(off.ravel()))} of {want.size} "
                 "differ")
    agree = [i for i in range(len(cases)) if i not in bad
             and not isinstance(outcomes[i][1], Exception)]
    text = (f"no known slip matches: case {first + 1} ({_show(cases[first])}) differs{which}; "
            f"{len(bad)} of {len(cases)} cases differ "
            f"({', '.join(str(i + 1) for i in bad)})")
    if agree:
        text += (f", {len(agree)} agree ({', '.join(str(i + 1) for i in agree)}): what sets the "
                 "differing cases apart?")
    return text + (" " + impl.advice if impl.advice else "")


def check_implementation(name: str, fn: Callable, seed: int = 0) -> Result:
    """Run the student's ``fn`` on random cases and compare with wecode.

    Returns a :class:`~wecode.exercises.Result`: ``ok``, and a message that names the first
    failing case (its inputs, what wecode gives, what ``fn`` gave) and a hint: the known slip
    the output matches; "close" for a near miss (within 30 tolerances: a loose convergence
    tolerance, a rounded constant); otherwise which cases and outputs differ.  wecode's own
    functions (:func:`reference` included) are refused: the point is to write your own.
    """
    impl = _impl(name)
    if not callable(fn):
        raise ValueError(f"fn must be a function, got {type(fn).__name__}")
    if _is_wecodes(fn):
        return Result(name, False, f"{name}: this is wecode's own function "
                      f"({getattr(fn, '__module__', '')}.{getattr(fn, '__name__', '')}): "
                      "write your own, the check compares it with wecode.")
    cases = impl.cases(np.random.default_rng([seed, 21]))
    run = impl.run or (lambda f, c: f(**c))
    outcomes = []
    for i, case in enumerate(cases):
        want, got = _outcome(impl, run, fn, case)
        if isinstance(got, NotImplementedError):
            return Result(name, False, f"{name}: not written yet (the function raises "
                          "NotImplementedError).")
        if isinstance(got, Exception):
            return Result(name, False, f"{name}: case {i + 1} raised "
                          f"{type(got).__name__}: {got}\n  inputs: {_show(case)}")
        outcomes.append((want, got))
    bad = [i for i, (w, g) in enumerate(outcomes) if not _close(impl, g, w)]
    if not bad:
        return Result(name, True, f"{name}: right: {len(cases)} random cases agree with "
                      f"wecode (rtol {impl.rtol:g}).")
    first = bad[0]
    want, got = outcomes[first]
    hint = _slip_hint(impl, cases, outcomes, bad)
    if hint is None and all(_near_miss(impl, outcomes[i][1], outcomes[i][0]) for i in bad):
        hint = (f"close: tighten your convergence tolerance (or iterate longer), and keep "
                f"full precision: the outputs must agree to rtol {impl.rtol:g}")
    if hint is None:
        hint = _unknown_slip(impl, cases, outcomes, first)
    with np.printoptions(precision=6):
        return Result(name, False, f"{name}: case {first + 1} of {len(cases)} differs from "
                      f"wecode.\n  inputs: {_show(cases[first])}\n  wecode: {want}\n  yours:  "
                      f"{got}\n  hint: {hint}")


def source(name: str) -> str:
    """The source code of the model answer (for the instructor's notebook)."""
    return inspect.getsource(reference(name))
