"""Dimensional shaft torque and power of a :class:`wecode.hawt.Rotor` (deprecated module functions).

The rotor's dimensional outputs are :meth:`wecode.hawt.Rotor.operating_point` (wind speed, rotor
speed and pitch in; tip speed ratio, torque, power, thrust, C_P, C_T and convergence out, as
a ``wecode.hawt.OperatingPoint`` with ``to_frame()``), with the thin shortcuts
``rotor.torque(...)``, ``rotor.power(...)`` and ``rotor.operating_points(...)``:

.. math::

    \\lambda = \\frac{\\Omega R}{U}, \\qquad P = C_P(\\lambda)\\,\\tfrac12 \\rho \\pi R^2 U^3,
    \\qquad Q = \\frac{P}{\\Omega}.

The functions of this module, ``rotor_operating_points(rotor, ...)``,
``rotor_torque(rotor, ...)`` and ``rotor_power(rotor, ...)``, are kept for one release as
deprecated wrappers of those methods (the names ``rotor_torque``/``rotor_power`` belong to the
loads topic's coefficient conversions).
"""
from __future__ import annotations

import warnings

from .._deprecation import renamed_keyword
from ..constants import AIR_DENSITY

__all__: list[str] = []


def _warn(old, new):
    warnings.warn(f"wecode.hawt.{old}(rotor, ...) is deprecated; use rotor.{new}(...)",
                  DeprecationWarning, stacklevel=3)


@renamed_keyword("rho", "air_density")
def rotor_operating_points(rotor, wind_speed, rotor_speed_rpm, pitch_deg=0.0,
                           air_density=AIR_DENSITY, **options):
    """Deprecated: ``rotor.operating_point(...).to_frame()`` (same arguments)."""
    _warn("rotor_operating_points", "operating_point(...).to_frame")
    return rotor.operating_point(wind_speed, rotor_speed_rpm, pitch_deg, air_density,
                                 **_options(options)).to_frame()


@renamed_keyword("rho", "air_density")
def rotor_torque(rotor, wind_speed, rotor_speed_rpm, pitch_deg=0.0, air_density=AIR_DENSITY,
                 **options):
    """Deprecated: ``rotor.operating_point(...).torque`` [N·m] (same arguments)."""
    _warn("rotor_torque", "torque")
    return rotor.operating_point(wind_speed, rotor_speed_rpm, pitch_deg, air_density,
                                 **_options(options)).torque


@renamed_keyword("rho", "air_density")
def rotor_power(rotor, wind_speed, rotor_speed_rpm, pitch_deg=0.0, air_density=AIR_DENSITY,
                **options):
    """Deprecated: ``rotor.operating_point(...).power`` [W] (same arguments)."""
    _warn("rotor_power", "power")
    return rotor.operating_point(wind_speed, rotor_speed_rpm, pitch_deg, air_density,
                                 **_options(options)).power


def _options(options):
    """The previous release's ``high_induction=None`` meant the solver's default."""
    if options.get("high_induction", "") is None:
        options = {k: v for k, v in options.items() if k != "high_induction"}
    return options
