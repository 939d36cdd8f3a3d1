"""`make student-notebooks`: classroom notebooks without their solutions, and they still run.

The target removes every cell tagged ``solution`` (nbconvert's TagRemovePreprocessor). This test
runs the target into a temporary directory, checks that the solutions are gone and nothing else
is, and executes every student copy (in parallel, one kernel per notebook) to show that no
remaining cell depends on a removed one.  nbval checks the classroom copies themselves.
"""
import json
import os
import pathlib
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))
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


def test_student_copies_lose_exactly_the_solution_cells(student_dir):
    assert sorted(p.name for p in student_dir.glob("*.ipynb")) == [p.name for p in NOTEBOOKS]
    for path in NOTEBOOKS:
        classroom = json.loads(path.read_text(encoding="utf-8"))["cells"]
        student = json.loads((student_dir / path.name).read_text(encoding="utf-8"))["cells"]
        kept = [c["source"] for c in classroom if "solution" not in _tags(c)]
        assert [c["source"] for c in student] == kept, path.name
        assert not any("solution" in _tags(c) for c in student), path.name


def _execute(path):
    env = dict(os.environ, PYTHONPATH=str(ROOT), PYDEVD_DISABLE_FILE_VALIDATION="1",
               MPLBACKEND="Agg")
    done = subprocess.run([str(VENV / "bin" / "jupyter"), "nbconvert", "--to", "notebook",
                           "--execute", "--ExecutePreprocessor.timeout=600",
                           "--ExecutePreprocessor.startup_timeout=300",
                           "--output-dir", str(path.parent / "executed"), str(path)],
                          cwd=path.parent, env=env, capture_output=True, text=True)
    return path.name, done.returncode, done.stderr[-3000:]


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
def test_student_copies_execute_without_error(student_dir):
    paths = sorted(student_dir.glob("*.ipynb"))
    with ThreadPoolExecutor(max_workers=os.cpu_count() or 2) as pool:
        results = list(pool.map(_execute, paths))
    failed = [f"{name}:\n{err}" for name, rc, err in results if rc != 0]
    assert not failed, "\n\n".join(failed)
