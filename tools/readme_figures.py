"""Measure `make book` and `make test` and write the figures into README.md.

``python tools/readme_figures.py`` runs each command once (after installation: run `make test`
once first on a fresh clone), times it (wall clock, and the CPU time of its processes), reads
the test counts from pytest's summary lines, and replaces the block of README.md between
``<!-- figures:start -->`` and ``<!-- figures:end -->`` with a table of what it measured, the
commit and the machine.  The README's figures are never typed by hand.

``--dry-run`` prints the block instead of writing it; ``--command`` measures other targets.
"""
from __future__ import annotations

import argparse
import datetime
import os
import pathlib
import re
import resource
import subprocess
import sys
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]
README = ROOT / "README.md"
START, END = "<!-- figures:start -->", "<!-- figures:end -->"
SUMMARY = re.compile(r"^=*\s*(\d+ (?:passed|failed)[^=\n]*?) in [\d.]+s", re.M)


def measure(command: str) -> dict:
    """Run ``command`` in the repository; its wall and CPU seconds, exit code, pytest summaries."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    proc = subprocess.run(command, shell=True, cwd=ROOT, capture_output=True, text=True)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    out = proc.stdout + proc.stderr
    return dict(command=command, wall=wall, cpu=cpu, returncode=proc.returncode,
                summaries=[m.group(1).strip() for m in SUMMARY.finditer(out)], output=out)


def _minutes(seconds: float) -> str:
    return f"{int(seconds // 60)} min {seconds % 60:04.1f} s"


def block(results: list[dict]) -> str:
    """The Markdown that goes between the markers."""
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT,
                            capture_output=True, text=True).stdout.strip()
    load = os.getloadavg()[0]
    lines = [START, "",
             f"Measured by `python tools/readme_figures.py` on {datetime.date.today()} at commit "
             f"{commit}, {os.cpu_count()} cores, load average {load:.1f} at the end, after "
             "installation:", "",
             "| Command | Wall clock | CPU time | Result |", "|---|---|---|---|"]
    for r in results:
        result = "; ".join(r["summaries"]) or ("passed" if r["returncode"] == 0 else "")
        if r["returncode"]:
            result = f"failed (exit {r['returncode']}) {result}"
        lines.append(f"| `{r['command']}` | {_minutes(r['wall'])} | {_minutes(r['cpu'])} | "
                     f"{result} |")
    return "\n".join(lines + ["", END])


def write(text: str, readme: pathlib.Path = README) -> None:
    """Replace the marked block of ``readme`` (which must have both markers) with ``text``."""
    old = readme.read_text(encoding="utf-8")
    if old.count(START) != 1 or old.count(END) != 1:
        raise SystemExit(f"{readme} must hold {START} and {END} once each")
    head, rest = old.split(START)
    readme.write_text(head + text + rest.split(END, 1)[1], encoding="utf-8")


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--command", action="append",
                        help="a command to measure (default: make book, then make test)")
    parser.add_argument("--dry-run", action="store_true", help="print, do not write README.md")
    args = parser.parse_args(argv)
    results = [measure(c) for c in (args.command or ["make book", "make test"])]
    for r in results:
        if r["returncode"]:
            sys.stderr.write(r["output"][-4000:])
    text = block(results)
    print(text) if args.dry_run else write(text)
    return max(r["returncode"] for r in results)


if __name__ == "__main__":
    sys.exit(main())
