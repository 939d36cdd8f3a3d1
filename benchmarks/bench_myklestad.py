"""Benchmark: first three frequencies of a 100-station rotating blade by the Myklestad method.

The vectorised ``wecode.beams.myklestad_frequencies`` evaluates the sequence equations for all trial
frequencies of a search step in each numpy operation.  The reference is the same search (same
trial grid, same bracket subdivision, same stopping rule) with the sequence equations evaluated
by a plain Python loop over the trial frequencies, one float at a time, in the same process.
"""
from __future__ import annotations

import statistics
import time

import numpy as np

import wecode
from wecode.beams import myklestad as _mk

# 10, not 20, since the refinement became Illinois (wecode._roots, issue 13): it needs ~5
# determinant evaluations per root where the sub-grid passes took ~200, which made the scalar
# baseline 2.5x faster while the vectorised time stayed the same (about 30 ms here).
REQUIRED_RATIO = 10.0


def _scalar_determinant_factory(co):
    """Δ(ω) by a Python loop over trial frequencies and stations (floats only)."""
    cols = [co[k][0].tolist() for k in ("m", "a", "c", "d", "l", "e", "p", "q")]
    rows = list(zip(*cols))

    def one(w):
        lam = w * w
        y1, t1, y2, t2 = 1.0, 0.0, 0.0, 1.0
        m1 = s1 = m2 = s2 = 0.0
        for m, a, c, d, ln, e, p, q in rows:
            s1 -= m * lam * y1
            s2 -= m * lam * y2
            m1 = d * (m1 - a * s1 + c * t1)
            m2 = d * (m2 - a * s2 + c * t2)
            y1 += ln * t1 + p * m1 + q * s1
            y2 += ln * t2 + p * m2 + q * s2
            t1 += e * m1 + p * s1
            t2 += e * m2 + p * s2
        return y1 * t2 - y2 * t1

    def det(omega):
        flat = [one(w) for w in np.asarray(omega, float).ravel().tolist()]
        return np.array(flat).reshape(np.shape(omega))

    return det


def _blade(n_stations):
    # A uniform rotating blade, L^4 = 1e6 m^4, sqrt(EI/(rho L^4)) = 1 rad/s (Bir 2009 case).
    return wecode.beams.uniform_beam_stations(1.0e8, 100.0, 31.623, n_stations)


def run(n_stations: int = 100, rotor_speed: float = 6.0, repeat: int = 7) -> dict:
    """Time both versions; return the best and median times, the ratio and the frequencies."""
    m, ei, ln = _blade(n_stations)
    speed = np.array([rotor_speed])
    co = wecode.beams.myklestad_transfer(m, ei, ln, speed).coefficients
    scalar_det = _scalar_determinant_factory(co)

    def vectorised():
        return wecode.beams.myklestad_frequencies(m, ei, ln, rotor_speed, 3)

    def scalar():
        return _mk._solve(m, ei, ln, speed, 3, 0.0, 1e-12, det=scalar_det)[0][0]

    def timed(func, n):
        times = []
        for _ in range(n):
            t0 = time.perf_counter()
            out = func()
            times.append(time.perf_counter() - t0)
        return min(times), statistics.median(times), out

    vectorised()  # warm-up (imports, caches)
    t_vec, t_vec_median, f_vec = timed(vectorised, repeat)
    t_scalar, t_scalar_median, f_scalar = timed(scalar, max(2, repeat // 3))
    return {
        "name": "myklestad_frequencies, 3 modes, rotating blade",
        "n_stations": n_stations,
        "rotor_speed_rad_s": rotor_speed,
        "ratio": t_scalar / t_vec,          # best of the repeats, each version
        "required_ratio": REQUIRED_RATIO,
        "vectorised_ms": 1e3 * t_vec,
        "vectorised_median_ms": 1e3 * t_vec_median,
        "scalar_loop_ms": 1e3 * t_scalar,
        "scalar_loop_median_ms": 1e3 * t_scalar_median,
        "frequencies_rad_s": [round(float(f), 6) for f in f_vec],
        "max_difference_rad_s": float(np.max(np.abs(f_vec - f_scalar))),
    }


if __name__ == "__main__":
    print(run())
