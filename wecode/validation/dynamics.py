"""Validation cases of Sections 4.3.1-4.4.2: vibrations, time integration, ideal rotor loads
and the hinge-spring flap model."""
from __future__ import annotations

import functools

import numpy as np
from scipy import integrate

from ._case import ValidationCase, validation_case
from ._format import pct, sci
from .references import HODGES_RUTKOWSKI_MODE1

__all__ = ["EXAMPLE_SPEEDS", "frequency_from_zero_crossings"]

#: Rotor speeds [rad/s] at which the hinge-spring model is compared with the beam.
EXAMPLE_SPEEDS = np.linspace(0.5, 6.0, 12)
_MATCH_SPEED = 3.0


def _w():
    """The topic modules this file uses, as one namespace of their public names."""
    import types
    import wecode.beams
    import wecode.hinge_spring
    import wecode.loads
    import wecode.vibrations
    ns = {}
    for mod in (wecode.vibrations, wecode.beams, wecode.hinge_spring, wecode.loads):
        ns.update({name: getattr(mod, name) for name in mod.__all__})
    return types.SimpleNamespace(**ns)


@functools.lru_cache(maxsize=None)
def _example_blade_frequencies():
    """First flap frequency of the 20 m example blade at 0, 3 rad/s and EXAMPLE_SPEEDS:
    Myklestad (100 masses) and Rayleigh-Ritz."""
    w = _w()
    from ..hinge_spring.figures import EXAMPLE_BLADE as b
    ei, mu, length = b["bending_stiffness"], b["mass_per_length"], b["length"]
    speeds = np.concatenate([[0.0, _MATCH_SPEED], EXAMPLE_SPEEDS])
    myk = w.myklestad_frequencies(*w.uniform_beam_stations(ei, mu, length, 100),
                                  rotor_speed=speeds, n_modes=1)[:, 0]
    ritz = w.rotating_cantilever_flap_frequencies(ei, mu, length, speeds)[:, 0]
    return b, speeds, myk, ritz


_BLADE_COND = "uniform 20 m blade (ρ̃ = 75 kg/m, EI = 1.5 × 10⁷ N m²), Ω = 0.5-6 rad/s"


@validation_case("hinge-spring-myklestad")
def hinge_spring_against_myklestad() -> ValidationCase:
    w = _w()
    b, speeds, myk, _ = _example_blade_frequencies()
    c = w.hinge_spring_constants(b["mass_per_length"] * b["length"], b["length"], myk[1],
                                 myk[0], _MATCH_SPEED)
    err = float(np.max(np.abs(c.rotating_frequency(speeds[2:]) / myk[2:] - 1)))
    no_offset = float(np.max(np.abs(w.rotating_flap_frequency(myk[0], speeds[2:]) / myk[2:] - 1)))
    tol = 0.01
    return ValidationCase(
        "hinge-spring-myklestad", "hinge–spring flap model, e and K_β from two frequencies",
        ("4.56", "4.58", "4.59", "4.60", "4.74"),
        "Myklestad's method (100 masses) on the elastic blade", "self-consistency",
        "first flap frequency ω_R(Ω)", err, tol,
        f"max |Δω|/ω = {pct(err)} (without offset, (4.56): {pct(no_offset)})", f"≤ {pct(tol)}",
        _BLADE_COND + f"; matched at 0 and {_MATCH_SPEED:g} rad/s", "4.4.2",
        source_type="the one-mode model against the beam it stands for",
        tolerance_reason="1 % is the accuracy a one-mode hinge model is used for; without "
                         "the offset the error is several times larger, so the row shows "
                         "what e adds")


@validation_case("myklestad-ritz")
def myklestad_against_rayleigh_ritz() -> ValidationCase:
    _, _, myk, ritz = _example_blade_frequencies()
    err = float(np.max(np.abs(myk / ritz - 1)))
    tol = 3e-3
    return ValidationCase(
        "myklestad-ritz", "Myklestad's method", ("4.33a", "4.33b", "4.34", "4.35", "4.36",
                                                 "4.37", "4.38"),
        "Rayleigh–Ritz solution of the rotating cantilever", "self-consistency",
        "first flap frequency ω(Ω)", err, tol, f"max |Δω|/ω = {pct(err)}", f"≤ {pct(tol)}",
        _BLADE_COND + ", 100 masses", "4.4.2", source_type="another method inside wecode",
        tolerance_reason="the rotating lumped-mass error at 100 masses (about 0.3 %, first "
                         "order in the spacing)")


@validation_case("ritz-hodges-rutkowski")
def rayleigh_ritz_against_hodges_rutkowski() -> ValidationCase:
    w = _w()
    speeds = np.array(list(HODGES_RUTKOWSKI_MODE1), float)
    got = w.rotating_cantilever_flap_frequencies(1.0, 1.0, 1.0, speeds)[:, 0]
    err = float(np.max(np.abs(got - list(HODGES_RUTKOWSKI_MODE1.values()))))
    tol = 6e-5
    return ValidationCase(
        "ritz-hodges-rutkowski", "Rayleigh–Ritz rotating cantilever (the reference curve)", (),
        "Hodges & Rutkowski (1981), Table 1", "independent reference",
        "non-dimensional first flap frequency", err, tol, f"max |Δω̄| = {sci(err)}",
        f"≤ {sci(tol, None)}",
        f"uniform beam, Ω̄ = {speeds.min():g}-{speeds.max():g}", "4.4.2",
        source_type="published table",
        tolerance_reason="half a unit of the 4th printed decimal (5 × 10⁻⁵) and 10⁻⁵ for "
                         "the Ritz truncation")


def _spring_mass_ivp(mass, stiffness, damping, x0, v0, t, force=None):
    """x(t) of m ẍ + c ẋ + k x = f(t) by scipy's DOP853 (the right side written out here)."""
    km, cm = stiffness / mass, damping / mass
    if force is None:
        rhs = lambda tt, y: [y[1], -km * y[0] - cm * y[1]]
    else:
        rhs = lambda tt, y: [y[1], force(tt) / mass - km * y[0] - cm * y[1]]
    sol = integrate.solve_ivp(rhs, (0.0, t[-1]), [x0, v0], t_eval=t, method="DOP853",
                              rtol=1e-11, atol=1e-13)
    return sol.y[0]


@validation_case("free-vibration-ivp")
def free_vibration_against_time_integration() -> ValidationCase:
    w = _w()
    m, k, x0, v0 = 2.5, 400.0, 0.05, -0.8
    t = np.linspace(0.0, 3.0, 301)
    worst = 0.0
    damping = (0.0, 0.05, 1.0, 2.5)
    for xi in damping:
        c = xi * w.critical_damping(m, k)
        worst = max(worst, float(np.max(np.abs(
            w.damped_free_response(t, m, k, c, x0, v0) - _spring_mass_ivp(m, k, c, x0, v0, t)))))
    tol = 1e-9
    return ValidationCase(
        "free-vibration-ivp", "free vibration, closed forms", ("4.21", "4.23"),
        "numerical integration of m ẍ + c ẋ + k x = 0 (scipy DOP853, rtol 10⁻¹¹)",
        "self-consistency", "displacement x(t) [m]", worst, tol, f"max |Δx| = {sci(worst)} m",
        f"≤ {sci(tol, None)} m", "m = 2.5 kg, k = 400 N/m, ξ = "
        + ", ".join(f"{x:g}" for x in damping) + "; x₀ = 0.05 m, v₀ = −0.8 m/s; 3 s",
        "4.3.2.1", source_type="time integration of the same equation of motion",
        tolerance_reason="the integrator's tolerances (rtol 10⁻¹¹, atol 10⁻¹³) on a 0.05 m "
                         "response allow about 10⁻¹⁰ m")


@validation_case("forced-vibration-ivp")
def forced_vibration_against_time_integration() -> ValidationCase:
    w = _w()
    m, k, f0, xi = 2.0, 800.0, 30.0, 0.5
    wn = w.undamped_natural_frequency(m, k)
    c = xi * w.critical_damping(m, k)
    worst = 0.0
    ratios = (0.5, 1.0, 2.0)
    for ratio in ratios:
        om = ratio * wn
        t_end = 23.0 / (xi * wn) + 8 * np.pi / om     # the transient has decayed by e⁻²³
        t = np.linspace(t_end - 4 * 2 * np.pi / om, t_end, 401)
        x = _spring_mass_ivp(m, k, c, 0.0, 0.0, t, lambda tt: f0 * np.sin(om * tt))
        amp = np.max(np.abs(x))
        worst = max(worst, float(np.max(np.abs(w.forced_response(t, m, k, c, f0, om) - x)) / amp))
    tol = 1e-7
    return ValidationCase(
        "forced-vibration-ivp", "forced vibration, steady response", ("4.25", "4.26", "4.27"),
        "numerical integration of (4.24) from rest until the transient has died out",
        "self-consistency", "steady response x(t), relative to its amplitude", worst, tol,
        f"max |Δx|/X = {sci(worst)}", f"≤ {sci(tol, None)}",
        "ω/ω_n = " + ", ".join(f"{r:g}" for r in ratios) + f", ξ = {xi:g}", "4.3.2.1",
        source_type="time integration of the same equation of motion",
        tolerance_reason="the transient has decayed by e⁻²³ ≈ 10⁻¹⁰; with the integrator's "
                         "tolerances 10⁻⁷ of the amplitude bounds what is left")


def frequency_from_zero_crossings(t, x):
    """Angular frequency [rad/s] of a sampled oscillation x(t) from the mean spacing of its
    upward zero crossings, each located by linear interpolation between samples."""
    s = np.sign(x)
    idx = np.nonzero((s[:-1] < 0) & (s[1:] >= 0))[0]
    tc = t[idx] - x[idx] * (t[idx + 1] - t[idx]) / (x[idx + 1] - x[idx])
    return 2 * np.pi / np.mean(np.diff(tc))


@validation_case("flapping-ivp")
def flap_frequency_against_time_integration() -> ValidationCase:
    w = _w()
    omega, wnr = 2.0, 3.5
    worst = 0.0
    for e in (0.15,):
        eps = w.offset_term(e)
        res = w.simulate_flapping(0.01, omega, wnr**2, eps, revolutions=20)
        f = frequency_from_zero_crossings(res.t, res.beta)
        worst = max(worst, abs(f / w.rotating_flap_frequency(wnr, omega, eps) - 1))
    tol = 1e-6
    return ValidationCase(
        "flapping-ivp", "hinge–spring model, rotating flap frequency", ("4.61", "4.75"),
        "zero crossings of the integrated flapping equation (4.75) (scipy DOP853)",
        "self-consistency", "flap frequency ω_R", float(worst), tol,
        f"|Δω|/ω = {sci(worst)}", f"≤ {sci(tol, None)}",
        f"Ω = {omega:g} rad/s, ω_NR = {wnr:g} rad/s, e = 0.15, no gravity, 20 revolutions",
        "4.4.2", source_type="time integration of the same equation of motion",
        tolerance_reason="zero crossings interpolated linearly between output samples, "
                         "averaged over 20 revolutions: of order 10⁻⁷ of the period")


@validation_case("root-moment-quad")
def root_flap_moment_against_quadrature() -> ValidationCase:
    w = _w()
    from ..constants import AIR_DENSITY
    rho, u, radius, blades = AIR_DENSITY, 11.0, 30.0, 3
    quad, _ = integrate.quad(lambda x: x * (8 / 9) * 0.5 * rho * u**2 * 2 * np.pi * x, 0, radius)
    err = float(abs(w.root_flap_moment(w.rotor_thrust(u, radius, air_density=rho), radius, blades)
                    / (quad / blades) - 1))
    tol = 1e-12
    return ValidationCase(
        "root-moment-quad", "ideal rotor root flap moment", ("4.40", "4.41"),
        "adaptive quadrature of r dT over the Betz rotor", "numerical check",
        "root flap moment", err, tol, f"|ΔM|/M = {sci(err)}", f"≤ {sci(tol, None)}",
        f"U = {u:g} m/s, R = {radius:g} m, B = {blades}, ρ = {rho:g} kg/m³", "4.4.1",
        source_type="quadrature of the closed form's own integrand",
        tolerance_reason="the quadrature of a polynomial is exact to rounding (10⁻¹⁵); the "
                         "row checks the factor 2R/3 and the 1/B, not the load model")
