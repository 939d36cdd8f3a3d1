"""The exploration notebooks: their update functions, called directly (not through the sliders).

Each notebook defines one function that the sliders call (``rotor_explorer``,
``campbell_explorer``); the test runs the notebook's code cells up to that definition and calls
the function with the values a slider would give, checking the physics each slider drives.
The slider cell itself is tagged ``nbval-ignore-output`` (a widget has no stable output); that
its sliders name the function's parameters is checked here.
"""
from __future__ import annotations

import ast
import inspect
import json
import pathlib

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]


def _cells(name: str) -> list[dict]:
    return json.loads((ROOT / "notebooks" / f"{name}.ipynb").read_text("utf-8"))["cells"]


def _define(name: str, function: str):
    """Run the notebook's code cells until ``function`` is defined; return it."""
    namespace: dict = {}
    for cell in _cells(name):
        if cell["cell_type"] == "code":
            exec(compile("".join(cell["source"]), f"{name}.ipynb", "exec"), namespace)
            if function in namespace:
                return namespace[function]
    raise AssertionError(f"{name}.ipynb does not define {function}")


def _slider_names(name: str) -> tuple[set[str], set[str]]:
    """(keywords given to widgets.interact, tags) of the notebook's slider cell."""
    for cell in _cells(name):
        source = "".join(cell["source"])
        if "widgets.interact(" in source:
            calls = [n for n in ast.walk(ast.parse(source)) if isinstance(n, ast.Call)
                     and getattr(n.func, "attr", "") == "interact"]
            return {k.arg for k in calls[0].keywords}, set(cell["metadata"].get("tags", []))
    raise AssertionError(f"{name}.ipynb has no slider cell")


@pytest.fixture(scope="module")
def rotor_explorer():
    return _define("explore_rotor_design", "rotor_explorer")


@pytest.fixture(scope="module")
def campbell_explorer():
    return _define("explore_campbell_diagram", "campbell_explorer")


@pytest.mark.parametrize("name, function", [("explore_rotor_design", "rotor_explorer"),
                                            ("explore_campbell_diagram", "campbell_explorer")])
def test_the_sliders_drive_the_function(name, function):
    keywords, tags = _slider_names(name)
    parameters = set(inspect.signature(_define(name, function)).parameters)
    assert keywords and keywords <= parameters
    assert "nbval-ignore-output" in tags


def _summary(explorer, **kwargs):
    fig, table = explorer(**kwargs)
    assert len(fig.axes) >= 1 and all(ax.lines for ax in fig.axes)
    plt.close(fig)
    return table["value"] if "value" in table else table


def test_blade_number_scales_the_chord_as_one_over_b(rotor_explorer):
    three, two = _summary(rotor_explorer, blades=3), _summary(rotor_explorer, blades=2)
    for where in ("root chord (m)", "tip chord (m)"):
        assert two[where] / three[where] == pytest.approx(1.5, rel=5e-3)    # (3.112)
    assert two["C_P,max"] < three["C_P,max"]                                # more tip loss


def test_drag_lowers_the_curve_and_its_best_tip_speed_ratio(rotor_explorer):
    clean, draggy = _summary(rotor_explorer, lift_to_drag=120.0), _summary(rotor_explorer,
                                                                          lift_to_drag=30.0)
    assert draggy["C_P,max"] < clean["C_P,max"] < 16 / 27
    assert draggy["λ at C_P,max"] <= clean["λ at C_P,max"]
    assert draggy["root chord (m)"] == clean["root chord (m)"]     # drag does not shape it


def test_pitch_moves_the_curve_not_the_blade(rotor_explorer):
    design, pitched = _summary(rotor_explorer), _summary(rotor_explorer, pitch_offset_deg=3.0)
    assert pitched["blade pitch (deg)"] - design["blade pitch (deg)"] == pytest.approx(3.0)
    assert pitched["root chord (m)"] == design["root chord (m)"]
    assert pitched["C_P,max"] < design["C_P,max"]          # the design pitch is near the best


def test_stiffness_raises_the_first_frequency_as_its_square_root(campbell_explorer):
    import wecode.beams
    from wecode.beams.figures import EXAMPLE_BLADE

    base = _summary(campbell_explorer, operating_rpm=1e-6)      # practically at rest
    stiff = _summary(campbell_explorer, ei_factor=2.0, operating_rpm=1e-6)
    ratio = (1 + stiff["mode 1 above it by (%)"]["1P"] / 100) / (
        1 + base["mode 1 above it by (%)"]["1P"] / 100)
    assert ratio == pytest.approx(np.sqrt(2.0), rel=1e-6)      # omega ~ sqrt(EI/m) at rest
    # and the margins are those of the first Myklestad frequency
    stations = wecode.beams.tapered_beam_stations(**EXAMPLE_BLADE, n_masses=40)
    f1 = wecode.beams.myklestad_frequencies(*stations, rotor_speed=27 * np.pi / 30,
                                            n_modes=1)[0] * 30 / np.pi
    margins = _summary(campbell_explorer, operating_rpm=27.0)
    assert margins["mode 1 above it by (%)"]["3P"] == pytest.approx(100 * (f1 / 81 - 1), abs=0.05)


def test_tip_mass_lowers_the_first_frequency(campbell_explorer):
    light = _summary(campbell_explorer, tip_mass_per_length=30.0)
    heavy = _summary(campbell_explorer, tip_mass_per_length=45.0)
    assert (heavy["mode 1 above it by (%)"] < light["mode 1 above it by (%)"]).all()
