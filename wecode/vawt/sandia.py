"""Measured power coefficient of the Sandia 5 m Darrieus rotor, and its straight-blade stand-in.

Data: 28 points C_P(λ) at 150 rpm from the OWENSAero.jl example ``SNL5m`` (see
``wecode/data/sandia_5m_darrieus/PROVENANCE.md``; probably digitised from a published plot).
Rotor facts from the same example: equator radius 2.5 m, height 5.1 m, three NACA 0015 blades
of chord 0.1524 m.

The straight-blade models of Section 3.14 see this curved-blade (troposkien) rotor only through
a stand-in: a straight-blade rotor of the equator radius R and solidity Bc/R, with C_P on its
own frontal area.  The curved blade has smaller radii (lower local speed ratios) and inclined
sections away from the equator, which the stand-in leaves out; the comparison in the book and the
tests says how far apart they are.
"""
from __future__ import annotations

import dataclasses
import pathlib

import numpy as np

__all__ = ["SandiaDarrieus", "sandia_5m_darrieus", "NACA0015_STAND_IN", "SandiaComparison",
           "compare_with_sandia"]

_DATA = pathlib.Path(__file__).resolve().parents[1] / "data" / "sandia_5m_darrieus"


@dataclasses.dataclass(frozen=True)
class SandiaDarrieus:
    """The Sandia 5 m Darrieus rotor and its measured C_P-λ curve."""

    tsr: np.ndarray          #: measured tip speed ratio ΩR/U at the equator radius [-]
    cp: np.ndarray           #: measured power coefficient [-] (reference area not stated)
    radius: float            #: equator radius R [m]
    height: float            #: rotor height H [m]
    chord: float             #: blade chord c [m]
    blades: int              #: number of blades B
    rotor_speed_rpm: float   #: rotor speed [rpm]
    source: str              #: where the data come from

    @property
    def solidity(self) -> float:
        """σ = Bc/R at the equator [-]."""
        return self.blades * self.chord / self.radius


#: Assumed stand-in for the NACA 0015 section at Re ≈ 3×10⁵ (not measured data): thin-airfoil
#: lift slope 2π per radian, C_d,0 = 0.02 and an abrupt stall at 12°.  Parameters for
#: :class:`wecode.vawt.SymmetricLinearAirfoil`.
NACA0015_STAND_IN = dict(cl_alpha_per_rad=2 * np.pi, cd0=0.02, alpha_stall_deg=12.0)


def sandia_5m_darrieus(exclude_last: bool = False) -> SandiaDarrieus:
    """Load the measured C_P-λ points of the Sandia 5 m Darrieus rotor (150 rpm).

    Parameters
    ----------
    exclude_last : bool, default False
        Drop the last row (λ = 8.53, C_P = −0.177), as the source's own comparison does.

    Returns
    -------
    SandiaDarrieus
    """
    table = np.loadtxt(_DATA / "cp_measured.csv", delimiter=",", comments="#", skiprows=6)
    if exclude_last:
        table = table[:-1]
    return SandiaDarrieus(
        tsr=table[:, 0], cp=table[:, 1], radius=2.5, height=5.1, chord=0.1524, blades=3,
        rotor_speed_rpm=150.0,
        source="sandialabs/OWENSAero.jl examples/SNL5m/data/steady/SNL5m_CP_150RPM_0015.txt "
               "@ 55c15857f6523ff009601d9984bd159309b4236c")


@dataclasses.dataclass(frozen=True)
class SandiaComparison:
    """A stream tube model of the straight-blade stand-in against the Sandia 5 m measurement."""

    model: str               #: "single" or "multiple"
    tsr: np.ndarray          #: measured tip speed ratios [-]
    measured: np.ndarray     #: measured C_P [-]
    predicted: np.ndarray    #: model C_P [-], NaN where the model has no solution (a ≥ 1/2)
    converged: np.ndarray    #: where the model has a solution
    rms: float               #: RMS of predicted − measured where converged [-]
    max_abs: float           #: largest abs(predicted − measured) where converged [-]
    measured_peak: tuple     #: (λ, C_P) of the largest measured C_P
    predicted_peak: tuple    #: (λ, C_P) of the largest predicted C_P


def compare_with_sandia(model="single", airfoil=None, n_tubes=36):
    """Run a stream tube model on the straight-blade stand-in of the Sandia 5 m Darrieus rotor.

    The stand-in: straight blades at the equator radius R = 2.5 m with the rotor's solidity
    Bc/R = 0.183, C_P on its frontal area.  The airfoil defaults to
    :data:`NACA0015_STAND_IN`, an assumed linear-lift, abrupt-stall model of the NACA 0015
    (not measured section data).  The last measured point (C_P < 0) is included.

    Parameters
    ----------
    model : {"single", "multiple"}
    airfoil : object with ``cl(alpha_deg)``, ``cd(alpha_deg)``, optional
    n_tubes : int, default 36
        Stream tubes of the multiple stream tube model.

    Returns
    -------
    SandiaComparison
    """
    from .airfoils import SymmetricLinearAirfoil
    from .multiple_tube import multiple_streamtube
    from .single_tube import single_streamtube

    data = sandia_5m_darrieus()
    if airfoil is None:
        airfoil = SymmetricLinearAirfoil(**NACA0015_STAND_IN)
    if model == "single":
        res = single_streamtube(data.tsr, data.solidity, airfoil, errors="flag")
    elif model == "multiple":
        res = multiple_streamtube(data.tsr, data.solidity, airfoil, n_tubes=n_tubes,
                                  errors="flag")
    else:
        raise ValueError(f"model must be 'single' or 'multiple', got {model!r}")
    ok = res.converged
    diff = res.cp[ok] - data.cp[ok]
    i_m = int(np.argmax(data.cp))
    i_p = int(np.nanargmax(np.where(ok, res.cp, -np.inf)))
    return SandiaComparison(
        model=model, tsr=data.tsr, measured=data.cp, predicted=res.cp, converged=ok,
        rms=float(np.sqrt(np.mean(diff**2))), max_abs=float(np.max(np.abs(diff))),
        measured_peak=(float(data.tsr[i_m]), float(data.cp[i_m])),
        predicted_peak=(float(data.tsr[i_p]), float(res.cp[i_p])))
