"""Registry of the numbered equations of the seed and of the functions that implement them.

Every function in wecode that implements a numbered equation of *Wind Energy Explained*
(2nd ed.) declares it with :func:`implements`::

    @implements("3.145", "Maximum power coefficient with drag and finite blade number",
                r"C_{P,\\max} = \\frac{16}{27}\\lambda \\left[...\\right]")
    def wilson_max_power_coefficient(tsr, blades, lift_to_drag=np.inf): ...

Decorators may be stacked to register one function for several equations.  A number may
be registered once only (:class:`RegistryError` otherwise), and only numbers of the seed
(3.110-3.178, 4.1-4.32, 4.33a, 4.33b, 4.34-4.76) are accepted.

The decorator wraps the function so that the test suite can check that a test marked
``@pytest.mark.equation("3.145")`` really calls the function registered for 3.145.  The
call record is off unless a test switches it on with :func:`track_calls`.
"""
from __future__ import annotations

import contextlib
import dataclasses
import functools
import inspect
import re
from typing import Callable, Iterator

__all__ = ["Equation", "RegistryError", "implements", "equation", "equation_info",
           "catalogue", "track_calls"]

# (first, last, section number, section title) -- from the headings of the seed.
_SECTIONS = [
    ("3.110", "3.116", "3.10.1.2", "Define the blade shape"),
    ("3.117", "3.136", "3.10.1.3", "Calculate rotor performance and modify blade design"),
    ("3.137", "3.144", "3.11", "Simplified HAWT rotor performance calculation procedure"),
    ("3.145", "3.145", "3.12", "Effect of drag and blade number on optimum performance"),
    ("3.146", "3.174", "3.14.2.1", "Single stream tube analysis"),
    ("3.175", "3.178", "3.14.2.2", "Multiple stream tube momentum theory"),
    ("4.1", "4.3", "4.3.1.2", "Bending of cantilevered beams"),
    ("4.4", "4.9", "4.3.1.3", "Rigid body planar rotation"),
    ("4.10", "4.11", "4.3.1.4", "Gears and gear ratios"),
    ("4.12", "4.14", "4.3.1.5", "Gyroscopic motion"),
    ("4.15", "4.28", "4.3.2.1", "Single degree of freedom systems"),
    ("4.29", "4.38", "4.3.2.2", "Vibration of cantilevered beams"),
    ("4.39", "4.39", "4.4.1.1", "Thrust"),
    ("4.40", "4.47", "4.4.1.2", "Bending moments and stresses"),
    ("4.48", "4.61", "4.4.2.4", "Development of flapping blade model"),
    ("4.62", "4.75", "4.4.2.5", "Derivation of flapping equation of motion (free)"),
    ("4.76", "4.76", "4.4.2.6", "Equations of motion (forced)"),
]


def _numbers() -> list[str]:
    nums = [f"3.{i}" for i in range(110, 179)]
    nums += [f"4.{i}" for i in range(1, 33)] + ["4.33a", "4.33b"]
    nums += [f"4.{i}" for i in range(34, 77)]
    return nums


def _key(number: str) -> tuple[int, int, str]:
    m = re.fullmatch(r"(\d+)\.(\d+)([ab]?)", number)
    if m is None:
        raise ValueError(f"equation number must look like '3.145' or '4.33a', got {number!r}")
    return int(m.group(1)), int(m.group(2)), m.group(3)


def _section_of(number: str) -> tuple[str, str]:
    k = _key(number)[:2]
    for first, last, sec, title in _SECTIONS:
        if _key(first)[:2] <= k <= _key(last)[:2]:
            return sec, title
    raise KeyError(number)


CATALOGUE: tuple[str, ...] = tuple(_numbers())


class RegistryError(RuntimeError):
    """An equation number registered twice, or a number that is not in the seed."""


@dataclasses.dataclass(frozen=True)
class Equation:
    """One numbered equation of the seed and, if implemented, its function."""

    number: str
    section: str
    section_title: str
    title: str = ""
    latex: str = ""
    function: Callable | None = None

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
_CALLS: set[str] | None = None  # None: calls are not recorded


def implements(number: str, title: str, latex: str) -> Callable[[Callable], Callable]:
    """Register the decorated function as the implementation of equation ``number``.

    Parameters
    ----------
    number : str
        Equation number as printed in the book, e.g. ``"3.145"`` or ``"4.33a"``.
    title : str
        Short description of what the equation gives.
    latex : str
        The equation as implemented (the corrected form where the print is wrong), in LaTeX.
    """
    if number not in CATALOGUE:
        raise RegistryError(
            f"equation {number!r} is not a numbered equation of the seed "
            f"(3.110-3.178, 4.1-4.32, 4.33a, 4.33b, 4.34-4.76)")

    def decorate(func: Callable) -> Callable:
        if number in _IMPLEMENTED:
            raise RegistryError(
                f"equation {number} is already registered to "
                f"{_IMPLEMENTED[number].qualname}; cannot register it again for "
                f"{getattr(func, '__qualname__', func)!r}")
        if hasattr(func, "__wecode_equations__"):
            wrapper = func
        else:
            @functools.wraps(func)
            def wrapper(*args, **kwargs):
                if _CALLS is not None:
                    _CALLS.update(wrapper.__wecode_equations__)
                return func(*args, **kwargs)
            wrapper.__wecode_equations__ = []
            # Jupyter shows ``wecode.equation("3.145")`` as the equation(s) the function implements.
            wrapper._repr_latex_ = lambda: "\n".join(
                _IMPLEMENTED[n]._repr_latex_() or "" for n in wrapper.__wecode_equations__)
        wrapper.__wecode_equations__.append(number)
        section, section_title = _section_of(number)
        _IMPLEMENTED[number] = Equation(number, section, section_title, title, latex, wrapper)
        return wrapper

    return decorate


def _import_all() -> None:
    # Importing the package imports every topic module, which registers its equations.
    import wecode  # noqa: F401


def equation_info(number: str) -> Equation:
    """The :class:`Equation` record for ``number`` (implemented or not).

    Raises
    ------
    KeyError
        If ``number`` is not a numbered equation of the seed.
    """
    _import_all()
    number = str(number).strip().strip("()")
    if number in _IMPLEMENTED:
        return _IMPLEMENTED[number]
    if number not in CATALOGUE:
        raise KeyError(
            f"no equation {number!r} in the seed: wecode covers 3.110-3.178, 4.1-4.32, "
            f"4.33a, 4.33b and 4.34-4.76")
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
        If the number is not in the seed, or is in the seed but not implemented yet.
    """
    info = equation_info(number)
    if info.function is None:
        raise KeyError(f"equation {info.number} (Section {info.section}) is not implemented yet")
    return info.function


def catalogue() -> list[Equation]:
    """Every numbered equation of the seed, in order, implemented or not."""
    return [equation_info(n) for n in CATALOGUE]


@contextlib.contextmanager
def track_calls() -> Iterator[set[str]]:
    """Record the numbers of the registered equations called inside the ``with`` block."""
    global _CALLS
    previous, _CALLS = _CALLS, set()
    try:
        yield _CALLS
    finally:
        calls, _CALLS = _CALLS, previous
        if previous is not None:
            previous.update(calls)
