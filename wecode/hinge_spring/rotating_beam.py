r"""Flap natural frequencies of a rotating uniform cantilever by the Rayleigh–Ritz method.

An independent reference for the hinge–spring model (Section 4.4.2): a uniform Euler–Bernoulli
blade of bending stiffness EI, mass per unit length μ and length L, clamped at the hub radius
r₀ and rotating at Ω, flapping out of the plane of rotation.  Its strain energy includes the
work of the centrifugal tension T(x) = μΩ²[r₀(L − x) + (L² − x²)/2] (x from the root):

.. math::

    K_{ij} = \int_0^L EI\,\phi_i''\phi_j''\,dx + \int_0^L T(x)\,\phi_i'\phi_j'\,dx, \qquad
    M_{ij} = \int_0^L \mu\,\phi_i\phi_j\,dx ,

with the admissible functions φ_k = (x/L)^{k+1}, k = 1 … n (zero deflection and slope at the
root).  The integrals are done exactly by Gauss–Legendre quadrature and the eigenvalue problem
K q = ω² M q is solved for all rotor speeds at once.  Rayleigh–Ritz frequencies are upper
bounds that converge quickly from above; eight terms give the first frequency to better than
1e-8 relative.
"""
from __future__ import annotations

import numpy as np

from .._validation import check_count, check_nonnegative, check_positive

__all__ = ["rotating_cantilever_flap_frequencies"]


def rotating_cantilever_flap_frequencies(EI, mass_per_length, length, rotor_speed, *,
                                         hub_radius=0.0, n_modes=1, n_terms=8):
    """Flap natural frequencies of a rotating uniform cantilever blade (Rayleigh–Ritz).

    Parameters
    ----------
    EI : float
        Flapwise bending stiffness EI [N m²], > 0.
    mass_per_length : float
        μ [kg/m], > 0.
    length : float
        Blade length L [m], > 0.
    rotor_speed : array_like
        Ω [rad/s], ≥ 0.
    hub_radius : float, default 0
        Radius of the blade root from the rotor axis r₀ [m], ≥ 0.
    n_modes : int, default 1
        Number of frequencies returned (lowest first), ≤ ``n_terms``.
    n_terms : int, default 8
        Number of polynomial admissible functions, 2-10 (the monomial basis's mass matrix is
        too ill-conditioned for a Cholesky factor beyond 10 with numpy 1.26).

    Returns
    -------
    numpy.ndarray
        Natural frequencies [rad/s], shape ``np.shape(rotor_speed) + (n_modes,)``.
    """
    ei = float(check_positive("EI", EI))
    mu = float(check_positive("mass_per_length", mass_per_length))
    big_l = float(check_positive("length", length))
    r0 = float(check_nonnegative("hub_radius", hub_radius))
    omega = check_nonnegative("rotor_speed", rotor_speed)
    n = check_count("n_terms", n_terms, 2, 10)
    n_modes = check_count("n_modes", n_modes, 1, n)
    xg, wg = np.polynomial.legendre.leggauss(n + 4)
    x = 0.5 * big_l * (xg + 1.0)
    w = 0.5 * big_l * wg
    k = np.arange(2, n + 2)[:, None]                 # exponents 2 .. n+1
    xi = x / big_l
    phi = xi**k
    dphi = k * xi ** (k - 1) / big_l
    ddphi = k * (k - 1) * xi ** (k - 2) / big_l**2
    stiff = ei * (ddphi * w) @ ddphi.T
    tension = mu * (r0 * (big_l - x) + 0.5 * (big_l**2 - x**2))   # per Ω²
    geom = (dphi * w * tension) @ dphi.T
    mass = mu * (phi * w) @ phi.T
    chol = np.linalg.cholesky(mass)
    inv = np.linalg.inv(chol)
    a = inv @ (stiff[None] + omega.reshape(-1, 1, 1) ** 2 * geom[None]) @ inv.T
    lam = np.linalg.eigvalsh(0.5 * (a + np.swapaxes(a, -1, -2)))[:, : int(n_modes)]
    return np.sqrt(lam).reshape(omega.shape + (int(n_modes),))
