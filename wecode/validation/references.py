"""Published reference values that the validation cases (and the tests) compare against.

Each constant gives its source.  Larger data sets live in ``wecode/data`` with a PROVENANCE.md
(the Wright et al. rotating-beam table, the NREL Phase VI and Sandia measurements).
"""
from __future__ import annotations

import numpy as np

__all__ = ["INGRAM_2011", "TABLE_3_2", "TABLE_3_2_MISPRINTS", "HODGES_RUTKOWSKI_MODE1", "BLEVINS_BETA_L"]

#: Ingram, G. (2011) *Wind Turbine Blade Analysis using the Blade Element Momentum Method*,
#: Durham University: R = 5 m, B = 3, λ = 8, C_l = 0.084 α(deg), C_d = 0, no tip loss.
#: Expected values as converged from Ingram's spreadsheet by A. Ning for CCBlade.jl
#: (test/runtests.jl, byuflowlab/CCBlade.jl @ da260cc4), whose tolerances are 1e-4 on a and
#: a' and 1e-3 deg on β = 90° − φ.  The innermost element (r = 0.2 m) is excluded there (the
#: spreadsheet fixed its C_l); the expected values are for ``r[1:]``.
INGRAM_2011 = {
    "radius": 5.0,
    "blades": 3,
    "tsr": 8.0,
    "cl_alpha_per_deg": 0.084,
    "hub_radius": 0.01,
    "r": np.array([0.2, 1.0, 2.0, 3.0, 4.0, 5.0]),
    "gamma_deg": np.array([61.0, 74.31002131, 84.89805553, 89.07195504, 91.25038415,
                           92.58003871]),
    "chord": np.array([0.7, 0.706025153, 0.436187551, 0.304517933, 0.232257636,
                       0.187279622]),
    "a": np.array([0.2443, 0.2497, 0.2533, 0.2556, 0.25725]),
    "a_prime": np.array([0.0676, 0.0180, 0.0081, 0.0046, 0.0030]),
    "beta_deg": np.array([66.1354, 77.0298, 81.2283, 83.3961, 84.7113]),
    "tolerance_a": 1e-4,
    "tolerance_beta_deg": 1e-3,
}

#: Manwell et al. (2009), Table 3.2 (Section 3.3): C_P,max of the ideal rotor with wake
#: rotation against the tip speed ratio, as printed to three decimals.
TABLE_3_2 = {0.5: 0.289, 1.0: 0.416, 1.5: 0.477, 2.0: 0.511, 2.5: 0.533, 5.0: 0.570,
             7.5: 0.581, 10.0: 0.585}

#: Entries of Table 3.2 that are misprinted (in the errata): λ and the value of Glauert's
#: integral (Section 3.3, by adaptive quadrature in ``wecode.validation.hawt``), which the
#: printed value misses by more than its rounding.
TABLE_3_2_MISPRINTS = {2.5: 0.53187}

#: Hodges, D. H., Rutkowski, M. J. (1981) Free-vibration analysis of rotating beams by a
#: variable-order finite-element method. AIAA Journal 19(11), 1459-1466, Table 1: first
#: flapwise frequency of a uniform rotating cantilever (no hub radius), ω/√(EI/(μL⁴)) against
#: the rotation parameter Ω/√(EI/(μL⁴)).
HODGES_RUTKOWSKI_MODE1 = {0: 3.5160, 1: 3.6816, 2: 4.1373, 3: 4.7973, 4: 5.5850, 5: 6.4495,
                          6: 7.3604, 7: 8.2996, 8: 9.2568, 9: 10.2257, 10: 11.2023,
                          11: 12.1843, 12: 13.1702}

#: Blevins, R. D. (1979) *Formulas for Natural Frequency and Mode Shape*, Table 8-1
#: (clamped-free): (βL)_i of the first five modes.
BLEVINS_BETA_L = [1.87510407, 4.69409113, 7.85475744, 10.99554073, 14.13716839]
