"""One name and one argument order per quantity (issue 20), checked against the code names of
the book's Nomenclature page (``book/reference/nomenclature.md``).

* every code name on the page is a parameter, field or name somewhere in the package;
* no parameter uses a known synonym of a quantity on the page (``rho`` for ``air_density``,
  ``rpm`` for ``rotor_speed_rpm``, ...);
* inside a topic, two quantities of the page that are both positional parameters of several
  functions come in one order;
* a public function takes at most ``MAX_POSITIONAL`` positional parameters: the rest are
  keyword-only.

``tests/test_vocabulary.py`` checks the rest of the vocabulary (one meaning per name, air
density, the angle rule).  What hawt and vawt still break is listed with the branch that owns it:
allowed, not required.
"""
from __future__ import annotations

import dataclasses
import importlib
import inspect
import itertools
import pathlib
import re

from wecode._topics import TOPICS

ROOT = pathlib.Path(__file__).resolve().parent.parent
PAGE = ROOT / "book" / "reference" / "nomenclature.md"
MAX_POSITIONAL = 6

#: synonym -> the name on the Nomenclature page (or the one name the package uses)
SYNONYMS = {
    "rho": "air_density", "density": "air_density", "U": "wind_speed", "R": "radius",
    "B": "blades", "n_blades": "blades", "lam": "tsr", "tip_speed_ratio": "tsr",
    "omega_rotor": "rotor_speed", "rpm": "rotor_speed_rpm", "tip_pitch_deg": "pitch_deg",
    "pitch": "pitch_deg", "twist": "twist_deg", "diameter": "radius",
    "cl_alpha": "cl_alpha_per_deg", "cl_alpha_rad": "cl_alpha_per_rad",
    "cl_alpha_deg": "cl_alpha_per_deg", "stall_deg": "alpha_stall_deg",
    "bending_stiffness": "EI", "mu": "mass_per_length", "I_b": "flap_inertia",
    "k_beta": "spring_constant",
}

#: (where, name) -> branch; ``where`` is "topic.function"
KNOWN_SYNONYMS = {
    ("hawt.simplified_q2", "cl_alpha_rad"): "bem",
    ("hawt.simplified_q3", "cl_alpha_rad"): "bem",
    ("vawt.SandiaDarrieus.__init__", "rpm"): "vawt",
    ("vawt.SymmetricLinearAirfoil.__init__", "stall_deg"): "vawt",
}
#: topics whose argument order and positional count the bem and vawt branches settle
OWNED = {"hawt": "bem", "vawt": "vawt"}


def page_names() -> set[str]:
    """The code names of the page's tables (the "Parameter name" column)."""
    names = set()
    for line in PAGE.read_text("utf-8").splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if line.startswith("|") and len(cells) >= 4 and not set(cells[1]) <= set("-: "):
            names |= set(re.findall(r"`([A-Za-z_]\w*)`", cells[1]))
    return names - {"Parameter"}


def _is_record(cls) -> bool:
    return dataclasses.is_dataclass(cls) or issubclass(cls, tuple)


def public_functions():
    """(topic, qualified name, function) of every public function and method of the topics."""
    seen = set()
    for topic in TOPICS + ("airfoils",):
        pkg = importlib.import_module(f"wecode.{topic}")
        for name in pkg.__all__:
            obj = getattr(pkg, name)
            if inspect.isfunction(obj) and id(obj) not in seen:
                seen.add(id(obj))
                yield topic, f"{topic}.{name}", obj
            elif inspect.isclass(obj) and obj.__module__.startswith("wecode") \
                    and not issubclass(obj, BaseException):
                for attr, value in vars(obj).items():
                    if not inspect.isfunction(value) or id(value) in seen:
                        continue
                    if attr == "__init__" and _is_record(obj):
                        continue                  # a result's fields, not arguments
                    if attr == "__init__" or not attr.startswith("_"):
                        seen.add(id(value))
                        yield topic, f"{topic}.{name}.{attr}", value


def _parameters(func):
    params = list(inspect.signature(inspect.unwrap(func)).parameters.values())
    return [p for p in params if p.name not in ("self", "cls")
            and p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD)]


def _positional(func):
    return [p.name for p in _parameters(func)
            if p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD)]


def test_the_page_is_read():
    names = page_names()
    assert {"air_density", "wind_speed", "rotor_speed", "tsr", "EI", "hinge_offset",
            "spring_constant", "flap_inertia"} <= names
    assert len(names) > 40


def test_every_name_on_the_page_is_used():
    used = set()
    for _, _, func in public_functions():
        used |= {p.name for p in _parameters(func)}
    for topic in TOPICS + ("airfoils",):
        pkg = importlib.import_module(f"wecode.{topic}")
        used |= set(pkg.__all__)
        for name in pkg.__all__:
            obj = getattr(pkg, name)
            if inspect.isclass(obj) and dataclasses.is_dataclass(obj):
                used |= {f.name for f in dataclasses.fields(obj)}
    assert not page_names() - used, sorted(page_names() - used)


def test_no_synonym_of_a_quantity():
    names = page_names()
    assert not set(SYNONYMS) & names
    found = {(where, p.name) for _, where, func in public_functions() for p in _parameters(func)
             if p.name in SYNONYMS}
    assert not found - set(KNOWN_SYNONYMS), sorted(found - set(KNOWN_SYNONYMS))


def order_conflicts():
    """(topic, a, b) -> functions for every pair of page names in two orders inside a topic."""
    names = page_names()
    order: dict[tuple, set] = {}
    for topic, where, func in public_functions():
        pos = [n for n in _positional(func) if n in names]
        for a, b in itertools.combinations(pos, 2):
            order.setdefault((topic, a, b), set()).add(where)
    return {key: (order[key], order[(key[0], key[2], key[1])]) for key in order
            if (key[0], key[2], key[1]) in order and key[1] < key[2]}


def test_one_argument_order_per_topic():
    bad = {k: v for k, v in order_conflicts().items() if k[0] not in OWNED}
    assert not bad, bad


def test_the_order_check_can_fail():
    def f(tsr, a):
        pass

    def g(a, tsr):
        pass
    assert [n for n in _positional(f) if n in page_names()] == ["tsr", "a"]
    assert [n for n in _positional(g) if n in page_names()] == ["a", "tsr"]


def test_keyword_only_after_the_first_few():
    bad = [(where, len(_positional(func))) for topic, where, func in public_functions()
           if topic not in OWNED and len(_positional(func)) > MAX_POSITIONAL]
    assert not bad, bad
