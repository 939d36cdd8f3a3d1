"""The student edition of the HTML book: ``_build/student-html/`` (``make student-book``).

The same book as ``make book`` builds, with every exercise and no solution, for a lecturer
to publish during a semester: sphinx-exercise's ``hide_solutions`` option, with
``book/_ext/wecode_editions.py`` for the gated solutions (see there).

The pages are not executed again.  ``make book`` leaves the executed notebooks of the pages it
read in ``_build/jupyter_execute``; they are added to a jupyter-cache
(``_build/.student/jupyter_cache``, kept between runs), and the student edition is built with
``execute_notebooks: cache`` from it, so its outputs are those of the full book.  A page of the
book that Sphinx did not read again (an incremental ``make book`` after only other pages
changed) has no executed notebook there; if the cache has none either, the build stops before
it starts (exit status 3) and says which: ``make student-book`` then builds the book afresh
and tries once more.

The configuration is ``_config.yml`` with these changes, written to
``_build/.student/_config.yml``; the build's own files (doctrees, executed notebooks) stay in
``_build/.student/``.

Run ``python book/student_book.py [--output _build/student-html]``.
"""
from __future__ import annotations

import argparse
import json
import pathlib
import shutil
import subprocess
import sys
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]
BUILD = ROOT / "_build"
WORK = BUILD / ".student"
EXECUTED = BUILD / "jupyter_execute"
#: Pages for the lecturer only, left out of the student edition (their docnames; the PDF's
#: student edition leaves them out too: make_pdf.EDITIONS["student"].leave_out).
INSTRUCTOR_ONLY = ("book/reference/instructors_guide",)


def student_toc(root: pathlib.Path = ROOT) -> dict:
    """``_toc.yml`` without the :data:`INSTRUCTOR_ONLY` pages."""
    import yaml

    toc = yaml.safe_load((root / "_toc.yml").read_text("utf-8"))

    def keep(entries):
        return [dict(e, **({"sections": keep(e["sections"])} if "sections" in e else {}))
                for e in entries or [] if e.get("file") not in INSTRUCTOR_ONLY]

    for part in toc.get("parts", []):
        part["chapters"] = keep(part.get("chapters"))
    return toc


def student_config(cache: pathlib.Path) -> dict:
    """``_config.yml`` for the student edition: no solutions, outputs from ``cache``."""
    import yaml

    config = yaml.safe_load((ROOT / "_config.yml").read_text("utf-8"))
    execute = config.setdefault("execute", {})
    execute["execute_notebooks"] = "cache"
    execute["cache"] = str(cache)
    sphinx = config.setdefault("sphinx", {})
    # Jupyter Book finds local extensions relative to the configuration file: make them absolute.
    local = sphinx.setdefault("local_extensions", {})
    local["wecode_editions"] = "book/_ext"
    sphinx["local_extensions"] = {name: str(ROOT / path) for name, path in local.items()}
    sphinx.setdefault("config", {})["hide_solutions"] = True
    config["exclude_patterns"] = list(config.get("exclude_patterns", [])) + [
        f"{page}.md" for page in INSTRUCTOR_ONLY]
    return config


def fill_cache(cache: pathlib.Path, executed: pathlib.Path = EXECUTED) -> int:
    """A fresh jupyter-cache at ``cache`` holding the executed notebooks of ``make book``.

    myst-nb takes the glued outputs (``glue(key, obj, display=False)``) out of a page's
    notebook before writing it to ``jupyter_execute``, and keeps them beside it in
    ``<page>.glue.json``; they are put back (into the page's first code cell, not displayed)
    so that the student edition pastes the same figures.
    """
    import nbformat
    from jupyter_cache import get_cache
    from jupyter_cache.base import CacheBundleIn

    notebooks = sorted(executed.rglob("*.ipynb"))
    store = get_cache(str(cache))
    for path in notebooks:
        nb = nbformat.read(path, as_version=4)
        glue = path.with_suffix(".glue.json")
        if glue.exists():
            first = next(c for c in nb.cells if c.cell_type == "code")
            for output in json.loads(glue.read_text("utf-8")).values():
                prefix = output["metadata"]["scrapbook"].get("mime_prefix", "")
                output["data"] = {prefix + k: v for k, v in output["data"].items()}
                first.outputs.append(nbformat.from_dict(output))
        store.cache_notebook_bundle(CacheBundleIn(nb, str(path)), check_validity=False,
                                    overwrite=True)
    return len(notebooks)


def executable_pages(root: pathlib.Path = ROOT) -> list[pathlib.Path]:
    """The book's pages (in ``_toc.yml``) that are notebooks: MyST Markdown with a kernel."""
    import yaml

    toc = yaml.safe_load((root / "_toc.yml").read_text("utf-8"))
    names = [toc["root"]]

    def walk(entries):
        for e in entries or []:
            if "file" in e:
                names.append(e["file"])
            walk(e.get("sections"))

    for part in toc.get("parts", []):
        walk(part.get("chapters"))
    pages = []
    for name in names:
        path = root / f"{name}.md"
        if path.exists() and path.read_text("utf-8").startswith("---") and \
                "kernelspec:" in path.read_text("utf-8").split("\n---", 1)[0]:
            pages.append(path)
    return pages


def not_in_cache(cache: pathlib.Path) -> list[str]:
    """The executable pages whose code (as it is now) has no executed notebook in ``cache``."""
    from jupyter_cache import get_cache
    from myst_nb.core.read import read_myst_markdown_notebook

    store = get_cache(str(cache))
    missing = []
    for path in executable_pages():
        nb = read_myst_markdown_notebook(path.read_text("utf-8"))
        try:
            store.match_cache_notebook(nb)
        except KeyError:
            missing.append(path.relative_to(ROOT).as_posix())
    return missing


def build(output: pathlib.Path = BUILD / "student-html", quiet: bool = False) -> dict:
    """Build the student edition into ``output``; return what it took."""
    import yaml

    t0 = time.perf_counter()
    WORK.mkdir(parents=True, exist_ok=True)
    cache = WORK / "jupyter_cache"
    cached = fill_cache(cache)
    missing = not_in_cache(cache)
    if missing:
        print(f"student_book: no executed notebook of {', '.join(missing)} (the last `make "
              f"book` did not read them again); build the book afresh: rm -rf "
              f"_build/.doctrees && make book", file=sys.stderr)
        raise SystemExit(3)
    config = WORK / "_config.yml"
    config.write_text(yaml.safe_dump(student_config(cache), sort_keys=False), "utf-8")
    toc = WORK / "_toc.yml"
    toc.write_text(yaml.safe_dump(student_toc(), sort_keys=False), "utf-8")
    shutil.rmtree(WORK / "_build", ignore_errors=True)
    cmd = [str(pathlib.Path(sys.executable).parent / "jupyter-book"), "build", str(ROOT),
           "--config", str(config), "--toc", str(toc), "--path-output", str(WORK),
           "--warningiserror", "--nitpick", "--keep-going"]
    if not quiet:
        print(" ".join(cmd), flush=True)
    done = subprocess.run(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          text=True)
    log = done.stdout
    (WORK / "build.log").write_text(log, "utf-8")
    if done.returncode:
        sys.stdout.write(log)
        raise SystemExit(f"student_book: the build failed ({done.returncode}); "
                         f"log in {WORK / 'build.log'}")
    # myst-nb logs each page it takes from the cache and each page it has to execute.
    executed = [line for line in log.splitlines() if "Executing notebook using" in line]
    reused = [line for line in log.splitlines() if "Using cached notebook" in line]
    output = pathlib.Path(output)
    shutil.rmtree(output, ignore_errors=True)
    shutil.move(str(WORK / "_build" / "html"), str(output))
    return {"output": str(output), "cached": cached, "reused": len(reused), "executed": executed,
            "seconds": time.perf_counter() - t0}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="student_book", description=__doc__.split("\n\n")[0])
    ap.add_argument("--output", default=str(BUILD / "student-html"))
    args = ap.parse_args(argv)
    s = build(pathlib.Path(args.output))
    print(f"{s['output']}: the student edition; of the {s['cached']} pages executed by "
          f"`make book`, {s['reused']} reused, {len(s['executed'])} executed again; "
          f"{s['seconds']:.0f} s")
    for line in s["executed"]:
        print(f"student_book: executed again (code changed since `make book`): {line}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
