"""The Myklestad, FEM, flap-model, loads, vibration and mechanics results that the book prints
(tests/data/pkg_snapshot.npz).

``python tests/pkg_snapshot_cases.py`` writes the snapshot from the package as it is;
``tests/test_pkg_snapshot.py`` recomputes every case and compares to 1e-12 relative.  The
snapshot was written from ``main`` (commit 079bde3) before the solvers outside hawt/vawt were
moved onto the registered kernels and the top-level names were cut (issue 20), so it pins the
answers of the code as it was.  Each case repeats a computation of a book page
(``book/beams``, ``book/hinge_spring``, ``book/loads``, ``book/vibrations``,
``book/mechanics``) with the same inputs.
"""
from __future__ import annotations

import pathlib

import numpy as np

import wecode.beams
import wecode.hinge_spring
import wecode.loads
import wecode.mechanics
import wecode.vibrations

SNAPSHOT = pathlib.Path(__file__).resolve().parent / "data" / "pkg_snapshot.npz"
#: The tapered example blade of the beams page (wecode.beams.figures.EXAMPLE_BLADE), restated
#: so that the snapshot needs no figure module.
BLADE = dict(EI_root=2.0e7, EI_tip=1.0e6, mass_per_length_root=120.0,
             mass_per_length_tip=30.0, length=20.0)


def _beams():
    b = wecode.beams
    out = {"cantilever_beta_l": b.cantilever_beta_l(5),
           "cantilever_frequencies": b.cantilever_frequencies(2.0e10, 1500.0, 30.0, 3),
           "cantilever_blade": b.cantilever_frequencies(1.5e7, 75.0, 20.0, 3)}
    for n in (10, 20, 40, 100, 200):
        out[f"myklestad_uniform_{n}"] = b.myklestad_frequencies(
            *b.uniform_beam_stations(1, 1, 1, n), 0.0, 3)
    m, ei, ln = b.uniform_beam_stations(1, 1, 1, 100)
    modes = b.myklestad_modes(m, ei, ln, 0.0, 3)
    out["myklestad_modes_deflection"] = np.asarray(modes.deflection)
    out["myklestad_modes_frequencies"] = np.asarray(modes.frequencies)
    speeds = np.asarray(b.rotating_uniform_beam_reference()["rotor_speed"], float)
    out["myklestad_rotating_100"] = b.myklestad_frequencies(m, ei, ln, speeds, 3)
    for n in (25, 50, 100, 200, 400):
        out[f"myklestad_omega12_{n}"] = b.myklestad_frequencies(
            *b.uniform_beam_stations(1, 1, 1, n), 12.0, 3)
    ne = 200
    r = (np.arange(ne) + 0.5) / ne
    ei_fem = BLADE["EI_root"] + (BLADE["EI_tip"] - BLADE["EI_root"]) * r
    rho_fem = BLADE["mass_per_length_root"] + (BLADE["mass_per_length_tip"]
                                               - BLADE["mass_per_length_root"]) * r
    st200 = b.tapered_beam_stations(**BLADE, n_masses=200)
    for speed in (0.0, 2.0, 4.0):
        out[f"fem_{speed:g}"] = b.fem_beam_frequencies(ei_fem, rho_fem, BLADE["length"],
                                                       rotor_speed=speed, n_modes=3)
        out[f"myklestad_tapered200_{speed:g}"] = b.myklestad_frequencies(*st200, speed, 3)
    st100 = b.tapered_beam_stations(**BLADE, n_masses=100)
    rpm = np.array([0.0, 17.0, 29.0, 45.0])
    out["myklestad_tapered100_rpm"] = b.myklestad_frequencies(*st100, rpm * np.pi / 30, 3)
    out["myklestad_tapered100_pair"] = b.myklestad_frequencies(*st100, np.array([0.0, 3.0]), 3)
    return out


def _hinge_spring():
    h, b = wecode.hinge_spring, wecode.beams
    out = {}
    r = np.linspace(0.0, 20.0, 11)
    out["flap_inertia_tapered"] = h.flap_inertia(r, 120.0 * (1 - 0.6 * r / 20.0))
    out["rotating_flap_frequency"] = h.rotating_flap_frequency(4.0, np.array([0.0, 2.0, 4.0]))
    for key, args in {"c": (1500.0, 20.0, 5.11, 3.93, 3.0),
                      "big": (9000.0, 40.0, 3.0, 2.5, 1.6)}.items():
        c = h.hinge_spring_constants(*args)
        out[f"constants_{key}"] = np.array([c.hinge_offset, c.flap_inertia, c.spring_constant,
                                            c.offset_term, c.gravity_term, c.omega_nonrotating])
        out[f"constants_{key}_rotating_frequency"] = c.rotating_frequency(
            np.array([1.0, 2.0, 2.2, 4.0, 6.0]))
    stations = b.uniform_beam_stations(1.5e7, 75.0, 20.0, 100)
    speeds = np.array([0.0, 3.0, 1.0, 2.0, 4.0, 6.0])
    out["myklestad_matched"] = b.myklestad_frequencies(*stations, rotor_speed=speeds,
                                                       n_modes=1)[:, 0]
    for beta0 in (0.01, 0.8):
        for nonlinear in (False, True):
            res = h.simulate_flapping(beta0, 2.5, 9.0, gravity_term=0.6, revolutions=5,
                                      nonlinear=nonlinear)
            key = f"flap_{beta0:g}_{'nonlinear' if nonlinear else 'linear'}"
            out[f"{key}_beta"] = res.beta
            out[f"{key}_beta_rate"] = res.beta_rate
            out[f"{key}_t"] = res.t
    res = h.simulate_flapping(np.array([0.02, 0.05]), 3.0, 10.0, 0.1, 0.5, yaw_rate=0.05,
                              revolutions=3)
    out["flap_yaw_beta"] = res.beta
    out["yaw_gyroscopic_moment"] = h.yaw_gyroscopic_moment(0.05, 3.0, azimuth=0.0, flap_inertia=1e5)
    out["rotational_stiffening_ratio"] = h.rotational_stiffening_ratio(3.0, 2.5, 1.6)
    return out


def _loads():
    L = wecode.loads
    out = {"rotor_thrust": L.rotor_thrust(np.array([5.0, 10.0, 15.0]), 20.0)}
    u, r = np.array([8.0, 12.0]), np.array([[15.0], [40.0]])
    out["root_flap_moment"] = L.root_flap_moment(L.rotor_thrust(u, r), r, 3)
    out["root_flap_moment_integral"] = L.root_flap_moment_integral(u, r, 3)
    t20 = L.rotor_thrust(12.0, 20.0)
    out["root_flap_stress"] = L.root_flap_stress(L.root_flap_moment(t20, 20.0, 3), 0.125,
                                                 0.8 * 0.25**3 / 12)
    out["root_flap_shear"] = L.root_flap_shear(t20, 3)
    cq = L.torque_coefficient(16 / 27, np.array([4.0, 7.0, 10.0]))
    out["torque_coefficient"] = cq
    out["torque_from_coefficient"] = L.torque_from_coefficient(cq, 10.0, 20.0)
    for key, args in {"a": (np.array([6.0, 12.0]), 30.0, 7.0, 3), "b": (11.0, 40.0, 7.0, 2),
                      "c": (11.0, 40.0, 10.0, 3)}.items():
        for name, value in L.ideal_rotor_loads(*args).items():
            out[f"ideal_rotor_loads_{key}_{name}"] = value
    return out


def _vibrations():
    v = wecode.vibrations
    wn = v.undamped_natural_frequency(2.5, 400.0)
    t = np.array([0.0, 0.1, 0.2])
    out = {"wn": wn, "amplitude": v.free_vibration_amplitude(0.03, -0.9, wn),
           "phase": v.free_vibration_phase(0.03, -0.9, wn),
           "undamped_free_response": v.undamped_free_response(t, 2.5, 400.0, 0.03, -0.9)}
    cc = v.critical_damping(2.5, 400.0)
    t6 = np.linspace(0.0, 1.0, 6)
    for xi in (0.05, 0.3, 1.0, 2.0):
        out[f"damped_free_response_{xi:g}"] = v.damped_free_response(t6, 2.5, 400.0, xi * cc,
                                                                     0.03)
    r = np.array([0.0, 0.5, 1.0, 2.0, 5.0])
    xi = np.array([0.1, 0.5])[:, None]
    out["amplitude_ratio"] = v.amplitude_ratio(r, xi)
    out["phase_angle"] = v.phase_angle(r, xi)
    out["torsional_natural_frequency"] = v.torsional_natural_frequency(2.0, 800.0)
    out["damped_natural_frequency"] = v.damped_natural_frequency(wn, np.array([0.005, 0.02]))
    out["forced_response"] = v.forced_response(np.linspace(0, 2, 9), 2.5, 400.0, 3.0, 100.0,
                                               10.0)
    return out


def _mechanics():
    m = wecode.mechanics
    omega = 20 * 2 * np.pi / 60
    out = {"uniform_load_bending_moment": m.uniform_load_bending_moment(
               np.linspace(0.0, 20.0, 5), 500.0, 20.0),
           "max_bending_stress": m.max_bending_stress(
               m.max_bending_moment_uniform_load(500.0, 20.0), 0.35, 2e-3),
           "angular_momentum": m.angular_momentum(4e6, omega),
           "angular_acceleration": m.angular_acceleration(np.array([1.2e6, -1.1e6, -0.05e6]),
                                                          4e6, axis=0),
           "rotational_kinetic_energy": m.rotational_kinetic_energy(4e6, omega),
           "rotational_power": m.rotational_power(1.2e6, omega),
           "gear_output_speed": m.gear_output_speed(omega, 100, 20),
           "gear_output_torque": m.gear_output_torque(1.5e6, omega, omega * 5),
           "refer_to_shaft": m.refer_to_shaft(60.0, 90.0),
           "geared_system_natural_frequency": m.geared_system_natural_frequency(
               4e6, 2e8, 1.5e5, 60.0, 90.0),
           "gyroscopic_moment_vector": m.gyroscopic_moment_vector(
               [0.0, 0.0, np.deg2rad(0.5)], 4e6, [omega, 0.0, 0.0]),
           "precession_rate": m.precession_rate(25.0, 0.15, 0.12, 40.0),
           "gyroscopic_moment": m.gyroscopic_moment(4e6, omega, 0.01)}
    return out


def results() -> dict[str, np.ndarray]:
    """Every snapshot quantity, as ``topic/name`` -> array."""
    out = {}
    for topic, fn in (("beams", _beams), ("hinge_spring", _hinge_spring), ("loads", _loads),
                      ("vibrations", _vibrations), ("mechanics", _mechanics)):
        out.update({f"{topic}/{k}": np.asarray(v, dtype=float) for k, v in fn().items()})
    return out


if __name__ == "__main__":
    np.savez_compressed(SNAPSHOT, **results())
    print(f"wrote {SNAPSHOT}")
