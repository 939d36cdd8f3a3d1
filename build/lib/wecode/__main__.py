"""Command line: ``python -m wecode figure 3.33 -o fig.png`` and ``python -m wecode equation 3.145``."""
from __future__ import annotations

import argparse
import sys


def _equation(args) -> int:
    from ._registry import equation_info

    try:
        info = equation_info(args.number)
    except KeyError as exc:
        print(f"wecode: {exc.args[0]}", file=sys.stderr)
        return 2
    print(f"Equation ({info.number}), Section {info.section} {info.section_title}")
    if not info.implemented:
        print("not implemented yet")
        return 1
    print(info.title)
    print(f"LaTeX: {info.latex}")
    print(f"implemented by: {info.qualname}")
    return 0


def _figure(args) -> int:
    import matplotlib

    matplotlib.use("Agg")
    from ._figures import figure_info, save_figure

    try:
        info = figure_info(args.number)
        path = save_figure(args.number, args.output, dpi=args.dpi)
    except (KeyError, ValueError) as exc:
        print(f"wecode: {exc.args[0]}", file=sys.stderr)
        return 2
    print(f"Figure {info.number} written to {path}")
    return 0


def _list(args) -> int:
    from ._figures import available_figures
    from ._registry import catalogue

    if args.what == "figures":
        for n in available_figures():
            print(n)
    else:
        for eq in catalogue():
            status = eq.qualname if eq.implemented else "not implemented yet"
            print(f"({eq.number})\t{status}")
    return 0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m wecode", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    p = sub.add_parser("equation", help="show an equation's title, LaTeX and function")
    p.add_argument("number", help="equation number, e.g. 3.145 or 4.33a")
    p.set_defaults(run=_equation)
    p = sub.add_parser("figure", help="draw a figure of the book to a file")
    p.add_argument("number", help="figure number, e.g. 3.33")
    p.add_argument("-o", "--output", required=True, help="output file (.png, .svg or .pdf)")
    p.add_argument("--dpi", type=int, default=150)
    p.set_defaults(run=_figure)
    p = sub.add_parser("list", help="list equations or figures")
    p.add_argument("what", choices=["equations", "figures"])
    p.set_defaults(run=_list)
    args = parser.parse_args(argv)
    return args.run(args)


if __name__ == "__main__":
    sys.exit(main())
