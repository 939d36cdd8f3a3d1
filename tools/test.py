"""``make check`` and ``make test``: which tests run, in which order, beside what.

``python -m tools.test check`` (``make check``, the inner loop): the package tests and the
notebooks (nbval on ``notebooks/``, the student copies), no book and no browser, in one pytest
with a process per core.

``python -m tools.test`` (``make test``): every test, on a machine of two cores:

1. the book is built (:mod:`tools.book`, one process), beside the package tests (one process)
   and the wheel (``make wheel``);
2. the student edition of the book is built from the same execution cache, beside the tests of
   the built book: the browser test (one process for the chapters, one for the reference
   pages), search, the API reference, the course pages, the printed pages, the wheel;
3. the tests of the student edition.

The notebook tests run from the start to the end at the lowest CPU priority (nice 19), so they
take only what the others leave idle; their report comes last.  ``PYTEST_ARGS`` (an environment
variable; the Makefile passes its own) adds pytest options to every run.  The exit status is
that of the first step that failed; a failed book build stops the run.
"""
from __future__ import annotations

import os
import pathlib
import shlex
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[1]
LOGS = ROOT / "_build" / "test-logs"
#: The tests that need the built book (or the wheel); ``make check`` leaves them out.
BOOK_TESTS = ["tests/test_book_browser.py", "tests/test_book_search.py",
              "tests/test_api_reference.py", "tests/test_course_pages.py",
              "tests/test_book_math.py", "tests/test_pdf.py", "tests/test_wheel.py"]
STUDENT_TESTS = ["tests/test_student_book.py"]
NOTEBOOKS = ["tests/test_student_notebooks.py", "--nbval", "--nbval-sanitize-with",
             "notebooks/sanitize.cfg", "notebooks"]


def _pytest(*args: str) -> list[str]:
    extra = shlex.split(os.environ.get("PYTEST_ARGS", ""))
    return [sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", *args, *extra]


def _ignore(paths) -> list[str]:
    return [f"--ignore={p}" for p in paths]


class Step:
    """A command run in the background, its output kept in ``_build/test-logs/NAME.log``."""

    def __init__(self, name: str, cmd: list[str], nice: int = 0, env: dict | None = None):
        LOGS.mkdir(parents=True, exist_ok=True)
        self.name, self.log = name, LOGS / f"{name}.log"
        print(f"[{name}] {shlex.join(cmd)} (in the background)", flush=True)
        with open(self.log, "w") as out:
            self.proc = subprocess.Popen(cmd, cwd=ROOT, stdout=out, stderr=subprocess.STDOUT,
                                         env=env, preexec_fn=(lambda: os.nice(nice)) if nice
                                         else None)

    def wait(self, show: bool = True) -> int:
        status = self.proc.wait()
        if show or status:
            print(f"--- [{self.name}] exit {status}:\n{self.log.read_text()}", flush=True)
        return status


def _run(cmd: list[str], env: dict | None = None) -> int:
    print(shlex.join(cmd), flush=True)
    return subprocess.run(cmd, cwd=ROOT, env=env).returncode


def check() -> int:
    """The package tests and the notebooks (``make check``)."""
    return _run(_pytest("-n", "auto", "--dist", "loadscope", "tests", *NOTEBOOKS[1:],
                        *_ignore(BOOK_TESTS + STUDENT_TESTS)))


def test() -> int:
    """Every test (``make test``)."""
    env = dict(os.environ, WECODE_REQUIRE_BOOK="1", WECODE_REQUIRE_WHEEL="1")
    notebooks = Step("notebooks", _pytest(*NOTEBOOKS), nice=19)
    book = Step("book", [sys.executable, "-m", "tools.book"])
    wheel = Step("wheel", ["make", "--no-print-directory", "wheel"])
    statuses = [_run(_pytest("-p", "no:xdist", "tests",
                             *_ignore(BOOK_TESTS + STUDENT_TESTS + NOTEBOOKS[:1])))]
    statuses.append(wheel.wait(show=False))
    if book.wait(show=False):
        book.wait()
        notebooks.proc.kill()
        return book.proc.returncode
    student = Step("student-book", [sys.executable, "-m", "tools.book", "student"])
    statuses.append(_run(_pytest("-n", "2", "--dist", "loadscope", *BOOK_TESTS), env=env))
    statuses.append(student.wait(show=False) or
                    _run(_pytest(*STUDENT_TESTS), env=env))
    statuses.append(notebooks.wait())
    return next((s for s in statuses if s), 0)


if __name__ == "__main__":
    what = sys.argv[1:] or ["test"]
    if what not in (["test"], ["check"]):
        raise SystemExit("usage: python -m tools.test [test|check]")
    sys.exit(check() if what == ["check"] else test())
