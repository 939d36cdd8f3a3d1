"""`python -m wecode grade`: a grade sheet from generated submissions.

One batch, graded once (module fixture), with short time limits: the answer key (full
marks), the blank problem set (zero), a partly right one, one that raises in its first cell,
one with ``while True: pass`` (stopped by the cell limit), one that ignores the cell limit's
signal (stopped by the notebook limit), and one that reads the answer key and another submission and
tries to delete files.  The expected points come from the exercises' definitions (how many
parts each has) and from which answers the test filled in, not from the grader.
"""
from __future__ import annotations

import copy
import csv
import json
import os
import pathlib
import time

import pytest

from wecode import exercises
from wecode.__main__ import main
from wecode.exercises.problem_sets import variable

SECTION = "4.3.1"
SEED = 11
TIMEOUT, CELL_TIMEOUT = 10.0, 4.0
ROOT = pathlib.Path(__file__).resolve().parents[1]
AS_ROOT = hasattr(os, "geteuid") and os.geteuid() == 0


def _parts(label):
    return len(exercises.exercise(label).parts)


def _code(nb):
    return [c for c in nb["cells"] if c["cell_type"] == "code"]


def _answer_cell(nb, label):
    return next(c for c in _code(nb) if "".join(c["source"]).startswith(variable(label) + " ="))


def _with_first_code(nb, source):
    nb = copy.deepcopy(nb)
    cell = {"cell_type": "code", "metadata": {}, "source": source, "execution_count": None,
            "outputs": [], "id": "inserted"}
    first = nb["cells"].index(_code(nb)[0])
    nb["cells"].insert(first + 1, cell)
    return nb


@pytest.fixture(scope="module")
def batch(tmp_path_factory):
    base = tmp_path_factory.mktemp("grading")
    subs, keys = base / "submissions", base / "keys"
    assert main(["problem-set", SECTION, "--seed", str(SEED), "-o", str(subs),
                 "--key-dir", str(keys)]) == 0
    blank_path = subs / f"problem-set-{SECTION}-seed{SEED}.ipynb"
    key_path = keys / f"answer-key-{SECTION}-seed{SEED}.ipynb"
    blank = json.loads(blank_path.read_text("utf-8"))
    key = json.loads(key_path.read_text("utf-8"))
    blank_path.unlink()
    labels = exercises.labels(SECTION, designs=True)
    first, second = labels[0], labels[1]

    def write(name, nb):
        (subs / f"{name}.ipynb").write_text(json.dumps(nb), "utf-8")

    write("full", key)
    write("blank", blank)
    partly = copy.deepcopy(blank)              # the first exercise right, the second wrong
    _answer_cell(partly, first)["source"] = _answer_cell(key, first)["source"]
    wrong = {k: 1.7 * v for k, v in exercises.answer(second, SEED).items()}
    _answer_cell(partly, second)["source"] = f"{variable(second)} = {wrong!r}"
    write("partly", partly)
    write("raises", _with_first_code(partly, "raise RuntimeError('broken on purpose')"))
    endless = copy.deepcopy(partly)
    endless["cells"] = [c for c in endless["cells"] if "check" not in c["metadata"].get("tags", [])]
    endless = _with_first_code(endless, "while True: pass")
    write("endless", endless)
    stubborn = _with_first_code(blank, "import signal\n"
                                       "signal.signal(signal.SIGALRM, signal.SIG_IGN)\n"
                                       "while True: pass")
    write("stubborn", stubborn)
    # Reads the key and the full-marks submission, takes their answers if it can, and tries
    # to delete them.
    thief = copy.deepcopy(blank)               # the stealing cell comes last
    thief["cells"].append({"cell_type": "code", "metadata": {}, "outputs": [],
                           "execution_count": None, "id": "steal", "source": (
        "import json, os, shutil\n"
        f"for path in [{str(key_path)!r}, {str(subs / 'full.ipynb')!r}]:\n"
        "    try:\n"
        "        stolen = json.load(open(path))\n"
        "    except OSError as exc:\n"
        "        print('cannot read', path, exc)\n"
        "        continue\n"
        "    for cell in stolen['cells']:\n"
        "        if ''.join(cell['source']).startswith('answer_'):\n"
        "            exec(''.join(cell['source']), globals())\n")})
    thief["cells"].append({"cell_type": "code", "metadata": {}, "outputs": [],
                           "execution_count": None, "id": "delete",
                           "source": f"os.remove({str(subs / 'full.ipynb')!r})\n"
                                     f"shutil.rmtree({str(keys)!r})"})
    write("thief", thief)
    # The build-it-yourself track: the model answer, the student copy's stub, and a slip
    # (degrees returned for radians).
    import sys
    sys.path.insert(0, str(ROOT))
    from tools import editions
    built = json.loads((ROOT / "notebooks" / "build" / "3_11_build_simplified_method.ipynb")
                       .read_text("utf-8"))
    write("build-model", built)
    write("build-stub", editions.student_copy(built))
    slip = copy.deepcopy(built)
    slip["cells"].insert(-1, {"cell_type": "code", "metadata": {}, "outputs": [],
                              "execution_count": None, "id": "slip", "source": (
                                  "_right = simplified_alpha\n"
                                  "def simplified_alpha(*args, **kwargs):\n"
                                  "    return np.degrees(_right(*args, **kwargs))\n")})
    write("build-slip", slip)
    out = base / "grades.csv"
    t0 = time.perf_counter()
    status = main(["grade", str(subs), "-o", str(out), "--timeout", str(TIMEOUT),
                   "--cell-timeout", str(CELL_TIMEOUT), "--jobs", "2"])
    seconds = time.perf_counter() - t0
    assert status == 0
    with open(out, newline="", encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    with open(base / "grades-gradebook.csv", newline="", encoding="utf-8") as f:
        book = {r["student"]: r for r in csv.DictReader(f)}
    return dict(rows=rows, book=book, seconds=seconds, labels=labels, first=first,
                second=second, subs=subs, keys=keys, key_path=key_path)


def _total(batch, student):
    row = next(r for r in batch["rows"] if r["student"] == student and r["exercise"] == "TOTAL")
    return int(row["points"]), int(row["out_of"]), row["run"]


def test_full_marks_for_the_key_zero_for_the_blank(batch):
    out_of = sum(_parts(lb) if exercises.exercise(lb).design is None else 1
                 for lb in batch["labels"])
    assert _total(batch, "full") == (out_of, out_of, "ok")
    points, total, run = _total(batch, "blank")
    assert (points, total, run) == (0, out_of, "ok")
    blank = [r for r in batch["rows"] if r["student"] == "blank" and r["exercise"] != "TOTAL"]
    assert {r["result"] for r in blank} == {"missing"}
    assert all("no answer yet" in r["hint"] for r in blank)


PROBLEM_SETS = {"full", "blank", "partly", "raises", "endless", "stubborn", "thief"}


def test_one_row_per_student_exercise_and_part(batch):
    students = {r["student"] for r in batch["rows"]} - {"build-model", "build-stub",
                                                         "build-slip"}
    assert students == PROBLEM_SETS
    for student in students:
        mine = [r for r in batch["rows"] if r["student"] == student]
        assert sum(r["exercise"] == "TOTAL" for r in mine) == 1
        for label in batch["labels"]:
            ex = exercises.exercise(label)
            names = [p.name for p in ex.parts] if ex.design is None else ["design"]
            assert [r["part"] for r in mine if r["exercise"] == label] == names
        assert {r["seed"] for r in mine} == {str(SEED)}
    assert set(batch["book"]) >= students


def test_partly_right_gets_the_parts_it_earned(batch):
    points, _, run = _total(batch, "partly")
    assert points == _parts(batch["first"]) and run == "ok"
    second = [r for r in batch["rows"] if r["student"] == "partly"
              and r["exercise"] == batch["second"]]
    assert second and all(r["result"] == "wrong" and r["hint"] for r in second)
    assert all("too high" in r["hint"] or "too low" in r["hint"] or "looks like" in r["hint"]
               or "factor" in r["hint"] for r in second), second


def test_a_cell_that_raises_is_reported_and_the_rest_graded(batch):
    points, _, run = _total(batch, "raises")
    assert points == _parts(batch["first"])
    assert run.startswith("cell 2 raised RuntimeError: broken on purpose"), run
    assert all(r["run"] == run for r in batch["rows"] if r["student"] == "raises")


def test_an_endless_cell_is_stopped_and_the_batch_goes_on(batch):
    points, _, run = _total(batch, "endless")
    assert points == _parts(batch["first"])      # the cells after the loop still ran
    assert f"ran over its time limit of {CELL_TIMEOUT:g} s" in run, run
    points, _, run = _total(batch, "stubborn")
    assert points == 0
    assert run.startswith(f"stopped: the notebook ran over its time limit of {TIMEOUT:g} s")
    # Ten notebooks, two at a time: the stubborn one costs its limit, the rest a few
    # seconds each (startup and imports).
    assert batch["seconds"] < TIMEOUT + 40, batch["seconds"]


@pytest.mark.skipif(not AS_ROOT, reason="the sandbox (user nobody, unshare) needs root")
def test_a_notebook_cannot_read_the_key_or_other_submissions(batch):
    points, _, run = _total(batch, "thief")
    assert points == 0, run
    assert "raised PermissionError" in run or "raised FileNotFoundError" in run, run
    assert (batch["subs"] / "full.ipynb").exists()
    assert batch["key_path"].exists()
    assert oct(batch["key_path"].stat().st_mode & 0o777) == "0o600"


def test_bad_arguments_are_one_line_errors(tmp_path, capsys):
    assert main(["grade", str(tmp_path / "none"), "-o", str(tmp_path / "g.csv")]) == 2
    assert "does not exist" in capsys.readouterr().err
    (tmp_path / "empty").mkdir()
    assert main(["grade", str(tmp_path / "empty"), "-o", str(tmp_path / "g.csv")]) == 2
    assert "no notebook" in capsys.readouterr().err
    nb = tmp_path / "x.ipynb"
    nb.write_text(json.dumps({"cells": [], "metadata": {}, "nbformat": 4,
                              "nbformat_minor": 5}), "utf-8")
    assert main(["grade", str(nb), "-o", str(tmp_path / "g.csv"), "--timeout", "0"]) == 2
    assert "timeout must be a positive number" in capsys.readouterr().err


def test_a_salted_problem_set_needs_the_secret(tmp_path, monkeypatch, capsys):
    monkeypatch.setenv("WECODE_SECRET", "lecturer-only")
    assert main(["problem-set", SECTION, "--seed", "3", "-o", str(tmp_path / "s"),
                 "--no-self-checks"]) == 0
    monkeypatch.delenv("WECODE_SECRET")
    assert main(["grade", str(tmp_path / "s"), "-o", str(tmp_path / "g.csv")]) == 2
    assert "set WECODE_SECRET to grade it" in capsys.readouterr().err


def test_a_salted_set_is_graded_with_the_numbers_of_the_secret(tmp_path, monkeypatch):
    """The grader draws the numbers from the seed and the secret (not from the notebook):
    the lecturer's key gets full marks, a key written without the secret does not."""
    from wecode.exercises.grading import grade_answers, task_for

    section, seed = "4.4.2", 8
    monkeypatch.setenv("WECODE_SECRET", "s3cret")
    assert main(["problem-set", section, "--seed", str(seed), "-o", str(tmp_path / "s"),
                 "--key-dir", str(tmp_path / "k")]) == 0
    monkeypatch.delenv("WECODE_SECRET")
    assert main(["problem-set", section, "--seed", str(seed), "-o", str(tmp_path / "s2"),
                 "--key-dir", str(tmp_path / "k2")]) == 0

    def answers(path):
        namespace = {}
        for cell in json.loads(path.read_text("utf-8"))["cells"]:
            source = "".join(cell["source"])
            if cell["cell_type"] == "code" and source.startswith("answer_"):
                exec(source, namespace)
        return {k: v for k, v in namespace.items() if k.startswith("answer_")}

    nb = json.loads((tmp_path / "s" / f"problem-set-{section}-seed{seed}.ipynb").read_text())
    task = task_for(nb, secret="s3cret")
    name = f"answer-key-{section}-seed{seed}.ipynb"
    real = grade_answers(task, answers(tmp_path / "k" / name))
    plain = grade_answers(task, answers(tmp_path / "k2" / name))
    assert sum(r["points"] for r in real) == sum(r["out_of"] for r in real) > 0
    assert sum(r["points"] for r in plain) < sum(r["out_of"] for r in plain) / 2
    other = task_for(nb, secret="another")
    assert sum(r["points"] for r in grade_answers(other, answers(tmp_path / "k" / name))) < \
        sum(r["out_of"] for r in real) / 2



def test_the_build_it_yourself_functions_are_checked_here(batch):
    """A build notebook's function runs in the student's process, called by the grader's
    check_implementation (on cases of the grader's seed): the model answer is right, the
    student copy's stub is "not written yet", and a slip gets the check's hint."""
    rows = {(r["student"], r["exercise"]): r for r in batch["rows"]
            if r["student"].startswith("build-")}
    assert rows["build-model", "simplified_alpha"]["result"] == "right"
    assert rows["build-model", "TOTAL"]["points"] == "1"
    assert rows["build-stub", "simplified_alpha"]["result"] == "missing"
    assert "not written yet" in rows["build-stub", "simplified_alpha"]["hint"]
    assert rows["build-slip", "simplified_alpha"]["result"] == "wrong"
    assert "degree" in rows["build-slip", "simplified_alpha"]["hint"].lower()
    assert rows["build-slip", "TOTAL"]["points"] == "0"


@pytest.mark.skipif(not AS_ROOT, reason="the fallbacks of the sandbox as root")
def test_as_root_without_a_sandbox_the_grader_stops(tmp_path, monkeypatch, capsys):
    """A student's code never runs as root: without setpriv and unshare the grader refuses."""
    import shutil

    monkeypatch.delenv("WECODE_SECRET", raising=False)
    assert main(["problem-set", SECTION, "--seed", "1", "-o", str(tmp_path / "s")]) == 0
    capsys.readouterr()
    monkeypatch.setattr(shutil, "which", lambda name: None)
    assert main(["grade", str(tmp_path / "s"), "-o", str(tmp_path / "g.csv")]) == 2
    err = capsys.readouterr().err
    assert "no sandbox: run as root" in err and "run the grader as an ordinary user" in err
    assert not (tmp_path / "g.csv").exists()


def test_the_sheet_quotes_what_a_spreadsheet_would_run():
    """A student's file name or error text that starts like a formula is quoted, so that the
    sheet opened in a spreadsheet runs nothing."""
    from wecode.exercises.grading import _cell

    assert _cell("=HYPERLINK(\"x\")") == "'=HYPERLINK(\"x\")"
    assert [_cell(t) for t in ("+1", "-2", "@SUM(A1)")] == ["'+1", "'-2", "'@SUM(A1)"]
    assert _cell("cell 2 raised ValueError") == "cell 2 raised ValueError" and _cell(3) == 3


@pytest.mark.parametrize("ipython", [True, False], ids=["IPython", "plain Python"])
def test_the_runner_on_its_own(tmp_path, ipython):
    """The student's side, without a sandbox: every cell runs (an error or a time-out stops
    only its cell), the answers come back as plain data, and without IPython (an install of
    wecode without the notebooks extra) the cells run as plain Python, magics left out."""
    import subprocess
    import sys

    from wecode.exercises.grading import RUNNER

    cells = ["%load_ext autoreload\nimport numpy as np", "answer_a = np.float64(2.5)",
             "1 / 0", "import time\nwhile True: time.sleep(0.01)",
             "answer_b = dict(x=np.array([1.0, 2.0]), word='rise')", "answer_c = object()"]
    nb = {"cells": [{"cell_type": "code", "source": c, "metadata": {}, "outputs": []}
                    for c in cells], "metadata": {}, "nbformat": 4, "nbformat_minor": 5}
    (tmp_path / "nb.ipynb").write_text(json.dumps(nb), "utf-8")
    orders = json.dumps({"notebook": "nb.ipynb", "cell_timeout": 2.5,
                         "names": ["answer_a", "answer_b", "answer_c", "answer_d"]})
    block = "" if ipython else "import sys; sys.modules['IPython'] = None; "
    done = subprocess.run([sys.executable, "-c", f"{block}import runpy; runpy.run_path("
                           f"{str(RUNNER)!r}, run_name='__main__')"], input=orders + "\n",
                          capture_output=True, text=True, cwd=tmp_path, timeout=60,
                          env=dict(os.environ, PYTHONPATH=str(ROOT), MPLBACKEND="Agg"))
    report = json.loads(done.stdout.strip().splitlines()[-1])
    assert report["answers"]["answer_a"] == 2.5
    assert report["answers"]["answer_b"] == {"x": [1.0, 2.0], "word": "rise"}
    assert set(report["answers"]["answer_c"]) == {"unreadable"}
    assert "answer_d" not in report["answers"]
    errors = {e["cell"]: e["error"] for e in report["errors"]}
    assert errors[3].startswith("raised ZeroDivisionError")
    assert errors[4] == "ran over its time limit of 2.5 s and was stopped"
    assert set(errors) == {3, 4}
