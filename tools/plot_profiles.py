#!/usr/bin/env python3
"""Plot 1D profiles of fields from grainshock HDF5 output files.

Usage:
    tools/gs_python tools/plot_profiles.py FILE.h5 [FILE2.h5 ...] \
        --fields gas.rho,gas.u,gas.p --out PNG [--axis x]

One subplot per field, one line per file (labelled with its time).
1D files: every cell, sorted by x.  2D/3D files: a lineout (cell containing
each point, no interpolation) along the domain centreline parallel to --axis
(default x), sampled at the finest cell spacing along that axis.
Errors print one line to stderr and exit with status 2.
"""

import argparse
import os
import sys


sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from gs_cli import ToolArgumentParser, use_scientific_python  # noqa: E402

use_scientific_python()
import numpy as np  # noqa: E402
from lineout import GsError, get_field, locate, open_h5, read_mesh, sample_field  # noqa: E402

AXES = {"x": 0, "y": 1, "z": 2}


def profile(f, path, name, axis):
    """(coordinate, value) arrays of field `name` along `axis`."""
    mesh = read_mesh(f)
    ds = get_field(f, name, path)
    dim = mesh["dim"]
    a = AXES[axis]
    if a >= dim:
        raise GsError("--axis %s is not an active dimension of %s (dim=%d)" % (axis, path, dim))
    if dim == 1:
        x = np.asarray(f["coordinates"]["x"][...], dtype=np.float64)
        v = np.asarray(ds[...], dtype=np.float64)[:, 0, 0, :]
        if x.shape != v.shape:
            raise GsError("coordinates/x shape %s does not match field %s shape %s"
                          % (x.shape, name, ds.shape))
        x, v = x.ravel(), v.ravel()
        order = np.argsort(x, kind="stable")
        return x[order], v[order]
    lo, hi = mesh["domain_lo"], mesh["domain_hi"]
    h = float(np.min(mesh["cell_size"][:, a]))
    n = max(1, int(round((hi[a] - lo[a]) / h)))
    pts = np.tile(0.5 * (lo + hi), (n, 1))
    pts[:, dim:] = 0.0
    pts[:, a] = lo[a] + (np.arange(n) + 0.5) * (hi[a] - lo[a]) / n
    loc = locate(mesh, pts)
    return pts[:, a], sample_field(ds, mesh, loc)




def field_units(f, name):
    """The field's `units` attribute as text ("" where the file has none)."""
    raw = f["fields"][name].attrs.get("units", b"") if "fields" in f and name in f["fields"] else b""
    return raw.decode("utf-8", "replace") if isinstance(raw, bytes) else str(raw)


def main(argv=None):
    ap = ToolArgumentParser(prog="plot_profiles", description=__doc__.split("\n\n")[0])
    ap.add_argument("files", nargs="+", metavar="FILE.h5")
    ap.add_argument("--fields", default="gas.rho,gas.u,gas.p",
                    help="comma-separated field names (default gas.rho,gas.u,gas.p)")
    ap.add_argument("--out", required=True, metavar="PNG", help="output image")
    ap.add_argument("--axis", choices=sorted(AXES), default="x",
                    help="profile direction for 2D/3D files (default x)")
    args = ap.parse_args(argv)
    fields = [s.strip() for s in args.fields.split(",") if s.strip()]
    try:
        if not fields:
            raise GsError("--fields is empty")
        try:
            import matplotlib
            matplotlib.use("Agg")
            import matplotlib.pyplot as plt
        except ImportError:
            raise GsError("python module matplotlib not found; "
                          "'apt-get install python3-matplotlib'")
        curves = []  # (label, {field: (x, v)})
        units = {}
        for path in args.files:
            with open_h5(path) as f:
                t = float(np.asarray(f.attrs.get("time", np.nan)).ravel()[0])
                data = {name: profile(f, path, name, args.axis) for name in fields}
                for name in fields:
                    units.setdefault(name, field_units(f, name))
            curves.append(("t=%.6g (%s)" % (t, os.path.basename(path)), data))

        fig, axs = plt.subplots(len(fields), 1, sharex=True, squeeze=False,
                                figsize=(7.0, 2.4 * len(fields) + 0.6))
        for row, name in enumerate(fields):
            ax = axs[row, 0]
            for label, data in curves:
                x, v = data[name]
                ax.plot(x, v, marker="." if x.size <= 200 else None, ms=3, lw=1.0, label=label)
            ax.set_ylabel("%s [%s]" % (name, units[name]) if units.get(name) else name)
            ax.grid(True, alpha=0.3)
        axs[0, 0].legend(fontsize="small")
        axs[-1, 0].set_xlabel("%s [m]" % args.axis)
        fig.tight_layout()
        try:
            fig.savefig(args.out, dpi=120)
        except OSError as exc:
            raise GsError("cannot write %s: %s" % (args.out, exc))
        plt.close(fig)
    except GsError as exc:
        sys.stderr.write("plot_profiles: error: %s\n" % exc)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
