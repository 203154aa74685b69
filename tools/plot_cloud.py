#!/usr/bin/env python3
"""Plot a 1D particle-cloud run in the style of thesis Figs. 5.3-5.6.

Usage:
    tools/gs_python tools/plot_cloud.py RUN.00001.h5 RUN.00002.h5 ... --out PNG \
        [--edge-alpha A] [--log-alpha] [--xlim X0,X1] [--bins 1,2] [--mark-shock]

One column per file (sorted by time). Row (a): each bin's volume fraction
binN.alpha against x. Row (b): the gas velocity gas.u and each bin's velocity
binN.u against x, the bin velocity drawn only where binN.alpha exceeds the
cloud-edge fraction (--edge-alpha; default the run's output.edge_alpha from
the deck stored in the file, else 5e-5). Bins are labelled with the names
of granular.bins in the stored deck where PyYAML is available.
--mark-shock draws a dashed line at the gas shock (the right-most cell whose
pressure exceeds the pressure at the right end of the domain by 5 %).
Only 1D files. Errors print one line to stderr and exit with status 2.
"""

import argparse
import os
import sys


sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from gs_cli import ToolArgumentParser, use_scientific_python  # noqa: E402

use_scientific_python()
import numpy as np  # noqa: E402
from lineout import GsError, field_names, get_field, open_h5, read_mesh  # noqa: E402


def _deck(f):
    """The resolved deck stored in the file as a dict, or None."""
    # A dataset always (an attribute cannot hold a deck over 64 kB); older
    # files have only the attribute.
    if "deck" in f:
        raw = f["deck"][()]
    elif "deck" in f.attrs:
        raw = f.attrs["deck"]
    else:
        return None
    try:
        import yaml
    except ImportError:
        return None
    if isinstance(raw, bytes):
        raw = raw.decode("utf-8", "replace")
    elif not isinstance(raw, str):
        raw = np.asarray(raw).ravel()[0]
        raw = raw.decode("utf-8", "replace") if isinstance(raw, bytes) else str(raw)
    try:
        d = yaml.safe_load(raw)
    except Exception:  # noqa: BLE001 - a bad deck only loses the labels
        return None
    return d if isinstance(d, dict) else None


def bin_count(f):
    n = 0
    names = set(field_names(f))
    while "bin%d.alpha" % (n + 1) in names:
        n += 1
    return n


def bin_labels(deck, nbins):
    labels = ["bin%d" % (l + 1) for l in range(nbins)]
    try:
        bins = deck["granular"]["bins"]
        for l in range(min(nbins, len(bins))):
            name = bins[l].get("name")
            if name:
                labels[l] = "bin%d %s" % (l + 1, name)
    except (TypeError, KeyError, AttributeError):
        pass
    return labels


def deck_edge_alpha(deck):
    try:
        return float(deck["output"]["edge_alpha"])
    except (TypeError, KeyError, ValueError):
        return None


def field_1d(f, path, name):
    """(x, value) of a 1D file's field, sorted by x."""
    ds = get_field(f, name, path)
    x = np.asarray(f["coordinates"]["x"][...], dtype=np.float64)
    v = np.asarray(ds[...], dtype=np.float64)[:, 0, 0, :]
    if x.shape != v.shape:
        raise GsError("coordinates/x shape %s does not match field %s shape %s" % (x.shape, name, ds.shape))
    x, v = x.ravel(), v.ravel()
    order = np.argsort(x, kind="stable")
    return x[order], v[order]


def shock_position(x, p, rise=0.05):
    """Right-most x where p exceeds the right-end pressure by `rise`, or None."""
    above = np.nonzero(p > p[-1] * (1.0 + rise))[0]
    if above.size == 0 or above[-1] == x.size - 1:
        return None
    i = above[-1]
    return 0.5 * (x[i] + x[i + 1])


def read_run_file(path, bins_wanted):
    with open_h5(path) as f:
        mesh = read_mesh(f)
        if mesh["dim"] != 1:
            raise GsError("%s is a %dD file; plot_cloud plots 1D runs" % (path, mesh["dim"]))
        nb = bin_count(f)
        if nb == 0:
            raise GsError("%s has no particle bins (no bin1.alpha field)" % path)
        bins = list(range(1, nb + 1)) if not bins_wanted else bins_wanted
        for b in bins:
            if b < 1 or b > nb:
                raise GsError("--bins: bin %d not in %s (it has bins 1..%d)" % (b, path, nb))
        deck = _deck(f)
        t = float(np.asarray(f.attrs.get("time", np.nan)).ravel()[0])
        x, ug = field_1d(f, path, "gas.u")
        _, p = field_1d(f, path, "gas.p")
        data = {"t": t, "x": x, "gas.u": ug, "gas.p": p, "bins": bins, "nbins": nb, "deck": deck,
                "path": path}
        for b in bins:
            data["alpha%d" % b] = field_1d(f, path, "bin%d.alpha" % b)[1]
            data["u%d" % b] = field_1d(f, path, "bin%d.u" % b)[1]
    return data




def _pair(text, what):
    try:
        a, b = (float(s) for s in text.split(","))
    except ValueError:
        raise GsError("bad %s value '%s' (expected X0,X1)" % (what, text))
    if not a < b:
        raise GsError("bad %s value '%s' (expected X0 < X1)" % (what, text))
    return a, b


def main(argv=None):
    ap = ToolArgumentParser(prog="plot_cloud", description=__doc__.split("\n\n")[0])
    ap.add_argument("files", nargs="+", metavar="FILE.h5")
    ap.add_argument("--out", required=True, metavar="PNG", help="output image")
    ap.add_argument("--edge-alpha", type=float, default=None,
                    help="volume fraction of the cloud edge: bin velocities are drawn where alpha exceeds it "
                         "(default: the deck's output.edge_alpha, else 5e-5)")
    ap.add_argument("--log-alpha", action="store_true", help="logarithmic volume-fraction axis")
    ap.add_argument("--xlim", default=None, metavar="X0,X1", help="x range [m] (default: the domain)")
    ap.add_argument("--bins", default=None, help="comma-separated bin numbers to plot (default: all)")
    ap.add_argument("--mark-shock", action="store_true", help="dashed line at the gas shock")
    args = ap.parse_args(argv)
    try:
        bins_wanted = None
        if args.bins:
            try:
                bins_wanted = [int(s) for s in args.bins.split(",") if s.strip()]
            except ValueError:
                raise GsError("bad --bins value '%s' (expected e.g. 1,2)" % args.bins)
        xlim = _pair(args.xlim, "--xlim") if args.xlim else None
        if args.edge_alpha is not None and not args.edge_alpha > 0:
            raise GsError("--edge-alpha must be > 0")
        try:
            import matplotlib
            matplotlib.use("Agg")
            import matplotlib.pyplot as plt
        except ImportError:
            raise GsError("python module matplotlib not found; 'apt-get install python3-matplotlib'")

        runs = sorted((read_run_file(p, bins_wanted) for p in args.files), key=lambda r: r["t"])
        nb = runs[0]["nbins"]
        if any(r["nbins"] != nb for r in runs):
            raise GsError("the files have different numbers of bins")
        labels = bin_labels(runs[0]["deck"], nb)
        edge = args.edge_alpha
        if edge is None:
            edge = deck_edge_alpha(runs[0]["deck"]) or 5e-5

        ncol = len(runs)
        fig, axs = plt.subplots(2, ncol, sharex="col", sharey="row", squeeze=False,
                                figsize=(3.4 * ncol + 1.2, 6.4))
        colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
        for c, r in enumerate(runs):
            x = r["x"]
            ax_a, ax_u = axs[0, c], axs[1, c]
            for b in r["bins"]:
                col = colours[(b - 1) % len(colours)]
                a = r["alpha%d" % b]
                ax_a.plot(x, np.where(a > 0, a, np.nan) if args.log_alpha else a, color=col, lw=1.2,
                          label=labels[b - 1])
                u = np.where(a > edge, r["u%d" % b], np.nan)
                ax_u.plot(x, u, color=col, lw=1.6, label=labels[b - 1])
            ax_u.plot(x, r["gas.u"], color="k", lw=0.9, ls="-", label="gas")
            if args.mark_shock:
                xs = shock_position(x, r["gas.p"])
                if xs is not None:
                    for ax in (ax_a, ax_u):
                        ax.axvline(xs, color="0.4", ls="--", lw=0.8)
            ax_a.set_title("t = %.4g us" % (r["t"] * 1e6))
            if args.log_alpha:
                ax_a.set_yscale("log")
                ax_a.axhline(edge, color="0.6", ls=":", lw=0.8)
            ax_u.set_xlabel("x [m]")
            for ax in (ax_a, ax_u):
                ax.grid(True, alpha=0.3)
                if xlim:
                    ax.set_xlim(*xlim)
        if args.log_alpha:
            lo = min(edge * 0.1, 1.0)
            axs[0, 0].set_ylim(bottom=lo)
        axs[0, 0].set_ylabel("(a) volume fraction")
        axs[1, 0].set_ylabel("(b) velocity [m/s]")
        axs[0, 0].legend(fontsize="x-small")
        axs[1, 0].legend(fontsize="x-small")
        fig.suptitle("bin velocities where alpha > %.3g" % edge, fontsize="small")
        fig.tight_layout()
        try:
            fig.savefig(args.out, dpi=110)
        except OSError as exc:
            raise GsError("cannot write %s: %s" % (args.out, exc))
        plt.close(fig)
    except GsError as exc:
        sys.stderr.write("plot_cloud: error: %s\n" % exc)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
