"""Test conventions of wecode.

A test that checks a numbered equation says so with ``@pytest.mark.equation("3.145")`` (several
numbers allowed).  The mark puts the test on the book's Equation index as a check of that
equation, and the fixture below fails the test

* if it never calls the function registered for that number, so a mark cannot claim a check
  that does not happen, and
* if all it asserts is that bad input raises or warns (inside ``pytest.raises`` /
  ``pytest.warns``): that is no check of the equation's values.  Such a test is marked
  ``@pytest.mark.bad_input("3.145")`` instead; the Equation index lists it apart and does not
  count it.

``tests/test_registry.py`` requires at least one ``equation``-marked test (an independent
check) for every registered equation.
"""
from __future__ import annotations

import ast
import contextlib
import functools
import inspect
import sys
import textwrap
import threading

import pytest

from wecode._catalogue import code_objects, equation_info


@contextlib.contextmanager
def executed_equations(stop_when=None):
    """Record the numbers of the registered equations executed inside the ``with`` block.

    A profiler (``sys.setprofile``, this thread and threads started inside the block) notes every
    call whose code object is a registered function or its registered kernel
    (:func:`wecode._catalogue.code_objects`).  Nothing in the package tracks calls itself.  With
    ``stop_when`` (a set of numbers) the profiler switches itself off once all of them were
    seen, so that a marked test pays for it only until its equations have run.
    """
    codes = code_objects()
    seen: set[str] = set()
    wanted = set(stop_when) if stop_when else None

    def profile(frame, event, arg):
        if event == "call":
            numbers = codes.get(frame.f_code)
            if numbers:
                seen.update(numbers)
                if wanted is not None and wanted <= seen:
                    sys.setprofile(None)
                    threading.setprofile(None)

    previous, previous_thread = sys.getprofile(), threading.getprofile() if hasattr(
        threading, "getprofile") else None
    threading.setprofile(profile)
    sys.setprofile(profile)
    try:
        yield seen
    finally:
        sys.setprofile(previous)
        threading.setprofile(previous_thread)


def pytest_configure(config):
    config.addinivalue_line(
        "markers", "bad_input(number): the test checks only that bad input to the named "
        "equation's function raises or warns (not counted as a check of the equation)")


def _is_raises_block(node: ast.With) -> bool:
    for item in node.items:
        e = item.context_expr
        if (isinstance(e, ast.Call) and isinstance(e.func, ast.Attribute)
                and e.func.attr in ("raises", "warns")):
            return True
    return False


def body_has_independent_check(statements) -> bool:
    """True when a test body asserts something outside ``pytest.raises``/``pytest.warns``:
    an ``assert``, an ``assert_*`` call (``np.testing``) or ``pytest.fail``."""
    for st in statements:
        if isinstance(st, ast.With) and _is_raises_block(st):
            continue
        for n in ast.walk(st):
            if isinstance(n, ast.Assert):
                return True
            if isinstance(n, ast.Call):
                f = n.func
                name = f.attr if isinstance(f, ast.Attribute) else getattr(f, "id", "")
                if name.startswith("assert_") or name == "fail":
                    return True
    return False


@functools.lru_cache(maxsize=None)
def _checks_values(func) -> bool:
    try:
        source = textwrap.dedent(inspect.getsource(func))
    except (OSError, TypeError):
        return True
    tree = ast.parse(source)
    fn = next((n for n in tree.body if isinstance(n, (ast.FunctionDef, ast.AsyncFunctionDef))),
              None)
    return True if fn is None else body_has_independent_check(fn.body)


@pytest.fixture(autouse=True)
def _equation_mark_is_exercised(request):
    bad_input = [n for m in request.node.iter_markers("bad_input") for n in m.args]
    for n in bad_input:
        if not equation_info(n).implemented:
            pytest.fail(f"test is marked bad_input for equation {n}, which has no registered "
                        "function")
    numbers = [n for m in request.node.iter_markers("equation") for n in m.args]
    if not numbers:
        yield
        return
    for n in numbers:
        if not equation_info(n).implemented:
            pytest.fail(f"test is marked for equation {n}, which has no registered function")
    if not _checks_values(request.function):
        pytest.fail(f"test is marked for equation(s) {', '.join(numbers)} but only asserts that "
                    "bad input raises or warns: mark it @pytest.mark.bad_input(...) instead "
                    "(a check of an equation must test its values)")
    with executed_equations(stop_when=numbers) as called:
        yield
    missing = sorted(set(numbers) - called)
    if missing:
        pytest.fail(f"test is marked for equation(s) {', '.join(missing)} but never executes "
                    "the registered function or its kernel")
