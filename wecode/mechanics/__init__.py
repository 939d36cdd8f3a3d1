"""Selected topics from basic mechanics: Section 4.3.1 of the book, Eqs. (4.1)-(4.14)."""
# Plain imports: the names of the topic's modules are the topic's API, wecode.mechanics.<name>
# (issue 20).  A name added to a module's __all__ is added here too (tests/test_api_reference.py).
from .cantilever_bending import (uniform_load_bending_moment, max_bending_moment_uniform_load,
                                 max_bending_stress)
from .rotation import (angular_momentum, net_moment_from_momentum, angular_acceleration,
                       rotational_kinetic_energy, rotational_power)
from .gears import (gear_output_torque, gear_output_speed, refer_to_shaft,
                    geared_system_natural_frequency)
from .gyroscope import (gyroscopic_moment, precession_rate, gyroscopic_moment_vector)

#: The book's sections this topic implements: (first, last equation, section, title).
SECTIONS = (
    ("4.1", "4.3", "4.3.1.2", "Bending of cantilevered beams"),
    ("4.4", "4.9", "4.3.1.3", "Rigid body planar rotation"),
    ("4.10", "4.11", "4.3.1.4", "Gears and gear ratios"),
    ("4.12", "4.14", "4.3.1.5", "Gyroscopic motion"),
)
#: Its modules of wecode.derivations.
DERIVATIONS = ("mechanics",)

__all__ = ["uniform_load_bending_moment", "max_bending_moment_uniform_load", "max_bending_stress",
           "angular_momentum", "net_moment_from_momentum", "angular_acceleration",
           "rotational_kinetic_energy", "rotational_power", "gear_output_torque",
           "gear_output_speed", "refer_to_shaft", "geared_system_natural_frequency",
           "gyroscopic_moment", "precession_rate", "gyroscopic_moment_vector"]
