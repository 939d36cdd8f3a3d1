"""Run every benchmark in this folder and print its results.

Each ``benchmarks/bench_<topic>.py`` defines ``run() -> dict`` that times wecode's vectorised
code against a plain scalar loop of the same algorithm in the same process and returns at least
``name``, ``ratio`` (baseline time / vectorised time) and ``required_ratio`` (and ``baseline``
when that is another tool: bench_ccblade.py against CCBlade); a benchmark
that is not a speed-up (``bench_import.py``: the cost of ``import wecode`` against
``import numpy, scipy``) also returns ``summary``, which is printed instead.  Ratios, not
absolute times, are what the project asserts; absolute times are reported for information.
"""
from __future__ import annotations

import importlib.util
import pathlib
import sys

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))


def main() -> int:
    failed = 0
    for path in sorted(HERE.glob("bench_*.py")):
        spec = importlib.util.spec_from_file_location(path.stem, path)
        mod = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(mod)
        result = mod.run()
        ok = result["ratio"] >= result["required_ratio"]
        failed += not ok
        if "summary" in result:   # e.g. bench_import: a cost ratio, not a speed-up
            print(f"{'ok  ' if ok else 'SLOW'} {result['name']}: {result['summary']}")
            continue
        extras = ", ".join(f"{k}={v:.4g}" if isinstance(v, float) else f"{k}={v}"
                           for k, v in result.items()
                           if k not in {"name", "ratio", "required_ratio", "baseline"})
        print(f"{'ok  ' if ok else 'SLOW'} {result['name']}: {result['ratio']:.1f}x faster than "
              f"{result.get('baseline', 'the scalar baseline')} "
              f"(required {result['required_ratio']:g}x){'; ' + extras if extras else ''}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
