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
from .references import INGRAM_2011, TABLE_3_2, TABLE_3_2_MISPRINTS

__all__ = ["ingram_2011_rotor", "ingram_2011_solution", "ideal_cp_by_integral_over_a",
           "phase_vi_at_7ms"]

_BEM_EQS = tuple(f"3.{n}" for n in range(124, 134))   # Method 2 and its iteration


def _hawt():
    import wecode.hawt
    return wecode.hawt


def ingram_2011_rotor():
    """The rotor of Ingram's (2011) BEM example as a :class:`wecode.hawt.Rotor` (see INGRAM_2011)."""
    w = _hawt()
    d = INGRAM_2011
    foil = w.LinearAirfoil(0.0, d["cl_alpha_per_deg"], 0.0)
    return w.Rotor(d["radius"], d["blades"], d["r"], d["chord"], 90.0 - d["gamma_deg"], foil,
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
_INGRAM_TOL = ("CCBlade.jl's own tolerance for this case; the expected values are printed to "
               "4 decimals (a, a′) and 4 decimals in degrees (β)")
_INGRAM_COND = ("R = 5 m, B = 3, λ = 8, C_l = 0.084 α (deg), C_d = 0, no tip loss; "
                "5 elements r = 1-5 m")


@validation_case("bem-ingram-a")
def bem_ingram_axial_induction() -> ValidationCase:
    err = _ingram_errors()[0]
    tol = INGRAM_2011["tolerance_a"]
    return ValidationCase("bem-ingram-a", "BEM, Method 2 (bracketed root in φ)", _BEM_EQS,
                          _INGRAM_REF, "independent reference", "axial induction a per element", err,
                          tol, f"max |Δa| = {sci(err)}", f"|Δa| ≤ {sci(tol, None)}", _INGRAM_COND,
                          "3.10", source_type="another code", tolerance_reason=_INGRAM_TOL)


@validation_case("bem-ingram-a-prime")
def bem_ingram_angular_induction() -> ValidationCase:
    err = _ingram_errors()[1]
    tol = INGRAM_2011["tolerance_a"]
    return ValidationCase("bem-ingram-a-prime", "BEM, Method 2 (bracketed root in φ)", _BEM_EQS,
                          _INGRAM_REF, "independent reference", "angular induction a′ per element",
                          err, tol, f"max |Δa′| = {sci(err)}", f"|Δa′| ≤ {sci(tol, None)}",
                          _INGRAM_COND, "3.10", source_type="another code",
                          tolerance_reason=_INGRAM_TOL)


@validation_case("bem-ingram-phi")
def bem_ingram_inflow_angle() -> ValidationCase:
    err = _ingram_errors()[2]
    tol = INGRAM_2011["tolerance_beta_deg"]
    return ValidationCase("bem-ingram-phi", "BEM, Method 2 (bracketed root in φ)", _BEM_EQS,
                          _INGRAM_REF, "independent reference",
                          "inflow angle β = 90° − φ per element", err, tol,
                          f"max |Δβ| = {sci(err)}°", f"|Δβ| ≤ {sci(tol, None)}°", _INGRAM_COND,
                          "3.10", source_type="another code", tolerance_reason=_INGRAM_TOL)


def _s809_design_rotor(n=20):
    w = _hawt()
    foil = w.s809_airfoil()
    dp = foil.design_point()
    r = w.element_midpoints(5.0, n, 0.5)
    blade = w.optimum_blade(7.0, blades=3, radius=5.0, r=r,
                            cl_design=dp.cl, alpha_design_deg=dp.alpha_deg)
    return (w.Rotor(5.0, 3, r, blade.chord, blade.twist_deg, foil, hub_radius=0.5),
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
        "self-consistency", "a and a′ per element", worst, tol,
        f"max |Δa|, |Δa′| = {sci(worst)} on {n} elements", f"≤ {sci(tol, None)}",
        "S809 rotor designed by Sec. 3.10.1 (λ = 7, 20 elements); λ = 3-12, with and without "
        "tip loss; unstalled elements (|α| < 10°, C_T,r < 0.9)", "3.10",
        source_type="the same element equations solved by another iteration",
        tolerance_reason="two solvers of one equation must agree to their convergence "
                         "tolerance; 10⁻⁸ in a is far above the 10⁻¹² they reach")


@validation_case("bem-ideal-rotor")
def bem_converges_to_the_ideal_rotor() -> ValidationCase:
    w = _hawt()
    foil = w.LinearAirfoil(0.0, 0.1, 0.0)
    lam, n = 6.0, 160
    r = w.element_midpoints(1.0, n)
    blade = w.optimum_blade(lam, blades=3, radius=1.0, r=r,
                            cl_design=1.0, alpha_design_deg=10.0)
    rotor = w.Rotor(1.0, 3, r, blade.chord, blade.twist_deg, foil)
    sol = rotor.solve(lam, blade.pitch_deg, tip_loss=False)
    cp = w.power_coefficient_equal_elements(lam, sol.local_tsr, np.radians(sol.phi_deg),
                                            sol.cl, sol.cd, sol.F)
    err = float(abs(cp - w.ideal_max_power_coefficient(lam)))
    tol = 1e-5
    return ValidationCase(
        "bem-ideal-rotor", "BEM with the power sum (3.136)", ("3.134", "3.135", "3.136"),
        "the ideal rotor with wake rotation (Sec. 3.3), C_P,max(λ)", "self-consistency",
        "power coefficient C_P", err, tol, f"|ΔC_P| = {sci(err)}", f"≤ {sci(tol, None)}",
        f"optimum blade, no drag, no tip loss, λ = {lam:g}, {n} equal elements", "3.10",
        source_type="the closed form of the same momentum theory",
        tolerance_reason="the midpoint sum over 160 elements differs from the integral by "
                         "O(1/n²), about 2 × 10⁻⁶ here; 10⁻⁵ bounds it")


@validation_case("glauert-junction")
def glauert_high_thrust_meets_momentum() -> ValidationCase:
    w = _hawt()
    err = float(abs(w.axial_induction_high_thrust(0.96) - 0.4))
    tol = 3e-4
    return ValidationCase(
        "glauert-junction", "Glauert's empirical high-thrust relation", ("3.132",),
        "momentum theory C_T = 4a(1 − a), which reaches 0.96 at a = 0.4", "numerical check",
        "a where the branches meet", err, tol, f"|Δa| = {sci(err)}", f"≤ {sci(tol, None)}",
        "F = 1, C_T,r = 0.96", "3.10", source_type="continuity of the printed branches",
        tolerance_reason="the printed constants (3-4 significant digits) meet momentum theory "
                         "to 2.3 × 10⁻⁴; the row catches a mistyped constant of (3.132), nothing "
                         "about the model")


@validation_case("simplified-vs-method1")
def simplified_against_method1() -> ValidationCase:
    w = _hawt()
    foil = w.naca4415_wf1_airfoil()
    r = w.element_midpoints(5.0, 10, 0.5)
    dp = foil.design_point()
    blade = w.optimum_blade(7.0, blades=3, radius=5.0, r=r,
                            cl_design=dp.cl, alpha_design_deg=dp.alpha_deg)
    rotor = w.Rotor(5.0, 3, r, blade.chord, blade.twist_deg, foil, hub_radius=0.5)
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
        "self-consistency", "angle of attack α per element", worst, tol,
        f"max |Δα| = {sci(worst)}°", f"≤ {sci(tol, None)}°",
        "NACA 4415 rotor designed for λ = 7 (10 elements), at λ = 7, with and without tip loss, "
        "elements where Method 1 applies (a < 0.4)", "3.11",
        source_type="the full element equations against their small-angle form",
        tolerance_reason="the small-angle error of the simplified method at λ = 7 "
                         "(sin φ ≈ φ at φ up to 10°); it grows at low λ (limits table)")


@validation_case("wilson-betz")
def wilson_tends_to_betz() -> ValidationCase:
    w = _hawt()
    tsr = np.linspace(4, 20, 9)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)    # B = 10¹² is outside the fit's range
        cp = w.wilson_max_power_coefficient(tsr, 1e12)
    err = float(np.max(np.abs(cp / BETZ_LIMIT - 1)))
    tol = 1e-6
    return ValidationCase(
        "wilson-betz", "Wilson et al. fit of C_P,max", ("3.145",),
        "the Betz limit 16/27 (the fit's limit B → ∞, C_l/C_d → ∞, shown by sympy)",
        "numerical check",
        "C_P,max", err, tol, f"max |ΔC_P|/C_P = {sci(err)}", f"≤ {sci(tol, None)}",
        "B = 10¹², no drag, λ = 4-20", "3.12", source_type="a limit of the formula",
        tolerance_reason="at B = 10¹² the blade-number term is 10⁻⁸ of the result; the row "
                         "checks the constant 16/27 of the fit, not the fit")


def ideal_cp_by_integral_over_a(tsr: float) -> float:
    """C_P,max of the ideal rotor by adaptive quadrature of the book's form (Section 3.3).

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
    diff = np.abs(w.ideal_max_power_coefficient(tsr) - list(TABLE_3_2.values()))
    misprint = np.isin(tsr, list(TABLE_3_2_MISPRINTS))
    err = float(np.max(diff[~misprint]))
    tol = 5.1e-4
    bad = ", ".join(f"λ = {x:g}: {TABLE_3_2[x]:.3f} printed, {TABLE_3_2_MISPRINTS[x]:.5f} "
                    f"computed" for x in tsr[misprint])
    return ValidationCase(
        "ideal-rotor-table-3-2", "ideal rotor with wake rotation, C_P,max(λ)", (),
        "the textbook's Table 3.2 (Sec. 3.3, printed to 3 decimals)", "independent reference",
        "C_P,max", err, tol,
        f"max |ΔC_P| = {sci(err)} on {int((~misprint).sum())} values; misprint (errata): {bad}",
        f"≤ {sci(tol, None)}",
        f"λ = {tsr.min():g}-{tsr.max():g} ({tsr.size} values)", "3.12",
        source_type="published table",
        tolerance_reason="half a unit of the printed third decimal (5 × 10⁻⁴), and 10⁻⁵ for the "
                         "book's own arithmetic (λ = 1: 0.415496 is printed 0.416)")


@validation_case("ideal-rotor-integral")
def ideal_rotor_against_the_integral_over_a() -> ValidationCase:
    w = _hawt()
    tsr = np.array([0.3, 1.0, 2.0, 4.0, 7.0, 12.0, 20.0])
    ref = np.array([ideal_cp_by_integral_over_a(x) for x in tsr])
    err = float(np.max(np.abs(w.ideal_max_power_coefficient(tsr) / ref - 1)))
    tol = 1e-10
    return ValidationCase(
        "ideal-rotor-integral", "ideal rotor with wake rotation, C_P,max(λ)", (),
        "the book's integral over a (Sec. 3.3) by adaptive quadrature", "self-consistency",
        "C_P,max", err, tol, f"max |ΔC_P|/C_P = {sci(err)}", f"≤ {sci(tol, None)}",
        f"λ = {tsr.min():g}-{tsr.max():g} ({tsr.size} values)", "3.12",
        source_type="the same theory by quadrature instead of the closed form",
        tolerance_reason="the quadrature is converged to 10⁻¹³ and the root a₂ to 10⁻¹⁵; "
                         "10⁻¹⁰ leaves three digits for rounding")


@validation_case("glauert-limit")
def ideal_rotor_tends_to_betz() -> ValidationCase:
    w = _hawt()
    err = float(abs(w.ideal_max_power_coefficient(500.0) - BETZ_LIMIT))
    tol = 1e-4
    return ValidationCase(
        "glauert-limit", "ideal rotor with wake rotation, C_P,max(λ)", (),
        "the Betz limit 16/27 as λ → ∞ (Glauert)", "numerical check", "C_P,max", err, tol,
        f"|C_P − 16/27| = {sci(err)}", f"≤ {sci(tol, None)}", "λ = 500", "3.12",
        source_type="a limit of the formula",
        tolerance_reason="the approach to 16/27 is O(1/λ²) ≈ 10⁻⁵ at λ = 500; the row "
                         "checks the limit, which every form of the theory shares")


@functools.lru_cache(maxsize=None)
def phase_vi_torque_percent():
    """Predicted torque of every Phase VI modelling choice at every measured record, as a
    percentage of the measured torque: a DataFrame (rows: wind speed and sequence; columns:
    model key).  One call of :func:`wecode.hawt.phase_vi_predictions` for all records."""
    import pandas as pd
    w = _hawt()
    m = w.nrel_phase_vi_measured()
    pred = w.phase_vi_predictions(m["wind_speed_ms"].to_numpy(), m["rpm"].to_numpy(),
                                  m["rho_kg_m3"].to_numpy())
    out = {key: 100.0 * g["torque_Nm"].to_numpy() / m["torque_Nm"].to_numpy()
           for key, g in pred.groupby("model", sort=False)}
    index = pd.MultiIndex.from_arrays([m["wind_speed_ms"], m["sequence"]],
                                      names=["wind_speed_ms", "sequence"])
    return pd.DataFrame(out, index=index)


def phase_vi_at_7ms():
    """:func:`phase_vi_torque_percent` at the two 7 m/s records (rows: sequence)."""
    t = phase_vi_torque_percent()
    return t.xs(7.0, level="wind_speed_ms")


_PHASE_VI_REF = ("NASA Ames measurements (NREL WDH, DOI 10.21947/WDH-DAP/1910052), record-mean "
                 "low-speed shaft torque")

#: The flow regimes of the Phase VI records, the torque tolerance of each and why.
PHASE_VI_REGIMES = {
    "phase-vi-7ms": ((7.0,), 10.0, "attached flow",
                     "a design-review bar for BEM in attached flow with tables of the rotor's "
                     "own airfoil; at this point switching tip loss off moves the torque by "
                     "14 % and the choice of table by 6 %, so the bar is tighter than either "
                     "modelling choice (records S and H agree to 1.5 %)"),
    "phase-vi-stall-onset": ((10.0,), 15.0, "stall onset (inboard stall)",
                             "stall begins inboard; steady 2-D tables with FAST's stall delay "
                             "inboard are expected to hold the torque to about 15 %, and the "
                             "three table choices span 85-108 % here"),
    "phase-vi-stall": ((13.0, 15.0), 20.0, "stall",
                       "most of the blade stalled: steady BEM cannot represent 3-D stall "
                       "(Sec. 3.13); 20 % is the bar of a model used only with stall-delay "
                       "tables (the untuned tables give 3-78 %, see the limits table)"),
    "phase-vi-deep-stall": ((20.0, 25.0), 20.0, "deep stall",
                            "fully separated flow, where the torque depends on the post-stall "
                            "(Viterna) extension of the tables; the same 20 % as in stall"),
}


def _phase_vi_torque_case(key):
    speeds, tol, regime, reason = PHASE_VI_REGIMES[key]
    t = phase_vi_torque_percent()
    rows = t[t.index.get_level_values("wind_speed_ms").isin(speeds)]
    pct_fast = rows["fast"]
    err = float(np.max(np.abs(pct_fast - 100.0)))
    shown = ", ".join(f"{v:.0f} % ({u:g} m/s {q})" for (u, q), v in pct_fast.items())
    return ValidationCase(
        key, "BEM, NREL Phase VI rotor (FAST's airfoil tables)", _BEM_EQS,
        _PHASE_VI_REF, "independent reference", "shaft torque", err, tol,
        f"{shown} of measured (max deviation {err:.1f} %)", f"within {tol:g} %",
        f"{regime}: U = {'/'.join(f'{u:g}' for u in speeds)} m/s, measured rpm and density, "
        "tip pitch 3°, Prandtl tip loss", "3.13", source_type="measured data",
        tolerance_reason=reason)


def _register_phase_vi_cases():
    """One validation case per flow regime of :data:`PHASE_VI_REGIMES`, in that order."""
    for key in PHASE_VI_REGIMES:
        def case(key=key) -> ValidationCase:
            return _phase_vi_torque_case(key)
        name = "phase_vi_" + key.removeprefix("phase-vi-").replace("-", "_")
        case.__name__ = case.__qualname__ = name
        validation_case(key)(case)


_register_phase_vi_cases()


def phase_vi_measured_spanwise():
    """Measured sectional force coefficients C_N, C_T of the Phase VI blade at 30, 47, 63, 80
    and 95 % span (record means, every record of ``nrel_phase_vi_measured``), from the package
    copy ``wecode/data/nrel_phase_vi/measured_spanwise.csv`` (source in its PROVENANCE.md)."""
    import pandas as pd
    from ..hawt.phase_vi import phase_vi_data_path
    return pd.read_csv(phase_vi_data_path("measured_spanwise.csv"), comment="#")


@functools.lru_cache(maxsize=None)
def phase_vi_spanwise_at_7ms(polars="osu-viterna"):
    """Predicted and measured C_N, C_T at the pressure-tap stations for the two 7 m/s records.

    The BEM solution of ``nrel_phase_vi(polars)`` at each record's rpm, interpolated linearly
    in r/R between elements: C_N = C_l cos α + C_d sin α, C_T = C_l sin α − C_d cos α (normal
    and parallel to the chord, as the pressure taps measure them).  A DataFrame with columns
    ``sequence``, ``r_over_R``, ``cn``, ``ct`` (measured) and ``cn_bem``, ``ct_bem``.
    """
    w = _hawt()
    meas = phase_vi_measured_spanwise()
    meas = meas[meas["wind_speed_ms"] == 7.0].reset_index(drop=True)
    torque = w.nrel_phase_vi_measured().set_index("record")
    rotor = w.nrel_phase_vi(polars)
    cn_bem, ct_bem = [], []
    for record, g in meas.groupby("record", sort=False):
        rpm = torque.loc[record, "rpm"]
        tsr = rpm * 2 * np.pi / 60 * rotor.radius / 7.0
        sol = rotor.solve(tsr, 0.0)
        if not np.all(sol.converged):
            raise AssertionError(f"Phase VI at 7 m/s ({record}): unconverged elements")
        al = np.radians(sol.alpha_deg)
        x = sol.r / rotor.radius
        cn_bem.append(np.interp(g["r_over_R"], x, sol.cl * np.cos(al) + sol.cd * np.sin(al)))
        ct_bem.append(np.interp(g["r_over_R"], x, sol.cl * np.sin(al) - sol.cd * np.cos(al)))
    out = meas[["sequence", "r_over_R", "cn", "ct"]].copy()
    out["cn_bem"] = np.concatenate(cn_bem)
    out["ct_bem"] = np.concatenate(ct_bem)
    return out


_SPAN_REF = ("NASA Ames measurements (NREL WDH, DOI 10.21947/WDH-DAP/1910052), record-mean "
             "sectional force coefficients from the pressure taps")
_SPAN_COND = ("U = 7 m/s (attached flow), records S and H at their measured rpm; the measured "
              "OSU S809 table with Viterna (no stall-delay tuning); stations r/R = 0.30, "
              "0.47, 0.63, 0.80, 0.95")


def _spanwise_case(key, coef, tol, reason):
    t = phase_vi_spanwise_at_7ms()
    d = (t[f"{coef}_bem"] - t[coef]).to_numpy()
    err = float(np.max(np.abs(d)))
    worst = t.iloc[int(np.argmax(np.abs(d)))]
    name = {"cn": "C_N", "ct": "C_T"}[coef]
    return ValidationCase(
        key, "BEM, NREL Phase VI rotor, blade element loads", _BEM_EQS, _SPAN_REF,
        "independent reference", f"sectional {name} at 5 stations", err, tol,
        f"max |Δ{name}| = {err:.3f} (at r/R = {worst['r_over_R']:g}: {worst[f'{coef}_bem']:.3f} "
        f"vs measured {worst[coef]:.3f}); mean |Δ{name}| = {np.mean(np.abs(d)):.3f}",
        f"|Δ{name}| ≤ {sci(tol, None)}", _SPAN_COND, "3.13", source_type="measured data",
        tolerance_reason=reason)


#: The sectional coefficients compared at 7 m/s: key, coefficient, tolerance and why.
PHASE_VI_SPANWISE = {
    "phase-vi-7ms-cn": ("cn", 0.12,
                        "13 % of the largest measured C_N (0.92); Prandtl's tip loss is known "
                        "to over-predict the load at the last station (95 %), which sets the "
                        "largest difference"),
    "phase-vi-7ms-ct": ("ct", 0.025,
                        "about 20 % of the largest measured C_T (0.118): C_T is a small "
                        "difference of lift and drag components, to which the table's drag "
                        "contributes as much as the lift"),
}


def _register_spanwise_cases():
    for key, (coef, tol, reason) in PHASE_VI_SPANWISE.items():
        def case(key=key, coef=coef, tol=tol, reason=reason) -> ValidationCase:
            return _spanwise_case(key, coef, tol, reason)
        case.__name__ = case.__qualname__ = "phase_vi_spanwise_" + coef
        validation_case(key)(case)


_register_spanwise_cases()


@functools.lru_cache(maxsize=None)
def wilson_fit_against_optimum_bem(n=100):
    """C_P of the optimum rotor by BEM and of the Wilson et al. fit (3.145), B = 3, no drag.

    Each rotor is the optimum blade of Sec. 3.10.1 ((3.112) chord, (3.111) inflow angle, with
    wake rotation) for its λ, solved by the bracketed BEM with a′ and Prandtl's tip loss,
    C_d = 0, at its design λ and pitch.  Returns (λ, C_P BEM, C_P fit).
    """
    w = _hawt()
    foil = w.LinearAirfoil(0.0, 0.1, 0.0)
    r = w.element_midpoints(1.0, n)
    tsr = np.array([4.0, 7.0, 10.0, 15.0, 20.0])
    cp = []
    for lam in tsr:
        blade = w.optimum_blade(lam, blades=3, radius=1.0, r=r,
                                cl_design=1.0, alpha_design_deg=10.0)
        rotor = w.Rotor(1.0, 3, r, blade.chord, blade.twist_deg, foil)
        sol = rotor.solve(lam, blade.pitch_deg, tip_loss=True)
        if not np.all(sol.converged):
            raise AssertionError(f"optimum rotor at λ = {lam:g}: unconverged elements")
        cp.append(float(sol.cp))
    return tsr, np.array(cp), w.wilson_max_power_coefficient(tsr, 3, np.inf)


@functools.lru_cache(maxsize=None)
def wilson_fit_against_prandtl_optima(tsr=(4.0, 7.0, 10.0, 15.0, 20.0)):
    """The fit (3.145), B = 3, no drag, against optimum rotors with Prandtl's tip loss.

    For each λ: the fit; the true optimum with (3.122), every annulus at its own best a
    (:func:`wecode.validation.limits.optimum_rotor_power`); the same with the older form of
    Prandtl's factor without r/R; and the (3.112) blade solved by BEM
    (:func:`wilson_fit_against_optimum_bem`).  Returns a dict of arrays: ``tsr``, ``fit``,
    ``optimum_3_122``, ``optimum_no_r``, ``blade_3_112``.
    """
    from ._annulus import optimum_rotor_power
    w = _hawt()
    lam = np.asarray(tsr, float)
    bem_tsr, bem_cp, _ = wilson_fit_against_optimum_bem()
    blade = np.array([bem_cp[np.flatnonzero(bem_tsr == x)[0]] for x in lam])
    return dict(tsr=lam, fit=np.asarray(w.wilson_max_power_coefficient(lam, 3, np.inf)),
                optimum_3_122=np.array([optimum_rotor_power(x, 3, "3.122") for x in lam]),
                optimum_no_r=np.array([optimum_rotor_power(x, 3, "no r/R") for x in lam]),
                blade_3_112=blade)


def wilson_closest_prandtl_optimum(below=15.0):
    """max over λ < ``below`` of the smallest |fit/optimum − 1| of the two Prandtl forms."""
    t = wilson_fit_against_prandtl_optima()
    dev = np.minimum(np.abs(t["fit"] / t["optimum_3_122"] - 1),
                     np.abs(t["fit"] / t["optimum_no_r"] - 1))
    sel = t["tsr"] < below
    return float(dev[sel].min()), float(t["tsr"][sel][np.argmin(dev[sel])])


@validation_case("wilson-optimum-bem")
def wilson_fit_against_bem() -> ValidationCase:
    tsr, bem_cp, fit = wilson_fit_against_optimum_bem()
    rel = fit / bem_cp - 1
    err = float(np.max(np.abs(rel)))
    t = wilson_fit_against_prandtl_optima()
    model_gap = float(np.max(np.abs(t["fit"] / t["optimum_3_122"] - 1)))
    # the tolerance is the computed gap between the fit and the Prandtl optimum, rounded up
    # to 0.5 %: two models that differ by that much cannot be asked to agree better
    tol = float(np.ceil(model_gap / 0.005) * 0.005)
    closest, at = wilson_closest_prandtl_optimum()
    shown = ", ".join(f"{x:+.1%}".replace("%", " %") + f" (λ = {lam:g})"
                      for lam, x in zip(tsr, rel))
    return ValidationCase(
        "wilson-optimum-bem", "Wilson et al. fit of C_P,max", ("3.145",),
        "wecode's own BEM of the optimum blade (3.112) with a′ and Prandtl's tip loss "
        "(3.122): a comparison of two models, not a reference. The tip-loss model of "
        "Wilson, Lissaman and Walker's (1976) optimisation is not known: no Prandtl optimum "
        f"computed here reproduces the fit to 0.5 % below λ = 15 (closest {pct(closest)}, at "
        f"λ = {at:g}; see Section 3.12)",
        "self-consistency", "C_P,max, B = 3, no drag", err, tol,
        f"fit/BEM − 1 = {shown}", f"|fit/BEM − 1| ≤ {pct(tol)}",
        f"optimum blades (3.112) of 100 elements for λ = {tsr.min():g}-{tsr.max():g}, B = 3, "
        "C_d = 0, solved at the design point", "3.12",
        source_type="two models: the fit (3.145) and BEM",
        tolerance_reason="the computed gap between the fit and the true per-annulus optimum "
                         f"with Prandtl's (3.122), up to {pct(model_gap)} (λ = 4), rounded up "
                         "to 0.5 %: it catches a slip in either model larger than the models' "
                         "own difference, not a wrong model")


@functools.lru_cache(maxsize=None)
def blade_3_112_against_annulus_optimum(tsr=(4.0, 7.0, 10.0, 15.0, 20.0), n=100):
    """Each element of the (3.112) blade by BEM against the best annulus at its radius.

    Returns {λ: (largest element/best − 1 on the momentum branch, largest on Buhl's branch
    (NaN if none), number of elements on Buhl's branch)}; no drag, B = 3, Prandtl's (3.122).
    """
    from ._annulus import best_annulus_power
    w = _hawt()
    foil = w.LinearAirfoil(0.0, 0.1, 0.0)
    r = w.element_midpoints(1.0, n)
    out = {}
    for lam in tsr:
        blade = w.optimum_blade(lam, blades=3, radius=1.0, r=r, cl_design=1.0,
                                alpha_design_deg=10.0)
        sol = w.Rotor(1.0, 3, r, blade.chord, blade.twist_deg, foil).solve(lam, blade.pitch_deg)
        element = sol.solidity * sol.w**2 * sol.c_tangential * sol.local_tsr
        ratio = element / best_annulus_power(lam, r) - 1
        hi = sol.high_induction
        out[float(lam)] = (float(ratio[~hi].max()),
                           float(ratio[hi].max()) if hi.any() else float("nan"), int(hi.sum()))
    return out


@validation_case("prandtl-optimum-bound")
def prandtl_optimum_bounds_the_blade() -> ValidationCase:
    per = blade_3_112_against_annulus_optimum()
    err = max(v[0] for v in per.values())
    tol = 1e-8
    worst = max(per, key=lambda k: np.nan_to_num(per[k][1], nan=-1.0))
    return ValidationCase(
        "prandtl-optimum-bound", "optimum rotor with tip loss, BEM", ("3.112", "3.122"),
        "the best annulus with the same momentum equations and tip loss (3.122), at each "
        "element's radius (bisection in φ, a to 2.5 × 10⁻⁵): an upper bound for any blade",
        "self-consistency", "annulus C_P = 4Fa′(1 − a)λ_r² of every element", max(err, 0.0),
        tol, f"element/best − 1 ≤ {sci(err, 1)} on the momentum branch; the "
        f"{per[worst][2]} tip elements on Buhl's branch at λ = {worst:g} exceed it by up to "
        f"{pct(per[worst][1])} (see the limits table)",
        f"element/best − 1 ≤ {sci(tol, 1)}",
        f"the (3.112) blade of 100 elements, B = 3, C_d = 0, λ = "
        f"{min(per):g}-{max(per):g} at its design point, bracketed BEM", "3.12",
        source_type="per-annulus optimisation",
        tolerance_reason="no element on the momentum branch can beat the best annulus of "
                         "the same equations; 10⁻⁸ covers the optimum's grid in a "
                         "(2.5 × 10⁻⁵, where C_P is flat to about 10⁻⁹)")
