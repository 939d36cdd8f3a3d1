"""Aerodynamics of vertical axis wind turbines: Section 3.14 of the book.

The straight-blade rotor of de Vries's single stream tube analysis (3.146)-(3.164), its high
tip speed ratio closed forms (3.165)-(3.174), and the multiple stream tube theory
(3.175)-(3.178).  Entry points: :func:`single_streamtube` and :func:`multiple_streamtube`,
vectorised over the tip speed ratio; airfoils are any object with ``cl(alpha_deg)`` and
``cd(alpha_deg)`` (:class:`wecode.airfoils.AirfoilLike`): the table ``wecode.Airfoil`` and the
linear fit ``wecode.LinearAirfoil`` of :mod:`wecode.airfoils`, or :class:`SymmetricLinearAirfoil`
(a ``LinearAirfoil`` with C_l,0 = 0 and optional stall).
"""
# Plain imports: the names of the topic's modules are the topic's API, wecode.vawt.<name>
# (issue 20).  A name added to a module's __all__ is added here too (tests/test_api_reference.py).
from .airfoils import (SymmetricLinearAirfoil, symmetric_lift_coefficient,
                       constant_drag_coefficient, linearize_airfoil, check_airfoil)
from .single_tube import (relative_velocity, relative_velocity_ratio,
                          relative_velocity_ratio_high_tsr, angle_of_attack,
                          angle_of_attack_high_tsr, velocity_change,
                          streamwise_force_from_momentum, mass_flow_per_height,
                          momentum_streamwise_force, blade_element_streamwise_force,
                          blade_element_induction_term, induction_from_y, tsr_from_y, mean_power,
                          tangential_force_per_length, torque_from_tangential_force,
                          straight_blade_power, power_coefficient_from_power,
                          single_streamtube_power_coefficient, single_streamtube, StreamtubeResult,
                          NoMomentumSolutionError, AIR_DENSITY, DEFAULT_N_AZIMUTH)
from .closed_forms import (small_angle_induction_integral, expanded_induction_integral,
                           reduced_induction_integral, induction_closed_form, high_tsr_induction,
                           small_angle_power_coefficient, high_tsr_power_coefficient,
                           closed_form_optimum, closed_form_performance, ClosedFormOptimum,
                           ClosedFormPerformance, LINEAR_LIFT_TOLERANCE)
from .multiple_tube import (streamtube_momentum_force, streamtube_blade_force,
                            blade_pass_force_estimate, streamtube_induction_term,
                            multiple_streamtube, tube_azimuths, DEFAULT_N_TUBES)
from .sandia import (SandiaDarrieus, sandia_5m_darrieus, NACA0015_STAND_IN, SandiaComparison,
                     compare_with_sandia)

#: The book's sections this topic implements: (first, last equation, section, title).
SECTIONS = (
    ("3.146", "3.174", "3.14.2.1", "Single stream tube analysis"),
    ("3.175", "3.178", "3.14.2.2", "Multiple stream tube momentum theory"),
)
#: Its modules of wecode.derivations.
DERIVATIONS = ("vawt",)

__all__ = ["SymmetricLinearAirfoil", "symmetric_lift_coefficient", "constant_drag_coefficient",
           "linearize_airfoil", "check_airfoil", "relative_velocity", "relative_velocity_ratio",
           "relative_velocity_ratio_high_tsr", "angle_of_attack", "angle_of_attack_high_tsr",
           "velocity_change", "streamwise_force_from_momentum", "mass_flow_per_height",
           "momentum_streamwise_force", "blade_element_streamwise_force",
           "blade_element_induction_term", "induction_from_y", "tsr_from_y", "mean_power",
           "tangential_force_per_length", "torque_from_tangential_force", "straight_blade_power",
           "power_coefficient_from_power", "single_streamtube_power_coefficient",
           "single_streamtube", "StreamtubeResult", "NoMomentumSolutionError", "AIR_DENSITY",
           "DEFAULT_N_AZIMUTH", "small_angle_induction_integral", "expanded_induction_integral",
           "reduced_induction_integral", "induction_closed_form", "high_tsr_induction",
           "small_angle_power_coefficient", "high_tsr_power_coefficient", "closed_form_optimum",
           "closed_form_performance", "ClosedFormOptimum", "ClosedFormPerformance",
           "LINEAR_LIFT_TOLERANCE", "streamtube_momentum_force", "streamtube_blade_force",
           "blade_pass_force_estimate", "streamtube_induction_term", "multiple_streamtube",
           "tube_azimuths", "DEFAULT_N_TUBES", "SandiaDarrieus", "sandia_5m_darrieus",
           "NACA0015_STAND_IN", "SandiaComparison", "compare_with_sandia"]

