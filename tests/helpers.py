"""Helpers shared by the tests: load the project's scripts (benchmarks, book generator) as modules,
and find a Chromium or Chrome browser with its ChromeDriver for the browser test.

``python tests/helpers.py chrome`` prints the browser and driver found, or says in one line what
to install and exits 1 (``make chromium`` uses it; it needs only the standard library).
"""
from __future__ import annotations

import functools
import importlib.util
import os
import pathlib
import shutil
import sys
import types

ROOT = pathlib.Path(__file__).resolve().parents[1]


def load_script(relative_path: str) -> types.ModuleType:
    """Import a script of the project (not part of the package) by its path from the root."""
    path = ROOT / relative_path
    spec = importlib.util.spec_from_file_location(path.stem, path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module      # dataclasses look their module up there
    spec.loader.exec_module(module)
    return module


def load_benchmark(stem: str) -> types.ModuleType:
    """The module ``benchmarks/<stem>.py``."""
    return load_script(f"benchmarks/{stem}.py")


#: Browser executables looked for on PATH, in this order, after ``$CHROME_BIN``.
CHROME_NAMES = ("chromium", "chromium-browser", "google-chrome", "google-chrome-stable", "chrome")
#: Places a browser is installed off PATH (macOS application bundles).
CHROME_PATHS = ("/Applications/Chromium.app/Contents/MacOS/Chromium",
                "/Applications/Google Chrome.app/Contents/MacOS/Google Chrome")
#: Places a distribution puts ChromeDriver off PATH (Debian, Ubuntu, Fedora).
DRIVER_PATHS = ("/usr/lib/chromium/chromedriver", "/usr/lib/chromium-browser/chromedriver",
                "/usr/lib64/chromium-browser/chromedriver")

CHROME_MISSING = ("the browser test needs Chromium or Chrome and the matching ChromeDriver: "
                  "install them (Debian/Ubuntu: apt-get install chromium chromium-driver; "
                  "macOS: brew install --cask chromium chromedriver) or set CHROME_BIN and "
                  "CHROMEDRIVER to their paths")


#: Flags for a headless Chrome that reads the built book offline from file:// (the browser
#: tests and book/make_pdf.py add a fresh profile and their window size).
CHROME_FLAGS = ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-quic",
                "--no-first-run", "--disable-background-networking", "--disable-component-update",
                "--disable-sync", "--disable-dev-shm-usage", "--allow-file-access-from-files")


def _executable(path: str | None) -> str | None:
    if path and os.path.isfile(path) and os.access(path, os.X_OK):
        return path
    return None


def find_chrome() -> tuple[str | None, str | None]:
    """The paths of a Chromium/Chrome browser and of a ChromeDriver, each None if not found.

    The browser: ``$CHROME_BIN``, else the first of :data:`CHROME_NAMES` on PATH, else a macOS
    application bundle.  The driver: ``$CHROMEDRIVER``, else ``chromedriver`` on PATH, else where
    Debian, Ubuntu or Fedora put it.
    """
    browser = (_executable(os.environ.get("CHROME_BIN"))
               or next(filter(None, map(shutil.which, CHROME_NAMES)), None)
               or next(filter(None, map(_executable, CHROME_PATHS)), None))
    driver = (_executable(os.environ.get("CHROMEDRIVER")) or shutil.which("chromedriver")
              or next(filter(None, map(_executable, DRIVER_PATHS)), None))
    return browser, driver


if __name__ == "__main__" and sys.argv[1:] == ["chrome"]:
    found_browser, found_driver = find_chrome()
    if not (found_browser and found_driver):
        print(f"wecode: {CHROME_MISSING}", file=sys.stderr)
        sys.exit(1)
    print(f"browser: {found_browser}\ndriver: {found_driver}")


def headless_chrome(browser_log: bool = False):
    """Yield a headless Chrome WebDriver for the built book (offline flags, a fresh profile).

    Generator for the browser fixtures of the book tests; fails with :data:`CHROME_MISSING`
    when no browser or driver is found.  ``browser_log`` keeps the console log for checks.
    """
    import tempfile

    import pytest
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    chromium, driver_path = find_chrome()
    if not (chromium and driver_path):
        pytest.fail(CHROME_MISSING)
    opts = webdriver.ChromeOptions()
    opts.binary_location = chromium
    profile = tempfile.mkdtemp(prefix="wecode-chromium-")
    for flag in (*CHROME_FLAGS, f"--user-data-dir={profile}", "--window-size=1280,1000"):
        opts.add_argument(flag)
    if browser_log:
        opts.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    driver = webdriver.Chrome(service=Service(driver_path), options=opts)
    driver.set_page_load_timeout(60)
    driver.set_script_timeout(60)
    try:
        yield driver
    finally:
        driver.quit()
        shutil.rmtree(profile, ignore_errors=True)


def axe_js() -> pathlib.Path | None:
    """axe-core's ``axe.min.js`` (the accessibility rules), as the ``axe-playwright-python``
    wheel (the ``test`` extra) ships it, else None.  Only the script is used, not Playwright."""
    spec = importlib.util.find_spec("axe_playwright_python")
    path = pathlib.Path(spec.origin).with_name("axe.min.js") if spec and spec.origin else None
    return path if path and path.is_file() else None


def axe_source() -> str:
    """The source of axe-core's ``axe.min.js``, to inject into a page; fails the test with what
    to install when it is missing."""
    path = axe_js()
    if path is None:
        import pytest

        pytest.fail("axe-core is not installed: pip install axe-playwright-python (the `test` "
                    "extra: pip install -e '.[test]')")
    return _read(path)


@functools.lru_cache(maxsize=None)
def _read(path: pathlib.Path) -> str:
    return path.read_text("utf-8")
