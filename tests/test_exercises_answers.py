"""Every exercise's answer, ``exercises.answer(label)``, against a value found by another route.

For each exercise of the catalogue (the book's and the notebooks' extras) the test computes the
answer itself: a closed form typed here from the book's equations, a scaling law, a limit, the
numbers the worked solution on the page states (rounded as printed there), or the topic
functions called by the test along a path of its own (another solver, another grid, scalar
calls instead of the exercise's loop).  It never calls the exercise's ``solve`` nor compares
``answer`` with ``check``.  Numbers typed from a page name the page.

A mutant of wecode/exercises (a reversed worded answer, f_n = omega_n / pi, a grid of half the
range) changes ``answer`` and fails here; see tools/mutate_exercises.py.
"""
from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import brentq, minimize_scalar

import wecode
from wecode import exercises

RPM = 2 * np.pi / 60
#: (beta L)^2 of the first three modes of a uniform cantilever (Table of (4.31); the roots of
#: cos(bL) cosh(bL) = -1, recomputed in test_cantilever_roots below)
BETA_L_SQUARED = (3.5160, 22.0345, 61.6972)


def _wilson(tsr, blades, ld=np.inf):
    """(3.145) typed from the textbook (Section 3.12), independently of the package."""
    tsr = np.asarray(tsr, float)
    first = 16 / 27 * tsr / (tsr + (1.32 + ((tsr - 8) / 20) ** 2) / blades ** (2 / 3))
    return first - (0.57 * tsr**2 / (ld * (tsr + 1 / (2 * blades))) if np.isfinite(ld) else 0)


def _vawt_closed(sigma, cd0, cl_alpha=2 * np.pi):
    """The closed-form optimum of Section 3.14 by numerical maximisation of (3.173) with
    a = sigma C_l,alpha lambda / 16 (3.170): (lambda_opt, a, C_P,max)."""
    k = sigma * cl_alpha / 16
    cp = lambda lam: 4 * k * lam * (1 - k * lam) ** 2 - 0.5 * sigma * cd0 * lam**3  # noqa: E731
    opt = minimize_scalar(lambda lam: -cp(lam), bounds=(0.5, 0.99 / k), method="bounded",
                          options=dict(xatol=1e-10))
    return opt.x, k * opt.x, cp(opt.x)


def _hinge(mass, radius, w_r, w_nr, speed):
    """(4.56)-(4.59), (4.74) by hand: Z, e, epsilon, I_b (corrected (4.59), see the Errata)."""
    z = (w_r**2 - w_nr**2) / speed**2
    eps = z - 1                         # omega_R^2 = omega_NR^2 + (1 + eps) Omega^2
    e = 2 * eps / (3 + 2 * eps)         # eps = 3 e / (2 (1 - e))  (4.74)
    return z, e, eps, mass * radius**2 * (1 - e) ** 2 / 3


def _ideal_thrust(u, radius, rho=1.225):
    return 0.5 * rho * np.pi * radius**2 * u**2 * 8 / 9        # C_T = 8/9 at a = 1/3


# ----------------------------------------------------------------------------- routes
# Each returns {part: (value, allowed difference)} or {part: word}.

def _ex_3_10_1():
    # book/hawt/3_10_rotor_design.md, worked solution: C_P = 0.460 at lambda = 6 and at 7
    # (with tip loss), 0.509 without; so 'no', not worse by more than 0.005
    s809 = wecode.hawt.s809_airfoil()
    d = wecode.hawt.design_rotor(6.0, 3, 5.0, s809, n_elements=20, hub_radius=0.5)
    cp = d.rotor.solve(6.0, d.pitch_deg).cp                     # the other C_P formula
    return dict(cp=[(0.460, 5e-4), (cp, 1e-6)], cp_no_tip_loss=(0.509, 5e-4), worse="no")


def _ex_3_10_2():
    # (3.112): c proportional to 1/B, so 3/2; page: 0.440 and 0.460; 0.502 without tip loss,
    # the same as three blades (same solidity)
    s809 = wecode.hawt.s809_airfoil()
    d3 = wecode.hawt.design_rotor(7.0, 3, 5.0, s809, n_elements=20, hub_radius=0.5)
    cp0 = d3.rotor.solve(7.0, d3.pitch_deg, tip_loss=False).cp
    return dict(chord_ratio=(1.5, 1e-12), cp_new=(0.440, 5e-4), cp_three=(0.460, 5e-4),
                cp_no_tip_loss=(cp0, 1e-9))


def _ex_3_10_3():
    # book/hawt/3_10_rotor_design.md: 0.438 at lambda = 7.55, a1 = -0.119 (fit from 1.5 m)
    return dict(cp_max=(0.438, 5e-4), tsr_at_max=(7.55, 1e-9), chord_slope=(-0.119, 5e-4))


def _wf1():
    foil = wecode.hawt.naca4415_wf1_airfoil()
    lr = 7.0 * 0.75
    phi = 2 / 3 * np.arctan(1 / lr)                                  # (3.105)
    chord = 8 * np.pi * 3.75 / (3 * foil.design_point().cl) * (1 - np.cos(phi))   # (3.106)
    return foil, lr, 3 * chord / (2 * np.pi * 3.75)


def _exact_element(pitch_deg, tip=1.0):
    """The right-hand intersection of the momentum curve (3.117) with the lift line, by brentq
    on the exact trigonometric form (F given), and its a."""
    foil, lr, sigma = _wf1()

    def gap(alpha_deg):
        phi = np.radians(alpha_deg + pitch_deg)
        req = 4 * tip * np.sin(phi) * (np.cos(phi) - lr * np.sin(phi)) / (
            sigma * (np.sin(phi) + lr * np.cos(phi)))
        return float(foil.cl(alpha_deg)) - req
    alpha = brentq(gap, 2.0, 12.0)
    phi = np.radians(alpha + pitch_deg)
    cl = float(foil.cl(alpha))
    a = 1 / (1 + 4 * tip * np.sin(phi) ** 2 / (sigma * cl * np.cos(phi)))
    return alpha, cl, a


def _ex_3_11_1():
    # page (book/hawt/3_11_*.md): 6.74 deg, C_l = 1.003, a = 0.376; the exact intersection is
    # within 0.1 deg (small-angle terms), its C_l and a follow
    alpha, cl, a = _exact_element(0.0)
    assert abs(alpha - 6.74) < 0.1
    return dict(alpha_deg=(6.74, 0.005), cl=(1.003, 5e-4), a=(0.376, 5e-4))


def _ex_3_11_2():
    # page: 5.52 deg, phi = alpha + 2 = 7.52 deg, a = 0.303; alpha falls by 6.70 - 5.52 < 2
    return dict(falls_by="less", alpha_deg=(5.52, 0.005), phi_deg=(7.52, 0.005),
                a=(0.303, 5e-4))


def _ex_3_11_3():
    # page: the largest differences 0.05, 0.12, 0.32 deg (rounded), alpha up to 12.5 deg at
    # lambda = 5; the 7 and 6 largest angles by scalar calls of Method 1 (no loop over lambda)
    foil = _wf1()[0]
    design = wecode.hawt.design_rotor(7.0, 3, 5.0, foil, n_elements=10, hub_radius=0.5)
    largest = []
    for tsr in (7.0, 6.0):
        m1 = design.rotor.solve(tsr, design.pitch_deg, method="method1")
        largest.append(float(np.max(np.where(m1.element_method == 1, m1.alpha_deg, -99))))
    return dict(largest_difference_deg=(np.array([0.05, 0.12, 0.32]), 0.005),
                largest_alpha_deg=(np.array(largest + [12.5]), [1e-9, 1e-9, 0.05]))


def _ex_3_12_1():
    cp2, cp3 = _wilson(10.0, 2, 85), _wilson(7.0, 3, 85)
    return dict(cp_two=(cp2, 1e-12), cp_three=(cp3, 1e-12), better="three",
                percent=(100 * (cp3 - cp2) / cp2, 1e-9))


def _ex_3_12_2():
    tsr = np.linspace(4.0, 20.0, 1601)
    best = [minimize_scalar(lambda x: -_wilson(x, 3, ld), bounds=(4, 20), method="bounded",
                            options=dict(xatol=1e-8)) for ld in (100, 50)]
    # the grid answer is the grid point next to the continuous optimum
    return dict(direction="fall", best_tsr=(np.array([b.x for b in best]), 0.006),
                cp_max=(np.array([_wilson(tsr, 3, 100).max(), _wilson(tsr, 3, 50).max()]),
                        1e-12))


def _ex_3_12_3():
    cp3 = _wilson(7.0, 3, 85)
    # (3.145) is linear in 1/(C_l/C_d): solved for it by hand
    drag = 0.57 * 10.0**2 / (10.0 + 1 / 4)
    return dict(lift_to_drag=(drag / (_wilson(10.0, 2) - cp3), 1e-6))


def _ex_3_13_1():
    # book/hawt/3_13_*.md: 830 and 943 N m, +13.6 %; measured 790-801 N m: 'with' is closer
    return dict(torque=(830.0, 0.5), torque_no_tip_loss=(943.0, 0.5), percent=(13.6, 0.05),
                closer="with")


def _ex_3_13_2():
    return dict(ratio=(1.225 / 1.246, 1e-10))      # torque proportional to rho at fixed lambda


def _ex_3_13_3():
    # page: 0, 42 and 95 %: 0, 8 and 18 of the 19 S809 elements
    return dict(percent_stalled=(100 * np.array([0, 8, 18]) / 19, 1e-9))


def _ex_3_14_1():
    lam = np.array([3.0, 5.0])
    exact = np.degrees(np.arctan(0.8 / np.sqrt(lam**2 - 0.8**2)))    # max of (3.149), a = 0.2
    return dict(alpha_exact_deg=(exact, 1e-3), alpha_estimate_deg=(np.degrees(0.8 / lam), 1e-3))


def _ex_3_14_2():
    o1, o2 = _vawt_closed(0.15, 0.01), _vawt_closed(0.15, 0.02)
    return dict(direction="fall", tsr_opt=(np.array([o1[0], o2[0]]), 1e-5),
                a=(np.array([o1[1], o2[1]]), 1e-6), cp_max=(np.array([o1[2], o2[2]]), 1e-8))


def _ex_3_14_3():
    from wecode import vawt
    o1, o2 = _vawt_closed(0.1, 0.01), _vawt_closed(0.2, 0.01)
    foil = vawt.SymmetricLinearAirfoil(2 * np.pi, 0.01)
    best = []
    for sigma in (0.1, 0.2):         # the stream tube's own optimum, not a grid
        opt = minimize_scalar(lambda lam: -float(vawt.single_streamtube(lam, sigma, foil).cp),
                              bounds=(2.5, 8.0), method="bounded")
        best.append(-opt.fun)
    return dict(tsr_opt=(np.array([o1[0], o2[0]]), 1e-5), cp_max=(np.array([o1[2], o2[2]]), 1e-8),
                cp_numerical=(np.array(best), 2e-5), holds="yes")


def _ex_4_3_1_1():
    m = 800.0 * 30.0**2 / 2                                          # (4.2)
    return dict(moment=(m, 1e-6), stress=(m * 0.5 / 5e-3, 1e-3))     # (4.3)


def _ex_4_3_1_2():
    return dict(factor_same_load=(1.5**2, 1e-12), factor_same_total=(1.5, 1e-12))


def _geared(n, j1=4e6, k1=2e8, k2=1.5e5, j2=60.0):
    """Two inertias on two shafts in series, referred to the rotor: sqrt(K_eq (1/J1 + 1/J2'))."""
    keq = k1 * n**2 * k2 / (k1 + n**2 * k2)
    return np.sqrt(keq * (1 / j1 + 1 / (n**2 * j2)))


def _ex_4_3_1_3():
    # book/mechanics page: 19.91 rad/s with n = 90, 22.79 with n = 75
    assert round(_geared(90.0), 2) == 19.91
    return dict(ratio=(75.0, 1e-12), referred_inertia=(75.0**2 * 60, 1e-6),
                frequency=(_geared(75.0), 1e-9), direction="rise")


def _ex_4_3_1_4():
    return dict(yaw_rate_deg=(np.degrees(5e5 / (4e6 * 20 * RPM)), 1e-9))   # (4.12)


def _ex_4_3_2_1_1():
    wn = np.sqrt(1.2e6 / 8e4)
    return dict(omega_n=(wn, 1e-12), f_n=(wn / (2 * np.pi), 1e-12),
                critical_damping=(2 * np.sqrt(1.2e6 * 8e4), 1e-6))


def _ex_4_3_2_1_2():
    xi, r = 0.02, 3.0
    return dict(amplification_at_1=(1 / (2 * xi), 1e-9), lag_deg_at_1=(90.0, 1e-9),
                amplification_at_r=(1 / np.hypot(1 - r**2, 2 * xi * r), 1e-12),
                lag_deg_at_r=(np.degrees(np.arctan2(2 * xi * r, 1 - r**2)), 1e-9))


def _ex_4_3_2_1_3():
    return dict(xi=(np.sqrt(1 / 4.0**2 - (1 - 0.9**2) ** 2) / (2 * 0.9), 1e-8))


def _ex_4_3_2_1_4():
    xi = np.array([0.005, 0.02, 0.05])
    return dict(cycles=(np.log(2) * np.sqrt(1 - xi**2) / (2 * np.pi * xi), 1e-9))


def _ex_4_3_2_2_1():
    scale = np.sqrt(1.5e7 / 75.0) / 20.0**2
    w = np.array(BETA_L_SQUARED) * scale
    return dict(omega=(w, 1e-4 * w), f=(w / (2 * np.pi), 1e-4 * w / (2 * np.pi)))


def _ex_4_3_2_2_2():
    return dict(factor=((30.0 / 40.0) ** 2, 1e-12))


def _ex_4_3_2_2_3():
    # f_1 = (beta L)^2 sqrt(EI/rho) / (2 pi L^2) = 1 Hz
    return dict(height=(np.sqrt(BETA_L_SQUARED[0] * np.sqrt(2e10 / 1500.0) / (2 * np.pi)),
                        1e-3))


def _ex_4_3_2_2_4():
    from wecode import beams
    from wecode.beams.figures import EXAMPLE_BLADE
    st = beams.tapered_beam_stations(**EXAMPLE_BLADE, n_masses=100)
    rest = beams.myklestad_frequencies(*st, 0.0, 3)              # two scalar calls
    spin = beams.myklestad_frequencies(*st, 3.0, 3)
    gain = 100 * (np.asarray(spin) / np.asarray(rest) - 1)
    assert gain[0] > gain[1] > gain[2] > 0      # the softest mode gains most (Southwell)
    return dict(increase_percent=(gain, 1e-9), mode=(1.0, 0.0))


def _ex_4_4_1_1():
    t = _ideal_thrust(11.0, 40.0)
    m = t / 3 * 2 * 40.0 / 3                     # T/B at 2R/3 (4.41)
    inertia = np.pi * 2.2**3 * 0.05 / 8
    return dict(thrust=(t, 1e-6), flap_moment=(m, 1e-5), flap_shear=(t / 3, 1e-6),
                stress=(m * 1.1 / inertia, 1e-3))


def _ex_4_4_1_2():
    # the ideal rotor's thrust and torque do not depend on B; each blade carries 1/B
    return dict(thrust_ratio=(1.0, 1e-12), torque_ratio=(1.0, 1e-12),
                flap_moment_ratio=(1.5, 1e-12), edgewise_moment_ratio=(1.5, 1e-12))


def _ex_4_4_1_3():
    # Omega = lambda U / R; C_T = 8/9 and C_P = 16/27 do not depend on lambda: Q = P / Omega
    return dict(rotor_speed_ratio=(10 / 7, 1e-12), flap_moment_ratio=(1.0, 1e-12),
                torque_ratio=(0.7, 1e-12), edgewise_moment_ratio=(0.7, 1e-12),
                edgewise_shear_ratio=(0.7, 1e-12))


def _ex_4_4_2_1():
    z, e, eps, ib = _hinge(9000.0, 40.0, 3.0, 2.5, 1.6)
    return dict(Z=(z, 1e-12), e=(e, 1e-12), epsilon=(eps, 1e-12), I_b=(ib, 1e-4),
                K_beta=(2.5**2 * ib, 1e-3))


def _ex_4_4_2_2():
    eps = _hinge(9000.0, 40.0, 3.0, 2.5, 1.6)[2]
    w = np.sqrt(2.5**2 + (1 + eps) * 2.2**2)
    w0 = np.sqrt(2.5**2 + 2.2**2)                                     # (4.56)
    return dict(direction="higher", with_offset=(w, 1e-12), on_axis=(w0, 1e-12),
                percent=(100 * (w / w0 - 1), 1e-9))


def _ex_4_4_2_3():
    ib = _hinge(9000.0, 40.0, 3.0, 2.5, 1.6)[3]
    return dict(yaw_rate_deg=(np.degrees(1e6 / (2 * 1.6 * ib)), 1e-9))   # (4.76) at psi = 0


def _ex_4_4_2_4():
    eps = _hinge(9000.0, 40.0, 3.0, 2.5, 1.6)[2]
    w = 1.6 * np.sqrt(4 - (1 + eps))                                  # omega_R = 2 Omega
    return dict(omega_nr=(w, 1e-9), k_factor=((w / 2.5) ** 2, 1e-9))


def _extra_3_10_a():
    # the same blade solved pitch by pitch with scalar calls of the topic functions; the
    # best of the half-degree grid
    s809 = wecode.hawt.s809_airfoil()
    d = wecode.hawt.design_rotor(7.0, 3, 5.0, s809, n_elements=20, hub_radius=0.5,
                                 linearize=True, span=(2.5, 4.5))
    tsr = np.linspace(2.0, 14.0, 241)
    import warnings
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        best = {p: np.nanmax(d.rotor.cp(tsr, p, formula="3.134")) for p in (-0.5, 0.0, 0.5)}
    assert best[0.0] > best[-0.5] and best[0.0] > best[0.5]      # 0 deg is the grid's best
    return dict(pitch_deg=(0.0, 1e-12), cp_max=(best[0.0], 1e-12))


def _extra_3_12_a():
    cp = np.array([_wilson(8.0, b) for b in (1, 2, 3)])
    return dict(cp_max=(cp, 1e-12), gains=(np.diff(cp), 1e-12))


def _extra_3_13_a():
    # inside the measured table at 7 m/s: the aspect ratio changes nothing; at 20 m/s the
    # extension's C_d,max = 1.11 + 0.018 AR sets the post-stall drag: less drag, more torque
    # with AR = 11 (Viterna and Corrigan)
    from wecode.airfoils import Airfoil
    osu = wecode.hawt.nrel_phase_vi_polar("osu")
    q = {}
    for ar in (11.0, 5.0):
        ext = wecode.hawt.extend_polar_viterna(osu["alpha_deg"], osu["cl"], osu["cd"],
                                               aspect_ratio=ar)
        rotor = wecode.hawt.nrel_phase_vi(Airfoil(ext["alpha_deg"], ext["cl"], ext["cd"]))
        q[ar] = np.array([float(rotor.torque(u, 71.9, air_density=1.246)) for u in (7.0, 20.0)])
    assert q[11.0][0] == pytest.approx(q[5.0][0], rel=1e-12) and q[11.0][1] > q[5.0][1]
    return dict(torque_ar11=(q[11.0], 1e-6), torque_ar5=(q[5.0], 1e-6), affected="20")


def _extra_3_14_a():
    from wecode import vawt
    lam, _, cp = _vawt_closed(0.2, 0.012)
    num = vawt.single_streamtube(lam, 0.2, vawt.SymmetricLinearAirfoil(2 * np.pi, 0.012))
    return dict(tsr_opt=(lam, 1e-5), cp_max=(cp, 1e-8), cp_numerical=(float(num.cp), 1e-5))


def _extra_4_3_1_a():
    # sigma(x) = w (L - x)^2 / 2 * c(x) / I(x), c, I tapering as (1 - 0.8 x/L)^(1, 3):
    # proportional to ((L - x) / (1 - 0.8 x / L))^2, largest at the root
    return dict(max_stress=(600.0 * 25.0**2 / 2 * 0.4 / 3e-3, 1e-3), x_max=(0.0, 1e-12))


def _extra_4_3_1_b():
    omega = 18 * RPM
    return dict(braking_torque=(3e6 * omega / 10.0, 1e-6), energy=(0.5 * 3e6 * omega**2, 1e-6))


def _extra_4_3_1_c():
    return dict(generator_rpm=(15.0 * 80, 1e-9), inertia_factor=((80 / 100) ** 2, 1e-12))


def _tower_wn(wall, mass=110e3, d=3.5):
    inertia = np.pi / 64 * (d**4 - (d - 2 * wall) ** 4)
    return np.sqrt(3 * 210e9 * inertia / 80.0**3 / mass)


def _extra_4_3_2_1_a():
    low, high = 1.1 * 18.0, 30.0 / 1.1                  # 10 % clear of 1P max and 3P min
    target = np.sqrt(low * high) * RPM
    wall = brentq(lambda t: _tower_wn(t) - target, 0.005, 0.2, xtol=1e-14)
    # 3P at the slowest speed (10 rpm) is the closest to resonance: r = 30 rpm / f_n
    r = 30 * RPM / _tower_wn(wall)
    return dict(window_rpm=(np.array([low, high]), 1e-12), wall=(wall, 1e-9),
                amplification_3p=(1 / np.hypot(1 - r**2, 2 * 0.02 * r), 1e-9))


def _extra_4_3_2_1_b():
    area = np.pi / 4 * (3.5**2 - 3.46**2)
    wn, wn_eff = _tower_wn(0.020), _tower_wn(0.020, 110e3 + 0.25 * 7850.0 * area * 80.0)
    return dict(direction="fall", f_n=(wn_eff / (2 * np.pi), 1e-9),
                percent=(100 * (wn_eff / wn - 1), 1e-6))


def _extra_4_3_2_1_c():
    xi = 0.005
    return dict(amplification=(1 / (2 * xi), 1e-9),
                cycles=(np.log(10) * np.sqrt(1 - xi**2) / (2 * np.pi * xi), 1e-9))


def _extra_4_3_2_2_a():
    # the crossings from a coarse table of the first frequency against rpm, interpolated
    from wecode import beams
    from wecode.beams.figures import EXAMPLE_BLADE
    st = beams.tapered_beam_stations(**EXAMPLE_BLADE, n_masses=100)
    out = {}
    for p, lo, hi in ((3, 15.0, 20.0), (2, 27.0, 32.0)):
        rpm = np.linspace(lo, hi, 6)
        gap = np.array([beams.myklestad_frequencies(*st, x * RPM, 1)[0] for x in rpm]) \
            - p * rpm * RPM
        i = int(np.flatnonzero(np.sign(gap[:-1]) != np.sign(gap[1:]))[0])
        x = np.polyfit(gap[max(i - 1, 0):i + 3], rpm[max(i - 1, 0):i + 3], 3)
        out[p] = float(np.polyval(x, 0.0))
    return dict(rpm_3p=(out[3], 2e-3), rpm_2p=(out[2], 2e-3),
                ei_factor=((33.75 / out[2]) ** 2, 2e-4))


def _extra_4_3_2_2_b():
    from wecode import beams
    w_exact = np.array(BETA_L_SQUARED) * np.sqrt(1.05e7 / 75.0) / 20.0**2
    errors = {}
    for n in (35, 40):
        st = beams.uniform_beam_stations(1.05e7, 75.0, 20.0, n)
        errors[n] = 100 * (np.asarray(beams.myklestad_frequencies(*st, 0.0, 3)) / w_exact - 1)
    # mode 3 within 0.1 % from 40 stations on, not with 35 (the multiples of 5 below)
    assert abs(errors[35][2]) > 0.1 > abs(errors[40][2])
    return dict(error_40=(errors[40], 2e-3), stations=(40.0, 0.0))


def _extra_4_3_2_2_c():
    from wecode import beams
    from wecode.beams.figures import EXAMPLE_BLADE
    st = beams.tapered_beam_stations(**dict(EXAMPLE_BLADE, mass_per_length_tip=45.0),
                                     n_masses=100)
    f = float(beams.myklestad_frequencies(*st, 0.0, 1)[0]) / (2 * np.pi)
    return dict(direction="fall", f_heavy=(f, 1e-12))    # more mass outboard, lower frequency


def _extra_4_4_2_a():
    z, e, eps, _ = _hinge(1500.0, 20.0, 5.1, 4.0, 3.0)
    w4 = np.sqrt(4.0**2 + (1 + eps) * 4.0**2)
    return dict(Z=(z, 1e-12), e=(e, 1e-12), omega_r=(w4, 1e-12), ratio_to_1p=(w4 / 4, 1e-12))


def _extra_4_4_1_a():
    # T ~ R^2, M ~ T R ~ R^3, Q = P / Omega ~ R^2 / (1 / R), Omega = lambda U / R ~ 1/R
    return dict(thrust_factor=(4.0, 1e-12), flap_moment_factor=(8.0, 1e-12),
                torque_factor=(8.0, 1e-12), rotor_speed_factor=(0.5, 1e-12))


def _extra_4_4_2_b():
    target = 0.1 * _ideal_thrust(12.0, 35.0) / 3 * 2 * 35.0 / 3
    ib = _hinge(6000.0, 35.0, 5.6, 5.0, 2.4)[3]
    return dict(yaw_rate_deg=(np.degrees(target / (2 * 2.4 * ib)), 1e-9))


# ------------------------------------------------- the exercises added for issue 25, item 6
def _prandtl(blades, x, phi):
    """(3.122) typed from the textbook."""
    return 2 / np.pi * np.arccos(np.exp(-(blades / 2) * (1 - x) / (x * np.sin(phi))))


def _optimum_station(tsr=7.0, r=3.75, radius=5.0, blades=3, cl=1.0):
    lr = tsr * r / radius                                           # (3.110)
    phi = 2 / 3 * np.arctan(1 / lr)                                 # (3.111)
    chord = 8 * np.pi * r / (blades * cl) * (1 - np.cos(phi))       # (3.112)
    return lr, phi, chord


def _ex_3_10_4():
    lr, phi, chord = _optimum_station()
    return dict(local_tsr=(lr, 1e-12), phi_deg=(np.degrees(phi), 1e-9), chord=(chord, 1e-9))


def _ex_3_10_5():
    x = np.array([0.75, 0.9, 0.95, 0.99])
    f = _prandtl(3, x, np.radians(6.0))
    assert np.all(np.diff(f) < 0)                     # falls towards the tip
    return dict(F=(f, 1e-9))


def _ex_3_10_6():
    # the chord (3.112) makes the momentum curve meet the lift line at C_l,design (a limit the
    # design must satisfy), and a lies between 1/4 and 1/3
    lr, phi, chord = _optimum_station()
    sigma = 3 * chord / (2 * np.pi * 3.75)
    a = 1 / (1 + 4 * np.sin(phi) ** 2 / (sigma * 1.0 * np.cos(phi)))
    assert 0.25 < a < 1 / 3
    return dict(solidity=(sigma, 1e-12), cl_required=(1.0, 1e-9), a=(a, 1e-9))


def _ex_3_11_4():
    phi, sigma, cl, f = np.radians(7.5), 0.04, 0.9, 0.95
    a = 1 / (1 + 4 * f * np.sin(phi) ** 2 / (sigma * cl * np.cos(phi)))      # (3.131)
    a_prime = 1 / (4 * f * np.cos(phi) / (sigma * cl) - 1)                  # (3.133)
    return dict(a=(a, 1e-9), a_prime=(a_prime, 1e-9))


def _ex_3_11_5():
    phi, lr, sigma = np.radians(7.0), 5.25, 0.06
    cl = [4 * f * np.sin(phi) * (np.cos(phi) - lr * np.sin(phi))
          / (sigma * (np.sin(phi) + lr * np.cos(phi))) for f in (1.0, 0.9)]  # (3.117)
    return dict(cl=(np.array(cl), 1e-9))


def _ex_3_11_6():
    phi = np.degrees(np.arctan((1 - 0.33) / ((1 + 0.012) * 5.25)))          # (3.127)
    return dict(phi_deg=(phi, 1e-9), alpha_deg=(phi - 1.0, 1e-9))


def _ex_3_12_4():
    cp = _wilson(8.0, np.array([1, 2, 3]))
    assert np.all(np.diff(np.diff(cp)) < 0)           # each blade gains less
    return dict(cp=(cp, 1e-9))


def _ideal_cp(tsr):
    """(3.91)-(3.92): C_P,max of the ideal rotor with wake rotation, by quadrature over a."""
    from scipy.integrate import quad
    a2 = brentq(lambda a: (1 - a) * (4 * a - 1) ** 2 / (1 - 3 * a) - tsr**2, 0.25, 1 / 3 - 1e-12)
    f = lambda a: ((1 - a) * (1 - 2 * a) * (1 - 4 * a) / (1 - 3 * a)) ** 2  # noqa: E731
    return 24 / tsr**2 * quad(f, 0.25, a2, epsabs=1e-12)[0]


def _ex_3_12_5():
    ideal = _ideal_cp(7.0)
    assert abs(_ideal_cp(40.0) - 16 / 27) < 2e-3       # the Betz limit at large lambda
    finite = _wilson(7.0, 3, 100)
    return dict(cp_ideal=(ideal, 2e-4), cp=(finite, 1e-9),
                percent=(100 * (1 - finite / ideal), 0.05))


def _ex_3_12_6():
    # (3.145) is linear in 1/(C_l/C_d): solved in closed form
    first = _wilson(7.0, 3)
    return dict(lift_to_drag=(0.57 * 49 / ((first - 0.47) * (7.0 + 1 / 6)), 1e-6))


def _ex_3_13_4():
    # Viterna and Corrigan (1982): C_d,max = 1.11 + 0.018 AR
    return dict(cd_max=(1.11 + 0.018 * np.array([5.0, 11.0, 20.0]), 1e-9))


def _ex_3_13_5():
    omega = 71.9 * RPM
    return dict(chord_time=(0.457 / (omega * 3.8), 1e-12), inflow_time=(2 * 5.029 / 7.0, 1e-12))


def _ex_3_13_6():
    # the torque from the other C_P formula: Q = C_P (1/2) rho pi R^2 U^3 / Omega
    rotor = wecode.hawt.nrel_phase_vi()
    omega = 71.9 * RPM
    q = []
    for u in (7.0, 10.0):
        cp = rotor.solve(omega * rotor.radius / u).cp
        q.append(cp * 0.5 * 1.246 * np.pi * rotor.radius**2 * u**3 / omega)
    return dict(torque=(q[1], 0.003 * q[1]), ratio=(q[1] / q[0], 0.004),
                square_law=((10 / 7) ** 2, 1e-12))


def _ex_3_14_4():
    theta = np.radians([0.0, 90.0, 180.0, 270.0])
    lam, a = 4.0, 0.2
    # the blade's speed lambda U and the wind (1 - a) U: across the path at 0 and 180 deg,
    # along it (with and against the blade) at 90 and 270 deg
    w = np.sqrt((lam + (1 - a) * np.sin(theta)) ** 2 + ((1 - a) * np.cos(theta)) ** 2)
    return dict(w_over_u=(w, 1e-9))


def _ex_3_14_5():
    # no drag: a = 1/3, C_P = 16/27 (3.174), lambda = 16 a / (sigma C_l,alpha) (3.170)
    return dict(tsr_opt=(16 / 3 / (0.2 * 2 * np.pi), 1e-6), a=(1 / 3, 1e-9),
                cp_max=(16 / 27, 1e-9))


def _ex_3_14_6():
    lam = np.array([2.0, 4.0, 6.0])
    return dict(alpha_deg=(np.degrees(np.arctan((1 - 0.2) / lam)), 1e-9))


def _ex_4_3_1_5():
    n2 = 30.0 * 120 / 20
    return dict(output_rpm=(n2, 1e-9), output_torque=(200e3 * 30.0 / n2, 1e-6))


def _ex_4_3_1_6():
    omega = 20.0 * RPM
    return dict(energy=(0.5 * 2.0e6 * omega**2, 1e-6),
                moment=(2.0e6 * omega * np.radians(0.5), 1e-6))


def _ex_4_3_2_1_5():
    wn = math.sqrt(2.0e5 / 500.0)
    xi = 2000.0 / (2 * math.sqrt(2.0e5 * 500.0))
    return dict(omega_n=(wn, 1e-12), xi=(xi, 1e-12), omega_d=(wn * math.sqrt(1 - xi**2), 1e-9))


def _ex_4_3_2_1_6():
    wn = math.sqrt(1.2e8 / 3.0e6)
    return dict(omega_n=(wn, 1e-12), f_n=(wn / (2 * math.pi), 1e-12))


def _ex_4_3_2_2_5():
    w = np.array(BETA_L_SQUARED) * math.sqrt(2.0e11 / (4000.0 * 80.0**4))
    return dict(f=(w / (2 * np.pi), 5e-4 * w / (2 * np.pi)))


def _ex_4_3_2_2_6():
    return dict(ratio_longer=(1 / 1.2**2, 1e-9), ratio_stiffer=(1.0, 1e-9))


def _ex_4_4_1_4():
    power = 16 / 27 * 0.5 * 1.225 * np.pi * 40.0**2 * 11.0**3
    q = power / (20.0 * RPM)
    return dict(torque=(q, 1e-6 * q), edgewise_moment=(q / 3, 1e-6 * q))


def _ex_4_4_1_5():
    m = _ideal_thrust(np.array([8.0, 11.0, 14.0]), 40.0) / 3 * 2 * 40.0 / 3
    assert np.allclose(m / m[0], (np.array([8.0, 11.0, 14.0]) / 8.0) ** 2)
    return dict(flap_moment=(m, 1e-6 * m))


def _ex_4_4_1_6():
    m = _ideal_thrust(11.0, 40.0) / 3 * 2 * 40.0 / 3
    # sigma = M (d/2) / (pi d^3 t / 8) = 4 M / (pi d^2 t)
    return dict(wall=(4 * m / (np.pi * 2.2**2 * 30e6), 1e-9))


def _ex_4_4_2_5():
    ib = 1500.0 * 20.0**2 / 3
    return dict(I_b=(ib, 1e-6), K_beta=(16.0 * ib, 1e-6), omega_r=(5.0, 1e-12))   # 3-4-5


def _ex_4_4_2_6():
    z, e, eps, _ = _hinge(1.0, 1.0, 7.0, 6.0, 3.0)
    return dict(e=(e, 1e-9))


# ----------------------------------------------- week 1 revision (3.1-3.9), by other routes
def _ex_3_1_1():
    a, area = 0.25, np.pi * 40.0**2
    # momentum: T = rho A U(1-a) * 2aU; energy: P = T U (1 - a)
    thrust = 1.225 * area * 10.0 * (1 - a) * 2 * a * 10.0
    power = thrust * 10.0 * (1 - a)
    q = 0.5 * 1.225 * area * 10.0**2
    return dict(cp=(power / (q * 10.0), 1e-12), ct=(thrust / q, 1e-12),
                power_kw=(power / 1e3, 1e-9), thrust_kn=(thrust / 1e3, 1e-9))


def _ex_3_1_2():
    import sympy as sp
    a = sp.symbols("a")
    cp = 4 * a * (1 - a) ** 2
    root = [r for r in sp.solve(sp.diff(cp, a), a) if 0 < r < sp.Rational(1, 2)][0]
    assert root == sp.Rational(1, 3) and cp.subs(a, root) == sp.Rational(16, 27)
    power = 16 / 27 * 0.5 * 1.225 * np.pi * 40.0**2 * 10.0**3 / 1e3
    return dict(a=(1 / 3, 1e-6), cp=(16 / 27, 1e-12), power_kw=(power, 1e-9))


def _ex_3_1_3():
    # continuity: A_disc U (1 - a) = A_wake U (1 - 2a); at a = 1/3 the wake is at U/3, twice wide
    return dict(wake_speed_ratio=(1 / 3, 1e-12), area_ratio=(2.0, 1e-12))


def _ex_3_1_4():
    # bisection of the cubic lambda_r^2 = (1 - a)(4a - 1)^2 / (1 - 3a) on [1/4, 1/3)
    lr = np.array([0.5, 1.0, 2.0, 5.0])
    a = np.array([brentq(lambda x: (1 - x) * (4 * x - 1) ** 2 / (1 - 3 * x) - l**2,
                         0.25, 1 / 3 - 1e-12, xtol=1e-14) for l in lr])
    return dict(a=(a, 1e-9), a_prime=((1 - 3 * a) / (4 * a - 1), 1e-6))


def _ex_3_1_5():
    cp = np.array([_ideal_cp(t) for t in (1.0, 3.0, 7.0)])
    return dict(cp=(cp, 2e-4), percent_of_betz=(100 * cp * 27 / 16, 0.05))


def _ex_3_1_6():
    tsr = brentq(lambda t: _ideal_cp(t) - 0.95 * 16 / 27, 1.0, 20.0, xtol=1e-8)
    return dict(tsr=(tsr, 2e-3 * tsr))


#: label -> route: _ex_4_3_2_1_1 is ex-4-3-2-1-1, _extra_3_10_a is extra-3-10-a
ROUTES = {name[1:].replace("_", "-"): fn for name, fn in dict(globals()).items()
          if name.startswith(("_ex_", "_extra_")) and callable(fn)}


def test_every_exercise_has_a_route():
    assert set(ROUTES) == set(exercises.labels(extras=True)), \
        set(exercises.labels(extras=True)) ^ set(ROUTES)


@pytest.mark.parametrize("label", sorted(ROUTES))
def test_answer_agrees_with_another_route(label):
    ex = exercises.exercise(label)
    got = exercises.answer(label)
    if len(ex.parts) == 1:
        got = {ex.parts[0].name: got}
    want = ROUTES[label]()
    assert set(want) == {p.name for p in ex.parts}
    for name, expected in want.items():
        value = got[name]
        if isinstance(expected, str):
            assert value == expected, (label, name, value)
            continue
        for target, allowed in (expected if isinstance(expected, list) else [expected]):
            assert np.shape(value) == np.shape(target), (label, name)
            diff = np.abs(np.asarray(value, float) - np.asarray(target, float))
            assert np.all(diff <= np.asarray(allowed, float)), (label, name, value, target)


def test_cantilever_roots():
    """(beta L)^2 of the table: the first roots of 1 + cos(x) cosh(x) = 0, squared."""
    roots = [brentq(lambda x: 1 + math.cos(x) * math.cosh(x), lo, lo + 2)
             for lo in (1.0, 4.0, 7.0)]
    np.testing.assert_allclose(np.square(roots), BETA_L_SQUARED, atol=5e-4)


@pytest.mark.parametrize("seed", [0, 2])
def test_ex_3_10_1_seeded_word_follows_the_numbers(seed):
    """With a seed the worded part changes: 'yes' for a design more than 0.005 worse."""
    tsr = exercises.params("ex-3-10-1", seed)["tsr"]
    s809 = wecode.hawt.s809_airfoil()

    def cp(lam):
        d = wecode.hawt.design_rotor(lam, 3, 5.0, s809, n_elements=20, hub_radius=0.5)
        return d.rotor.solve(lam, d.pitch_deg).cp
    mine = cp(tsr)
    got = exercises.answer("ex-3-10-1", seed=seed)
    assert got["cp"] == pytest.approx(mine, abs=1e-6)
    assert got["worse"] == ("yes" if mine < cp(7.0) - 0.005 else "no")
    assert {exercises.answer("ex-3-10-1", seed=s)["worse"] for s in (0, 2)} == {"yes", "no"}
