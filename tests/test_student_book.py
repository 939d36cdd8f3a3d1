"""The student edition of the HTML book (``make student-book``, ``tools/book.py``).

Compared with the full book (``make book``, ``_build/html``): the same pages, every exercise
with the same text, no solution (no solution block, none of a solution's code or prose), and
the same figures outside the solutions (the student edition takes the executed pages of
``make book`` from the shared execution cache, glued figures included, instead of executing
them again).

``make test`` builds the student edition (``tools/test.py``, beside the browser test) and
checks it here (WECODE_REQUIRE_BOOK=1: a missing or stale one fails); otherwise the tests are
skipped without a student edition newer than the full build.
"""
from __future__ import annotations

import functools
import os
import pathlib
import re

import pytest


ROOT = pathlib.Path(__file__).resolve().parents[1]
FULL = ROOT / "_build" / "html"
STUDENT = ROOT / "_build" / "student-html"

pytestmark = pytest.mark.browser      # needs the built book, as the browser tests do


def _fresh(path: pathlib.Path) -> bool:
    return ((path / "index.html").exists()
            and (path / "index.html").stat().st_mtime >= (FULL / "index.html").stat().st_mtime)


@pytest.fixture(scope="module")
def student():
    if not (FULL / "index.html").exists():
        if os.environ.get("WECODE_REQUIRE_BOOK") == "1":
            pytest.fail("no built book in _build/html: run `make book`")
        pytest.skip("no built book in _build/html (run `make book`)")
    if not _fresh(STUDENT):
        why = "no _build/student-html newer than _build/html (run `make student-book`)"
        if os.environ.get("WECODE_REQUIRE_BOOK") == "1":
            pytest.fail(why)
        pytest.skip(why)
    return STUDENT


def _pages(root: pathlib.Path) -> set[str]:
    return {p.relative_to(root).as_posix() for p in root.glob("book/**/*.html")}


@functools.lru_cache(maxsize=None)
def _soup(path: pathlib.Path):
    from bs4 import BeautifulSoup

    return BeautifulSoup(path.read_text("utf-8"), "html.parser")


def _main(path: pathlib.Path):
    soup = _soup(path)
    return soup.find("main") or soup.body


def _squash(text: str) -> str:
    return re.sub(r"\s+", "", text)


def _exercises(path: pathlib.Path) -> dict[str, str]:
    return {div.get("id"): _squash(div.get_text())
            for div in _main(path).select("div.exercise")}


def _solutions(path: pathlib.Path):
    return _main(path).select("div.solution")


#: Pages for the lecturer only (tools/book.py INSTRUCTOR_ONLY), as built.
INSTRUCTOR_ONLY = {"book/reference/instructors_guide.html"}


def test_the_same_pages(student):
    assert INSTRUCTOR_ONLY <= _pages(FULL)
    assert _pages(student) == _pages(FULL) - INSTRUCTOR_ONLY


def test_no_instructors_guide(student):
    """The guide (it shows how to print the answers) is neither a page nor linked, nor in the
    search index of the student edition."""
    for page in student.rglob("*.html"):
        text = page.read_text("utf-8")
        assert "instructors_guide" not in text, page
        assert "exercises.answer(" not in text, page
    for index in student.rglob("*.js"):
        if "search" in index.name.lower():
            assert "instructors_guide" not in index.read_text("utf-8", "replace"), index


def test_every_exercise_and_no_solution(student):
    n_exercises = n_solutions = 0
    for page in sorted(_pages(FULL) - INSTRUCTOR_ONLY):
        full, mine = FULL / page, student / page
        if not re.search(r'class="[^"]*(exercise|solution)', full.read_text("utf-8") +
                         mine.read_text("utf-8")):
            continue
        exercises = _exercises(full)
        n_exercises += len(exercises)
        assert _exercises(mine) == exercises, page
        assert not _solutions(mine), page
        text = _squash(_main(mine).get_text())
        for sol in _solutions(full):
            n_solutions += 1
            body = sol.select_one("section") or sol
            # its code and its prose are gone (not its printed output: a solution may print
            # what the page printed before it)
            pieces = [p.get_text() for p in body.select("div.cell_input pre, p")]
            assert pieces, (page, sol.get("id"))
            for piece in pieces:
                squashed = _squash(piece)
                if len(squashed) >= 25:
                    assert squashed not in text, (page, sol.get("id"), piece[:80])
    assert n_exercises >= 30
    assert n_solutions >= n_exercises


def test_the_figures_outside_the_solutions(student):
    for page in sorted(_pages(FULL) - INSTRUCTOR_ONLY):
        if "<img" not in (FULL / page).read_text("utf-8") + (student / page).read_text("utf-8"):
            continue
        full_images = [i.get("src") for i in _main(FULL / page).select("img")
                       if not i.find_parent("div", class_="solution")]
        assert [i.get("src") for i in _main(student / page).select("img")] == full_images, page


def test_no_instructor_notebook(student):
    """The student edition neither links nor ships the instructor's notebooks (with solutions)."""
    linked = [page for page in sorted(_pages(student))
              if re.search(r'href="[^"]*notebooks/instructor/', (student / page).read_text("utf-8"))]
    assert not linked
    assert not (student / "notebooks" / "instructor").exists()
    if (FULL / "notebooks" / "instructor").exists():      # the full book publishes both
        assert any((student / "notebooks" / "student").glob("*.ipynb"))
