"""Aerodynamics of horizontal axis wind turbine rotors: Sections 3.10-3.13 of the book.

Section 3.13 (NREL Phase VI comparison): Viterna-Corrigan extrapolation, the packaged rotor and
measurements; the rotor's dimensional outputs are ``Rotor.operating_point``.
"""
# Plain imports: the names of the topic's modules are the topic's API, wecode.hawt.<name>
# (issue 20).  A name added to a module's __all__ is added here too (tests/test_api_reference.py).
from .drag_and_blade_number import (wilson_max_power_coefficient, ideal_max_power_coefficient,
                                    ideal_rotor_induction, WILSON_VALIDITY, BETZ_LIMIT)
from .airfoil import (Airfoil, LinearAirfoil, DesignPoint, check_polar, linear_lift_coefficient,
                      quadratic_drag_coefficient, naca4415_wf1_airfoil)
from .design import (local_speed_ratio, optimum_relative_wind_angle, optimum_chord,
                     twist_from_section_pitch_deg, section_pitch_deg, linear_chord,
                     linear_twist_deg, optimum_blade, OptimumBlade, LinearBlade, linearize_blade,
                     suggested_blade_number, element_midpoints, RotorDesign, design_rotor)
from .bem import (local_solidity, required_lift_coefficient, relative_wind_angle_deg,
                  tip_loss_factor, axial_induction_final, initial_axial_induction,
                  initial_angular_induction, relative_wind_angle_from_induction,
                  angle_of_attack_deg, local_thrust_coefficient, axial_induction,
                  axial_induction_high_thrust, angular_induction, power_coefficient,
                  equal_element_local_speed_ratio_step, power_coefficient_equal_elements, Rotor,
                  BEMSolution, OperatingPoint, HIGH_THRUST_SWITCH, method1_graphical_solution,
                  BEMConvergenceError, MAX_TSR)
from .simplified import (small_angle_d1, small_angle_d2, simplified_q1, simplified_q2,
                         simplified_q3, simplified_angle_of_attack,
                         simplified_required_lift_coefficient, simplified_element)
from .viterna import viterna_cd_max, viterna_coefficients, viterna_lift_drag, extend_polar_viterna
from .phase_vi import (POLAR_TREATMENTS, phase_vi_data_path, read_polar_csv, nrel_phase_vi_facts,
                       nrel_phase_vi_blade, nrel_phase_vi_polar, nrel_phase_vi_airfoil,
                       s809_airfoil, nrel_phase_vi_airfoils, nrel_phase_vi, nrel_phase_vi_measured,
                       unsteady_time_scales, PHASE_VI_MODELS, BOOK_SPREAD_7MS_PERCENT,
                       phase_vi_predictions, phase_vi_comparison)

#: The book's sections this topic implements: (first, last equation, section, title).
SECTIONS = (
    ("3.110", "3.116", "3.10.1.2", "Define the blade shape"),
    ("3.117", "3.136", "3.10.1.3", "Calculate rotor performance and modify blade design"),
    ("3.137", "3.144", "3.11", "Simplified HAWT rotor performance calculation procedure"),
    ("3.145", "3.145", "3.12", "Effect of drag and blade number on optimum performance"),
)
#: Its modules of wecode.derivations.
DERIVATIONS = ("betz", "simplified_method")

__all__ = ["wilson_max_power_coefficient", "ideal_max_power_coefficient", "ideal_rotor_induction",
           "WILSON_VALIDITY", "BETZ_LIMIT", "Airfoil", "LinearAirfoil", "DesignPoint",
           "check_polar", "linear_lift_coefficient", "quadratic_drag_coefficient",
           "naca4415_wf1_airfoil", "local_speed_ratio", "optimum_relative_wind_angle",
           "optimum_chord", "twist_from_section_pitch_deg", "section_pitch_deg", "linear_chord",
           "linear_twist_deg", "optimum_blade", "OptimumBlade", "LinearBlade", "linearize_blade", "TABLE_3_4",
           "suggested_blade_number", "element_midpoints", "RotorDesign", "design_rotor",
           "local_solidity", "required_lift_coefficient", "relative_wind_angle_deg",
           "tip_loss_factor", "axial_induction_final", "initial_axial_induction",
           "initial_angular_induction", "relative_wind_angle_from_induction",
           "angle_of_attack_deg", "local_thrust_coefficient", "axial_induction",
           "axial_induction_high_thrust", "angular_induction", "power_coefficient",
           "equal_element_local_speed_ratio_step", "power_coefficient_equal_elements", "Rotor",
           "BEMSolution", "OperatingPoint", "HIGH_THRUST_SWITCH", "method1_graphical_solution",
           "BEMConvergenceError", "MAX_TSR",
           "small_angle_d1", "small_angle_d2", "simplified_q1", "simplified_q2", "simplified_q3",
           "simplified_angle_of_attack", "simplified_required_lift_coefficient",
           "simplified_element", "viterna_cd_max", "viterna_coefficients", "viterna_lift_drag",
           "extend_polar_viterna", "POLAR_TREATMENTS", "phase_vi_data_path", "read_polar_csv",
           "nrel_phase_vi_facts", "nrel_phase_vi_blade", "nrel_phase_vi_polar",
           "nrel_phase_vi_airfoil", "s809_airfoil", "nrel_phase_vi_airfoils", "nrel_phase_vi",
           "nrel_phase_vi_measured", "unsteady_time_scales", "PHASE_VI_MODELS",
           "BOOK_SPREAD_7MS_PERCENT", "phase_vi_predictions", "phase_vi_comparison"]


def __getattr__(name):
    # TABLE_3_4 is a pandas DataFrame made on first use (wecode.hawt.design.__getattr__)
    if name == "TABLE_3_4":
        from . import design
        return getattr(design, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
