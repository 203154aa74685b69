#!/usr/bin/env python3
"""Plot a dust layer behind a shock: each bin's volume fraction over a window (thesis Fig. 5.9 style).

Usage:
    tools/gs_python tools/plot_layer.py RUN.NNNNN.h5 --out PNG [--xlim X0,X1] [--ylim Y0,Y1]
        [--bins 1,2] [--alpha-min A] [--edge-alpha A] [--lifting TABLE.csv[=LABEL] ...]
        [--max-distance M] [--print]

One panel per bin: log10 of binN.alpha at the centres of the snapshot's
finest cells over the window (widened to whole cells; coarser AMR blocks
sampled where they lie), with
the layer edge (--edge-alpha, default 5e-5, the thesis' edge) as a white
contour and the gas shock (the largest x where gas.p along the window's top
exceeds its value at the window's right end by 5 %) as a dashed line. With
--lifting, a last panel draws lifting tables (NAME.lifting.NNNNN.csv, from
one or several runs) as tools/plot_lifting.py does, in mm, up to
--max-distance behind the shock. --print writes CSV
'bin,x,edge_height' of the edge's height in each sampled column (empty
where the bin is absent from it). Only 2D snapshots with bins. Errors print
one line to stderr and exit with status 2.
"""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from gs_cli import ToolArgumentParser, use_scientific_python  # noqa: E402

use_scientific_python()
import numpy as np  # noqa: E402
from lineout import GsError, get_field, locate, open_h5, read_mesh, sample_field  # noqa: E402
import plot_lifting  # noqa: E402
from plot_force_budget import bin_count, bin_names, selected_bins  # noqa: E402


def parse_range(text, opt, lo, hi):
    if text is None:
        return lo, hi
    try:
        a, b = (float(v) for v in text.split(","))
    except ValueError:
        raise GsError("%s expects two numbers A,B, got '%s'" % (opt, text))
    if not a < b:
        raise GsError("%s %s: the first number must be below the second" % (opt, text))
    return a, b


def sample_window(f, path, mesh, xlim, ylim, fields):
    """Cell-centre grid of the finest cell size over the window, and each field on it."""
    h = np.min(mesh["cell_size"][:, :2], axis=0)
    lo = mesh["domain_lo"]
    # The window widened to whole finest cells, so that samples sit at cell centres.
    xlim = (lo[0] + np.floor((xlim[0] - lo[0]) / h[0] + 1e-9) * h[0], lo[0] + np.ceil((xlim[1] - lo[0]) / h[0] - 1e-9) * h[0])
    ylim = (lo[1] + np.floor((ylim[0] - lo[1]) / h[1] + 1e-9) * h[1], lo[1] + np.ceil((ylim[1] - lo[1]) / h[1] - 1e-9) * h[1])
    nx = max(1, int(round((xlim[1] - xlim[0]) / h[0])))
    ny = max(1, int(round((ylim[1] - ylim[0]) / h[1])))
    if nx * ny > 4e6:
        raise GsError("the window holds %d x %d finest cells; narrow --xlim/--ylim" % (nx, ny))
    x = xlim[0] + (np.arange(nx) + 0.5) * (xlim[1] - xlim[0]) / nx
    y = ylim[0] + (np.arange(ny) + 0.5) * (ylim[1] - ylim[0]) / ny
    X, Y = np.meshgrid(x, y)
    pts = np.zeros((X.size, 3))
    pts[:, 0], pts[:, 1] = X.ravel(), Y.ravel()
    loc = locate(mesh, pts)
    return x, y, {n: sample_field(get_field(f, n, path), mesh, loc).reshape(ny, nx) for n in fields}


def shock_x(x, p_top):
    """Largest x where the pressure exceeds its value at the right end by 5 %, or None."""
    above = np.nonzero(p_top > 1.05 * p_top[-1])[0]
    return float(x[above.max()]) if above.size else None


def edge_heights(y, alpha, edge):
    """Per column, the highest cell centre with alpha above edge (nan where none)."""
    out = np.full(alpha.shape[1], np.nan)
    for i in range(alpha.shape[1]):
        j = np.nonzero(alpha[:, i] > edge)[0]
        if j.size:
            out[i] = y[j.max()]
    return out


def main(argv=None):
    ap = ToolArgumentParser(prog="plot_layer", description=__doc__.split("\n\n")[0])
    ap.add_argument("file", metavar="FILE.h5")
    ap.add_argument("--out", required=True, metavar="PNG", help="output image")
    ap.add_argument("--xlim", default=None, metavar="X0,X1", help="window along x [m] (default: the domain)")
    ap.add_argument("--ylim", default=None, metavar="Y0,Y1", help="window along y [m] (default: the domain)")
    ap.add_argument("--bins", default="", help="comma-separated bin numbers (default: all)")
    ap.add_argument("--alpha-min", type=float, default=1e-6, help="lowest volume fraction coloured (default 1e-6)")
    ap.add_argument("--edge-alpha", type=float, default=5e-5, help="layer edge drawn as a contour (default 5e-5)")
    ap.add_argument("--lifting", action="append", default=[], metavar="TABLE.csv[=LABEL]",
                    help="lifting table to draw in a last panel (repeatable)")
    ap.add_argument("--max-distance", type=float, default=None, metavar="M",
                    help="distance behind the shock up to which the lifting panel draws [m]")
    ap.add_argument("--print", action="store_true", help="write the edge height per column as CSV to stdout")
    args = ap.parse_args(argv)
    try:
        if not 0 < args.alpha_min < 1 or not 0 < args.edge_alpha < 1:
            raise GsError("--alpha-min and --edge-alpha must lie between 0 and 1")
        with open_h5(args.file) as f:
            mesh = read_mesh(f)
            if mesh["dim"] != 2:
                raise GsError("%s is %dD: plot_layer draws 2D snapshots" % (args.file, mesh["dim"]))
            nbins = bin_count(f)
            bins = selected_bins(args.bins, nbins, args.file)
            lo, hi = mesh["domain_lo"], mesh["domain_hi"]
            xlim = parse_range(args.xlim, "--xlim", lo[0], hi[0])
            ylim = parse_range(args.ylim, "--ylim", lo[1], hi[1])
            if xlim[1] <= lo[0] or xlim[0] >= hi[0] or ylim[1] <= lo[1] or ylim[0] >= hi[1]:
                raise GsError("the window lies outside the domain (%g to %g by %g to %g)" % (lo[0], hi[0], lo[1], hi[1]))
            xlim = (max(xlim[0], lo[0]), min(xlim[1], hi[0]))
            ylim = (max(ylim[0], lo[1]), min(ylim[1], hi[1]))
            fields = ["bin%d.alpha" % b for b in bins] + ["gas.p"]
            x, y, values = sample_window(f, args.file, mesh, xlim, ylim, fields)
            t = float(np.asarray(f.attrs.get("time", np.nan)).ravel()[0])
            names = bin_names(f, nbins)
        runs = []
        for spec in args.lifting:
            path, _, label = spec.partition("=")
            try:
                time, curves = plot_lifting.read_table(path)
            except plot_lifting.GsError as exc:
                raise GsError(str(exc))
            runs.append((label or os.path.basename(os.path.dirname(os.path.abspath(path))), time, curves))
        xs = shock_x(x, values["gas.p"][-1])
        if args.max_distance is not None and not args.max_distance > 0:
            raise GsError("--max-distance must be positive")
        if args.print:
            sys.stdout.write("bin,x,edge_height\n")
            for b in bins:
                for xx, hh in zip(x, edge_heights(y, values["bin%d.alpha" % b], args.edge_alpha)):
                    sys.stdout.write("%d,%.9g,%s\n" % (b, xx, "" if np.isnan(hh) else "%.9g" % hh))
        try:
            import matplotlib
            matplotlib.use("Agg")
            import matplotlib.pyplot as plt
        except ImportError:
            raise GsError("python module matplotlib not found; 'apt-get install python3-matplotlib'")
        panels = len(bins) + (1 if runs else 0)
        fig, axes = plt.subplots(panels, 1, figsize=(9, 1.9 * panels + 0.6), squeeze=False)
        for ax, b in zip(axes[:, 0], bins):
            a = values["bin%d.alpha" % b]
            img = ax.pcolormesh(x, 100 * y, np.log10(np.maximum(a, args.alpha_min)), shading="nearest",
                                cmap="viridis", vmin=np.log10(args.alpha_min), vmax=0)
            if np.nanmax(a) > args.edge_alpha > np.nanmin(a):
                ax.contour(x, 100 * y, a, levels=[args.edge_alpha], colors="w", linewidths=0.8)
            if xs is not None:
                ax.axvline(xs, color="w", ls="--", lw=0.8)
            ax.set_ylabel("y [cm]")
            ax.set_title("%s: log10 alpha, t = %.0f us" % (names[b - 1], 1e6 * t), fontsize=9)
            fig.colorbar(img, ax=ax, pad=0.01)
        axes[len(bins) - 1, 0].set_xlabel("x [m]")
        if runs:
            ax = axes[-1, 0]
            styles = ["-", "--", ":", "-."]
            for r, (label, time, curves) in enumerate(runs):
                for c, (bname, pts) in enumerate(curves.items()):
                    pts = [p for p in pts if args.max_distance is None or p[0] <= args.max_distance]
                    if pts:
                        ax.plot([p[0] for p in pts], [1e3 * p[1] for p in pts], styles[r % len(styles)],
                                color="C%d" % c, label="%s, %s" % (label, bname))
            ax.axhline(0, color="0.6", lw=0.8)
            ax.set_xlabel("distance behind the shock [m]")
            ax.set_ylabel("edge height [mm]")
            ax.legend(fontsize=7, ncol=2)
        fig.tight_layout()
        fig.savefig(args.out, dpi=110)
    except GsError as exc:
        sys.stderr.write("plot_layer: error: %s\n" % exc)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
