"""Section 4.3.2.2: the Myklestad method for a rotating cantilever, Eqs. (4.33a)-(4.38).

The blade is lumped into masses m_1 ... m_N joined by massless beam sections of stiffness
E_iI_i and length l_i (Figure 4.8 of the book).  Stations are numbered as in the book from the
free end (station 1, mass m_1) to the attachment (station n = N + 1); section i joins station i
to station i + 1.  The beam turns at Ω about an axis through the attachment (or a hub radius
inboard of it) perpendicular to the beam, and vibrates flapwise (out of the plane of rotation).

Sign conventions (derived in :func:`wecode.derivations.myklestad_sequence_derivation`):
s runs from the free end towards the attachment; y is the flapwise deflection, θ = dy/ds,
M = EI d²y/ds² the bending moment, S the shear force *perpendicular to the undeflected axis*
acting on the outboard part, F the centrifugal tension (parallel to the undeflected axis).
For a harmonic motion at ω the inertia load of mass m_i is m_i ω² y_i.

Sequence equations implemented (free body of Figure 4.9, small angles)::

    F_{i+1} = F_i + Ω² m_i x_i                                        (4.33b)
    S_{i+1} = S_i - m_i ω² y_i                                        (4.34, corrected)
    M_{i+1} = [M_i - S_{i+1}(l_i - F_{i+1} l_i³/(3E_iI_i)) + F_{i+1} θ_i l_i]
              / [1 - F_{i+1} l_i²/(2E_iI_i)]                          (4.35)
    θ_{i+1} = θ_i + M_{i+1} l_i/(E_iI_i) + S_{i+1} l_i²/(2E_iI_i)     (4.36)
    y_{i+1} = y_i + θ_i l_i + M_{i+1} l_i²/(2E_iI_i) + S_{i+1} l_i³/(3E_iI_i)   (4.37)

with S_1 = M_1 = F_1 = 0 at the free end, two passes (y_1, θ_1) = (1, 0) and (0, 1), and the
attachment condition (4.38).

References
----------
Manwell, J. F., McGowan, J. G., Rogers, A. L. (2009) *Wind Energy Explained*, 2nd ed., Wiley,
Section 4.3.2.2, Figures 4.8-4.9.

Myklestad, N. O. (1944) A new method of calculating natural modes of uncoupled bending
vibration of airplane wings and other types of beams. *J. Aeronautical Sciences* 11, 153-162.

Thomson, W. T., Dahleh, M. D. (1997) *Theory of Vibration with Applications*, 5th ed.,
Prentice Hall, Section 9 (Myklestad's method, rotating beams).
"""
from __future__ import annotations

import dataclasses

import numpy as np

from .._errors import NoSolutionError
from .._registry import implements
from .._roots import illinois, scan_brackets
from .._validation import (check_count, check_nonnegative, check_positive, check_same_length,
                           scalar_or_array)
from ._common import check_n_modes
from .cantilever import cantilever_beta_l

__all__ = ["MAX_MASSES", "MyklestadConvergenceError", "uniform_beam_stations",
           "tapered_beam_stations",
           "station_radii",
           "centrifugal_tension", "myklestad_transfer", "MyklestadTransfer",
           "myklestad_sequence", "MyklestadSequence", "myklestad_residual",
           "myklestad_frequencies", "myklestad_modes", "MyklestadModes"]


#: Largest number of lumped masses accepted [-].  Up to it the frequencies converge
#: monotonically (first order in the spacing when rotating), checked at
#: Ω√(ρ̃L⁴/EI) = 0-200 on the uniform cantilever; one search costs about a second at 5000
#: masses.  Beyond it a ``ValueError`` is raised at once: the lumped model's error at 5000
#: masses (4e-5 of mode 1 at Ω√(ρ̃L⁴/EI) = 50) is far below that of any blade data.
MAX_MASSES = 5000


class MyklestadConvergenceError(NoSolutionError):
    """The Myklestad search could not bracket or separate the natural frequencies.

    A :class:`wecode.NoSolutionError`, hence a ``RuntimeError`` (what it raised before).
    """


# ----------------------------------------------------------------------------- input checks
def _beam_arrays(masses, EI, lengths):
    m = np.atleast_1d(check_positive("masses", masses)).astype(float)
    ei = np.atleast_1d(check_positive("EI", EI)).astype(float)
    ln = np.atleast_1d(check_positive("lengths", lengths)).astype(float)
    for name, arr in (("masses", m), ("EI", ei), ("lengths", ln)):
        if arr.ndim != 1:
            raise ValueError(f"{name} must be one-dimensional (one value per station), "
                             f"got shape {arr.shape}")
    n = max(m.size, ei.size, ln.size)
    # A single EI or spacing applies to every section; otherwise the lengths must agree.
    ei = np.full(n, ei[0]) if ei.size == 1 else ei
    ln = np.full(n, ln[0]) if ln.size == 1 else ln
    check_same_length(masses=m, EI=ei, lengths=ln)
    if n > MAX_MASSES:
        raise ValueError(f"masses must have at most {MAX_MASSES} stations (MAX_MASSES), got "
                         f"{n}; the uniform cantilever's mode 1 is within 4e-5 at "
                         f"{MAX_MASSES} masses and Ω√(ρ̃L⁴/EI) = 50")
    return m, ei, ln


def uniform_beam_stations(EI, mass_per_length, length, n_masses):
    """Lump a uniform beam into ``n_masses`` stations as in Figure 4.8 of the book.

    The beam is cut into ``n_masses`` equal sections of length l = L/n_masses; each section's
    mass ρ̃l sits at its centre.  Station 1 is the outermost mass (l/2 from the free end, which
    carries no load), the spacing between masses is l, and the last section, from mass
    ``n_masses`` to the attachment, is l/2 long.

    Parameters
    ----------
    EI : float
        Bending stiffness [N m²], > 0.
    mass_per_length : float
        Mass per unit length ρ̃ [kg/m], > 0.
    length : float
        Beam length L [m], > 0.
    n_masses : int
        Number of lumped masses N (the book's n - 1), 1 ≤ N ≤ :data:`MAX_MASSES`.

    Returns
    -------
    masses, EI, lengths : numpy.ndarray
        Arrays of length N, in station order from the free end, ready for
        :func:`myklestad_frequencies`.
    """
    ei = float(check_positive("EI", EI))
    rho = float(check_positive("mass_per_length", mass_per_length))
    L = float(check_positive("length", length))
    n = _check_n_modes_like("n_masses", n_masses)
    seg = L / n
    lengths = np.full(n, seg)
    lengths[-1] = 0.5 * seg
    return np.full(n, rho * seg), np.full(n, ei), lengths


def tapered_beam_stations(length, mass_per_length_root, mass_per_length_tip, EI_root, EI_tip,
                          n_masses):
    """Lump a linearly tapered beam into ``n_masses`` stations (Figure 4.8 layout).

    ρ̃ and EI vary linearly from the root (attachment) to the tip.  As in
    :func:`uniform_beam_stations` each of the N equal sections of length l = L/N puts its mass
    ∫ρ̃ dr (exact for a linear taper) at its centre; the stiffness of the connection between two
    masses is EI at its midpoint, and that of the last half-length connection EI at its
    midpoint, l/4 from the root.

    Parameters
    ----------
    length : float
        L [m], > 0.
    mass_per_length_root, mass_per_length_tip : float
        ρ̃ at the root and the tip [kg/m], > 0.
    EI_root, EI_tip : float
        Bending stiffness at the root and the tip [N m²], > 0.
    n_masses : int
        Number of lumped masses N, 1 ≤ N ≤ :data:`MAX_MASSES`.

    Returns
    -------
    masses, EI, lengths : numpy.ndarray
        Arrays of length N, in station order from the free end.
    """
    L = float(check_positive("length", length))
    r_root, r_tip = (float(check_positive(n, v)) for n, v in
                     (("mass_per_length_root", mass_per_length_root),
                      ("mass_per_length_tip", mass_per_length_tip)))
    e_root, e_tip = (float(check_positive(n, v)) for n, v in
                     (("EI_root", EI_root), ("EI_tip", EI_tip)))
    n = _check_n_modes_like("n_masses", n_masses)
    seg = L / n
    centres = L - seg * (np.arange(n) + 0.5)          # distance of mass i from the root
    masses = (r_root + (r_tip - r_root) * centres / L) * seg
    mid = centres - 0.5 * seg                          # midpoint of the connection inboard
    mid[-1] = 0.25 * seg
    ei = e_root + (e_tip - e_root) * mid / L
    lengths = np.full(n, seg)
    lengths[-1] = 0.5 * seg
    return masses, ei, lengths


def _check_n_modes_like(name, value) -> int:
    """A station count in [1, :data:`MAX_MASSES`]; ``ValueError`` naming ``name`` otherwise."""
    return check_count(name, value, 1, MAX_MASSES)


def station_radii(lengths, hub_radius=0.0):
    """Distance x_i of every station from the rotation axis, station 1 (free end) first.

    Parameters
    ----------
    lengths : array_like
        Section lengths l_1 ... l_N [m], > 0 (section i joins station i to i + 1).
    hub_radius : float, default 0
        Distance of the attachment (station n) from the rotation axis [m], ≥ 0.

    Returns
    -------
    numpy.ndarray
        x_1 ... x_n [m], length N + 1, decreasing to ``hub_radius``.
    """
    ln = np.atleast_1d(check_positive("lengths", lengths))
    r0 = float(check_nonnegative("hub_radius", hub_radius))
    return r0 + np.concatenate([np.cumsum(ln[::-1])[::-1], [0.0]])


def _centrifugal_tension(m, x, omega_r):
    """Kernel of (4.33a), (4.33b), unchecked (see :func:`centrifugal_tension`): the tension at
    every station from the masses ``m`` at radii ``x`` (the free end first)."""
    partial = np.concatenate([[0.0], np.cumsum(m * x)])  # sum_{j<i} m_j x_j, i = 1..n
    return omega_r[..., None] ** 2 * partial


@implements("4.33a", "Centrifugal tension at station i of a rotating lumped beam",
            r"F_i = \Omega^2 \sum_{j=1}^{i-1} m_j x_j", kernel=_centrifugal_tension)
@implements("4.33b", "Recurrence for the centrifugal tension",
            r"F_{i+1} = F_i + \Omega^2 m_i x_i", kernel=_centrifugal_tension)
def centrifugal_tension(masses, lengths, rotor_speed, hub_radius=0.0):
    r"""Centrifugal tension F_i at every station, Eqs. (4.33a)-(4.33b).

    F_{i+1} is the tension carried by section i (between mass i and station i + 1).

    Parameters
    ----------
    masses : array_like
        Lumped masses m_1 ... m_N [kg], > 0.
    lengths : array_like
        Section lengths l_1 ... l_N [m], > 0.
    rotor_speed : array_like
        Rotor speed Ω [rad/s], ≥ 0.
    hub_radius : float, default 0
        Distance of the attachment from the rotation axis [m], ≥ 0.

    Returns
    -------
    numpy.ndarray
        F_1 ... F_n [N], shape ``rotor_speed.shape + (N + 1,)``; F_1 = 0.
    """
    m = np.atleast_1d(check_positive("masses", masses))
    ln = np.atleast_1d(check_positive("lengths", lengths))
    check_same_length(masses=m, lengths=ln)
    omega_r = check_nonnegative("rotor_speed", rotor_speed)
    x = station_radii(ln, hub_radius)[:-1]
    return _centrifugal_tension(m, x, omega_r)


# ----------------------------------------------------------------------------- sequence
@dataclasses.dataclass(frozen=True)
class MyklestadSequence:
    """Station values of one pass of the sequence equations (station 1 first).

    Arrays have shape ``omega.shape + (n,)`` with n = N + 1 stations.  ``shear[..., i]`` and
    ``tension[..., i]`` are S_{i+1} and F_{i+1} of the book (0-based index i), i.e. the force
    in the section just outboard of station i + 1.
    """

    deflection: np.ndarray  #: y_i [m per unit starting value]
    slope: np.ndarray       #: θ_i [rad per unit starting value]
    moment: np.ndarray      #: M_i [N m]
    shear: np.ndarray       #: S_i [N]
    tension: np.ndarray     #: F_i [N]


def _coefficients(m, ei, ln, rotor_speed, hub_radius):
    """Per-section coefficients of the sequence equations, shape (R, N) each.

    Also the 4x4 station transfer matrices ``A`` (N, R, 4, 4) acting on (y_i, θ_i, M_i,
    S_{i+1}) once the shear step (4.34) has been taken: they are (4.35)-(4.37) written as a
    matrix, so that a whole station costs one batched matrix product for every trial frequency.
    """
    tension = _centrifugal_tension(m, station_radii(ln, hub_radius)[:-1], rotor_speed)  # (R, n)
    f_next = tension[..., 1:]                                        # F_{i+1}, (R, N)
    denom = 1.0 - f_next * ln**2 / (2.0 * ei)
    if np.any(denom <= 0.0):
        raise ValueError("rotor_speed is too high for this station spacing: the centrifugal "
                         "tension makes 1 - F l^2/(2EI) <= 0 in (4.35); use more stations")
    shape = f_next.shape
    co = dict(
        m=np.broadcast_to(m, shape),
        a=ln - f_next * ln**3 / (3.0 * ei),     # moment arm of S_{i+1} in (4.35)
        c=f_next * ln,                          # F_{i+1} l_i
        d=1.0 / denom,
        l=np.broadcast_to(ln, shape),
        e=np.broadcast_to(ln / ei, shape),
        p=np.broadcast_to(ln**2 / (2.0 * ei), shape),
        q=np.broadcast_to(ln**3 / (3.0 * ei), shape),
        tension=tension,
    )
    a, c, d, l_, e, p, q = (co[k] for k in "acdlepq")
    A = np.zeros(shape + (4, 4))
    A[..., 0, 0] = 1.0                       # y_{i+1} = y_i + l θ_i + p M_{i+1} + q S_{i+1}
    A[..., 0, 1] = l_ + p * d * c
    A[..., 0, 2] = p * d
    A[..., 0, 3] = q - p * d * a
    A[..., 1, 1] = 1.0 + e * d * c           # θ_{i+1} = θ_i + e M_{i+1} + p S_{i+1}
    A[..., 1, 2] = e * d
    A[..., 1, 3] = p - e * d * a
    A[..., 2, 1] = d * c                     # M_{i+1} = d (M_i - a S_{i+1} + c θ_i)
    A[..., 2, 2] = d
    A[..., 2, 3] = -d * a
    A[..., 3, 3] = 1.0                       # S_{i+1} carried on
    co["A"] = np.ascontiguousarray(np.moveaxis(A, 1, 0))     # (N, R, 4, 4)
    co["mT"] = np.ascontiguousarray(co["m"].T[:, :, None])  # (N, R, 1)
    return co


@dataclasses.dataclass(frozen=True)
class MyklestadTransfer:
    """The sequence equations (4.34)-(4.37) of every section, as station transfer matrices.

    With the state (y, θ, M, S) just outboard of mass i, one station is the shear step (4.34),
    S ← S - m_i ω² y, followed by ``matrices[..., i, :, :]`` applied to (y_i, θ_i, M_i,
    S_{i+1}), which is (4.35)-(4.37) written as a 4 x 4 matrix.
    """

    matrices: np.ndarray   #: (4.35)-(4.37) per section, ``rotor_speed.shape + (N, 4, 4)``
    masses: np.ndarray     #: m_i [kg], (N,)
    tension: np.ndarray    #: F_1 ... F_n [N], ``rotor_speed.shape + (n,)``
    radius: np.ndarray     #: x_1 ... x_n [m], (n,)
    coefficients: dict = dataclasses.field(repr=False)  #: per-section coefficients (internal)


@implements("4.34", "Myklestad sequence: shear force", r"S_{i+1} = S_i - m_i\,\omega^2 y_i")
@implements("4.35", "Myklestad sequence: bending moment",
            r"\begin{aligned} "
            r"M_{i+1} &= \frac{M_i - S_{i+1}\,a_i + F_{i+1}\,\theta_i\, l_i}{b_i} , \\ "
            r"a_i &= l_i - \frac{F_{i+1} l_i^3}{3E_iI_i} , \qquad "
            r"b_i = 1 - \frac{F_{i+1} l_i^2}{2E_iI_i} "
            r"\end{aligned}")
@implements("4.36", "Myklestad sequence: slope",
            r"\begin{aligned} "
            r"\theta_{i+1} = \theta_i &+ M_{i+1}\frac{l_i}{E_iI_i} \\ "
            r"&+ S_{i+1}\frac{l_i^2}{2E_iI_i} "
            r"\end{aligned}")
@implements("4.37", "Myklestad sequence: deflection",
            r"\begin{aligned} "
            r"y_{i+1} = y_i + \theta_i l_i &+ M_{i+1}\frac{l_i^2}{2E_iI_i} \\ "
            r"&+ S_{i+1}\frac{l_i^3}{3E_iI_i} "
            r"\end{aligned}")
def myklestad_transfer(masses, EI, lengths, rotor_speed=0.0, hub_radius=0.0):
    r"""The Myklestad sequence equations (4.34)-(4.37) of every section of a rotating beam.

    with the tension F_{i+1} of (4.33b).  (4.34) is the form derived from the free body of
    Figure 4.9 (the printed extra term -F_{i+1}θ_i is an erratum).  Everything that evaluates
    the sequence in wecode (:func:`myklestad_sequence`, :func:`myklestad_residual`,
    :func:`myklestad_frequencies`) goes through this function.

    Parameters
    ----------
    masses, EI, lengths : array_like
        m_i [kg], E_iI_i [N m²], l_i [m] of stations/sections 1 ... N (free end first), > 0.
        A single EI or length applies to every section.
    rotor_speed : array_like, default 0
        Ω [rad/s], ≥ 0.
    hub_radius : float, default 0
        Distance of the attachment from the rotation axis [m], ≥ 0.

    Returns
    -------
    MyklestadTransfer

    Raises
    ------
    ValueError
        Bad input, or a rotor speed so high for the station spacing that the denominator of
        (4.35) is not positive.
    """
    m, ei, ln = _beam_arrays(masses, EI, lengths)
    omega_r = check_nonnegative("rotor_speed", rotor_speed)
    r0 = float(check_nonnegative("hub_radius", hub_radius))
    co = _coefficients(m, ei, ln, omega_r.reshape(-1), r0)
    shape = omega_r.shape
    mats = np.moveaxis(co["A"], 0, 1).reshape(shape + co["A"].shape[:1] + (4, 4))
    return MyklestadTransfer(mats, m, co["tension"].reshape(shape + (m.size + 1,)),
                             station_radii(ln, r0), co)


def _two_passes(lam, co, history=False):
    """Both passes of the sequence equations for trial ω² = ``lam`` (shape (R, K)).

    The state (y, θ, M, S) of pass 1 (y_1 = 1, θ_1 = 0) and of pass 2 (y_1 = 0, θ_1 = 1) for
    every trial frequency is one array (R, 4, 2K); per station the shear step (4.34) is one
    update and (4.35)-(4.37) one matrix product (a plain 2-D one for a single rotor speed,
    the usual case, which costs less than the batched product).  Returns the final state, or
    with ``history`` the states at all n = N + 1 stations, (n, R, 4, 2K).
    """
    R, K = lam.shape
    state = np.zeros((R, 4, 2 * K))
    state[:, 0, :K] = 1.0      # pass 1: y_1 = 1, θ_1 = 0
    state[:, 1, K:] = 1.0      # pass 2: y_1 = 0, θ_1 = 1
    m_lam = co["mT"] * np.concatenate([lam, lam], axis=1)       # m_i ω² per station
    mats = co["A"]
    if R == 1:
        state, m_lam, mats = state[0], m_lam[:, 0], mats[:, 0]
    # copies: the shear step below updates the current state in place
    hist = [state.copy()] if history else None
    for A, ml in zip(mats, m_lam):
        state[..., 3, :] -= ml * state[..., 0, :]               # (4.34)
        state = A @ state                                       # (4.35)-(4.37)
        if history:
            hist.append(state.copy())
    out = np.stack(hist) if history else state
    return out.reshape(out.shape[:-2] + (R, 4, 2 * K)) if R == 1 else out


def _orthonormal_passes(lam, co, history=False):
    """Both passes of :func:`_two_passes`, their two columns made orthonormal after every
    station (Gram-Schmidt, positive diagonal): the same two-dimensional space of solutions
    that satisfy the free-end conditions, without its growth.

    With a large centrifugal tension the passes grow like exp(∫√(F/EI) ds) (about e^28 at
    Ω√(ρ̃L⁴/EI) = 50) and both turn towards the same growing solution, so the determinant
    y_{n,1}θ_{n,2} − y_{n,2}θ_{n,1} of the plain passes is a difference of two equal large
    numbers (and the mode shape the combination of two equal large passes).  Orthonormalised,
    the state is X_i = Q_i R_i ⋯ R_1 with det R_k > 0, so the scaled determinant det Q_n[0:2]
    has the sign and the roots of Δ and no cancellation.

    Returns D = det Q_n[0:2] (R, K); with ``history`` also the Q_i (n, R, 4, 2K) and the
    R_i as (n, R, 3, K): r11, r12, r22 (the first is the identity).
    """
    R, K = lam.shape
    state = np.zeros((R, 4, 2 * K))
    state[:, 0, :K] = 1.0      # pass 1: y_1 = 1, θ_1 = 0
    state[:, 1, K:] = 1.0      # pass 2: y_1 = 0, θ_1 = 1
    m_lam = co["mT"] * np.concatenate([lam, lam], axis=1)
    mats = co["A"]
    if R == 1:
        state, m_lam, mats = state[0], m_lam[:, 0], mats[:, 0]
    hq = [state.copy()] if history else None
    one = np.ones(state.shape[:-2] + (K,))
    identity = np.stack([one, 0 * one, one], axis=-2)
    hr = [identity] if history else None
    for A, ml, ortho in zip(mats, m_lam, _orthonormalise_at(co, float(lam.max()))):
        state[..., 3, :] -= ml * state[..., 0, :]               # (4.34)
        state = A @ state                                       # (4.35)-(4.37)
        if not ortho:
            if history:
                hq.append(state.copy())
                hr.append(identity)
            continue
        a1, a2 = state[..., :K], state[..., K:]
        r11 = np.sqrt(np.einsum("...ik,...ik->...k", a1, a1))
        q1 = a1 / r11[..., None, :]
        r12 = np.einsum("...ik,...ik->...k", q1, a2)
        a2 = a2 - r12[..., None, :] * q1
        r22 = np.sqrt(np.einsum("...ik,...ik->...k", a2, a2))
        state = np.concatenate([q1, a2 / r22[..., None, :]], axis=-1)
        if history:
            hq.append(state.copy())
            hr.append(np.stack([r11, r12, r22], axis=-2))
    d = state[..., 0, :K] * state[..., 1, K:] - state[..., 0, K:] * state[..., 1, :K]
    if R == 1:
        d = d[None]
    if not history:
        return d
    q, r = np.stack(hq), np.stack(hr)
    if R == 1:
        q, r = q[:, None], r[:, None]
    return d, q, r


def _orthonormalise_at(co, lam_max, growth=4.0):
    """Stations after which :func:`_orthonormal_passes` orthonormalises (bool, (N,)).

    Between two orthonormalisations the passes grow by at most about e^``growth``: each
    section adds l_i(√(F_{i+1}/E_iI_i) + β_i), the exponent of the tension-stiffened and of the
    bending (β_i⁴ = m_iω²/(E_iI_i l_i)) solutions, at the largest trial ω² ``lam_max``.  So the
    two columns never drift apart by more than a few digits, at the cost of one
    Gram-Schmidt step every few stations instead of every one.  The last station is
    always included.
    """
    ln, m = co["l"][0], co["m"][0]
    ei = ln / co["e"][0]                       # e = l/EI
    f_next = np.max(co["tension"][..., 1:], axis=0)
    rate = ln * (np.sqrt(f_next / ei) + (m * max(lam_max, 0.0) / (ei * ln)) ** 0.25)
    out = np.zeros(ln.size, bool)
    acc = 0.0
    for i, x in enumerate(rate):
        acc += x
        if acc > growth:
            out[i], acc = True, 0.0
    out[-1] = True
    return out


def _attachment_values(lam, co):
    """y_n and θ_n of the two passes for trial ω² = ``lam`` (shape (R, K)).

    Returns an array (4, R, K): y_{n,1}, θ_{n,1}, y_{n,2}, θ_{n,2}.
    """
    K = lam.shape[1]
    state = _two_passes(lam, co)
    return np.stack([state[:, 0, :K], state[:, 1, :K], state[:, 0, K:], state[:, 1, K:]])


def myklestad_sequence(omega, masses, EI, lengths, rotor_speed=0.0, *, y1=1.0, theta1=0.0,
                       hub_radius=0.0):
    r"""One pass of the Myklestad sequence equations (4.33b)-(4.37) from the free end.

    Starting from y_1 = ``y1``, θ_1 = ``theta1`` and S_1 = M_1 = F_1 = 0 at the free end, the
    equations carry deflection, slope, moment and shear station by station to the attachment,
    for every trial frequency in ``omega`` at once.

    Parameters
    ----------
    omega : array_like
        Trial circular frequencies ω [rad/s], ≥ 0, any shape.
    masses, EI, lengths : array_like
        m_i [kg], E_iI_i [N m²], l_i [m] of stations/sections 1 ... N (free end first), > 0.
        A single EI or length applies to every section.
    rotor_speed : float, default 0
        Ω [rad/s], ≥ 0.
    y1, theta1 : float
        Starting deflection and slope at the free end.
    hub_radius : float, default 0
        Distance of the attachment from the rotation axis [m], ≥ 0.

    Returns
    -------
    MyklestadSequence
        y, θ, M, S and F at all n = N + 1 stations, shape ``omega.shape + (n,)``.
    """
    w = check_nonnegative("omega", omega)
    omega_r = float(check_nonnegative("rotor_speed", rotor_speed))
    tr = myklestad_transfer(masses, EI, lengths, omega_r, hub_radius)
    lam = w.reshape(-1) ** 2
    n = tr.masses.size + 1
    state = np.zeros((4, lam.size))
    state[0], state[1] = float(y1), float(theta1)
    hist = np.zeros((n, 4, lam.size))
    hist[0] = state
    for i, (A, m) in enumerate(zip(tr.matrices, tr.masses), start=1):
        state[3] -= m * lam * state[0]               # (4.34)
        state = A @ state                            # (4.35)-(4.37)
        hist[i] = state
    shape = w.shape + (n,)
    y, th, mom, sh = (np.moveaxis(hist[:, k], 0, -1).reshape(shape) for k in range(4))
    tension = np.broadcast_to(tr.tension, shape).copy()
    return MyklestadSequence(y, th, mom, sh, tension)


def myklestad_residual(omega, masses, EI, lengths, rotor_speed=0.0, hub_radius=0.0):
    r"""Deflection at the attachment of the combination with zero slope there, Eq. (4.38).

    .. math:: y_n = y_{n,1} - y_{n,2}\,\frac{\theta_{n,1}}{\theta_{n,2}}

    Pass 1 starts with (y_1, θ_1) = (1, 0), pass 2 with (0, 1).  The combination
    pass 1 - (θ_{n,1}/θ_{n,2}) pass 2 has zero slope at the attachment; its deflection there
    vanishes at a natural frequency.

    Note that (4.38) has poles where θ_{n,2} = 0, across which it changes sign without a root.
    :func:`myklestad_frequencies` therefore brackets the roots of the frequency determinant
    Δ = θ_{n,2}·y_n = y_{n,1}θ_{n,2} - y_{n,2}θ_{n,1}, which has the same roots and no poles.

    Parameters
    ----------
    omega : array_like
        Trial frequencies ω [rad/s], ≥ 0.
    masses, EI, lengths, rotor_speed, hub_radius
        As for :func:`myklestad_sequence`.

    Returns
    -------
    numpy.ndarray or float
        y_n [m per unit tip deflection], shape of ``omega``.
    """
    w = check_nonnegative("omega", omega)
    omega_r = float(check_nonnegative("rotor_speed", rotor_speed))
    co = myklestad_transfer(masses, EI, lengths, omega_r, hub_radius).coefficients
    y1, t1, y2, t2 = _attachment_values(w.reshape(1, -1) ** 2, co)
    with np.errstate(divide="ignore", invalid="ignore"):
        res = (y1 - y2 * t1 / t2).reshape(w.shape)
    return scalar_or_array(res)


# ----------------------------------------------------------------------------- root search
def _determinant(omega, co):
    """Frequency determinant Δ(ω) = y_{n,1}θ_{n,2} - y_{n,2}θ_{n,1}, for ``omega`` (R, K),
    divided by the positive growth of the passes (:func:`_orthonormal_passes`)."""
    return _orthonormal_passes(omega**2, co)


def _refine(det, brackets, rtol):
    """Natural frequencies (R, J) inside ``brackets`` of the determinant, by Illinois.

    ``det`` evaluates an (R, K) array of trial frequencies (row r at rotor speed r); each
    Illinois step evaluates one trial per unfinished bracket, in one call.  A bracket is done
    when its width is below ``rtol`` relative: the smooth determinant makes the secant point
    far closer to the root than that.
    """
    shape = brackets.lo.shape
    trial = 0.5 * (brackets.lo + brackets.hi)

    def f(x, sel):
        omega = trial.copy()
        omega.ravel()[sel] = x
        return det(omega).ravel()[sel]

    return illinois(f, brackets.lo.ravel(), brackets.hi.ravel(), brackets.f_lo.ravel(),
                    brackets.f_hi.ravel(), 200, ftol=0.0, rel_width=max(rtol, 4e-16)).reshape(shape)


def _initial_upper_bound(m, ei, ln, rotor_speed, n_modes):
    """A first guess of a frequency above mode n_modes: an equivalent uniform beam."""
    L = ln.sum()
    rho = m.sum() / L
    ei_eq = L / np.sum(ln / ei)                     # sections in series
    w0 = cantilever_beta_l(n_modes)[-1] ** 2 * np.sqrt(ei_eq / rho) / L**2
    k = n_modes
    return 1.5 * np.sqrt(w0**2 + 1.5 * k * (2 * k - 1) * rotor_speed**2)


def _node_counts(shapes):
    """Sign changes of the deflections at the masses (the last station is the clamp)."""
    s = np.signbit(shapes[..., :-1])
    return np.sum(s[..., 1:] != s[..., :-1], axis=-1)


def _solve(m, ei, ln, rotor_speed, n_modes, hub_radius, rtol, det=None, n_grid=None):
    """Frequencies (R, n_modes) and attachment values for rotor speeds ``rotor_speed`` (R,)."""
    if n_modes > m.size:
        raise ValueError(f"n_modes = {n_modes} but a beam of {m.size} lumped masses has only "
                         f"{m.size} natural frequencies; use more stations")
    co = myklestad_transfer(m, ei, ln, rotor_speed, hub_radius).coefficients
    if det is None:
        def det(omega):
            return _determinant(omega, co)
    upper = _initial_upper_bound(m, ei, ln, rotor_speed, n_modes)
    # One sweep of the grid and each refinement pass evaluate about a thousand trial
    # frequencies at once: few sequential sweeps over the stations, each fully vectorised.
    n_grid = max(1024, 64 * n_modes) if n_grid is None else n_grid
    for _refinement in range(4):
        t = np.linspace(0.0, 1.0, n_grid + 1)
        for _expansion in range(60):
            omega = upper[:, None] * t
            delta = det(omega)
            brackets = scan_brackets(omega, delta, n_modes)
            short = brackets.count < n_modes
            if not short.any():
                break
            upper = np.where(short, 2.0 * upper, upper)
        else:
            raise MyklestadConvergenceError(f"myklestad_frequencies: could not bracket {n_modes} natural "
                               f"frequencies below {upper.max():.3g} rad/s")
        freqs = _refine(det, brackets, rtol)
        shapes, slopes = _shapes(freqs, co)
        if np.array_equal(_node_counts(shapes), np.broadcast_to(np.arange(n_modes),
                                                                 freqs.shape)):
            return freqs, shapes, slopes
        n_grid *= 4   # a mode shape with the wrong number of nodes: a root was skipped
    raise MyklestadConvergenceError("myklestad_frequencies: could not separate the natural frequencies "
                       "(mode shapes do not have 0, 1, 2, ... nodes); check the input")


def _shapes(freqs, co):
    """Deflection and slope (R, J, n) at all stations, y_1 = 1, at frequencies (R, J)."""
    J = freqs.shape[1]
    _, q, r = _orthonormal_passes(freqs**2, co, history=True)   # (n, R, 4, 2J), (n, R, 3, J)
    # At the attachment the mode is the combination c of the two orthonormal columns with
    # zero deflection and slope: c ⟂ the row of Q_n[0:2] of larger norm (both rows are
    # parallel at a natural frequency).  Station i carries Q_i c_i with c_{i+1} = R_{i+1} c_i,
    # so c is carried back to the free end by the triangular R_i^{-1} (the growth of the
    # passes undone, not cancelled), and normalised to y_1 = 1 there.
    qy, qt = q[-1, :, 0], q[-1, :, 1]
    use_y = (qy[..., :J] ** 2 + qy[..., J:] ** 2) >= (qt[..., :J] ** 2 + qt[..., J:] ** 2)
    row = np.where(use_y[:, None], np.stack([qy[..., :J], qy[..., J:]], axis=1),
                   np.stack([qt[..., :J], qt[..., J:]], axis=1))       # (R, 2, J)
    c = np.stack([-row[:, 1], row[:, 0]], axis=1)                      # (R, 2, J)
    n = q.shape[0]
    cs = np.empty((n,) + c.shape)
    # R_i is the identity except after the stations that were orthonormalised
    ortho = np.flatnonzero(np.any(r[:, :, 1] != 0.0, axis=(1, 2))
                           | np.any(r[:, :, 0] != 1.0, axis=(1, 2)))
    end = n
    for i in ortho[::-1]:
        cs[i:end] = c
        r11, r12, r22 = r[i, :, 0], r[i, :, 1], r[i, :, 2]
        c1 = c[:, 1] / r22
        c = np.stack([(c[:, 0] - r12 * c1) / r11, c1], axis=1)
        end = i
    cs[:end] = c
    y = q[:, :, 0, :J] * cs[:, :, 0] + q[:, :, 0, J:] * cs[:, :, 1]    # (n, R, J)
    th = q[:, :, 1, :J] * cs[:, :, 0] + q[:, :, 1, J:] * cs[:, :, 1]
    with np.errstate(divide="ignore", invalid="ignore"):
        scale = 1.0 / y[0]
    y, th = y * scale, th * scale
    return np.moveaxis(y, 0, -1), np.moveaxis(th, 0, -1)


@implements("4.38", "Natural frequencies of the rotating lumped cantilever: the roots of the "
            "attachment condition (Myklestad)",
            r"y_n = y_{n,1} - y_{n,2}\,\frac{\theta_{n,1}}{\theta_{n,2}} = 0")
def myklestad_frequencies(masses, EI, lengths, rotor_speed=0.0, n_modes=3, *,
                          hub_radius=0.0, rtol=1e-12):
    r"""First natural frequencies of a rotating lumped cantilever by the Myklestad method.

    The sequence equations (4.33b)-(4.37) are evaluated for a grid of trial frequencies at
    once; the roots of the frequency determinant Δ = y_{n,1}θ_{n,2} - y_{n,2}θ_{n,1} (the
    condition (4.38) without its poles) are bracketed by its sign changes and refined by
    repeated subdivision.  If fewer than ``n_modes`` sign changes are found the search range
    is doubled; as a guard against two roots in one grid cell, the k-th mode shape must have
    k - 1 nodes (oscillation property of the cantilever), otherwise the grid is refined.  No
    frequency is skipped or reported twice.

    Parameters
    ----------
    masses : array_like
        Lumped masses m_1 ... m_N [kg], > 0, station 1 at the free end.
    EI : array_like
        Stiffness E_iI_i of section i (station i to i + 1) [N m²], > 0; scalar for all.
    lengths : array_like
        Section lengths l_i [m], > 0; scalar for all.  The last one reaches the attachment.
    rotor_speed : array_like, default 0
        Ω [rad/s], ≥ 0; an array gives one row of frequencies per rotor speed.
    n_modes : int, default 3
        Number of frequencies, 1 ≤ n_modes ≤ N.
    hub_radius : float, default 0
        Distance of the attachment from the rotation axis [m], ≥ 0.
    rtol : float, default 1e-12
        Relative width of the final brackets.

    Returns
    -------
    numpy.ndarray
        ω_1 < ω_2 < ... [rad/s], shape ``rotor_speed.shape + (n_modes,)``.

    Raises
    ------
    ValueError
        Bad input (names the parameter), n_modes larger than the number of masses, or more
        than :data:`MAX_MASSES` masses.
    MyklestadConvergenceError
        (a :class:`wecode.NoSolutionError`, so a ``RuntimeError``) if the requested number of
        modes cannot be bracketed or separated.

    Notes
    -----
    A lumped model of N masses has N frequencies, but only the lowest ones approximate the
    beam.  The two passes are orthonormalised every few stations, so that a high centrifugal
    tension (passes that grow like exp(∫√(F/EI) ds)) does not cancel in the determinant.  Use many
    more stations than modes (the discretisation error is discussed in the chapter: second
    order in the spacing without rotation, first order with it).
    """
    m, ei, ln = _beam_arrays(masses, EI, lengths)
    n = check_n_modes(n_modes)
    omega_r = check_nonnegative("rotor_speed", rotor_speed)
    r0 = float(check_nonnegative("hub_radius", hub_radius))
    rtol = float(check_positive("rtol", rtol))
    freqs = _solve(m, ei, ln, omega_r.reshape(-1), n, r0, rtol)[0]
    return freqs.reshape(omega_r.shape + (n,))


@dataclasses.dataclass(frozen=True)
class MyklestadModes:
    """Natural frequencies and mode shapes from :func:`myklestad_modes`."""

    frequencies: np.ndarray  #: ω_k [rad/s], shape ``rotor_speed.shape + (n_modes,)``
    radius: np.ndarray       #: x_i, distance of station i from the rotation axis [m], (n,)
    deflection: np.ndarray   #: y_i of mode k, 1 at station 1: ``... + (n_modes, n)``
    slope: np.ndarray        #: θ_i = dy/ds, s towards the attachment [1/m], same shape


def myklestad_modes(masses, EI, lengths, rotor_speed=0.0, n_modes=3, *, hub_radius=0.0,
                    rtol=1e-12):
    """Natural frequencies and mode shapes of a rotating lumped cantilever (Myklestad).

    Same method and parameters as :func:`myklestad_frequencies`.  Each mode shape is the
    combination of the two passes with zero slope at the attachment, normalised to a
    deflection of 1 at the free end (station 1), as the book normalises (4.29).

    Returns
    -------
    MyklestadModes
        ``frequencies``, ``radius`` of the stations, ``deflection`` and ``slope`` at the
        stations (station 1, the free end, first; the last station is the attachment).
    """
    freqs = myklestad_frequencies(masses, EI, lengths, rotor_speed, n_modes,
                                  hub_radius=hub_radius, rtol=rtol)
    tr = myklestad_transfer(masses, EI, lengths, np.reshape(rotor_speed, -1), hub_radius)
    n = freqs.shape[-1]
    y, th = _shapes(freqs.reshape(-1, n), tr.coefficients)
    shape = freqs.shape[:-1]
    ln, r0 = tr.coefficients["l"][0], float(hub_radius)
    return MyklestadModes(freqs.reshape(shape + (n,)), station_radii(ln, r0),
                          y.reshape(shape + y.shape[1:]), th.reshape(shape + th.shape[1:]))
