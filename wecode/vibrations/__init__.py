"""Vibrations of single degree of freedom systems: Section 4.3.2.1 of the book, Eqs. (4.15)-(4.28)."""
# Plain imports: the names of the topic's modules are the topic's API, wecode.vibrations.<name>
# (issue 20).  A name added to a module's __all__ is added here too (tests/test_api_reference.py).
from .free import (undamped_natural_frequency, spring_mass_acceleration, undamped_free_response,
                   harmonic_motion, free_vibration_amplitude, free_vibration_phase,
                   critical_damping, damping_ratio, damped_natural_frequency,
                   damped_free_amplitude_phase, damped_free_response)
from .forced import (amplitude_ratio, phase_angle, forced_response)
from .torsional import (torsional_acceleration, torsional_natural_frequency,
                        torsional_free_response)

#: The book's sections this topic implements: (first, last equation, section, title).
SECTIONS = (("4.15", "4.28", "4.3.2.1", "Single degree of freedom systems"),)
#: Its modules of wecode.derivations.
DERIVATIONS = ("vibrations",)

__all__ = ["undamped_natural_frequency", "spring_mass_acceleration", "undamped_free_response",
           "harmonic_motion", "free_vibration_amplitude", "free_vibration_phase",
           "critical_damping", "damping_ratio", "damped_natural_frequency",
           "damped_free_amplitude_phase", "damped_free_response", "amplitude_ratio", "phase_angle",
           "forced_response", "torsional_acceleration", "torsional_natural_frequency",
           "torsional_free_response"]
