"""Imports in ``wecode/`` run one way (issue 20): no import cycle, counting imports inside
functions.

The graph is built from the source with :mod:`ast`: every ``import`` and ``from ... import``
statement of every module of ``wecode/``, at module level or inside a function or class,
relative or absolute.  ``from pkg import name`` is an edge to ``pkg.name`` when that is a
module, else to ``pkg``; importing ``a.b.c`` also runs ``a`` and ``a.b``, so those are edges too
(a package's ``__init__`` runs before its submodules).  Those implied edges to a package that
contains the importing module are left out (it is always imported before its own submodules),
but an import that names that package itself (``import wecode``, ``from wecode import
equation``, ``from .. import hawt`` resolved to the package) counts.
"""
from __future__ import annotations

import ast
import pathlib


ROOT = pathlib.Path(__file__).resolve().parent.parent
PACKAGE = ROOT / "wecode"

def module_names() -> dict[str, pathlib.Path]:
    """Dotted name -> path of every module of wecode/."""
    out = {}
    for path in sorted(PACKAGE.rglob("*.py")):
        rel = path.relative_to(ROOT).with_suffix("")
        parts = list(rel.parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        out[".".join(parts)] = path
    return out


def _resolve(module: str, is_package: bool, level: int, name: str | None) -> str:
    if level == 0:
        return name or ""
    base = module.split(".") if is_package else module.split(".")[:-1]
    base = base[:len(base) - (level - 1)]
    return ".".join(base + ([name] if name else []))


def imports_of(module: str, path: pathlib.Path, modules) -> set[str]:
    """The wecode modules that ``module`` imports, anywhere in its source."""
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    is_package = path.name == "__init__.py"
    targets: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = _resolve(module, is_package, node.level, node.module)
            names = []
            for alias in node.names:
                sub = f"{base}.{alias.name}" if base else alias.name
                names.append(sub if sub in modules else base)
        else:
            continue
        for name in names:
            if name in modules:
                targets.add(name)
            parts = name.split(".")
            for i in range(1, len(parts)):
                prefix = ".".join(parts[:i])
                # the implied import of a package that contains this module
                if prefix in modules and not module.startswith(prefix + "."):
                    targets.add(prefix)
    targets.discard(module)
    return targets


def import_graph() -> dict[str, set[str]]:
    modules = module_names()
    return {m: imports_of(m, p, modules) for m, p in modules.items()}


def cycles(graph: dict[str, set[str]]) -> list[frozenset]:
    """The strongly connected components of more than one module (Tarjan)."""
    index, low, stack, on_stack, out = {}, {}, [], set(), []
    counter = [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on_stack.add(v)
        for w in graph.get(v, ()):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = set()
            while True:
                w = stack.pop()
                on_stack.discard(w)
                comp.add(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(frozenset(comp))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def test_the_graph_sees_function_level_and_relative_imports(tmp_path):
    graph = import_graph()
    assert "wecode._registry" in graph["wecode"]          # from ._registry import ...
    assert len(graph) > 60
    # a cycle made only by an import inside a function is found
    fake = {"a": {"b"}, "b": {"a"}, "c": {"a"}}
    assert cycles(fake) == [frozenset({"a", "b"})]
    src = tmp_path / "m.py"
    src.write_text("def f():\n    from .. import airfoils\n    import wecode.constants\n")
    found = imports_of("wecode.hawt.m", src, module_names())
    assert found == {"wecode.airfoils", "wecode.constants"}
    src.write_text("class C:\n    def f(self):\n        import wecode\n        from ..vawt import sandia\n")
    found = imports_of("wecode.hawt.m", src, module_names())
    assert found == {"wecode", "wecode.vawt", "wecode.vawt.sandia"}


def test_no_import_cycle():
    found = cycles(import_graph())
    assert not found, f"import cycles in wecode/: {[sorted(c) for c in found]}"
