"""The Myklestad, FEM, flap-model, loads, vibration and mechanics results the book prints are
unchanged by the move of the solvers onto the registered kernels (issue 20).

``tests/data/pkg_snapshot.npz`` was written by ``python tests/pkg_snapshot_cases.py`` from
``main`` at commit 079bde3, before the change; every quantity must agree to 1e-12 relative.
"""
import numpy as np
import pytest

import pkg_snapshot_cases as cases

SNAP = np.load(cases.SNAPSHOT)
NOW = cases.results()


def test_snapshot_has_the_same_quantities():
    assert set(SNAP.files) == set(NOW)
    assert len(NOW) > 80


@pytest.mark.parametrize("key", sorted(SNAP.files))
def test_result_equals_the_snapshot(key):
    rtol, atol = 1e-12, 0.0
    if key.startswith("beams/myklestad"):
        # Issue 27: the Myklestad search orthonormalises its two passes (no cancellation at
        # high tension).  Its roots stop at a bracket of 1e-12 relative (rtol), so two
        # searches agree to about twice that; mode shapes are normalised to 1 at the tip and
        # differ by rounding (< 1e-12) only near the clamp, where they vanish.
        rtol, atol = 3e-12, (1e-12 if key.endswith("deflection") else 0.0)
    np.testing.assert_allclose(NOW[key], SNAP[key], rtol=rtol, atol=atol, err_msg=key)
