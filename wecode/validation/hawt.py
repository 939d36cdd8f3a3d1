"""Validation cases of Sections 3.10-3.13: the BEM solver, the simplified method, (3.145),
the ideal rotor and the NREL Phase VI rotor."""
from __future__ import annotations

import functools
import warnings

import numpy as np
from scipy import integrate, optimize

from ..constants import BETZ_LIMIT
from ._case import ValidationCase, validation_case
from ._format import pct, sci
from .references import INGRAM_2011, TABLE_3_2

__all__ = ["ingram_2011_rotor", "ingram_2011_solution", "ideal_cp_by_integral_over_a",
           "phase_vi_at_7ms"]

_BEM_EQS = tuple(f"3.{n}" for n in range(124, 134))   # Method 2 and its iteration


def _hawt():
    import wecode
    return wecode


def ingram_2011_rotor():
    """The rotor of Ingram's (2011) BEM example as a :class:`wecode.hawt.Rotor` (see INGRAM_2011)."""
    w = _hawt()
    d = INGRAM_2011
    foil = w.LinearAirfoil(0.0, d["cl_alpha_per_deg"], 0.0)
    return w.hawt.Rotor(d["radius"], d["blades"], d["r"], d["chord"], 90.0 - d["gamma_deg"], foil,
                        hub_radius=d["hub_radius"])


def ingram_2011_solution(method=2):
    """The BEM solution of Ingram's example at λ = 8 without tip loss (``method`` of Rotor.solve)."""
    return ingram_2011_rotor().solve(INGRAM_2011["tsr"], tip_loss=False, method=method)


@functools.lru_cache(maxsize=None)
def _ingram_errors():
    sol = ingram_2011_solution()
    d = INGRAM_2011
    return (float(np.max(np.abs(sol.a[1:] - d["a"]))),
            float(np.max(np.abs(sol.a_prime[1:] - d["a_prime"]))),
            float(np.max(np.abs(90.0 - sol.phi_deg[1:] - d["beta_deg"]))))


_INGRAM_REF = ("Ingram (2011) BEM example, as converged by Ning for the CCBlade.jl test suite")
_INGRAM_COND = ("R = 5 m, B = 3, λ = 8, C_l = 0.084 α (deg), C_d = 0, no tip loss; "
                "5 elements r = 1-5 m")


@validation_case("bem-ingram-a")
def bem_ingram_axial_induction() -> ValidationCase:
    err = _ingram_errors()[0]
    tol = INGRAM_2011["tolerance_a"]
    return ValidationCase("bem-ingram-a", "BEM, Method 2 (bracketed root in φ)", _BEM_EQS,
                          _INGRAM_REF, "peer code", "axial induction a per element", err, tol,
                          f"max |Δa| = {sci(err)}", f"|Δa| ≤ {sci(tol, None)}", _INGRAM_COND, "3.10")


@validation_case("bem-ingram-a-prime")
def bem_ingram_angular_induction() -> ValidationCase:
    err = _ingram_errors()[1]
    tol = INGRAM_2011["tolerance_a"]
    return ValidationCase("bem-ingram-a-prime", "BEM, Method 2 (bracketed root in φ)", _BEM_EQS,
                          _INGRAM_REF, "peer code", "angular induction a′ per element", err,
                          tol, f"max |Δa′| = {sci(err)}", f"|Δa′| ≤ {sci(tol, None)}", _INGRAM_COND,
                          "3.10")


@validation_case("bem-ingram-phi")
def bem_ingram_inflow_angle() -> ValidationCase:
    err = _ingram_errors()[2]
    tol = INGRAM_2011["tolerance_beta_deg"]
    return ValidationCase("bem-ingram-phi", "BEM, Method 2 (bracketed root in φ)", _BEM_EQS,
                          _INGRAM_REF, "peer code", "inflow angle β = 90° − φ per element",
                          err, tol, f"max |Δβ| = {sci(err)}°", f"|Δβ| ≤ {sci(tol, None)}°",
                          _INGRAM_COND, "3.10")


def _s809_design_rotor(n=20):
    w = _hawt()
    foil = w.hawt.s809_airfoil()
    dp = foil.design_point()
    r = w.hawt.element_midpoints(5.0, n, 0.5)
    blade = w.hawt.optimum_blade(7.0, blades=3, radius=5.0, r=r,
                                 cl_design=dp.cl, alpha_design_deg=dp.alpha_deg)
    return (w.hawt.Rotor(5.0, 3, r, blade.chord, blade.twist_deg, foil, hub_radius=0.5),
            blade.pitch_deg)


@validation_case("bem-fixed-point")
def bem_against_the_books_iteration() -> ValidationCase:
    rotor, tip = _s809_design_rotor()
    tsr = np.linspace(3.0, 12.0, 10)
    worst, n = 0.0, 0
    for tip_loss in (True, False):
        fp = rotor.solve(tsr, tip, method="fixed_point", tip_loss=tip_loss)
        br = rotor.solve(tsr, tip, method=2, tip_loss=tip_loss)
        both = (fp.converged & br.converged & (np.abs(br.alpha_deg) < 10)
                & (fp.ct_local < 0.9) & (fp.a < 0.5))
        n += int(both.sum())
        worst = max(worst, float(np.max(np.abs(br.a - fp.a)[both])),
                    float(np.max(np.abs(br.a_prime - fp.a_prime)[both])))
    tol = 1e-8
    return ValidationCase(
        "bem-fixed-point", "BEM, Method 2 (bracketed root in φ)", _BEM_EQS,
        "the book's fixed-point iteration (3.124)-(3.133), where it converges",
        "independent method", "a and a′ per element", worst, tol,
        f"max |Δa|, |Δa′| = {sci(worst)} on {n} elements", f"≤ {sci(tol, None)}",
        "S809 rotor designed by Sec. 3.10.1 (λ = 7, 20 elements); λ = 3-12, with and without "
        "tip loss; unstalled elements (|α| < 10°, C_T,r < 0.9)", "3.10")


@validation_case("bem-ideal-rotor")
def bem_converges_to_the_ideal_rotor() -> ValidationCase:
    w = _hawt()
    foil = w.LinearAirfoil(0.0, 0.1, 0.0)
    lam, n = 6.0, 160
    r = w.hawt.element_midpoints(1.0, n)
    blade = w.hawt.optimum_blade(lam, blades=3, radius=1.0, r=r,
                                 cl_design=1.0, alpha_design_deg=10.0)
    rotor = w.hawt.Rotor(1.0, 3, r, blade.chord, blade.twist_deg, foil)
    sol = rotor.solve(lam, blade.pitch_deg, tip_loss=False)
    cp = w.hawt.power_coefficient_equal_elements(lam, sol.local_tsr, np.radians(sol.phi_deg),
                                                 sol.cl, sol.cd, sol.F)
    err = float(abs(cp - w.hawt.ideal_max_power_coefficient(lam)))
    tol = 1e-4
    return ValidationCase(
        "bem-ideal-rotor", "BEM with the power sum (3.136)", ("3.134", "3.135", "3.136"),
        "the ideal rotor with wake rotation (Sec. 3.5), C_P,max(λ)", "limit",
        "power coefficient C_P", err, tol, f"|ΔC_P| = {sci(err)}", f"≤ {sci(tol, None)}",
        f"optimum blade, no drag, no tip loss, λ = {lam:g}, {n} equal elements", "3.10")


@validation_case("glauert-junction")
def glauert_high_thrust_meets_momentum() -> ValidationCase:
    w = _hawt()
    err = float(abs(w.hawt.axial_induction_high_thrust(0.96) - 0.4))
    tol = 3e-4
    return ValidationCase(
        "glauert-junction", "Glauert's empirical high-thrust relation", ("3.132",),
        "momentum theory C_T = 4a(1 − a), which reaches 0.96 at a = 0.4", "limit",
        "a where the branches meet", err, tol, f"|Δa| = {sci(err)}", f"≤ {sci(tol, None)}",
        "F = 1, C_T,r = 0.96", "3.10")


@validation_case("simplified-vs-method1")
def simplified_against_method1() -> ValidationCase:
    w = _hawt()
    foil = w.hawt.naca4415_wf1_airfoil()
    r = w.hawt.element_midpoints(5.0, 10, 0.5)
    dp = foil.design_point()
    blade = w.hawt.optimum_blade(7.0, blades=3, radius=5.0, r=r,
                                 cl_design=dp.cl, alpha_design_deg=dp.alpha_deg)
    rotor = w.hawt.Rotor(5.0, 3, r, blade.chord, blade.twist_deg, foil, hub_radius=0.5)
    tip = blade.pitch_deg
    worst = 0.0
    for tl in (False, True):
        m1 = rotor.solve(7.0, tip, method=1, tip_loss=tl)
        sm = rotor.solve(7.0, tip, method="simplified", tip_loss=tl)
        ok = m1.element_method == 1
        worst = max(worst, float(np.abs(sm.alpha_deg - m1.alpha_deg)[ok].max()))
    tol = 0.06
    return ValidationCase(
        "simplified-vs-method1", "simplified method (small angles)",
        ("3.139", "3.140", "3.141", "3.142"), "BEM Method 1 on the same elements",
        "independent method", "angle of attack α per element", worst, tol,
        f"max |Δα| = {sci(worst)}°", f"≤ {sci(tol, None)}°",
        "NACA 4415 rotor designed for λ = 7 (10 elements), at λ = 7, with and without tip loss, "
        "elements where Method 1 applies (a < 0.4)", "3.11")


@validation_case("wilson-betz")
def wilson_tends_to_betz() -> ValidationCase:
    w = _hawt()
    tsr = np.linspace(4, 20, 9)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)    # B = 10¹² is outside the fit's range
        cp = w.hawt.wilson_max_power_coefficient(tsr, 1e12)
    err = float(np.max(np.abs(cp / BETZ_LIMIT - 1)))
    tol = 1e-6
    return ValidationCase(
        "wilson-betz", "Wilson et al. fit of C_P,max", ("3.145",),
        "the Betz limit 16/27 (the fit's limit B → ∞, C_l/C_d → ∞, shown by sympy)", "limit",
        "C_P,max", err, tol, f"max |ΔC_P|/C_P = {sci(err)}", f"≤ {sci(tol, None)}",
        "B = 10¹², no drag, λ = 4-20", "3.12")


def ideal_cp_by_integral_over_a(tsr: float) -> float:
    """C_P,max of the ideal rotor by adaptive quadrature of the book's form (Section 3.5).

    C_P,max = (24/λ²) ∫_{1/4}^{a₂} [(1−a)(1−2a)(1−4a)/(1−3a)]² da, with a₂ the tip's axial
    induction from λ² = (1−a)(4a−1)²/(1−3a), found by ``brentq``: a method independent of
    :func:`wecode.hawt.ideal_max_power_coefficient`.
    """
    a2 = optimize.brentq(lambda a: (1 - a) * (4 * a - 1) ** 2 / (1 - 3 * a) - tsr**2,
                         0.25, 1 / 3 - 1e-15, xtol=1e-15)
    val, _ = integrate.quad(lambda a: ((1 - a) * (1 - 2 * a) * (1 - 4 * a) / (1 - 3 * a)) ** 2,
                            0.25, a2, limit=200, epsabs=1e-13)
    return 24 / tsr**2 * val


@validation_case("ideal-rotor-table-3-2")
def ideal_rotor_against_table_3_2() -> ValidationCase:
    w = _hawt()
    tsr = np.array(list(TABLE_3_2))
    err = float(np.max(np.abs(w.hawt.ideal_max_power_coefficient(tsr) - list(TABLE_3_2.values()))))
    tol = 1.5e-3
    return ValidationCase(
        "ideal-rotor-table-3-2", "ideal rotor with wake rotation, C_P,max(λ)", (),
        "the textbook's Table 3.2 (printed to 3 decimals)", "published", "C_P,max", err, tol,
        f"max |ΔC_P| = {sci(err)}", f"≤ {sci(tol, None)} (printed rounding)",
        f"λ = {tsr.min():g}-{tsr.max():g} ({tsr.size} values)", "3.12")


@validation_case("ideal-rotor-integral")
def ideal_rotor_against_the_integral_over_a() -> ValidationCase:
    w = _hawt()
    tsr = np.array([0.3, 1.0, 2.0, 4.0, 7.0, 12.0, 20.0])
    ref = np.array([ideal_cp_by_integral_over_a(x) for x in tsr])
    err = float(np.max(np.abs(w.hawt.ideal_max_power_coefficient(tsr) / ref - 1)))
    tol = 2e-6
    return ValidationCase(
        "ideal-rotor-integral", "ideal rotor with wake rotation, C_P,max(λ)", (),
        "the book's integral over a (Sec. 3.5) by adaptive quadrature", "independent method",
        "C_P,max", err, tol, f"max |ΔC_P|/C_P = {sci(err)}", f"≤ {sci(tol, None)}",
        f"λ = {tsr.min():g}-{tsr.max():g} ({tsr.size} values)", "3.12")


@validation_case("glauert-limit")
def ideal_rotor_tends_to_betz() -> ValidationCase:
    w = _hawt()
    err = float(abs(w.hawt.ideal_max_power_coefficient(500.0) - BETZ_LIMIT))
    tol = 1e-4
    return ValidationCase(
        "glauert-limit", "ideal rotor with wake rotation, C_P,max(λ)", (),
        "the Betz limit 16/27 as λ → ∞ (Glauert)", "limit", "C_P,max", err, tol,
        f"|C_P − 16/27| = {sci(err)}", f"≤ {sci(tol, None)}", "λ = 500", "3.12")


@functools.lru_cache(maxsize=None)
def phase_vi_at_7ms():
    """Predicted torque of every Phase VI modelling choice at the two 7 m/s records, as a
    percentage of the measured torque: a DataFrame (rows: sequence; columns: model key)."""
    import pandas as pd
    w = _hawt()
    m = w.hawt.nrel_phase_vi_measured()
    m = m[m["wind_speed_ms"] == 7.0].reset_index(drop=True)
    pred = w.hawt.phase_vi_predictions(m["wind_speed_ms"].to_numpy(), m["rpm"].to_numpy(),
                                       m["rho_kg_m3"].to_numpy())
    out = {key: 100.0 * g["torque_Nm"].to_numpy() / m["torque_Nm"].to_numpy()
           for key, g in pred.groupby("model", sort=False)}
    return pd.DataFrame(out, index=m["sequence"].to_list())


_PHASE_VI_REF = "NASA Ames measurements, mean low-speed shaft torque (Sequences S and H)"


@validation_case("phase-vi-7ms")
def phase_vi_standard_at_7ms() -> ValidationCase:
    pct7 = phase_vi_at_7ms()["fast"]
    err = float(np.max(np.abs(pct7 - 100.0)))
    tol = 10.0
    shown = " and ".join(f"{v:.0f} %" for v in pct7)
    return ValidationCase(
        "phase-vi-7ms", "BEM, NREL Phase VI rotor (FAST's airfoil tables)", _BEM_EQS,
        _PHASE_VI_REF, "measured", "shaft torque", err, tol,
        f"{shown} of measured (max deviation {err:.1f} %)", f"within {tol:g} %",
        "U = 7 m/s (attached flow), 71.9 rpm, tip pitch 3°, Prandtl tip loss", "3.13")


@validation_case("phase-vi-7ms-choices")
def phase_vi_choices_at_7ms() -> ValidationCase:
    t = phase_vi_at_7ms()
    foils = t[["fast", "fast-outboard", "osu-viterna"]]
    spread = float((foils.max(axis=1) - foils.min(axis=1)).max())
    tol = 10.0
    return ValidationCase(
        "phase-vi-7ms-choices", "BEM, NREL Phase VI rotor (every modelling choice)", _BEM_EQS,
        _PHASE_VI_REF, "measured", "shaft torque",
        spread, tol,
        f"{t.min().min():.0f}-{t.max().max():.0f} % of measured over {t.shape[1]} choices; "
        f"the 3 airfoil treatments within {spread:.1f} points",
        f"treatments within {tol:g} points", "U = 7 m/s, both records; airfoil tables, tip "
        "loss on/off, bracketed or fixed-point solver", "3.13")
