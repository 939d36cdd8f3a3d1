"""Errata of Section 4.3.2.1 (Eqs. 4.15-4.28), each shown by a named test.

The phase angles (4.20) and (4.26) are not listed: tan φ equals the printed ratio for the right
angle too, so the printed equations hold; they leave the quadrant to the reader.  wecode takes
it from the signs of sin φ and cos φ (two-argument arctangent); see the docstrings of
``free_vibration_phase`` and ``phase_angle`` and the notes in the chapter.
"""
from .._errata import Erratum

ERRATA = [
    Erratum(
        number="4.25",
        printed=r"x(t) = \frac{F_0}{k}\,\frac{\sin(\omega t - \phi)}{\sqrt{\left[1-(\omega/"
                r"\omega_n)^2\right]^2 + \left[2\xi(\omega/\omega_n)^2\right]}}",
        correct=r"x(t) = \frac{F_0}{k}\,\frac{\sin(\omega t - \phi)}{\sqrt{\left[1-(\omega/"
                r"\omega_n)^2\right]^2 + \left[2\xi(\omega/\omega_n)\right]^2}}",
        shown_by="wecode.derivations.forced_vibration (residual of the printed form in (4.24) "
                 "is not zero); tests/test_vibrations_forced.py::test_printed_425_fails_ode",
        note="The denominator reads '[1 − (ω/ω_n)²]² + [2ξ(ω/ω_n)²]': the first bracket is "
             "squared as a whole, but in the damping term the square sits on the frequency "
             "ratio inside the bracket. The extraction shows this the same way in (4.25) and "
             "(4.27), so it is judged a printed error rather than an artefact of the "
             "extraction. With r = ω/ω_n the damping term must be [2ξr]² = 4ξ²r², not 2ξr²; "
             "the two agree only at r = 0 or ξ = 1/2.",
    ),
    Erratum(
        number="4.27",
        printed=r"\frac{xk}{F_0} = \frac{1}{\sqrt{\left[1-(\omega/\omega_n)^2\right]^2 + "
                r"\left[2\xi(\omega/\omega_n)^2\right]}}",
        correct=r"\frac{xk}{F_0} = \frac{1}{\sqrt{\left[1-(\omega/\omega_n)^2\right]^2 + "
                r"\left[2\xi(\omega/\omega_n)\right]^2}}",
        shown_by="wecode.derivations.forced_vibration (undetermined coefficients); "
                 "tests/test_vibrations_forced.py::test_amplitude_ratio_derived_by_sympy",
        note="The same misplaced square as in (4.25) (see there). At resonance (r = 1) the "
             "printed form gives 1/√(2ξ) instead of 1/(2ξ): for ξ = 0.1, 2.24 instead of 5.",
    ),
]
