"""Section 4.3.2.2, uniform cantilever: Eqs. (4.29)-(4.32), checked independently."""
import numpy as np
import pytest
import sympy as sp
from scipy import integrate, optimize

import wecode
from wecode.validation import BLEVINS_BETA_L
from wecode.beams.cantilever import BOOK_BETA_L_SQUARED
from wecode.derivations import euler_cantilever_derivation

# Blevins (1979), Formulas for Natural Frequency and Mode Shape, Table 8-1 (clamped-free):
# lambda_i = (beta L)_i (wecode.validation.BLEVINS_BETA_L, shown on the validation page).


@pytest.fixture(scope="module")
def euler():
    return euler_cantilever_derivation()


@pytest.mark.equation("4.32")
def test_beta_l_matches_blevins_and_solves_the_equation():
    bl = wecode.beams.cantilever_beta_l(5)
    np.testing.assert_allclose(bl, BLEVINS_BETA_L, rtol=0, atol=5e-9)
    # Substitution: cosh cos + 1 vanishes to rounding, relative to the size of cosh.
    assert np.all(np.abs(wecode.beams.cantilever_frequency_equation(bl)) / np.cosh(bl) < 1e-14)


@pytest.mark.equation("4.32")
def test_beta_l_against_brentq_and_asymptote():
    bl = wecode.beams.cantilever_beta_l(30)
    assert np.all(np.diff(bl) > 0)
    f = lambda b: np.cos(b) + 1 / np.cosh(b)
    ref = [optimize.brentq(f, (k - 0.5) * np.pi - 0.5, (k - 0.5) * np.pi + 0.5, xtol=1e-14)
           for k in range(1, 31)]
    np.testing.assert_allclose(bl, ref, rtol=1e-13)
    # Large i: (βL)_i -> (2i - 1) π/2.
    assert abs(bl[-1] - 59 * np.pi / 2) < 1e-12


@pytest.mark.equation("4.32")
def test_book_constants_against_frequency_equation():
    # The text quotes (βL)_i² = 3.52, 22.4, 61.7. (4.32) gives 3.516, 22.034, 61.697: the
    # first and third agree to the printed digits, the second does not (erratum).
    sq = wecode.beams.cantilever_beta_l(3) ** 2
    assert round(sq[0], 2) == BOOK_BETA_L_SQUARED[0]
    assert round(sq[2], 1) == BOOK_BETA_L_SQUARED[2]
    assert round(sq[1], 1) == 22.0 and abs(sq[1] - BOOK_BETA_L_SQUARED[1]) > 0.3
    assert [e.number for e in wecode.errata.all_errata()].count("4.32") == 1


@pytest.mark.equation("4.29", "4.32")
def test_mode_shape_solves_beam_equation_and_boundary_conditions(euler):
    d = euler
    assert d.beam_equation_residual == 0
    assert d.y_at_root == 0 and d.slope_at_root == 0 and d.shear_at_tip == 0
    assert d.moment_at_tip_check == 0
    # The tip moment vanishes exactly at the roots of (4.32), not elsewhere.
    m_tip = sp.lambdify((d.beta, d.L), d.moment_at_tip)
    bl = wecode.beams.cantilever_beta_l(3)
    assert np.all(np.abs(m_tip(bl, 1.0)) < 1e-9 * bl**2)
    assert abs(m_tip(3.0, 1.0)) > 1.0
    # The package's (numerically stable) form equals (4.29) as derived, normalised at x = L.
    y = sp.lambdify((d.x, d.beta, d.L), d.mode_shape)
    x = np.linspace(0, 1, 41)
    for i, b in enumerate(bl, start=1):
        np.testing.assert_allclose(wecode.beams.cantilever_mode_shape(i, x),
                                   y(x, b, 1.0) / y(1.0, b, 1.0), atol=1e-12)


@pytest.mark.equation("4.29")
def test_mode_shapes_orthogonal_normalised_and_nodes():
    # Independent properties: eigenfunctions of the self-adjoint cantilever problem are
    # orthogonal; mode i has i - 1 nodes in (0, 1); y(L) = 1; y(0) = y'(0) = 0.
    modes = np.arange(1, 7)
    # Gauss-Legendre quadrature on 80 nodes integrates these smooth shapes (mode 6 has five
    # nodes) to rounding; all pairs at once. The diagonal is the norm, away from zero.
    g, w = np.polynomial.legendre.leggauss(80)
    shapes = wecode.beams.cantilever_mode_shape(modes[:, None], 0.5 * (g + 1.0))
    gram = 0.5 * (shapes * w) @ shapes.T
    off = gram[~np.eye(modes.size, dtype=bool)]
    assert np.all(np.abs(off) < 1e-9) and np.all(np.diag(gram) > 0.1)
    # ... and the quadrature is converged: adaptive quad agrees for one pair.
    val, _ = integrate.quad(lambda s: wecode.beams.cantilever_mode_shape(2, s)
                            * wecode.beams.cantilever_mode_shape(5, s), 0, 1, limit=200)
    assert gram[1, 4] == pytest.approx(val, abs=1e-12)
    x = np.linspace(0, 1, 4001)
    y = wecode.beams.cantilever_mode_shape(modes[:, None], x)
    assert y.shape == (6, 4001)
    np.testing.assert_allclose(y[:, -1], 1.0, atol=1e-12)
    assert np.all(np.abs(y[:, 0]) < 1e-12)
    np.testing.assert_allclose(y[:, 2] / y[:, 1], 4.0, rtol=1e-2)  # y ~ x²: zero root slope
    nodes = np.sum(np.diff(np.sign(y[:, 1:]), axis=1) != 0, axis=1)
    np.testing.assert_array_equal(nodes, modes - 1)
    # High modes stay finite and normalised (no cancellation in cosh - sinh).
    assert np.all(np.isfinite(wecode.beams.cantilever_mode_shape(25, x)))


@pytest.mark.equation("4.29", "4.31")
def test_rayleigh_quotient_of_mode_shape_gives_frequency():
    # ω² = EI ∫ y''² dx / (ρ̃ ∫ y² dx) with y'' from finite differences of (4.29).
    EI, rho, L = 2.0e6, 35.0, 12.0
    x = np.linspace(0, 1, 20001)
    h = (x[1] - x[0]) * L
    w = wecode.beams.cantilever_frequencies(EI, rho, L, 3)
    for i in range(3):
        y = wecode.beams.cantilever_mode_shape(i + 1, x)
        ypp = np.gradient(np.gradient(y, h), h)
        num = EI * integrate.simpson(ypp[2:-2] ** 2, dx=h)
        den = rho * integrate.simpson(y**2, dx=h)
        assert np.sqrt(num / den) == pytest.approx(w[i], rel=2e-3)


@pytest.mark.equation("4.30", "4.31")
def test_beta_l_relation_dimensions_and_inverse(euler):
    d = euler
    bl, EI, rho, L = sp.symbols("beta_L EI rho_tilde L", positive=True)
    assert sp.simplify(d.frequency - bl**2 / L**2 * sp.sqrt(EI / rho)) == 0
    assert d.dimension_of_beta_l4 == {}
    assert d.dimension_of_beta_l4_extracted != {}          # the extracted form: length^-8
    assert d.dimension_of_frequency == {"Dimension(time, T)": -1}
    # Numerically: (4.30) applied to the frequencies of (4.31) returns the roots of (4.32).
    w = wecode.beams.cantilever_frequencies(3.0e7, 210.0, 25.0, 4)
    np.testing.assert_allclose(wecode.beams.beam_frequency_parameter(w, 3.0e7, 210.0, 25.0),
                               wecode.beams.cantilever_beta_l(4), rtol=1e-13)


@pytest.mark.equation("4.31")
def test_cantilever_frequencies_against_finite_elements_and_scaling():
    w = wecode.beams.cantilever_frequencies(1.0, 1.0, 1.0, 3)
    np.testing.assert_allclose(w, wecode.beams.fem_beam_frequencies(1.0, 1.0, 1.0, n_elements=40, n_modes=3),
                               rtol=2e-6)
    # Broadcasting: one row per beam, frequencies along the last axis; ω ∝ 1/L².
    rows = wecode.beams.cantilever_frequencies([1.0, 4.0], 1.0, [1.0, 2.0], 2)
    assert rows.shape == (2, 2)
    np.testing.assert_allclose(rows[1], w[:2] * 2 / 4, rtol=1e-14)


@pytest.mark.bad_input("4.29", "4.30", "4.31", "4.32")
@pytest.mark.parametrize("call, name", [
    (lambda: wecode.beams.cantilever_frequencies(0.0, 1.0, 1.0), "EI"),
    (lambda: wecode.beams.cantilever_frequencies(1.0, -1.0, 1.0), "mass_per_length"),
    (lambda: wecode.beams.cantilever_frequencies(1.0, 1.0, 0.0), "length"),
    (lambda: wecode.beams.cantilever_frequencies(1.0, 1.0, 1.0, 0), "n_modes"),
    (lambda: wecode.beams.cantilever_beta_l(0), "n_modes"),
    (lambda: wecode.beams.cantilever_beta_l(2.5), "n_modes"),
    (lambda: wecode.beams.cantilever_mode_shape(0, 0.5), "mode"),
    (lambda: wecode.beams.cantilever_mode_shape(1, 1.5), "x_over_L"),
    (lambda: wecode.beams.beam_frequency_parameter(-1.0, 1.0, 1.0, 1.0), "omega"),
    (lambda: wecode.beams.beam_frequency_parameter(1.0, 1.0, 1.0, -2.0), "length"),
])
def test_cantilever_bad_input(call, name):
    wecode.beams.cantilever_mode_shape(1, 0.5)
    wecode.beams.beam_frequency_parameter(1.0, 1.0, 1.0, 1.0)
    wecode.beams.cantilever_frequencies(1.0, 1.0, 1.0)
    with pytest.raises(ValueError, match=name):
        call()
