"""Input checks shared by all modules: clear ``ValueError`` messages that name the parameter.

Each checker converts its input to a float ``numpy.ndarray`` and raises ``ValueError`` naming
the parameter and the allowed range when a value is non-numeric, NaN or out of range.
"""
from __future__ import annotations

import math

import numpy as np

__all__ = ["as_float_array", "check_range", "check_positive", "check_nonnegative",
           "check_positive_because", "check_same_length", "check_samples", "broadcast",
           "scalar_or_array", "check_count", "check_whole_numbers", "check_flag",
           "check_not_empty"]


def as_float_array(name: str, value, *, allow_inf: bool = False) -> np.ndarray:
    """``value`` as a float array; ``ValueError`` naming ``name`` if not numeric, NaN or inf."""
    if isinstance(value, (float, int)) and not isinstance(value, bool):
        # A plain number (the common case, e.g. an ODE right-hand side called per step):
        # the same checks without numpy's ufuncs (a six-argument call: 173 -> 26 µs).
        number = float(value)
        if number != number:
            raise ValueError(f"{name} must not be NaN")
        if not allow_inf and math.isinf(number):
            raise ValueError(f"{name} must be finite")
        return np.asarray(number)
    if isinstance(value, (bool, np.bool_, str, bytes)):
        # True is not 1 and "3" is not 3: a flag or a string where a number is expected
        raise ValueError(f"{name} must be numeric, got {type(value).__name__} {value!r}")
    try:
        raw = np.asarray(value)
        if raw.dtype.kind in "bUS":        # booleans, strings
            raise TypeError
        arr = np.asarray(raw, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be numeric, got {value!r}") from None
    if np.isnan(arr).any():
        raise ValueError(f"{name} must not be NaN")
    if not allow_inf and np.isinf(arr).any():
        raise ValueError(f"{name} must be finite")
    return arr


def check_range(name: str, value, low: float = -np.inf, high: float = np.inf, *,
                low_inclusive: bool = True, high_inclusive: bool = True,
                allow_inf: bool = False) -> np.ndarray:
    """Check that every element of ``value`` lies in the interval [low, high] (or open ends)."""
    if isinstance(value, (bool, np.bool_, str, bytes)):
        lb = "[" if low_inclusive else "("
        hb = "]" if high_inclusive else ")"
        raise ValueError(f"{name} must be a number in {lb}{low:g}, {high:g}{hb}, got "
                         f"{type(value).__name__} {value!r}")
    arr = as_float_array(name, value, allow_inf=allow_inf)
    if arr.ndim == 0:
        v = float(arr)
        if (v >= low if low_inclusive else v > low) and (v <= high if high_inclusive else v < high):
            return arr
    lo_ok = arr >= low if low_inclusive else arr > low
    hi_ok = arr <= high if high_inclusive else arr < high
    if not (np.all(lo_ok) and np.all(hi_ok)):
        lb = "[" if low_inclusive else "("
        hb = "]" if high_inclusive else ")"
        bad = arr[~(lo_ok & hi_ok)].ravel()[0]
        raise ValueError(f"{name} must be in {lb}{low:g}, {high:g}{hb}, got {bad:g}")
    return arr


def check_positive(name: str, value, *, allow_inf: bool = False) -> np.ndarray:
    """Check ``value > 0`` everywhere (and not NaN); return it as a float array."""
    return check_range(name, value, 0.0, np.inf, low_inclusive=False, allow_inf=allow_inf)


def check_nonnegative(name: str, value, *, allow_inf: bool = False) -> np.ndarray:
    """Check ``value >= 0`` everywhere (and not NaN); return it as a float array."""
    return check_range(name, value, 0.0, np.inf, allow_inf=allow_inf)


def check_positive_because(name: str, value, why: str, unit: str = "rad/s") -> np.ndarray:
    """Check ``value > 0`` where a zero or negative value has no meaning; say ``why``.

    The message reads ``"<name> must be > 0 (<unit>): <why>, got <bad value>"``.
    """
    arr = as_float_array(name, value)
    if np.any(arr <= 0):
        raise ValueError(f"{name} must be > 0 ({unit}): {why}, got {arr[arr <= 0].ravel()[0]:g}")
    return arr


def check_same_length(**arrays) -> int:
    """Check that the named 1-D arrays have the same length; return it."""
    lengths = {k: np.size(v) for k, v in arrays.items()}
    if len(set(lengths.values())) > 1:
        desc = ", ".join(f"{k} has {n}" for k, n in lengths.items())
        raise ValueError(f"arrays must have the same length: {desc}")
    return next(iter(lengths.values()))


def check_samples(x_name: str, x, y_name: str, y, *, nonnegative_y: bool = False):
    """Check a tabulated function: stations ``x`` ≥ 0, strictly increasing along the last axis,
    and values ``y`` with the same length (≥ 2) along it; return both as float arrays."""
    x = check_nonnegative(x_name, x)
    y = check_nonnegative(y_name, y) if nonnegative_y else as_float_array(y_name, y)
    if x.shape[-1:] != y.shape[-1:] or x.shape[-1] < 2:
        raise ValueError(f"{x_name} and {y_name} must have the same length (≥ 2) along the "
                         f"last axis, got {x.shape} and {y.shape}")
    if np.any(np.diff(x, axis=-1) <= 0):
        raise ValueError(f"{x_name} must be strictly increasing")
    return x, y


def broadcast(**arrays) -> list[np.ndarray]:
    """Broadcast the named arrays together; ``ValueError`` naming them if the shapes clash."""
    if all(np.ndim(a) == 0 for a in arrays.values()):
        return [np.asarray(a) for a in arrays.values()]
    try:
        return list(np.broadcast_arrays(*arrays.values()))
    except ValueError:
        desc = ", ".join(f"{k} has shape {np.shape(v)}" for k, v in arrays.items())
        raise ValueError(f"{', '.join(arrays)} cannot be broadcast together: {desc}") from None


def scalar_or_array(arr):
    """A result as a float array, or as a Python float when it is 0-d."""
    arr = np.asarray(arr, dtype=float)
    return arr if arr.ndim else float(arr)


def check_count(name: str, value, minimum: int = 1, maximum: int | None = None) -> int:
    """A count (blades, elements, stations, modes): a whole number in [minimum, maximum].

    An ``int``, a numpy integer or a float with a whole value (``3.0``) is accepted;
    ``True``/``False``, strings, fractions and arrays are refused with a ``ValueError`` that
    names ``name`` and the allowed range (``True`` is not one blade).
    """
    rng = f">= {minimum}" if maximum is None else f"in [{minimum}, {maximum}]"
    msg = f"{name} must be a whole number {rng}, got {value!r}"
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, float, np.integer,
                                                                      np.floating)):
        raise ValueError(msg)
    if not math.isfinite(value) or value != int(value):
        raise ValueError(msg)
    n = int(value)
    if n < minimum or (maximum is not None and n > maximum):
        raise ValueError(msg)
    return n


def check_whole_numbers(name: str, value, minimum: float = 1.0) -> np.ndarray:
    """Whole numbers ≥ ``minimum`` (a count that may be swept, e.g. blades B), as a float array.

    Booleans and strings are refused (:func:`as_float_array`), and so is any fraction.
    """
    if isinstance(value, (bool, np.bool_, str, bytes)):
        raise ValueError(f"{name} must be a whole number >= {minimum:g}, got "
                         f"{type(value).__name__} {value!r}")
    arr = check_range(name, value, minimum)
    if np.any(arr != np.round(arr)):
        bad = arr[arr != np.round(arr)].ravel()[0]
        raise ValueError(f"{name} must be a whole number >= {minimum:g}, got {bad:g}")
    return arr


def check_flag(name: str, value) -> bool:
    """A switch: ``True`` or ``False`` (a numpy bool too); ``ValueError`` naming ``name`` otherwise.

    A string is refused: ``"no"`` and ``"False"`` are truthy in Python, so ``tip_loss="no"``
    would switch tip loss on; ``0``, ``1`` and ``None`` are refused too.
    """
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    raise ValueError(f"{name} must be True or False, got {type(value).__name__} {value!r}")


def check_not_empty(name: str, arr):
    """``arr`` if it has at least one value; ``ValueError`` naming ``name`` for an empty array."""
    if np.size(arr) == 0:
        raise ValueError(f"{name} must have at least one value, got an empty array "
                         f"(shape {np.shape(arr)})")
    return arr
