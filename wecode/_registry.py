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
(``tests/conftest.py``, with :func:`wecode._catalogue.code_objects`).

This module is a leaf of the import graph: every topic imports it to register its equations.
The look-ups that need every topic loaded (:func:`wecode.equation`,
:func:`wecode.equation_info`, :func:`wecode.catalogue`) live above the topics, in
:mod:`wecode._catalogue`.
"""
from __future__ import annotations

import dataclasses
import inspect
import re
from typing import Callable

__all__ = ["Equation", "RegistryError", "implements", "CATALOGUE", "equation_sort_key",
           "registered"]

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


CATALOGUE: tuple[str, ...] = tuple(_numbers())


class RegistryError(ValueError):
    """An equation (or figure) number registered twice, or a number that is not in the textbook.

    A mistake in the package's own declarations, so a :class:`ValueError` (bad input to
    :func:`implements`), not a :class:`RuntimeError`: only :class:`wecode.NoSolutionError` and
    its subclasses are run-time failures (the error policy, README).
    """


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


def registered() -> dict[str, Equation]:
    """The equations registered so far, by number (those of the topics imported until now)."""
    return _IMPLEMENTED
