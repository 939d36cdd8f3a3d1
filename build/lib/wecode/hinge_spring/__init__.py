"""The linearized hinge-spring blade rotor model: Section 4.4.2 of the book, Eqs. (4.48)-(4.76)."""
from .flapping import *  # noqa: F401,F403
from .flapping import __all__ as _flapping_all
from .rotating_beam import *  # noqa: F401,F403
from .rotating_beam import __all__ as _beam_all

__all__: list[str] = list(_flapping_all) + list(_beam_all)
