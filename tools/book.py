"""The two HTML editions of the book, from one execution cache (``make book``, ``make student-book``).

* ``python -m tools.book`` (``make book``): the full book in ``_build/html``.  The build's
  doctrees, executed notebooks and execution cache are removed first, so that every chapter
  executes at every ``make book``; the executed chapters are kept in the cache,
  ``_build/.jupyter_cache`` (``execute_notebooks: cache`` in ``_config.yml``).
* ``python -m tools.book student`` (``make student-book``): the student edition in
  ``_build/student-html``, every exercise and no solution (sphinx-exercise's ``hide_solutions``,
  with ``book/_ext/wecode_editions.py``) and without the Instructor's guide
  (:data:`INSTRUCTOR_ONLY`), for a lecturer to publish.  It reads its outputs from the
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
#: Pages for the lecturer only, left out of the student edition (the PDF's student edition
#: leaves them out too: make_pdf.EDITIONS["student"].leave_out).
INSTRUCTOR_ONLY = ("book/reference/instructors_guide",)
#: Where each edition is built (its doctrees and executed notebooks beside it) and published.
EDITIONS = {"full": (BUILD / "html", BUILD / "html"),
            "student": (BUILD / ".student" / "html", BUILD / "student-html")}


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
        import yaml

        shutil.rmtree(out.parent, ignore_errors=True)
        out.parent.mkdir(parents=True)
        toc = out.parent / "_toc.yml"
        toc.write_text(yaml.safe_dump(student_toc(), sort_keys=False), "utf-8")
        config = yaml.safe_load((ROOT / "_config.yml").read_text("utf-8"))
        overrides.update(hide_solutions=True, external_toc_path=toc.as_posix(),
                         exclude_patterns=list(config.get("exclude_patterns", [])) + [
                             f"{page}.md" for page in INSTRUCTOR_ONLY])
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
