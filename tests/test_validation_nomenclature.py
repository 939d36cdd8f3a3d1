"""The nomenclature page against the code: every name it lists is a real parameter, field or
function of wecode, and the symbols issue 22 found missing or wrong are there and right."""
from __future__ import annotations

import dataclasses
import inspect
import pathlib
import re

import pytest

import wecode

ROOT = pathlib.Path(__file__).resolve().parents[1]
PAGE = (ROOT / "book" / "reference" / "nomenclature.md").read_text("utf-8")
ROWS = [tuple(c.strip() for c in line.strip("|").split("|"))
        for line in PAGE.splitlines() if line.startswith("| $")]

TOPICS = ("hawt", "vawt", "beams", "hinge_spring", "loads", "mechanics", "vibrations")


def _names_in_code() -> set[str]:
    import importlib
    names: set[str] = set()
    for topic in TOPICS:
        mod = importlib.import_module(f"wecode.{topic}")
        for attr in getattr(mod, "__all__", []):
            obj = getattr(mod, attr)
            names.add(attr)
            if dataclasses.is_dataclass(obj):
                names |= {f.name for f in dataclasses.fields(obj)}
            targets = [obj] + ([getattr(obj, m) for m in dir(obj) if not m.startswith("_")]
                               if inspect.isclass(obj) else [])
            for t in targets:
                if callable(t):
                    try:
                        names |= set(inspect.signature(t).parameters)
                    except (TypeError, ValueError):
                        pass
    return names


def test_every_listed_name_exists_in_the_code():
    code = _names_in_code()
    missing = []
    for symbol, name, unit, meaning in ROWS:
        for n in re.findall(r"`([a-z_][a-z0-9_]*)`", name, flags=re.I):
            if n not in code:
                missing.append((symbol, n))
    assert not missing


@pytest.mark.parametrize("symbol, name, unit", [
    (r"$e$", "`hinge_offset`", "–"),                 # a fraction of R, not metres
    (r"$K_\beta$", "`spring_constant`", "N·m/rad"),
    (r"$\tilde\rho$", "`mass_per_length`", "kg/m"),
    (r"$\theta_{p,0}$", "`pitch_deg`", "deg"),
    (r"$\theta_{p,i}$", "`section_pitch_deg`", "deg"),
    (r"$c$", "`distance`", "m"),
    (r"$\varepsilon$", "`offset_term`", "–"),
    (r"$G$", "`gravity_term`", "1/s²"),
    (r"$m_B$", "`blade_mass`", "kg"),
    (r"$r_g$", "`cg_distance`", "m"),
    (r"$\omega_R$", "`omega_rotating`", "rad/s"),
    (r"$\omega_{NR}$", "`omega_nonrotating`", "rad/s"),
])
def test_the_symbols_issue_22_asked_for(symbol, name, unit):
    assert any(r[0] == symbol and r[1] == name and r[2] == unit for r in ROWS), (symbol, name)


def test_z_is_the_stiffening_ratio_function_and_no_symbol_is_stale():
    z = [r for r in ROWS if r[0] == "$Z$"]
    assert z and "rotational_stiffening_ratio" in z[0][1]
    assert wecode.hinge_spring.rotational_stiffening_ratio(3.0, 2.5, 1.6) == pytest.approx(
        (3.0**2 - 2.5**2) / 1.6**2)
    symbols = [r[0] for r in ROWS]
    assert r"$k_\beta$" not in symbols and r"$\mu$" not in symbols
    # one symbol, one meaning: theta_p no longer names both the tip and the section pitch
    assert r"$\theta_p$" not in symbols
