"""Errata of Section 4.3.2.2 (uniform cantilever and Myklestad method)."""
from .._errata import Erratum

ERRATA = [
    Erratum(
        "4.30",
        r"(\beta L)_i^4 = \tilde\rho\,\omega_i^2 / (E I L^4)",
        r"(\beta L)_i^4 = \tilde\rho\,\omega_i^2 L^4 / (E I)",
        "tests/test_beams_cantilever.py::test_beta_l_relation_dimensions_and_inverse "
        "(wecode.derivations.euler_cantilever_derivation: the extracted form has dimension "
        "length⁻⁸; only the corrected form is dimensionless and gives (4.31))",
        "The extraction reads '(βL)_i⁴ = ρ̃ω_i²/(EIL⁴)', an inline fraction whose parentheses "
        "put L⁴ in the denominator. An extraction does not invent parentheses, so this is "
        "judged a printed error, though the extraction alone cannot prove it. The printed "
        "(4.31) follows only from the corrected form, so the slip is confined to (4.30).",
    ),
    Erratum(
        "4.32",
        r"(\beta L)_i^2 = 3.52,\ 22.4,\ 61.7",
        r"(\beta L)_i^2 = 3.516,\ 22.03,\ 61.70",
        "tests/test_beams_cantilever.py::test_book_constants_against_frequency_equation",
        "The constants are quoted in plain text after (4.32) ('3.52, 22.4, and 61.7'), which "
        "the extraction does not garble: a printed error. The second root of (4.32) is "
        "(βL)₂ = 4.6941, so (βL)₂² = 22.0345 (Blevins 1979, Table 8-1), not 22.4; the first "
        "and third agree with the printed digits.",
    ),
    Erratum(
        "4.34",
        r"S_{i+1} = S_i - m_i\omega^2 y_i - F_{i+1}\theta_i",
        r"S_{i+1} = S_i - m_i\omega^2 y_i",
        "tests/test_beams_myklestad.py::test_sequence_derivation_matches_printed_forms and "
        "tests/test_beams_myklestad.py::test_printed_shear_form_fails_to_converge",
        "The moment equation (4.35) takes the shear S perpendicular to the undeflected beam "
        "axis and the tension F along it (its term F θ l is the moment of the tension over "
        "the rise of the section). The tension then has no component across the axis and no "
        "place in the transverse force balance of a mass: the extra −F_{i+1}θ_i counts it a "
        "second time. The extra term does not vanish as the spacing shrinks, and with it the "
        "computed frequencies do not converge (the first rotating frequency comes out 2.3 "
        "times too high with 10 stations and is lost altogether with 20). Judged a printed "
        "error: the extraction scrambles the equation numbers (4.34)–(4.37) and the moment "
        "equation, but the shear line comes out whole, 'S_{i+1} = S_i − m_iω²y_i − "
        "F_{i+1}θ_i' (with θ extracted as y); it is taken as (4.34) from the order of the "
        "equations.",
    ),
]
