"""Errata of Sections 3.10-3.13 found by wecode's checks."""
from .._errata import Erratum

ERRATA = [
    Erratum(
        number="Table 3.2",
        printed=r"C_{P,\max}(\lambda = 2.5) = 0.533",
        correct=r"C_{P,\max}(\lambda = 2.5) = 0.532 \quad (0.53187)",
        shown_by="Glauert's integral over a of Section 3.3 by adaptive quadrature "
                 "(wecode.validation.hawt.ideal_cp_by_integral_over_a) and the closed form "
                 "wecode.hawt.ideal_max_power_coefficient agree to 10⁻¹³ and give 0.53187; "
                 "tests/test_validation_cases.py::"
                 "test_table_3_2_tolerance_is_its_rounding_and_the_misprint_is_in_the_errata",
        note="The printed value misses the integral by 0.0011, more than twice its rounding (0.0005). "
             "Every other entry of the table is the integral rounded to three decimals (to "
             "10⁻⁵: λ = 1 gives 0.415496, printed 0.416).",
    ),
    Erratum(
        number="3.123",
        printed=r"a_i = 1\big/\left[1 + 4\sin^2\varphi_i/(\sigma'_i C_{l,i}\cos\varphi_i)\right]",
        correct=r"a_i = 1\big/\left[1 + 4F_i\sin^2\varphi_i/(\sigma'_i C_{l,i}\cos\varphi_i)\right]",
        shown_by="wecode.derivations.method1_relations: (3.117), which carries F_i, follows from "
                 "momentum with tip loss only with F in a/(1-a) = σ'C_l cosφ/(4F sin²φ); "
                 "tests/test_hawt_bem.py::test_method1_final_axial_induction_needs_tip_loss "
                 "shows that the printed form breaks the velocity triangle (3.127) when F < 1",
        note="The relation is unnumbered in the book: it follows (3.123) and gives the final a_i "
             "of Method 1. The same relation is printed with F in Method 2, Eq. (3.131). "
             "Without tip loss "
             "(F = 1) the two forms agree.",
    ),
    Erratum(
        number="3.132",
        printed=r"\begin{aligned} a_{i,j} &= \frac{1}{F_{i,j}}\left[0.143 + \sqrt{s_{i,j}}"
                r"\right], \\ s_{i,j} &= 0.0203 - 0.6427(0.889 - C_{T_r,i,j}) \end{aligned}",
        correct=r"\begin{aligned} a_{i,j+1} &= \frac{1}{F_{i,j}}\left[0.143 + \sqrt{s_{i,j}}"
                r"\right], \\ s_{i,j} &= 0.0203 - 0.6427(0.889 - C_{T_r,i,j}) \end{aligned}",
        shown_by="the iteration of Method 2: (3.132) is the update of a for iteration j+1, "
                 "like (3.131) beside it",
        note="Index only. Independently of the index, the switch at C_T,r = 0.96 joins the "
             "momentum branch only for F ≈ 1 (to 2e-4 in a): for F < 0.96 momentum theory "
             "never reaches C_T,r = 0.96, and (3.130) carries drag that (3.131) leaves out. "
             "At the design point of the rotor of Section 3.10 the tip element then has no "
             "windmill-state solution of the printed equations (tests/test_hawt_bem.py::"
             "test_book_switch_has_no_windmill_solution_at_the_design_tip). "
             "wecode therefore defaults to Buhl's F-consistent form (high_induction='buhl'), "
             "which equals the printed relation at F = 1; high_induction='book' is (3.132) "
             "as printed, accepting each branch within 0.01 of the switch.",
    ),
]
