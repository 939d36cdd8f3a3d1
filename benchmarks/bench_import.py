"""Benchmark of ``import wecode``: its cost against ``import numpy, scipy``, same interpreter.

Each command runs in a fresh interpreter (``python -c ...``), alternately, and the CPU time
(user + system) of each child is read from the operating system; the ratio is taken pair by pair
and its median reported (pairing keeps it meaningful when the machine's speed drifts).  Both
commands share a bytecode cache (``PYTHONPYCACHEPREFIX`` in a temporary folder, warmed by one
untimed run of each), so neither pays for compiling: what is compared is what a user pays at
every notebook start and every ``python -m wecode equation 3.145``.

Target (issue 13): ``import wecode`` at most 1.3x ``import numpy, scipy``.
"""
from __future__ import annotations

import os
import pathlib
import resource
import statistics
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
WECODE = "import wecode"
BASELINE = "import numpy, scipy"
#: Largest allowed cost of ``import wecode`` relative to ``import numpy, scipy``.
MAX_RATIO = 1.3


def _child_cpu(code: str, env: dict) -> float:
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run([sys.executable, "-c", code], env=env, check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def measure(runs: int = 7) -> dict:
    """CPU seconds of both imports (medians) and the median pairwise ratio over ``runs`` pairs."""
    with tempfile.TemporaryDirectory(prefix="wecode-import-") as cache:
        env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
        env["PYTHONPYCACHEPREFIX"] = cache
        env["PYTHONPATH"] = os.pathsep.join([str(ROOT)] + [p for p in
                                             env.get("PYTHONPATH", "").split(os.pathsep) if p])
        for code in (WECODE, BASELINE):          # warm the bytecode cache, untimed
            _child_cpu(code, env)
        a, b = [], []
        for _ in range(runs):
            a.append(_child_cpu(WECODE, env))
            b.append(_child_cpu(BASELINE, env))
    ratios = [x / y for x, y in zip(a, b)]
    return {"wecode_s": statistics.median(a), "numpy_scipy_s": statistics.median(b),
            "ratio": statistics.median(ratios), "min_ratio": min(ratios)}


def run() -> dict:
    m = measure()
    return {"name": "import wecode vs import numpy, scipy (CPU time, fresh interpreter)",
            # run.py checks ratio >= required_ratio: here the baseline's cost over wecode's
            "ratio": 1.0 / m["ratio"], "required_ratio": 1.0 / MAX_RATIO,
            "summary": (f"import wecode costs {m['ratio']:.2f}x import numpy, scipy "
                        f"(allowed {MAX_RATIO:g}x): {1e3 * m['wecode_s']:.0f} ms against "
                        f"{1e3 * m['numpy_scipy_s']:.0f} ms of CPU"),
            "import_cost_ratio": m["ratio"]}


if __name__ == "__main__":
    print(run()["summary"])
