"""The HAWT numbers the book prints stay what they were before the refactor of issues 20/22.

``tests/data/hawt_book_snapshot.npz`` was written by ``python tests/bem_snapshot_cases.py book``
from the code of ``main`` before the change (commit 079bde3): the 3.10 design rotor, its blade
and its C_P-λ curves, every ``Rotor.solve`` method and option on it, the 3.11 WF-1 rotor by
Method 1 and the simplified method, the 3.12 Wilson fit and ideal rotor, the 3.13 Phase VI
operating points, torques and comparison table, and the optimum blade.  Every array must agree
to 1e-12 relative, except the keys in :data:`CHANGED`: numbers that issue 22 found wrong, each
listed in CHANGELOG.md with its old and new value.
"""
import re

import numpy as np
import pytest

import bem_snapshot_cases as cases

SNAP = np.load(cases.BOOK_SNAPSHOT)

#: key pattern -> why the number changed (CHANGELOG.md, "Unreleased", changed numbers).
CHANGED = {
    # the fixed point: elements that settled on a root other than the bracketed (largest-φ)
    # one, or that did not converge, are now flagged with NaN (issue 22); the (3.126) start is
    # replaced where it leaves (−1, 1]
    r"3\.1[013]/.*fixed_point.*": "fixed point flags other roots (issue 22)",
    r"3\.13/comparison/.*fixed-point.*": "fixed point flags other roots (issue 22)",
    # Method 1: the Phase VI tip element at 11.5 m/s settled 7.5e-4° from the bracketed root
    # (a 0.36412 against 0.36415): flagged, with the rotor sums of that point
    r"3\.13/(solve|operating)/method1/.*": "Method 1 differs from the bracketed root: flagged",
    # (3.132) as printed: the tip element is solved only by the propeller brake state
    # (a = 1.069, φ = −0.58°), beyond momentum theory: flagged
    r"3\.10/solve/book_high_induction/.*": "propeller brake state flagged (issue 22)",
    # the linear blade at λ = 12.25: the root element's largest-φ root was hidden between two
    # grid points; C_P (3.134) 0.14843 -> 0.14394
    r"3\.10/linear_2\.5/cp_curve": "largest-φ root no longer hidden by the grid (issue 22)",
}


@pytest.fixture(scope="module")
def now():
    return cases.book_values()


def _changed(key):
    return next((why for pat, why in CHANGED.items() if re.fullmatch(pat, key)), None)


def test_same_keys(now):
    assert set(now) == set(SNAP.files)


def test_book_numbers_unchanged(now):
    bad = []
    for key in SNAP.files:
        if _changed(key):
            continue
        old, new = SNAP[key], np.asarray(now[key], dtype=float)
        if old.shape != new.shape or not np.allclose(new, old, rtol=1e-12, atol=1e-15,
                                                     equal_nan=True):
            bad.append(key)
    assert not bad, f"{len(bad)} book numbers changed: {bad[:20]}"


def test_changed_numbers_are_few(now):
    """The listed changes are real (each pattern matches a key that did change)."""
    for pat in CHANGED:
        keys = [k for k in SNAP.files if re.fullmatch(pat, k)]
        assert keys, pat
        assert any(not np.allclose(now[k], SNAP[k], rtol=1e-12, atol=1e-15, equal_nan=True)
                   for k in keys), f"{pat} is listed as changed but is not"
