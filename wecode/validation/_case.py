"""The record of a validation case and the registry that lists the cases in order."""
from __future__ import annotations

import dataclasses
import functools
from typing import Callable

__all__ = ["ValidationCase", "validation_case", "case_functions", "run_case", "run_all", "KINDS",
           "SOURCE_TYPES"]

#: What a row proves.  An **independent reference** is a number that wecode did not produce:
#: measured data, another code, a published table, or an analytic result derived elsewhere.
#: A **self-consistency** row compares the model with another method or a re-derivation of the
#: same equations inside wecode (it catches a slip in one of the two, not a wrong model).  A
#: **numerical check** confirms a limit, an identity or a quadrature that the formula satisfies
#: by construction: it catches a mistyped constant, never a wrong model.
KINDS = ("independent reference", "self-consistency", "numerical check")

#: The sources an independent reference can have.
SOURCE_TYPES = ("measured data", "another code", "published table", "analytic result")


@dataclasses.dataclass(frozen=True)
class ValidationCase:
    """One validation: what was compared with what, how well it agreed, what the test asserts.

    ``value`` is the measured disagreement (a maximum error, an RMS, a spread...) in the unit
    of ``tolerance``; the case passes when ``value <= tolerance``.  ``agreement`` and
    ``tolerance_text`` are the same two numbers written for a reader (formatted from
    ``value`` and ``tolerance`` by the case, never typed in).
    """

    key: str                #: short identifier, e.g. ``"bem-ingram-2011-a"``
    model: str              #: the model or function validated
    equations: tuple        #: equation numbers of the textbook it implements, e.g. ("3.131",)
    reference: str          #: what it is compared with, and its source
    kind: str               #: what the row proves: one of :data:`KINDS`
    quantity: str           #: the quantity compared
    value: float            #: the measured disagreement
    tolerance: float        #: the largest disagreement the test accepts
    agreement: str          #: ``value`` for a reader, e.g. ``"max |Δa| = 4.6 × 10⁻⁵"``
    tolerance_text: str     #: ``tolerance`` for a reader, e.g. ``"|Δa| ≤ 10⁻⁴"``
    conditions: str         #: operating point, discretisation, options
    section: str            #: textbook section of the chapter page that discusses it, e.g. "3.10"
    _: dataclasses.KW_ONLY
    source_type: str        #: for an independent reference, one of :data:`SOURCE_TYPES`; else the method
    tolerance_reason: str   #: why the tolerance is what it is

    def __post_init__(self):
        if self.kind not in KINDS:
            raise ValueError(f"kind must be one of {KINDS}, got {self.kind!r}")
        if self.kind == "independent reference" and self.source_type not in SOURCE_TYPES:
            raise ValueError(f"an independent reference has a source_type in {SOURCE_TYPES}, "
                             f"got {self.source_type!r}")
        if not self.tolerance_reason.strip():
            raise ValueError(f"case {self.key!r} has no tolerance_reason")

    @property
    def passed(self) -> bool:
        """True when the measured disagreement is within the asserted tolerance."""
        return bool(self.value <= self.tolerance)

    @property
    def label(self) -> str:
        """The label of the book page that discusses the case, e.g. ``sec-3-10``."""
        return "sec-" + self.section.replace(".", "-")

    def as_dict(self) -> dict:
        d = dataclasses.asdict(self)
        d["passed"] = self.passed
        d["label"] = self.label
        return d


_REGISTRY: dict[str, Callable[[], ValidationCase]] = {}


def validation_case(key: str):
    """Register a function returning a :class:`ValidationCase` under ``key`` (in order)."""
    def deco(func):
        if key in _REGISTRY:
            raise ValueError(f"validation case {key!r} is registered twice")

        @functools.wraps(func)
        def wrapper():
            case = func()
            if case.key != key:
                raise AssertionError(f"case function for {key!r} returned {case.key!r}")
            return case

        wrapper.key = key
        _REGISTRY[key] = wrapper
        return wrapper
    return deco


def case_functions() -> dict[str, Callable[[], ValidationCase]]:
    """Every registered case function by key, in the order of the validation page."""
    # the case modules registered themselves when wecode.validation imported them
    order = ("hawt", "vawt", "beams", "dynamics", "derivations")
    return dict(sorted(_REGISTRY.items(),
                       key=lambda kv: order.index(kv[1].__module__.rsplit(".", 1)[-1])))


@functools.lru_cache(maxsize=None)
def run_case(key: str) -> ValidationCase:
    """The case ``key``, computed once per process (the book page and the table share it)."""
    funcs = case_functions()
    if key not in funcs:
        raise ValueError(f"unknown validation case {key!r}; choose from {sorted(funcs)}")
    return funcs[key]()


def run_all() -> list[ValidationCase]:
    """Every validation case, computed (once per process), in page order."""
    return [run_case(k) for k in case_functions()]
