"""The command line: figures to files, equations by number, clear one-line errors.

Most checks call ``wecode.__main__.main`` in the process; a few run the real program
(``python -m wecode``, the ``wecode`` console script) where the behaviour depends on the
process: the exit status, a closed pipe, the absence of a traceback.
"""
import os
import pathlib
import shutil
import subprocess
import sys

import matplotlib
import numpy as np
import pytest

import wecode
from wecode.__main__ import main

matplotlib.use("Agg")
ROOT = pathlib.Path(__file__).resolve().parents[1]


def _run(*args, **kwargs):
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    return subprocess.run([sys.executable, "-m", "wecode", *args], capture_output=True,
                          text=True, check=False, env=env, **kwargs)


@pytest.fixture
def drawn(monkeypatch):
    """The figures that ``main`` saves, as lists of their first axes' line labels."""
    import matplotlib.figure

    saved = []
    original = matplotlib.figure.Figure.savefig

    def savefig(self, *args, **kwargs):
        saved.append([line.get_label() for line in self.axes[0].lines])
        return original(self, *args, **kwargs)

    monkeypatch.setattr(matplotlib.figure.Figure, "savefig", savefig)
    return saved


def test_figure_to_png_svg_pdf(tmp_path, capsys):
    for suffix, magic in ((".png", b"\x89PNG"), (".svg", b"<?xml"), (".pdf", b"%PDF")):
        out = tmp_path / f"fig{suffix}"
        assert main(["figure", "3.33", "-o", str(out)]) == 0
        assert out.read_bytes().startswith(magic)
    assert "Figure 3.33 written" in capsys.readouterr().out


def test_every_registered_figure_draws(tmp_path):
    """Every figure draws, sized for the book's column: no text under 9 pt, and the image as
    saved (cropped to what is drawn) about 5 in wide at most (the browser test checks the
    text's size on a phone from the images of the built book)."""
    import matplotlib.pyplot as plt
    import matplotlib.text

    for number in wecode.figures.available_figures():
        fig = wecode.figures.figure(number)
        assert fig.axes, number
        texts = [t for t in fig.findobj(matplotlib.text.Text)
                 if t.get_visible() and t.get_text().strip()]
        assert min(t.get_fontsize() for t in texts) >= 9.0, number
        renderer = fig.canvas.get_renderer()
        assert fig.get_tightbbox(renderer).width <= 5.25, number
        plt.close(fig)


def _one_line_error(capsys, fragment):
    captured = capsys.readouterr()
    lines = captured.err.strip().splitlines()
    assert len(lines) == 1, captured.err
    assert "Traceback" not in captured.err
    assert fragment in lines[0], lines[0]
    assert lines[0].startswith("python -m wecode: error: ") or lines[0].startswith("wecode: error: ")
    return lines[0]


def test_unknown_figure_and_bad_suffix(tmp_path, capsys):
    assert main(["figure", "9.99", "-o", str(tmp_path / "x.png")]) == 2
    _one_line_error(capsys, "no figure '9.99'")
    assert main(["figure", "3.33", "-o", str(tmp_path / "x.jpg")]) == 2
    _one_line_error(capsys, ".png, .svg or .pdf")


def test_missing_directory_is_a_one_line_error(tmp_path, capsys):
    out = tmp_path / "nonexistent" / "x.png"
    assert main(["figure", "3.33", "-o", str(out)]) == 2
    _one_line_error(capsys, "does not exist")
    assert not out.exists()


def test_unwritable_file_is_a_one_line_error(tmp_path, capsys):
    target = tmp_path / "a-directory.png"
    target.mkdir()                     # savefig cannot write a file over a directory
    assert main(["figure", "3.33", "-o", str(target)]) == 2
    _one_line_error(capsys, f"cannot write {target}")


def test_equation_lookup(capsys):
    assert main(["equation", "3.145"]) == 0
    out = capsys.readouterr().out
    assert "(3.145)" in out and "LaTeX:" in out
    assert "wecode.hawt.drag_and_blade_number.wilson_max_power_coefficient" in out


@pytest.mark.parametrize("number", ["5.1", "3.0", "abc", "4.33c"])
def test_unknown_equation_speaks_of_the_textbook(capsys, number):
    assert main(["equation", number]) == 2
    line = _one_line_error(capsys, f"no equation '{number}'")
    assert "seed" not in line
    assert "of the textbook" in line and "3.110-3.178" in line


def test_list_commands(capsys):
    assert main(["list", "figures"]) == 0
    assert "3.33" in capsys.readouterr().out.split()
    assert main(["list", "figures", "--captions"]) == 0
    assert "number of blades" in capsys.readouterr().out
    assert main(["list", "equations"]) == 0
    out = capsys.readouterr().out
    assert "(3.145)" in out and len(out.splitlines()) == len(wecode.catalogue())


def test_version(capsys):
    with pytest.raises(SystemExit) as exc:
        main(["--version"])
    assert exc.value.code == 0
    assert capsys.readouterr().out.strip().endswith(f"wecode {wecode.__version__}")


@pytest.mark.parametrize("argv0, prog", [("/usr/local/bin/wecode", "wecode"),
                                         (str(ROOT / "wecode" / "__main__.py"),
                                          "python -m wecode")])
def test_program_name_as_invoked(monkeypatch, capsys, argv0, prog):
    monkeypatch.setattr(sys, "argv", [argv0])
    with pytest.raises(SystemExit):
        main(["--help"])
    out = capsys.readouterr().out
    assert out.startswith(f"usage: {prog} ")
    assert f"Run '{prog} COMMAND --help'" in out
    with pytest.raises(SystemExit):
        main(["figure", "--help"])
    assert f"Example: {prog} figure 3.33" in capsys.readouterr().out
    assert main(["equation", "9.9"]) == 2
    assert capsys.readouterr().err.startswith(f"{prog}: error: ")


# ------------------------------------------------------------------ the real program

def test_module_entry_point_runs(tmp_path):
    out = tmp_path / "f.png"
    res = _run("figure", "3.34", "-o", str(out))
    assert res.returncode == 0, res.stderr
    assert out.stat().st_size > 10_000
    res = _run("--version")
    assert res.returncode == 0 and res.stdout.strip() == f"python -m wecode {wecode.__version__}"


def test_user_errors_exit_non_zero_without_traceback(tmp_path):
    # The example: a directory that does not exist.  Then an unknown equation and an
    # out-of-range figure parameter.
    for args, fragment in (
            (["figure", "3.33", "-o", "/nonexistent/x.png"], "/nonexistent does not exist"),
            (["equation", "3.0"], "no equation '3.0'"),
            (["figure", "3.34", "--lift-to-drag", "-5", "-o", str(tmp_path / "x.png")],
             "--lift-to-drag must be")):
        res = _run(*args)
        assert res.returncode == 2, (args, res.stderr)
        assert "Traceback" not in res.stderr
        assert res.stderr.strip().splitlines() == [res.stderr.strip()], res.stderr
        assert fragment in res.stderr
        assert res.stderr.startswith("python -m wecode: error: ")


def test_quiet_on_a_closed_pipe():
    # As in `python -m wecode list equations | head`: the reader is gone before the output is
    # written (deterministic: its end of the pipe is closed before the program starts).
    read_end, write_end = os.pipe()
    os.close(read_end)
    try:
        res = subprocess.run([sys.executable, "-m", "wecode", "list", "equations"],
                             stdout=write_end, stderr=subprocess.PIPE, text=True, check=False,
                             env=dict(os.environ, PYTHONPATH=str(ROOT)))
    finally:
        os.close(write_end)
    assert res.stderr == ""
    assert res.returncode == 1


def test_console_script_uses_its_own_name():
    script = pathlib.Path(sys.executable).with_name("wecode")
    if not script.exists():
        script = shutil.which("wecode")
        if script is None:
            pytest.skip("the wecode console script is not installed")
    res = subprocess.run([str(script), "--help"], capture_output=True, text=True, check=False,
                         env=dict(os.environ, PYTHONPATH=str(ROOT)))
    assert res.returncode == 0, res.stderr
    assert res.stdout.startswith("usage: wecode ")


# ------------------------------------------------------------------ figure parameters

def test_figure_3_33_blades(tmp_path, drawn, capsys):
    assert main(["figure", "3.33", "-o", str(tmp_path / "a.png")]) == 0
    assert main(["figure", "3.33", "--blades", "1", "4", "-o", str(tmp_path / "b.png")]) == 0
    default, custom = drawn
    assert [s for s in default if "blade" in s and "Infinite" not in s] == [
        "3 blades", "2 blades", "1 blade"]
    assert [s for s in custom if "blade" in s and "Infinite" not in s] == ["4 blades", "1 blade"]


def test_figure_3_34_lift_to_drag(tmp_path, drawn, capsys):
    assert main(["figure", "3.34", "-o", str(tmp_path / "a.png")]) == 0
    assert main(["figure", "3.34", "--lift-to-drag", "100", "50", "25", "--blades", "2",
                 "-o", str(tmp_path / "b.png")]) == 0
    default, custom = drawn
    assert [s for s in default if "C_" in s] == [
        "$C_d = 0$", "$C_l/C_d = 100$", "$C_l/C_d = 50$", "$C_l/C_d = 25$"]
    assert [s for s in custom if "C_" in s] == [
        "$C_l/C_d = 100$", "$C_l/C_d = 50$", "$C_l/C_d = 25$"]


@pytest.mark.parametrize("args, fragment", [
    (["3.33", "--blades", "0"], "--blades must be whole numbers >= 1"),
    (["3.33", "--blades", "2", "--lift-to-drag", "50"],
     "figure 3.33 has no parameter --lift-to-drag (figure 3.34 takes it)"),
    (["3.34", "--blades", "2", "3"], "--blades takes one value, got 2"),
    (["3.34", "--lift-to-drag", "0"], "--lift-to-drag must be in (0, inf]"),
    (["3.30", "--blades", "2"], "figure 3.30 has no parameter --blades (figures 3.31, 3.33, 3.34"),
    (["3.31", "--hub-radius", "6"], "--hub-radius must be in [0, 5)"),
    (["3.31", "--n-elements", "0"], "--n-elements must be a whole number >= 1"),
])
def test_bad_figure_parameters(tmp_path, capsys, args, fragment):
    out = tmp_path / "x.png"
    assert main(["figure", *args, "-o", str(out)]) == 2
    _one_line_error(capsys, fragment)
    assert not out.exists()


def test_bad_option_value_type_is_argparse_error(tmp_path, capsys):
    with pytest.raises(SystemExit) as exc:
        main(["figure", "3.33", "--blades", "two", "-o", str(tmp_path / "x.png")])
    assert exc.value.code == 2
    assert "invalid int value: 'two'" in capsys.readouterr().err


def test_figure_functions_validate_their_parameters():
    from wecode.figures import figure_3_31, figure_3_33, figure_3_34

    for func, kwargs, name in ((figure_3_33, {"blades": []}, "blades"),
                               (figure_3_33, {"blades": [2.5]}, "blades"),
                               (figure_3_34, {"lift_to_drag": [np.nan]}, "lift_to_drag"),
                               (figure_3_34, {"lift_to_drag": []}, "lift_to_drag"),
                               (figure_3_34, {"blades": 0}, "blades"),
                               (figure_3_33, {"tsr": [-1.0, 2.0]}, "tsr"),
                               (figure_3_31, {"design_tsr": 0.0}, "design_tsr"),
                               (figure_3_31, {"radius": -1.0}, "radius"),
                               (figure_3_31, {"blades": 1.5}, "blades"),
                               (figure_3_31, {"radius": 4.0, "hub_radius": 4.0}, "hub_radius")):
        with pytest.raises(ValueError, match=f"^{name} "):
            func(**kwargs)


def test_figure_3_31_design_inputs_move_the_peak():
    """A rotor designed for a higher tip speed ratio peaks at a higher one (Section 3.10.2)."""
    import matplotlib.pyplot as plt

    tsr = np.linspace(1.0, 16.0, 61)
    peaks = []
    for design_tsr in (5.0, 10.0):
        fig = wecode.figures.figure_3_31(tsr=tsr, design_tsr=design_tsr, n_elements=10)
        line = fig.axes[0].lines[0]            # the optimum blade, drawn from λ = 0
        x, y = line.get_xdata()[1:], line.get_ydata()[1:]
        peaks.append(x[np.argmax(y)])
        assert f"designed for λ = {design_tsr:g}" in fig.axes[0].get_title()
        plt.close(fig)
    assert peaks[1] > peaks[0] + 2.0, peaks


# ------------------------------------------------------------------ printed figure numbers

def _printed_captions():
    """{figure function name: printed number} from the book's pages: each "**Figure Wn.m.**"
    caption and the `wecode.figures.figure_...()` call of the code cell above it."""
    import re

    found = {}
    for page in (ROOT / "book").rglob("*.md"):
        if "_build" in page.parts:
            continue
        text = page.read_text("utf-8")
        for m in re.finditer(r"\*\*Figure (W\d+\.\d+)\.\*\*", text):
            calls = re.findall(r"wecode\.figures\.(figure_\w+)\(", text[:m.start()])
            found[calls[-1]] = m.group(1)
    return found


def test_printed_numbers_are_the_captions_of_the_pages():
    from wecode.figures import PRINTED, figure_info

    captions = _printed_captions()
    assert len(captions) >= 10
    assert {figure_info(n).function.__name__: w for n, w in PRINTED.items()} == captions
    for name, printed in PRINTED.items():
        assert figure_info(printed) is figure_info(name)
        assert figure_info(printed.lower()) is figure_info(name)


def test_the_figure_command_takes_the_printed_number(tmp_path, drawn, capsys):
    assert main(["figure", "W4.1", "-o", str(tmp_path / "a.png")]) == 0
    assert "Figure W4.1 written to" in capsys.readouterr().out
    assert main(["figure", "4.3-fan-plot", "-o", str(tmp_path / "b.png")]) == 0
    assert drawn[0] == drawn[1] and drawn[0]
    assert main(["list", "figures"]) == 0
    listed = [line.split(" (")[0] for line in capsys.readouterr().out.splitlines()]
    assert "W4.1" in listed and "3.33" in listed and "4.3-fan-plot" not in listed
    assert listed.index("3.38") < listed.index("W3.1") < listed.index("W3.5") < listed.index("4.1")
    assert main(["figure", "W9.9", "-o", str(tmp_path / "c.png")]) == 2
    assert "W4.1" in _one_line_error(capsys, "no figure 'W9.9'")


def test_figures_writes_png_and_svg_for_slides(tmp_path, capsys):
    out = tmp_path / "slides"
    assert main(["figures", "3.33", "W4.1", "-o", str(out), "--dpi", "50"]) == 0
    assert sorted(p.name for p in out.iterdir()) == [
        "figure-3.33.png", "figure-3.33.svg", "figure-W4.1.png", "figure-W4.1.svg"]
    for p in out.glob("*.png"):
        assert p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and p.stat().st_size > 5_000
    for p in out.glob("*.svg"):
        assert "<svg" in p.read_text("utf-8")[:2000]
    assert main(["figures", "9.99", "-o", str(out)]) == 2
    _one_line_error(capsys, "no figure '9.99'")


def test_figures_without_numbers_writes_every_figure(tmp_path, monkeypatch, capsys):
    """Every registered figure, under its printed number (cheap stand-ins for the drawings)."""
    import matplotlib.pyplot as plt

    from wecode._figures import FigureInfo, registered_figures
    from wecode.figures import available_figures, printed_number

    for number, info in list(registered_figures().items()):
        monkeypatch.setitem(registered_figures(), number, FigureInfo(
            number, info.caption, lambda: plt.figure(figsize=(1, 1))))
    assert main(["figures", "-o", str(tmp_path)]) == 0
    names = sorted(p.name for p in tmp_path.iterdir())
    expected = sorted(f"figure-{printed_number(n)}.{s}" for n in available_figures()
                      for s in ("png", "svg"))
    assert names == expected and len(names) == 2 * len(available_figures()) >= 50
    assert "figure-W4.1.svg" in names and not any("fan-plot" in n for n in names)
