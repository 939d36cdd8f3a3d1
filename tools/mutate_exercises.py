"""A mutation run on wecode/exercises/: does the exercise test set notice a wrong check?

Each mutant changes one thing in a copy of the package (a worded reference answer reversed, a
constant, a grid's range, ``np.all`` -> ``np.any``, a tolerance made 10 times looser or
tighter, the random-case tolerance of ``check_implementation``, a hint rule) and runs the
exercise tests on it; a mutant is killed when a test fails.  The tolerance mutants are drawn at
random (seeded) from every tolerance of the catalogue, so they are not chosen to suit the tests.

Not part of ``make test`` (about half a minute per mutant).  Usage::

    python tools/mutate_exercises.py                 # every mutant, a table and the score
    python tools/mutate_exercises.py --list          # the mutants, without running them
    python tools/mutate_exercises.py -k rtol -j 2    # those whose name contains "rtol", 2 at once

Exit status 0 when at least ``--goal`` (default 90 %) of the mutants are killed.
"""
from __future__ import annotations

import argparse
import concurrent.futures
import dataclasses
import os
import pathlib
import random
import re
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]
PACKAGE = "wecode/exercises"
TESTS = ["tests/test_exercises_answers.py", "tests/test_exercises_tolerances.py",
         "tests/test_exercises_build.py", "tests/test_exercises_checks.py",
         "tests/test_build_track.py"]


@dataclasses.dataclass(frozen=True)
class Mutant:
    name: str
    path: str            #: relative to wecode/exercises
    old: str
    new: str
    occurrence: int = 0  #: which occurrence of ``old`` (0: the first)

    def apply(self, root: pathlib.Path) -> None:
        file = root / PACKAGE / self.path
        text = file.read_text(encoding="utf-8")
        starts = [m.start() for m in re.finditer(re.escape(self.old), text)]
        if len(starts) <= self.occurrence:
            raise SystemExit(f"stale mutant {self.name}: {self.old!r} not found in {self.path}")
        i = starts[self.occurrence]
        file.write_text(text[:i] + self.new + text[i + len(self.old):], encoding="utf-8")


M = Mutant
HAND = [
    # --- worded reference answers reversed (both words swapped)
    M("3-10-1 worse reversed", "chapter3.py",
      'worse = "yes" if cp < _design_cp(7.0, 3) - 0.005 else "no"',
      'worse = "no" if cp < _design_cp(7.0, 3) - 0.005 else "yes"'),
    M("3-11-2 falls_by reversed", "chapter3.py", '"less" if drop < p["pitch_deg"] else "more"',
      '"more" if drop < p["pitch_deg"] else "less"'),
    M("3-12-1 better reversed", "chapter3.py", 'better="three" if cp3 > cp2 else "two"',
      'better="two" if cp3 > cp2 else "three"'),
    M("3-12-2 direction reversed", "chapter3.py",
      'direction="fall" if best[1] < best[0] else "rise"',
      'direction="rise" if best[1] < best[0] else "fall"'),
    M("3-13-1 closer reversed", "chapter3.py",
      '"with" if abs(q - at7) < abs(q0 - at7) else "without"',
      '"without" if abs(q - at7) < abs(q0 - at7) else "with"'),
    M("3-14-2 direction reversed", "chapter3.py",
      'direction="fall" if opts[1].tsr < opts[0].tsr else "rise"',
      'direction="rise" if opts[1].tsr < opts[0].tsr else "fall"'),
    M("3-14-3 holds reversed", "chapter3.py", 'holds = "yes" if', 'holds = "no" if'),
    M("4-3-1-3 direction reversed", "chapter4.py",
      'direction="rise" if out["new"][2] > out["old"][2] else "fall"',
      'direction="fall" if out["new"][2] > out["old"][2] else "rise"'),
    M("4-4-2-2 direction reversed", "chapter4.py",
      'direction="higher" if with_offset > on_axis else "lower"',
      'direction="lower" if with_offset > on_axis else "higher"'),
    M("extra-3-13-a affected", "extras.py", 'affected="20"', 'affected="7"'),
    M("extra-4-3-2-1-b direction", "extras.py", 'direction="fall", f_n=', 'direction="rise", f_n='),
    M("extra-4-3-2-2-c direction", "extras.py", 'direction="fall" if f_heavy < f_rest else "rise"',
      'direction="rise" if f_heavy < f_rest else "fall"'),
    # --- constants
    M("4-3-2-1-1 f_n = omega_n / pi", "chapter4.py",
      "f_n=float(wn / (2 * np.pi))", "f_n=float(wn / np.pi)"),
    M("4-3-2-2-1 f = omega / pi", "chapter4.py",
      "f=np.asarray(w) / (2 * np.pi)", "f=np.asarray(w) / np.pi"),
    M("4-3-2-1-1 c_c without 2", "chapter4.py",
      "critical_damping=float(vibrations.critical_damping(p[\"mass\"], p[\"stiffness\"]))",
      "critical_damping=float(vibrations.critical_damping(p[\"mass\"], p[\"stiffness\"]) / 2)"),
    M("chapter4 RPM = pi / 60", "chapter4.py", "RPM = 2 * np.pi / 60", "RPM = np.pi / 60"),
    M("4-3-2-1-4 ln 2 -> 1", "chapter4.py", "cycles = [np.log(2) /", "cycles = [1.0 /"),
    M("4-4-1-1 I = pi d^3 t / 4", "chapter4.py", "* p[\"wall\"] / 8", "* p[\"wall\"] / 4"),
    M("4-3-2-2-4 mode index", "chapter4.py",
      "mode=float(np.argmax(gain) + 1)", "mode=float(np.argmax(gain))"),
    M("4-4-2-4 target 3P", "chapter4.py",
      "target = 2 * p[\"rotor_speed\"]", "target = 3 * p[\"rotor_speed\"]"),
    M("3-13-3 stall at 10 deg", "chapter3.py", "(alpha > 15).mean()", "(alpha > 10).mean()"),
    M("3-13-1 percent base", "chapter3.py",
      "percent=float(100 * (q0 / q - 1))", "percent=float(100 * (1 - q / q0))"),
    M("3-12-1 percent of the higher", "chapter3.py",
      "percent=100 * (hi - lo) / lo)", "percent=100 * (hi - lo) / hi)", 1),
    M("3-12-1 dropped-term slip: percent of the higher", "chapter3.py",
      "percent=100 * (hi - lo) / lo)", "percent=100 * (hi - lo) / hi)"),
    M("extra-4-3-2-1-a 20 % margin", "extras.py",
      "low, high = 1.1 * 18.0", "low, high = 1.2 * 18.0"),
    M("extra-4-3-2-1-c ln 10 -> ln 2", "extras.py",
      "cycles=float(np.log(10)", "cycles=float(np.log(2)"),
    M("extra-4-3-1-b energy without 1/2", "extras.py",
      "energy=float(mechanics.rotational_kinetic_energy(3e6, omega))",
      "energy=float(2 * mechanics.rotational_kinetic_energy(3e6, omega))"),
    # --- grids
    M("3-14-1 phi over 0..pi", "chapter3.py",
      "phi = np.linspace(0.0, 2 * np.pi, 3601)", "phi = np.linspace(0.0, np.pi, 3601)"),
    M("3-12-2 lambda from 6", "chapter3.py",
      "tsr = np.linspace(4.0, 20.0, 1601)", "tsr = np.linspace(6.0, 20.0, 1601)", 1),
    M("3-12-2 dropped-term slip: lambda from 6", "chapter3.py",
      "tsr = np.linspace(4.0, 20.0, 1601)", "tsr = np.linspace(6.0, 20.0, 1601)"),
    M("3-10-3 lambda to 7", "chapter3.py",
      "tsr = np.linspace(2.0, 14.0, 241)", "tsr = np.linspace(2.0, 7.0, 241)"),
    M("3-14-3 lambda to 5", "chapter3.py",
      "tsr = np.linspace(2.0, 12.0, 201)", "tsr = np.linspace(2.0, 5.0, 201)"),
    M("extra-3-10-a pitch below 0", "extras.py",
      "np.arange(-4.0, 4.5, 0.5)", "np.arange(-4.0, 0.0, 0.5)"),
    M("extra-4-3-1-a x on half the blade", "extras.py", "x = np.linspace(0.0, length, 101)",
      "x = np.linspace(length / 2, length, 101)"),
    # --- comparisons
    M("Part.close np.all -> np.any", "_core.py",
      "return bool(np.all(np.abs(np.asarray(value, float) - ref)",
      "return bool(np.any(np.abs(np.asarray(value, float) - ref)"),
    M("build _close np.all -> np.any", "build.py",
      "return bool(np.all(ok))", "return bool(np.any(ok))"),
    M("all parts right -> any part", "_core.py", "return Result(ex.label, n_ok == len(ex.parts),",
      "return Result(ex.label, n_ok >= 1,"),
    M("list answer in reverse order", "_core.py", "return dict(zip(names, answer)), []",
      "return dict(zip(names[::-1], answer)), []"),
    # --- check_implementation tolerances and rules
    M("build isclose rtol x10", "build.py",
      "ok = np.isclose(got, want, rtol=impl.rtol, atol=impl.atol)",
      "ok = np.isclose(got, want, rtol=10 * impl.rtol, atol=impl.atol)"),
    M("bem_element rtol x10", "build.py",
      "rtol=1e-5, atol=1e-7,\n            advice=\"Return (a, a_prime).",
      "rtol=1e-4, atol=1e-7,\n            advice=\"Return (a, a_prime)."),
    M("simplified_alpha rtol x10", "build.py",
      "rtol=1e-9, atol=1e-12,\n            advice=\"Return alpha",
      "rtol=1e-8, atol=1e-12,\n            advice=\"Return alpha"),
    M("streamtube rtol x10", "build.py",
      "rtol=1e-5, atol=1e-7,\n            advice=\"Return (a, cp)",
      "rtol=1e-4, atol=1e-7,\n            advice=\"Return (a, cp)"),
    M("myklestad rtol x10", "build.py",
      "rtol=2e-6, atol=1e-9, run=_myklestad_run", "rtol=2e-5, atol=1e-9, run=_myklestad_run"),
    M("flap_rhs rtol x10", "build.py",
      "rtol=1e-9, atol=1e-12,\n            advice=\"Return [d beta",
      "rtol=1e-8, atol=1e-12,\n            advice=\"Return [d beta"),
    M("wecode's own functions accepted", "build.py",
      'return module == "wecode" or module.startswith("wecode.")',
      "return False"),
    M("near miss never said", "build.py", "NEAR_MISS = 30.0", "NEAR_MISS = 0.0"),
    M("unknown slip: no cases named", "build.py",
      "hint = _unknown_slip(impl, cases, outcomes, first)",
      "hint = impl.advice"),
    # --- hints
    M("close within 10 tolerances", "_core.py", "_CLOSE = 3.0", "_CLOSE = 10.0"),
    M("ratio tolerance up to 100 %", "_core.py",
      "_RATIO_RTOL = (0.005, 0.10)", "_RATIO_RTOL = (0.005, 1.0)"),
    M("generic slips for every unit", "_core.py",
      "return not units or unit is None", "return True or unit is None"),
    M("known slip not excluded from close", "_core.py",
      "near &= ~(np.abs(got - alt) < np.abs(got - ref))",
      "near &= True"),
    M("printed misprint always accepted", "_core.py",
      'if slip.accept and printed_errata == "refuse":',
      'if slip.accept and printed_errata == "never":'),
    M("printed misprint always refused", "_core.py",
      'return slip.accept, slip.hint', 'return False, slip.hint'),
    M("dropped 1/(2B) slip lost", "chapter3.py",
      "- 0.57 * tsr / ld", "- 0.57 * tsr**2 / (ld * (tsr + 1 / (2 * blades)))"),
    # --- seeds
    M("seed generator order", "_core.py",
      "np.random.default_rng([int(seed), zlib.crc32(label.encode())])",
      "np.random.default_rng([zlib.crc32(label.encode()), int(seed)])"),
    M("4-4-2-1 seeded Z range", "chapter4.py",
      "z = rng.uniform(1.03, 1.12)", "z = rng.uniform(1.03, 1.2)"),
]


def tolerance_mutants(n_loose=20, n_tight=6, seed=2025) -> list[Mutant]:
    """Tolerances of the catalogue's parts made 10x looser or tighter, drawn at random."""
    found = []
    for path in ("chapter3.py", "chapter4.py", "extras.py"):
        text = (ROOT / PACKAGE / path).read_text(encoding="utf-8")
        seen = {}
        for m in re.finditer(r"\b(atol|rtol)=([0-9.e-]+)", text):
            key, value = m.group(0), float(m.group(2))
            k = seen.get(key, 0)
            seen[key] = k + 1
            if value > 0:
                line = text.count("\n", 0, m.start()) + 1
                found.append((path, key, m.group(1), value, k, line))
    rng = random.Random(seed)
    picked = rng.sample(found, min(len(found), n_loose + n_tight))
    out = []
    for j, (path, key, kind, value, k, line) in enumerate(picked):
        factor = 10 if j < n_loose else 0.1
        out.append(Mutant(f"{path}:{line} {kind} x{factor:g}", path, key,
                          f"{kind}={value * factor:g}", k))
    return out


RUNNING: set = set()          #: the test runs under way (killed on SIGTERM)


def _stop(*_):
    for proc in list(RUNNING):
        proc.kill()
    os._exit(3)


def run(mutant: Mutant, timeout: float) -> tuple[str, float, str]:
    """('killed' | 'survived' | 'timeout', seconds, the first failing test)."""
    with tempfile.TemporaryDirectory(prefix="mutant-") as tmp:
        tmp = pathlib.Path(tmp)
        shutil.copytree(ROOT / "wecode", tmp / "wecode",
                        ignore=shutil.ignore_patterns("__pycache__"))
        shutil.copytree(ROOT / "tests", tmp / "tests",
                        ignore=shutil.ignore_patterns("__pycache__", "data"))
        (tmp / "tests" / "data").symlink_to(ROOT / "tests" / "data")
        for name in ("pyproject.toml", "book", "notebooks"):
            src = ROOT / name
            if src.exists():
                (tmp / name).symlink_to(src)
        mutant.apply(tmp)
        env = dict(os.environ, PYTHONPATH=str(tmp), PYTHONDONTWRITEBYTECODE="1",
                   MPLBACKEND="Agg")
        env.pop("WECODE_PRINTED_ERRATA", None)
        cmd = [sys.executable, "-m", "pytest", "-x", "-q", "-p", "no:cacheprovider", *TESTS]
        start = time.perf_counter()
        proc = subprocess.Popen(cmd, cwd=tmp, env=env, stdout=subprocess.PIPE,
                                stderr=subprocess.STDOUT, text=True)
        RUNNING.add(proc)
        try:
            stdout, _ = proc.communicate(timeout=timeout)
        except subprocess.TimeoutExpired:
            return "timeout", time.perf_counter() - start, ""
        finally:                       # interrupted or timed out: no orphan keeps running
            if proc.poll() is None:
                proc.kill()
                proc.wait()
            RUNNING.discard(proc)
        took = time.perf_counter() - start
        failed = re.findall(r"^(?:FAILED|ERROR) (\S+)", stdout, re.M)
        if proc.returncode == 0:
            return "survived", took, ""
        return "killed", took, failed[0] if failed else stdout.strip().splitlines()[-1]


def main(argv=None) -> int:
    import signal
    signal.signal(signal.SIGTERM, _stop)       # kill -TERM: the test runs stop with it
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("-k", action="append", default=[],
                    help="only mutants whose name contains this (repeat for several)")
    ap.add_argument("-j", type=int, default=1, help="mutants run at once")
    ap.add_argument("--list", action="store_true")
    ap.add_argument("--timeout", type=float, default=600.0)
    ap.add_argument("--goal", type=float, default=0.90)
    args = ap.parse_args(argv)
    mutants = [m for m in HAND + tolerance_mutants()
               if not args.k or any(k in m.name for k in args.k)]
    if args.list:
        for m in mutants:
            print(f"{m.name:45s} {m.path}: {m.old!r} -> {m.new!r}")
        return 0
    for m in mutants:                                 # every mutant applies (none is stale)
        text = (ROOT / PACKAGE / m.path).read_text(encoding="utf-8")
        if text.count(m.old) <= m.occurrence:
            raise SystemExit(f"stale mutant {m.name}: {m.old!r} not in {m.path}")
    start = time.perf_counter()
    status, took, test = run(Mutant("baseline", "_core.py", "", ""), args.timeout)
    print(f"baseline (no mutation): {'passes' if status == 'survived' else 'FAILS ' + test} "
          f"in {took:.0f} s", flush=True)
    if status != "survived":
        return 2
    results = []
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.j) as pool:
        futures = {pool.submit(run, m, args.timeout): m for m in mutants}
        for fut in concurrent.futures.as_completed(futures):
            m = futures[fut]
            status, took, test = fut.result()
            results.append((m, status, took, test))
            print(f"{status:9s} {took:6.1f} s  {m.name:45s} {test}", flush=True)
    killed = sum(s != "survived" for _, s, _, _ in results)
    score = killed / len(results) if results else 1.0
    print(f"\n{killed} of {len(results)} mutants killed ({100 * score:.0f} %) in "
          f"{time.perf_counter() - start:.0f} s")
    for m, s, _, _ in results:
        if s == "survived":
            print(f"  survived: {m.name}: {m.path}: {m.old!r} -> {m.new!r}")
    return 0 if score >= args.goal else 1


if __name__ == "__main__":
    sys.exit(main())
