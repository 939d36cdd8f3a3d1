"""Validation cases of Section 3.14: the stream tube models of the straight-blade VAWT."""
from __future__ import annotations

import functools

import numpy as np

from ._case import ValidationCase, validation_case
from ._format import sci

__all__ = ["sandia_comparison", "sandia_skill"]

_SANDIA_REF = "Sandia 5 m Darrieus rotor, measured C_P(λ) (28 points)"
_SANDIA_COND = ("straight-blade stand-in at the equator radius, σ = Bc/R = 0.183, assumed "
                "NACA 0015 (linear lift, C_d,0 = 0.02, stall at 12°); converged points")


@functools.lru_cache(maxsize=None)
def sandia_comparison(model):
    """:func:`wecode.vawt.compare_with_sandia` for ``model``, computed once per process."""
    from .. import vawt
    return vawt.compare_with_sandia(model)


def sandia_skill(model):
    """Skill of a stream tube model on the Sandia data: (skill, RMS, flat-line RMS, dropped λ).

    skill = 1 − RMS/RMS_flat, where RMS is the model's root-mean-square error on the points it
    solves and RMS_flat that of a flat line at the measured mean of the same points (the best
    constant): 0 means no better than the flat line, 1 a perfect fit.  ``dropped`` are the
    measured tip speed ratios the model has no momentum solution for (left out of both RMS).
    """
    c = sandia_comparison(model)
    ok = c.converged
    flat = float(np.sqrt(np.mean((c.measured[ok] - c.measured[ok].mean()) ** 2)))
    return 1.0 - c.rms / flat, c.rms, flat, c.tsr[~ok]


def _sandia_case(key, model, label, eqs):
    c = sandia_comparison(model)
    skill, rms, flat, dropped = sandia_skill(model)
    tol = 0.95
    value = rms / flat
    drop = ", ".join(f"{x:.2f}" for x in dropped)
    return ValidationCase(
        key, label, eqs, _SANDIA_REF, "independent reference",
        "power coefficient C_P(λ), skill against a flat line", value, tol,
        f"skill 1 − RMS/RMS_flat = {skill:.2f} (RMS ΔC_P = {rms:.3f}, flat line at the "
        f"measured mean {flat:.3f}) on {int(c.converged.sum())} of {c.tsr.size} points; "
        f"dropped (no momentum solution): λ = {drop}; peak {c.predicted_peak[1]:.2f} at "
        f"λ = {c.predicted_peak[0]:.1f} vs measured {c.measured_peak[1]:.2f} at "
        f"λ = {c.measured_peak[0]:.1f}",
        "skill ≥ 0.05 (RMS/RMS_flat ≤ 0.95)", _SANDIA_COND, "3.14", source_type="measured data",
        tolerance_reason="the least a model must do is beat a flat line at the measured "
                         "mean, here by at least 5 % of its RMS; the stand-in "
                         "geometry (straight blades at the equator radius, an assumed "
                         "airfoil) supports no tighter bar, so the row shows the skill "
                         "rather than claiming agreement")


@validation_case("vawt-single-sandia")
def single_streamtube_against_sandia() -> ValidationCase:
    return _sandia_case("vawt-single-sandia", "single", "VAWT, single stream tube",
                        ("3.155", "3.156", "3.157", "3.164"))


@validation_case("vawt-multiple-sandia")
def multiple_streamtube_against_sandia() -> ValidationCase:
    return _sandia_case("vawt-multiple-sandia", "multiple", "VAWT, multiple stream tube (36 tubes)",
                        ("3.175", "3.176", "3.177", "3.178"))


@validation_case("vawt-closed-form")
def closed_form_against_single_streamtube() -> ValidationCase:
    from .. import vawt
    sigma, cla, cd0 = 0.08, 2 * np.pi, 0.01
    lam = np.array([4.0, 6.0, 8.0, 10.0])
    res = vawt.single_streamtube(lam, sigma, vawt.SymmetricLinearAirfoil(cla, cd0))
    a = vawt.high_tsr_induction(lam, sigma, cla)
    cp = vawt.high_tsr_power_coefficient(tsr=lam, a=a, solidity=sigma, cd0=cd0)
    err = float(np.max(np.abs(cp - res.cp)))
    tol = 0.002
    return ValidationCase(
        "vawt-closed-form", "VAWT closed forms at high λ", ("3.170", "3.173"),
        "the numerical single stream tube (no small-angle approximation)",
        "self-consistency", "power coefficient C_P", err, tol, f"max |ΔC_P| = {sci(err)}",
        f"≤ {sci(tol, None)}", f"σ = {sigma:g}, C_l,α = 2π, C_d,0 = {cd0:g}, "
        f"λ = {lam.min():g}-{lam.max():g}", "3.14",
        source_type="the closed forms against the numerical model they approximate",
        tolerance_reason="the small-angle error of the closed forms at λ ≥ 4 with this light "
                         "loading (a ≈ 0.1): O(1/λ²) of C_P")
