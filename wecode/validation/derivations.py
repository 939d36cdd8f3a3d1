"""Validation cases that are symbolic: the sympy derivations of ``wecode.derivations`` against
the textbook's printed closed forms.  The measured figure is the number of expressions that do
not simplify to zero (the case passes when there are none)."""
from __future__ import annotations

import sympy as sp

from ._case import ValidationCase, validation_case

__all__ = []


def _is_zero(expr) -> bool:
    """True when ``expr`` is identically zero (expand, then cancel, then ``simplify``)."""
    return sp.expand(expr) == 0 or sp.cancel(expr) == 0 or sp.simplify(expr) == 0


def _symbolic_case(key, model, equations, reference, quantity, residuals, conditions, section,
                   kind="self-consistency"):
    """A symbolic row: a sympy derivation against the printed form.  ``kind`` is
    "self-consistency" when the derivation starts from physics the printed form does not
    restate, "numerical check" when it re-derives the printed closed form from itself."""
    bad = sum(1 for r in residuals if not _is_zero(r))
    n = len(residuals)
    return ValidationCase(
        key, model, tuple(equations), reference, kind, quantity, float(bad), 0.0,
        f"{n - bad} of {n} differences simplify to 0" + ("" if bad else " (exact)"),
        "all exactly 0", conditions, section, source_type="sympy derivation",
        tolerance_reason="an identity: any nonzero difference is a wrong form")


@validation_case("sympy-betz")
def betz_derivation() -> ValidationCase:
    from ..derivations import betz_limit
    d = betz_limit()
    return _symbolic_case(
        "sympy-betz", "actuator disc (Betz limit)", (),
        "momentum theory of the actuator disc, maximised by sympy", "C_P(a), a_opt, C_P,max",
        [d.power_coefficient - 4 * d.a * (1 - d.a) ** 2, d.a_optimum - sp.Rational(1, 3),
         d.cp_max - sp.Rational(16, 27)],
        "C_P = 4a(1−a)², a = 1/3, C_P,max = 16/27", "3.12", kind="numerical check")


@validation_case("sympy-euler-beam")
def euler_beam_derivation() -> ValidationCase:
    from ..derivations import euler_cantilever_derivation
    d = euler_cantilever_derivation()
    return _symbolic_case(
        "sympy-euler-beam", "Euler cantilever mode shape", ("4.29", "4.32"),
        "the beam equation EI y'''' = ρ̃ω² y and the clamped-free boundary conditions",
        "residuals of the mode shape", [d.beam_equation_residual, d.y_at_root, d.slope_at_root,
                                        d.shear_at_tip, d.moment_at_tip_check],
        "mode shape (4.29) substituted; tip moment zero where (4.32) holds", "4.3.2.2")


@validation_case("sympy-myklestad")
def myklestad_derivation() -> ValidationCase:
    from ..derivations import myklestad_sequence_derivation
    d = myklestad_sequence_derivation()
    return _symbolic_case(
        "sympy-myklestad", "Myklestad sequence equations", ("4.35", "4.36", "4.37"),
        "free body and bending of one section (small angles), derived by sympy",
        "printed − derived", [d.moment - d.printed_moment, d.slope - d.printed_slope,
                              d.deflection - d.printed_deflection],
        "(4.34) as printed differs by −F_{i+1}θ_i (erratum)", "4.3.2.2")


@validation_case("sympy-free-vibration")
def free_vibration_derivation() -> ValidationCase:
    from ..derivations import undamped_free_vibration
    d = undamped_free_vibration()
    return _symbolic_case(
        "sympy-free-vibration", "undamped free vibration", ("4.16", "4.17", "4.18"),
        "substitution into m ẍ + k x = 0 (sympy)", "residuals of the closed forms",
        [d.residual_4_16, d.residual_4_17, d.residual_4_18],
        "each printed form substituted into the equation of motion", "4.3.2.1",
        kind="numerical check")


@validation_case("sympy-root-moment")
def root_moment_derivation() -> ValidationCase:
    from ..derivations import root_flap_moment_derivation
    d = root_flap_moment_derivation()
    return _symbolic_case(
        "sympy-root-moment", "ideal rotor root flap moment", ("4.40", "4.41"),
        "the integral (1/B)∫ r dT of the Betz rotor (sympy)", "closed form − integral",
        [d.moment_integral - d.closed_form, d.lever_arm - sp.Rational(2, 3) * d.symbols["R"]],
        "uniform C_T = 8/9 over the disc; lever arm 2R/3", "4.4.1", kind="numerical check")
