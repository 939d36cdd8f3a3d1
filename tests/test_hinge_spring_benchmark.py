"""The flapping benchmark: batched initial conditions against a loop, same answer, faster.

The same answer runs by default; the speed ratio is a ``benchmark`` test, deselected by default
(``-m "not benchmark"`` in pyproject.toml) and run by ``make benchmarks``.
"""

import pytest
from helpers import load_benchmark


@pytest.fixture(scope="module")
def bench():
    return load_benchmark("bench_hinge_spring")


@pytest.mark.equation("4.75")
def test_benchmark_gives_the_same_answer(bench):
    result = bench.run(n_conditions=16, revolutions=2.0, repeat=1)
    assert result["max_difference_rad"] < 1e-8


@pytest.mark.benchmark
def test_benchmark_ratio(bench):
    result = bench.run(n_conditions=16, revolutions=2.0, repeat=2)
    assert result["ratio"] >= result["required_ratio"], result
