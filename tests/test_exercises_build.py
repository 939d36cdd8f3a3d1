"""check_implementation at the edges of its tolerances, and the hints it gives.

``RTOL`` is the specification of each build-it-yourself check (typed here, not read from
wecode.exercises.build): a student's function off by 0.3 of it passes, by 3 times it fails; a
near miss (5e-5 relative) fails with the advice to tighten the convergence tolerance; a slip no
hint knows names the cases that differ; wecode's own functions are refused.
"""
from __future__ import annotations

import functools
import inspect

import numpy as np
import pytest

from wecode import exercises

#: the relative tolerance of each check: the course's specification
RTOL = dict(bem_element=1e-5, simplified_alpha=1e-9, streamtube=1e-5,
            myklestad_determinant=2e-6, flap_rhs=1e-9)
NAMES = sorted(RTOL)


def typed_by_a_student(name):
    """The model answer's source run in a namespace of its own, as a notebook cell runs it."""
    namespace = {"np": np, "__name__": "__main__"}
    exec(inspect.getsource(exercises.reference(name)), namespace)
    return namespace[name]


def off_by(name, rel):
    """The student's function with every output ``rel`` (relative) off."""
    fn = typed_by_a_student(name)
    if name == "myklestad_determinant":      # the check finds the roots: move the roots
        return lambda omega, *a, **k: fn(omega * (1 + rel), *a, **k)
    return lambda *a, **k: np.asarray(fn(*a, **k), float) * (1 + rel)


def test_every_implementation_is_specified():
    assert set(RTOL) == set(exercises.implementations())


@pytest.mark.parametrize("name", NAMES)
def test_inside_passes_outside_fails(name):
    assert exercises.check_implementation(name, typed_by_a_student(name)).ok
    for rel in (0.3 * RTOL[name], -0.3 * RTOL[name]):
        r = exercises.check_implementation(name, off_by(name, rel))
        assert r.ok, r.message
    for rel in (3 * RTOL[name], -3 * RTOL[name]):
        r = exercises.check_implementation(name, off_by(name, rel))
        assert not r.ok, (rel, r.message)


@pytest.mark.parametrize("name", NAMES)
def test_a_near_miss_fails_and_says_tighten(name):
    r = exercises.check_implementation(name, off_by(name, 5e-5))
    assert not r.ok
    if 30 * RTOL[name] > 5e-5:               # within thirty tolerances: a near miss
        assert "close: tighten your convergence tolerance" in r.message, r.message
    r = exercises.check_implementation(name, off_by(name, 0.05))
    assert not r.ok and "close" not in r.message, r.message


@pytest.mark.parametrize("name", NAMES)
def test_wecodes_own_functions_are_refused(name):
    ref = exercises.reference(name)
    for fn in (ref, functools.partial(ref)):
        r = exercises.check_implementation(name, fn)
        assert not r.ok and "write your own" in r.message, r.message


def test_a_topic_function_is_refused_and_a_non_function_raises():
    from wecode import hinge_spring
    r = exercises.check_implementation("flap_rhs", hinge_spring.flap_acceleration)
    assert not r.ok and "write your own" in r.message
    with pytest.raises(ValueError, match="fn"):
        exercises.check_implementation("flap_rhs", 3.0)


def test_an_unknown_slip_names_the_cases_that_differ():
    model = typed_by_a_student("bem_element")

    def three_blades_always(local_tsr, solidity, twist_deg, r_over_R, blades, cl0,
                            cl_alpha_per_deg):
        return model(local_tsr, solidity, twist_deg, r_over_R, 3, cl0, cl_alpha_per_deg)
    r = exercises.check_implementation("bem_element", three_blades_always)
    assert not r.ok
    first = r.message.split("case ")[1].split(" of")[0]
    assert "no known slip matches" in r.message
    assert f"case {first} (" in r.message and "blades=2" in r.message.split("hint:")[1]
    assert "cases differ" in r.message and "agree" in r.message, r.message
    # only the two-bladed cases differ, and the message lists them
    differ = r.message.split("cases differ (")[1].split(")")[0]
    assert differ and all(s.strip().isdigit() for s in differ.split(","))


def test_a_loose_convergence_tolerance_is_a_near_miss():
    src = inspect.getsource(exercises.reference("bem_element")).replace("1e-12", "3e-5")
    namespace = {"np": np, "__name__": "__main__"}
    exec(src, namespace)
    r = exercises.check_implementation("bem_element", namespace["bem_element"])
    assert not r.ok and "close: tighten your convergence tolerance" in r.message, r.message


@pytest.mark.parametrize("name", ["bem_element", "streamtube", "flap_rhs"])
def test_one_wrong_output_fails(name):
    """Every output is compared (np.all): a function right in all but its last output fails."""
    fn = typed_by_a_student(name)

    def last_off(*a, **k):
        out = np.array(fn(*a, **k), float)
        out[-1] = out[-1] * (1 + 3 * RTOL[name]) + 3e-6
        return out
    r = exercises.check_implementation(name, last_off)
    assert not r.ok, r.message
