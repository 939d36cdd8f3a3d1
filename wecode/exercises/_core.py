"""The machinery of the self-checks: exercises, their parts, slips and the check itself.

An :class:`Exercise` has named :class:`Part` s (a number, a vector of numbers, or a choice of
words), parameters (the book's numbers, or seeded variants for a problem set) and a ``solve``
function that computes every part with wecode.  ``compare`` grades an answer part by part:
right or wrong, and for a wrong number the direction and, where the value matches a known slip
(an exercise's own, or a generic one: degrees for radians, Hz for rad/s, a per cent for a
fraction, kN for N), what the slip probably was.  It never prints the reference value.
"""
from __future__ import annotations

import functools

import dataclasses
import math
import re
import zlib
from typing import Any, Callable

import numpy as np

LEVELS = ("apply", "analyse", "design")


@dataclasses.dataclass(frozen=True)
class Part:
    """One checked part of an answer.

    ``kind`` is "number", "vector" (several numbers, in the order the exercise lists them) or
    "choice" (one of the words in ``choices``; ``synonyms`` maps more words to a choice).
    A number is right when ``|x - ref| <= atol + rtol |ref|``.
    """

    name: str
    text: str
    kind: str = "number"
    rtol: float = 0.01
    atol: float = 0.0
    choices: tuple = ()
    synonyms: dict = dataclasses.field(default_factory=dict)

    def close(self, value, ref) -> bool:
        return bool(np.all(np.abs(np.asarray(value, float) - ref)
                           <= self.atol + self.rtol * np.abs(ref)))


@dataclasses.dataclass(frozen=True)
class Slip:
    """A known slip: ``value(params, answer)`` gives the parts (a dict) it would produce.

    ``accept`` marks a form that is right from the printed textbook (an erratum): the check
    accepts it and says so.
    """

    hint: str
    value: Callable[[dict, dict], dict]
    accept: bool = False


@dataclasses.dataclass(frozen=True)
class Exercise:
    """An exercise of the book (or a design problem), checkable by ``compare``."""

    label: str
    section: str
    level: str
    title: str
    statement: str                    #: Markdown with ``{name}`` placeholders (see :meth:`text`)
    parts: tuple
    book: dict                        #: the book's parameters
    solve: Callable[[dict], dict]     #: parameters -> the value of every part
    vary: Callable | None = None      #: numpy Generator -> parameters (None: same every seed)
    params_from: str | None = None    #: share the seeded parameters of this label
    slips: tuple = ()
    rubric: str = ""
    erratum: str = ""
    design: Callable | None = None    #: (params, answer) -> list of failed constraints

    @property
    def free_text(self) -> bool:
        return not self.parts and self.design is None

    def text(self, params: dict | None = None) -> str:
        """The statement (Markdown with ``$math$``) with the numbers of ``params`` (the book's).

        The one text of the exercise: the chapter page, the notebook and the problem sets show
        it.  A placeholder ``{name}`` takes the parameter ``name`` (``%g``; a tuple as "7, 6,
        5"), ``{name/1000}`` divides it first, ``{name:tex}`` writes a large or small number
        as ``1.5\\times10^{7}`` (inside ``$...$``), ``{name:and}`` a tuple as "7, 6 and 5".
        Other braces (LaTeX's) are left alone.
        """
        params = self.book if params is None else params
        return _PLACEHOLDER.sub(lambda m: _fill(m, params), self.statement)


_PLACEHOLDER = re.compile(r"\{([A-Za-z_]\w*)(?:/([0-9.e+-]+))?(?::(tex|and))?\}")


def _fill(m: re.Match, params: dict) -> str:
    name, scale, style = m.groups()
    if name not in params:
        return m.group(0)
    value = params[name]
    values = value if isinstance(value, (tuple, list)) else (value,)
    words = []
    for v in values:
        v = v / float(scale) if scale else v
        if style == "tex" and v != 0 and not 1e-2 <= abs(v) < 1e5:
            mantissa, exponent = f"{v:.4e}".split("e")
            words.append(rf"{float(mantissa):g}\times10^{{{int(exponent)}}}")
        else:
            words.append(f"{v:g}" if isinstance(v, (float, int, np.floating, np.integer))
                         and not isinstance(v, bool) else str(v))
    if style == "and" and len(words) > 1:
        return ", ".join(words[:-1]) + " and " + words[-1]
    return ", ".join(words)


@dataclasses.dataclass(frozen=True)
class Result:
    """What :func:`wecode.exercises.check` returns: ``ok`` and a ``message`` to read."""

    label: str
    ok: bool
    message: str
    parts: dict = dataclasses.field(default_factory=dict)   #: part name -> right?

    def __bool__(self) -> bool:
        return self.ok

    def __str__(self) -> str:
        return self.message

    __repr__ = __str__


def seed_rng(label: str, seed: int) -> np.random.Generator:
    """The generator of one exercise's seeded parameters (stable across runs and machines)."""
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ValueError(f"seed must be a non-negative integer or None, got {seed!r}")
    return np.random.default_rng([int(seed), zlib.crc32(label.encode())])


# ------------------------------------------------------------------------------ parsing
def _as_parts(ex: Exercise, answer) -> tuple[dict, list[str]]:
    """The answer as {part: value}; and the problems with its form."""
    names = [p.name for p in ex.parts]
    if isinstance(answer, dict):
        unknown = [k for k in answer if k not in names]
        if unknown:
            return dict(answer), [f"unknown part(s) {', '.join(map(str, unknown))}; the parts "
                                  f"are {', '.join(names)}"]
        return dict(answer), []
    if len(names) == 1:
        return {names[0]: answer}, []
    if isinstance(answer, (list, tuple)) and len(answer) == len(names):
        return dict(zip(names, answer)), []
    return {}, [f"give the answer as a dict with the parts {', '.join(names)}"]


def _number(value, part: Part):
    """The answer's value as a float array of the right size, or an error string."""
    if isinstance(value, str):
        return "a number is expected, not text"
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        return "a number is expected"
    if part.kind == "number" and arr.size != 1:
        return "one number is expected"
    if not np.all(np.isfinite(arr)):
        return "the value is not a finite number"
    return arr.reshape(()) if part.kind == "number" else arr


def _read_choice(value, part: Part):
    word = str(value).strip().lower()
    word = part.synonyms.get(word, word)
    return word if word in part.choices else None


# ------------------------------------------------------------------------------ hints
# Generic slips: (factor applied to the right value, hint).  Tried after the exercise's own.
_GENERIC = (
    (180.0 / math.pi, "this is the value in degrees: radians are expected"),
    (math.pi / 180.0, "this is the value in radians: degrees are expected"),
    (1.0 / (2.0 * math.pi), "this looks like Hz: rad/s are expected (omega = 2 pi f)"),
    (2.0 * math.pi, "this looks like rad/s: Hz are expected (f = omega / 2 pi)"),
    (100.0, "this looks like a per cent: a fraction is expected"),
    (0.01, "this looks like a fraction: a per cent is expected"),
    (1e-3, "this looks like kilo-units (kN, kN m): give SI units (N, N m)"),
    (1e-6, "this looks like mega-units (MN m, MPa): give SI units (N m, Pa)"),
    (-1.0, "the sign is wrong"),
    (2.0, "a factor of 2 too large: check a 1/2 (or 2) in the formula"),
    (0.5, "a factor of 2 too small: check a 1/2 (or 2) in the formula"),
    (60.0 / (2.0 * math.pi), "this looks like rpm: rad/s are expected (rpm x 2 pi / 60)"),
    (2.0 * math.pi / 60.0, "this looks like rad/s: rpm are expected"),
)


def _direction(part: Part, got, ref) -> str:
    got, ref = np.atleast_1d(got), np.atleast_1d(ref)
    bad = ~(np.abs(got - ref) <= part.atol + part.rtol * np.abs(ref))
    words = []
    for i in np.flatnonzero(bad):
        scale = part.atol + part.rtol * abs(ref[i])
        near = abs(got[i] - ref[i]) <= 5 * scale
        where = f"value {i + 1}" if got.size > 1 else "it"
        words.append(f"{where} is {'a little ' if near else ''}"
                     f"{'too high' if got[i] > ref[i] else 'too low'}")
    text = "; ".join(words)
    if all(abs(g - r) <= 5 * (part.atol + part.rtol * abs(r))
           for g, r in zip(got[bad], ref[bad])):
        text += " (close: keep more digits, or check the grid or the rounding)"
    return text


def _grade_number(ex: Exercise, part: Part, got, ref, params, right) -> tuple[bool, str]:
    """(accepted, message) for one number or vector part."""
    ref = np.asarray(ref, float)
    if got.shape != ref.shape and got.size != ref.size:
        return False, f"{ref.size} values are expected, got {got.size}"
    got = got.reshape(ref.shape)
    if part.close(got, ref):
        return True, "right"
    for slip in ex.slips:
        try:
            alt = slip.value(params, right)
        except (ValueError, ArithmeticError):
            continue
        if part.name in alt and part.close(got, np.asarray(alt[part.name], float)):
            return slip.accept, slip.hint
    for other in ex.parts:
        if other is not part and other.kind != "choice" and other.name in right:
            oref = np.asarray(right[other.name], float)
            if oref.shape == ref.shape and part.close(got, oref) and not part.close(oref, ref):
                return False, f"this looks like the value of '{other.name}': swapped parts?"
    for factor, hint in _GENERIC:
        if np.any(ref != 0) and part.close(got, ref * factor):
            return False, hint
    if ref.size > 1 and part.close(got[::-1], ref) and not part.close(ref[::-1], ref):
        return False, "the values are in the reverse order"
    return False, _direction(part, got, ref)


def _blank(answer) -> bool:
    """None, or the template with nothing filled in."""
    return answer is None or (isinstance(answer, dict) and bool(answer)
                              and all(v is None for v in answer.values()))


def compare(ex: Exercise, answer, params: dict, right: dict) -> Result:
    """Grade ``answer`` against the parts ``right`` computed for ``params``."""
    if _blank(answer):
        answer = None
    if ex.design is not None:
        return _grade_design(ex, answer, params)
    if answer is None:
        return Result(ex.label, False, f"{ex.label}: no answer yet. Set {_template(ex)}")
    got, problems = _as_parts(ex, answer)
    if problems:
        return Result(ex.label, False, f"{ex.label}: {problems[0]}")
    lines, flags, notes = [], {}, []
    for part in ex.parts:
        if part.name not in got or got[part.name] is None:
            flags[part.name] = False
            lines.append(f"{part.name}: missing ({part.text})")
            continue
        if part.kind == "choice":
            word = _read_choice(got[part.name], part)
            if word is None:
                ok, msg = False, f"answer one of: {', '.join(part.choices)}"
            else:
                ok = word == right[part.name]
                msg = "right" if ok else "not this one: look again at the numbers you computed"
        else:
            value = _number(got[part.name], part)
            if isinstance(value, str):
                ok, msg = False, value
            else:
                ok, msg = _grade_number(ex, part, value, right[part.name], params, right)
                if ok and msg != "right":
                    notes.append(msg)
                    msg = "accepted (see the note)"
        flags[part.name] = ok
        lines.append(f"{part.name}: {msg}")
    n_ok = sum(flags.values())
    if n_ok == len(ex.parts):
        head = f"{ex.label}: right, all {len(ex.parts)} parts." if len(ex.parts) > 1 else \
            f"{ex.label}: right."
    else:
        head = f"{ex.label}: not yet: {n_ok} of {len(ex.parts)} parts right."
    body = "\n".join("  - " + line for line in lines if not line.endswith(": right")
                     or n_ok < len(ex.parts))
    tail = "".join(f"\n  Note: {n}" for n in dict.fromkeys(notes))
    if ex.rubric and n_ok == len(ex.parts):
        tail += f"\n  Now explain it in words: see wecode.exercises.rubric(\"{ex.label}\")."
    return Result(ex.label, n_ok == len(ex.parts),
                  head + ("\n" + body if body else "") + tail, flags)


def _grade_design(ex: Exercise, answer, params) -> Result:
    if _blank(answer):
        return Result(ex.label, False, f"{ex.label}: no answer yet (a design). Set {_template(ex)}")
    got, problems = _as_parts(ex, answer)
    if not problems:
        missing = [p.name for p in ex.parts if got.get(p.name) is None]
        if missing:
            problems = [f"missing {', '.join(missing)}"]
    if problems:
        return Result(ex.label, False, f"{ex.label}: {problems[0]}")
    try:
        failed, report = ex.design(params, got)
    except ValueError as exc:
        return Result(ex.label, False, f"{ex.label}: wecode cannot evaluate this design: {exc}")
    if failed:
        return Result(ex.label, False, f"{ex.label}: the design misses "
                      f"{len(failed)} constraint{'s' if len(failed) > 1 else ''}:\n"
                      + "\n".join("  - " + f for f in failed), {"design": False})
    return Result(ex.label, True, f"{ex.label}: right: the design meets every constraint "
                  f"({report}).", {"design": True})


def _template(ex: Exercise) -> str:
    inner = ", ".join(f"{p.name}=..." for p in ex.parts)
    return f"a dict: dict({inner})" if len(ex.parts) > 1 else f"a value ({ex.parts[0].text})"


def template(ex: Exercise) -> str:
    """The Python line a student fills in: ``dict(part=None, ...)`` with the units as comments."""
    if len(ex.parts) == 1 and ex.design is None:
        return "None  # " + ex.parts[0].text
    lines = ["dict("]
    for p in ex.parts:
        hint = f"one of {', '.join(repr(c) for c in p.choices)}" if p.kind == "choice" else p.text
        lines.append(f"    {p.name}=None,  # {hint}")
    lines.append(")")
    return "\n".join(lines)


def as_plain(value: Any):
    """numpy scalars and arrays as Python floats and lists (for notebooks and JSON)."""
    if isinstance(value, dict):
        return {k: as_plain(v) for k, v in value.items()}
    if isinstance(value, (tuple, list)):
        return [as_plain(v) for v in value]
    if isinstance(value, np.ndarray):
        return [as_plain(v) for v in value.tolist()] if value.ndim else float(value)
    if isinstance(value, (np.floating, np.integer)):
        return float(value)
    return value


# ------------------------------------------------ helpers shared by the chapters
def _choice(name, text, *choices, **synonyms):
    return Part(name, text, "choice", choices=choices, synonyms=synonyms)


@functools.lru_cache(maxsize=None)
def _s809():
    from .. import hawt
    return hawt.s809_airfoil()


@functools.lru_cache(maxsize=64)
def _design(tsr, blades, span=None):
    from .. import hawt
    kw = dict(linearize=True, span=span) if span else {}
    return hawt.design_rotor(tsr, blades, 5.0, _s809(), n_elements=20, hub_radius=0.5, **kw)


def _design_cp(tsr, blades, tip_loss=True):
    d = _design(tsr, blades)
    return float(d.rotor.solve(tsr, d.pitch_deg, tip_loss=tip_loss).cp_3_134)
