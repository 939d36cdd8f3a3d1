"""One error policy (issue 20), read from the source of ``wecode/``.

* no plain ``RuntimeError`` is raised: a call without an answer raises a
  :class:`wecode.NoSolutionError` subclass, bad input a ``ValueError``;
* each exception class has one base, and the only ``RuntimeError`` subclasses are
  ``NoSolutionError`` and its subclasses;
* a parameter ``errors=`` (a sweep that can partly fail) has one default, ``"flag"``.

Exceptions owned by another branch are listed with its name; they are allowed, not required,
so that main does not fail when that branch removes them.
"""
from __future__ import annotations

import ast
import inspect
import pathlib


import wecode

PACKAGE = pathlib.Path(wecode.__file__).parent

#: (file relative to wecode/, what) -> the branch that removes it
KNOWN: dict = {}


def _sources():
    for path in sorted(PACKAGE.rglob("*.py")):
        yield path.relative_to(PACKAGE).as_posix(), ast.parse(path.read_text("utf-8"))


def _plain_runtime_errors(tree):
    for node in ast.walk(tree):
        if isinstance(node, ast.Raise) and node.exc is not None:
            exc = node.exc.func if isinstance(node.exc, ast.Call) else node.exc
            if isinstance(exc, ast.Name) and exc.id == "RuntimeError":
                yield node.lineno


def test_no_plain_runtime_error():
    found = [f"{rel}:{line}" for rel, tree in _sources() for line in _plain_runtime_errors(tree)
             if (rel, "raise RuntimeError") not in KNOWN]
    assert not found, found


def test_the_scan_sees_a_plain_runtime_error():
    tree = ast.parse("def f():\n    raise RuntimeError('x')\n\nraise RuntimeError\n")
    assert sorted(_plain_runtime_errors(tree)) == [2, 4]
    assert not list(_plain_runtime_errors(ast.parse("raise wecode.NoSolutionError('x')")))


def _exception_classes(tree):
    for node in ast.walk(tree):
        if isinstance(node, ast.ClassDef) and node.name.endswith("Error"):
            yield node


def test_each_exception_has_one_base():
    bad = [f"{rel}: {node.name}({', '.join(ast.unparse(b) for b in node.bases)})"
           for rel, tree in _sources() for node in _exception_classes(tree)
           if len(node.bases) != 1 and (rel, node.name) not in KNOWN]
    assert not bad, bad


def test_runtime_errors_are_no_solution_errors():
    import importlib
    import pkgutil

    classes = set()
    for info in pkgutil.walk_packages([str(PACKAGE)], "wecode."):
        if info.name.endswith("__main__"):
            continue
        mod = importlib.import_module(info.name)
        classes |= {obj for _, obj in inspect.getmembers(mod, inspect.isclass)
                    if issubclass(obj, BaseException) and obj.__module__.startswith("wecode")}
    assert len(classes) >= 4
    for cls in classes:
        if issubclass(cls, RuntimeError):
            assert issubclass(cls, wecode.NoSolutionError), cls
    assert issubclass(wecode.RegistryError, ValueError)


def _errors_defaults(tree):
    for node in ast.walk(tree):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            args = node.args
            positional = args.posonlyargs + args.args
            pairs = list(zip(positional[len(positional) - len(args.defaults):], args.defaults))
            pairs += [(a, d) for a, d in zip(args.kwonlyargs, args.kw_defaults) if d is not None]
            for arg, default in pairs:
                if arg.arg == "errors":
                    yield node.name, ast.literal_eval(default)


def test_errors_has_one_default():
    found = {(rel, name): default for rel, tree in _sources()
             for name, default in _errors_defaults(tree)}
    assert found, "no sweep with errors= found: the scan is broken"
    bad = {k: v for k, v in found.items() if v != "flag" and k not in KNOWN}
    assert not bad, bad


def test_the_scan_reads_errors_defaults():
    tree = ast.parse("def f(x, errors='raise'):\n    pass\ndef g(*, errors='flag'):\n    pass\n")
    assert list(_errors_defaults(tree)) == [("f", "raise"), ("g", "flag")]
