"""Validation cases of Section 4.3.2.2: the Euler cantilever and Myklestad's method."""
from __future__ import annotations

import numpy as np

from ._case import ValidationCase, validation_case
from ._format import pct, sci
from .references import BLEVINS_BETA_L

__all__ = []

_MYK_EQS = ("4.33a", "4.33b", "4.34", "4.35", "4.36", "4.37", "4.38")


def _w():
    import wecode.beams
    return wecode.beams


def _unit_beam(n):
    return _w().uniform_beam_stations(1.0, 1.0, 1.0, n)


@validation_case("euler-blevins")
def euler_against_blevins() -> ValidationCase:
    w = _w()
    err = float(np.max(np.abs(w.cantilever_beta_l(5) - BLEVINS_BETA_L)))
    tol = 5e-9
    return ValidationCase(
        "euler-blevins", "Euler cantilever, frequency equation", ("4.32",),
        "Blevins (1979), Table 8-1: (βL)_i of the clamped-free beam", "independent reference",
        "(βL)_i, first 5 modes", err, tol, f"max |Δ(βL)| = {sci(err)}",
        f"≤ {sci(tol, None)}", "uniform beam, modes 1-5", "4.3.2.2",
        source_type="published table",
        tolerance_reason="half a unit of the 8th decimal printed by Blevins")


@validation_case("myklestad-euler")
def myklestad_against_euler() -> ValidationCase:
    w = _w()
    n = 100
    err = np.abs(w.myklestad_frequencies(*_unit_beam(n), 0.0, 3)
                 / w.cantilever_frequencies(1.0, 1.0, 1.0, 3) - 1)
    tol = 3e-4
    return ValidationCase(
        "myklestad-euler", "Myklestad's method", _MYK_EQS,
        "the Euler solution (4.29)-(4.32) of the uniform cantilever, with (βL)_i of Blevins "
        "(1979), Table 8-1", "independent reference",
        "natural frequencies, modes 1-3", float(err.max()), tol,
        f"max |Δω|/ω = {sci(err.max())}", f"≤ {sci(tol, None)}",
        f"non-rotating uniform beam, {n} lumped masses", "4.3.2.2",
        source_type="analytic result",
        tolerance_reason="the lumped-mass error falls as 1/n² at rest: 1.3 × 10⁻⁴ at 100 "
                         "masses; 3 × 10⁻⁴ allows a factor 2")


@validation_case("myklestad-wright")
def myklestad_against_wright() -> ValidationCase:
    w = _w()
    ref = w.rotating_uniform_beam_reference()
    n = 200
    f = w.myklestad_frequencies(*_unit_beam(n), ref["rotor_speed"], 3)
    err = float(np.max(np.abs(f / ref["frequencies"] - 1)))
    tol = 2.5e-3
    s = ref["rotor_speed"]
    return ValidationCase(
        "myklestad-wright", "Myklestad's method", _MYK_EQS,
        "Wright et al. (1982), exact rotating-beam frequencies, tabulated by Bir (2009)",
        "independent reference", "natural frequencies, modes 1-3", err, tol,
        f"max |Δω|/ω = {pct(err)}", f"≤ {pct(tol)}",
        f"rotating uniform beam, Ω√(ρ̃L⁴/EI) = {s.min():g}-{s.max():g}, {n} lumped masses "
        "(error first order in the spacing)", "4.3.2.2", source_type="published table",
        tolerance_reason="the rotating lumped-mass error is first order in the spacing: "
                         "about 0.16 % at 200 masses (limits table); 0.25 % bounds it")


@validation_case("fem-wright")
def fem_against_wright() -> ValidationCase:
    w = _w()
    ref = w.rotating_uniform_beam_reference()
    fem = np.array([w.fem_beam_frequencies(1.0, 1.0, 1.0, n_elements=30, rotor_speed=s,
                                           n_modes=3) for s in ref["rotor_speed"]])
    err = float(np.max(np.abs(fem - ref["frequencies"])))
    tol = 6e-4
    return ValidationCase(
        "fem-wright", "finite elements with centrifugal stiffening (the reference method)", (),
        "Wright et al. (1982), tabulated by Bir (2009)", "independent reference",
        "non-dimensional frequencies, modes 1-3", err, tol, f"max |Δω̄| = {sci(err)}",
        f"≤ {sci(tol, None)}", "rotating uniform beam, 30 Hermite elements", "4.3.2.2",
        source_type="published table",
        tolerance_reason="the table's printed rounding (5 × 10⁻⁴) and 10⁻⁴ for the "
                         "discretisation of 30 elements")


@validation_case("myklestad-fem")
def myklestad_against_fem() -> ValidationCase:
    w = _w()
    blade = dict(length=20.0, mass_per_length_root=120.0, mass_per_length_tip=30.0,
                 EI_root=2.0e7, EI_tip=1.0e6)
    ne = 100
    r = (np.arange(ne) + 0.5) / ne
    ei_fem = blade["EI_root"] + (blade["EI_tip"] - blade["EI_root"]) * r
    rho_fem = (blade["mass_per_length_root"]
               + (blade["mass_per_length_tip"] - blade["mass_per_length_root"]) * r)
    speeds = (0.0, 2.0, 5.0)
    myk = w.myklestad_frequencies(*w.tapered_beam_stations(**blade, n_masses=200), speeds, 3)
    fem = np.array([w.fem_beam_frequencies(ei_fem, rho_fem, blade["length"], rotor_speed=s,
                                           n_modes=3) for s in speeds])
    err = float(np.max(np.abs(myk / fem - 1)))
    tol = 2e-3
    return ValidationCase(
        "myklestad-fem", "Myklestad's method", _MYK_EQS,
        "finite elements with centrifugal stiffening (wecode.beams.fem_beam_frequencies)",
        "self-consistency", "natural frequencies, modes 1-3", err, tol,
        f"max |Δω|/ω = {pct(err)}", f"≤ {pct(tol)}",
        "tapered 20 m blade (mass 120→30 kg/m, EI 2×10⁷→10⁶ N m²), Ω = 0, 2, 5 rad/s; "
        "200 masses, 100 elements", "4.3.2.2",
        source_type="another method inside wecode",
        tolerance_reason="the rotating lumped-mass error at 200 masses (0.16 % on a uniform "
                         "beam), with the elements' midpoint properties")
