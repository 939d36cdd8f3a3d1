"""The vectorised BEM solver against the scalar loop of the same algorithm (reduced size).

Only the same-answer part runs here; the timing ratio is ``make benchmarks``'
(``benchmarks/bench_bem.py``, required ratio 50), out of the default test run."""
import numpy as np

from helpers import load_benchmark


def _bench():
    return load_benchmark("bench_bem")


def test_vectorised_matches_scalar_loop():
    # the scalar loop on every 20th tip speed ratio; no time is asserted
    out = _bench().run(n_tsr=141, scalar_stride=20, repeats=1, scalar_repeats=1)
    assert out["max_abs_cp_difference"] < 1e-10
    assert out["required_ratio"] == 50.0
    assert np.isfinite(out["vectorised_us_per_element_point"])
