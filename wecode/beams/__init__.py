"""Vibration of cantilevered beams, Euler and Myklestad: Section 4.3.2.2 of the book, Eqs. (4.29)-(4.38)."""
# Plain imports: the names of the topic's modules are the topic's API, wecode.beams.<name>
# (issue 20).  A name added to a module's __all__ is added here too (tests/test_api_reference.py).
from .cantilever import (cantilever_frequency_equation, cantilever_beta_l, cantilever_mode_shape,
                         beam_frequency_parameter, cantilever_frequencies, BOOK_BETA_L_SQUARED)
from .myklestad import (MAX_MASSES, MyklestadConvergenceError, uniform_beam_stations, tapered_beam_stations,
                        station_radii, centrifugal_tension, myklestad_transfer, MyklestadTransfer,
                        myklestad_sequence, MyklestadSequence, myklestad_residual,
                        myklestad_frequencies, myklestad_modes, MyklestadModes)
from .fem import (fem_beam_frequencies)
from .reference_data import (rotating_uniform_beam_reference)

#: The book's sections this topic implements: (first, last equation, section, title).
SECTIONS = (("4.29", "4.38", "4.3.2.2", "Vibration of cantilevered beams"),)
#: Its modules of wecode.derivations.
DERIVATIONS = ("beams",)

__all__ = ["MAX_MASSES", "cantilever_frequency_equation", "cantilever_beta_l",
           "cantilever_mode_shape",
           "beam_frequency_parameter", "cantilever_frequencies", "BOOK_BETA_L_SQUARED",
           "MyklestadConvergenceError", "uniform_beam_stations", "tapered_beam_stations",
           "station_radii", "centrifugal_tension", "myklestad_transfer", "MyklestadTransfer",
           "myklestad_sequence", "MyklestadSequence", "myklestad_residual",
           "myklestad_frequencies", "myklestad_modes", "MyklestadModes", "fem_beam_frequencies",
           "rotating_uniform_beam_reference"]
