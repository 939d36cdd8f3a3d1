"""The linearized hinge-spring blade rotor model: Section 4.4.2 of the book, Eqs. (4.48)-(4.76)."""
# Plain imports: the names of the topic's modules are the topic's API, wecode.hinge_spring.<name>
# (issue 20).  A name added to a module's __all__ is added here too (tests/test_api_reference.py).
from .flapping import (GRAVITY, nonrotating_flap_frequency, flap_inertia,
                       uniform_blade_flap_inertia, uniform_blade_elements, centrifugal_flap_moment,
                       rotating_flap_frequency, rotational_stiffening_ratio,
                       hinge_offset_from_ratio, hinge_offset, flap_spring_constant, offset_term,
                       gravity_term, flap_acceleration, flap_acceleration_nonlinear,
                       centrifugal_force, centrifugal_moment, gravity_force, gravity_moment,
                       spring_moment, inertial_moment, flap_moment_sum, first_mass_moment,
                       yaw_gyroscopic_moment, HingeSpringConstants, hinge_spring_constants,
                       FlapResponse, simulate_flapping)
from .rotating_beam import (rotating_cantilever_flap_frequencies)

#: The book's sections this topic implements: (first, last equation, section, title).
SECTIONS = (
    ("4.48", "4.61", "4.4.2.4", "Development of flapping blade model"),
    ("4.62", "4.75", "4.4.2.5", "Derivation of flapping equation of motion (free)"),
    ("4.76", "4.76", "4.4.2.6", "Equations of motion (forced)"),
)
#: Its modules of wecode.derivations.
DERIVATIONS = ("hinge_spring",)

__all__ = ["GRAVITY", "nonrotating_flap_frequency", "flap_inertia", "uniform_blade_flap_inertia",
           "uniform_blade_elements", "centrifugal_flap_moment", "rotating_flap_frequency",
           "rotational_stiffening_ratio", "hinge_offset_from_ratio", "hinge_offset",
           "flap_spring_constant", "offset_term", "gravity_term", "flap_acceleration",
           "flap_acceleration_nonlinear", "centrifugal_force", "centrifugal_moment",
           "gravity_force", "gravity_moment", "spring_moment", "inertial_moment",
           "flap_moment_sum", "first_mass_moment", "yaw_gyroscopic_moment", "HingeSpringConstants",
           "hinge_spring_constants", "FlapResponse", "simulate_flapping",
           "rotating_cantilever_flap_frequencies"]
