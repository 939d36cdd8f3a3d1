"""The Myklestad benchmark: vectorised search against a scalar loop over trial frequencies.

The same answer runs by default; the speed ratio is a ``benchmark`` test, deselected by default
(``-m "not benchmark"`` in pyproject.toml) and run by ``make benchmarks``.
"""

import numpy as np
import pytest

import wecode
from helpers import load_benchmark


@pytest.fixture(scope="module")
def bench():
    return load_benchmark("bench_myklestad")


@pytest.mark.equation("4.38")
def test_benchmark_gives_the_same_answer(bench):
    result = bench.run(n_stations=100, repeat=1)
    # Same algorithm, same answer.
    assert result["max_difference_rad_s"] < 1e-9
    np.testing.assert_allclose(result["frequencies_rad_s"],
                               wecode.beams.myklestad_frequencies(*bench._blade(100), 6.0, 3),
                               rtol=1e-6)   # the benchmark reports rounded frequencies


@pytest.mark.benchmark
def test_benchmark_ratio(bench):
    result = bench.run(n_stations=100, repeat=5)
    # `make benchmarks` requires the full ratio (benchmarks/run.py); a loaded 2-core machine
    # swings the measured ratio by about 2x, so this keeps half of it (a loop-based search
    # gives ~1).
    assert result["ratio"] >= result["required_ratio"] / 2, result
