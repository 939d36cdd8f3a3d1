"""The built wheel and sdist, installed and run the way a user gets them, not the checkout.

``make test-wheel`` (part of ``make test``) builds ``_build/dist/wecode-*.tar.gz`` and the wheel
from that sdist (``python -m build``), installs the wheel into ``.venv-wheel`` (a virtual
environment that never sees the checkout) and runs these tests with ``WECODE_REQUIRE_WHEEL=1``.
Every command of the wheel runs from a temporary directory outside the checkout, without
``PYTHONPATH``, so a file missing from the wheel fails here even though the checkout has it.
Outside ``make test`` and ``make test-wheel`` the tests are skipped.
"""
from __future__ import annotations

import os
import pathlib
import subprocess
import sys
import tarfile
import zipfile

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
DIST = ROOT / "_build" / "dist"
WHEEL_VENV = pathlib.Path(os.environ.get("WECODE_WHEEL_VENV", ROOT / ".venv-wheel"))
BIN = WHEEL_VENV / ("Scripts" if sys.platform == "win32" else "bin")

#: Tracked files an sdist need not hold (CI and git plumbing).
NOT_IN_SDIST = (".ci/", ".gitignore", ".gitattributes", ".github/")


def _built(pattern: str) -> pathlib.Path | None:
    found = sorted(DIST.glob(pattern))
    return found[-1] if len(found) == 1 else None


WHEEL = _built("wecode-*.whl")
SDIST = _built("wecode-*.tar.gz")


@pytest.fixture(scope="module", autouse=True)
def _built_and_installed():
    # Only right after `make wheel`: a wheel left from an earlier build may be stale.
    if os.environ.get("WECODE_REQUIRE_WHEEL") != "1":
        pytest.skip("tests the freshly built wheel: run `make test-wheel` (or `make test`)")
    if not (WHEEL and SDIST and (BIN / "wecode").exists()):
        pytest.fail(f"no single wheel and sdist in {DIST} installed into {WHEEL_VENV}: "
                    "run `make test-wheel`")


def _clean_env() -> dict[str, str]:
    env = {k: v for k, v in os.environ.items()
           if k not in ("PYTHONPATH", "PYTHONHOME", "VIRTUAL_ENV", "PYTHONSTARTUP")}
    env["MPLBACKEND"] = "Agg"
    return env


def _run(args: list[str], cwd: pathlib.Path) -> str:
    done = subprocess.run(args, cwd=cwd, env=_clean_env(), capture_output=True, text=True,
                          timeout=300)
    assert done.returncode == 0, f"{args} failed:\n{done.stdout}\n{done.stderr}"
    return done.stdout


#: One run of the wheel's Python (importing wecode costs seconds): what the tests below check.
_SMOKE = """
import importlib.metadata, json, pathlib
import numpy as np
import wecode

facts = wecode.hawt.nrel_phase_vi_facts()
rotor = wecode.hawt.nrel_phase_vi()
measured = wecode.hawt.nrel_phase_vi_measured()
sandia = wecode.vawt.sandia_5m_darrieus()
print(json.dumps({
    "location": str(pathlib.Path(wecode.__file__).resolve()),
    "version": wecode.__version__,
    "metadata_version": importlib.metadata.version("wecode"),
    "blades": facts["blades"], "tip_radius_m": facts["tip_radius_m"],
    "torque_7": float(rotor.torque(np.array([7.0]), facts["rotor_speed_rpm"])[0]),
    "measured_7": float(measured["torque_Nm"].iloc[0]),
    "sandia_rows": len(sandia.tsr), "sandia_cp_max": float(sandia.cp.max()),
}))
"""


@pytest.fixture(scope="module")
def smoke(tmp_path_factory):
    import json

    out = _run([str(BIN / "python"), "-c", _SMOKE], tmp_path_factory.mktemp("outside"))
    return json.loads(out)


def test_the_wheel_is_what_gets_imported(smoke):
    location = pathlib.Path(smoke["location"])
    assert location.is_relative_to(WHEEL_VENV.resolve()) and "site-packages" in location.parts
    assert not location.is_relative_to((ROOT / "wecode").resolve()), location
    # Single-sourced: the module, the installed metadata and the wheel's name agree.
    assert smoke["version"] == smoke["metadata_version"]
    assert WHEEL.name.startswith(f"wecode-{smoke['version']}-")


def test_package_data_from_the_wheel(smoke):
    assert (smoke["blades"], smoke["tip_radius_m"], smoke["sandia_rows"]) == (2, 5.029, 28)
    # The packaged FAST model against the packaged Ames measurement at 7 m/s (Sequence S).
    assert smoke["torque_7"] == pytest.approx(smoke["measured_7"], rel=0.1)
    assert 0.3 < smoke["sandia_cp_max"] < 0.5


def test_console_script_draws_a_figure(tmp_path):
    out = _run([str(BIN / "wecode"), "figure", "3.33", "-o", "fig.png"], tmp_path)
    assert "Figure 3.33 written" in out
    assert (tmp_path / "fig.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def _tracked(prefix: str = "") -> list[str]:
    try:
        done = subprocess.run(["git", "ls-files", "-z", "--", prefix or "."], cwd=ROOT,
                              capture_output=True, check=True)
    except (OSError, subprocess.CalledProcessError):
        pytest.skip("not a git checkout")
    return [p for p in done.stdout.decode().split("\0") if p]


def test_the_wheel_holds_every_file_of_the_package():
    with zipfile.ZipFile(WHEEL) as whl:
        names = set(whl.namelist())
    missing = [p for p in _tracked("wecode") if p not in names]
    assert not missing, f"tracked package files missing from {WHEEL.name}: {missing}"
    dist_info = {n.split("/", 1)[1] for n in names if n.split("/")[0].endswith(".dist-info")}
    assert {"licenses/LICENSE", "licenses/NOTICE", "entry_points.txt"} <= dist_info


def test_the_sdist_is_the_whole_source():
    with tarfile.open(SDIST) as sdist:
        names = {n.split("/", 1)[1] for n in sdist.getnames() if "/" in n}
    missing = [p for p in _tracked() if not p.startswith(NOT_IN_SDIST) and p not in names]
    assert not missing, f"tracked files missing from {SDIST.name}: {missing}"
    # what the build writes into the source tree is not source (the Equation index and Errata
    # pages are tracked directive pages now; the API pages and KaTeX's files are generated)
    generated = {n for n in names if (n.startswith("book/api/") and n.endswith(".rst"))
                 or n.startswith("book/_static/katex/")}
    assert not generated, f"generated files in the sdist: {sorted(generated)[:5]}"
