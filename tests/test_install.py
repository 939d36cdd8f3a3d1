"""What a Python user relies on when installing wecode: honest floors, one version, make targets
that need only what they use, a book that builds without make, a browser found wherever it is.

The installed wheel itself is tested by ``tests/test_wheel.py`` (``make test-wheel``), the
floors by running the whole suite at them (``make test-min``).
"""
from __future__ import annotations

import os
import pathlib
import re
import shutil
import subprocess
import sys
import tomllib
import types

import pytest

import wecode
from helpers import CHROME_MISSING, load_script

ROOT = pathlib.Path(__file__).resolve().parents[1]
PYPROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text("utf-8"))


def _requirements(lines) -> dict[str, str]:
    """name -> the rest of each requirement line (``numpy>=1.26`` -> ``numpy: >=1.26``)."""
    out = {}
    for line in lines:
        line = line.split("#", 1)[0].strip()
        if line:
            m = re.fullmatch(r"([A-Za-z0-9_.-]+)\s*(.*)", line)
            out[m.group(1).lower()] = m.group(2).replace(" ", "")
    return out


def test_minimum_pins_are_the_stated_floors():
    floors = _requirements(PYPROJECT["project"]["dependencies"])
    pins = _requirements((ROOT / "requirements" / "minimum.txt").read_text("utf-8").splitlines())
    assert set(pins) == set(floors), "requirements/minimum.txt must pin every runtime dependency"
    for name, spec in floors.items():
        assert re.fullmatch(r">=[0-9][0-9.]*", spec), f"{name}: the floor must be a plain >=X"
        floor = spec[2:]
        pin = pins[name]
        assert pin.startswith("=="), f"{name}: minimum.txt must pin with =="
        # 1.26 is met exactly by 1.26.0: the pin is the floor, padded with zeros.
        assert pin[2:].split(".")[:len(floor.split("."))] == floor.split("."), (name, pin, floor)
        assert all(p == "0" for p in pin[2:].split(".")[len(floor.split(".")):]), (name, pin)


def test_no_newer_than_floor_numpy_api():
    # np.trapezoid (numpy >= 2.0) broke the stated floor once; scipy.integrate.trapezoid is the
    # one to use.  Other numpy-2-only names are listed with it.
    numpy2_only = re.compile(r"\bnp\.(trapezoid|cumulative_sum|cumulative_prod|unique_values|"
                             r"unique_counts|unique_inverse|unique_all|vecdot|matrix_transpose|"
                             r"permute_dims|concat|isdtype|astype|bitwise_count)\b")
    found = [f"{p.relative_to(ROOT)}:{i}" for p in sorted((ROOT / "wecode").rglob("*.py"))
             for i, line in enumerate(p.read_text("utf-8").splitlines(), 1)
             if numpy2_only.search(line)]
    assert not found, f"numpy >= 2 only APIs (floor is numpy 1.26): {found}"


def test_the_version_is_written_once():
    project = PYPROJECT["project"]
    assert "version" not in project and "version" in project["dynamic"]
    assert PYPROJECT["tool"]["setuptools"]["dynamic"]["version"] == {"attr": "wecode.__version__"}
    init = (ROOT / "wecode" / "__init__.py").read_text("utf-8")
    assert len(re.findall(r"^__version__\s*=", init, re.M)) == 1
    assert re.fullmatch(r"\d+\.\d+\.\d+", wecode.__version__)
    citation = (ROOT / "CITATION.cff").read_text("utf-8")
    assert re.search(rf"^version: {re.escape(wecode.__version__)}$", citation, re.M), \
        "CITATION.cff states another version"
    assert f"## {wecode.__version__}" in (ROOT / "CHANGELOG.md").read_text("utf-8")


def test_metadata_tools_look_for():
    project = PYPROJECT["project"]
    classifiers = set(project["classifiers"])
    low = re.fullmatch(r">=3\.(\d+)", project["requires-python"]).group(1)
    assert f"Programming Language :: Python :: 3.{low}" in classifiers
    assert {"Intended Audience :: Education", "Intended Audience :: Science/Research",
            "Topic :: Scientific/Engineering"} <= classifiers
    assert project["authors"] and project["keywords"]
    for pattern in project["license-files"]:
        assert list(ROOT.glob(pattern)), f"license-files entry {pattern!r} matches nothing"
    notice = " ".join((ROOT / "NOTICE").read_text("utf-8").split())
    assert "Apache License, Version 2.0" in notice and "old-NWTC/FAST" in notice
    assert "Apache License" in (ROOT / "LICENSES" / "Apache-2.0.txt").read_text("utf-8")
    citation = (ROOT / "CITATION.cff").read_text("utf-8")
    assert "cff-version: 1.2.0" in citation and "10.1002/9781119994367" in citation


def test_no_yaml_dependency_and_rotor_facts_from_toml():
    extras = PYPROJECT["project"]["optional-dependencies"]
    every = PYPROJECT["project"]["dependencies"] + [r for v in extras.values() for r in v]
    assert not [r for r in every if r.lower().startswith("pyyaml")]
    assert not list((ROOT / "wecode").rglob("*.yaml"))
    text = (ROOT / "wecode" / "data" / "nrel_phase_vi" / "rotor.toml").read_text("utf-8")
    assert wecode.hawt.nrel_phase_vi_facts() == tomllib.loads(text)
    facts = wecode.hawt.nrel_phase_vi_facts()
    assert isinstance(facts["blades"], int) and isinstance(facts["tip_radius_m"], float)
    # The derived tip pitch is the sum of the two file values it is derived from.
    assert facts["tip_pitch_deg"] == pytest.approx(facts["blade_pitch_deg"]
                                                   + facts["tip_twist_deg"])


# ---- Equation._repr_latex_ --------------------------------------------------------------


def test_equation_renders_as_latex_in_a_notebook():
    formatters = pytest.importorskip("IPython.core.formatters")
    info = wecode.equation_info("3.145")
    latex = formatters.DisplayFormatter().format(info)[0]["text/latex"]
    assert latex == f"$$ {info.latex} \\tag{{3.145}} $$"
    assert latex.count("{") == latex.count("}")


def test_registered_functions_are_not_wrapped():
    # The registry is metadata: the function registered for a number is the one defined in the
    # module (no wrapper), and it says which numbers it implements.
    for e in wecode.catalogue():
        if e.implemented:
            f = e.function
            assert not hasattr(f, "__wrapped__"), e.number
            assert not hasattr(f, "_repr_latex_"), e.number
            assert e.number in f.__wecode_equations__
            assert e.kernel is not None


def test_an_unimplemented_equation_has_no_latex():
    missing = [e for e in wecode.catalogue() if not e.implemented]
    if not missing:
        missing = [wecode.Equation("3.145", "3.12", "title")]
    assert missing[0]._repr_latex_() is None


# ---- make targets -------------------------------------------------------------------------


def _tracked() -> set[str]:
    try:
        done = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, capture_output=True,
                              check=True)
    except (OSError, subprocess.CalledProcessError):
        pytest.skip("not a git checkout")
    return {p for p in done.stdout.decode().split("\0") if p}


def _make_n(target: str) -> str:
    if shutil.which("make") is None:
        pytest.skip("no make")
    done = subprocess.run(["make", "-n", "-B", target, "VENV=/nonexistent-venv"], cwd=ROOT,
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    return done.stdout


@pytest.mark.parametrize("target", ["unit", "notebooks", "install", "book"])
def test_no_target_needs_node_or_npm(target):
    # KaTeX and axe-core come from PyPI (the book and test extras): nothing runs npm or node
    assert not re.search(r"\b(npm|node|npx)\b", _make_n(target))
    assert not re.search(r"\b(npm|node|npx)\b", (ROOT / "Makefile").read_text("utf-8"))


def test_no_rule_deletes_a_tracked_file():
    tracked = _tracked()
    makefile = (ROOT / "Makefile").read_text("utf-8")
    variables = dict(re.findall(r"^([A-Z_]+)\s*[:?]?=\s*(\S+)\s*$", makefile, re.M))
    deleted = []
    for args in re.findall(r"\brm\s+-r?f\s+([^;&|\n\\]+)", makefile):
        for word in args.split():
            word = re.sub(r"\$\((\w+)\)", lambda m: variables.get(m.group(1), ""), word)
            word = word.rstrip("/")
            if word and any(t == word or t.startswith(word + "/") for t in tracked):
                deleted.append(word)
    assert not deleted, f"make rules delete tracked files: {deleted}"


# ---- the browser ------------------------------------------------------------------------


def _fake_executable(folder: pathlib.Path, name: str) -> pathlib.Path:
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / name
    path.write_text("#!/bin/sh\nexit 0\n")
    path.chmod(0o755)
    return path


@pytest.fixture
def no_browser(monkeypatch, tmp_path):
    import helpers

    monkeypatch.setenv("PATH", str(tmp_path / "empty"))
    monkeypatch.delenv("CHROME_BIN", raising=False)
    monkeypatch.delenv("CHROMEDRIVER", raising=False)
    monkeypatch.setattr(helpers, "CHROME_PATHS", ())
    monkeypatch.setattr(helpers, "DRIVER_PATHS", ())
    return helpers


def test_no_browser_found_says_what_to_install(no_browser):
    assert no_browser.find_chrome() == (None, None)
    assert "apt-get install chromium chromium-driver" in CHROME_MISSING
    assert "CHROME_BIN" in CHROME_MISSING and "\n" not in CHROME_MISSING


@pytest.mark.parametrize("name", ["chromium", "chromium-browser", "google-chrome"])
def test_browser_found_on_path_under_any_name(no_browser, monkeypatch, tmp_path, name):
    browser = _fake_executable(tmp_path / "bin", name)
    driver = _fake_executable(tmp_path / "bin", "chromedriver")
    monkeypatch.setenv("PATH", str(tmp_path / "bin"))
    assert no_browser.find_chrome() == (str(browser), str(driver))


def test_chrome_bin_and_chromedriver_win(no_browser, monkeypatch, tmp_path):
    _fake_executable(tmp_path / "bin", "chromium")
    _fake_executable(tmp_path / "bin", "chromedriver")
    monkeypatch.setenv("PATH", str(tmp_path / "bin"))
    browser = _fake_executable(tmp_path / "opt", "my-chrome")
    driver = _fake_executable(tmp_path / "opt", "my-driver")
    monkeypatch.setenv("CHROME_BIN", str(browser))
    monkeypatch.setenv("CHROMEDRIVER", str(driver))
    assert no_browser.find_chrome() == (str(browser), str(driver))


def test_driver_found_where_the_distribution_puts_it(no_browser, monkeypatch, tmp_path):
    browser = _fake_executable(tmp_path / "bin", "chromium")
    monkeypatch.setenv("PATH", str(tmp_path / "bin"))
    driver = _fake_executable(tmp_path / "usr/lib/chromium", "chromedriver")
    monkeypatch.setattr(no_browser, "DRIVER_PATHS", (str(driver),))
    assert no_browser.find_chrome() == (str(browser), str(driver))


def test_helper_script_exits_with_the_one_line(tmp_path):
    # `make chromium` runs this; with nothing on PATH no browser is found (a driver may be,
    # where a distribution puts it).
    done = subprocess.run([sys.executable, "tests/helpers.py", "chrome"], cwd=ROOT,
                          env={"PATH": str(tmp_path), "HOME": str(tmp_path)},
                          capture_output=True, text=True)
    if done.returncode == 0:   # a browser in a macOS application bundle
        assert "browser:" in done.stdout
    else:
        assert done.returncode == 1 and done.stderr.strip() == f"wecode: {CHROME_MISSING}"


# ---- the book without make ---------------------------------------------------------------


def _book_extension():
    pytest.importorskip("sphinx")
    return load_script("book/_ext/wecode_book.py")


def _fake_app(srcdir: pathlib.Path):
    config = types.SimpleNamespace(html_static_path=["book/_static"])
    return types.SimpleNamespace(srcdir=str(srcdir), confdir=str(srcdir), config=config), config


def test_book_without_static_folder_drops_it(tmp_path):
    ext = _book_extension()
    app, config = _fake_app(tmp_path)
    ext._static_path(app, config)
    assert config.html_static_path == []


def test_book_without_katex_from_pypi_says_how_to_install_it(monkeypatch):
    errors = pytest.importorskip("sphinx.errors")
    monkeypatch.setitem(sys.modules, "quickjs", None)         # `import quickjs` fails
    monkeypatch.setitem(sys.modules, "wecode_math", None)     # put back afterwards
    with pytest.raises(errors.ExtensionError, match=r"KaTeX from PyPI .*pip install '\.\[book\]'"):
        load_script("book/_ext/wecode_math.py")


def test_the_generated_pages_come_from_the_builder_hook(monkeypatch):
    ext = _book_extension()
    events = {}
    app = types.SimpleNamespace(connect=lambda event, f, **kw: events.setdefault(event, f),
                                add_node=lambda *a, **kw: None,
                                add_directive=lambda *a, **kw: None)
    ext.setup(app)
    assert events["builder-inited"] is ext._generate_pages
    assert events["config-inited"] is ext._static_path
    pages = load_script("book/generate_pages.py")
    # main() writes only what changed, and says what it wrote.
    written = []
    monkeypatch.setattr(pathlib.Path, "write_text",
                        lambda self, text, **kw: written.append((self.name, text)))
    monkeypatch.setattr(pathlib.Path, "is_file", lambda self: False)
    names = [p.name for p in pages.main()]
    assert {"equation_index.md", "errata.md"} <= set(names)
    texts = dict(written)
    assert "\n# Equation index" in "\n" + texts["equation_index.md"]
    assert "\n# Errata" in "\n" + texts["errata.md"]


def test_download_button_is_off_for_the_theme():
    config = (ROOT / "_config.yml").read_text("utf-8")
    sphinx = config[config.index("\nsphinx:"):]
    assert re.search(r"^  recursive_update: true", sphinx, re.M)
    assert re.search(r"^    html_theme_options:\n      use_download_button: false", sphinx, re.M)
    built = ROOT / "_build" / "html" / "book" / "intro.html"
    if built.exists() and os.environ.get("WECODE_REQUIRE_BOOK") == "1":
        assert "download-source-button" not in built.read_text("utf-8")
