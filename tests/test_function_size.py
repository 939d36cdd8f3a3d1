"""Issue 12: the HAWT solvers read as small functions; none in wecode/hawt/ is over 80 lines."""
import ast
import pathlib

import wecode

HAWT = pathlib.Path(wecode.__file__).parent / "hawt"
LIMIT = 80


def _long_functions(path):
    tree = ast.parse(path.read_text(encoding="utf-8"))
    for node in ast.walk(tree):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            length = node.end_lineno - node.lineno + 1
            if length > LIMIT:
                yield f"{path.name}:{node.lineno} {node.name} ({length} lines)"


def test_no_hawt_function_over_80_lines():
    long = [f for p in sorted(HAWT.glob("*.py")) for f in _long_functions(p)]
    assert long == []


def test_the_check_can_fail(tmp_path):
    body = "\n".join(f"    x{i} = {i}" for i in range(LIMIT + 1))
    path = tmp_path / "long.py"
    path.write_text(f"def too_long():\n{body}\n", encoding="utf-8")
    assert list(_long_functions(path))
