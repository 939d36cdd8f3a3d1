"""Airfoils for the vertical axis rotor models: the duck-typed interface and a symmetric linear fit.

The stream tube solvers accept **any** object with two methods ``cl(alpha_deg)`` and
``cd(alpha_deg)`` that take a numpy array of angles of attack in degrees and return arrays of the
same shape: the table airfoil ``wecode.Airfoil`` and ``wecode.LinearAirfoil`` of :mod:`wecode.airfoils`,
or the class below.  The closed forms (3.165)-(3.174) need a symmetric airfoil with a linear lift
curve and constant drag; :class:`SymmetricLinearAirfoil` is that airfoil (a
``wecode.LinearAirfoil`` with C_l,0 = 0, given its slope per radian, optionally with stall), and
:func:`linearize_airfoil` extracts the slope and the drag of any symmetric airfoil near α = 0,
or reads them from a ``wecode.LinearAirfoil`` (and refuses one that is not symmetric).

References
----------
Manwell, J. F., McGowan, J. G., Rogers, A. L. (2009) *Wind Energy Explained*, 2nd ed., Wiley,
Eqs. (3.165) and (3.171).
"""
from __future__ import annotations

import warnings

import numpy as np

from .._registry import implements
from .._validation import (as_float_array, check_nonnegative, check_positive, check_range,
                           scalar_or_array)
from ..airfoils import LinearAirfoil, check_airfoil
from ._kernels import constant_drag as _constant_drag, symmetric_lift as _symmetric_lift

__all__ = ["SymmetricLinearAirfoil", "symmetric_lift_coefficient",
           "constant_drag_coefficient", "linearize_airfoil", "check_airfoil"]


@implements("3.165", "Lift coefficient of a symmetric airfoil below stall (linear lift curve)",
            r"C_l = C_{l,\alpha}\,\alpha", kernel=_symmetric_lift)
def symmetric_lift_coefficient(alpha, cl_alpha_per_rad):
    r"""Lift coefficient of a symmetric airfoil below stall, Eq. (3.165): :math:`C_l = C_{l,\alpha}\alpha`.

    Parameters
    ----------
    alpha : array_like
        Angle of attack α [rad].
    cl_alpha_per_rad : array_like
        Slope of the lift curve C_l,α [1/rad], > 0 (thin-airfoil theory: 2π).

    Returns
    -------
    numpy.ndarray or float
        C_l [-].
    """
    alpha = as_float_array("alpha", alpha)
    slope = check_positive("cl_alpha_per_rad", cl_alpha_per_rad)
    return scalar_or_array(_symmetric_lift(alpha, slope))


@implements("3.171", "Drag coefficient taken as constant", r"C_d(\alpha) \approx C_{d,0}",
            kernel=_constant_drag)
def constant_drag_coefficient(alpha, cd0):
    r"""Drag coefficient taken as independent of the angle of attack, Eq. (3.171).

    Parameters
    ----------
    alpha : array_like
        Angle of attack [any unit]; only its shape is used.
    cd0 : float
        Constant drag coefficient C_d,0 [-], ≥ 0.

    Returns
    -------
    numpy.ndarray or float
        C_d,0 with the shape of ``alpha``.
    """
    alpha = as_float_array("alpha", alpha)
    cd0 = float(check_nonnegative("cd0", cd0))
    return scalar_or_array(_constant_drag(alpha, cd0))


class SymmetricLinearAirfoil(LinearAirfoil):
    r"""Symmetric airfoil with a linear lift curve and constant drag, optionally with stall.

    Below stall (or everywhere, without ``alpha_stall_deg``)

    .. math:: C_l = C_{l,\alpha}\,\alpha, \qquad C_d = C_{d,0},

    which is the airfoil of the closed forms (3.165) and (3.171).  It is the HAWT code's
    :class:`wecode.LinearAirfoil` with C_l,0 = 0 and no α-dependent drag, given its slope per
    radian; with ``alpha_stall_deg`` it stalls abruptly at :math:`|\alpha| = \alpha_s`: beyond
    it the lift and drag of a flat plate, :math:`C_l = \sin 2\alpha` and
    :math:`C_d = C_{d,0} + 2\sin^2\alpha` (a crude post-stall model, enough to show what
    stall does to a vertical axis rotor; it is not data).

    Parameters
    ----------
    cl_alpha_per_rad : float
        Lift-curve slope C_l,α [1/rad], > 0.
    cd0 : float
        Drag coefficient C_d,0 [-], ≥ 0.
    alpha_stall_deg : float, optional
        Stall angle α_s [deg], in (0, 90); ``None`` for no stall (linear lift at every angle).
        The name of the stall angle across the package (``wecode.hawt.viterna_coefficients``).

    Notes
    -----
    ``cl`` and ``cd`` take angles in degrees (numpy arrays, any shape) as the HAWT airfoils do.
    Angles beyond ±180° are wrapped.  As for every :class:`wecode.LinearAirfoil`,
    ``cl_alpha_per_deg`` is the slope per degree and ``cl_alpha_per_rad`` the slope per radian.
    """

    symmetric = True

    def __init__(self, cl_alpha_per_rad=2 * np.pi, cd0=0.0, alpha_stall_deg=None):
        slope = float(check_positive("cl_alpha_per_rad", cl_alpha_per_rad))
        cd0 = float(check_nonnegative("cd0", cd0))
        stall = alpha_stall_deg
        if stall is not None:
            stall = float(check_range("alpha_stall_deg", stall, 0.0, 90.0,
                                      low_inclusive=False, high_inclusive=False))
        super().__init__(0.0, slope * np.pi / 180.0, cd0, 0.0, 0.0,
                         name="symmetric linear" + ("" if stall is None
                                                    else f", stall at {stall:g} deg"))
        self._slope_per_rad = slope
        self.alpha_stall_deg = stall

    @property
    def cl_alpha_per_rad(self) -> float:
        """Lift curve slope [1/rad], as given."""
        return self._slope_per_rad

    def __repr__(self):
        return (f"SymmetricLinearAirfoil(cl_alpha_per_rad={self._slope_per_rad:g}, "
                f"cd0={self.cd0:g}, alpha_stall_deg={self.alpha_stall_deg!r})")

    @staticmethod
    def _wrap(alpha_deg):
        alpha = np.asarray(alpha_deg, dtype=float)
        if alpha.size and alpha.max() <= 180.0 and alpha.min() >= -180.0:
            return alpha
        return (alpha + 180.0) % 360.0 - 180.0

    def _stalled(self, alpha_deg):
        if self.alpha_stall_deg is None:
            return np.zeros(np.shape(alpha_deg), dtype=bool)
        return np.abs(alpha_deg) > self.alpha_stall_deg

    def cl(self, alpha_deg):
        """Lift coefficient at ``alpha_deg`` [deg]: (3.165) below stall."""
        alpha = self._wrap(alpha_deg)
        # the (3.165) kernel, without the parent's argument checks: this is the solvers'
        # innermost call
        if self.alpha_stall_deg is None:
            return _symmetric_lift(alpha, self.cl_alpha_per_deg)
        rad = alpha * (np.pi / 180.0)
        return np.where(self._stalled(alpha), np.sin(2.0 * rad),
                        _symmetric_lift(rad, self._slope_per_rad))

    def design_point(self, alpha_range_deg=(-5.0, 20.0)):
        """Angle of greatest C_l/C_d: with constant drag, the largest unstalled angle.

        Without stall this is the upper end of ``alpha_range_deg``, as for any
        :class:`wecode.LinearAirfoil` without quadratic drag; with stall it is at most
        ``alpha_stall_deg`` (beyond it the flat-plate drag takes over).
        """
        lo, hi = alpha_range_deg
        if self.alpha_stall_deg is not None:
            hi = min(hi, self.alpha_stall_deg)
        return super().design_point((lo, max(lo, hi)))

    def cd(self, alpha_deg):
        """Drag coefficient at ``alpha_deg`` [deg]: (3.171) below stall."""
        alpha = self._wrap(alpha_deg)
        if self.alpha_stall_deg is None:
            return _constant_drag(alpha, self.cd0)
        rad = alpha * (np.pi / 180.0)
        return np.where(self._stalled(alpha), self.cd0 + 2.0 * np.sin(rad) ** 2, self.cd0)


def linearize_airfoil(airfoil, alpha_max_deg=4.0, tol=1e-3):
    r"""Slope C_l,α and drag C_d,0 of a symmetric airfoil near zero angle of attack.

    The closed forms (3.165)-(3.174) assume a symmetric airfoil with a linear lift curve and
    constant drag.  This fits :math:`C_l = C_{l,\alpha}\alpha` by least squares on
    :math:`|\alpha| \le \alpha_{\max}` and takes C_d,0 as the mean drag there, after checking
    symmetry: :math:`C_l(-\alpha) = -C_l(\alpha)` and :math:`C_d(-\alpha) = C_d(\alpha)`.

    Parameters
    ----------
    airfoil : object with ``cl(alpha_deg)`` and ``cd(alpha_deg)``
    alpha_max_deg : float, default 4
        Half-width of the fitting range [deg], in (0, 15].
    tol : float, default 1e-3
        Largest allowed asymmetry abs(C_l(α) + C_l(−α)) and abs(C_d(α) − C_d(−α)) [-].

    Returns
    -------
    (float, float)
        C_l,α [1/rad] and C_d,0 [-].

    Raises
    ------
    ValueError
        If the airfoil is not symmetric within ``tol`` (e.g. a cambered airfoil such as S809,
        whose C_l(0) ≠ 0), or its lift slope is not positive.

    Warns
    -----
    UserWarning
        For a :class:`wecode.LinearAirfoil` with quadratic drag (C_d,α2 > 0): its C_d,0 is
        used, and the closed forms' constant drag (3.171) is then an approximation.

    Notes
    -----
    A :class:`wecode.LinearAirfoil` (the fit (3.137)-(3.138) of the HAWT code, and
    :class:`SymmetricLinearAirfoil`) is read from its parameters instead of being sampled:
    C_l,α is its ``cl_alpha_per_rad`` and C_d,0 its ``cd0``.  It is symmetric when
    C_l,0 = 0 and C_d,α1 = 0 (within ``tol`` at ``alpha_max_deg``).
    """
    check_airfoil(airfoil)
    amax = float(check_range("alpha_max_deg", alpha_max_deg, 0.0, 15.0, low_inclusive=False))
    if isinstance(airfoil, LinearAirfoil):
        return _linear_fit_parameters(airfoil, amax, tol)
    alpha = np.linspace(0.0, amax, 9)
    cl_p = np.asarray(airfoil.cl(alpha), float)
    cl_m = np.asarray(airfoil.cl(-alpha), float)
    cd_p = np.asarray(airfoil.cd(alpha), float)
    cd_m = np.asarray(airfoil.cd(-alpha), float)
    asym = max(np.max(np.abs(cl_p + cl_m)), np.max(np.abs(cd_p - cd_m)))
    if not np.isfinite(asym) or asym > tol:
        raise ValueError(
            "the closed forms (3.165)-(3.174) require a symmetric airfoil (C_l(-α) = -C_l(α), "
            f"C_d(-α) = C_d(α)); this airfoil is asymmetric by {asym:.3g} within ±{amax:g}° "
            f"(C_l(0) = {float(np.asarray(airfoil.cl(np.zeros(1)))[0]):.3g})")
    rad = np.radians(alpha)
    slope = float(np.sum(rad * cl_p) / np.sum(rad**2))
    if slope <= 0:
        raise ValueError(f"the airfoil's lift slope near α = 0 must be positive, got {slope:.3g}")
    return slope, float(np.mean(0.5 * (cd_p + cd_m)))


def _linear_fit_parameters(airfoil, amax, tol):
    """C_l,α [1/rad] and C_d,0 of a :class:`wecode.LinearAirfoil`, which must be symmetric."""
    asym = max(abs(2.0 * airfoil.cl0), abs(2.0 * airfoil.cd_alpha1 * amax))
    if asym > tol:
        raise ValueError(
            "the closed forms (3.165)-(3.174) require a symmetric airfoil (C_l(-α) = -C_l(α), "
            f"C_d(-α) = C_d(α)); this LinearAirfoil has C_l,0 = {airfoil.cl0:.3g} and "
            f"C_d,α1 = {airfoil.cd_alpha1:.3g}/deg (both must be 0)")
    if airfoil.cd_alpha2 > 0.0:
        warnings.warn(
            f"LinearAirfoil with quadratic drag (C_d,α2 = {airfoil.cd_alpha2:.3g}/deg²): the "
            f"closed forms take constant drag (3.171) and use C_d,0 = {airfoil.cd0:.3g}",
            UserWarning, stacklevel=3)
    return float(airfoil.cl_alpha_per_rad), float(airfoil.cd0)

