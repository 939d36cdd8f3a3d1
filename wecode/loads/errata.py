"""Errata of Section 4.4.1 (loads in an ideal rotor)."""
from .._errata import Erratum

ERRATA = [
    Erratum(
        number="4.45",
        printed=r"Q = C_Q\,\tfrac12\rho\pi R^2 U^2",
        correct=r"Q = C_Q\,\tfrac12\rho\pi R^3 U^2",
        shown_by="wecode.derivations.torque_derivation(): Q = P/Ω with C_P = C_Q λ and "
                 "λ = ΩR/U gives Q = C_Q ½ρπR³U²; the printed form has the dimensions of a "
                 "force (M L T⁻²), not of a torque (M L² T⁻²) "
                 "(tests/test_loads_ideal_rotor.py::test_torque_coefficient_form_and_dimensions)",
        note="A printed error: the extraction of (4.45) is clean ('Q = C_Q ½ρπR²U²', with "
             "the R² of (4.44) just above it). The torque needs one more power of the radius "
             "than the thrust (4.39): the torque coefficient is referred to the thrust-like "
             "force ½ρπR²U² acting at the arm R."),
]
