"""An independent check of the Myklestad method: a finite-element rotating beam.

Euler-Bernoulli beam elements with cubic Hermite shape functions (deflection and slope at each
node), the consistent mass matrix, and the geometric stiffness of the centrifugal tension,
K_G = ∫ T(r) N'ᵀN' dr, integrated by Gauss quadrature with the exact tension
T(r) = Ω² ∫_r^R ρ̃ r' dr' of piecewise-uniform elements.  The generalised eigenproblem
K φ = ω² M φ is solved with the root clamped.  Flapwise (out-of-plane) bending, as in the
Myklestad model of Section 4.3.2.2.

References
----------
Przemieniecki, J. S. (1968) *Theory of Matrix Structural Analysis*, McGraw-Hill (beam element
and geometric stiffness matrices).

Wright, A. D., Smith, C. E., Thresher, R. W., Wang, J. L. C. (1982) Vibration modes of
centrifugally stiffened beams. *J. Applied Mechanics* 49, 197-202.
"""
from __future__ import annotations

import numpy as np
from .._lazy import lazy_module
from .._validation import check_nonnegative, check_positive, check_same_length
from .._validation import check_count
from ._common import check_n_modes

linalg = lazy_module("scipy.linalg")  # imported at first use

__all__ = ["fem_beam_frequencies"]


def fem_beam_frequencies(EI, mass_per_length, length, *, n_elements=20, rotor_speed=0.0,
                         n_modes=3, hub_radius=0.0):
    """Flapwise natural frequencies of a rotating cantilever by finite elements, in rad/s.

    Parameters
    ----------
    EI : float or array_like
        Bending stiffness [N m²], > 0: one value, or one per element (root first).
    mass_per_length : float or array_like
        ρ̃ [kg/m], > 0: one value, or one per element (root first).
    length : float
        Beam length L [m], > 0.
    n_elements : int, default 20
        Number of equal elements (ignored where EI or ρ̃ give one value per element).
    rotor_speed : float, default 0
        Ω [rad/s], ≥ 0, about an axis through the root (or ``hub_radius`` inboard of it).
    n_modes : int, default 3
        Number of frequencies, 1 ≤ n_modes ≤ 2 n_elements.
    hub_radius : float, default 0
        Distance of the root from the rotation axis [m], ≥ 0.

    Returns
    -------
    numpy.ndarray
        ω_1 ... ω_n [rad/s], increasing.
    """
    ei = np.atleast_1d(check_positive("EI", EI))
    rho = np.atleast_1d(check_positive("mass_per_length", mass_per_length))
    L = float(check_positive("length", length))
    ne = max(ei.size, rho.size, check_count("n_elements", n_elements, 1) if ei.size == rho.size == 1 else 1)
    ei = np.full(ne, ei[0]) if ei.size == 1 else ei
    rho = np.full(ne, rho[0]) if rho.size == 1 else rho
    check_same_length(EI=ei, mass_per_length=rho)
    n = check_n_modes(n_modes)
    if n > 2 * ne:
        raise ValueError(f"n_modes = {n} exceeds the {2 * ne} degrees of freedom")
    om = float(check_nonnegative("rotor_speed", rotor_speed))
    r0 = float(check_nonnegative("hub_radius", hub_radius))

    h = L / ne
    nodes = r0 + h * np.arange(ne + 1)
    # Outboard part of the tension at each element's outer node, then T(r) inside it.
    seg = rho * (nodes[1:] ** 2 - nodes[:-1] ** 2) / 2.0
    outboard = np.concatenate([np.cumsum(seg[::-1])[::-1][1:], [0.0]])

    g, w = np.polynomial.legendre.leggauss(4)
    xi = 0.5 * (g + 1.0)                                   # Gauss points in [0, 1]
    wq = 0.5 * w
    r = nodes[:-1, None] + h * xi                          # (ne, 4)
    tension = om**2 * (rho[:, None] * (nodes[1:, None] ** 2 - r**2) / 2.0 + outboard[:, None])
    dN = np.stack([(-6 * xi + 6 * xi**2) / h, (1 - 4 * xi + 3 * xi**2),
                   (6 * xi - 6 * xi**2) / h, (-2 * xi + 3 * xi**2)], axis=-1)   # (4 pts, 4)
    kg = np.einsum("eq,q,qa,qb->eab", tension, wq, dN, dN) * h

    k0 = np.array([[12, 6 * h, -12, 6 * h], [6 * h, 4 * h * h, -6 * h, 2 * h * h],
                   [-12, -6 * h, 12, -6 * h], [6 * h, 2 * h * h, -6 * h, 4 * h * h]]) / h**3
    m0 = np.array([[156, 22 * h, 54, -13 * h], [22 * h, 4 * h * h, 13 * h, -3 * h * h],
                   [54, 13 * h, 156, -22 * h], [-13 * h, -3 * h * h, -22 * h, 4 * h * h]]) * h / 420
    ke = ei[:, None, None] * k0 + kg
    me = rho[:, None, None] * m0

    ndof = 2 * (ne + 1)
    dofs = 2 * np.arange(ne)[:, None] + np.arange(4)       # (ne, 4)
    K = np.zeros((ndof, ndof))
    M = np.zeros((ndof, ndof))
    rows = np.broadcast_to(dofs[:, :, None], ke.shape)
    cols = np.broadcast_to(dofs[:, None, :], ke.shape)
    np.add.at(K, (rows, cols), ke)
    np.add.at(M, (rows, cols), me)
    free = slice(2, None)                                  # root clamped: w = w' = 0
    vals = linalg.eigh(K[free, free], M[free, free], eigvals_only=True,
                       subset_by_index=[0, n - 1])
    return np.sqrt(vals)
