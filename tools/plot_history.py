#!/usr/bin/env python3
"""Plot columns of a grainshock history.csv time series against time.

Usage:
    tools/gs_python tools/plot_history.py history.csv --columns mass,energy \
        --out PNG [--relative]

One subplot per column.  With --relative each column is plotted as the
relative change from its first row, (v - v0)/|v0| (or v - v0 where v0 = 0).
Errors print one line to stderr and exit with status 2.
"""

import argparse
import csv
import os
import sys


sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from gs_cli import ToolArgumentParser, use_scientific_python  # noqa: E402

use_scientific_python()
import numpy as np  # noqa: E402


class GsError(Exception):
    pass


def read_history(path):
    if not os.path.exists(path):
        raise GsError("file not found: %s" % path)
    with open(path, newline="") as fh:
        rows = [r for r in csv.reader(fh) if r and not r[0].lstrip().startswith("#")]
    if not rows:
        raise GsError("%s is empty" % path)
    header = [h.strip() for h in rows[0]]
    body = rows[1:]
    if not body:
        raise GsError("%s has a header but no data rows" % path)
    cols = {}
    for c, name in enumerate(header):
        try:
            cols[name] = np.array([float(r[c]) for r in body], dtype=np.float64)
        except (ValueError, IndexError):
            cols[name] = None  # non-numeric or ragged: unusable
    return header, cols




def column_units(history_path):
    """Units per column from history.columns.csv beside HISTORY_PATH ({} if absent)."""
    path = os.path.join(os.path.dirname(os.path.abspath(history_path)), "history.columns.csv")
    if not os.path.exists(path):
        return {}
    with open(path, newline="") as fh:
        return {row["name"]: row["units"] for row in csv.DictReader(fh)}


def main(argv=None):
    ap = ToolArgumentParser(prog="plot_history", description=__doc__.split("\n\n")[0])
    ap.add_argument("csv", metavar="history.csv")
    ap.add_argument("--columns", default="mass,energy",
                    help="comma-separated column names (default mass,energy)")
    ap.add_argument("--out", required=True, metavar="PNG", help="output image")
    ap.add_argument("--relative", action="store_true",
                    help="plot relative change from the first row")
    args = ap.parse_args(argv)
    try:
        header, cols = read_history(args.csv)
        names = [s.strip() for s in args.columns.split(",") if s.strip()]
        if not names:
            raise GsError("--columns is empty")
        if cols.get("time") is None:
            raise GsError("%s has no numeric 'time' column" % args.csv)
        for name in names:
            if name not in cols:
                raise GsError("unknown column '%s' in %s; available columns: %s"
                              % (name, args.csv, ", ".join(header)))
            if cols[name] is None:
                raise GsError("column '%s' in %s is not numeric on every row" % (name, args.csv))
        try:
            import matplotlib
            matplotlib.use("Agg")
            import matplotlib.pyplot as plt
        except ImportError:
            raise GsError("python module matplotlib not found; "
                          "'apt-get install python3-matplotlib'")
        t = cols["time"]
        units = column_units(args.csv)
        fig, axs = plt.subplots(len(names), 1, sharex=True, squeeze=False,
                                figsize=(7.0, 2.2 * len(names) + 0.6))
        for row, name in enumerate(names):
            v = cols[name]
            label = "%s [%s]" % (name, units[name]) if units.get(name) else name
            if args.relative:
                v0 = v[0]
                if v0 != 0.0:
                    v = (v - v0) / abs(v0)
                    label = "(%s - %s0)/|%s0|" % (name, name, name)
                else:
                    v = v - v0
                    label = "%s - %s0" % (name, name)
            ax = axs[row, 0]
            ax.plot(t, v, lw=1.0, marker="." if t.size <= 200 else None, ms=3)
            ax.set_ylabel(label)
            ax.grid(True, alpha=0.3)
        axs[-1, 0].set_xlabel("time [s]")
        axs[0, 0].set_title(os.path.basename(args.csv))
        fig.tight_layout()
        try:
            fig.savefig(args.out, dpi=120)
        except OSError as exc:
            raise GsError("cannot write %s: %s" % (args.out, exc))
        plt.close(fig)
    except GsError as exc:
        sys.stderr.write("plot_history: error: %s\n" % exc)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
