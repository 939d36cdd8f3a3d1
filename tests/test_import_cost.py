"""A light import (issue 13): ``import wecode`` loads neither sympy, pyplot nor pandas, and costs
little more than ``import numpy, scipy`` (benchmarks/bench_import.py, ratio with margin)."""
from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest

from helpers import load_script

HEAVY = ("sympy", "matplotlib", "matplotlib.pyplot", "pandas", "scipy.integrate",
         "scipy.linalg", "scipy.optimize", "wecode.figures", "wecode.derivations")


def _run(code):
    env = dict(os.environ)
    out = subprocess.run([sys.executable, "-c", code], env=env, check=True,
                         capture_output=True, text=True).stdout
    return json.loads(out)


def test_import_wecode_loads_no_heavy_module():
    loaded = _run("import sys, json, wecode; "
                  f"print(json.dumps([m for m in {list(HEAVY)!r} if m in sys.modules]))")
    assert loaded == []


def test_lazy_subpackages_and_names_still_work():
    got = _run("import sys, json, wecode; "
               "n = len(wecode.figures.available_figures()); "
               "d = wecode.derivations.betz.__name__; "
               "t = list(wecode.hawt.TABLE_3_4.index); "
               "print(json.dumps([n, d, t, 'sympy' in sys.modules, 'pandas' in sys.modules]))")
    assert got[0] >= 20 and got[1] == "wecode.derivations.betz"
    assert got[2] == ["1", "2", "3", "4", ">4"] and got[3] and got[4]


@pytest.mark.benchmark
def test_import_cost_ratio():
    bench = load_script("benchmarks/bench_import.py")
    # the target is 1.3x (bench.MAX_RATIO, checked by `make benchmarks`); a loaded 2-core
    # machine spreads single runs, hence the margin and the median of paired runs.  Before
    # the lazy imports the ratio was about 13 (sympy, pandas and pyplot at import).
    m = bench.measure(runs=3)
    assert m["ratio"] <= 1.6, m
