"""Section 4.3.2.2: the uniform Euler-Bernoulli cantilever, Eqs. (4.29)-(4.32).

A uniform beam of length L, bending stiffness EI and mass per unit length ρ̃, clamped at x = 0
and free at x = L, vibrates in modes whose shapes are (4.29) and whose natural frequencies
follow from the roots (βL)_i of the frequency equation (4.32) through (4.30)-(4.31).

References
----------
Manwell, J. F., McGowan, J. G., Rogers, A. L. (2009) *Wind Energy Explained: Theory, Design
and Application*, 2nd ed., Wiley, Section 4.3.2.2.

Thomson, W. T., Dahleh, M. D. (1997) *Theory of Vibration with Applications*, 5th ed.,
Prentice Hall, Chapter 9.

Blevins, R. D. (1979) *Formulas for Natural Frequency and Mode Shape*, Van Nostrand Reinhold,
Table 8-1.
"""
from __future__ import annotations

import functools

import numpy as np

from .._registry import implements
from .._roots import bisect_brackets
from ._common import check_n_modes
from .._validation import as_float_array, check_positive, check_range, scalar_or_array

__all__ = ["cantilever_frequency_equation", "cantilever_beta_l", "cantilever_mode_shape",
           "beam_frequency_parameter", "cantilever_frequencies", "BOOK_BETA_L_SQUARED"]

#: The constants (βL)_i² for the first three modes as quoted in the text after (4.32).
BOOK_BETA_L_SQUARED = (3.52, 22.4, 61.7)


def cantilever_frequency_equation(beta_l):
    r"""Left side of the frequency equation (4.32), :math:`\cosh(\beta L)\cos(\beta L) + 1`.

    Parameters
    ----------
    beta_l : array_like
        Dimensionless frequency parameter βL [-].

    Returns
    -------
    numpy.ndarray or float
        cosh(βL) cos(βL) + 1 [-]; zero at the natural frequencies of the cantilever.
    """
    b = as_float_array("beta_l", beta_l)
    result = np.cosh(b) * np.cos(b) + 1.0
    return scalar_or_array(result)


def _scaled_frequency_equation(b):
    # (4.32) divided by cosh(βL) > 0: same roots and signs, no overflow at high modes.
    return np.cos(b) + 1.0 / np.cosh(b)


@implements("4.32", "Frequency equation of the uniform cantilever (roots (βL)_i)",
            r"\cosh(\beta L)_i \cos(\beta L)_i + 1 = 0")
def cantilever_beta_l(n_modes):
    r"""The first ``n_modes`` roots (βL)_i of the cantilever frequency equation (4.32).

    Each root is bracketed in [(i-1)π, iπ], where cos(βL) + 1/cosh(βL) (the equation divided
    by cosh βL) changes sign exactly once, and refined by bisection on all brackets at once to
    machine precision.

    Parameters
    ----------
    n_modes : int
        Number of modes, ≥ 1.

    Returns
    -------
    numpy.ndarray
        (βL)_1 ... (βL)_n [-], increasing: 1.8751, 4.6941, 7.8548, ...

    References
    ----------
    Manwell et al. (2009), Eq. (4.32); Blevins (1979), Table 8-1.
    """
    return np.array(_beta_l_roots(check_n_modes(n_modes)))


@functools.lru_cache(maxsize=32)
def _beta_l_roots(n):
    # Constants, solved once per n (Myklestad's method asks for them at every call).
    k = np.arange(1, n + 1, dtype=float)
    # bracket width pi * 2**-80: far below double precision
    return tuple(bisect_brackets(_scaled_frequency_equation, (k - 1.0) * np.pi, k * np.pi, 80))


def _cantilever_mode_shape(b, xi):
    """Kernel of (4.29), unchecked (see :func:`cantilever_mode_shape`): the shape of the mode
    with root ``b`` = (βL)_i at x/L = ``xi``, normalised to 1 at the free end."""
    def shape(z, bl):
        sigma = (np.sinh(bl) - np.sin(bl)) / (np.cosh(bl) + np.cos(bl))
        one_minus = (np.exp(-bl) + np.cos(bl) + np.sin(bl)) / (np.cosh(bl) + np.cos(bl))
        hyper = 0.5 * one_minus * np.exp(z) + 0.5 * (1.0 + sigma) * np.exp(-z)
        return hyper - np.cos(z) + sigma * np.sin(z)

    return shape(b * xi, b) / shape(b, b)


@implements("4.29", "Mode shape of the uniform cantilever, normalised to 1 at the free end",
            r"\begin{aligned} "
            r"y_i = A\biggl[\, &\cosh\frac{(\beta L)_i x}{L} - \cos\frac{(\beta L)_i x}{L} "
            r"\\ "
            r"&- \frac{\sinh(\beta L)_i - \sin(\beta L)_i}{\cosh(\beta L)_i + \cos(\beta "
            r"L)_i} \\ "
            r"&\times \left(\sinh\frac{(\beta L)_i x}{L} - \sin\frac{(\beta L)_i "
            r"x}{L}\right)\biggr] "
            r"\end{aligned}",
            kernel=_cantilever_mode_shape)
def cantilever_mode_shape(mode, x_over_L):
    r"""Mode shape i of the uniform cantilever, Eq. (4.29), with y_i = 1 at the free end.

    The constant A is chosen so that y_i(L) = 1, as the book suggests.  The hyperbolic part is
    evaluated as ½(1-σ)e^z + ½(1+σ)e^{-z} with 1-σ computed without cancellation, so high
    modes do not lose precision.

    Parameters
    ----------
    mode : int or array_like of int
        Mode number(s) i ≥ 1.
    x_over_L : array_like
        Position along the beam from the clamped end, x/L in [0, 1].

    Returns
    -------
    numpy.ndarray
        y_i(x/L) [-], broadcast over ``mode`` and ``x_over_L``.

    References
    ----------
    Manwell et al. (2009), Eq. (4.29); Thomson and Dahleh (1997), Chapter 9.
    """
    m = np.asarray(mode)
    if m.dtype.kind not in "iu" or np.any(m < 1):
        raise ValueError(f"mode must be integer(s) >= 1, got {mode!r}")
    xi = check_range("x_over_L", x_over_L, 0.0, 1.0)
    b = cantilever_beta_l(int(m.max()))[m - 1]
    b, xi = np.broadcast_arrays(b, xi)
    return scalar_or_array(_cantilever_mode_shape(b, xi))


def _beam_frequency_parameter(w, ei, rho, L):
    """Kernel of (4.30), unchecked (see :func:`beam_frequency_parameter`)."""
    result = (rho * w**2 * L**4 / ei) ** 0.25
    return result


@implements("4.30", "Frequency parameter of a uniform beam from its natural frequency",
            r"(\beta L)_i^4 = \frac{\tilde\rho\,\omega_i^2 L^4}{EI}",
            kernel=_beam_frequency_parameter)
def beam_frequency_parameter(omega, EI, mass_per_length, length):
    r"""Dimensionless frequency parameter βL of a uniform beam, Eq. (4.30) (corrected).

    (The extraction of the book prints ρ̃ω²/(EIL⁴), which is not dimensionless; see the
    errata.)

    Parameters
    ----------
    omega : array_like
        Circular frequency ω [rad/s], ≥ 0.
    EI : array_like
        Bending stiffness E I [N m²], > 0.
    mass_per_length : array_like
        Mass per unit length ρ̃ [kg/m], > 0.
    length : array_like
        Beam length L [m], > 0.

    Returns
    -------
    numpy.ndarray or float
        βL [-].
    """
    w = check_range("omega", omega, 0.0)
    ei = check_positive("EI", EI)
    rho = check_positive("mass_per_length", mass_per_length)
    L = check_positive("length", length)
    return scalar_or_array(_beam_frequency_parameter(w, ei, rho, L))


@implements("4.31", "Natural frequencies of the uniform cantilever",
            r"\omega_i = \frac{(\beta L)_i^2}{L^2}\sqrt{\frac{EI}{\tilde\rho}}")
def cantilever_frequencies(EI, mass_per_length, length, n_modes=3):
    r"""First ``n_modes`` natural frequencies of a uniform cantilever, Eq. (4.31), in rad/s.

    with (βL)_i the roots of (4.32) from :func:`cantilever_beta_l`.

    Parameters
    ----------
    EI : array_like
        Bending stiffness E I [N m²], > 0.
    mass_per_length : array_like
        Mass per unit length ρ̃ [kg/m], > 0.
    length : array_like
        Beam length L [m], > 0.
    n_modes : int, default 3
        Number of modes, ≥ 1.

    Returns
    -------
    numpy.ndarray
        ω_i [rad/s]; the last axis runs over the modes, the others broadcast over the inputs.
    """
    ei = check_positive("EI", EI)
    rho = check_positive("mass_per_length", mass_per_length)
    L = check_positive("length", length)
    bl = cantilever_beta_l(n_modes)
    scale = np.sqrt(ei / rho) / L**2
    return bl**2 * scale[..., None]
