"""wecode's BEM against CCBlade in one process (reduced size); skipped without CCBlade.

``make benchmarks`` installs CCBlade (``pip install --no-deps wisdem==4.2.9``) and runs the
full benchmark (141 tip speed ratios, both rotors, required ratio 20, and the memory and
scaling figures of a 100 000-point map).  Here CCBlade runs on every 10th tip speed ratio and
only the same-answer part is asserted: timing ratios belong to ``make benchmarks``.
"""
import numpy as np
import pytest

from helpers import load_benchmark

bench = load_benchmark("bench_ccblade")
needs_ccblade = pytest.mark.skipif(bench.load_ccblade() is None,
                                   reason="CCBlade (wisdem 4.2.9) is installed by make benchmarks")


@needs_ccblade
def test_same_induction_as_ccblade():
    out = bench.run(n_tsr=141, repeats=1, cc_stride=10, memory=False)
    assert out["required_ratio"] == 20.0
    for case in ("a", "b"):
        # the same model gives the same element solution (CCBlade: Ning 2014, Buhl, tip loss)
        assert out[f"{case}_max_abs_a_difference"] < 1e-8


def test_linear_polar_matches_the_table():
    import wecode
    foil = wecode.hawt.s809_airfoil()
    polar = bench.LinearPolar(foil)
    for alpha in (-3.0, 4.3, 11.0, 40.0):
        cl, cd = polar.evaluate(np.radians(alpha), 1e6)
        assert cl == pytest.approx(float(foil.cl(alpha)), rel=1e-12, abs=1e-14)
        assert cd == pytest.approx(float(foil.cd(alpha)), rel=1e-12, abs=1e-14)
