"""Published reference values for the rotating uniform cantilever (data with provenance)."""
from __future__ import annotations

import pathlib

import numpy as np

__all__ = ["rotating_uniform_beam_reference"]

_DATA = pathlib.Path(__file__).resolve().parents[1] / "data" / "beams"


def rotating_uniform_beam_reference() -> dict:
    """First three flapwise frequencies of a rotating uniform cantilever (Wright et al. 1982).

    As tabulated by Bir (2009), Table 3a; see ``wecode/data/beams/PROVENANCE.md``.  All values
    are non-dimensional: frequency and rotor speed divided by sqrt(EI/(ρ̃L⁴)).

    Returns
    -------
    dict
        ``rotor_speed`` (13,) and ``frequencies`` (13, 3), rounded to three decimals as
        printed.
    """
    table = np.loadtxt(_DATA / "wright1982_bir2009_table3a.csv", delimiter=",", skiprows=1)
    return {"rotor_speed": table[:, 0], "frequencies": table[:, 1:]}
