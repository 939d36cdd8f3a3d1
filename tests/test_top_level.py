"""Topic modules are the API (issue 20): ``wecode`` keeps at most 40 cross-cutting names, loaded
with ``lazy_loader``; the 172 names it re-exported until 0.1.0 still work for one release and
warn, naming the new spelling."""
from __future__ import annotations

import importlib
import json
import subprocess
import sys

import pytest

import wecode
from wecode._topics import TOPICS

#: The whole top level: what every topic shares, and the topic modules themselves.
EXPECTED = {
    "equation", "equation_info", "catalogue", "Equation", "RegistryError", "implements",
    "figure", "constants", "AIR_DENSITY", "GRAVITY", "BETZ_LIMIT",
    "NoSolutionError", "MyklestadConvergenceError", "NoMomentumSolutionError",
    "airfoils", "Airfoil", "LinearAirfoil", "AirfoilLike", "check_airfoil", "DesignPoint",
    "hawt", "vawt", "mechanics", "vibrations", "beams", "loads", "hinge_spring",
    "figures", "derivations", "validation", "exercises", "errata",
}


def _resolve(dotted):
    module, attr = dotted.rsplit(".", 1)
    return getattr(importlib.import_module(f"wecode.{module}"), attr)


def test_at_most_40_top_level_names():
    assert set(wecode.__all__) == EXPECTED
    assert len(wecode.__all__) <= 40
    assert sorted(dir(wecode)) == sorted(wecode.__all__)


def test_the_loader_is_lazy_loader_not_custom_machinery():
    import wecode._lazy as lazy

    assert not hasattr(lazy, "export") and not hasattr(lazy, "resolve_lazy")
    for topic in TOPICS:
        pkg = importlib.import_module(f"wecode.{topic}")
        assert not hasattr(pkg, "_LAZY_NAMES") and not hasattr(pkg, "EXPORT"), topic
        for name in pkg.__all__:
            assert hasattr(pkg, name), f"wecode.{topic}.{name}"


def test_import_wecode_loads_no_topic():
    code = ("import sys, json, wecode; print(json.dumps(sorted(m for m in sys.modules "
            "if m.startswith('wecode.'))))")
    loaded = json.loads(subprocess.run([sys.executable, "-c", code], check=True,
                                       capture_output=True, text=True).stdout)
    assert not [m for m in loaded if m.split(".")[1] in TOPICS + ("figures", "derivations")]


@pytest.mark.parametrize("old", ["Rotor", "myklestad_frequencies", "rotor_torque",
                                 "wilson_max_power_coefficient", "simulate_flapping"])
def test_topic_names_are_not_top_level(old):
    """The topic modules are the API: wecode.<topic name> of before 0.1.0 is gone."""
    with pytest.raises(AttributeError, match=old):
        getattr(wecode, old)
    assert old not in wecode.__all__


def test_unknown_names_still_raise_attribute_error():
    with pytest.raises(AttributeError, match="not_a_name"):
        wecode.not_a_name


def test_topic_lists_agree():
    from wecode import _catalogue, errata
    import wecode.derivations

    assert tuple(_catalogue.TOPIC_PACKAGES) == TOPICS
    assert [m.__name__ for m in errata._TOPIC_ERRATA] == [f"wecode.{t}.errata" for t in TOPICS]
    derivations = [d for t in TOPICS for d in importlib.import_module(f"wecode.{t}").DERIVATIONS]
    for d in derivations:
        assert sys.modules[f"wecode.derivations.{d}"]
    figure_modules = {f.function.__module__.split(".")[1]
                      for f in wecode.figures.registered_figures().values()}
    assert figure_modules == set(TOPICS)
