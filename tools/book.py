"""The two HTML editions of the book, from one execution cache (``make book``, ``make student-book``).

* ``python -m tools.book`` (``make book``): the full book in ``_build/html``.  The build's
  doctrees, executed notebooks and execution cache are removed first, so that every chapter
  executes at every ``make book``; the executed chapters are kept in the cache,
  ``_build/.jupyter_cache`` (``execute_notebooks: cache`` in ``_config.yml``).
* ``python -m tools.book student`` (``make student-book``): the student edition in
  ``_build/student-html``, every exercise and no solution (sphinx-exercise's ``hide_solutions``,
  with ``book/_ext/wecode_editions.py``), for a lecturer to publish.  It reads its outputs from the
  same cache: a page whose code has not changed since ``make book`` is not executed again (one
  that changed is executed and cached), so its figures are those of the full book.

Both are what ``jupyter-book build . --warningiserror --nitpick --keep-going`` does (Jupyter
Book's own ``build_sphinx``), the student edition with two more configuration values.  The PDF
editions (``make pdf``, :mod:`tools.make_pdf`) are printed from these two HTML builds.
"""
from __future__ import annotations

import pathlib
import shutil
import sys

ROOT = pathlib.Path(__file__).resolve().parents[1]
BUILD = ROOT / "_build"
CACHE = BUILD / ".jupyter_cache"
#: Where each edition is built (its doctrees and executed notebooks beside it) and published.
EDITIONS = {"full": (BUILD / "html", BUILD / "html"),
            "student": (BUILD / ".student" / "html", BUILD / "student-html")}


def build(edition: str = "full", quiet: bool = True, fresh: bool = True) -> pathlib.Path:
    """Build ``edition`` ("full" or "student"); return its HTML folder (SystemExit on failure).

    ``fresh=False`` keeps the full book's last build and cache (an incremental build that
    executes only the pages whose code changed; not what ``make book`` does)."""
    from jupyter_book.sphinx import build_sphinx

    out, published = EDITIONS[edition]
    overrides = {"external_toc_path": (ROOT / "_toc.yml").as_posix(), "nitpicky": True,
                 "latex_individualpages": False, "nb_execution_cache_path": str(CACHE)}
    if edition == "full" and fresh:
        for stale in (out, BUILD / "jupyter_execute", BUILD / ".doctrees", CACHE):
            shutil.rmtree(stale, ignore_errors=True)
    else:
        shutil.rmtree(out.parent, ignore_errors=True)
        overrides["hide_solutions"] = True
    status = build_sphinx(ROOT, out, noconfig=True, path_config=str(ROOT / "_config.yml"),
                          confoverrides=overrides, warningiserror=True, keep_going=True,
                          quiet=quiet)
    if status:
        raise SystemExit(f"tools.book: the {edition} edition failed to build ({status})")
    if published != out:
        shutil.rmtree(published, ignore_errors=True)
        shutil.move(str(out), str(published))
    return published


if __name__ == "__main__":
    args = sys.argv[1:]
    if args not in ([], ["full"], ["student"]):
        raise SystemExit("usage: python -m tools.book [full|student]")
    print(f"tools.book: {build(*args)}")
