"""Helpers shared by the vibration modules (free, forced, torsional): checked inputs and the
free undamped response.  Internal: not part of the public API."""
from __future__ import annotations

import numpy as np

from .._validation import as_float_array, broadcast, check_positive, scalar_or_array


def mass_and_stiffness(mass, stiffness, names=("mass", "stiffness")):
    """Checked (> 0) and broadcast mass and stiffness (or polar inertia and torsional
    stiffness, with ``names``)."""
    m = check_positive(names[0], mass)
    k = check_positive(names[1], stiffness)
    return broadcast(**{names[0]: m, names[1]: k})


def initial_state(x0, v0, natural_frequency):
    """Checked and broadcast initial displacement, velocity and natural frequency (> 0)."""
    return broadcast(x0=as_float_array("x0", x0), v0=as_float_array("v0", v0),
                     natural_frequency=check_positive("natural_frequency", natural_frequency))


def undamped_response(t, natural_frequency, initial, rate, names=("x0", "v0")):
    """x₀ cos(ω_n t) + (ẋ₀/ω_n) sin(ω_n t), the free undamped response (4.17) and its
    rotational analogue; ``names`` are the parameter names of the initial values."""
    t = as_float_array("t", t)
    x0 = as_float_array(names[0], initial)
    v0 = as_float_array(names[1], rate)
    t, wn, x0, v0 = broadcast(**{"t": t, "natural_frequency": natural_frequency,
                                 names[0]: x0, names[1]: v0})
    return scalar_or_array(x0 * np.cos(wn * t) + v0 / wn * np.sin(wn * t))
