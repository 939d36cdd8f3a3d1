"""Aerodynamics of horizontal axis wind turbine rotors: Sections 3.10-3.13 of the book.

Section 3.13 (NREL Phase VI comparison): Viterna-Corrigan extrapolation, the packaged rotor and
measurements; the rotor's dimensional outputs are ``Rotor.operating_point``.
"""
from .._lazy import export
from . import drag_and_blade_number as _dbn, airfoil as _airfoil, design as _design
from . import bem as _bem, simplified as _simplified
from . import viterna as _viterna, phase_vi as _phase_vi, shaft_torque as _shaft_torque

#: The book's sections this topic implements: (first, last equation, section, title).
SECTIONS = (
    ("3.110", "3.116", "3.10.1.2", "Define the blade shape"),
    ("3.117", "3.136", "3.10.1.3", "Calculate rotor performance and modify blade design"),
    ("3.137", "3.144", "3.11", "Simplified HAWT rotor performance calculation procedure"),
    ("3.145", "3.145", "3.12", "Effect of drag and blade number on optimum performance"),
)
#: Its modules of wecode.derivations.
DERIVATIONS = ("betz", "simplified_method")
#: Its public names are also wecode's.
EXPORT = True

__all__ = export(globals(), [_dbn, _airfoil, _design, _bem, _simplified, _viterna, _phase_vi,
                             _shaft_torque])

# Deprecated for one release, reachable as wecode.hawt.<name> only (wecode.rotor_torque is the
# loads topic's deprecated alias): see CHANGELOG.md.
from .shaft_torque import rotor_operating_points, rotor_torque, rotor_power  # noqa: E402,F401
