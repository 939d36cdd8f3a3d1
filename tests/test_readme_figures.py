"""The README's figures come from tools/readme_figures.py, between its two markers."""
import pathlib
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
from tools import readme_figures as rf  # noqa: E402


def test_the_readme_holds_the_measured_block_once():
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    assert text.count(rf.START) == 1 and text.count(rf.END) == 1
    inside = text.split(rf.START)[1].split(rf.END)[0]
    assert "Measured by `python tools/readme_figures.py`" in inside


def test_pytest_summaries_are_read_from_the_output():
    out = ("....\n======= 1838 passed, 20 skipped in 192.31s (0:03:12) =======\n"
           "197 passed in 80.02s\nnot a summary: 3 passed\n")
    assert rf.SUMMARY.findall(out) == ["1838 passed, 20 skipped", "197 passed"]


def test_write_replaces_only_the_block(tmp_path):
    readme = tmp_path / "README.md"
    readme.write_text(f"before\n{rf.START}\nold figures\n{rf.END}\nafter\n", encoding="utf-8")
    result = dict(command="make test", wall=125.0, cpu=200.5, returncode=0,
                  summaries=["10 passed"], output="")
    rf.write(rf.block([result]), readme)
    text = readme.read_text(encoding="utf-8")
    assert text.startswith("before\n") and text.endswith("\nafter\n")
    assert "old figures" not in text and "| `make test` | 2 min 05.0 s | 3 min 20.5 s | 10 passed |" in text
    readme.write_text("no markers\n", encoding="utf-8")
    with pytest.raises(SystemExit, match="must hold"):
        rf.write("x", readme)


def test_a_failed_command_is_reported_as_failed():
    result = dict(command="make test", wall=1.0, cpu=1.0, returncode=2, summaries=["1 failed"],
                  output="")
    assert "failed (exit 2) 1 failed" in rf.block([result])
