"""Errata of Section 4.3.1 (Eqs. 4.1-4.14).

Every printed form of Section 4.3.1 passed its check (integration of the load for (4.1)-(4.3),
work-energy for (4.4)-(4.9), energy referral for the gears, the rotating angular momentum
vector for (4.12)-(4.14)), so the list is empty.
"""
from .._errata import Erratum  # noqa: F401

ERRATA: list = []
