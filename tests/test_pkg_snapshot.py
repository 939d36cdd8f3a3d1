"""The Myklestad, FEM, flap-model, loads, vibration and mechanics results the book prints are
unchanged by the move of the solvers onto the registered kernels (issue 20).

``tests/data/pkg_snapshot.npz`` was written by ``python tests/pkg_snapshot_cases.py`` from
``main`` at commit 079bde3, before the change; every quantity must agree to 1e-12 relative.
"""
import numpy as np
import pytest

import pkg_snapshot_cases as cases

SNAP = np.load(cases.SNAPSHOT)


@pytest.fixture(scope="module")
def now():
    """The results of today's code, computed once, when the first test asks (not at import,
    which every test process does when it collects)."""
    return cases.results()


def test_snapshot_has_the_same_quantities(now):
    assert set(SNAP.files) == set(now)
    assert len(now) > 80


@pytest.mark.parametrize("key", sorted(SNAP.files))
def test_result_equals_the_snapshot(now, key):
    np.testing.assert_allclose(now[key], SNAP[key], rtol=1e-12, atol=0, err_msg=key)
