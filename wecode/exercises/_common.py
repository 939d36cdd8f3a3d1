"""Helpers shared by the exercise definitions (private to wecode.exercises)."""
from __future__ import annotations

import functools

from ._core import Part


def _choice(name, text, *choices, **synonyms):
    return Part(name, text, "choice", choices=choices, synonyms=synonyms)


RISE_FALL = dict(rises="rise", up="rise", higher="rise", increases="rise", falls="fall",
                 down="fall", lower="fall", decreases="fall", drops="fall")


@functools.lru_cache(maxsize=None)
def _s809():
    from .. import hawt
    return hawt.s809_airfoil()


@functools.lru_cache(maxsize=64)
def _design(tsr, blades, span=None):
    from .. import hawt
    kw = dict(linearize=True, span=span) if span else {}
    return hawt.design_rotor(tsr, blades, 5.0, _s809(), n_elements=20, hub_radius=0.5, **kw)


