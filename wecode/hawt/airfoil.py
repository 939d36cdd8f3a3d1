"""Airfoils of the HAWT sections: the shared airfoil classes and the NACA 4415 fit of Section 3.11.

The airfoil interface and classes (:class:`~wecode.airfoils.Airfoil`,
:class:`~wecode.airfoils.LinearAirfoil`, Eqs. (3.137)-(3.138)) live in :mod:`wecode.airfoils`,
shared with the VAWT models; they are re-exported here.  The S809 table of the NREL Phase VI
rotor is :func:`wecode.hawt.s809_airfoil` (in :mod:`wecode.hawt.phase_vi`).

References
----------
Manwell, J. F., McGowan, J. G., Rogers, A. L. (2009) *Wind Energy Explained*, 2nd ed., Wiley,
Section 3.11.
"""
from __future__ import annotations

from ..airfoils import (Airfoil, AirfoilLike, DesignPoint, LinearAirfoil,  # noqa: F401
                        check_airfoil, check_polar, linear_lift_coefficient,
                        quadratic_drag_coefficient)

__all__ = ["Airfoil", "LinearAirfoil", "DesignPoint", "check_polar", "linear_lift_coefficient",
           "quadratic_drag_coefficient", "naca4415_wf1_airfoil"]


def naca4415_wf1_airfoil() -> LinearAirfoil:
    """The NACA 4415 fit used for the UMass WF-1 in Section 3.11 of the book.

    C_l = 0.368 + 0.0942 α, C_d = 0.00994 + 0.000259 α + 0.0001055 α² (α in degrees).
    """
    return LinearAirfoil(0.368, 0.0942, 0.00994, 0.000259, 0.0001055,
                         name="NACA 4415 fit (UMass WF-1, Manwell et al. Sec. 3.11)")
