"""The one text of each exercise (``Exercise.statement``, filled by ``Exercise.text``).

The chapter page (``{wecode-exercise}``), the classroom notebook and the problem sets show
this text with the exercise's parameters: the book's, or a seed's.  Here: the placeholders
are filled as documented, every placeholder names a parameter, and the numbers shown are the
parameters the check uses (for the book and for seeds).
"""
import dataclasses
import re

import pytest

from wecode import exercises

LABELS = exercises.labels(designs=True, extras=True)
#: A placeholder, not a TeX group: ``_{NR}``, ``\frac{a}{b}``, ``\text{rpm}`` are TeX's.
_PLACEHOLDER = re.compile(r"(?<![\w\\_^}])\{([A-Za-z_]\w*)(?:/[0-9.e+-]+)?(?::(?:tex|and))?\}")


def _with(template, **params):
    ex = dataclasses.replace(exercises.exercise("ex-3-12-1"), statement=template)
    return ex.text(params)


def test_placeholders_are_filled_as_documented():
    assert _with("{x}", x=7.0) == "7" and _with("{x}", x=0.25) == "0.25"
    assert _with("{x}", x=(7.0, 6.0, 5.0)) == "7, 6, 5"
    assert _with("{x:and}", x=(7.0, 6.0, 5.0)) == "7, 6 and 5"
    assert _with("{x:and}", x=(3.0,)) == "3"
    assert _with("{x/1000} t", x=80000.0) == "80 t"
    assert _with("{x/0.001} mm", x=0.033) == "33 mm"
    assert _with("$EI = {x:tex}$", x=1.5e7) == r"$EI = 1.5\times10^{7}$"
    assert _with("{x:tex}", x=0.005) == r"5\times10^{-3}"
    assert _with("{x:tex}", x=0.0041) == r"4.1\times10^{-3}"
    assert _with("{x:tex}", x=0.05) == "0.05" and _with("{x:tex}", x=99999.0) == "99999"
    assert _with("{x:tex}", x=1e5) == r"1\times10^{5}"
    # LaTeX's braces and names that are not parameters are left alone
    assert _with(r"$\frac{a}{b}$ {y} {x}", x=2, a=1, b=3) == r"$\frac{a}{b}$ {y} 2"
    assert _with(r"$\omega_{NR} = {NR}$", NR=2.5) == r"$\omega_{NR} = 2.5$"
    assert _with("{x}", x="three") == "three"


@pytest.mark.parametrize("label", LABELS)
def test_every_placeholder_is_a_parameter_and_is_filled(label):
    ex = exercises.exercise(label)
    names = set(_PLACEHOLDER.findall(ex.statement))
    assert names <= set(ex.book), (label, names - set(ex.book))
    for seed in (None, 1, 2):
        text = exercises.statement(label, seed)
        assert not {n for n in _PLACEHOLDER.findall(text) if n in ex.book}, (label, seed)
        assert text.count("$") % 2 == 0, (label, "unbalanced math")


@pytest.mark.parametrize("seed", [None, 1, 2, 3])
def test_the_numbers_shown_are_the_checkers_parameters(seed):
    """Spot checks, the expected text written from the parameters by hand."""
    p = exercises.params("ex-4-3-2-1-1", seed)
    text = exercises.statement("ex-4-3-2-1-1", seed)
    assert f"of {p['mass'] / 1000:g} t" in text and f"$k = {p['stiffness'] / 1e6:g}$ MN/m" in text
    p = exercises.params("ex-3-12-1", seed)
    text = exercises.statement("ex-3-12-1", seed)
    assert (f"two-bladed rotor at $\\lambda = {p['tsr_two']:g}$" in text
            and f"three-bladed rotor at $\\lambda = {p['tsr_three']:g}$" in text
            and f"$C_l/C_d = {p['lift_to_drag']:g}$" in text)
    p = exercises.params("ex-4-4-1-1", seed)
    text = exercises.statement("ex-4-4-1-1", seed)
    assert f"radius {p['radius']:g} m" in text and f"wall $t = {p['wall'] * 1000:g}$ mm" in text


def test_the_books_numbers_on_the_page_are_the_textbook_examples():
    """The book's parameters, as the chapter pages printed them before they were rendered."""
    assert "a wind of 11 m/s" in exercises.statement("ex-4-4-1-1")
    assert "radius 40 m" in exercises.statement("ex-4-4-1-1")
    assert r"$EI = 1.5\times10^{7}$ N m²" in exercises.statement("ex-4-3-2-2-1")
    assert r"$I = 5\times10^{-3}$ m⁴" in exercises.statement("ex-4-3-1-1")
    assert "$\\lambda$ = 7, 6 and 5" in exercises.statement("ex-3-11-3")
    assert "80 t" in exercises.statement("ex-4-3-2-1-1")
