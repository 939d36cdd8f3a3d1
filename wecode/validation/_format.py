"""Numbers written for a reader: 4.6 × 10⁻⁵, 0.61 %."""
from __future__ import annotations

import math

_SUP = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")


def sci(x: float, digits: int | None = 2) -> str:
    """``x`` with ``digits`` significant digits, as ``4.6 × 10⁻⁵`` below 10⁻³ (or above 10⁴).

    ``digits=None``: as few digits as write ``x`` exactly (for tolerances: 1.5e-3 -> 0.0015).
    """
    x = float(x)
    if digits is None:
        digits = next((d for d in range(1, 6) if float(f"{x:.{d - 1}e}") == x), 6)
    if x == 0.0:
        return "0"
    if not math.isfinite(x):
        return str(x)
    exp = math.floor(math.log10(abs(x)))
    if -3 <= exp <= 4:
        return f"{x:.{max(digits - 1 - exp, 0)}f}"
    mant = x / 10.0**exp
    if round(abs(mant), digits - 1) >= 10:
        mant, exp = mant / 10.0, exp + 1
    m = f"{mant:.{digits - 1}f}"
    if m in ("1", "1.0", "-1", "-1.0") and digits <= 2:
        return ("−" if x < 0 else "") + "10" + str(exp).translate(_SUP)
    return f"{m} × 10" + str(exp).translate(_SUP)


def pct(x: float, digits: int = 2) -> str:
    """A fraction written as a percentage with ``digits`` significant digits: 0.0061 -> 0.61 %."""
    return sci(100.0 * float(x), digits) + " %"
