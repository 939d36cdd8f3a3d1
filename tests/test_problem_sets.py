"""`python -m wecode problem-set SECTION --seed N -o DIR --key-dir KEYS`: seeded notebooks and
answer keys.

Two seeds give different numbers; the key's answers pass the seeded check and wrong ones fail;
the answer key executes (in a kernel, as a student would run it) with every check right, and
the student's notebook executes with every check saying "no answer yet".  The key goes to a
folder of its own (never into the problem set's), readable by its owner only; with a
lecturer's secret the numbers change and a key written without the secret fails; a graded set
has no check cells.
"""
from __future__ import annotations

import json
import os
import pathlib
import re
import subprocess
import sys

import pytest

from wecode import exercises
from wecode.__main__ import main

ROOT = pathlib.Path(__file__).resolve().parents[1]


def _cells(path):
    return json.loads(path.read_text(encoding="utf-8"))["cells"]


def _source(cell):
    return "".join(cell["source"])


@pytest.fixture(scope="module")
def two_seeds(tmp_path_factory):
    out, keys = tmp_path_factory.mktemp("sets"), tmp_path_factory.mktemp("keys")
    with pytest.MonkeyPatch.context() as mp:
        mp.delenv("WECODE_SECRET", raising=False)
        assert main(["problem-set", "4.3.2.1", "--seed", "1", "2", "-o", str(out),
                     "--key-dir", str(keys)]) == 0
    for p in keys.iterdir():                  # (the tests below read both from one folder)
        p.rename(out / p.name)
    return out


def test_two_seeds_give_different_numbers_and_the_same_exercises(two_seeds):
    one = _cells(two_seeds / "problem-set-4.3.2.1-seed1.ipynb")
    two = _cells(two_seeds / "problem-set-4.3.2.1-seed2.ipynb")
    md1 = [_source(c) for c in one if c["cell_type"] == "markdown"]
    md2 = [_source(c) for c in two if c["cell_type"] == "markdown"]
    assert len(md1) == len(md2) == 1 + len(exercises.labels("4.3.2.1", designs=True))
    differ = [a != b for a, b in zip(md1[1:], md2[1:])]
    assert sum(differ) >= len(differ) - 1        # ex-4-3-2-1-4 may draw the same damping
    numbers = lambda text: re.findall(r"\d+\.?\d*", text)  # noqa: E731
    assert numbers(md1[1]) != numbers(md2[1])
    for label in exercises.labels("4.3.2.1", designs=True):
        assert any(f"`{label}`" in m for m in md1)


def test_the_key_passes_its_checks_and_wrong_answers_fail(two_seeds):
    key = _cells(two_seeds / "answer-key-4.3.2.1-seed1.ipynb")
    student = _cells(two_seeds / "problem-set-4.3.2.1-seed1.ipynb")
    assert any("Rubric" in _source(c) for c in key)
    assert not any("Rubric" in _source(c) for c in student)
    checks = [_source(c) for c in key if "check" in c["metadata"].get("tags", [])]
    assert len(checks) == len(exercises.labels("4.3.2.1", designs=True))
    assert all("seed=SEED" in c for c in checks)
    for label in exercises.labels("4.3.2.1"):
        right = exercises.answer(label, seed=1)
        assert exercises.check(label, right, seed=1).ok
        assert right != exercises.answer(label, seed=2) or label == "ex-4-3-2-1-4"
        wrong = {k: (v * 1.2 if isinstance(v, float) else v) for k, v in right.items()} \
            if isinstance(right, dict) else (
                [x * 1.2 for x in right] if isinstance(right, list) else right * 1.2)
        assert not exercises.check(label, wrong, seed=1).ok


def test_bad_section_and_seed_are_one_line_errors(tmp_path, capsys):
    assert main(["problem-set", "9.9", "--seed", "1", "-o", str(tmp_path)]) == 2
    assert "section must be one with exercises" in capsys.readouterr().err
    assert main(["problem-set", "3.12", "--seed", "-1", "-o", str(tmp_path)]) == 2
    assert "seed must be a non-negative integer" in capsys.readouterr().err
    assert not list(tmp_path.iterdir())


def test_the_notebooks_execute(two_seeds):
    """The key runs in a kernel with every check right; the blank student notebook's cells run
    (here, in this process) with every check saying that no answer is given yet."""
    import nbformat
    from nbclient import NotebookClient

    os.environ.update(PYTHONPATH=str(ROOT), PYDEVD_DISABLE_FILE_VALIDATION="1")
    nb = nbformat.read(two_seeds / "answer-key-4.3.2.1-seed2.ipynb", as_version=4)
    NotebookClient(nb, timeout=300, kernel_name="python3").execute()
    outs = ["".join(c.outputs[0]["data"]["text/plain"]) for c in nb.cells
            if "check" in c.metadata.get("tags", [])]
    assert len(outs) == len(exercises.labels("4.3.2.1", designs=True)) >= 5
    assert all(": right" in o for o in outs), outs
    namespace = {}
    for cell in _cells(two_seeds / "problem-set-4.3.2.1-seed2.ipynb"):
        if cell["cell_type"] == "code":
            if "check" in cell["metadata"].get("tags", []):
                result = eval(_source(cell), namespace)
                assert not result.ok and "no answer yet" in result.message, result.message
            else:
                exec(_source(cell), namespace)


def test_the_console_script_form(tmp_path):
    done = subprocess.run([sys.executable, "-m", "wecode", "problem-set", "4.4.2", "--seed", "3",
                           "-o", str(tmp_path / "new"), "--key-dir", str(tmp_path / "keys")],
                          capture_output=True, text=True,
                          env=dict(os.environ, PYTHONPATH=str(ROOT)))
    assert done.returncode == 0, done.stderr
    assert "answer key written to" in done.stdout
    assert sorted(p.name for p in (tmp_path / "new").iterdir()) == [
        "problem-set-4.4.2-seed3.ipynb"]
    assert sorted(p.name for p in (tmp_path / "keys").iterdir()) == [
        "answer-key-4.4.2-seed3.ipynb"]


# ------------------------------------------------------------ answers kept for the lecturer
def test_the_key_goes_to_a_folder_of_its_own(tmp_path, capsys, monkeypatch):
    monkeypatch.delenv("WECODE_SECRET", raising=False)
    sets = tmp_path / "problem-sets" / "student-17"
    for inside in (sets, sets / "keys", sets / "a" / ".." / "b"):
        assert main(["problem-set", "3.11", "--seed", "17", "-o", str(sets),
                     "--key-dir", str(inside)]) == 2
        assert "key_dir must be a folder of its own" in capsys.readouterr().err
        assert not sets.exists()
    assert main(["problem-set", "3.11", "--seed", "17", "-o", str(sets)]) == 0
    out = capsys.readouterr().out
    assert "no answer key written" in out
    assert [p.name for p in sets.iterdir()] == ["problem-set-3.11-seed17.ipynb"]
    keys = tmp_path / "keys"
    assert main(["problem-set", "3.11", "--seed", "17", "-o", str(sets),
                 "--key-dir", str(keys)]) == 0
    assert "WECODE_SECRET is not set" in capsys.readouterr().err
    key = keys / "answer-key-3.11-seed17.ipynb"
    assert [p.name for p in sets.iterdir()] == ["problem-set-3.11-seed17.ipynb"]
    assert key.stat().st_mode & 0o777 == 0o600
    assert keys.stat().st_mode & 0o077 == 0


def _answers(path):
    """The answer cells of a notebook, evaluated (``answer_... = <value>``)."""
    namespace = {}
    for cell in _cells(path):
        if cell["cell_type"] == "code" and _source(cell).startswith("answer_"):
            exec(_source(cell), namespace)
    return {k[len("answer_"):].replace("_", "-"): v for k, v in namespace.items()
            if k.startswith("answer_")}


def test_a_secret_salts_the_seed(tmp_path, monkeypatch):
    """With WECODE_SECRET the numbers are not those of the bare seed: a key written without
    the secret (all that a student who knows the seed can write) fails the salted check, the
    lecturer's key passes it, and the student's copy never carries the secret."""
    from wecode.exercises.problem_sets import salted_seed
    section, seed, secret = "4.4.2", 5, "correct horse battery staple"
    monkeypatch.delenv("WECODE_SECRET", raising=False)
    assert main(["problem-set", section, "--seed", str(seed), "-o", str(tmp_path / "plain"),
                 "--key-dir", str(tmp_path / "plain-key")]) == 0
    monkeypatch.setenv("WECODE_SECRET", secret)
    assert main(["problem-set", section, "--seed", str(seed), "-o", str(tmp_path / "set"),
                 "--key-dir", str(tmp_path / "key")]) == 0
    student = tmp_path / "set" / f"problem-set-{section}-seed{seed}.ipynb"
    text = student.read_text("utf-8")
    assert secret not in text and str(salted_seed(seed, secret)) not in text
    assert f"SEED = {seed}" in text
    meta = json.loads(text)["metadata"]["wecode"]["problem_set"]
    assert meta == {"section": section, "seed": seed, "salted": True, "self_checks": True,
                    "answer_key": False}
    drawn = salted_seed(seed, secret)
    assert drawn != seed and drawn == salted_seed(seed, secret)
    assert salted_seed(seed, secret + "x") != drawn and salted_seed(seed, None) == seed
    plain = _answers(tmp_path / "plain-key" / f"answer-key-{section}-seed{seed}.ipynb")
    real = _answers(tmp_path / "key" / f"answer-key-{section}-seed{seed}.ipynb")
    labels = exercises.labels(section)
    assert sum(not exercises.check(lb, plain[lb], seed=drawn).ok for lb in labels) >= 3
    assert all(exercises.check(lb, real[lb], seed=drawn).ok for lb in labels)
    # The student's check cells, run here without the secret, check by the numbers shown.
    monkeypatch.delenv("WECODE_SECRET")
    namespace = {}
    for cell in _cells(student):
        if cell["cell_type"] != "code":
            continue
        if "check" in cell["metadata"].get("tags", []):
            label = re.search(r'check\("([^"]+)"', _source(cell))[1]
            if label in labels:
                namespace[f"answer_{label.replace('-', '_')}"] = real[label]
                assert eval(_source(cell), namespace).ok, label
        else:
            exec(_source(cell), namespace)
    for label in labels:                  # the numbers shown are those the grader draws
        assert namespace["PARAMS"][label] == json.loads(json.dumps(
            exercises.params(label, drawn)))
        assert exercises.params(label, drawn) != exercises.params(label, seed)


def test_a_graded_set_has_no_self_checks(tmp_path, monkeypatch):
    monkeypatch.delenv("WECODE_SECRET", raising=False)
    assert main(["problem-set", "3.12", "--seed", "4", "-o", str(tmp_path),
                 "--no-self-checks"]) == 0
    cells = _cells(tmp_path / "problem-set-3.12-seed4.ipynb")
    assert not any("check(" in _source(c) or "PARAMS" in _source(c) for c in cells)
    assert not any("check" in c["metadata"].get("tags", []) for c in cells)
    assert "there are no check cells" in _source(cells[0])
    assert sum(_source(c).startswith("answer_") for c in cells) == len(
        exercises.labels("3.12", designs=True))


def test_check_by_params_validates_them():
    label = "ex-4-4-2-1"
    shown = exercises.params(label, 9)
    right = exercises.answer(label, 9)
    assert exercises.check(label, right, params=shown).ok
    assert not exercises.check(label, right, params=exercises.params(label, 10)).ok
    with pytest.raises(ValueError, match="^params must be a dict with the parameters"):
        exercises.check(label, right, params={"x": 1.0})
    with pytest.raises(ValueError, match="^give seed or params, not both"):
        exercises.check(label, right, seed=9, params=shown)


def test_every_section_has_two_distinct_templates_and_no_two_weeks_share_one(tmp_path):
    """Issue 25, item 6: templates A and B of every section are disjoint, together the
    section's exercises; the syllabus sets a different (section, template) every week; the
    written set holds exactly its template's exercises and says so in its metadata."""
    from wecode.exercises.problem_sets import template_labels, write_problem_set
    sections = sorted({exercises.exercise(lb).section for lb in exercises.labels()})
    for sec in sections:
        a, b = template_labels(sec, "A"), template_labels(sec, "B")
        assert a and b and not set(a) & set(b), sec
        assert sorted(a + b) == sorted(exercises.labels(sec)), sec
    with pytest.raises(ValueError, match="template"):
        template_labels("3.10", "C")
    guide = (pathlib.Path(__file__).parents[1] / "book" / "reference" /
             "instructors_guide.md").read_text(encoding="utf-8")
    weeks = re.findall(r"^\| \d+ \|.*\| `([\d.-]+)` ([AB])\b", guide, re.M)
    assert len(weeks) == 13 and len(set(weeks)) == 13, weeks
    path, _ = write_problem_set("3.10", 5, tmp_path, template="B", secret="")
    nb = json.loads(path.read_text(encoding="utf-8"))
    shown = re.findall(r"`(ex-[\d-]+)`", "".join("".join(c["source"]) for c in nb["cells"]))
    assert shown == template_labels("3.10", "B")
    assert nb["metadata"]["wecode"]["problem_set"]["template"] == "B"


def test_each_design_project_has_a_full_rubric_shown_in_the_guide():
    """Criteria, points (100 in all) and what a top answer shows; the guide's tables are the
    catalogue's rubric, row by row, and exercises.rubric prints every criterion."""
    from wecode.exercises.design import RUBRICS
    guide = (ROOT / "book" / "reference" / "instructors_guide.md").read_text(encoding="utf-8")
    assert set(RUBRICS) == set(exercises.labels(designs=True)) - set(exercises.labels())
    for label, rows in RUBRICS.items():
        assert len(rows) >= 4 and sum(r[1] for r in rows) == 100, label
        text = exercises.rubric(label)
        for name, points, top in rows:
            assert len(top) > 40, (label, name)
            assert f"| {name} | {points} | {top} |" in guide, (label, name)
            assert f"{name} [{points} points]" in text
