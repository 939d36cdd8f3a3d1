"""Errata of Section 3.14: printed equations that fail an independent check."""
from .._errata import Erratum

ERRATA = [
    Erratum(
        number="3.161",
        printed=r"Q = B H \tilde F_T",
        correct=r"Q = B R H \tilde F_T",
        shown_by=("units: B H F̃_T is a force [N], not a torque [N m]; the sentence before it "
                  "('the product of the radius and the tangential force') and (3.162), "
                  "P = ΩRH(Bc/2π)∫…, both have R. tests/test_vawt_single_streamtube.py::"
                  "test_torque_and_power_chain_reproduces_3_162"),
        note="The radius is missing in the print (as the PDF extraction shows it); (3.162) is "
             "right as printed."),
    Erratum(
        number="3.172",
        printed=(r"\begin{aligned} C_P = {} & \frac{1}{4\pi}\frac{Bc}{R}\frac{C_{l,\alpha}}"
                 r"{\lambda}(1-a)^4(y^2+1) \\ & - \frac{1}{2}\frac{Bc}{R}C_{d,0}\lambda(1-a)^2"
                 r"(y^2+1) \end{aligned}"),
        correct=(r"\begin{aligned} C_P = {} & \frac{1}{4}\frac{Bc}{R}\frac{C_{l,\alpha}}"
                 r"{\lambda}(1-a)^4(y^2+1) \\ & - \frac{1}{2}\frac{Bc}{R}C_{d,0}\lambda(1-a)^2"
                 r"(y^2+1) \end{aligned}"),
        shown_by=("sympy: integrating (3.164) with C_l = C_l,α α, α = cos φ/y, C_d = C_d,0 "
                  "(wecode.derivations.vawt_power_derivation) gives 1/4, because "
                  "∫₀^{2π} cos²φ dφ = π cancels the π of (3.164); quadrature of (3.164) agrees "
                  "(tests/test_vawt_closed_forms.py::test_3_172_is_the_small_angle_integral_of_"
                  "3_164); and only 1/4 leads to the printed (3.173), 4a(1-a)^2."),
        note="As the PDF extraction shows the print. The drag term is right as printed. With 1/(4π), (3.173) would read "
             "4a(1-a)^2/π and the no-drag optimum 16/(27π) instead of the Betz limit (3.174)."),
]
