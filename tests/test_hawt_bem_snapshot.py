"""The BEM solver gives the answers it gave before its rewrite (issue 12).

``tests/data/bem_snapshot.npz`` holds a, a′, φ, C_P and ``converged`` of the original
``Rotor.solve`` on 8 rotors (the Section 3.10 S809 and NACA 4415 designs, NREL Phase VI with its
element-wise tables, five random rotors with tabulated or linear airfoils), 36 operating points
(λ 0.5-20, pitch -4° to 20°) and every method and option set; it was written by
``python tests/bem_snapshot_cases.py`` before the rewrite.  Every element that converged then
must converge now, with the same a, a′ and φ to 1e-9, and C_P at every operating point whose
elements all converged must agree to 1e-9.
"""
import warnings

import numpy as np
import pytest

import bem_snapshot_cases as cases

SNAP = np.load(cases.SNAPSHOT)
CASES = list(cases.cases())


@pytest.mark.parametrize("key, rotor, tsr, pitch, kw", CASES, ids=[c[0] for c in CASES])
def test_solution_equals_the_snapshot(key, rotor, tsr, pitch, kw):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        new = cases.solve(rotor, tsr, pitch, kw)
    was = SNAP[f"{key}/converged"]
    assert not np.any(was & ~new["converged"]), "an element that converged before now fails"
    for f in ("a", "a_prime", "phi_deg"):
        old = SNAP[f"{key}/{f}"]
        np.testing.assert_allclose(new[f][was], old[was], rtol=0, atol=1e-9, err_msg=f)
    all_conv = was.all(axis=-1)
    np.testing.assert_allclose(new["cp"][all_conv], SNAP[f"{key}/cp"][all_conv], rtol=1e-9,
                               atol=1e-12, err_msg="cp")


def test_snapshot_is_broad():
    keys = {k.rsplit("/", 1)[0] for k in SNAP.files}
    assert keys == {c[0] for c in CASES}
    conv = np.concatenate([SNAP[k].ravel() for k in SNAP.files if k.endswith("/converged")])
    assert conv.size > 30000 and 0.8 < conv.mean() < 1.0
    assert cases.SNAPSHOT.stat().st_size < 1_000_000
