"""Section 3.14: the vectorised stream tube solvers give the answers of a scalar loop of the same
algorithm, the baseline of ``benchmarks/bench_vawt.py``.

The timing ratio (20x required on a 100-point curve) is measured by ``make benchmarks`` only, not
in the default test run, where a loaded machine could fail it with no fault in the code.  What
stays here is what makes that ratio meaningful: both codes compute the same C_P.
"""
import numpy as np

from helpers import load_benchmark
from wecode import vawt


def test_vectorised_solvers_agree_with_the_scalar_loop():
    mod = load_benchmark("bench_vawt")
    tsr = np.linspace(1.0, 8.0, 15)
    sigma = 0.1
    airfoil = vawt.SymmetricLinearAirfoil(mod.CLA, mod.CD0)
    single = vawt.single_streamtube(tsr, sigma, airfoil)
    multiple = vawt.multiple_streamtube(tsr, sigma, airfoil)
    assert single.converged.all() and multiple.converged.all()
    np.testing.assert_allclose(single.cp, mod.single_streamtube_scalar(tsr, sigma),
                               rtol=0, atol=1e-12)
    np.testing.assert_allclose(multiple.cp, mod.multiple_streamtube_scalar(tsr, sigma),
                               rtol=0, atol=1e-12)

