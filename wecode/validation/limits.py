"""Limits of validity and known failure modes of each model, and what the code does there.

The numbers in the text are taken from the code (its constants and thresholds) or computed
here, so that the book's validation page cannot state a limit the code does not have.
"""
from __future__ import annotations

import dataclasses
import functools
import warnings

import numpy as np

from ._format import sci

__all__ = ["Limit", "LIMITS", "limits_of_validity"]


@dataclasses.dataclass(frozen=True)
class Limit:
    """One limit of a model: where it stops being valid and what the code does there."""

    model: str      #: the model, as in the validation table
    section: str    #: textbook section of the chapter page that discusses it
    limit: str      #: where the model stops being valid, or how it fails
    behaviour: str  #: what wecode does there
    action: str     #: "raises", "flags", "warns", "returns" (documented, no signal)

    @property
    def label(self) -> str:
        return "sec-" + self.section.replace(".", "-")


def _exc(cls) -> str:
    """An exception class and its documented base: ``NoMomentumSolutionError (ValueError)``."""
    base = cls.__mro__[1].__name__
    return f"`{cls.__name__}` (a `{base}`)" if cls.__module__ != "builtins" else f"`{cls.__name__}`"


@functools.lru_cache(maxsize=None)
def _phase_vi_stall():
    import wecode
    m = wecode.hawt.nrel_phase_vi_measured()
    m = m[m["wind_speed_ms"] == 15.0].reset_index(drop=True)
    keys = ["fast-outboard", "osu-viterna"]
    pred = wecode.hawt.phase_vi_predictions(m["wind_speed_ms"].to_numpy(), m["rpm"].to_numpy(),
                                            m["rho_kg_m3"].to_numpy(), models=keys)
    return {k: float(100 * g["torque_Nm"].to_numpy()[0] / m["torque_Nm"].to_numpy()[0])
            for k, g in pred.groupby("model", sort=False)}


def _sandia_converged_max(model):
    from .vawt import sandia_comparison
    c = sandia_comparison(model)
    return float(c.tsr[c.converged].max()), float(c.tsr.max())


def _simplified_low_tsr_error():
    import wecode
    foil = wecode.hawt.naca4415_wf1_airfoil()
    r = wecode.hawt.element_midpoints(5.0, 10, 0.5)
    dp = foil.design_point()
    blade = wecode.hawt.optimum_blade(7.0, blades=3, radius=5.0, r=r,
                                      cl_design=dp.cl, alpha_design_deg=dp.alpha_deg)
    rotor = wecode.hawt.Rotor(5.0, 3, r, blade.chord, blade.twist_deg, foil, hub_radius=0.5)
    tip = blade.pitch_deg
    m1 = rotor.solve(4.0, tip, method=1)
    sm = rotor.solve(4.0, tip, method="simplified")
    ok = m1.element_method == 1
    return float(np.abs(sm.alpha_deg - m1.alpha_deg)[ok].max()), float(m1.alpha_deg[ok].max())


def _flapping_large_angle():
    import wecode
    beta0, omega, k = 0.8, 2.5, 9.0
    lin = wecode.hinge_spring.simulate_flapping(beta0, omega, k, gravity_term=0.6, revolutions=5)
    non = wecode.hinge_spring.simulate_flapping(beta0, omega, k, gravity_term=0.6, revolutions=5,
                                                nonlinear=True)
    return beta0, float(np.max(np.abs(lin.beta - non.beta)))


def limits_of_validity() -> list[Limit]:
    """Every limit, with its numbers computed from the code (a few tenths of a second)."""
    from .. import vawt
    from ..hawt import bem
    from ..hawt.drag_and_blade_number import WILSON_VALIDITY
    from ..vawt.closed_forms import LINEAR_LIFT_TOLERANCE

    sw = bem.HIGH_THRUST_SWITCH
    stall = _phase_vi_stall()
    s_single, s_max = _sandia_converged_max("single")
    s_multi, _ = _sandia_converged_max("multiple")
    simp_err, simp_alpha = _simplified_low_tsr_error()
    beta0, flap_dev = _flapping_large_angle()
    lo, hi = WILSON_VALIDITY["tsr"]
    bmin, bmax = WILSON_VALIDITY["blades"]
    bem_model = "BEM (wecode.hawt.Rotor.solve)"
    return [
        Limit(bem_model, "3.10",
              f"Heavily loaded elements: momentum theory fails beyond a ≈ 0.4; the book's "
              f"switch to (3.132) at C_T,r > {sw:g} leaves no solution where F < {sw:g} "
              "(tip elements)",
              "uses Buhl's high-thrust relation by default (high_induction=\"buhl\"), which "
              f"meets momentum theory for every F; `high_induction=\"book\"` is (3.132) as "
              "printed; each such element is flagged in `high_induction`, an element that only "
              "a propeller-brake state solves in `propeller_brake`", "flags"),
        Limit(bem_model, "3.10",
              "Several roots of the residual in φ (stall, heavy loading), one of them the "
              "spurious momentum root near a ≈ 1",
              "returns the root of largest φ (least induction); an element without a bracketed "
              "root is flagged in `converged`, never returned as a silent NaN", "flags"),
        Limit(bem_model, "3.13",
              "Stall: steady 2-D airfoil tables without stall delay under-predict a rotating "
              f"blade (NREL Phase VI at 15 m/s: {stall['fast-outboard']:.0f} % and "
              f"{stall['osu-viterna']:.0f} % of the measured torque with the two untuned "
              "tables); no dynamic stall, dynamic inflow, yaw or tower shadow",
              "returns the steady answer of the tables it is given; the choice of tables is the "
              "user's (`nrel_phase_vi(polars=...)`)", "returns"),
        Limit(bem_model, "3.10",
              "Inputs outside their physical range (radius, blades, chord, twist, element "
              "positions, λ, pitch)", "raises `ValueError` naming the parameter and the range",
              "raises"),
        Limit("simplified method", "3.11",
              f"Small angles: at λ = 4 (α up to {simp_alpha:.0f}°) the angle of attack departs "
              f"from Method 1 by up to {simp_err:.1f}°; linear lift only",
              "flags an element whose quadratic (3.139) has no real root in `converged`; "
              "raises `ValueError` for an airfoil that is not a `LinearAirfoil`", "flags"),
        Limit("Wilson et al. fit (3.145)", "3.12",
              f"Fitted for {lo:g} ≤ λ ≤ {hi:g}, C_l/C_d ≥ {WILSON_VALIDITY['lift_to_drag'][0]:g}, "
              f"B = {bmin:g}-{bmax:g}; it leaves out the wake-rotation loss of the ideal rotor",
              "warns (`UserWarning`) outside the fitted range and still returns the value",
              "warns"),
        Limit("VAWT stream tube models", "3.14",
              "Momentum theory has no solution for a ≥ 1/2: the Sandia stand-in has a solution "
              f"only up to λ = {s_single:.1f} (single tube) and {s_multi:.1f} (multiple), while "
              f"the measured rotor runs to λ = {s_max:.1f}; straight blades only (a curved "
              "Darrieus blade is modelled by a stand-in at its equator radius)",
              "returns NaN there with `converged = False` (`errors=\"flag\"`, the default); "
              f"with `errors=\"raise\"` raises {_exc(vawt.NoMomentumSolutionError)} naming the "
              "λ values", "flags"),
        Limit("VAWT closed forms (3.165)-(3.174)", "3.14",
              "High λ, light loading and linear lift: they assume small angles and "
              "C_l = C_l,α α",
              "warns when a ≥ 1/2, and when the airfoil's lift departs from linear by more than "
              f"{LINEAR_LIFT_TOLERANCE:.0%} of C_l,α α_max over the angles the blade sees; "
              "raises `ValueError` for an airfoil that is not symmetric", "warns"),
        Limit("Myklestad's method", "4.3.2.2",
              "Lumped masses: the error falls as the square of the spacing at rest and only "
              "linearly when rotating (see the Wright et al. row); the top modes of a lumped "
              "model are ill-conditioned",
              "raises `ValueError` when n_modes exceeds the masses, or the rotor speed is too "
              "high for the spacing (1 − F l²/2EI ≤ 0 in (4.35)); raises `RuntimeError` when "
              "it cannot bracket the requested frequencies", "raises"),
        Limit("hinge–spring flap model", "4.4.2",
              "Small flap angles (sin β ≈ β, cos β ≈ 1): from β₀ = "
              f"{beta0:g} rad the linear and nonlinear equations part by {flap_dev:.2f} rad "
              "within 5 revolutions; one mode, rigid blade",
              "`simulate_flapping(..., nonlinear=True)` integrates (4.72) instead; "
              "`hinge_spring_constants` raises `ValueError` when the two frequencies imply "
              "Z < 1 (no real hinge offset)", "raises"),
    ]


#: Names of the models that have a limit entry (the entries themselves are computed).
LIMITS = ("BEM", "simplified method", "Wilson et al. fit", "VAWT stream tube models",
          "VAWT closed forms", "Myklestad's method", "hinge–spring flap model")
