"""`make student-notebooks`: classroom notebooks without their solutions, and they still run.

The target removes every cell tagged ``solution`` (nbconvert's TagRemovePreprocessor). This test
runs the target into a temporary directory, checks that the solutions are gone and nothing else
is, and executes every student copy (nbclient, one kernel per notebook, as many kernels at a time
as cores) to show that no remaining cell depends on a removed one.  nbval checks the classroom
copies themselves.
"""
import json
import os
import pathlib
import subprocess
import sys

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


def test_solutions_come_after_every_kept_code_cell():
    """A student copy's code is the first code cells of its classroom notebook, in order.

    So nbval, which executes each classroom notebook cell by cell in a fresh kernel, runs the
    student copy's code first, exactly as a student would, before any solution; a kept cell
    that needed a removed one would fail there.  (The execution test below runs the copies
    themselves as well.)
    """
    for path in NOTEBOOKS:
        code = [c for c in json.loads(path.read_text(encoding="utf-8"))["cells"]
                if c["cell_type"] == "code"]
        kinds = ["solution" in _tags(c) for c in code]
        first_solution = kinds.index(True) if True in kinds else len(kinds)
        assert not any(kinds[:first_solution]) and all(kinds[first_solution:]), (
            f"{path.name}: a code cell without the solution tag follows a solution cell")


async def _execute_all(paths, workers):
    """Execute the notebooks, ``workers`` kernels at a time; (name, error or None) for each."""
    import asyncio

    import nbformat
    from nbclient import NotebookClient
    from nbclient.exceptions import CellExecutionError

    slots = asyncio.Semaphore(workers)

    async def one(path):
        nb = nbformat.read(path, as_version=4)
        client = NotebookClient(nb, timeout=600, startup_timeout=300, kernel_name="python3",
                                resources={"metadata": {"path": str(path.parent)}})
        async with slots:
            try:
                await client.async_execute()
            except CellExecutionError as e:
                return path.name, str(e)[-3000:]
        return path.name, None

    return await asyncio.gather(*(one(p) for p in paths))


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
def test_student_copies_execute_without_error(student_dir, monkeypatch):
    import asyncio

    # the kernels import wecode from this checkout and draw without a display
    monkeypatch.setenv("PYTHONPATH", str(ROOT))
    monkeypatch.setenv("PYDEVD_DISABLE_FILE_VALIDATION", "1")
    monkeypatch.setenv("MPLBACKEND", "Agg")
    paths = sorted(student_dir.glob("*.ipynb"))
    assert len(paths) == len(NOTEBOOKS)
    results = asyncio.run(_execute_all(paths, workers=os.cpu_count() or 2))
    failed = [f"{name}:\n{err}" for name, err in results if err is not None]
    assert not failed, "\n\n".join(failed)
