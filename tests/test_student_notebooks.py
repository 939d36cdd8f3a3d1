"""`make student-notebooks`: classroom notebooks without their solutions, and they still run.

The target removes every cell tagged ``solution`` (book/editions.py), from the classroom
notebooks and from the build-it-yourself track (``notebooks/build``). This test runs the target
into a temporary directory, checks that the solutions are gone and nothing else is, that every
exercise has an answer cell (tagged ``answer``) and a self-check (tagged ``check``, a call of
``wecode.exercises.check``), and executes every student copy with the reference answers put into
its answer cells (``wecode.exercises.answer``; the model implementations' source in the build
track's stubs) (nbclient, one kernel per notebook, as many kernels at a time as cores): no
remaining cell depends on a removed one, and every check says right.  nbval checks the
classroom copies themselves (their stored checks say right for the worked solutions).
"""
import json
import os
import pathlib
import re
import subprocess
import sys

import pytest

from helpers import load_script

ROOT = pathlib.Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))
BUILD = sorted((ROOT / "notebooks" / "build").glob("*.ipynb"))
CLASSROOM = [p for p in NOTEBOOKS if p.name[0].isdigit()]     # the nine with exercises
VENV = pathlib.Path(sys.prefix)          # the virtual environment running the tests


def _tags(cell):
    return cell.get("metadata", {}).get("tags", [])


@pytest.fixture(scope="module")
def student_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("student-notebooks")
    done = subprocess.run(["make", "--no-print-directory", "student-notebooks", "INSTALL=no",
                           f"VENV={VENV}", f"STUDENT_DIR={out}"], cwd=ROOT,
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stdout + done.stderr
    return out


def test_every_chapter_4_notebook_has_exercises_with_solutions():
    for path in NOTEBOOKS:
        if path.name.startswith("4_"):
            cells = json.loads(path.read_text(encoding="utf-8"))["cells"]
            solutions = [c for c in cells if "solution" in _tags(c)]
            assert len(solutions) >= 3, path.name     # at least three exercises' answers


def _copy(student_dir, path):
    return student_dir / ("build" if path.parent.name == "build" else "") / path.name


def test_student_copies_lose_exactly_the_solution_cells(student_dir):
    assert sorted(p.name for p in student_dir.glob("*.ipynb")) == [p.name for p in NOTEBOOKS]
    assert sorted(p.name for p in (student_dir / "build").glob("*.ipynb")) == \
        [p.name for p in BUILD]
    for path in NOTEBOOKS + BUILD:
        classroom = json.loads(path.read_text(encoding="utf-8"))["cells"]
        student = json.loads(_copy(student_dir, path).read_text(encoding="utf-8"))["cells"]
        kept = [c["source"] for c in classroom if "solution" not in _tags(c)]
        assert [c["source"] for c in student] == kept, path.name
        assert not any("solution" in _tags(c) for c in student), path.name


def test_solutions_come_after_every_kept_code_cell():
    """A student copy's code is the first code cells of its classroom notebook, in order,
    followed only by answer cells and self-checks.

    So nbval, which executes each classroom notebook cell by cell in a fresh kernel, runs the
    student copy's code first, exactly as a student would, before any solution; a kept cell
    that needed a removed one would fail there.  The answer cells (``answer``: the student's
    dict, filled with None) and the checks (``check``) come after the solutions they check.
    (The execution test below runs the copies themselves as well.)
    """
    for path in NOTEBOOKS + BUILD:
        code = [c for c in json.loads(path.read_text(encoding="utf-8"))["cells"]
                if c["cell_type"] == "code"]
        kinds = ["solution" in _tags(c) for c in code]
        first_solution = kinds.index(True) if True in kinds else len(kinds)
        later = [c for c in code[first_solution:] if "solution" not in _tags(c)]
        assert not any(kinds[:first_solution]) and all(
            {"answer", "check"} & set(_tags(c)) for c in later), (
            f"{path.name}: a code cell that is neither a solution, an answer cell nor a check "
            "follows a solution cell")


def _statements(cells):
    """(index, label) of the exercise statement cells (metadata ``wecode_exercise``)."""
    return [(i, c["metadata"]["wecode_exercise"]) for i, c in enumerate(cells)
            if c["cell_type"] == "markdown" and "wecode_exercise" in c.get("metadata", {})]


def test_every_book_exercise_has_its_cells_in_the_notebook_of_its_section():
    from wecode import exercises

    found = {}
    for path in CLASSROOM:
        cells = json.loads(path.read_text(encoding="utf-8"))["cells"]
        for i, label in _statements(cells):
            assert label not in found, (label, path.name, found.get(label))
            found[label] = path.name
            section = exercises.exercise(label).section
            prefix = re.match(r"[\d_]+", path.stem).group(0).strip("_").replace("_", ".")
            assert (section + ".").startswith(prefix + "."), (label, path.name)
    assert set(exercises.labels()) <= set(found), set(exercises.labels()) - set(found)
    assert set(exercises.labels(extras=True)) == set(found)


def test_notebook_statements_are_the_exercises_statements():
    """Each statement cell shows the statement of wecode.exercises with the book's numbers
    (``exercises.statement``), under a heading with the page's number and the check's label,
    as notebooks/sync_exercises.py writes it (run it after changing a statement)."""
    from wecode import exercises

    sync = load_script("notebooks/sync_exercises.py")
    for path in CLASSROOM:
        cells = json.loads(path.read_text(encoding="utf-8"))["cells"]
        for i, label in _statements(cells):
            source = "".join(cells[i]["source"])
            number = label.split("-", 1)[1].replace("-", ".")[::-1].replace(".", "-", 1)[::-1]
            heading = source.splitlines()[0]
            assert re.fullmatch(r"#{2,3} (Extra e|E)xercise " + re.escape(number.upper())
                                + r"\b.*", heading), (path.name, heading)
            assert "\n\n" + exercises.statement(label) + "\n\n" in source, (path.name, label)
            assert f'exercises.check("{label}"' in source
            assert source == sync.markdown(label, heading.split()[0]), (
                f"{path.name}: {label} is out of date: python notebooks/sync_exercises.py")


def test_every_exercise_has_an_answer_cell_and_a_self_check():
    from wecode import exercises

    known = set(exercises.labels(extras=True))
    for path in CLASSROOM:
        cells = json.loads(path.read_text(encoding="utf-8"))["cells"]
        headings = _statements(cells)
        assert len(headings) >= 3, path.name
        for i, label in headings:
            assert label in known, (path.name, label)
            answer = cells[i + 1]
            assert "answer" in _tags(answer) and f"to {label}:" in "".join(answer["source"]), (
                path.name, label)
            checks = [c for c in cells[i + 1:] if "check" in _tags(c)]
            assert checks and f'exercises.check("{label}"' in "".join(
                "".join(c["source"]) for c in checks[:2]), (path.name, label)
        for c in cells:
            if "check" in _tags(c):
                out = "".join("".join(o.get("data", {}).get("text/plain", ""))
                              for o in c.get("outputs", []))
                assert ": right" in out, (path.name, "".join(c["source"]), out)


_REVEALS = re.compile(r"\b(check|check_implementation|answer|reference)\(")


def test_student_copies_carry_no_stored_check(student_dir):
    """No cell of a student copy that checks or computes an answer keeps an output: the
    classroom notebook ran it on the worked solution ("right, all 4 parts")."""
    seen = 0
    for path in sorted(student_dir.glob("*.ipynb")) + sorted((student_dir / "build").glob(
            "*.ipynb")):
        for c in json.loads(path.read_text(encoding="utf-8"))["cells"]:
            source = "".join(c["source"])
            if c["cell_type"] == "code" and ("check" in _tags(c) or _REVEALS.search(source)):
                seen += 1
                assert not c["outputs"] and c["execution_count"] is None, (path.name, source)
    assert seen >= 55       # 34 book exercises, 16 extras, 5 implementations


def _answer_cells(cells):
    """(index, label, parts) of every answer cell and the parts its check names."""
    out = []
    for i, c in enumerate(cells):
        if "answer" in _tags(c):
            label = re.search(r"Your answer to (\S+):", "".join(c["source"])).group(1)
            check = next("".join(d["source"]) for d in cells[i:] if "check" in _tags(d)
                         and f'"{label}"' in "".join(d["source"]))
            parts = re.search(r"parts=(\(.*?\))", check)
            out.append((i, label, eval(parts.group(1)) if parts else None))
    return out


def test_blank_answers_are_reported_as_not_given(student_dir):
    """The student copies as shipped: every check (run here, in-process) says no answer yet."""
    for path in CLASSROOM:
        cells = json.loads((student_dir / path.name).read_text(encoding="utf-8"))["cells"]
        namespace = {}
        for c in cells:
            if {"answer", "check"} & set(_tags(c)):
                source = "".join(c["source"])
                if "answer" in _tags(c):
                    exec(source, namespace)
                else:
                    result = eval(source.split("\n\n")[-1], {**namespace,
                                  "exercises": __import__("wecode.exercises").exercises})
                    assert not result.ok and "no answer yet" in result.message, result.message


def _with_reference_answers(path, target):
    """The student copy ``path`` with the reference answers (and implementations) put in."""
    nb = json.loads(path.read_text(encoding="utf-8"))
    cells = nb["cells"]
    for i, label, parts in _answer_cells(cells):
        var = "answer_" + label.replace("-", "_")
        keep = f" if k in {parts!r}" if parts else ""
        src = f'from wecode import exercises\n{var} = exercises.answer("{label}")'
        if parts:
            src += f"\n{var} = {{k: v for k, v in {var}.items(){keep}}}"
        cells[i]["source"] = src
    for c in cells:
        text = "".join(c["source"])
        if c["cell_type"] == "code" and "raise NotImplementedError" in text:
            name = re.search(r"def (\w+)\(", text).group(1)
            # the model answer as a student types it (wecode's own function is refused)
            import inspect

            from wecode import exercises
            c["source"] = "import numpy as np\n\n" + inspect.getsource(exercises.reference(name))
    target.write_text(json.dumps(nb), encoding="utf-8")
    return target


def _right(out: str) -> bool:
    return ": right" in out


def _not_answered(out: str) -> bool:
    """What a check says before any work: no answer yet, or a stub not written yet."""
    return ("no answer yet" in out or "not written yet" in out) and "right" not in out


async def _execute_all(paths, workers, judges=None):
    """Execute the notebooks, ``workers`` kernels at a time; (name, error or None) for each.

    ``judges`` (one per path; default: :func:`_right`) says whether a check's output is the
    one expected."""
    judges = judges or [_right] * len(paths)
    import asyncio

    import nbformat
    from nbclient import NotebookClient
    from nbclient.exceptions import CellExecutionError

    slots = asyncio.Semaphore(workers)

    async def one(path, judge):
        nb = nbformat.read(path, as_version=4)
        client = NotebookClient(nb, timeout=600, startup_timeout=300, kernel_name="python3",
                                resources={"metadata": {"path": str(path.parent)}})
        async with slots:
            try:
                await client.async_execute()
            except CellExecutionError as e:
                return path.name, str(e)[-3000:]
        said = [("".join("".join(o.get("data", {}).get("text/plain", ""))
                         for o in c.get("outputs", [])), c.source) for c in nb.cells
                if "check" in c.metadata.get("tags", [])]
        wrong = [f"{src}\n  -> {out!r}" for out, src in said if not judge(out)]
        return path.name, (f"checks not as expected ({judge.__name__}):\n"
                           + "\n".join(wrong)) if wrong or not (said or judge is _right) else None

    return await asyncio.gather(*(one(p, j) for p, j in zip(paths, judges)))


def _matplotlib_cannot_run_in_this_ipython():
    """matplotlib < 3.9 imports IPython.core.pylabtools.backend2gui, which IPython 9 removed."""
    import importlib.metadata as md

    def major_minor(name):
        return tuple(int(p) for p in md.version(name).split(".")[:2])
    try:
        return major_minor("matplotlib") < (3, 9) and major_minor("ipython") >= (9, 0)
    except md.PackageNotFoundError:
        return False


@pytest.mark.skipif(_matplotlib_cannot_run_in_this_ipython(),
                    reason="matplotlib < 3.9 cannot draw in an IPython 9 kernel (make test-min "
                           "at the floors); the copies are executed by make test")
def test_student_copies_run_and_pass_their_checks_with_the_reference_answers(student_dir,
                                                                            monkeypatch):
    import asyncio

    # the kernels import wecode from this checkout and draw without a display
    monkeypatch.setenv("PYTHONPATH", str(ROOT))
    monkeypatch.setenv("PYDEVD_DISABLE_FILE_VALIDATION", "1")
    monkeypatch.setenv("MPLBACKEND", "Agg")
    copies = sorted(student_dir.glob("*.ipynb")) + sorted((student_dir / "build").glob("*.ipynb"))
    assert len(copies) == len(NOTEBOOKS) + len(BUILD)
    filled = student_dir / "with-answers"
    filled.mkdir(exist_ok=True)
    paths = [_with_reference_answers(p, filled / p.name) for p in copies]
    # and the build track's as a student opens them, before any work: every check says "not
    # written yet", never "right" (the classroom copies' checks, as shipped, are run by
    # test_blank_answers_are_reported_as_not_given)
    shipped = sorted((student_dir / "build").glob("*.ipynb"))
    judges = [_right] * len(paths) + [_not_answered] * len(shipped)
    results = asyncio.run(_execute_all(paths + shipped, workers=os.cpu_count() or 2,
                                       judges=judges))
    failed = [f"{name}:\n{err}" for name, err in results if err is not None]
    assert not failed, "\n\n".join(failed)
