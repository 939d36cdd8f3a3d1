"""Dimensional shaft torque and power of a :class:`wecode.Rotor` at given wind and rotor speeds.

The element solution of Section 3.10 is non-dimensional (a tip speed ratio in, a power
coefficient out).  A wind-tunnel test is run at a rotor speed and a wind speed, and reports a
low-speed shaft torque in N·m. ``Rotor.loads`` makes that conversion,

.. math::

    \\lambda = \\frac{\\Omega R}{U}, \\qquad P = C_P(\\lambda)\\,\\tfrac12 \\rho \\pi R^2 U^3,
    \\qquad Q = \\frac{P}{\\Omega},

for arrays of wind speed at once; this module lays its results out per operating point
(:func:`rotor_operating_points`, with the convergence of every point) and attaches
:func:`rotor_torque` and :func:`rotor_power` to :class:`wecode.Rotor` as the methods
``rotor.torque(...)`` and ``rotor.power(...)``.
"""
from __future__ import annotations

import numpy as np
import pandas as pd

from .._validation import check_positive

__all__ = ["rotor_operating_points", "rotor_torque", "rotor_power"]


def rotor_operating_points(rotor, wind_speed, rotor_speed_rpm, pitch_deg=0.0,
                           air_density=1.225, *, method=2, tip_loss=True,
                           induction_drag=False, high_induction=None) -> pd.DataFrame:
    r"""Solve the rotor at wind speeds and rotor speeds; torque, power and convergence.

    Parameters
    ----------
    rotor : wecode.Rotor
        The rotor (radius R [m]).
    wind_speed : array_like
        Free-stream wind speed U [m/s], > 0.
    rotor_speed_rpm : array_like
        Rotor speed [rpm], > 0, broadcast against ``wind_speed``.
    pitch_deg : float, default 0
        Blade pitch added to every element's twist [deg].
    air_density : array_like, default 1.225
        ρ [kg/m³], > 0.
    method : int, default 2
        Passed to ``rotor.solve`` (2: the robust Method 2 solver; see ``wecode.Rotor.solve``).
    tip_loss : bool, default True
        Prandtl tip loss on or off.
    induction_drag : bool, default False
        Drag in the induction equations (as ``wecode.Rotor.solve``; the book and FAST's
        AeroDyn 15 Phase VI model leave it out).
    high_induction : {"book", "buhl"}, optional
        High-induction relation, as ``wecode.Rotor.solve`` (default: that method's default).

    Returns
    -------
    pandas.DataFrame
        One row per operating point: ``wind_speed_ms``, ``rotor_speed_rpm``, ``tsr``, ``cp``
        (from the blade element torque), ``cp_3_134`` (the solver's sum (3.134)),
        ``power_W``, ``torque_Nm``, ``converged`` (every element converged) and
        ``unconverged_elements`` (how many did not).

    Notes
    -----
    The torque is the blade element torque summed over the elements,
    :math:`Q = B\sum_i \tfrac12\rho W_i^2 c_i (C_l\sin\phi - C_d\cos\phi)_i\, r_i\,\Delta r_i`,
    which the solver reports as ``cp_torque``; without drag in the induction and outside the
    high-induction state it equals the book's sum (3.134).

    Raises
    ------
    ValueError
        A wind speed, rotor speed or density that is not positive (named).
    """
    u = check_positive("wind_speed", wind_speed)
    rpm = check_positive("rotor_speed_rpm", rotor_speed_rpm)
    rho = check_positive("air_density", air_density)
    u, rpm, rho = np.broadcast_arrays(u, rpm, rho)
    options = {} if high_induction is None else {"high_induction": high_induction}
    loads = rotor.loads(u.ravel(), rpm.ravel(), pitch_deg, rho.ravel(), method=method,
                        tip_loss=tip_loss, induction_drag=induction_drag, **options)
    sol = loads["solution"]
    conv = np.asarray(sol.converged, dtype=bool).reshape(u.size, -1)
    frame = pd.DataFrame({"wind_speed_ms": u.ravel(), "rotor_speed_rpm": rpm.ravel(),
                          "tsr": loads["tsr"], "cp": loads["cp"],
                          "cp_3_134": np.asarray(sol.cp, dtype=float).reshape(u.size),
                          "power_W": loads["power"], "torque_Nm": loads["torque"],
                          "converged": conv.all(axis=1),
                          "unconverged_elements": (~conv).sum(axis=1)})
    frame.attrs["shape"] = u.shape
    return frame


def _column(frame, name):
    out = frame[name].to_numpy().reshape(frame.attrs["shape"])
    return out if out.ndim else float(out)


def rotor_torque(rotor, wind_speed, rotor_speed_rpm, pitch_deg=0.0, air_density=1.225, *,
                 method=2, tip_loss=True, induction_drag=False, high_induction=None):
    """Low-speed shaft (aerodynamic) torque Q = P/Ω [N·m] at wind speeds U and rotor speeds.

    Same arguments as :func:`rotor_operating_points`; returns an array shaped like the
    broadcast inputs (a float for scalar inputs).  Elements that did not converge are flagged
    in ``rotor_operating_points(...)["converged"]``.
    """
    return _column(rotor_operating_points(rotor, wind_speed, rotor_speed_rpm, pitch_deg,
                                          air_density, method=method, tip_loss=tip_loss,
                                          induction_drag=induction_drag,
                                          high_induction=high_induction), "torque_Nm")


def rotor_power(rotor, wind_speed, rotor_speed_rpm, pitch_deg=0.0, air_density=1.225, *,
                method=2, tip_loss=True, induction_drag=False, high_induction=None):
    """Rotor (aerodynamic) power P = C_P ½ρπR²U³ [W]; same arguments as :func:`rotor_torque`."""
    return _column(rotor_operating_points(rotor, wind_speed, rotor_speed_rpm, pitch_deg,
                                          air_density, method=method, tip_loss=tip_loss,
                                          induction_drag=induction_drag,
                                          high_induction=high_induction), "power_W")


def _attach() -> None:
    """Give :class:`wecode.Rotor` the methods ``torque``, ``power`` and ``operating_points``."""
    from .bem import Rotor
    Rotor.torque = rotor_torque
    Rotor.power = rotor_power
    Rotor.operating_points = rotor_operating_points


_attach()
