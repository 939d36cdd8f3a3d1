"""Registry of the numbered equations of the textbook and of the functions that implement them.

Every function in wecode that implements a numbered equation of *Wind Energy Explained*
(2nd ed.) declares it with :func:`implements`::

    @implements("3.145", "Maximum power coefficient with drag and finite blade number",
                r"C_{P,\\max} = \\frac{16}{27}\\lambda \\left[...\\right]")
    def wilson_max_power_coefficient(tsr, blades, lift_to_drag=np.inf): ...

Decorators may be stacked to register one function for several equations.  A number may
be registered once only (:class:`RegistryError` otherwise), and only numbers of the textbook
(3.110-3.178, 4.1-4.32, 4.33a, 4.33b, 4.34-4.76) are accepted.

The registry is metadata only: :func:`implements` returns the function unchanged (it adds the
attribute ``__wecode_equations__``, the numbers the function implements) and records, for every
number, the public function and its **kernel**: the unchecked, broadcasting numpy function that
computes the equation and that the solvers compose (``kernel=`` of :func:`implements`; the public
function is its own kernel where it has no separate one).  ``wecode.equation_info("3.131").kernel``
is the code that runs inside the solvers.

Nothing is tracked at run time.  The test suite finds out which registered equations a test
executes by watching the code objects of the registered functions and kernels
(``tests/conftest.py``, with :func:`code_objects`).
"""
from __future__ import annotations

import dataclasses
import inspect
import re
from typing import Callable

__all__ = ["Equation", "RegistryError", "implements", "equation", "equation_info",
           "catalogue", "code_objects", "equation_sort_key"]

def _sections() -> tuple:
    # (first, last, section number, section title), from the headings of the textbook; each topic
    # declares its own (``SECTIONS`` in wecode/<topic>/__init__.py)
    from ._topics import sections
    return sections()


def _numbers() -> list[str]:
    nums = [f"3.{i}" for i in range(110, 179)]
    nums += [f"4.{i}" for i in range(1, 33)] + ["4.33a", "4.33b"]
    nums += [f"4.{i}" for i in range(34, 77)]
    return nums


def equation_sort_key(number: str) -> tuple[int, int, str]:
    """Sort key of an equation number: ``"4.33a"`` → ``(4, 33, "a")``; ValueError if malformed."""
    m = re.fullmatch(r"(\d+)\.(\d+)([ab]?)", number)
    if m is None:
        raise ValueError(f"equation number must look like '3.145' or '4.33a', got {number!r}")
    return int(m.group(1)), int(m.group(2)), m.group(3)


def _section_of(number: str) -> tuple[str, str]:
    k = equation_sort_key(number)[:2]
    for first, last, sec, title in _sections():
        if equation_sort_key(first)[:2] <= k <= equation_sort_key(last)[:2]:
            return sec, title
    raise KeyError(number)


CATALOGUE: tuple[str, ...] = tuple(_numbers())


class RegistryError(RuntimeError):
    """An equation number registered twice, or a number that is not in the textbook."""


@dataclasses.dataclass(frozen=True)
class Equation:
    """One numbered equation of the textbook and, if implemented, its function."""

    number: str
    section: str
    section_title: str
    title: str = ""
    latex: str = ""
    function: Callable | None = None
    #: The unchecked numpy function that computes the equation, which the solvers call (the
    #: public function itself where it has no separate kernel).
    kernel: Callable | None = None

    @property
    def implemented(self) -> bool:
        return self.function is not None

    @property
    def qualname(self) -> str:
        """Dotted public name of the implementing function (empty if not implemented)."""
        if self.function is None:
            return ""
        f = inspect.unwrap(self.function)
        return f"{f.__module__}.{f.__qualname__}"

    def _repr_latex_(self) -> str | None:
        """The equation as display math numbered like the book, for Jupyter (None if not implemented)."""
        if not self.latex:
            return None
        return f"$$ {self.latex} \\tag{{{self.number}}} $$"


_IMPLEMENTED: dict[str, Equation] = {}


def implements(number: str, title: str, latex: str, *,
               kernel: Callable | None = None) -> Callable[[Callable], Callable]:
    """Register the decorated function as the implementation of equation ``number``.

    Parameters
    ----------
    number : str
        Equation number as printed in the book, e.g. ``"3.145"`` or ``"4.33a"``.
    title : str
        Short description of what the equation gives.
    latex : str
        The equation as implemented (the corrected form where the print is wrong), in LaTeX.
    kernel : callable, optional
        The numpy kernel that computes the equation without input checks (the decorated
        function calls it); by default the decorated function is its own kernel.

    The decorated function is returned unchanged, with the attribute ``__wecode_equations__``
    (the numbers it implements) and, if given, ``kernel``.
    """
    if number not in CATALOGUE:
        raise RegistryError(
            f"equation {number!r} is not a numbered equation of the textbook's Sections "
            f"3.10-3.14 or Chapter 4 "
            f"(3.110-3.178, 4.1-4.32, 4.33a, 4.33b, 4.34-4.76)")

    def decorate(func: Callable) -> Callable:
        if number in _IMPLEMENTED:
            raise RegistryError(
                f"equation {number} is already registered to "
                f"{_IMPLEMENTED[number].qualname}; cannot register it again for "
                f"{getattr(func, '__qualname__', func)!r}")
        if not hasattr(func, "__wecode_equations__"):
            func.__wecode_equations__ = []
        func.__wecode_equations__.append(number)
        if kernel is not None:
            func.kernel = kernel
        # the section is looked up when the record is first asked for (the topics declare
        # their sections, and they may still be importing now)
        _IMPLEMENTED[number] = Equation(number, "", "", title, latex, func,
                                        kernel if kernel is not None else func)
        return func

    return decorate


def _import_all() -> None:
    # Importing the package imports every topic module, which registers its equations.
    import wecode  # noqa: F401


def equation_info(number: str) -> Equation:
    """The :class:`Equation` record for ``number`` (implemented or not).

    Raises
    ------
    KeyError
        If ``number`` is not a numbered equation of the textbook (Sections 3.10-3.14, Chapter 4).
    """
    _import_all()
    number = str(number).strip().strip("()")
    if number in _IMPLEMENTED:
        eq = _IMPLEMENTED[number]
        if not eq.section:
            sec, title = _section_of(number)
            eq = _IMPLEMENTED[number] = dataclasses.replace(eq, section=sec, section_title=title)
        return eq
    if number not in CATALOGUE:
        raise KeyError(
            f"no equation {number!r} in Sections 3.10-3.14 or Chapter 4 of the textbook: "
            f"wecode covers 3.110-3.178, 4.1-4.32, 4.33a, 4.33b and 4.34-4.76")
    sec, title = _section_of(number)
    return Equation(number, sec, title)


def equation(number: str) -> Callable:
    """Return the function that implements equation ``number`` of the book.

    >>> import wecode
    >>> wecode.equation("3.145").__name__
    'wilson_max_power_coefficient'

    Raises
    ------
    KeyError
        If the number is not in the textbook, or is in it but not implemented yet.
    """
    info = equation_info(number)
    if info.function is None:
        raise KeyError(f"equation {info.number} (Section {info.section}) is not implemented yet")
    return info.function


def catalogue() -> list[Equation]:
    """Every numbered equation of the textbook, in order, implemented or not."""
    return [equation_info(n) for n in CATALOGUE]


def _code_of(func) -> object | None:
    func = inspect.unwrap(func)
    func = getattr(func, "__func__", func)          # a staticmethod or classmethod
    return getattr(func, "__code__", None)


def code_objects() -> dict[object, tuple[str, ...]]:
    """The code objects of every registered function and kernel, with the numbers each computes.

    For tests: a profiler that sees one of these code objects run knows that the registered
    equations it maps to were executed (``tests/conftest.py``).
    """
    _import_all()
    codes: dict[object, set[str]] = {}
    for number, eq in _IMPLEMENTED.items():
        for f in (eq.function, eq.kernel):
            code = _code_of(f) if f is not None else None
            if code is not None:
                codes.setdefault(code, set()).add(number)
    return {code: tuple(sorted(numbers)) for code, numbers in codes.items()}
