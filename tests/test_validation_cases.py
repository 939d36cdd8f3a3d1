"""The validation cases of wecode.validation, which the book's validation page displays.

Each case is asserted here against its own tolerance, so the page (which calls the same
functions when the book is built) shows exactly what the tests check.
"""
from __future__ import annotations

import math
import pathlib
import re

import numpy as np
import pytest

import wecode
import wecode.validation as validation
from wecode.validation._format import pct, sci

ROOT = pathlib.Path(__file__).resolve().parents[1]
CASES = validation.case_functions()
KINDS = {"published", "measured", "peer code", "independent method", "limit", "symbolic"}


def _section_labels() -> set[str]:
    found = set()
    for path in (ROOT / "book").rglob("*.md"):
        found |= set(re.findall(r"^\((sec-[\w-]+)\)=\s*$", path.read_text("utf-8"), re.M))
    return found


@pytest.mark.parametrize("key", list(CASES))
def test_case_agrees_within_its_tolerance(key):
    case = validation.run_case(key)      # computed once per process, as on the book page
    assert case.key == key
    assert math.isfinite(case.value) and case.value >= 0
    assert case.passed, f"{key}: {case.agreement}, asserted {case.tolerance_text}"


def test_at_least_the_cases_the_issue_asks_for():
    keys = set(CASES)
    assert len(keys) >= 15
    # BEM against Ingram/CCBlade.jl, Phase VI, Myklestad against Euler, Wright/Bir and FEM,
    # hinge-spring against Myklestad, VAWT against Sandia, Betz/Glauert, Table 3.2, sympy,
    # time integration
    for needed in ("bem-ingram-a", "bem-ingram-a-prime", "phase-vi-7ms", "myklestad-euler",
                   "myklestad-wright", "myklestad-fem", "hinge-spring-myklestad",
                   "vawt-single-sandia", "vawt-multiple-sandia", "wilson-betz", "glauert-limit",
                   "ideal-rotor-table-3-2", "ideal-rotor-integral", "forced-vibration-ivp"):
        assert needed in keys
    kinds = {validation.run_case(k).kind for k in keys}
    assert {"symbolic", "measured", "published", "peer code", "independent method"} <= kinds


@pytest.mark.parametrize("key", list(CASES))
def test_case_record_is_complete_and_links_to_a_page(key):
    case = validation.run_case(key)
    assert case.kind in KINDS
    for field in ("model", "reference", "quantity", "agreement", "tolerance_text", "conditions"):
        assert getattr(case, field).strip(), field
    assert case.label in _section_labels(), f"no page has the label ({case.label})="
    for n in case.equations:
        assert wecode.equation_info(n).implemented, n


def test_run_case_computes_once_per_process():
    assert validation.run_case("bem-ingram-a") is validation.run_case("bem-ingram-a")
    assert [c.key for c in validation.run_all()] == list(CASES)
    with pytest.raises(ValueError, match="unknown validation case"):
        validation.run_case("no-such-case")


def test_a_case_fails_when_its_figure_exceeds_the_tolerance():
    case = validation.run_case("phase-vi-7ms")
    import dataclasses
    worse = dataclasses.replace(case, value=case.tolerance * 1.01)
    assert not worse.passed
    assert "(fails)" in validation.validation_markdown([worse])


def test_markdown_tables_have_a_row_per_case_and_limit_with_links():
    cases = validation.run_all()
    md = validation.validation_markdown(cases, {"3.132"})
    rows = [line for line in md.splitlines() if line.startswith("| ") and "{ref}" in line]
    assert len(rows) == len(cases)
    assert "{ref}`(3.132) <eq-3-132>`" in md and "{ref}`3.10 <sec-3-10>`" in md
    by_chapter = (validation.validation_markdown(cases, chapter="3").count("\n")
                  + validation.validation_markdown(cases, chapter="4").count("\n"))
    assert by_chapter == md.count("\n") + 2     # two header lines more
    limits = validation.limits_of_validity()
    labels = _section_labels()
    assert len(limits) >= 8 and all(lim.label in labels for lim in limits)
    assert {lim.action for lim in limits} <= {"raises", "flags", "warns", "returns"}
    lmd = validation.limits_markdown(limits)
    assert lmd.count("{ref}") == len(limits)


def test_limits_quote_the_codes_own_thresholds():
    from wecode.hawt.bem import HIGH_THRUST_SWITCH
    from wecode.hawt.drag_and_blade_number import WILSON_VALIDITY
    text = " ".join(lim.limit + " " + lim.behaviour for lim in validation.limits_of_validity())
    assert f"{HIGH_THRUST_SWITCH:g}" in text
    lo, hi = WILSON_VALIDITY["tsr"]
    assert f"{lo:g} ≤ λ ≤ {hi:g}" in text
    c = wecode.vawt.compare_with_sandia("single")
    assert f"λ = {c.tsr[c.converged].max():.1f} (single tube)" in text


def test_frame_has_one_row_per_case():
    frame = validation.validation_frame()
    assert list(frame.index) == list(CASES)
    assert frame["passed"].all()
    np.testing.assert_array_equal(frame["value"] <= frame["tolerance"], frame["passed"])


@pytest.mark.parametrize("x, digits, text", [
    (4.6e-5, 2, "4.6 × 10⁻⁵"), (1e-4, 2, "10⁻⁴"), (1.5e-3, None, "0.0015"),
    (3e-4, None, "3 × 10⁻⁴"), (0.123, 2, "0.12"), (9.96e-6, 2, "10⁻⁵"), (0.0, 2, "0"),
])
def test_numbers_for_readers(x, digits, text):
    assert sci(x, digits) == text


def test_percent():
    assert pct(0.0061) == "0.61 %"
    assert pct(0.0025) == "0.25 %"


# ----------------------------------------------------------------- the equation-mark rule
def test_raise_only_tests_are_not_independent_checks():
    import ast
    from conftest import body_has_independent_check

    def body(src):
        return ast.parse(src).body[0].body

    raise_only = '''
def t():
    f(1.0)
    with pytest.raises(ValueError, match="x"):
        f(-1.0)
    with pytest.warns(UserWarning):
        f(99.0)
'''
    checked = '''
def t():
    with pytest.raises(ValueError):
        f(-1.0)
    np.testing.assert_allclose(f(1.0), 2.0)
'''
    assert not body_has_independent_check(body(raise_only))
    assert body_has_independent_check(body(checked))
    assert body_has_independent_check(body("def t():\n    assert f(1) == 2\n"))


def test_every_equation_mark_is_an_independent_check_and_bad_input_is_apart():
    import ast
    from conftest import body_has_independent_check
    from helpers import load_script

    pages = load_script("book/generate_pages.py")
    marked = pages.marked_tests()
    assert {t.kind for t in marked} == {"equation", "bad_input"}
    for t in marked:
        if t.kind != "equation":
            continue
        tree = ast.parse((ROOT / t.path).read_text("utf-8"))
        fn = next(n for n in ast.walk(tree) if isinstance(n, ast.FunctionDef)
                  and n.name == t.name.split("::")[-1])
        assert body_has_independent_check(fn.body), f"{t.node_id} only checks bad input"
    checks = pages.equation_tests()
    inputs = pages.equation_tests(kind="bad_input")
    assert inputs and not set().union(*inputs.values()) & set().union(*checks.values())
    # the Equation index lists every marked test, linked, with no "and N more"
    index = pages.equation_index()
    assert "more" not in index.replace("more ways", "")
    for t in marked:
        assert f"<{t.label}>`" in index, t.node_id
    sources = pages.test_sources_page()
    assert sources.count("{literalinclude}") == len({t.node_id for t in marked})
