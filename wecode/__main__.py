"""Command line of wecode: the textbook's figures to files, its equations by number.

Examples::

    wecode figure 3.33 -o fig.png                  # png, svg or pdf by suffix
    wecode figure 3.34 --lift-to-drag inf 100 50 25 -o fig.svg
    wecode figure W4.1 -o fan.svg                  # a figure this book adds, as printed
    wecode figures -o slides/                      # every figure, PNG and SVG
    wecode equation 3.145
    wecode list equations
    wecode problem-set 3.12 --seed 7 -o sets/ --key-dir keys/   # a problem set, its key apart
    wecode grade submissions/ -o grades.csv      # a grade sheet from submitted notebooks

(``python -m wecode`` is the same program.)  A mistake in the input (an unknown equation or
figure, a parameter out of range, a file that cannot be written) is reported on one line on
standard error with exit status 2; the program never prints a traceback for it.
"""
from __future__ import annotations

import argparse
import inspect
import os
import pathlib
import sys

# Figure parameters of the command line: option -> (keyword of the figure functions, type,
# help).  An option is accepted for the figures whose function has that keyword; the figure
# function validates the values (ValueError naming the keyword).
_FIGURE_OPTIONS = {
    "--blades": ("blades", int, "number(s) of blades B (Figures 3.31, 3.33, 3.34)"),
    "--lift-to-drag": ("lift_to_drag", float,
                       "lift-to-drag ratio(s) C_l/C_d, 'inf' for no drag (Figure 3.34)"),
    "--design-tsr": ("design_tsr", float, "design tip speed ratio (Figure 3.31)"),
    "--radius": ("radius", float, "rotor radius in m (Figure 3.31)"),
    "--hub-radius": ("hub_radius", float, "hub radius in m (Figure 3.31)"),
    "--n-elements": ("n_elements", int, "number of blade elements (Figure 3.31)"),
}


class UserError(Exception):
    """A mistake in the user's input: reported on one line, exit status 2."""


def _prog() -> str:
    """The program name as invoked: ``wecode`` (console script) or ``python -m wecode``."""
    name = pathlib.Path(sys.argv[0] if sys.argv and sys.argv[0] else "wecode").name
    if name in {"__main__.py", "-c", ""} or name.startswith("python"):
        return "python -m wecode"
    return name.removesuffix(".exe")


def _equation(args) -> int:
    from ._catalogue import equation_info

    try:
        info = equation_info(args.number)
    except (KeyError, ValueError) as exc:
        raise UserError(exc.args[0]) from None
    print(f"Equation ({info.number}), Section {info.section} {info.section_title}")
    if not info.implemented:
        print("not implemented yet")
        return 1
    print(info.title)
    print(f"LaTeX: {info.latex}")
    print(f"implemented by: {info.qualname}")
    return 0


def _figure_kwargs(number: str, function, args) -> dict:
    """Keyword arguments for the figure function from the figure options given."""
    params = inspect.signature(function).parameters
    kwargs = {}
    for option, (keyword, _, _) in _FIGURE_OPTIONS.items():
        values = getattr(args, keyword)
        if values is None:
            continue
        if keyword not in params:
            takers = _figures_taking(keyword)
            raise UserError(f"figure {number} has no parameter {option}"
                            + (f" (figure{'s' if len(takers) > 1 else ''} "
                               f"{', '.join(takers)} take{'' if len(takers) > 1 else 's'} it)"
                               if takers else ""))
        default = params[keyword].default
        single = default is inspect.Parameter.empty or not isinstance(default, (tuple, list))
        if single and len(values) != 1:
            raise UserError(f"figure {number}: {option} takes one value, got {len(values)}")
        kwargs[keyword] = values[0] if single else tuple(values)
    return kwargs


def _figures_taking(keyword: str) -> list[str]:
    from .figures import available_figures, figure_info

    return [n for n in available_figures()
            if keyword in inspect.signature(figure_info(n).function).parameters]


def _figure(args) -> int:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from .figures import figure_info

    try:
        info = figure_info(args.number)
    except KeyError as exc:
        raise UserError(exc.args[0]) from None
    path = pathlib.Path(args.output)
    suffix = path.suffix.lower().lstrip(".")
    if suffix not in {"png", "svg", "pdf"}:
        raise UserError(f"output file must end in .png, .svg or .pdf, got {path.name!r}")
    if not path.parent.is_dir():
        raise UserError(f"cannot write {path}: the directory {path.parent} does not exist")
    if args.dpi <= 0:
        raise UserError(f"--dpi must be a positive number of dots per inch, got {args.dpi}")
    kwargs = _figure_kwargs(info.number, info.function, args)
    try:
        fig = info.function(**kwargs)
    except ValueError as exc:
        message = str(exc)
        for option, (keyword, _, _) in _FIGURE_OPTIONS.items():
            if keyword in kwargs and message.startswith(f"{keyword} "):
                message = option + message[len(keyword):]
        raise UserError(f"figure {info.number}: {message}") from None
    try:
        fig.savefig(path, dpi=args.dpi, bbox_inches="tight")
    except OSError as exc:
        raise UserError(f"cannot write {path}: {exc.strerror or exc}") from None
    finally:
        plt.close(fig)
    from .figures import printed_number
    print(f"Figure {printed_number(info.number)} written to {path}")
    return 0


def _in_print_order(numbers) -> list[str]:
    """Figure numbers by chapter, the textbook's first, then those this book adds (W)."""
    from .figures import printed_number

    def key(number):
        printed = printed_number(number)
        added = printed.startswith("W")
        chapter, _, rest = printed.lstrip("W").partition(".")
        return (int(chapter), added, int(rest) if rest.isdigit() else 0, printed)
    return sorted(numbers, key=key)


def _figures(args) -> int:
    """Every figure (or those named) as PNG and SVG into a folder, for a lecturer's slides."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from .figures import available_figures, figure_info, printed_number

    out = pathlib.Path(args.output)
    if args.dpi <= 0:
        raise UserError(f"--dpi must be a positive number of dots per inch, got {args.dpi}")
    try:
        numbers = [figure_info(n).number for n in args.numbers] if args.numbers else \
            _in_print_order(available_figures())
    except KeyError as exc:
        raise UserError(exc.args[0]) from None
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise UserError(f"cannot write to {out}: {exc.strerror or exc}") from None
    for number in numbers:
        fig = figure_info(number).function()
        stem = out / f"figure-{printed_number(number)}"
        try:
            for suffix in ("png", "svg"):
                fig.savefig(stem.with_name(f"{stem.name}.{suffix}"), dpi=args.dpi,
                            bbox_inches="tight")
        except OSError as exc:
            raise UserError(f"cannot write {stem}: {exc.strerror or exc}") from None
        finally:
            plt.close(fig)
        print(f"Figure {printed_number(number)}: {stem.name}.png, {stem.name}.svg")
    print(f"{len(numbers)} figures written to {out}")
    return 0


def _list(args) -> int:
    from ._catalogue import catalogue
    from .figures import available_figures, figure_info, printed_number

    if args.what == "figures":
        for n in _in_print_order(available_figures()):
            name = printed_number(n) + (f" ({n})" if printed_number(n) != n else "")
            print(f"{name}\t{figure_info(n).caption}" if args.captions else name)
    else:
        for eq in catalogue():
            status = eq.qualname if eq.implemented else "not implemented yet"
            print(f"({eq.number})\t{status}")
    return 0


def _problem_set(args) -> int:
    from .exercises import problem_set
    from .exercises.problem_sets import SECRET_ENV, secret_from_env

    secret = secret_from_env()
    if args.key_dir is not None and secret is None:
        print(f"{_prog()}: warning: {SECRET_ENV} is not set: anyone who knows a seed can "
              "write its answer key (set a secret of your own to salt the seeds)",
              file=sys.stderr)
    written = []
    for seed in args.seed:
        try:
            written.append(problem_set(args.section, seed, args.output, args.key_dir,
                                       secret=secret, self_checks=not args.no_self_checks,
                                       template=args.template))
        except (ValueError, OSError) as exc:
            raise UserError(f"problem-set: {exc}") from None
    for path, key in written:
        print(f"problem set written to {path}")
        if key is not None:
            print(f"answer key written to {key}")
    if args.key_dir is None:
        print("no answer key written (--key-dir DIR writes it to a folder of its own)")
    if secret is not None:
        print(f"the seeds are salted with {SECRET_ENV}: keep it to grade these sets")
    return 0


def _grade(args) -> int:
    from .exercises.grading import grade

    try:
        summary = grade(args.submissions, args.output, timeout=args.timeout,
                        cell_timeout=args.cell_timeout, jobs=args.jobs, section=args.section,
                        hide=args.hide, gradebook=args.gradebook)
    except (ValueError, OSError) as exc:
        raise UserError(f"grade: {exc}") from None
    for line in summary["warnings"]:
        print(f"{_prog()}: warning: {line}", file=sys.stderr)
    print(f"{len(summary['students'])} submissions graded in {summary['seconds']:.1f} s "
          f"(sandbox: {summary['sandbox']})")
    for student, (points, out_of, run) in summary["students"].items():
        print(f"  {student}: {points:g} of {out_of:g}" + ("" if run == "ok" else f"  ({run})"))
    print(f"grade sheet written to {summary['output']}\n"
          f"gradebook (one total per student) written to {summary['gradebook']}")
    return 0


def _parser(prog: str) -> argparse.ArgumentParser:
    from . import __version__

    parser = argparse.ArgumentParser(
        prog=prog, description=__doc__.split("\n\n")[0].strip(),
        epilog=f"Run '{prog} COMMAND --help' for a command's options.")
    parser.add_argument("--version", action="version", version=f"%(prog)s {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    p = sub.add_parser("equation", help="show an equation's title, LaTeX and function",
                       description="Show a numbered equation of the textbook: its section, "
                                   "title, LaTeX and the function that implements it.")
    p.add_argument("number", help="equation number, e.g. 3.145 or 4.33a")
    p.set_defaults(run=_equation)
    p = sub.add_parser("figure", help="draw a figure of the textbook to a file",
                       description="Draw a figure to a file (png, svg or pdf by suffix). "
                                   "The figure options change the inputs the textbook varies; "
                                   "without them the figure is the textbook's.",
                       epilog=f"Example: {prog} figure 3.33 --blades 1 2 3 -o fig.png")
    p.add_argument("number", help="figure number as printed, e.g. 3.33 or W4.1 (see 'list "
                                  "figures')")
    p.add_argument("-o", "--output", required=True, help="output file (.png, .svg or .pdf)")
    p.add_argument("--dpi", type=int, default=150, help="resolution of a png (default 150)")
    g = p.add_argument_group("figure options")
    for option, (keyword, kind, text) in _FIGURE_OPTIONS.items():
        g.add_argument(option, dest=keyword, type=kind, nargs="+", metavar="X", help=text)
    p.set_defaults(run=_figure)
    p = sub.add_parser("figures", help="write every figure (PNG and SVG) into a folder",
                       description="Draw every figure of the book (or those named) as PNG and "
                                   "SVG into a folder, named by the numbers the book prints "
                                   "(figure-3.33.png, figure-W4.1.svg), for a lecturer's slides.",
                       epilog=f"Example: {prog} figures -o slides/figures")
    p.add_argument("numbers", nargs="*", help="figure numbers (default: all)")
    p.add_argument("-o", "--output", required=True, help="directory to write to")
    p.add_argument("--dpi", type=int, default=200, help="resolution of the PNGs (default 200)")
    p.set_defaults(run=_figures)
    p = sub.add_parser("list", help="list equations or figures")
    p.add_argument("what", choices=["equations", "figures"])
    p.add_argument("--captions", action="store_true", help="with the figures' captions")
    p.set_defaults(run=_list)
    p = sub.add_parser("problem-set", help="write a seeded problem set (and its answer key)",
                       description="Write a problem-set notebook for the exercises of a section "
                                   "(numbers from the seed: one per student) and, with "
                                   "--key-dir, its answer key in a folder of its own, both "
                                   "checked by wecode.exercises.check. With the environment "
                                   "variable WECODE_SECRET set, the seeds are salted by it, so "
                                   "that a student who knows a seed cannot write its key.",
                       epilog=f"Example: WECODE_SECRET=... {prog} problem-set 3.12 --seed 17 "
                              "-o sets/student-17 --key-dir keys --no-self-checks")
    p.add_argument("section", help="section, e.g. 3.12, 4.3.2.1 or 4")
    p.add_argument("--seed", type=int, required=True, nargs="+",
                   help="the student's seed (>= 0); several seeds write several sets")
    p.add_argument("-o", "--output", required=True, help="directory of the problem set(s)")
    p.add_argument("--key-dir", help="directory of the answer key(s): a folder of its own, "
                                     "not inside --output (without it no key is written)")
    p.add_argument("--no-self-checks", action="store_true",
                   help="no check cells (a graded problem set: a self-check is a key)")
    p.add_argument("--template", choices=("A", "B"),
                   help="one of the section's two problem sets (default: all its exercises)")
    p.set_defaults(run=_problem_set)
    p = sub.add_parser("grade", help="grade submitted notebooks into a CSV grade sheet",
                       description="Run each submitted notebook in a process of its own (an "
                                   "unprivileged user when run as root, a private copy of that "
                                   "notebook only, a time limit), read its answers "
                                   "(the variables answer_<label>) and grade them with the "
                                   "checks in this process. Writes one row per student, "
                                   "exercise and part, one total per student, and a gradebook "
                                   "CSV (one line per student) for Moodle or Canvas. Problem "
                                   "sets written with WECODE_SECRET need it set.",
                       epilog=f"Example: {prog} grade submissions/ -o grades.csv")
    p.add_argument("submissions", nargs="+",
                   help="submitted notebooks, or folders of them (one per student)")
    p.add_argument("-o", "--output", required=True, help="the grade sheet (.csv)")
    p.add_argument("--gradebook", help="the totals for an LMS (default: <output>-gradebook.csv)")
    p.add_argument("--timeout", type=float, default=120.0,
                   help="seconds a notebook may run in all (default 120)")
    p.add_argument("--cell-timeout", type=float, default=30.0,
                   help="seconds one cell may run (default 30)")
    p.add_argument("--jobs", type=int, default=2, help="notebooks run at once (default 2)")
    p.add_argument("--section", help="grade the exercises of this section (default: the "
                                     "problem set's, or the check cells found)")
    p.add_argument("--hide", action="append", default=[], metavar="DIR",
                   help="a folder the notebooks must not see (the submissions' folders and "
                        "the grade sheet's are hidden already); may be repeated")
    p.set_defaults(run=_grade)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Run the command line; return the exit status (0 success, 2 a mistake in the input)."""
    prog = _prog()
    try:
        args = _parser(prog).parse_args(argv)
        status = args.run(args)
        sys.stdout.flush()
        return status
    except UserError as exc:
        print(f"{prog}: error: {exc}", file=sys.stderr)
        return 2
    except BrokenPipeError:
        # The reader went away (e.g. `| head`): stop quietly.  Point stdout at devnull so that
        # the interpreter's final flush does not fail again.
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return 1
    except KeyboardInterrupt:
        print(f"{prog}: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
