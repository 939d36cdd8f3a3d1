"""The course around the chapters: editions of the notebooks, objectives, takeaways, reference pages.

* Every chapter page opens with the links to its notebook (``{course-notebook}``: the student
  notebook first), 3-5 learning objectives and its prerequisites (with links), and ends, before
  its exercises, with key takeaways.
* The Glossary and the Instructor's guide are in the Reference part of the table of contents.
* ``tools/editions.py`` makes the student copy (no solution cells) and the instructor's (labelled).
* No classroom notebook promises an answer "below" outside the solution cells.
* In the built book (skipped without a build, unless WECODE_REQUIRE_BOOK=1), the first
  notebook link of every chapter page leads to a notebook without solution cells, and the
  second to the instructor's, with them.
* The visible code of the chapter pages that only prints or formats stays within its budget
  (``python tests/test_course_pages.py`` prints the count per page).
"""
from __future__ import annotations

import ast
import html
import html.parser
import json
import os
import pathlib
import re
import sys
import urllib.parse

import pytest


ROOT = pathlib.Path(__file__).resolve().parents[1]
HTML = ROOT / "_build" / "html"
TOC = (ROOT / "_toc.yml").read_text(encoding="utf-8")
#: The chapter pages: the sections of Chapters 3 and 4 (not the part index pages).
CHAPTER_PAGES = sorted(p for p in ROOT.glob("book/*/[34]_*.md")
                       if f"file: {p.relative_to(ROOT).with_suffix('').as_posix()}\n" in TOC)
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))
#: Visible code lines of the chapter pages that only print or format (``python
#: tests/test_course_pages.py`` counts them): 232 of 576 on 2026-12-21 before the pages showed
#: their results as tables, 3 after (the wrapped message of a refused airfoil in 3.14).
FORMATTING_BUDGET = 3


def _ids(paths):
    return [p.stem for p in paths]


def test_the_chapter_pages_are_found():
    assert len(CHAPTER_PAGES) == 11


def _admonition(text: str, cls: str) -> tuple[int, str] | None:
    """(offset, body) of the first ``{admonition}`` block of class ``cls``, else None."""
    m = re.search(r"^(:{3,})\{admonition\}[^\n]*\n:class: " + cls + r"\n(.*?)^\1\s*$", text,
                  re.S | re.M)
    return (m.start(), m.group(2)) if m else None


def _items(body: str) -> list[str]:
    return re.findall(r"^\* (.+)$", body, re.M)


_LINK = re.compile(r"\{(ref|doc|term)\}`[^`]+`|\]\([^)]+\)")


@pytest.mark.parametrize("page", CHAPTER_PAGES, ids=_ids(CHAPTER_PAGES))
def test_page_opens_with_notebooks_objectives_prerequisites(page):
    text = page.read_text(encoding="utf-8")
    title = re.search(r"^# ", text, re.M).start()
    notebook = re.search(r"^```\{course-notebook\} (\w+)", text, re.M)
    assert notebook and notebook.start() > title, "no {course-notebook} under the title"
    assert (ROOT / "notebooks" / f"{notebook.group(1)}.ipynb").is_file()
    objectives = _admonition(text, "wecode-objectives")
    prerequisites = _admonition(text, "wecode-prerequisites")
    assert objectives and prerequisites, "no objectives or no prerequisites"
    first_section = re.search(r"^## ", text, re.M).start()
    assert notebook.start() < objectives[0] < prerequisites[0] < first_section
    assert 3 <= len(_items(objectives[1])) <= 5, "3-5 learning objectives"
    assert _items(prerequisites[1]), "the prerequisites are a list"
    assert _LINK.search(prerequisites[1]), "the prerequisites link where to read them up"


@pytest.mark.parametrize("page", CHAPTER_PAGES, ids=_ids(CHAPTER_PAGES))
def test_page_ends_with_takeaways_before_the_exercises(page):
    text = page.read_text(encoding="utf-8")
    takeaways = _admonition(text, "wecode-takeaways")
    assert takeaways, "no key takeaways"
    exercises = text.index("\n## Exercises\n")
    assert takeaways[0] < exercises
    assert "\n## " not in text[takeaways[0]:exercises], "takeaways end the last section"
    assert 2 <= len(_items(takeaways[1])) <= 6


def test_glossary_and_instructors_guide_are_in_the_reference_part():
    reference = TOC[TOC.index('caption: "Reference"'):]
    for name in ("glossary", "instructors_guide"):
        assert f"file: book/reference/{name}\n" in reference
        assert (ROOT / "book" / "reference" / f"{name}.md").is_file()
    glossary = (ROOT / "book" / "reference" / "glossary.md").read_text(encoding="utf-8")
    terms = re.findall(r"^([A-Za-z][^\n]*)\n  \S", glossary, re.M)
    assert len(terms) >= 30, "a glossary of concepts"
    guide = (ROOT / "book" / "reference" / "instructors_guide.md").read_text(encoding="utf-8")
    weeks = re.findall(r"^\| (\d+) \|", guide, re.M)
    assert [int(w) for w in weeks] == list(range(1, len(weeks) + 1)) and 12 <= len(weeks) <= 14
    for page in CHAPTER_PAGES:              # every chapter page has its week
        label = re.search(r"^\((sec-[\d-]+)\)=", page.read_text(encoding="utf-8"), re.M).group(1)
        assert f"{{ref}}`{label}`" in guide, label
    for needed in ("make student-book", "_build/student-html/", "exercises.check(",
                   "problem-set", "--seed"):
        assert needed in guide, needed


def test_glossary_terms_used_on_the_pages_exist():
    glossary = (ROOT / "book" / "reference" / "glossary.md").read_text(encoding="utf-8")
    terms = {t.strip().lower() for t in re.findall(r"^([A-Za-z][^\n]*)\n  \S", glossary, re.M)}
    for page in CHAPTER_PAGES + [ROOT / "book" / "reference" / "glossary.md"]:
        for term in re.findall(r"\{term\}`([^`<]+)`", page.read_text(encoding="utf-8")):
            assert term.strip().lower() in terms, (page.name, term)


# --- the editions ---------------------------------------------------------------------------

from tools import editions  # noqa: E402


def _solution_cells(nb: dict) -> list:
    return [c for c in nb["cells"] if "solution" in c.get("metadata", {}).get("tags", [])]


def _checks(cell: dict) -> bool:
    return cell["cell_type"] == "code" and "check" in cell.get("metadata", {}).get("tags", [])


def test_student_copy_drops_exactly_the_solution_cells_and_the_checks_outputs():
    cleared = 0
    for path in NOTEBOOKS + sorted((ROOT / "notebooks" / "build").glob("*.ipynb")):
        nb = json.loads(path.read_text(encoding="utf-8"))
        student = editions.student_copy(nb)
        assert not _solution_cells(student)
        kept = [c for c in nb["cells"] if not editions.is_solution(c)]
        assert [c["source"] for c in kept] == [c["source"] for c in student["cells"]]
        for old, new in zip(kept, student["cells"]):
            if _checks(old):      # run on the worked solution: it said "right"
                assert new["outputs"] == [] and new["execution_count"] is None, path.name
                cleared += bool(old["outputs"])
            else:
                assert old == new, path.name
        assert student["metadata"]["wecode_edition"] == "student"
        assert nb.get("metadata", {}).get("wecode_edition") is None     # the source untouched
    assert cleared >= 55          # the stored "right" of the 34 book and 16 extra exercises, 5 builds


def test_instructor_copy_is_labelled_and_keeps_the_solutions():
    nb = json.loads(NOTEBOOKS[0].read_text(encoding="utf-8"))
    inst = editions.instructor_copy(nb)
    assert "Instructor's edition" in "".join(inst["cells"][0]["source"])
    assert inst["cells"][1:] == nb["cells"] and _solution_cells(inst)
    with pytest.raises(ValueError, match="edition"):
        editions.write_edition(NOTEBOOKS[0], ROOT / "_build" / "never.ipynb", "teacher")


#: Phrases that promise an answer on the spot: wrong in a student copy, which has none.
DANGLING = re.compile(r"answer (below|follows)|before (reading|you open|you look at) the answer",
                      re.I)


@pytest.mark.parametrize("path", NOTEBOOKS, ids=_ids(NOTEBOOKS))
def test_no_answer_is_promised_outside_the_solutions(path):
    nb = editions.student_copy(json.loads(path.read_text(encoding="utf-8")))
    for cell in nb["cells"]:
        source = "".join(cell["source"])
        assert not DANGLING.search(source), source[:200]


# --- the exercises: one text, in wecode.exercises ------------------------------------------

_WECODE_EXERCISE = re.compile(r"^```\{wecode-exercise\} (\S+)\n```$", re.M)


def _page_exercises(page: pathlib.Path) -> list[str]:
    return _WECODE_EXERCISE.findall(page.read_text(encoding="utf-8"))


def test_every_book_exercise_is_rendered_from_wecode_exercises_on_its_page():
    """No statement is typed on a page: each exercise is ``{wecode-exercise} label`` (the
    directive renders the statement of wecode.exercises), in the Exercises section of the page
    of its section, followed by its gated solution; together they are the book's exercises."""
    from wecode import exercises

    found = []
    for page in CHAPTER_PAGES:
        text = page.read_text(encoding="utf-8")
        section = text[text.index("\n## Exercises\n"):]
        assert "{exercise}" not in text, f"{page.name}: a typed exercise statement"
        labels = _page_exercises(page)
        assert len(labels) >= 3, page.name
        sec = re.search(r"^\((sec-[\d-]+)\)=", text, re.M).group(1)[4:].replace("-", ".")
        for label in labels:
            assert f"```{{wecode-exercise}} {label}\n" in section, label
            assert exercises.exercise(label).section.startswith(sec), (page.name, label, sec)
            assert f"```{{solution-start}} {label}\n" in section, f"{label}: no solution"
        found += labels
    assert sorted(found) == sorted(exercises.labels())


def _text(fragment: str) -> str:
    """The visible text and the TeX of the math (KaTeX's annotation) of an HTML fragment."""
    text = html.unescape(re.sub(r"<[^>]+>", " ", fragment))
    return " ".join(text.replace("\u2019", "'").replace("\u2018", "'").split())


def _squeezed(text: str) -> str:
    return "".join(text.split())


@pytest.mark.parametrize("page", CHAPTER_PAGES, ids=_ids(CHAPTER_PAGES))
def test_built_exercise_shows_label_statement_numbers_and_check_line(page):
    """On the built page each exercise shows "Exercise 3.10-2", the statement with the
    checker's numbers (its math and its words, as ``exercises.statement`` gives them), its
    level and the one line that checks it, with its parts."""
    from wecode import exercises

    built = _built(page).read_text(encoding="utf-8")
    for label in _page_exercises(page):
        ex = exercises.exercise(label)
        m = re.search(r'<div class="[^"]*wecode-exercise[^"]*" id="' + label
                      + r'">(.*?)</section>\s*</div>', built, re.S)
        assert m, f"{label}: not on the built page"
        shown = _text(m.group(1))
        number = label[3:].replace("-", ".")[::-1].replace(".", "-", 1)[::-1]
        assert shown.startswith(f"Exercise {number} ({ex.title})"), shown[:80]
        statement = exercises.statement(label)
        for k, piece in enumerate(re.split(r"\$([^$]+)\$", statement)):
            words = re.sub(r"[*`]", "", piece) if k % 2 == 0 else piece
            assert _squeezed(words) in _squeezed(shown), (label, words)
        assert _squeezed(f'Level: {ex.level}. Check it: exercises.check("{label}", answer)'
                         ) in _squeezed(shown), label
        for part in ex.parts if len(ex.parts) > 1 else ():
            assert _squeezed(f"{part.name}: {part.text}") in _squeezed(shown), (label, part.name)


# --- the built book -------------------------------------------------------------------------

class _NotebookLinks(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.links: list[str] = []

    def handle_starttag(self, tag, attrs):
        href = dict(attrs).get("href") or ""
        if tag == "a" and urllib.parse.urlparse(href).path.endswith(".ipynb"):
            self.links.append(href)


def _built(page: pathlib.Path) -> pathlib.Path:
    built = HTML / page.relative_to(ROOT).with_suffix(".html")
    if not built.is_file():
        if os.environ.get("WECODE_REQUIRE_BOOK") == "1":
            pytest.fail(f"no built page {built}: run `make book`")
        pytest.skip("no built book in _build/html (run `make book`)")
    return built


@pytest.mark.parametrize("page", CHAPTER_PAGES, ids=_ids(CHAPTER_PAGES))
def test_first_notebook_link_is_the_student_edition(page):
    built = _built(page)
    parser = _NotebookLinks()
    parser.feed(built.read_text(encoding="utf-8"))
    assert len(parser.links) >= 2, parser.links
    student, instructor = (built.parent / urllib.parse.unquote(h) for h in parser.links[:2])
    student_nb = json.loads(student.read_text(encoding="utf-8"))
    assert not _solution_cells(student_nb), f"{student} has solution cells"
    assert not any(_checks(c) and c["outputs"] for c in student_nb["cells"]), student
    assert not any(DANGLING.search("".join(c["source"])) for c in student_nb["cells"])
    instructor_nb = json.loads(instructor.read_text(encoding="utf-8"))
    assert _solution_cells(instructor_nb), f"{instructor} has no solutions"
    assert "Instructor's edition" in "".join(instructor_nb["cells"][0]["source"])
    assert student.name == instructor.name


_REVEALS = re.compile(r"\b(check|check_implementation|answer|reference)\(")


def test_published_student_notebooks_say_nothing_before_any_work():
    """Every student notebook of the HTML edition (the build track's too): no stored output in
    a cell that checks or computes an answer (which the classroom copy ran on the solution)."""
    folder = HTML / "notebooks" / "student"
    if not folder.is_dir():
        _built(CHAPTER_PAGES[0])                    # skips (or fails) without a built book
    published = sorted(folder.rglob("*.ipynb"))
    assert len(published) == len(NOTEBOOKS) + len(list((ROOT / "notebooks" / "build").glob(
        "*.ipynb")))
    checks = 0
    for path in published:
        for cell in json.loads(path.read_text(encoding="utf-8"))["cells"]:
            source = "".join(cell["source"])
            if cell["cell_type"] == "code" and (_checks(cell) or _REVEALS.search(source)):
                checks += 1
                assert not cell["outputs"], (path.name, source[:80])
    assert checks >= 50


# --- formatting code on the pages -----------------------------------------------------------

_HIDDEN = {"remove-cell", "remove-input", "hide-cell", "hide-input"}


def _visible_code_cells(text: str):
    for m in re.finditer(r"^```\{code-cell\}[^\n]*\n(.*?)^```", text, re.S | re.M):
        lines = m.group(1).splitlines()
        tags: set[str] = set()
        if lines and lines[0] == "---":                      # a YAML header
            end = lines.index("---", 1)
            header, lines = lines[1:end], lines[end + 1:]
            for h in header:
                t = re.match(r"tags:\s*\[(.*)\]", h.strip())
                if t:
                    tags |= {x.strip().strip("'\"") for x in t.group(1).split(",")}
        while lines and lines[0].startswith(":"):
            t = re.match(r":tags:\s*\[(.*)\]", lines[0])
            if t:
                tags |= {x.strip().strip("'\"") for x in t.group(1).split(",")}
            lines.pop(0)
        if not tags & _HIDDEN:
            yield [line for line in lines if not line.lstrip().startswith("%")]


def _code_lines(lines) -> int:
    return sum(1 for line in lines if line.strip() and not line.strip().startswith("#"))


_FORMAT_CALLS = {"fill", "format", "join", "to_string", "rename", "round"}


def _call_name(node) -> str:
    f = node.func
    return f.id if isinstance(f, ast.Name) else getattr(f, "attr", "")


def _formats(node) -> bool:
    """A statement that only prints or builds text: print(...), s = f"...", import textwrap,
    t = x.round(3) / .rename(...) / .to_string(), or a loop made of those."""
    if isinstance(node, ast.Expr) and isinstance(node.value, ast.Call):
        return _call_name(node.value) == "print"
    if isinstance(node, ast.Import):
        return any(a.name == "textwrap" for a in node.names)
    if isinstance(node, (ast.Assign, ast.AnnAssign)) and node.value is not None:
        v = node.value
        return isinstance(v, ast.JoinedStr) or (isinstance(v, ast.Call)
                                                 and _call_name(v) in _FORMAT_CALLS)
    if isinstance(node, ast.For):
        return all(_formats(b) for b in node.body)
    return False


def formatting_lines(lines) -> int:
    """The code lines of a cell that belong to statements that only print or format."""
    source = "\n".join(lines)
    try:
        tree = ast.parse(source)
    except SyntaxError:
        return 0
    src = source.splitlines()
    hit: set[int] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.stmt) and _formats(node):
            hit |= set(range(node.lineno - 1, node.end_lineno))
    return sum(1 for i in hit if src[i].strip() and not src[i].strip().startswith("#"))


def code_line_counts() -> dict[str, tuple[int, int]]:
    """{page: (visible code lines, of which formatting only)} for the chapter pages."""
    counts = {}
    for page in CHAPTER_PAGES:
        cells = list(_visible_code_cells(page.read_text(encoding="utf-8")))
        counts[page.stem] = (sum(_code_lines(c) for c in cells),
                             sum(formatting_lines(c) for c in cells))
    return counts


def test_formatting_code_stays_within_its_budget():
    counts = code_line_counts()
    formatting = sum(f for _, f in counts.values())
    assert formatting <= FORMATTING_BUDGET, counts


def test_the_formatting_counter_counts_what_it_should():
    cell = ['import textwrap', 'x = np.sqrt(2.0)', 'print(f"x = {x:.3f}",', '      "m")',
            'label = f"{x:.2f}"', 'for k in (1, 2):', '    print(k)', 'y = x.round(3)']
    assert _code_lines(cell) == 8
    assert formatting_lines(cell) == 7                      # all but the computation


if __name__ == "__main__":
    sys.path.insert(0, str(ROOT / "tests"))
    rows = code_line_counts()
    for name, (total, fmt) in rows.items():
        print(f"{name:45s} {total:4d} visible code lines, {fmt:3d} only print or format")
    print(f"{'total':45s} {sum(t for t, _ in rows.values()):4d} visible code lines, "
          f"{sum(f for _, f in rows.values()):3d} only print or format")
