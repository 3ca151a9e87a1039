"""The command-line options and argument types the studies share: a one-line usage error for a
value out of range, not a traceback later."""
import argparse
import os

from .checkpoint_input import fail


def executable(path):
    """argparse type of --tool: a file this user may run (else a one-line usage error)."""
    if not (os.path.isfile(path) and os.access(path, os.X_OK)):
        raise argparse.ArgumentTypeError(f"'{path}' is not an executable file (expected solidus-sph)")
    return path


def positive_int(text):
    """argparse type of counts that must be at least 1 (--cells, --jobs)."""
    try:
        v = int(text)
    except ValueError:
        v = 0
    if v < 1:
        raise argparse.ArgumentTypeError(f"'{text}': expected a whole number >= 1")
    return v


def threads(text):
    """argparse type of --threads: a whole number >= 0 (0: OpenMP's default), as solidus-sph takes."""
    try:
        v = int(text)
    except ValueError:
        v = -1
    if v < 0:
        raise argparse.ArgumentTypeError(f"'{text}': expected a whole number >= 0 (0: OpenMP's default)")
    return v


def study_arguments(description):
    """The options every dam-break study shares: the solidus-sph binary, where its runs and its
    figures go."""
    ap = argparse.ArgumentParser(description=description, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--tool", required=True, type=executable,
                    help="the solidus-sph executable (build/tools/solidus-sph/solidus-sph)")
    ap.add_argument("--out", required=True, help="folder for the runs' checkpoints (created if missing)")
    ap.add_argument("--figures", required=True,
                    help="folder for the charts and their CSV numbers (created if missing; docs/figures updates the docs)")
    return ap


def parse_bands(texts, option, unit):
    """The (from, to) pairs of the FROM:TO texts of `option`, FROM < TO, in `unit`; a wrong one
    stops the study with one line naming the option."""
    try:
        pairs = [tuple(float(v) for v in t.split(":")) for t in texts]
        if any(len(p) != 2 or not p[0] < p[1] for p in pairs):
            raise ValueError
    except ValueError:
        fail(f"{option} {' '.join(texts)}: expected FROM:TO pairs in {unit}, FROM < TO")
    return pairs


def point_and_chart(description, add_point, add_chart, point, chart):
    """The command line of a sweep's study: `point` (one run's row, its options added by
    add_point(parser)) or `chart` (the chart from the rows, add_chart(parser)); runs the one asked for."""
    ap = argparse.ArgumentParser(description=description, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="command", required=True)
    p = sub.add_parser("point", help="one run's result as a one-row CSV")
    p.add_argument("checkpoint")
    p.add_argument("--row", required=True, help="the CSV row to write")
    add_point(p)
    c = sub.add_parser("chart", help="the chart and its CSV from the rows")
    c.add_argument("rows", nargs="+", help="CSV files of rows (a sweep's table)")
    c.add_argument("--figures", required=True, help="folder for the chart and its CSV (created if missing)")
    add_chart(c)
    args = ap.parse_args()
    point(args) if args.command == "point" else chart(args)
