"""Every exercise-specific slip is named when an answer makes it (the exercises of issue 25,
item 6, and any other whose slip moves a part outside its tolerance).

For each slip of each exercise: the right answer with the slip's values put in gets, for
every part that the slip moves outside its tolerance, that part marked wrong and the slip's
hint in the message.  A slip whose lambda were changed (or a hint reworded in the catalogue
without its trigger) fails here.
"""
from __future__ import annotations

import numpy as np
import pytest

from wecode import exercises

#: Slips that stay within the part's tolerance at the book's numbers (named only for seeds):
#: the dropped 1/(2B) of (3.145) moves the C_l/C_d of ex-3-12-3 by less than 1 %.
WITHIN_TOLERANCE = {"ex-3-12-3"}

CASES = [(label, i) for label in exercises.labels()
         for i, slip in enumerate(exercises.exercise(label).slips) if not slip.accept]


def _right(label) -> dict:
    ex = exercises.exercise(label)
    a = exercises.answer(label)
    return dict(a) if len(ex.parts) > 1 else {ex.parts[0].name: a}


@pytest.mark.parametrize("label, index", CASES, ids=[f"{lb}:{i}" for lb, i in CASES])
def test_the_slip_is_named(label, index):
    ex = exercises.exercise(label)
    slip = ex.slips[index]
    right = _right(label)
    parts = {p.name: p for p in ex.parts}
    wrong = {k: np.asarray(v, float).tolist() for k, v in
             slip.value(exercises.params(label), right).items() if k in parts}
    moved = [k for k, v in wrong.items()
             if not parts[k].close(v, np.asarray(right[k], float))]
    if label in WITHIN_TOLERANCE:
        assert not moved, f"{label}: the slip now moves a part; drop it from WITHIN_TOLERANCE"
        return
    assert moved, f"{label}: the slip does not move any part outside its tolerance"
    r = exercises.check(label, dict(right, **wrong))
    assert not r.ok
    for k in moved:
        assert not r.parts[k], (k, r.message)
    first_words = slip.hint.split(":")[0][:30]
    assert first_words in r.message, (slip.hint, r.message)
