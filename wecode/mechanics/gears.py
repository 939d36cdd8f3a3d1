"""Section 4.3.1.4: gears, gear ratios and geared systems referred to one shaft (Eqs. 4.10-4.11).

An ideal gear pair passes power without loss, so torque and speed change in inverse proportion,
and the speeds are in inverse proportion to the numbers of teeth.  A geared chain of shafts and
inertias (Figure 4.1 of the book) can be replaced by an equivalent chain on one shaft
(Figure 4.2) by multiplying the stiffnesses and inertias of the geared shaft by n², where n is
the speed ratio of that shaft to the reference shaft; the factor follows from equal kinetic
energy (inertias) and equal strain energy (stiffnesses), see
:func:`wecode.derivations.geared_system_referral`.

References
----------
Manwell, J. F., McGowan, J. G., Rogers, A. L. (2009) *Wind Energy Explained: Theory, Design
and Application*, 2nd ed., Wiley, Section 4.3.1.4.

Thomson, W. T., Dahleh, M. D. (1997) *Theory of Vibration with Applications*, 5th ed.,
Prentice Hall.
"""
from __future__ import annotations

import numpy as np

from .._registry import implements
from .._validation import as_float_array, broadcast, check_positive, scalar_or_array

__all__ = ["gear_output_torque", "gear_output_speed", "refer_to_shaft",
           "geared_system_natural_frequency"]


def _gear_output_torque(q1, s1, s2):
    """Kernel of (4.10), unchecked (see :func:`gear_output_torque`)."""
    return q1 * s1 / s2


@implements("4.10", "Power through an ideal gear pair: torque times speed is conserved",
            r"Q_1\,\Omega_1 = Q_2\,\Omega_2", kernel=_gear_output_torque)
def gear_output_torque(torque_1, speed_1, speed_2):
    r"""Torque on shaft 2 of an ideal (lossless) gear pair, from Eq. (4.10).

    Parameters
    ----------
    torque_1 : array_like
        Torque on shaft 1, Q₁ [N·m].
    speed_1, speed_2 : array_like
        Rotational speeds Ω₁ and Ω₂ of the two shafts [rad/s or rpm, the same unit], > 0.

    Returns
    -------
    numpy.ndarray or float
        Q₂ [N·m].  Going from a slow rotor shaft to a fast generator shaft the torque drops.
    """
    q1 = as_float_array("torque_1", torque_1)
    s1 = check_positive("speed_1", speed_1)
    s2 = check_positive("speed_2", speed_2)
    q1, s1, s2 = broadcast(torque_1=q1, speed_1=s1, speed_2=s2)
    return scalar_or_array(_gear_output_torque(q1, s1, s2))


def _gear_output_speed(s1, n1, n2):
    """Kernel of (4.11), unchecked (see :func:`gear_output_speed`)."""
    return s1 * n1 / n2


@implements("4.11", "Speed ratio of two gears from their numbers of teeth",
            r"\Omega_1/\Omega_2 = N_2/N_1", kernel=_gear_output_speed)
def gear_output_speed(speed_1, teeth_1, teeth_2):
    r"""Speed of gear 2 meshing with gear 1, from Eq. (4.11).

    Parameters
    ----------
    speed_1 : array_like
        Speed of gear 1, Ω₁ [rad/s or rpm].
    teeth_1, teeth_2 : array_like
        Numbers of teeth N₁ and N₂ (or pitch diameters, to which they are proportional), > 0.

    Returns
    -------
    numpy.ndarray or float
        Ω₂, in the unit of ``speed_1`` (magnitude; a single mesh reverses the direction).
    """
    s1 = as_float_array("speed_1", speed_1)
    n1 = check_positive("teeth_1", teeth_1)
    n2 = check_positive("teeth_2", teeth_2)
    s1, n1, n2 = broadcast(speed_1=s1, teeth_1=n1, teeth_2=n2)
    return scalar_or_array(_gear_output_speed(s1, n1, n2))


def refer_to_shaft(value, speed_ratio):
    r"""Refer a stiffness or an inertia on a geared shaft to the reference shaft (Figure 4.2).

    .. math:: K_{\mathrm{eq}} &= n^2 K, \qquad J_{\mathrm{eq}} = n^2 J, \\
              n &= \frac{\Omega_{\text{geared shaft}}}{\Omega_{\text{reference shaft}}}

    The equivalent value stores the same energy at the reference shaft's speed (or twist):
    ½J(nΩ)² = ½(n²J)Ω², ½K(nθ)² = ½(n²K)θ².  Shafts are taken as massless and the gears as
    rigid and without inertia, as in the book.

    Parameters
    ----------
    value : array_like
        Torsional stiffness K [N·m/rad] or polar inertia J [kg·m²] on the geared shaft, > 0.
    speed_ratio : array_like
        n = Ω_geared/Ω_reference [-], > 0.  For a gearbox with ratio 1:n from the rotor to the
        generator, the generator's inertia referred to the rotor shaft is n²J_generator.

    Returns
    -------
    numpy.ndarray or float
        n² × value, in the unit of ``value``.
    """
    v = check_positive("value", value)
    n = check_positive("speed_ratio", speed_ratio)
    v, n = broadcast(value=v, speed_ratio=n)
    return scalar_or_array(n**2 * v)


def geared_system_natural_frequency(inertia_1, stiffness_1, stiffness_2, inertia_2,
                                    speed_ratio):
    r"""Torsional natural frequency of the geared system of Figure 4.1.

    Inertia J₁ on shaft 1 (stiffness K₁) drives gear 1; gear 2, turning n times as fast, drives
    inertia J₂ through shaft 2 (stiffness K₂).  Referred to shaft 1 (Figure 4.2), the system
    is J₁ and n²J₂ joined by K₁ and n²K₂ in series, a free-free two-inertia system with one
    rigid-body mode (ω = 0) and one vibration mode at

    .. math:: \omega^2 &= K_{\mathrm{eq}}\left(\frac{1}{J_1} + \frac{1}{n^2 J_2}\right), \\
              K_{\mathrm{eq}} &= \frac{K_1\,n^2K_2}{K_1 + n^2K_2}

    Parameters
    ----------
    inertia_1, inertia_2 : array_like
        J₁, J₂ [kg·m²], > 0.
    stiffness_1, stiffness_2 : array_like
        K₁, K₂ [N·m/rad], > 0.
    speed_ratio : array_like
        n = Ω₂/Ω₁ [-], > 0.

    Returns
    -------
    numpy.ndarray or float
        ω [rad/s] (the same in either shaft's coordinates: a frequency does not depend on
        where it is observed).
    """
    j1 = check_positive("inertia_1", inertia_1)
    k1 = check_positive("stiffness_1", stiffness_1)
    k2 = check_positive("stiffness_2", stiffness_2)
    j2 = check_positive("inertia_2", inertia_2)
    n = check_positive("speed_ratio", speed_ratio)
    j1, k1, k2, j2, n = broadcast(inertia_1=j1, stiffness_1=k1, stiffness_2=k2,
                                  inertia_2=j2, speed_ratio=n)
    k2_eq = refer_to_shaft(k2, n)
    j2_eq = refer_to_shaft(j2, n)
    k_series = k1 * k2_eq / (k1 + k2_eq)
    return scalar_or_array(np.sqrt(k_series * (1.0 / j1 + 1.0 / j2_eq)))
