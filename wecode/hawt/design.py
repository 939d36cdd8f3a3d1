"""Section 3.10.1: blade design procedure, Eqs. (3.110)-(3.116) and Table 3.4.

The optimum blade with wake rotation (Section 3.9 of the book, without tip loss or drag) gives
chord and twist along the span for a design tip speed ratio, blade number and design lift
coefficient; a linear chord and twist (3.115)-(3.116) fitted to it is a blade that can be built.

References
----------
Manwell, J. F., McGowan, J. G., Rogers, A. L. (2009) *Wind Energy Explained*, 2nd ed., Wiley,
Section 3.10.1 and Table 3.4.
"""
from __future__ import annotations

import dataclasses
import functools

import numpy as np
from .._lazy import pandas as pd

from .._registry import implements
from .._validation import as_float_array, check_count, check_flag, check_positive, check_range
from ._checks import check_blades
from ._element_kernels import optimum_relative_wind_angle_kernel as optimum_phi

__all__ = ["local_speed_ratio", "optimum_relative_wind_angle", "optimum_chord",
           "twist_from_section_pitch_deg", "section_pitch_deg", "linear_chord",
           "linear_twist_deg",
           "optimum_blade", "OptimumBlade", "LinearBlade", "linearize_blade", "TABLE_3_4",  # noqa: F822
           "suggested_blade_number", "element_midpoints", "RotorDesign", "design_rotor"]


@functools.lru_cache(maxsize=None)
def _table_3_4():
    # TABLE_3_4: Table 3.4 of the book, suggested blade number B for design tip speed ratio λ
    # (λ = 1, 2, 3, 4 and > 4), as (B_min, B_max).
    return pd.DataFrame(
        {"tsr": ["1", "2", "3", "4", ">4"], "blades_min": [8, 6, 3, 3, 1],
         "blades_max": [24, 12, 6, 4, 3]}).set_index("tsr")


def __getattr__(name):
    # PEP 562: TABLE_3_4 (a pandas DataFrame) is made at first use, so that importing wecode
    # does not import pandas
    if name == "TABLE_3_4":
        return _table_3_4()
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def suggested_blade_number(tsr) -> tuple[int, int]:
    """Suggested range of blade number B for a design tip speed ratio, from Table 3.4.

    The table gives rows for λ = 1, 2, 3, 4 and λ > 4; a λ between rows takes the row of the
    nearest tabulated λ (rounded), λ > 4.5 the last row.

    Parameters
    ----------
    tsr : float
        Design tip speed ratio λ [-], ≥ 0.5 (the table starts at λ = 1).

    Returns
    -------
    tuple of int
        (B_min, B_max).
    """
    lam = float(check_range("tsr", tsr, 0.5))
    key = ">4" if lam > 4.5 else str(int(np.clip(np.round(lam), 1, 4)))
    row = _table_3_4().loc[key]
    return int(row["blades_min"]), int(row["blades_max"])


def element_midpoints(radius, n_elements, hub_radius=0.0):
    """Midpoint radii of ``n_elements`` equal elements between ``hub_radius`` and ``radius`` [m]."""
    R = float(check_positive("radius", radius))
    h = float(check_range("hub_radius", hub_radius, 0.0, R, high_inclusive=False))
    n = check_count("n_elements", n_elements, 1)
    edges = np.linspace(h, R, n + 1)
    return 0.5 * (edges[:-1] + edges[1:])


@implements("3.110", "Local speed ratio", r"\lambda_{r,i} = \lambda\,\frac{r_i}{R}")
def local_speed_ratio(tsr, r, radius):
    r"""Local speed ratio :math:`\lambda_r = \lambda r/R`, Eq. (3.110).

    Parameters
    ----------
    tsr : array_like
        Tip speed ratio λ [-], > 0.
    r : array_like
        Radius of the element [m], ≥ 0.
    radius : float
        Rotor radius R [m], > 0.

    Returns
    -------
    numpy.ndarray
        λ_r [-], broadcast over ``tsr`` and ``r``.
    """
    lam = check_positive("tsr", tsr)
    rr = check_range("r", r, 0.0)
    R = check_positive("radius", radius)
    return lam * rr / R


@implements("3.111", "Relative wind angle of the optimum rotor with wake rotation",
            r"\varphi_i = \tfrac{2}{3}\tan^{-1}\!\left(\frac{1}{\lambda_{r,i}}\right)", kernel=optimum_phi)
@implements("3.121", "First estimate of the relative wind angle (Method 1)",
            r"\varphi_{i,1} = \tfrac{2}{3}\tan^{-1}(1/\lambda_{r,i})", kernel=optimum_phi)
@implements("3.124", "First estimate of the relative wind angle (Method 2)",
            r"\varphi_{i,1} = \tfrac{2}{3}\tan^{-1}(1/\lambda_{r,i})", kernel=optimum_phi)
def optimum_relative_wind_angle(local_tsr):
    r"""Angle of the relative wind of the optimum rotor, Eq. (3.111) [rad].

    :math:`\varphi = \tfrac{2}{3}\tan^{-1}(1/\lambda_r)`; the same expression starts the
    iterations of Method 1 (3.121) and Method 2 (3.124).

    Parameters
    ----------
    local_tsr : array_like
        Local speed ratio λ_r [-], ≥ 0 (λ_r = 0 gives π/3).

    Returns
    -------
    numpy.ndarray
        φ [rad].
    """
    return optimum_phi(check_range("local_tsr", local_tsr, 0.0))


@implements("3.112", "Chord of the optimum blade",
            r"c_i = \frac{8\pi r_i\,(1 - \cos\varphi_i)}{B\,C_{l,\mathrm{design},i}}")
def optimum_chord(r, phi, blades, cl_design):
    r"""Chord of the optimum blade with wake rotation, Eq. (3.112) [m].

    Parameters
    ----------
    r : array_like
        Radius [m], ≥ 0.
    phi : array_like
        Angle of the relative wind [rad], from (3.111).
    blades : float
        Number of blades B, ≥ 1.
    cl_design : array_like
        Design lift coefficient [-], > 0.

    Returns
    -------
    numpy.ndarray
        c [m].
    """
    rr = check_range("r", r, 0.0)
    ph = as_float_array("phi", phi)
    b = check_blades(blades)
    cl = check_positive("cl_design", cl_design)
    return 8.0 * np.pi * rr * (1.0 - np.cos(ph)) / (b * cl)


@implements("3.113", "Twist relative to the tip", r"\theta_{T,i} = \theta_{p,i} - \theta_{p,0}")
def twist_from_section_pitch_deg(section_pitch_deg, pitch_deg):
    r"""Twist :math:`\theta_T = \theta_p - \theta_{p,0}`, Eq. (3.113) [deg].

    Parameters
    ----------
    section_pitch_deg : array_like
        Section pitch angle θ_p [deg] (chord line against the plane of rotation).
    pitch_deg : float
        Blade pitch angle θ_p,0 [deg] (the pitch at the tip).
    """
    return as_float_array("section_pitch_deg", section_pitch_deg) - \
        as_float_array("pitch_deg", pitch_deg)


@implements("3.114", "Section pitch from the relative wind angle and the design angle of attack",
            r"\varphi_i = \theta_{p,i} + \alpha_{\mathrm{design},i}")
def section_pitch_deg(phi_deg, alpha_design_deg):
    r"""Section pitch :math:`\theta_p = \varphi - \alpha_{\mathrm{design}}`, Eq. (3.114) [deg].

    The book writes it as :math:`\varphi = \theta_p + \alpha_{\mathrm{design}}`.
    """
    return as_float_array("phi_deg", phi_deg) - as_float_array("alpha_design_deg",
                                                                alpha_design_deg)


@implements("3.115", "Linear chord for fabrication", r"c_i = a_1 r_i + b_1")
def linear_chord(r, a1, b1):
    """Linear chord :math:`c = a_1 r + b_1`, Eq. (3.115) [m]; ``a1`` [-], ``b1`` [m]."""
    return a1 * as_float_array("r", r) + b1


@implements("3.116", "Linear twist for fabrication", r"\theta_{T,i} = a_2\,(R - r_i)")
def linear_twist_deg(r, radius, a2):
    """Linear twist :math:`\\theta_T = a_2(R - r)`, Eq. (3.116) [deg]; ``a2`` [deg/m]."""
    return a2 * (check_positive("radius", radius) - as_float_array("r", r))


def optimum_blade(tsr, *, blades, radius, r, cl_design, alpha_design_deg):
    """Shape of the optimum blade by steps 5-6 of the design procedure, (3.110)-(3.114).

    ``optimum_blade(tsr, blades=..., radius=..., r=..., cl_design=..., alpha_design_deg=...)``:
    the arguments after ``tsr`` are keyword-only (``Rotor`` takes ``radius, blades`` in that
    order; keywords make the order irrelevant).

    Parameters
    ----------
    tsr : float
        Design tip speed ratio λ [-], > 0.
    blades : int
        Number of blades B, ≥ 1.
    radius : float
        Rotor radius R [m], > 0.
    r : array_like
        Element midpoint radii [m], in (0, R], increasing.
    cl_design : float or array_like
        Design lift coefficient [-] (per element or one value), > 0.
    alpha_design_deg : float or array_like
        Design angle of attack [deg].

    Returns
    -------
    OptimumBlade
        A frozen dataclass: per element ``r`` [m], ``r_over_R``, ``local_tsr``, ``phi_deg``,
        ``chord`` [m], ``twist_deg`` (θ_T, relative to the tip: zero at r = R by (3.113) with
        θ_p,0 the pitch of the last element extrapolated to the tip, see Notes),
        ``section_pitch_deg`` (θ_p,i), ``solidity`` (σ' = Bc/2πr), ``cl_design``,
        ``alpha_design_deg``; and ``tsr``, ``blades``, ``radius``, ``pitch_deg`` (θ_p,0).
        ``to_frame()`` gives the element table as a :class:`pandas.DataFrame`.

    Notes
    -----
    θ_p,0 is the section pitch the optimum blade would have at r = R (from (3.111) and (3.114)
    at λ_r = λ), so ``twist_deg`` is the twist θ_T of (3.113) and a rotor built from this table
    with blade pitch θ_p,0 reproduces the design; it is ``pitch_deg``.
    """
    lam = float(check_positive("tsr", tsr))
    b = float(check_count("blades", blades, 1))
    R = float(check_positive("radius", radius))
    rr = check_range("r", r, 0.0, R, low_inclusive=False).ravel()
    if np.any(np.diff(rr) <= 0):
        raise ValueError("r must be strictly increasing")
    cl = np.broadcast_to(check_positive("cl_design", cl_design), rr.shape).astype(float)
    ad = np.broadcast_to(as_float_array("alpha_design_deg", alpha_design_deg),
                         rr.shape).astype(float)
    lr = local_speed_ratio(lam, rr, R)
    phi = optimum_relative_wind_angle(lr)
    chord = optimum_chord(rr, phi, b, cl)
    pitch = section_pitch_deg(np.degrees(phi), ad)
    tip_pitch = float(np.degrees(optimum_relative_wind_angle(lam)) - ad[-1])
    twist = twist_from_section_pitch_deg(pitch, tip_pitch)
    return OptimumBlade(r=rr, r_over_R=rr / R, local_tsr=lr, phi_deg=np.degrees(phi),
                        chord=chord, twist_deg=twist, section_pitch_deg=pitch,
                        solidity=b * chord / (2.0 * np.pi * rr), cl_design=cl,
                        alpha_design_deg=ad, tsr=lam, blades=b, radius=R,
                        pitch_deg=tip_pitch)


_BLADE_COLUMNS = ("r", "r_over_R", "local_tsr", "phi_deg", "chord", "twist_deg",
                  "section_pitch_deg", "solidity", "cl_design", "alpha_design_deg")


@dataclasses.dataclass(frozen=True)
class OptimumBlade:
    """The optimum blade of steps 5-6 of Section 3.10.1 (:func:`optimum_blade`)."""

    r: np.ndarray                  #: element radii [m]
    r_over_R: np.ndarray           #: r/R [-]
    local_tsr: np.ndarray          #: λ_r (3.110) [-]
    phi_deg: np.ndarray            #: φ of the optimum rotor (3.111) [deg]
    chord: np.ndarray              #: chord (3.112) [m]
    twist_deg: np.ndarray          #: twist θ_T (3.113), zero at the tip [deg]
    section_pitch_deg: np.ndarray  #: section pitch θ_p,i (3.114) [deg]
    solidity: np.ndarray           #: σ' = Bc/(2πr) (3.118) [-]
    cl_design: np.ndarray          #: design lift coefficient [-]
    alpha_design_deg: np.ndarray   #: design angle of attack [deg]
    tsr: float                     #: design tip speed ratio λ [-]
    blades: float                  #: number of blades B
    radius: float                  #: rotor radius R [m]
    pitch_deg: float               #: blade (tip) pitch θ_p,0 that goes with the twist [deg]

    def to_frame(self):
        """The element table as a :class:`pandas.DataFrame` (one row per element)."""
        return pd.DataFrame({c: getattr(self, c) for c in _BLADE_COLUMNS})


@dataclasses.dataclass(frozen=True)
class LinearBlade:
    """Linear chord and twist (3.115)-(3.116) fitted to an optimum blade."""

    a1: float              #: chord slope [-]
    b1: float              #: chord at r = 0 [m]
    a2: float              #: twist slope [deg/m]
    radius: float          #: rotor radius R [m]
    pitch_deg: float       #: blade pitch θ_p,0 that goes with the twist [deg]
    span: tuple            #: (r_min, r_max) of the fit [m]

    def chord(self, r):
        """Chord [m] at radius ``r`` [m], Eq. (3.115)."""
        return linear_chord(r, self.a1, self.b1)

    def twist_deg(self, r):
        """Twist θ_T [deg] at radius ``r`` [m], Eq. (3.116)."""
        return linear_twist_deg(r, self.radius, self.a2)


def linearize_blade(blade, span=None) -> LinearBlade:
    """Fit the linear chord (3.115) and twist (3.116) to an optimum blade (step 7 of 3.10.1).

    The chord is a least-squares straight line through the optimum chords inside ``span``; the
    twist is the least-squares line through zero at the tip, :math:`\\theta_T = a_2(R - r)`.

    Parameters
    ----------
    blade : OptimumBlade
        From :func:`optimum_blade`.
    span : tuple of float, optional
        (r_min, r_max) [m] of the elements used for the fit; default from 0.5 R to R (the
        outer half, which makes most of the power; inboard the optimum chord grows fast).

    Returns
    -------
    LinearBlade
    """
    R = float(blade.radius)
    if span is None:
        lo, hi = 0.5 * R, R
    else:
        ends = as_float_array("span", span).ravel()
        if ends.size != 2 or not ends[0] < ends[1]:
            raise ValueError(f"span must be (r_min, r_max) with r_min < r_max, got {span!r}")
        lo, hi = float(ends[0]), float(ends[1])
    sel = (blade.r >= lo) & (blade.r <= hi)
    if sel.sum() < 2:
        raise ValueError("span must contain at least two elements of the blade")
    r = blade.r[sel]
    a1, b1 = np.polyfit(r, blade.chord[sel], 1)
    x = R - r
    a2 = float(np.sum(x * blade.twist_deg[sel]) / np.sum(x * x))
    return LinearBlade(float(a1), float(b1), a2, R, float(blade.pitch_deg),
                       (float(lo), float(hi)))


@dataclasses.dataclass(frozen=True)
class RotorDesign:
    """A rotor designed by the procedure of Section 3.10.1 (steps 1-7)."""

    rotor: object            #: the :class:`~wecode.hawt.bem.Rotor` as built
    pitch_deg: float         #: blade (tip) pitch θ_p,0 to run it at [deg]
    blade: OptimumBlade      #: the optimum blade (3.110)-(3.114)
    linear: "LinearBlade | None"  #: the linear chord and twist, if linearised
    tsr: float               #: design tip speed ratio


def design_rotor(tsr, blades, radius, airfoil, n_elements=20, hub_radius=0.0,
                 linearize=False, span=None) -> RotorDesign:
    """Design a rotor by the book's procedure and return it ready for analysis.

    Steps 5-7 of Section 3.10.1: the design point of ``airfoil`` (least C_d/C_l) gives
    C_l,design and α_design; the optimum blade (3.110)-(3.114) is computed at the midpoints of
    ``n_elements`` equal elements between ``hub_radius`` and ``radius``; with ``linearize``
    the chord and twist are replaced by the linear fit (3.115)-(3.116) over ``span``.

    Returns
    -------
    RotorDesign
        ``rotor.solve(design.tsr, design.pitch_deg)`` analyses it at its design point.
    """
    from .bem import Rotor

    check_count("blades", blades, 1)
    check_count("n_elements", n_elements, 1)
    linearize = check_flag("linearize", linearize)
    dp = airfoil.design_point()
    r = element_midpoints(radius, n_elements, hub_radius)
    blade = optimum_blade(tsr, blades=blades, radius=radius, r=r, cl_design=dp.cl,
                          alpha_design_deg=dp.alpha_deg)
    lin = None
    chord, twist = blade.chord, blade.twist_deg
    if linearize:
        lin = linearize_blade(blade, span)
        chord, twist = lin.chord(r), lin.twist_deg(r)
        if np.any(chord <= 0):
            raise ValueError("the linear chord is not positive over the blade; choose span")
    rotor = Rotor(radius, blades, r, chord, twist, airfoil, hub_radius=hub_radius)
    return RotorDesign(rotor, float(blade.pitch_deg), blade, lin, float(tsr))
