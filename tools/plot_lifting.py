#!/usr/bin/env python3
"""Plot dust-lifting height against distance behind the shock (thesis Fig. 5.10 style).

Usage:
    tools/gs_python tools/plot_lifting.py TABLE.csv[=LABEL] [TABLE.csv[=LABEL] ...] --out PNG \
        [--bins NAME,NAME] [--max-distance M] [--print]

Each TABLE is a NAME.lifting.NNNNN.csv written by a run with output.lifting
(one output time); give several, from several runs, to compare them on one
plot, each with an optional =LABEL. One line per run and bin (colour per
bin, line style per run): the height of the bin's edge above the initial
layer top [cm] against the distance behind the gas shock [m], over the part
behind the shock (distance >= 0). --print writes CSV 'label,bin,distance,height'
of the plotted points. Errors print one line to stderr and exit with status 2.
"""

import csv
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from gs_cli import ToolArgumentParser  # noqa: E402


class GsError(Exception):
    """A user-facing error: printed as one line, exit status 2."""


def read_table(path):
    """(time, {bin: [(distance, height), ...]}) of one lifting table, behind the shock."""
    if not os.path.exists(path):
        raise GsError("file not found: %s" % path)
    try:
        with open(path, newline="") as fh:
            rows = list(csv.reader(fh))
    except (UnicodeDecodeError, csv.Error):
        rows = []  # a binary or malformed file: reported as not a table below
    if not rows or rows[0][:4] != ["time", "shock_x", "x", "distance_behind_shock"]:
        raise GsError("%s is not a lifting table (expected the header time,shock_x,x,distance_behind_shock,...)" % path)
    bins = [h[len("height_"):] for h in rows[0][4:]]
    if not bins:
        raise GsError("%s has no height columns" % path)
    curves = {b: [] for b in bins}
    time = None
    for n, row in enumerate(rows[1:], start=2):
        if len(row) != len(rows[0]):
            raise GsError("%s line %d has %d values, expected %d" % (path, n, len(row), len(rows[0])))
        time = float(row[0])
        if not row[3]:
            continue  # no shock at this time
        distance = float(row[3])
        if distance < 0:
            continue
        for b, h in zip(bins, row[4:]):
            if h:
                curves[b].append((distance, float(h)))
    if all(not c for c in curves.values()):
        raise GsError("%s has no points behind a shock (no shock found at that time?)" % path)
    for c in curves.values():
        c.sort()
    return time, curves


def main(argv=None):
    ap = ToolArgumentParser(prog="plot_lifting", description=__doc__.split("\n\n")[0])
    ap.add_argument("tables", nargs="+", metavar="TABLE.csv[=LABEL]")
    ap.add_argument("--out", required=True, metavar="PNG", help="output image")
    ap.add_argument("--bins", default=None, help="comma-separated bin names (default: all)")
    ap.add_argument("--max-distance", type=float, default=None, metavar="M", help="x-axis limit [m]")
    ap.add_argument("--print", action="store_true", help="write the plotted points as CSV to stdout")
    args = ap.parse_args(argv)
    try:
        runs = []
        for spec in args.tables:
            path, _, label = spec.partition("=")
            time, curves = read_table(path)
            runs.append((label or os.path.basename(os.path.dirname(os.path.abspath(path))), time, curves))
        wanted = args.bins.split(",") if args.bins else None
        if wanted:
            for label, _, curves in runs:
                missing = [b for b in wanted if b not in curves]
                if missing:
                    raise GsError("run '%s' has no bin %s (it has %s)" % (label, ",".join(missing), ",".join(curves)))
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        styles = ["-", "--", ":", "-."]
        fig, ax = plt.subplots(figsize=(7, 4))
        names = wanted or list(runs[0][2])
        colours = {b: "C%d" % i for i, b in enumerate(names)}
        for r, (label, time, curves) in enumerate(runs):
            for b in names:
                pts = [p for p in curves.get(b, []) if args.max_distance is None or p[0] <= args.max_distance]
                if not pts:
                    continue
                ax.plot([p[0] for p in pts], [100 * p[1] for p in pts], styles[r % len(styles)], color=colours.get(b),
                        label="%s, %s (t = %.0f us)" % (label, b, 1e6 * time))
                if args.print:
                    for d, h in pts:
                        print("%s,%s,%.9g,%.9g" % (label, b, d, h))
        ax.set_xlabel("distance behind the shock [m]")
        ax.set_ylabel("lifting height above the layer [cm]")
        ax.axhline(0, color="0.6", lw=0.8)
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(args.out, dpi=120)
    except GsError as exc:
        sys.stderr.write("plot_lifting: error: %s\n" % exc)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
