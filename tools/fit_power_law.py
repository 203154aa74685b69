#!/usr/bin/env python3
"""Fit R ~ t^n to a history.csv column over a time window; draw log R against log t.

Usage:
    tools/fit_power_law RUN/history.csv [RUN2/history.csv ...] \
        [--column granular_shock_radius] [--t-min T0] [--t-max T1] [--out PNG]

For each file prints `label n A points` (R = A t^n, least squares in log-log
over the rows with t-min <= t <= t-max and a finite, positive value); the
label is the run's directory name. With --out, one log-log plot with every
run and its fit, the style of the thesis' Fig. 6.3. Errors print one line to
stderr and exit with status 2.
"""

import argparse
import csv
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from gs_cli import ToolArgumentParser, use_scientific_python  # noqa: E402

use_scientific_python()
import numpy as np  # noqa: E402


class GsError(Exception):
    pass


def read_series(path, column):
    if not os.path.exists(path):
        raise GsError("file not found: %s" % path)
    with open(path, newline="") as fh:
        rows = [r for r in csv.reader(fh) if r]
    if len(rows) < 2:
        raise GsError("%s has no data rows" % path)
    header = [h.strip() for h in rows[0]]
    for name in ("time", column):
        if name not in header:
            raise GsError("%s has no column '%s' (columns: %s)" % (path, name, ", ".join(header)))
    it, ic = header.index("time"), header.index(column)
    t, r = [], []
    for row in rows[1:]:
        try:
            tv, rv = float(row[it]), float(row[ic])
        except (ValueError, IndexError):
            raise GsError("%s: a row is not numeric: %s" % (path, ",".join(row)))
        t.append(tv)
        r.append(rv)
    return np.array(t), np.array(r)


def fit(t, r, t_min, t_max):
    keep = (t >= t_min) & (t <= t_max) & np.isfinite(r) & (r > 0) & (t > 0)
    if keep.sum() < 3:
        raise GsError("fewer than 3 rows with t in [%g, %g] and a positive value" % (t_min, t_max))
    n, log_a = np.polyfit(np.log(t[keep]), np.log(r[keep]), 1)
    return n, math.exp(log_a), int(keep.sum())


def main(argv):
    p = ToolArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("history", nargs="+", help="history.csv files")
    p.add_argument("--column", default="granular_shock_radius", help="column to fit (default granular_shock_radius)")
    p.add_argument("--t-min", type=float, default=0.0, help="start of the fit window [s]")
    p.add_argument("--t-max", type=float, default=math.inf, help="end of the fit window [s]")
    p.add_argument("--out", help="PNG of log R against log t with the fits")
    a = p.parse_args(argv)
    try:
        if not a.t_max > a.t_min:
            raise GsError("expected --t-max > --t-min")
        runs = []
        for path in a.history:
            t, r = read_series(path, a.column)
            n, amp, count = fit(t, r, a.t_min, a.t_max)
            label = os.path.basename(os.path.dirname(os.path.abspath(path)))
            print("%s n=%.4f A=%.6g points=%d" % (label, n, amp, count))
            runs.append((label, t, r, n, amp))
        if a.out:
            import matplotlib
            matplotlib.use("Agg")
            import matplotlib.pyplot as plt
            fig, ax = plt.subplots(figsize=(6, 4.5))
            for label, t, r, n, amp in runs:
                ok = np.isfinite(r) & (r > 0) & (t > 0)
                line, = ax.loglog(t[ok], r[ok], label="%s (n = %.3f)" % (label, n))
                w = ok & (t >= a.t_min) & (t <= a.t_max)
                ax.loglog(t[w], amp * t[w] ** n, "--", color=line.get_color(), linewidth=0.8)
            ax.set_xlabel("t [s]")
            ax.set_ylabel("%s [m]" % a.column)
            ax.legend(fontsize=8)
            ax.grid(True, which="both", alpha=0.3)
            fig.tight_layout()
            fig.savefig(a.out, dpi=120)
    except GsError as e:
        sys.stderr.write("fit_power_law: error: %s\n" % e)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
