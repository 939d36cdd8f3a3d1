"""The names that left ``wecode``'s namespace (issue 20), and where they live now.

Until release 0.1.0 ``wecode`` re-exported every topic's public names (188 of them).  The topic
modules are the API now (``wecode.hawt.Rotor``, ``wecode.beams.myklestad_frequencies``); the old
spellings ``wecode.<name>`` keep working for one release and warn with
:class:`DeprecationWarning` naming the new one (``wecode.__getattr__``).  CHANGELOG.md lists
them.  A plain table, read only when an old name is looked up.
"""
from __future__ import annotations

__all__ = ["MOVED"]

#: Old top-level name -> its new spelling, relative to ``wecode`` ("module.name").
MOVED: dict[str, str] = {}
for _name in ("check_polar", "linear_lift_coefficient", "quadratic_drag_coefficient"):
    MOVED[_name] = f"airfoils.{_name}"
for _name in ("wilson_max_power_coefficient", "ideal_max_power_coefficient",
              "ideal_rotor_induction", "WILSON_VALIDITY", "naca4415_wf1_airfoil",
              "local_speed_ratio", "optimum_relative_wind_angle", "optimum_chord",
              "twist_from_section_pitch_deg", "section_pitch_deg", "linear_chord",
              "linear_twist_deg", "optimum_blade", "LinearBlade", "linearize_blade", "TABLE_3_4",
              "suggested_blade_number", "element_midpoints", "RotorDesign", "design_rotor",
              "local_solidity", "required_lift_coefficient", "relative_wind_angle_deg",
              "tip_loss_factor", "axial_induction_final", "initial_axial_induction",
              "initial_angular_induction", "relative_wind_angle_from_induction",
              "angle_of_attack_deg", "local_thrust_coefficient", "axial_induction",
              "axial_induction_high_thrust", "angular_induction", "power_coefficient",
              "equal_element_local_speed_ratio_step", "power_coefficient_equal_elements", "Rotor",
              "BEMSolution", "OperatingPoint", "HIGH_THRUST_SWITCH", "method1_graphical_solution",
              "small_angle_d1", "small_angle_d2", "simplified_q1", "simplified_q2",
              "simplified_q3", "simplified_angle_of_attack",
              "simplified_required_lift_coefficient", "simplified_element", "viterna_cd_max",
              "viterna_coefficients", "viterna_lift_drag", "extend_polar_viterna",
              "POLAR_TREATMENTS", "phase_vi_data_path", "read_polar_csv", "nrel_phase_vi_facts",
              "nrel_phase_vi_blade", "nrel_phase_vi_polar", "nrel_phase_vi_airfoil",
              "s809_airfoil", "nrel_phase_vi_airfoils", "nrel_phase_vi", "nrel_phase_vi_measured",
              "unsteady_time_scales", "PHASE_VI_MODELS", "BOOK_SPREAD_7MS_PERCENT",
              "phase_vi_predictions", "phase_vi_comparison"):
    MOVED[_name] = f"hawt.{_name}"
for _name in ("uniform_load_bending_moment", "max_bending_moment_uniform_load",
              "max_bending_stress", "angular_momentum", "net_moment_from_momentum",
              "angular_acceleration", "rotational_kinetic_energy", "rotational_power",
              "gear_output_torque", "gear_output_speed", "refer_to_shaft",
              "geared_system_natural_frequency", "gyroscopic_moment", "precession_rate",
              "gyroscopic_moment_vector"):
    MOVED[_name] = f"mechanics.{_name}"
for _name in ("undamped_natural_frequency", "spring_mass_acceleration", "undamped_free_response",
              "harmonic_motion", "free_vibration_amplitude", "free_vibration_phase",
              "critical_damping", "damping_ratio", "damped_natural_frequency",
              "damped_free_amplitude_phase", "damped_free_response", "amplitude_ratio",
              "phase_angle", "forced_response", "torsional_acceleration",
              "torsional_natural_frequency", "torsional_free_response"):
    MOVED[_name] = f"vibrations.{_name}"
for _name in ("cantilever_frequency_equation", "cantilever_beta_l", "cantilever_mode_shape",
              "beam_frequency_parameter", "cantilever_frequencies", "BOOK_BETA_L_SQUARED",
              "uniform_beam_stations", "tapered_beam_stations", "station_radii",
              "centrifugal_tension", "myklestad_transfer", "MyklestadTransfer",
              "myklestad_sequence", "MyklestadSequence", "myklestad_residual",
              "myklestad_frequencies", "myklestad_modes", "MyklestadModes",
              "fem_beam_frequencies", "rotating_uniform_beam_reference"):
    MOVED[_name] = f"beams.{_name}"
for _name in ("IDEAL_THRUST_COEFFICIENT", "IDEAL_POWER_COEFFICIENT", "rotor_thrust",
              "root_flap_moment", "root_flap_moment_integral", "root_flap_stress",
              "root_flap_shear", "ideal_rotor_torque", "torque_coefficient",
              "torque_from_coefficient", "root_edgewise_moment",
              "ideal_tangential_force_per_length", "root_edgewise_shear", "ideal_rotor_loads"):
    MOVED[_name] = f"loads.{_name}"
for _name in ("nonrotating_flap_frequency", "flap_inertia", "uniform_blade_flap_inertia",
              "uniform_blade_elements", "centrifugal_flap_moment", "rotating_flap_frequency",
              "rotational_stiffening_ratio", "hinge_offset_from_ratio", "hinge_offset",
              "flap_spring_constant", "offset_term", "gravity_term", "flap_acceleration",
              "flap_acceleration_nonlinear", "centrifugal_force", "centrifugal_moment",
              "gravity_force", "gravity_moment", "spring_moment", "inertial_moment",
              "flap_moment_sum", "first_mass_moment", "yaw_gyroscopic_moment",
              "HingeSpringConstants", "hinge_spring_constants", "FlapResponse",
              "simulate_flapping", "rotating_cantilever_flap_frequencies"):
    MOVED[_name] = f"hinge_spring.{_name}"
# renamed before (deprecated aliases at the top level): the new name in its topic module
MOVED.update({
    "twist_from_section_pitch": "hawt.twist_from_section_pitch_deg",
    "section_pitch": "hawt.section_pitch_deg",
    "linear_twist": "hawt.linear_twist_deg",
    "relative_wind_angle": "hawt.relative_wind_angle_deg",
    "angle_of_attack": "hawt.angle_of_attack_deg",
    "rotor_torque": "loads.torque_from_coefficient",
})
del _name
