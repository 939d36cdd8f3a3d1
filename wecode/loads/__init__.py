"""Loads in an ideal rotor: Section 4.4.1 of the book, Eqs. (4.39)-(4.47)."""
# Plain imports: the names of the topic's modules are the topic's API, wecode.loads.<name>
# (issue 20).  A name added to a module's __all__ is added here too (tests/test_api_reference.py).
from .ideal_rotor import (IDEAL_THRUST_COEFFICIENT, IDEAL_POWER_COEFFICIENT, AIR_DENSITY,
                          rotor_thrust, root_flap_moment, root_flap_moment_integral,
                          root_flap_stress, root_flap_shear, ideal_rotor_torque,
                          torque_coefficient, torque_from_coefficient, root_edgewise_moment,
                          ideal_tangential_force_per_length, root_edgewise_shear,
                          ideal_rotor_loads)

#: The book's sections this topic implements: (first, last equation, section, title).
SECTIONS = (
    ("4.39", "4.39", "4.4.1.1", "Thrust"),
    ("4.40", "4.47", "4.4.1.2", "Bending moments and stresses"),
)
#: Its modules of wecode.derivations.
DERIVATIONS = ("loads",)

__all__ = ["IDEAL_THRUST_COEFFICIENT", "IDEAL_POWER_COEFFICIENT", "AIR_DENSITY", "rotor_thrust",
           "root_flap_moment", "root_flap_moment_integral", "root_flap_stress", "root_flap_shear",
           "ideal_rotor_torque", "torque_coefficient", "torque_from_coefficient",
           "root_edgewise_moment", "ideal_tangential_force_per_length", "root_edgewise_shear",
           "ideal_rotor_loads"]
