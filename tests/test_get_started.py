"""A way in: the Get started page, the install cell of every notebook, and the wheel that the
built book ships (so that a published copy of the book is enough to start).

The page and the notebooks name the wheel of the package's version; the built book's page
links a wheel that is a real one (it imports, from a folder that is not the checkout, with
the version and the files of the wheel of `make wheel`).
"""
from __future__ import annotations

import json
import os
import pathlib
import re
import subprocess
import sys
import zipfile

import pytest

import wecode

ROOT = pathlib.Path(__file__).resolve().parents[1]
WHEEL = f"wecode-{wecode.__version__}-py3-none-any.whl"
PAGE = ROOT / "book" / "reference" / "get_started.md"
HTML = ROOT / "_build" / "html"
NOTEBOOKS = sorted([*ROOT.glob("notebooks/*.ipynb"), *ROOT.glob("notebooks/build/*.ipynb")])


def test_the_page_is_first_in_the_book_and_names_this_version():
    toc = (ROOT / "_toc.yml").read_text("utf-8")
    parts = toc.split("- caption: ")
    assert parts[1].startswith('"Start here"') and "file: book/reference/get_started\n" in parts[1]
    text = PAGE.read_text("utf-8")
    assert f"{{download}}`{WHEEL} <../../_build/wheel/{WHEEL}>`" in text
    assert f'python -m pip install "{WHEEL}[notebooks]"' in text
    assert f"`python -m wecode {wecode.__version__}`" in text
    assert not set(re.findall(r"wecode-[\d.]+-py3-none-any\.whl", text)) - {WHEEL}
    intro = (ROOT / "book" / "intro.md").read_text("utf-8")
    assert "opens the `notebooks/` folder" not in intro
    assert "(reference/get_started.md)" in intro and "student" in intro.split("make lab")[1][:80]


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.relative_to(ROOT).as_posix())
def test_every_notebook_starts_with_how_to_install(path):
    assert len(NOTEBOOKS) >= 16
    first = json.loads(path.read_text("utf-8"))["cells"][0]
    text = "".join(first["source"])
    assert first["cell_type"] == "markdown"
    assert f'python -m pip install "{WHEEL}[notebooks]"' in text
    assert "Get started" in text and "make lab" in text


def _built_page():
    page = HTML / "book" / "reference" / "get_started.html"
    if not page.exists():
        if os.environ.get("WECODE_REQUIRE_BOOK") == "1":
            pytest.fail("no built book in _build/html: run `make book`")
        pytest.skip("no built book (run `make book`)")
    return page


def test_the_built_book_ships_a_wheel_that_works(tmp_path):
    page = _built_page()
    links = re.findall(r'href="([^"]*' + re.escape(WHEEL) + ')"', page.read_text("utf-8"))
    assert links, "the Get started page links no wheel"
    wheel = (page.parent / links[0]).resolve()
    assert wheel.is_file() and HTML.resolve() in wheel.parents, wheel
    with zipfile.ZipFile(wheel) as z:
        names = set(z.namelist())
        meta = z.read(f"wecode-{wecode.__version__}.dist-info/METADATA").decode()
        z.extractall(tmp_path / "site")
    assert "wecode/__init__.py" in names and "wecode/exercises/grading.py" in names
    assert f"\nVersion: {wecode.__version__}\n" in meta and "Requires-Dist: numpy" in meta
    assert not any("__pycache__" in n or n.endswith(".pyc") for n in names)
    # It imports from its own files (not the checkout's), as an installed copy would.
    done = subprocess.run([sys.executable, "-c", "import wecode, sys; print(wecode.__file__); "
                           "print(wecode.equation_info('3.145').number)"],
                          capture_output=True, text=True, cwd=tmp_path,
                          env=dict(os.environ, PYTHONPATH=str(tmp_path / "site")))
    assert done.returncode == 0, done.stderr
    location, number = done.stdout.split()
    assert pathlib.Path(location).is_relative_to(tmp_path / "site") and number == "3.145"
    # The same files as the wheel of `make wheel`, where there is one.
    made = sorted((ROOT / "_build" / "dist").glob(WHEEL))
    if made:
        with zipfile.ZipFile(made[0]) as z:
            assert set(z.namelist()) == names
