"""The bad-input table of the Validation and limits page (wecode.validation.limits.bad_inputs).

Every row is called twice: with its bad value, which must raise a ``ValueError`` naming the
argument, and with a value just inside the allowed range, which must not raise.  The other
tests check the ranges by a route of their own (the drag polynomial evaluated on a fine grid,
Python's own truthiness of a string, the same rotor solved with an equivalent good value).
"""
from __future__ import annotations

import warnings

import numpy as np
import pytest

import wecode
import wecode.hawt as hawt
import wecode.validation as validation
from wecode.validation.limits import bad_inputs

ROWS = bad_inputs()


def _id(row):
    return f"{row.function}-{row.argument}-{row.bad!r:.12}"


@pytest.mark.parametrize("row", ROWS, ids=[_id(r) for r in ROWS])
def test_every_row_raises_naming_its_argument_and_accepts_the_value_just_inside(row):
    with pytest.raises(ValueError) as info:
        row.call(row.bad)
    message = str(info.value)
    assert message.startswith(row.argument) or f" {row.argument} " in message, message
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        row.call(row.good)                 # just inside: no exception
    assert row.message() == message


def test_the_page_prints_every_row_with_its_computed_message():
    text = validation.bad_input_markdown(ROWS)
    for row in ROWS:
        assert f"`{row.call_text()}`" in text.replace("\\|", "|")
        assert row.message().split(",")[0].replace("|", "\\|") in text
    assert "(accepted)" not in text
    assert len(ROWS) >= 30


def test_the_table_covers_what_issue_27_names():
    seen = {(r.function, r.argument, repr(r.bad)) for r in ROWS}
    for want in [("wecode.LinearAirfoil", "cd0", "-0.05"),
                 ("wecode.hawt.Rotor", "blades", "True"),
                 ("Rotor.solve", "tip_loss", "'no'"),
                 ("wecode.hawt.optimum_blade", "blades", "2.5"),
                 ("wecode.hawt.design_rotor", "blades", "2.5")]:
        assert want in seen, want
    empty = {(r.function, r.argument) for r in ROWS
             if isinstance(r.bad, (list, np.ndarray)) and np.size(r.bad) == 0}
    assert {("Rotor.solve", "tsr"), ("Rotor.solve", "pitch_deg"), ("Rotor.cp", "tsr"),
            ("Rotor.operating_point", "wind_speed")} <= empty


# ------------------------------------------------------------------ drag: C_d >= 0 at every α
def _least_drag(cd0, cd1, cd2):
    alpha = np.linspace(-180.0, 180.0, 720001)          # every 0.0005 degree
    return float(np.min(cd0 + cd1 * alpha + cd2 * alpha**2))


@pytest.mark.parametrize("side", [-1, 1])
def test_linear_airfoil_drag_bound_at_its_edge(side):
    cd0, cd2 = 0.01, 1e-4
    edge = 2 * np.sqrt(cd0 * cd2)                       # the vertex of the parabola touches 0
    inside, outside = side * edge * (1 - 1e-6), side * edge * (1 + 1e-3)
    foil = wecode.LinearAirfoil(0.3, 0.1, cd0, inside, cd2)
    assert _least_drag(cd0, inside, cd2) >= -1e-12
    assert foil.cd(np.array([-side * edge / (2 * cd2)]))[0] >= 0
    assert _least_drag(cd0, outside, cd2) < 0
    with pytest.raises(ValueError, match="cd_alpha1"):
        wecode.LinearAirfoil(0.3, 0.1, cd0, outside, cd2)


def test_a_sloping_linear_drag_turns_negative_so_it_is_refused():
    # C_d = 0.01 + 0.001 α is negative below α = -10°, which a rotor reaches
    assert 0.01 + 0.001 * -10.5 < 0
    with pytest.raises(ValueError, match="cd_alpha1 must be 0"):
        wecode.LinearAirfoil(0.3, 0.1, 0.01, 0.001)
    with pytest.raises(ValueError, match="cd0"):
        wecode.LinearAirfoil(0.3, 0.1, -1e-9)
    assert wecode.LinearAirfoil(0.3, 0.1, 0.0).cd0 == 0.0


def test_the_negative_drag_rotor_of_the_audit_is_refused_before_it_reports_cp():
    # before: C_P = 0.775 (above Betz, unflagged) with cd0 = -0.05
    with pytest.raises(ValueError, match="cd0"):
        wecode.LinearAirfoil(0.368, 0.0942, -0.05)


# ------------------------------------------------------------------ flags and counts
@pytest.mark.parametrize("text", ["no", "False", "off", ""])
def test_a_string_tip_loss_would_have_meant_the_opposite(text):
    foil = wecode.LinearAirfoil(0.368, 0.0942, 0.00994, 0.000259, 0.0001055)
    r = np.linspace(0.75, 4.75, 9)
    rotor = hawt.Rotor(5.0, 3, r, 0.3, 10 * (1 - r / 5), foil)
    with pytest.raises(ValueError, match="tip_loss must be True or False"):
        rotor.solve(7.0, tip_loss=text)
    # numpy's bools are bools: the same answer as Python's
    assert rotor.cp(7.0, tip_loss=np.bool_(False)) == rotor.cp(7.0, tip_loss=False)
    assert rotor.cp(7.0, tip_loss=False) != rotor.cp(7.0, tip_loss=True)


def test_whole_valued_counts_of_any_numeric_type_give_the_same_rotor():
    foil = wecode.LinearAirfoil(0.368, 0.0942, 0.00994, 0.000259, 0.0001055)
    r = np.linspace(0.75, 4.75, 9)
    cps = {hawt.Rotor(5.0, b, r, 0.3, 10 * (1 - r / 5), foil).cp(7.0)
           for b in (3, 3.0, np.int64(3), np.float32(3.0))}
    assert len(cps) == 1
    for bad in (True, np.True_, "3", 3.000001, np.nan):
        with pytest.raises(ValueError, match="blades"):
            hawt.Rotor(5.0, bad, r, 0.3, 10 * (1 - r / 5), foil)


@pytest.mark.parametrize("method", ["solve", "cp", "operating_point", "torque", "power",
                                    "operating_points"])
def test_every_swept_rotor_entry_point_refuses_an_empty_sweep_and_a_string_flag(method):
    foil = wecode.LinearAirfoil(0.368, 0.0942, 0.00994, 0.000259, 0.0001055)
    r = np.linspace(0.75, 4.75, 9)
    rotor = hawt.Rotor(5.0, 3, r, 0.3, 10 * (1 - r / 5), foil)
    f = getattr(rotor, method)
    first = [7.0] if method in ("solve", "cp") else [8.0]
    rest = () if method in ("solve", "cp") else (100.0,)
    with pytest.raises(ValueError, match="at least one value"):
        f([], *rest)
    with pytest.raises(ValueError, match="tip_loss"):
        f(first, *rest, tip_loss="no")
    out = f(first, *rest)                       # the same call with one operating point
    assert np.size(getattr(out, "cp", out)) >= 1


def test_count_checks_name_their_range():
    from wecode._validation import check_count, check_flag, check_not_empty
    assert check_count("n", 5.0, 1, 5) == 5 and check_count("n", np.int16(1)) == 1
    for bad in (0, 6, 2.5, True, "3", None, [3], np.inf):
        with pytest.raises(ValueError, match=r"n must be a whole number in \[1, 5\]"):
            check_count("n", bad, 1, 5)
    assert check_flag("f", np.False_) is False
    for bad in (0, 1, None, "True", [True]):
        with pytest.raises(ValueError, match="f must be True or False"):
            check_flag("f", bad)
    with pytest.raises(ValueError, match="x must have at least one value"):
        check_not_empty("x", np.zeros((3, 0)))
