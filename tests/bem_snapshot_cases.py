"""The rotors, operating points and solver options of the BEM snapshot (tests/data/bem_snapshot.npz).

``python tests/bem_snapshot_cases.py`` writes the snapshot from the solver as it is; the test
``tests/test_hawt_bem_snapshot.py`` solves the same cases and compares.  The snapshot was
written before the solver was rewritten on one element kernel (issue 12), so it pins the
answers of the original code: a, a′, φ and C_P to 1e-9 on every element that converged then,
and no element that converged then may fail now.
"""
from __future__ import annotations

import functools
import pathlib
import warnings

import numpy as np

import wecode

SNAPSHOT = pathlib.Path(__file__).resolve().parent / "data" / "bem_snapshot.npz"
FIELDS = ("a", "a_prime", "phi_deg", "cp_3_134", "converged")


def _design_rotor(foil, lam=7.0, n=20, hub=0.5, R=5.0, B=3):
    dp = foil.design_point()
    r = wecode.hawt.element_midpoints(R, n, hub)
    blade = wecode.hawt.optimum_blade(lam, blades=B, radius=R, r=r,
                                      cl_design=dp.cl, alpha_design_deg=dp.alpha_deg)
    return wecode.hawt.Rotor(R, B, r, blade.chord, blade.twist_deg, foil, hub_radius=hub)


def _random_rotor(seed):
    rng = np.random.default_rng(seed)
    n = int(rng.integers(4, 16))
    R = float(rng.uniform(2.0, 40.0))
    hub = float(rng.uniform(0.0, 0.25)) * R
    r = np.sort(rng.uniform(hub + 0.02 * R, R, n))
    r = np.unique(np.round(r, 6))
    chord = rng.uniform(0.02, 0.15, r.size) * R * (1.2 - 0.8 * r / R)
    twist = rng.uniform(-2.0, 25.0, r.size) * (1.0 - r / R) + rng.uniform(-3, 3)
    if seed % 2:
        foil = wecode.hawt.s809_airfoil()
    else:
        foil = wecode.LinearAirfoil(float(rng.uniform(0.0, 0.5)), float(rng.uniform(0.08, 0.11)),
                                    float(rng.uniform(0.005, 0.02)), 0.0,
                                    float(rng.uniform(0.0, 3e-4)))
    return wecode.hawt.Rotor(R, int(rng.integers(1, 5)), r, chord, twist, foil, hub_radius=hub)


#: The rotors of the snapshot: name -> whether its airfoils are linear (the simplified method
#: is then a case too).
ROTORS = {"s809_design": False, "naca4415_design": True, "phase_vi": False,
          **{f"random_{seed}": seed % 2 == 0 for seed in range(5)}}


@functools.lru_cache(maxsize=None)
def rotors():
    """name -> (rotor, linear airfoils?) for every rotor of the snapshot (built once, when a
    test first needs one)."""
    out = {"s809_design": (_design_rotor(wecode.hawt.s809_airfoil()), False),
           "naca4415_design": (_design_rotor(wecode.hawt.naca4415_wf1_airfoil(), n=12), True),
           "phase_vi": (wecode.hawt.nrel_phase_vi(), False)}
    for seed in range(5):
        out[f"random_{seed}"] = (_random_rotor(seed), seed % 2 == 0)
    assert {k: v[1] for k, v in out.items()} == ROTORS
    return out


def operating_points():
    """(tsr, pitch_deg) flat arrays: λ from 0.5 to 20 at four pitches."""
    tsr = np.array([0.5, 2.0, 4.0, 6.0, 7.0, 9.0, 12.0, 16.0, 20.0])
    pitch = np.array([-4.0, 0.0, 6.0, 20.0])
    T, P = np.meshgrid(tsr, pitch)
    return T.ravel(), P.ravel()


def options(linear):
    """label -> keyword arguments of ``Rotor.solve`` (the method numbers of the original API)."""
    out = {
        "m2_buhl": dict(method=2),
        "m2_book": dict(method=2, high_induction_model="book"),
        "m2_buhl_drag": dict(method=2, induction_drag=True),
        "m2_book_drag_notip": dict(method=2, high_induction_model="book", induction_drag=True,
                                   tip_loss=False),
        "m1": dict(method=1),
        "m1_notip": dict(method=1, tip_loss=False),
        "fixed_point": dict(method="fixed_point", max_iter=300),
        "fixed_point_book_relax": dict(method="fixed_point", high_induction_model="book",
                                       max_iter=300, relaxation=0.5),
    }
    if linear:
        out["simplified"] = dict(method="simplified")
        out["simplified_notip"] = dict(method="simplified", tip_loss=False)
    return out


def keys():
    """The key of every case, "rotor/option" (without building a rotor: for collection)."""
    return [f"{name}/{label}" for name, linear in ROTORS.items() for label in options(linear)]


def case(key):
    """(rotor, tsr, pitch, kwargs) of the case ``key``."""
    name, label = key.split("/")
    rotor, linear = rotors()[name]
    tsr, pitch = operating_points()
    return rotor, tsr, pitch, options(linear)[label]


def cases():
    """Yield (key, rotor, tsr, pitch, kwargs) for every case."""
    for key in keys():
        yield (key, *case(key))


def solve(rotor, tsr, pitch, kw):
    """The snapshot fields of one case.

    The original fixed-point iteration raised ``ValueError`` when it diverged to NaN on a
    linear airfoil; such a case is stored as "nothing converged" (NaN values)."""
    try:
        sol = rotor.solve(tsr, pitch, **kw)
    except ValueError:
        shape = (tsr.size, rotor.n_elements)
        nan = np.full(shape, np.nan)
        return dict(a=nan, a_prime=nan, phi_deg=nan, cp=np.full(tsr.size, np.nan),
                    converged=np.zeros(shape, bool))
    out = {f: np.asarray(getattr(sol, f)) for f in FIELDS}
    out["cp"] = out.pop("cp_3_134")       # the snapshot's "cp" is the (3.134) sum
    return out


def write():
    data = {}
    for key, rotor, tsr, pitch, kw in cases():
        for f, v in solve(rotor, tsr, pitch, kw).items():
            data[f"{key}/{f}"] = v
    np.savez_compressed(SNAPSHOT, **data)
    return data


# ------------------------------------------------------------------ the book's HAWT answers
# ``python tests/bem_snapshot_cases.py book`` writes tests/data/hawt_book_snapshot.npz: what the
# HAWT pages of the book print (3.10 design rotor and its C_P-λ curves, 3.11 simplified method,
# 3.12 Wilson fit, 3.13 Phase VI torque and C_P), every ``Rotor.solve`` method, the outputs of
# ``operating_point`` and the optimum blade, computed from the code of ``main`` before the
# refactor of issues 20/22.  ``tests/test_hawt_book_snapshot.py`` compares to 1e-12 relative.

BOOK_SNAPSHOT = SNAPSHOT.parent / "hawt_book_snapshot.npz"
#: BEMSolution fields stored, by their names in the snapshot (key) and now (value).
SOLUTION_FIELDS = {"a": "a", "a_prime": "a_prime", "phi_deg": "phi_deg",
                   "alpha_deg": "alpha_deg", "cl": "cl", "cd": "cd", "F": "F",
                   "ct_local": "ct_local", "converged": "converged",
                   "high_induction": "high_induction", "propeller_brake": "propeller_brake",
                   "method": "element_method", "cn": "c_normal", "ct": "c_tangential",
                   "w": "w", "cp": "cp_3_134", "cp_torque": "cp", "ct_rotor": "ct"}
#: OperatingPoint fields stored (snapshot name -> name now).
OPERATING_FIELDS = {"tsr": "tsr", "torque": "torque", "power": "power", "thrust": "thrust",
                    "cp": "cp", "ct": "ct", "cp_3_134": "cp_3_134", "converged": "converged",
                    "unconverged_elements": "unconverged_elements"}


#: The optimum blade's column of the section pitch θ_p,i.
BLADE_SECTION_PITCH = "section_pitch_deg"


def _solution(prefix, sol, out):
    for old, new in SOLUTION_FIELDS.items():
        out[f"{prefix}/{old}"] = np.asarray(getattr(sol, new), dtype=float)


def _operating(prefix, op, out):
    for old, new in OPERATING_FIELDS.items():
        out[f"{prefix}/{old}"] = np.asarray(getattr(op, new), dtype=float)


def _blade_columns(blade):
    """The optimum blade's columns as a dict of arrays (a DataFrame or a frozen dataclass)."""
    frame = blade.to_frame() if hasattr(blade, "to_frame") else blade
    out = {c: frame[c].to_numpy(dtype=float) for c in ("r", "local_tsr", "phi_deg", "chord",
                                                         "twist_deg", "solidity")}
    out["section_pitch_deg"] = frame[BLADE_SECTION_PITCH].to_numpy(dtype=float)
    out["tip_pitch_deg"] = np.asarray(blade.pitch_deg, dtype=float)
    return out


def book_values():
    """key -> array of every HAWT number the book prints (and the solver outputs behind them)."""
    from wecode.hawt import figures as hawt_figures
    out = {}
    foil = wecode.hawt.s809_airfoil()
    design = wecode.hawt.design_rotor(7.0, 3, 5.0, foil, n_elements=20, hub_radius=0.5)
    out["3.10/design/pitch_deg"] = np.asarray(design.pitch_deg)
    for c, v in _blade_columns(design.blade).items():
        out[f"3.10/design/blade/{c}"] = v
    for span in ((2.5, 4.5), (1.5, 4.5)):
        b = wecode.hawt.design_rotor(7.0, 3, 5.0, foil, n_elements=20, hub_radius=0.5,
                                     linearize=True, span=span)
        key = f"3.10/linear_{span[0]}"
        out[f"{key}/coefficients"] = np.array([b.linear.a1, b.linear.b1, b.linear.a2,
                                               b.pitch_deg])
        out[f"{key}/cp_curve"] = np.asarray(b.rotor.cp(np.linspace(2.0, 14.0, 241),
                                                       b.pitch_deg, formula="3.134"))
    rotor = design.rotor
    for label, kw in (("bracketed", {}), ("method1", dict(method="method1")),
                      ("fixed_point", dict(method="fixed_point")),
                      ("no_tip_loss", dict(tip_loss=False)),
                      ("book_high_induction", dict(high_induction_model="book")),
                      ("induction_drag", dict(induction_drag=True))):
        _solution(f"3.10/solve/{label}", rotor.solve(7.0, design.pitch_deg, **kw), out)
    tsr = np.linspace(1.0, 15.0, 8)
    out["3.10/cp_curve_8"] = np.asarray(rotor.cp(tsr, design.pitch_deg, formula="3.134"))
    grid = np.linspace(0.5, 16.0, 63)
    for label, kw in (("bracketed", {}), ("method1", dict(method="method1")),
                      ("fixed_point", dict(method="fixed_point"))):
        sol = rotor.solve(grid, design.pitch_deg, **kw)
        _solution(f"3.10/sweep/{label}", sol, out)
    out["3.10/cp_curve_torque"] = np.asarray(rotor.cp(grid, design.pitch_deg,
                                                      formula="torque"))
    for tsr_d in (7.0, 6.0):
        d = wecode.hawt.design_rotor(tsr_d, 3, 5.0, foil, n_elements=20, hub_radius=0.5)
        out[f"3.10/ex1/{tsr_d}"] = np.array([d.rotor.solve(tsr_d, d.pitch_deg).cp_3_134,
                                             d.rotor.solve(tsr_d, d.pitch_deg,
                                                           tip_loss=False).cp_3_134])
    d2 = wecode.hawt.design_rotor(7.0, 2, 5.0, foil, n_elements=20, hub_radius=0.5)
    out["3.10/ex2/two_blades"] = np.array([d2.rotor.solve(7.0, d2.pitch_deg).cp_3_134,
                                           d2.rotor.solve(7.0, d2.pitch_deg,
                                                          tip_loss=False).cp_3_134])
    r = np.array([0.2, 1, 2, 3, 4, 5])
    gamma = np.array([61.0, 74.31002131, 84.89805553, 89.07195504, 91.25038415, 92.58003871])
    chord = np.array([0.7, 0.706025153, 0.436187551, 0.304517933, 0.232257636, 0.187279622])
    ingram = wecode.hawt.Rotor(5.0, 3, r, chord, 90.0 - gamma,
                               wecode.hawt.LinearAirfoil(0.0, 0.084, 0.0), hub_radius=0.01)
    _solution("3.10/ingram", ingram.solve(8.0, tip_loss=False), out)
    r_opt = wecode.hawt.element_midpoints(5.0, 20, 0.5)
    dp = foil.design_point()
    opt = wecode.hawt.optimum_blade(7.0, blades=3, radius=5.0, r=r_opt, cl_design=dp.cl,
                                    alpha_design_deg=dp.alpha_deg)
    for c, v in _blade_columns(opt).items():
        out[f"optimum_blade/{c}"] = v

    # 3.11: the WF-1 rotor by Method 1 and the simplified method
    wf1 = wecode.hawt.naca4415_wf1_airfoil()
    d10 = wecode.hawt.design_rotor(7.0, 3, 5.0, wf1, n_elements=10, hub_radius=0.5)
    for t in (7.0, 6.0, 5.0, 4.0):
        for label, kw in (("method1", dict(method="method1")),
                          ("simplified", dict(method="simplified")),
                          ("bracketed", {}), ("fixed_point", dict(method="fixed_point"))):
            _solution(f"3.11/wf1/{t}/{label}", d10.rotor.solve(t, d10.pitch_deg, **kw), out)
    g = hawt_figures.wf1_element_curves()
    for k, v in g.items():
        if isinstance(v, (float, int, np.ndarray)) and np.asarray(v).dtype.kind in "fi":
            out[f"3.11/figure_3_32/{k}"] = np.asarray(v, dtype=float)
    for pitch, kw in ((0.0, dict(tip_loss=False)), (2.0, dict(blades=3, r_over_R=0.75))):
        res = wecode.hawt.simplified_element(wf1, g["local_tsr"], g["solidity"], pitch, **kw)
        for k in ("alpha_deg", "phi_deg", "cl", "cd", "F", "a"):
            out[f"3.11/element_{pitch}/{k}"] = np.asarray(res[k], dtype=float)

    # 3.12: the Wilson fit and the ideal rotor
    lam = np.linspace(1.0, 20.0, 39)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)   # λ < 4: outside the fit's range
        for blades in (1, 2, 3):
            for ld in (np.inf, 25.0, 50.0, 85.0, 100.0):
                out[f"3.12/wilson/{blades}/{ld}"] = np.asarray(
                    wecode.hawt.wilson_max_power_coefficient(lam, blades, ld))
    out["3.12/ideal"] = np.asarray(wecode.hawt.ideal_max_power_coefficient(lam))

    # 3.13: NREL Phase VI
    pvi = wecode.hawt.nrel_phase_vi()
    speeds = np.arange(5.0, 25.01, 0.5)
    for label, kw in (("tip_loss", {}), ("no_tip_loss", dict(tip_loss=False)),
                      ("method1", dict(method="method1")),
                      ("fixed_point", dict(method="fixed_point"))):
        _operating(f"3.13/operating/{label}", pvi.operating_point(speeds, 71.9, 0.0, 1.246,
                                                                  **kw), out)
    out["3.13/torque_7ms"] = np.array([pvi.torque(7.0, 71.9, air_density=1.246),
                                       pvi.torque(7.0, 71.9, air_density=1.246,
                                                  tip_loss=False),
                                       pvi.torque(7.0, 71.9, air_density=1.225)])
    omega = 72.0 * np.pi / 30.0
    for label, kw in (("bracketed", {}), ("fixed_point", dict(method="fixed_point")),
                      ("method1", dict(method="method1"))):
        _solution(f"3.13/solve/{label}", pvi.solve(omega * pvi.radius / speeds, **kw), out)
    table = wecode.hawt.phase_vi_comparison()
    for c in table.columns:
        out[f"3.13/comparison/{c}"] = table[c].to_numpy(dtype=float)
    return out


def write_book():
    data = book_values()
    np.savez_compressed(BOOK_SNAPSHOT, **data)
    return data


if __name__ == "__main__":
    import sys
    import time
    t0 = time.perf_counter()
    if sys.argv[1:] == ["book"]:
        d = write_book()
        print(f"{len(d)} arrays, {time.perf_counter() - t0:.1f} s, "
              f"{BOOK_SNAPSHOT.stat().st_size / 1e3:.0f} kB")
        sys.exit()
    d = write()
    conv = [v for k, v in d.items() if k.endswith("/converged")]
    print(f"{len(conv)} cases, {sum(c.size for c in conv)} element-points, "
          f"{sum(int(c.sum()) for c in conv)} converged, {time.perf_counter() - t0:.1f} s, "
          f"{SNAPSHOT.stat().st_size / 1e3:.0f} kB")
