"""The machinery of the self-checks: exercises, their parts, slips and the check itself.

An :class:`Exercise` has named :class:`Part` s (a number, a vector of numbers, or a choice of
words), parameters (the book's numbers, or seeded variants for a problem set) and a ``solve``
function that computes every part with wecode.  ``compare`` grades an answer part by part:
right or wrong, and for a wrong number the direction and, where the value matches a known slip
(an exercise's own, or a generic one: degrees for radians, Hz for rad/s, a per cent for a
fraction, kN for N, matched by ratio and only for a part of that unit), what the slip probably
was.  It never prints the reference value.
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
    accepts it and says so, unless the lecturer refuses printed errata
    (:func:`printed_errata_policy`); then ``refused`` is the hint (the erratum's explanation).
    """

    hint: str
    value: Callable[[dict, dict], dict]
    accept: bool = False
    refused: str = ""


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

    @property
    def number(self) -> str:
        """The printed number: ``ex-4-3-2-2-1`` is Exercise 4.3.2.2-1, ``extra-3-10-a`` 3.10-A."""
        fields = self.label.split("-")[1:]
        return ".".join(fields[:-1]) + "-" + fields[-1].upper()

    def text(self, params: dict | None = None) -> str:
        """The statement (Markdown with ``$math$``) with the numbers of ``params`` (the book's).

        The one text of the exercise: the chapter page, the notebook and the problem sets show
        it.  A placeholder ``{name}`` takes the parameter ``name`` (``%g``; a tuple as "7, 6,
        5"), ``{name/1000}`` divides it first, ``{name:tex}`` writes a large or small number
        as ``1.5\\times10^{7}`` (inside ``$...$``), ``{name:and}`` a tuple as "7, 6 and 5".
        Other braces are left alone: TeX groups (``\\omega_{NR}``, ``\\frac{a}{b}``) and names
        that are not parameters.
        """
        params = self.book if params is None else params
        return _PLACEHOLDER.sub(lambda m: _fill(m, params), self.statement)


#: ``{name}``, ``{name/scale}``, ``{name:style}``; not a TeX group (``_{NR}``, ``\frac{a}{b}``).
_PLACEHOLDER = re.compile(r"(?<![\w\\_^}])\{([A-Za-z_]\w*)(?:/([0-9.e+-]+))?(?::(tex|and))?\}")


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


_POLICIES = ("accept", "refuse")
_POLICY = {"printed_errata": None}


def printed_errata_policy(policy: str | None = None) -> str:
    """What a check does with an answer that follows a printed misprint (e.g. (4.59)).

    ``policy`` "accept" (the default: right, with a note naming the erratum) or "refuse"
    (wrong, with the erratum's explanation) is returned as given; None returns the course's
    setting: :func:`set_printed_errata`, else the environment variable
    ``WECODE_PRINTED_ERRATA``, else "accept".
    """
    import os
    if policy is None:
        policy = _POLICY["printed_errata"] or os.environ.get("WECODE_PRINTED_ERRATA", "accept")
        where = "WECODE_PRINTED_ERRATA" if _POLICY["printed_errata"] is None else "the setting"
    else:
        where = "printed_errata"
    if policy not in _POLICIES:
        raise ValueError(f"{where} must be 'accept' or 'refuse', got {policy!r}")
    return policy


def set_printed_errata(policy: str | None) -> None:
    """The lecturer's switch: "accept" or "refuse" answers that follow a printed misprint
    (None: back to ``WECODE_PRINTED_ERRATA``, else "accept")."""
    if policy is not None and policy not in _POLICIES:
        raise ValueError(f"policy must be 'accept', 'refuse' or None, got {policy!r}")
    _POLICY["printed_errata"] = policy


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
# Generic slips: (factor on the right value, hint), most specific first: a value is matched by
# its ratio to the right one, within a relative tolerance (``_RATIO_RTOL``), so that a per cent
# given as a fraction (0.01) is never taken for radians given as degrees (pi/180 = 0.01745).
# Tried after the exercise's own slips and a swapped part.
_SI = ("N", "Pa", "J", "kg")
_GENERIC = (
    # (factor, hint, units of the parts it applies to: substrings of the part's [unit]; ()
    # for every part)
    (0.01, "this looks like a fraction: a per cent is expected (x 100)", ("%",)),
    (100.0, "this looks like a per cent: a fraction is expected", ("-",)),
    (math.pi / 180.0, "this is the value in radians: degrees are expected", ("deg",)),
    (180.0 / math.pi, "this is the value in degrees: radians are expected", ("rad",)),
    (1.0 / (2.0 * math.pi), "this looks like Hz: rad/s are expected (omega = 2 pi f)",
     ("rad/s",)),
    (2.0 * math.pi, "this looks like rad/s: Hz are expected (f = omega / 2 pi)", ("Hz",)),
    (60.0 / (2.0 * math.pi), "this looks like rpm: rad/s are expected (rpm x 2 pi / 60)",
     ("rad/s",)),
    (2.0 * math.pi / 60.0, "this looks like rad/s: rpm are expected", ("rpm",)),
    (1e-3, "this looks like kilo-units (kN, kN m): give SI units (N, N m)", _SI),
    (1e-6, "this looks like mega-units (MN m, MPa): give SI units (N m, Pa)", _SI),
    (-1.0, "the sign is wrong", ()),
    (2.0, "a factor of 2 too large: check a 1/2 (or 2) in the formula", ()),
    (0.5, "a factor of 2 too small: check a 1/2 (or 2) in the formula", ()),
)


def _unit(part: Part) -> str | None:
    """The unit in the part's text, "[N m]" -> "N m" (None: the text names none)."""
    m = re.search(r"\[([^\]]*)\]\s*$", part.text)
    return m.group(1).strip() if m else None


def _applies(part: Part, units) -> bool:
    unit = _unit(part)
    return not units or unit is None or any(u == unit if u == "-" else u in unit
                                            for u in units)


#: The relative tolerance of a ratio match: the part's own relative tolerance at the right
#: value, at least 0.5 % (three printed digits) and at most 10 % (the closest two factors,
#: 0.01 and pi/180, or 1/(2 pi) and 2 pi/60, differ by 50 % or more).
_RATIO_RTOL = (0.005, 0.10)
#: "Close" (a little too high, keep more digits) within this many tolerances of the right value.
_CLOSE = 3.0


def _tolerance(part: Part, ref):
    return part.atol + part.rtol * np.abs(ref)


def _ratio_match(part: Part, got, ref, factor) -> bool:
    """``got`` is ``factor`` times ``ref``, entry by entry, within a relative tolerance."""
    got, ref = np.atleast_1d(got), np.atleast_1d(ref)
    nonzero = ref != 0
    if not np.any(nonzero):
        return False
    rel = np.clip(_tolerance(part, ref[nonzero]) / np.abs(ref[nonzero]), *_RATIO_RTOL)
    ratio_ok = np.abs(got[nonzero] / (factor * ref[nonzero]) - 1) <= rel
    zero_ok = np.abs(got[~nonzero]) <= _tolerance(part, 0.0)
    return bool(np.all(ratio_ok) and np.all(zero_ok))


def _direction(part: Part, got, ref, explained=()) -> str:
    """Which values are too high or too low; "close" only within ``_CLOSE`` tolerances, and
    never when a known slip's value (``explained``) is nearer than the right one."""
    got, ref = np.atleast_1d(got), np.atleast_1d(ref)
    tol = np.atleast_1d(_tolerance(part, ref))
    bad = ~(np.abs(got - ref) <= tol)
    near = np.abs(got - ref) <= _CLOSE * tol
    for alt in explained:
        alt = np.atleast_1d(alt).reshape(ref.shape)
        near &= ~(np.abs(got - alt) < np.abs(got - ref))
    words = []
    for i in np.flatnonzero(bad):
        where = f"value {i + 1}" if got.size > 1 else "it"
        words.append(f"{where} is {'a little ' if near[i] else ''}"
                     f"{'too high' if got[i] > ref[i] else 'too low'}")
    text = "; ".join(words)
    if np.all(near[bad]):
        text += " (close: keep more digits, or check the grid or the rounding)"
    return text


def _slip_values(ex: Exercise, part: Part, ref, params, right):
    """(slip, value of this part) for every slip of the exercise that gives this part."""
    out = []
    for slip in ex.slips:
        try:
            alt = slip.value(params, right)
        except (ValueError, ArithmeticError):
            continue
        if part.name in alt:
            try:
                value = np.broadcast_to(np.asarray(alt[part.name], float), np.shape(ref))
            except ValueError:
                continue
            out.append((slip, value))
    return out


def _grade_number(ex: Exercise, part: Part, got, ref, params, right,
                  printed_errata="accept") -> tuple[bool, str]:
    """(accepted, message) for one number or vector part."""
    ref = np.asarray(ref, float)
    if got.shape != ref.shape and got.size != ref.size:
        return False, f"{ref.size} values are expected, got {got.size}"
    got = got.reshape(ref.shape)
    if part.close(got, ref):
        return True, "right"
    slips = _slip_values(ex, part, ref, params, right)
    for slip, alt in slips:
        if part.close(got, alt):
            if slip.accept and printed_errata == "refuse":
                return False, slip.refused or slip.hint
            return slip.accept, slip.hint
    for other in ex.parts:
        if other is not part and other.kind != "choice" and other.name in right:
            oref = np.asarray(right[other.name], float)
            if oref.shape == ref.shape and part.close(got, oref) and not part.close(oref, ref):
                return False, f"this looks like the value of '{other.name}': swapped parts?"
    for factor, hint, units in _GENERIC:
        if _applies(part, units) and _ratio_match(part, got, ref, factor):
            return False, hint
    if ref.size > 1 and part.close(got[::-1], ref) and not part.close(ref[::-1], ref):
        return False, "the values are in the reverse order"
    return False, _direction(part, got, ref, [alt for _, alt in slips])


def _blank(answer) -> bool:
    """None, or the template with nothing filled in."""
    return answer is None or (isinstance(answer, dict) and bool(answer)
                              and all(v is None for v in answer.values()))


def compare(ex: Exercise, answer, params: dict, right: dict,
            printed_errata: str | None = None) -> Result:
    """Grade ``answer`` against the parts ``right`` computed for ``params``.

    ``printed_errata`` is the lecturer's switch for a printed misprint (a slip with
    ``accept``): "accept" (with a note) or "refuse" (with the erratum's explanation); None
    takes :func:`printed_errata_policy`.
    """
    policy = printed_errata_policy(printed_errata)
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
                ok, msg = _grade_number(ex, part, value, right[part.name], params, right,
                                        policy)
                if ok and msg != "right":
                    notes.append(msg)
                    msg = "accepted (see the note)"
                elif not ok and any(msg == slip.refused for slip in ex.slips):
                    notes.append(msg)
                    msg = "the printed misprint, refused in this course (see the note)"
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
