"""Physical constants shared by every topic, defined once.

Every function that takes one of these quantities as a default argument imports it from here,
so that a user who changes nothing gets the same value everywhere.
"""
from __future__ import annotations

__all__ = ["AIR_DENSITY", "GRAVITY", "BETZ_LIMIT"]

#: Standard sea-level air density [kg/m^3] (ISA, 15 °C), the textbook's default.
AIR_DENSITY = 1.225

#: Standard acceleration of gravity [m/s^2].
GRAVITY = 9.80665

#: The Betz limit, the largest power coefficient of an ideal actuator disc, 16/27 [-].
BETZ_LIMIT = 16.0 / 27.0
