"""The rotors, operating points and solver options of the BEM snapshot (tests/data/bem_snapshot.npz).

``python tests/bem_snapshot_cases.py`` writes the snapshot from the solver as it is; the test
``tests/test_hawt_bem_snapshot.py`` solves the same cases and compares.  The snapshot was
written before the solver was rewritten on one element kernel (issue 12), so it pins the
answers of the original code: a, a′, φ and C_P to 1e-9 on every element that converged then,
and no element that converged then may fail now.
"""
from __future__ import annotations

import pathlib

import numpy as np

import wecode

SNAPSHOT = pathlib.Path(__file__).resolve().parent / "data" / "bem_snapshot.npz"
FIELDS = ("a", "a_prime", "phi_deg", "cp", "converged")


def _design_rotor(foil, lam=7.0, n=20, hub=0.5, R=5.0, B=3):
    dp = foil.design_point()
    r = wecode.hawt.element_midpoints(R, n, hub)
    blade = wecode.hawt.optimum_blade(lam, B, R, r, dp.cl, dp.alpha_deg)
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


def rotors():
    """name -> (rotor, linear airfoils?) for every rotor of the snapshot."""
    out = {"s809_design": (_design_rotor(wecode.hawt.s809_airfoil()), False),
           "naca4415_design": (_design_rotor(wecode.hawt.naca4415_wf1_airfoil(), n=12), True),
           "phase_vi": (wecode.hawt.nrel_phase_vi(), False)}
    for seed in range(5):
        out[f"random_{seed}"] = (_random_rotor(seed), seed % 2 == 0)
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
        "m2_book": dict(method=2, high_induction="book"),
        "m2_buhl_drag": dict(method=2, induction_drag=True),
        "m2_book_drag_notip": dict(method=2, high_induction="book", induction_drag=True,
                                   tip_loss=False),
        "m1": dict(method=1),
        "m1_notip": dict(method=1, tip_loss=False),
        "fixed_point": dict(method="fixed_point", max_iter=300),
        "fixed_point_book_relax": dict(method="fixed_point", high_induction="book",
                                       max_iter=300, relaxation=0.5),
    }
    if linear:
        out["simplified"] = dict(method="simplified")
        out["simplified_notip"] = dict(method="simplified", tip_loss=False)
    return out


def cases():
    """Yield (key, rotor, tsr, pitch, kwargs) for every case."""
    tsr, pitch = operating_points()
    for name, (rotor, linear) in rotors().items():
        for label, kw in options(linear).items():
            yield f"{name}/{label}", rotor, tsr, pitch, kw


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
    return {f: np.asarray(getattr(sol, f)) for f in FIELDS}


def write():
    data = {}
    for key, rotor, tsr, pitch, kw in cases():
        for f, v in solve(rotor, tsr, pitch, kw).items():
            data[f"{key}/{f}"] = v
    np.savez_compressed(SNAPSHOT, **data)
    return data


if __name__ == "__main__":
    import time
    t0 = time.perf_counter()
    d = write()
    conv = [v for k, v in d.items() if k.endswith("/converged")]
    print(f"{len(conv)} cases, {sum(c.size for c in conv)} element-points, "
          f"{sum(int(c.sum()) for c in conv)} converged, {time.perf_counter() - t0:.1f} s, "
          f"{SNAPSHOT.stat().st_size / 1e3:.0f} kB")
