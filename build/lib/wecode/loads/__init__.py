"""Loads in an ideal rotor: Section 4.4.1 of the book, Eqs. (4.39)-(4.47)."""
from .ideal_rotor import *  # noqa: F401,F403
from .ideal_rotor import __all__ as _ideal_all

__all__: list[str] = list(_ideal_all)
