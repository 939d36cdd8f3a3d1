"""Errata of Section 4.4.2 (the linearized hinge-spring blade model)."""
from .._errata import Erratum

ERRATA = [
    Erratum(
        number="4.59",
        printed=r"I_b = m_B\,\frac{R^2}{3}\,(1-e)^3",
        correct=r"I_b = m_B\,\frac{R^2}{3}\,(1-e)^2 \quad (m_B\text{: mass from } eR "
                r"\text{ to } R)",
        shown_by="wecode.derivations.inertia_derivation() and offset_derivation(): with the "
                 "printed (4.59) and r_g = R(1 − e)/2, the book's own ε = m_B e r_g R/I_b "
                 "gives 3e/[2(1 − e)²], not the 3e/[2(1 − e)] of (4.74). Integrating r² dm over "
                 "a uniform blade of mass m_B hinged at eR gives I_b = m_B R²(1 − e)²/3, and "
                 "with it (4.74) and G = g m_B r_g/I_b hold as printed "
                 "(tests/test_hinge_spring_derivations.py::test_offset_inertia_and_epsilon)",
        note="The extraction of (4.59) is clean ('I_b = m_B(R²/3)(1 − e)³'), so this is the "
             "printed form. The print is inconsistent about what m_B means, not wrong in "
             "every reading: (1 − e)³ is right if m_B is the mass of a uniform blade reaching "
             "from the rotor axis to the tip, of which only m_B(1 − e) flaps; but then m_B in "
             "(4.74) and in G must be replaced by m_B(1 − e). The two readings give the same "
             "e, ε, G and frequencies; only I_b and K_β differ, by the factor 1 − e. wecode "
             "takes m_B as the mass of the part of the blade that flaps, which keeps (4.74) "
             "and G as printed."),
    Erratum(
        number="4.61",
        printed=r"G = m_B r_g / I_b \quad (\text{in the sentence after (4.61)})",
        correct=r"G = g\, m_B r_g / I_b",
        shown_by="wecode.derivations.flapping_equation_derivation(): dividing (4.72) by I_b "
                 "gives the gravity term g m_B r_g/I_b of (4.73); G cos ψ adds to Ω², so G "
                 "must be a squared frequency (s⁻²), which m_B r_g/I_b (m⁻¹) is not "
                 "(tests/test_hinge_spring_derivations.py::test_flapping_equation_4_70_to_4_73)",
        note="The text extraction of the sentence that defines G reads 'G = m_B r_g/I_b', "
             "without g. Whether the print or only the extraction lost the g cannot be told "
             "from the extraction; wecode uses G = g m_B r_g/I_b, the only form consistent "
             "with (4.72)."),
]
