"""Timing ratios are out of the default run (issue 20): every test that asserts a speed ratio
is marked ``benchmark``, which ``addopts`` deselects; ``make benchmarks`` runs them.

Found from the source: a test function that reads a ``"ratio"`` (or ``"..._ratio"``) entry, or
times code itself (``perf_counter``, ``timeit``), is a timing test.  Tests owned by another
branch are listed with its name; allowed, not required.
"""
from __future__ import annotations

import ast
import pathlib
import tomllib

ROOT = pathlib.Path(__file__).resolve().parent.parent

#: (file, test) -> the branch that marks or moves it
KNOWN = {
    ("test_hawt_benchmark_bem.py", "test_vectorised_matches_scalar_loop_and_is_faster"): "bem",
    ("test_hawt_benchmark_ccblade.py", "test_same_induction_as_ccblade_and_faster"): "bem",
    ("test_vawt_benchmark.py", "test_vectorised_solvers_beat_the_scalar_loop"): "vawt",
}


def _is_timing(func: ast.FunctionDef) -> bool:
    for node in ast.walk(func):
        if isinstance(node, ast.Subscript) and isinstance(node.slice, ast.Constant):
            key = node.slice.value
            if isinstance(key, str) and (key == "ratio" or key.endswith("_ratio")) \
                    and key != "required_ratio":
                return True
        if isinstance(node, ast.Subscript) and isinstance(node.slice, ast.JoinedStr):
            last = node.slice.values[-1]
            if isinstance(last, ast.Constant) and str(last.value).endswith("_ratio"):
                return True
        if isinstance(node, (ast.Name, ast.Attribute)):
            name = node.id if isinstance(node, ast.Name) else node.attr
            if name in ("perf_counter", "timeit", "process_time"):
                return True
    return False


def _marks(func: ast.FunctionDef) -> set[str]:
    out = set()
    for dec in func.decorator_list:
        target = dec.func if isinstance(dec, ast.Call) else dec
        if isinstance(target, ast.Attribute) and isinstance(target.value, ast.Attribute) \
                and target.value.attr == "mark":
            out.add(target.attr)
    return out


def timing_tests():
    """(file, test, marked) for every timing test of tests/."""
    for path in sorted((ROOT / "tests").glob("test_*.py")):
        tree = ast.parse(path.read_text("utf-8"))
        module_marked = any(isinstance(n, ast.Assign) and any(
            getattr(t, "id", "") == "pytestmark" for t in n.targets)
            and "benchmark" in ast.unparse(n.value) for n in tree.body)
        for node in tree.body:
            if isinstance(node, ast.FunctionDef) and node.name.startswith("test_") \
                    and _is_timing(node):
                yield path.name, node.name, module_marked or "benchmark" in _marks(node)


def test_benchmark_marker_is_deselected_by_default():
    opts = tomllib.loads((ROOT / "pyproject.toml").read_text("utf-8"))["tool"]["pytest"][
        "ini_options"]
    assert opts["addopts"] == ["-m", "not benchmark"]
    assert any(m.startswith("benchmark:") for m in opts["markers"])
    makefile = (ROOT / "Makefile").read_text("utf-8")
    assert "-m benchmark tests" in makefile             # make benchmarks runs them
    for line in makefile.splitlines():                  # a later -m replaces addopts'
        options = line.partition("pytest")[2]
        if " -m " in options and "-m benchmark" not in options:
            assert "not benchmark" in options, line


def test_every_timing_test_is_marked():
    found = list(timing_tests())
    assert len(found) >= 3, found                     # the scan sees them
    unmarked = [(f, t) for f, t, marked in found if not marked and (f, t) not in KNOWN]
    assert not unmarked, unmarked


def test_the_scan_tells_timing_from_same_answer():
    timing = ast.parse("def test_a(b):\n    r = b.run()\n    assert r['ratio'] > 2\n").body[0]
    answer = ast.parse("def test_b(b):\n    r = b.run()\n    assert r['max_difference'] < 1\n"
                       "    assert r['required_ratio'] == 2\n").body[0]
    assert _is_timing(timing) and not _is_timing(answer)
    marked = ast.parse("@pytest.mark.benchmark\ndef test_c():\n    pass\n").body[0]
    assert _marks(marked) == {"benchmark"}
