"""Benchmark: free flapping (4.75) of many initial flap angles, batched against a loop.

``wecode.hinge_spring.simulate_flapping`` integrates all initial conditions of an array ``beta0`` as one
system, so every right-hand-side evaluation is one numpy operation over all of them.  The
reference is the same integrator (DOP853, same tolerances, same output grid) called once per
initial condition from a plain Python loop, in the same process.
"""
from __future__ import annotations

import statistics
import time

import numpy as np

import wecode

REQUIRED_RATIO = 5.0


def _case():
    c = wecode.hinge_spring.hinge_spring_constants(1500.0, 20.0, 5.11, 3.93, 3.0)
    return 3.0, c.spring_term, c.offset_term, c.gravity_term


def run(n_conditions: int = 64, revolutions: float = 10.0, repeat: int = 3) -> dict:
    """Time both versions; return the times, the ratio and the largest difference."""
    omega, k, eps, g = _case()
    beta0 = np.linspace(-0.1, 0.1, n_conditions)

    def batched():
        return wecode.hinge_spring.simulate_flapping(beta0, omega, k, eps, g, revolutions=revolutions).beta

    def looped():
        return np.stack([wecode.hinge_spring.simulate_flapping(float(b), omega, k, eps, g,
                                                               revolutions=revolutions).beta
                         for b in beta0], axis=1)

    def timed(func, n):
        times, out = [], None
        for _ in range(n):
            t0 = time.perf_counter()
            out = func()
            times.append(time.perf_counter() - t0)
        return min(times), statistics.median(times), out

    batched()  # warm-up
    t_b, t_b_med, b_out = timed(batched, repeat)
    t_l, t_l_med, l_out = timed(looped, max(1, repeat - 1))
    return {
        "name": "simulate_flapping (4.75), batch of initial flap angles vs loop",
        "n_conditions": n_conditions,
        "revolutions": revolutions,
        "batched_s": round(t_b, 4),
        "looped_s": round(t_l, 4),
        "median_batched_per_condition_ms": round(1e3 * t_b_med / n_conditions, 3),
        "median_looped_per_condition_ms": round(1e3 * t_l_med / n_conditions, 3),
        "max_difference_rad": float(np.max(np.abs(b_out - l_out))),
        "ratio": round(t_l / t_b, 2),
        "required_ratio": REQUIRED_RATIO,
    }


if __name__ == "__main__":
    print(run())
