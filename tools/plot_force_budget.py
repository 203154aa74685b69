#!/usr/bin/env python3
"""Plot each bin's force budget against height at a chosen x (thesis Fig. 5.13-5.14 style).

Usage:
    tools/gs_python tools/plot_force_budget.py FILE.h5 --x X --out PNG \
        [--bins 1,2] [--component y] [--y-max Y] [--print]

FILE.h5 is a snapshot of a 2D or 3D run with output.force_budget: true. Along
the vertical line at x = X (y from the domain's bottom, at the finest cell
size) it draws, per bin, the acceleration its grains get from each term
(drag, lift, archimedes, stress, hindrance, gravity) and their sum, in the
chosen component, against the height. --print writes CSV
'bin,term,y,acceleration' of the plotted points. Errors print one line to
stderr and exit with status 2.
"""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from gs_cli import ToolArgumentParser, use_scientific_python  # noqa: E402

use_scientific_python()
import numpy as np  # noqa: E402
from lineout import GsError, get_field, locate, open_h5, read_mesh, sample_field  # noqa: E402

TERMS = ("drag", "lift", "archimedes", "stress", "hindrance", "gravity")
AXES = {"x": 0, "y": 1, "z": 2}


def bin_count(f):
    names = f["fields"].keys() if "fields" in f else []
    n = 0
    while "bin%d.alpha" % (n + 1) in names:
        n += 1
    return n


def bin_names(f, nbins):
    """The deck's bin names (/bins/names, newline-separated), or bin1, bin2, ..."""
    try:
        raw = f["bins"]["names"][()]
        names = (raw.decode("utf-8", "replace") if isinstance(raw, bytes) else str(raw)).split("\n")
        if len(names) == nbins:
            return names
    except (KeyError, TypeError, ValueError):
        pass
    return ["bin%d" % (b + 1) for b in range(nbins)]


def selected_bins(text, nbins, path):
    """The bin numbers of a --bins list (all when empty), checked against the file's count."""
    if nbins == 0:
        raise GsError("%s has no particle bins" % path)
    try:
        bins = [int(b) for b in text.split(",") if b.strip()] or list(range(1, nbins + 1))
    except ValueError:
        raise GsError("--bins expects bin numbers such as 1,2, got '%s'" % text)
    for b in bins:
        if not 1 <= b <= nbins:
            raise GsError("--bins: no bin %d (the file has bins 1 to %d)" % (b, nbins))
    return bins


def vertical_profile(f, path, x, y_max, fields):
    """Heights and the values of each field along the vertical line at x."""
    mesh = read_mesh(f)
    if mesh["dim"] < 2:
        raise GsError("%s is %dD: the force budget profile needs a 2D or 3D snapshot" % (path, mesh["dim"]))
    lo, hi = mesh["domain_lo"], mesh["domain_hi"]
    if not lo[0] <= x <= hi[0]:
        raise GsError("--x %g is outside the domain along x (%g to %g)" % (x, lo[0], hi[0]))
    top = hi[1] if y_max is None else min(hi[1], y_max)
    if not top > lo[1]:
        raise GsError("--y-max %g is below the domain's bottom (%g)" % (top, lo[1]))
    h = float(np.min(mesh["cell_size"][:, 1]))
    n = max(1, int(round((top - lo[1]) / h)))
    pts = np.tile(0.5 * (lo + hi), (n, 1))
    pts[:, mesh["dim"]:] = 0.0
    pts[:, 0] = x
    pts[:, 1] = lo[1] + (np.arange(n) + 0.5) * (top - lo[1]) / n
    loc = locate(mesh, pts)
    return pts[:, 1], {name: sample_field(get_field(f, name, path), mesh, loc) for name in fields}


def main(argv=None):
    ap = ToolArgumentParser(prog="plot_force_budget", description=__doc__.split("\n\n")[0])
    ap.add_argument("file", metavar="FILE.h5")
    ap.add_argument("--x", type=float, required=True, help="x of the vertical profile [m]")
    ap.add_argument("--out", required=True, metavar="PNG", help="output image")
    ap.add_argument("--bins", default="", help="comma-separated bin numbers (default: all)")
    ap.add_argument("--component", choices=sorted(AXES), default="y",
                    help="acceleration component (default y, the lifting direction)")
    ap.add_argument("--y-max", type=float, default=None, help="top of the profile [m] (default: the domain's)")
    ap.add_argument("--print", action="store_true", help="write the plotted points as CSV to stdout")
    args = ap.parse_args(argv)
    try:
        with open_h5(args.file) as f:
            nbins = bin_count(f)
            bins = selected_bins(args.bins, nbins, args.file)
            probe = "bin%d.accel_drag_%s" % (bins[0], args.component)
            if probe not in f["fields"]:
                raise GsError("%s has no force budget (%s): run with output.force_budget: true"
                              % (args.file, probe))
            fields = ["bin%d.accel_%s_%s" % (b, t, args.component) for b in bins for t in TERMS]
            fields += ["bin%d.alpha" % b for b in bins]
            y, values = vertical_profile(f, args.file, args.x, args.y_max, fields)
            t = float(np.asarray(f.attrs.get("time", np.nan)).ravel()[0])
            names = bin_names(f, nbins)
        if args.print:
            sys.stdout.write("bin,term,y,acceleration\n")
            for b in bins:
                total = np.zeros_like(y)
                for term in TERMS:
                    a = values["bin%d.accel_%s_%s" % (b, term, args.component)]
                    total += a
                    for yy, aa in zip(y, a):
                        sys.stdout.write("%d,%s,%.9g,%.9g\n" % (b, term, yy, aa))
                for yy, aa in zip(y, total):
                    sys.stdout.write("%d,sum,%.9g,%.9g\n" % (b, yy, aa))
        try:
            import matplotlib
            matplotlib.use("Agg")
            import matplotlib.pyplot as plt
        except ImportError:
            raise GsError("python module matplotlib not found; 'apt-get install python3-matplotlib'")
        fig, axs = plt.subplots(1, len(bins), sharey=True, squeeze=False, figsize=(4.2 * len(bins), 5.0))
        for col, b in enumerate(bins):
            ax = axs[0, col]
            total = np.zeros_like(y)
            for term in TERMS:
                a = values["bin%d.accel_%s_%s" % (b, term, args.component)]
                total += a
                ax.plot(a, y, lw=1.0, label=term)
            ax.plot(total, y, "k--", lw=1.2, label="sum")
            ax.set_xscale("symlog", linthresh=1.0)
            ax.set_title("bin %d (%s) at x = %g m, t = %.4g s" % (b, names[b - 1], args.x, t), fontsize="small")
            ax.set_xlabel("acceleration, %s [m/s^2]" % args.component)
            ax.grid(True, alpha=0.3)
        axs[0, 0].set_ylabel("y [m]")
        axs[0, 0].legend(fontsize="small")
        fig.tight_layout()
        try:
            fig.savefig(args.out, dpi=120)
        except OSError as exc:
            raise GsError("cannot write %s: %s" % (args.out, exc))
        plt.close(fig)
    except GsError as exc:
        sys.stderr.write("plot_force_budget: error: %s\n" % exc)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
