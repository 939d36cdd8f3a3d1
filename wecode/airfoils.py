"""Airfoils shared by every rotor model: the interface, a table airfoil and the linear fit.

Every rotor model of wecode (the HAWT blade element momentum code, the simplified method and the
VAWT stream tube models) takes **any** object with two methods, ``cl(alpha_deg)`` and
``cd(alpha_deg)``, that map a numpy array of angles of attack in degrees to lift and drag
coefficients of the same shape: :class:`AirfoilLike` states that interface and
:func:`check_airfoil` checks it.  Two implementations live here:

* :class:`Airfoil`, a table of measured or modelled C_l and C_d against the angle of attack,
  linearly interpolated (the way BEM codes such as AeroDyn and CCBlade use their tables when no
  smoothing is asked for);
* :class:`LinearAirfoil`, the linear lift and quadratic drag fit of the simplified method,
  Eqs. (3.137)-(3.138), with its lift slope per degree (``cl_alpha_per_deg``) and per radian
  (``cl_alpha_per_rad``).

Angles of attack are in **degrees** in this module (every such name ends in ``_deg``).

References
----------
Manwell, J. F., McGowan, J. G., Rogers, A. L. (2009) *Wind Energy Explained*, 2nd ed., Wiley,
Sections 3.10.1 (step 5) and 3.11.
"""
from __future__ import annotations

import dataclasses
from typing import Protocol, runtime_checkable

import numpy as np

from ._registry import implements
from ._validation import as_float_array, check_same_length, scalar_or_array

__all__ = ["AirfoilLike", "check_airfoil", "Airfoil", "LinearAirfoil", "DesignPoint",
           "check_polar", "linear_lift_coefficient", "quadratic_drag_coefficient"]


@runtime_checkable
class AirfoilLike(Protocol):
    """Anything with ``cl(alpha_deg)`` and ``cd(alpha_deg)``: what every rotor model accepts.

    Both methods take a numpy array of angles of attack [deg] (any shape) and return the lift
    and drag coefficients [-] with the same shape.  :class:`Airfoil`, :class:`LinearAirfoil` and
    :class:`wecode.vawt.SymmetricLinearAirfoil` are such objects; so is any user class with the
    two methods.
    """

    def cl(self, alpha_deg): ...

    def cd(self, alpha_deg): ...


def check_airfoil(airfoil, name="airfoil"):
    """Return ``airfoil`` if it has callable ``cl(alpha_deg)`` and ``cd(alpha_deg)``.

    Raises
    ------
    TypeError
        Naming ``name`` and the missing method.
    """
    for method in ("cl", "cd"):
        if not callable(getattr(airfoil, method, None)):
            raise TypeError(f"{name} must have a method {method}(alpha_deg) taking angles of "
                            f"attack in degrees; got {type(airfoil).__name__} without it")
    return airfoil


@dataclasses.dataclass(frozen=True)
class DesignPoint:
    """Design aerodynamic condition of an airfoil: where C_d/C_l is least (step 5 of 3.10.1)."""

    alpha_deg: float   #: design angle of attack α_design [deg]
    cl: float          #: design lift coefficient C_l,design [-]
    cd: float          #: drag coefficient there [-]

    @property
    def lift_to_drag(self) -> float:
        """C_l/C_d at the design point [-]."""
        return self.cl / self.cd


def check_polar(alpha_deg, cl, cd):
    """Check an airfoil table: finite values, equal lengths, α strictly increasing.

    Returns
    -------
    alpha_deg, cl, cd : numpy.ndarray
        The columns as flat float arrays.

    Raises
    ------
    ValueError
        Naming the column: NaN or infinite values, different lengths, fewer than two angles
        or angles that are not strictly increasing.
    """
    alpha = as_float_array("alpha_deg", alpha_deg).ravel()
    cl = as_float_array("cl", cl).ravel()
    cd = as_float_array("cd", cd).ravel()
    check_same_length(alpha_deg=alpha, cl=cl, cd=cd)
    if alpha.size < 2 or np.any(np.diff(alpha) <= 0):
        raise ValueError("alpha_deg must be strictly increasing (at least two angles)")
    return alpha, cl, cd


class Airfoil:
    """Tabulated two-dimensional airfoil data, linearly interpolated in α.

    Parameters
    ----------
    alpha_deg : array_like
        Angles of attack [deg], strictly increasing, at least two.
    cl, cd : array_like
        Lift and drag coefficients [-] at ``alpha_deg``; finite, ``cd`` ≥ 0.
    name : str, optional
        Label for plots and reports.

    Notes
    -----
    Outside the table the end values are held (``numpy.interp``).  Tables that cover
    −180° to 180° (such as :func:`wecode.hawt.s809_airfoil`) are needed when a rotor is analysed down to
    λ → 0, where the angle of attack approaches 90°.
    """

    def __init__(self, alpha_deg, cl, cd, name: str = ""):
        alpha, cl, cd = check_polar(alpha_deg, cl, cd)
        if np.any(cd < 0):
            raise ValueError(f"cd must be >= 0, got {cd[cd < 0][0]:g} at alpha_deg = "
                             f"{alpha[cd < 0][0]:g}")
        self.alpha_deg = alpha
        self._cl = cl
        self._cd = cd
        self.name = name

    def __repr__(self) -> str:
        return (f"Airfoil({self.name!r}, {self.alpha_deg.size} points, "
                f"{self.alpha_deg[0]:g} to {self.alpha_deg[-1]:g} deg)")

    def cl(self, alpha_deg):
        """Lift coefficient [-] at ``alpha_deg`` [deg] (array in, array out)."""
        return np.interp(alpha_deg, self.alpha_deg, self._cl)

    def cd(self, alpha_deg):
        """Drag coefficient [-] at ``alpha_deg`` [deg] (array in, array out)."""
        return np.interp(alpha_deg, self.alpha_deg, self._cd)

    def design_point(self, alpha_range_deg=(-5.0, 20.0)) -> DesignPoint:
        """Angle of attack of least C_d/C_l (greatest C_l/C_d) with C_l > 0.

        The ratio of two linear interpolants is monotonic on each interval of the table, so
        the extremum lies on a table point; only points inside ``alpha_range_deg`` are
        considered (default −5° to 20°, to exclude the reversed-flow part of 360° tables).
        """
        lo, hi = alpha_range_deg
        ok = (self._cl > 0) & (self._cd > 0) & (self.alpha_deg >= lo) & (self.alpha_deg <= hi)
        if not np.any(ok):
            raise ValueError("no table point with cl > 0 and cd > 0 in alpha_range_deg")
        idx = np.flatnonzero(ok)
        best = idx[np.argmax(self._cl[idx] / self._cd[idx])]
        return DesignPoint(float(self.alpha_deg[best]), float(self._cl[best]),
                           float(self._cd[best]))

    def max_lift_to_drag(self, alpha_range_deg=(-5.0, 20.0)) -> float:
        """Greatest C_l/C_d [-] of the table (see :meth:`design_point`)."""
        return self.design_point(alpha_range_deg).lift_to_drag


def _check_drag_nonnegative(cd0, cd_alpha1, cd_alpha2):
    """``ValueError`` unless C_d = C_d,0 + C_d,α1 α + C_d,α2 α² ≥ 0 for every α (as ``Airfoil``
    refuses a negative C_d): C_d,0 ≥ 0, and with C_d,α2 > 0 the minimum C_d,0 − C_d,α1²/4C_d,α2
    ≥ 0; with C_d,α2 = 0 the line must be flat (C_d,α1 = 0), or it turns negative at some α."""
    if cd0 < 0:
        raise ValueError(f"cd0 must be >= 0 (drag at alpha = 0), got {cd0:g}")
    if cd_alpha2 == 0.0:
        if cd_alpha1 != 0.0:
            raise ValueError("cd_alpha1 must be 0 when cd_alpha2 = 0: a linear drag "
                             f"{cd0:g} + {cd_alpha1:g} alpha is negative at "
                             f"alpha = {-cd0 / cd_alpha1:g} deg and beyond")
        return
    least = cd0 - cd_alpha1**2 / (4.0 * cd_alpha2)
    if least < 0:
        raise ValueError(f"cd_alpha1 must be in [{-2 * np.sqrt(cd0 * cd_alpha2):g}, "
                         f"{2 * np.sqrt(cd0 * cd_alpha2):g}] (|cd_alpha1| <= 2 sqrt(cd0 "
                         f"cd_alpha2)) so that the drag is >= 0 at every angle; got "
                         f"{cd_alpha1:g}, least drag {least:g} at alpha = "
                         f"{-cd_alpha1 / (2 * cd_alpha2):g} deg")


def _linear_lift(alpha_deg, cl0, cl_alpha_per_deg):
    # kernel of (3.137)
    return cl0 + cl_alpha_per_deg * alpha_deg


@implements("3.137", "Linear lift curve of the simplified method",
            r"C_l = C_{l,0} + C_{l,\alpha}\,\alpha", kernel=_linear_lift)
def linear_lift_coefficient(alpha_deg, cl0, cl_alpha_per_deg):
    r"""Linear lift coefficient, Eq. (3.137): :math:`C_l = C_{l,0} + C_{l,\alpha}\alpha`.

    Parameters
    ----------
    alpha_deg : array_like
        Angle of attack α [deg].
    cl0 : float
        Lift coefficient at α = 0 [-].
    cl_alpha_per_deg : float
        Lift curve slope [1/deg] (the book's coefficients are per degree).

    Returns
    -------
    numpy.ndarray or float
        C_l [-].
    """
    alpha = as_float_array("alpha_deg", alpha_deg)
    return scalar_or_array(_linear_lift(alpha, cl0, cl_alpha_per_deg))


@implements("3.138", "Quadratic drag curve of the simplified method",
            r"C_d = C_{d,0} + C_{d,\alpha 1}\,\alpha + C_{d,\alpha 2}\,\alpha^2")
def quadratic_drag_coefficient(alpha_deg, cd0, cd_alpha1, cd_alpha2):
    r"""Quadratic drag coefficient, Eq. (3.138).

    Parameters
    ----------
    alpha_deg : array_like
        Angle of attack α [deg].
    cd0 : float
        Drag coefficient at α = 0 [-].
    cd_alpha1 : float
        Linear coefficient [1/deg].
    cd_alpha2 : float
        Quadratic coefficient [1/deg²].

    Returns
    -------
    numpy.ndarray or float
        C_d [-].
    """
    alpha = as_float_array("alpha_deg", alpha_deg)
    result = cd0 + cd_alpha1 * alpha + cd_alpha2 * alpha**2
    return scalar_or_array(result)


class LinearAirfoil:
    """Linear lift, quadratic drag airfoil model of the simplified method, (3.137)-(3.138).

    Parameters
    ----------
    cl0 : float
        C_l at α = 0 [-].
    cl_alpha_per_deg : float
        Lift curve slope [1/deg], > 0.
    cd0 : float
        C_d at α = 0 [-].
    cd_alpha1 : float
        Linear drag coefficient [1/deg].
    cd_alpha2 : float
        Quadratic drag coefficient [1/deg²], ≥ 0.
    name : str, optional
        Label.

    Notes
    -----
    The coefficients are per degree, as the book gives them (for the NACA 4415 of the UMass
    WF-1: C_l = 0.368 + 0.0942 α).  The small-angle algebra of Section 3.11 works in radians;
    :attr:`cl_alpha_per_rad` gives the slope per radian.  The model has no stall: it is
    meant for unstalled elements.
    """

    def __init__(self, cl0, cl_alpha_per_deg, cd0, cd_alpha1=0.0, cd_alpha2=0.0,
                 name: str = ""):
        vals = {k: float(as_float_array(k, v)) for k, v in
                dict(cl0=cl0, cl_alpha_per_deg=cl_alpha_per_deg, cd0=cd0, cd_alpha1=cd_alpha1,
                     cd_alpha2=cd_alpha2).items()}
        if vals["cl_alpha_per_deg"] <= 0:
            raise ValueError(f"cl_alpha_per_deg must be > 0, got {vals['cl_alpha_per_deg']:g}")
        if vals["cd_alpha2"] < 0:
            raise ValueError(f"cd_alpha2 must be >= 0, got {vals['cd_alpha2']:g}")
        _check_drag_nonnegative(vals["cd0"], vals["cd_alpha1"], vals["cd_alpha2"])
        self.cl0 = vals["cl0"]
        self.cl_alpha_per_deg = vals["cl_alpha_per_deg"]
        self.cd0 = vals["cd0"]
        self.cd_alpha1 = vals["cd_alpha1"]
        self.cd_alpha2 = vals["cd_alpha2"]
        self.name = name

    def __repr__(self) -> str:
        return (f"LinearAirfoil(cl0={self.cl0:g}, cl_alpha_per_deg={self.cl_alpha_per_deg:g}, "
                f"cd0={self.cd0:g}, cd_alpha1={self.cd_alpha1:g}, cd_alpha2={self.cd_alpha2:g})")

    @property
    def cl_alpha_per_rad(self) -> float:
        """Lift curve slope [1/rad]."""
        return self.cl_alpha_per_deg * 180.0 / np.pi

    @property
    def zero_lift_alpha_deg(self) -> float:
        """Angle of zero lift [deg]."""
        return -self.cl0 / self.cl_alpha_per_deg

    def cl(self, alpha_deg):
        """Lift coefficient [-], Eq. (3.137), α in degrees."""
        return np.asarray(linear_lift_coefficient(alpha_deg, self.cl0, self.cl_alpha_per_deg))

    def cd(self, alpha_deg):
        """Drag coefficient [-], Eq. (3.138), α in degrees."""
        return np.asarray(quadratic_drag_coefficient(alpha_deg, self.cd0, self.cd_alpha1,
                                                     self.cd_alpha2))

    def design_point(self, alpha_range_deg=(-5.0, 20.0)) -> DesignPoint:
        """Angle of attack of greatest C_l/C_d, in closed form.

        d(C_l/C_d)/dα = 0 gives :math:`-C_{l,\\alpha}C_{d,\\alpha2}\\alpha^2 - 2C_{l,0}C_{d,\\alpha2}
        \\alpha + (C_{l,\\alpha}C_{d,0} - C_{l,0}C_{d,\\alpha1}) = 0`; the root with C_l > 0 is
        taken (clipped to ``alpha_range_deg``).  With no quadratic drag the ratio grows without
        bound and the upper end of the range is returned.
        """
        lo, hi = alpha_range_deg
        A = -self.cl_alpha_per_deg * self.cd_alpha2
        Bq = -2.0 * self.cl0 * self.cd_alpha2
        C = self.cl_alpha_per_deg * self.cd0 - self.cl0 * self.cd_alpha1
        if A == 0.0:
            alpha = hi
        else:
            disc = Bq * Bq - 4.0 * A * C
            roots = (-Bq + np.array([1.0, -1.0]) * np.sqrt(max(disc, 0.0))) / (2.0 * A)
            good = roots[self.cl(roots) > 0]
            alpha = float(good.max()) if good.size else hi
        alpha = float(np.clip(alpha, lo, hi))
        return DesignPoint(alpha, float(self.cl(alpha)), float(self.cd(alpha)))

    def max_lift_to_drag(self, alpha_range_deg=(-5.0, 20.0)) -> float:
        """Greatest C_l/C_d [-] (see :meth:`design_point`)."""
        return self.design_point(alpha_range_deg).lift_to_drag
