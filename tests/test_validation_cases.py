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
KINDS = set(validation.KINDS)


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
    for needed in ("bem-ingram-a", "bem-ingram-a-prime", "phase-vi-7ms", "phase-vi-stall-onset",
                   "phase-vi-stall", "phase-vi-deep-stall", "phase-vi-7ms-cn", "phase-vi-7ms-ct",
                   "wilson-optimum-bem", "myklestad-euler", "myklestad-wright", "myklestad-fem",
                   "hinge-spring-myklestad", "vawt-single-sandia", "vawt-multiple-sandia",
                   "ideal-rotor-table-3-2", "ideal-rotor-integral", "forced-vibration-ivp"):
        assert needed in keys
    # the spread between Phase VI modelling choices proved nothing and is gone
    assert "phase-vi-7ms-choices" not in keys


def test_at_least_16_independent_references_each_with_a_source():
    cases = validation.run_all()
    independent = [c for c in cases if c.kind == "independent reference"]
    assert len(independent) >= 16
    assert {c.source_type for c in independent} == set(validation.SOURCE_TYPES)
    for c in independent:
        # a source a reader can look up: an author and year, a DOI, or a named data set
        assert re.search(r"\(\d{4}\)|DOI|Table|CCBlade|Sandia", c.reference), c.key


# The rows that cannot fail, named in issue 22, are numerical checks (or gone).
CANNOT_FAIL = ("glauert-junction", "wilson-betz", "glauert-limit", "root-moment-quad",
               "sympy-betz", "sympy-free-vibration", "sympy-root-moment")


@pytest.mark.parametrize("key", CANNOT_FAIL)
def test_rows_that_cannot_fail_are_numerical_checks(key):
    assert validation.run_case(key).kind == "numerical check"


def test_kind_counts_add_up_and_the_page_shows_them():
    counts = validation.kind_counts()
    assert sum(counts.values()) == len(CASES)
    assert list(counts) == list(validation.KINDS)
    page = (ROOT / "book" / "reference" / "validation.md").read_text("utf-8")
    assert "five kinds" not in page
    md = validation.validation_markdown()
    assert md.splitlines()[0].startswith("| Model | Kind |")
    for c in validation.run_all():
        assert c.tolerance_reason in md.replace("\\|", "|")


def test_case_without_a_reason_or_with_an_unknown_kind_is_refused():
    case = validation.run_case("phase-vi-7ms")
    import dataclasses
    with pytest.raises(ValueError, match="tolerance_reason"):
        dataclasses.replace(case, tolerance_reason=" ")
    with pytest.raises(ValueError, match="kind"):
        dataclasses.replace(case, kind="measured")
    with pytest.raises(ValueError, match="source_type"):
        dataclasses.replace(case, source_type="a hunch")


def test_sandia_is_scored_against_the_flat_line_and_reports_dropped_points():
    from wecode.validation.vawt import sandia_skill
    for key, model in (("vawt-single-sandia", "single"), ("vawt-multiple-sandia", "multiple")):
        c = wecode.vawt.compare_with_sandia(model)
        ok = c.converged
        # independent of sandia_skill: the flat line is the mean of the solved points
        flat = np.sqrt(np.mean((c.measured[ok] - np.mean(c.measured[ok])) ** 2))
        rms = np.sqrt(np.mean((c.predicted[ok] - c.measured[ok]) ** 2))
        skill, _, flat2, dropped = sandia_skill(model)
        assert skill == pytest.approx(1 - rms / flat, rel=1e-12)
        assert flat2 == pytest.approx(flat, rel=1e-12)
        assert 0 < skill < 1
        case = validation.run_case(key)
        assert case.value == pytest.approx(rms / flat)
        assert f"{ok.sum()} of {ok.size} points" in case.agreement
        assert dropped.size == (~ok).sum() > 0
        for x in dropped:
            assert f"{x:.2f}" in case.agreement
    # the skill test can fail: the flat line itself scores 0, i.e. value 1, not below
    assert not dataclasses_replace_value("vawt-single-sandia", 1.0).passed


def dataclasses_replace_value(key, value):
    import dataclasses
    return dataclasses.replace(validation.run_case(key), value=value)


def test_table_3_2_tolerance_is_its_rounding_and_the_misprint_is_in_the_errata():
    from wecode.validation import TABLE_3_2, TABLE_3_2_MISPRINTS
    from wecode.validation.hawt import ideal_cp_by_integral_over_a
    case = validation.run_case("ideal-rotor-table-3-2")
    assert case.tolerance <= 5.1e-4
    for lam, value in TABLE_3_2_MISPRINTS.items():
        computed = ideal_cp_by_integral_over_a(lam)        # quadrature, not the closed form
        assert computed == pytest.approx(value, abs=5e-6)
        assert abs(round(computed, 3) - TABLE_3_2[lam]) >= 1e-3 - 1e-12   # a misprint
    assert any(e.number == "Table 3.2" and "0.533" in e.printed
               for e in wecode.errata.all_errata())
    # every other entry is the integral rounded (to the book's arithmetic, 10⁻⁵)
    for lam, value in TABLE_3_2.items():
        if lam not in TABLE_3_2_MISPRINTS:
            assert abs(ideal_cp_by_integral_over_a(lam) - value) <= 5e-4 + 1e-5


def test_phase_vi_rows_cover_every_measured_wind_speed_once():
    from wecode.validation.hawt import PHASE_VI_REGIMES
    measured = set(wecode.hawt.nrel_phase_vi_measured()["wind_speed_ms"])
    covered = [u for speeds, *_ in PHASE_VI_REGIMES.values() for u in speeds]
    assert sorted(covered) == sorted(measured)
    tols = {key: tol for key, (_, tol, _, _) in PHASE_VI_REGIMES.items()}
    assert tols["phase-vi-7ms"] < tols["phase-vi-stall"]     # tighter in attached flow
    for key in PHASE_VI_REGIMES:
        assert validation.run_case(key).tolerance == tols[key]


def test_phase_vi_spanwise_coefficients_against_the_measured_file():
    import pandas as pd
    from wecode.validation.hawt import phase_vi_measured_spanwise, phase_vi_spanwise_at_7ms
    data = phase_vi_measured_spanwise()
    assert len(data) == 35 and set(data["r_over_R"]) == {0.3, 0.47, 0.63, 0.8, 0.95}
    t = phase_vi_spanwise_at_7ms()
    assert len(t) == 10
    # records S and H at 7 m/s agree to the repeatability stated in PROVENANCE.md
    s, h = (data[(data.wind_speed_ms == 7) & (data.sequence == q)] for q in "SH")
    assert np.max(np.abs(s["cn"].to_numpy() - h["cn"].to_numpy())) <= 0.0111 + 1e-12
    assert np.max(np.abs(s["ct"].to_numpy() - h["ct"].to_numpy())) <= 0.0012 + 1e-12
    # C_N from the solution's own lift and drag, recomputed here at one station
    rotor = wecode.hawt.nrel_phase_vi("osu-viterna")
    rpm = wecode.hawt.nrel_phase_vi_measured().set_index("record").loc["s0700000", "rpm"]
    sol = rotor.solve(rpm * np.pi / 30 * rotor.radius / 7.0, 0.0)
    i = int(np.argmin(np.abs(sol.r / rotor.radius - 0.63)))
    al = np.radians(sol.alpha_deg[i])
    cn_i = sol.cl[i] * np.cos(al) + sol.cd[i] * np.sin(al)
    row = t[(t.sequence == "S") & (t.r_over_R == 0.63)].iloc[0]
    assert row["cn_bem"] == pytest.approx(cn_i, abs=0.03)     # interpolation between elements
    assert isinstance(t, pd.DataFrame)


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
    from tools import pages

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
    sources = pages.sources_page()
    assert sources.count("{literalinclude}") == len({t.node_id for t in marked})
