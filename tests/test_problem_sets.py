"""`python -m wecode problem-set SECTION --seed N -o DIR`: seeded notebooks and answer keys.

Two seeds give different numbers; the key's answers pass the seeded check and wrong ones fail;
the answer key executes (in a kernel, as a student would run it) with every check right, and
the student's notebook executes with every check saying "no answer yet".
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
    out = tmp_path_factory.mktemp("sets")
    for seed in (1, 2):
        assert main(["problem-set", "4.3.2.1", "--seed", str(seed), "-o", str(out)]) == 0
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
    assert len(outs) == 5 and all(": right" in o for o in outs), outs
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
                           "-o", str(tmp_path / "new")], capture_output=True, text=True,
                          env=dict(os.environ, PYTHONPATH=str(ROOT)))
    assert done.returncode == 0, done.stderr
    assert "answer key written to" in done.stdout
    assert sorted(p.name for p in (tmp_path / "new").iterdir()) == [
        "answer-key-4.4.2-seed3.ipynb", "problem-set-4.4.2-seed3.ipynb"]
