"""wecode.exercises: every book exercise is checkable, right answers pass, wrong ones get a hint.

The answers themselves are checked against the worked solutions' numbers by
tests/test_exercises_ch3.py and ch4.py (independently of this module); here: the coverage of
the book's labels, the levels, that ``check`` accepts ``answer`` and refuses perturbed answers
without printing the reference, the hints for known slips (including a printed erratum), that
the answers are computed by wecode (the registered equations run), and the design problems.
"""
from __future__ import annotations

import math
import pathlib
import re

import numpy as np
import pytest

from wecode import exercises
from wecode.exercises import LEVELS

from conftest import executed_equations

BOOK = pathlib.Path(__file__).resolve().parents[1] / "book"


def _book_exercises():
    """{label: lead word} of every exercise on the book's pages (``{wecode-exercise} label``).

    The lead word ("**Compute.**") is the first words of the statement in wecode.exercises,
    which the directive renders.
    """
    found = {}
    for page in BOOK.rglob("*.md"):
        text = page.read_text(encoding="utf-8")
        for label in re.findall(r"^```\{wecode-exercise\} (\S+)$", text, re.M):
            lead = re.match(r"\*\*([^*]+)\*\*", exercises.exercise(label).statement)
            found[label] = lead.group(1).rstrip(".").strip() if lead else ""
    return found


BOOK_EXERCISES = _book_exercises()
LEAD_TO_LEVEL = {"Compute": "apply", "Compute a limit": "apply", "Predict, then check":
                 "analyse", "Explain a trend": "analyse", "Change a design parameter": "design"}


def test_labels_are_the_books_exercise_labels():
    assert len(BOOK_EXERCISES) >= 34
    assert set(exercises.labels()) == set(BOOK_EXERCISES)
    assert len(exercises.labels()) == len(set(exercises.labels()))


def test_every_exercise_has_a_level_matching_its_kind():
    for label in exercises.labels(designs=True):
        assert exercises.level(label) in LEVELS, label
    for label, lead in BOOK_EXERCISES.items():
        if lead in LEAD_TO_LEVEL:
            assert exercises.level(label) == LEAD_TO_LEVEL[lead], (label, lead)
    chapters = {lab.split("-")[1] for lab in exercises.labels(designs=True)
                if exercises.level(lab) == "design" and lab.startswith("design-")}
    assert chapters == {"3", "4"}          # an open design problem in each chapter


def test_at_least_80_per_cent_are_checked_automatically():
    assert exercises.auto_checked_fraction() >= 0.8
    for label in exercises.labels():
        ex = exercises.exercise(label)
        assert ex.free_text == (exercises.answer(label) is None), label
        if ex.free_text:
            assert exercises.rubric(label)


def _perturb(ex, value):
    """A wrong answer: every number moved by 15 % (30 % of the tolerance at least), every
    choice changed; dicts for several parts."""
    if ex.design is None and len(ex.parts) == 1:
        value = {ex.parts[0].name: value}
    wrong = {}
    for part in ex.parts:
        v = value[part.name]
        if part.kind == "choice":
            wrong[part.name] = next(c for c in part.choices if c != v)
        else:
            arr = np.asarray(v, float)
            wrong[part.name] = (arr * 1.15 + 3 * (part.atol + 0.02)).tolist()
    return wrong


def _digits(value):
    """The reference numbers as a student would see them printed (3 significant digits)."""
    out = []
    for v in np.atleast_1d(np.asarray(value, float)).ravel():
        if v != 0 and np.isfinite(v):
            out.append(f"{v:.3g}")
    return out


@pytest.mark.parametrize("label", exercises.labels())
def test_right_answer_passes_and_a_wrong_one_fails_without_the_answer(label):
    ex = exercises.exercise(label)
    right = exercises.answer(label)
    result = exercises.check(label, right)
    assert result.ok, result.message
    assert result.message.startswith(f"{label}: right")
    wrong = _perturb(ex, right)
    bad = exercises.check(label, wrong)
    assert not bad.ok and "not yet" in bad.message, bad.message
    assert not any(bad.parts.values()), bad.message
    numbers = right if isinstance(right, dict) else {ex.parts[0].name: right}
    for part in ex.parts:
        if part.kind != "choice":
            for shown in _digits(numbers[part.name]):
                if len(shown.replace(".", "").lstrip("0-")) >= 3:
                    assert shown not in bad.message, (shown, bad.message)
    # the answer as a list in the order of the parts is read the same way
    if isinstance(right, dict) and ex.design is None:
        assert exercises.check(label, [right[p.name] for p in ex.parts]).ok


def test_no_answer_and_malformed_answers_say_what_is_expected():
    r = exercises.check("ex-3-12-1", None)
    assert not r.ok and "no answer yet" in r.message and "cp_two" in r.message
    r = exercises.check("ex-3-12-1", dict(cp_2=0.48))
    assert not r.ok and "unknown part" in r.message
    r = exercises.check("ex-3-12-1", dict(cp_two="0.48"))
    assert not r.ok and "cp_three: missing" in r.message and "not text" in r.message
    with pytest.raises(KeyError, match="unknown exercise"):
        exercises.check("ex-9-9-9", 1.0)
    with pytest.raises(ValueError, match="seed"):
        exercises.check("ex-3-12-1", 1.0, seed=-3)
    assert "cp_two=None" in exercises.template_for("ex-3-12-1")


def _hint(label, **change):
    right = exercises.answer(label)
    return exercises.check(label, dict(right, **change))


def test_hints_name_the_slip():
    a = exercises.answer("ex-3-11-1")
    # degrees vs radians
    r = exercises.check("ex-3-11-1", dict(a, alpha_deg=math.radians(a["alpha_deg"])))
    assert "alpha_deg: this is the value in radians" in r.message
    # F kept although the exercise asks for F = 1: the with-tip-loss values of the page
    with_f = dict(alpha_deg=6.70, cl=0.999, a=0.381)
    r = exercises.check("ex-3-11-1", with_f)
    assert r.message.count("this is the value with tip loss") == 3, r.message
    # Hz for rad/s, swapped, a missing factor 2
    a = exercises.answer("ex-4-3-2-1-1")
    r = exercises.check("ex-4-3-2-1-1", dict(omega_n=a["f_n"], f_n=a["omega_n"],
                                             critical_damping=a["critical_damping"] / 2))
    assert "swapped" in r.message and "the factor 2 is missing" in r.message
    # units: kN m for N m
    a = exercises.answer("ex-4-3-1-1")
    r = exercises.check("ex-4-3-1-1", dict(moment=a["moment"] / 1e3, stress=a["stress"]))
    assert "kilo-units" in r.message and r.parts == {"moment": False, "stress": True}
    # direction, and "close" only within three tolerances (rtol 0.003 here)
    r = exercises.check("ex-4-3-2-2-3", exercises.answer("ex-4-3-2-2-3") * 1.3)
    assert "too high" in r.message and "close" not in r.message
    r = exercises.check("ex-4-3-2-2-3", exercises.answer("ex-4-3-2-2-3") * 0.992)
    assert "a little too low" in r.message and "close" in r.message
    r = exercises.check("ex-4-3-2-2-3", exercises.answer("ex-4-3-2-2-3") * 0.99)
    assert "too low" in r.message and "close" not in r.message and "little" not in r.message
    # exercise-specific: the arm of the ideal thrust, per cent of the wrong base
    r = _hint("ex-4-4-1-1", flap_moment=exercises.answer("ex-4-4-1-1")["flap_moment"] * 0.75)
    assert "2R/3" in r.message
    a = exercises.answer("ex-3-12-1")
    r = _hint("ex-3-12-1", percent=100 * (a["cp_three"] - a["cp_two"]) / a["cp_three"])
    assert "relative to the lower" in r.message
    r = exercises.check("ex-4-3-2-2-2", 0.75)
    assert "1/L^2, not 1/L" in r.message
    # choices take synonyms and refuse the other word
    assert _hint("ex-3-12-2", direction="falls").ok
    assert "not this one" in _hint("ex-3-12-2", direction="rise").message


def test_the_printed_erratum_is_recognised_and_flagged():
    """Ex. 4.4.2-1 with (4.59) as printed, (1 - e)^3: accepted, and the note says why."""
    a = exercises.answer("ex-4-4-2-1")
    e = a["e"]
    assert a["I_b"] == pytest.approx(9000 * 40**2 / 3 * (1 - e) ** 2)     # the corrected form
    printed = a["I_b"] * (1 - e)
    assert round(printed, -3) == 4153000 and round(a["I_b"], -3) == 4358000
    r = exercises.check("ex-4-4-2-1", dict(a, I_b=printed, K_beta=2.5**2 * printed))
    assert r.ok and "(4.59) as printed" in r.message and "Errata" in r.message
    r = exercises.check("ex-4-4-2-3", exercises.answer("ex-4-4-2-3") / (1 - e))
    assert r.ok and "(4.59) as printed" in r.message
    assert "(1 - e)^3" in exercises.rubric("ex-4-4-2-1")


def test_answers_are_computed_by_wecode():
    """The registered equations run when an answer is computed (nothing is stored)."""
    from wecode.exercises import _api, _core, chapter3, chapter4, extras
    for module in (_api, _core, chapter3, chapter4, extras):   # nothing computed before counts
        for obj in vars(module).values():
            if hasattr(obj, "cache_clear"):
                obj.cache_clear()
    with executed_equations() as seen:
        exercises.answer("ex-3-12-1")
        exercises.answer("ex-4-4-2-1", seed=11)
        exercises.answer("ex-4-3-2-1-3")
    assert {"3.145", "4.57", "4.58", "4.59", "4.27"} <= seen


def test_seeds_change_the_numbers_and_the_same_seed_checks_them():
    s1, s2 = exercises.statement("ex-3-12-1", seed=1), exercises.statement("ex-3-12-1", seed=2)
    assert s1 != s2 and s1 != exercises.statement("ex-3-12-1")
    assert exercises.statement("ex-3-12-1", seed=1) == s1            # stable
    assert exercises.params("ex-3-12-3", seed=5) == exercises.params("ex-3-12-1", seed=5)
    for label in ("ex-3-12-1", "ex-4-4-2-1", "ex-4-3-2-1-3"):
        key = exercises.answer(label, seed=4)
        assert exercises.check(label, key, seed=4).ok
        assert not exercises.check(label, key, seed=None).ok or key == exercises.answer(label)


def test_design_problems_accept_any_feasible_design_and_name_the_failed_constraint():
    blade = exercises.answer("design-3-10")
    assert exercises.check("design-3-10", blade).ok
    p = exercises.params("design-3-10")
    too_wide = dict(blade, chord=np.array(blade["chord"]) * 1.5)
    r = exercises.check("design-3-10", too_wide)
    assert not r.ok and "chord limit" in r.message
    poor = dict(blade, pitch_deg=blade["pitch_deg"] + 8.0)
    r = exercises.check("design-3-10", poor)
    assert not r.ok and "power" in r.message and "chord limit" not in r.message
    assert str(p["cp_target"]) in r.message
    tower = exercises.answer("design-4-3-2-1")
    assert exercises.check("design-4-3-2-1", tower).ok
    # another design, found by hand: a 4 m tube with f_n = 24 rpm (k = 3EI/L^3, 110 t on 80 m)
    from scipy.optimize import brentq

    def fn_rpm(wall, d=4.0):
        inertia = np.pi / 64 * (d**4 - (d - 2 * wall) ** 4)
        return np.sqrt(3 * 210e9 * inertia / 80.0**3 / 110e3) * 60 / (2 * np.pi)
    wall = brentq(lambda t: fn_rpm(t) - 24.0, 0.005, 0.2)
    assert abs(wall - tower["wall"]) > 0.003
    assert exercises.check("design-4-3-2-1", dict(diameter=4.0, wall=wall)).ok
    r = exercises.check("design-4-3-2-1", dict(diameter=3.5, wall=0.012))
    assert not r.ok and "1P" in r.message and "stiffen" in r.message
    r = exercises.check("design-4-3-2-1", dict(diameter=3.5, wall=0.2))
    assert not r.ok and "3P" in r.message
    r = exercises.check("design-4-3-2-1", dict(diameter=5.0, wall=0.01))
    assert "transport" in r.message and "buckling" in r.message
    key = exercises.answer("design-4-3-2-1", seed=9)
    assert exercises.check("design-4-3-2-1", key, seed=9).ok
