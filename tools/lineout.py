#!/usr/bin/env python3
"""Sample a field of a grainshock HDF5 output file along a straight line.

Usage:
    tools/lineout FILE.h5 FIELD --from X0[,Y0[,Z0]] --to X1[,Y1[,Z1]] --n N

Prints CSV ``s,x,y,z,value`` with N rows at points evenly spaced from the
start to the end point inclusive (N=1 gives only the start point).  Each point
takes the value of the cell that contains it (no interpolation): the block
whose [lower, upper) box contains the point in the active dimensions (a
block's upper face counts as inside where it lies on the domain's upper
boundary, so the domain end point works), then cell index
floor((p - lower) / cell_size), clamped to the block.  Missing coordinates
default to 0; coordinates of unused dimensions (beyond the file's ``dim``) are
ignored for the lookup.  ``s`` is the distance from the start point.

Errors print one line to stderr and exit with status 2.

This module is also imported by plot_profiles.py (read_mesh, locate,
sample_field, GsError).
"""

import argparse
import math
import os
import sys


sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from gs_cli import ToolArgumentParser, use_scientific_python  # noqa: E402

use_scientific_python()
import numpy as np  # noqa: E402

try:
    import h5py
except ImportError:  # pragma: no cover - gs_python guarantees h5py
    sys.stderr.write(
        "lineout: error: python module h5py not found; run via tools/gs_python "
        "or 'apt-get install python3-h5py python3-matplotlib'\n")
    sys.exit(2)


class GsError(Exception):
    """A user-facing error: printed as one line, exit status 2."""


def _attr_int(attrs, name, default=None):
    if name not in attrs:
        if default is None:
            raise GsError("missing root attribute '%s'" % name)
        return default
    return int(np.asarray(attrs[name]).ravel()[0])


def open_h5(path):
    if not os.path.exists(path):
        raise GsError("file not found: %s" % path)
    if path.endswith(".tmp"):
        # grainshock writes each file under this name first; one still here
        # is from a write that never finished.
        raise GsError("%s is the temporary of an unfinished write; use the final .h5 files" % path)
    try:
        return h5py.File(path, "r")
    except OSError as exc:
        raise GsError("cannot open %s as HDF5: %s" % (path, exc))


def field_names(f):
    if "fields" not in f:
        return []
    return sorted(f["fields"].keys())


def get_field(f, name, path="file"):
    names = field_names(f)
    if name not in names:
        raise GsError("unknown field '%s' in %s; available fields: %s"
                      % (name, path, ", ".join(names) if names else "(none)"))
    return f["fields"][name]


def read_mesh(f):
    """Block geometry as numpy arrays.

    Returns a dict with dim, lower/upper/cell_size (nblocks,3), level
    (nblocks,), ncell (3,) int [nx, ny, nz], domain_lo/domain_hi (3,).
    """
    try:
        blocks = f["blocks"]
        lower = np.asarray(blocks["lower"][...], dtype=np.float64).reshape(-1, 3)
        upper = np.asarray(blocks["upper"][...], dtype=np.float64).reshape(-1, 3)
    except KeyError as exc:
        raise GsError("not a grainshock output file (missing %s)" % exc)
    nblocks = lower.shape[0]
    if nblocks == 0:
        raise GsError("file contains no blocks")
    dim = _attr_int(f.attrs, "dim", 3)
    if dim not in (1, 2, 3):
        raise GsError("bad root attribute dim=%d" % dim)
    if "block_cells" in f.attrs:
        ncell = np.asarray(f.attrs["block_cells"], dtype=np.int64).ravel()
        if ncell.size != 3:
            raise GsError("root attribute block_cells must have 3 entries")
    else:  # infer from any field's shape (nblocks, nz, ny, nx)
        names = field_names(f)
        if not names:
            raise GsError("missing root attribute 'block_cells' and no fields")
        nz, ny, nx = f["fields"][names[0]].shape[1:4]
        ncell = np.array([nx, ny, nz], dtype=np.int64)
    if "cell_size" in blocks:
        cell_size = np.asarray(blocks["cell_size"][...], dtype=np.float64).reshape(-1, 3)
    else:
        cell_size = (upper - lower) / ncell[None, :]
    if "level" in blocks:
        level = np.asarray(blocks["level"][...], dtype=np.int64).ravel()
    else:
        level = np.zeros(nblocks, dtype=np.int64)
    return {
        "dim": dim,
        "lower": lower,
        "upper": upper,
        "cell_size": cell_size,
        "level": level,
        "ncell": ncell,
        "nblocks": nblocks,
        "domain_lo": lower.min(axis=0),
        "domain_hi": upper.max(axis=0),
    }


def _fmt_point(p, dim):
    return "(" + ", ".join("%s=%.10g" % (c, v) for c, v in zip("xyz", p[:max(dim, 1)])) + ")"


def _fmt_domain(mesh):
    d = mesh["dim"]
    return " x ".join("[%.10g, %.10g]" % (mesh["domain_lo"][a], mesh["domain_hi"][a])
                      for a in range(d))


def locate(mesh, pts):
    """Find the containing block and cell of each point.

    pts: (N,3) array. Returns (b, i, j, k) int arrays of length N.
    Raises GsError naming the first point outside the domain.
    """
    pts = np.asarray(pts, dtype=np.float64).reshape(-1, 3)
    dim = mesh["dim"]
    lower = mesh["lower"][:, :dim]
    upper = mesh["upper"][:, :dim]
    level = mesh["level"]
    dom_lo = mesh["domain_lo"][:dim]
    dom_hi = mesh["domain_hi"][:dim]
    extent = np.max(dom_hi - dom_lo)
    eps = 1e-12 * (extent if extent > 0 else 1.0)
    # Blocks touching the domain boundary accept points within eps of it
    # (upper face included there), so domain end points are found.
    at_lo = lower <= dom_lo[None, :] + eps
    at_hi = upper >= dom_hi[None, :] - eps
    lo_eff = np.where(at_lo, lower - eps, lower)
    n = pts.shape[0]
    block = np.empty(n, dtype=np.int64)
    # Points are processed in chunks; each chunk is compared only with the
    # blocks overlapping its bounding box (small for points along a line).
    chunk = 256
    for s in range(0, n, chunk):
        q = pts[s:s + chunk, :dim]
        qlo, qhi = q.min(axis=0), q.max(axis=0)
        cand = np.nonzero(np.all((upper + eps >= qlo[None]) & (lo_eff <= qhi[None]), axis=1))[0]
        if cand.size == 0:
            cand = np.zeros(1, dtype=np.int64)  # nothing inside: reported below
        p = q[:, None, :]                                   # (c,1,dim)
        up = upper[cand][None]
        inside_lo = p >= lo_eff[cand][None]
        inside_hi = (p < up) | (at_hi[cand][None] & (p <= up + eps))
        inside = np.all(inside_lo & inside_hi, axis=2)      # (c,ncand)
        # Prefer the finest level if blocks overlap.
        score = np.where(inside, level[cand][None, :], np.iinfo(np.int64).min)
        best = np.argmax(score, axis=1)
        found = inside[np.arange(best.size), best]
        if not np.all(found):
            bad = s + int(np.argmin(found))
            nbad = int(np.count_nonzero(~found))
            raise GsError("point %d %s is outside the domain %s"
                          % (bad, _fmt_point(pts[bad], dim), _fmt_domain(mesh)))
        block[s:s + chunk] = cand[best]
    idx = np.zeros((n, 3), dtype=np.int64)
    lo = mesh["lower"][block]
    dx = mesh["cell_size"][block]
    ncell = mesh["ncell"]
    for a in range(dim):
        ia = np.floor((pts[:, a] - lo[:, a]) / dx[:, a]).astype(np.int64)
        idx[:, a] = np.clip(ia, 0, ncell[a] - 1)
    return block, idx[:, 0], idx[:, 1], idx[:, 2]


def sample_field(ds, mesh, loc):
    """Values of dataset ds (nblocks, nz, ny, nx) at located cells."""
    b, i, j, k = loc
    nx, ny, nz = (int(v) for v in mesh["ncell"])
    if ds.ndim != 4 or ds.shape[0] != mesh["nblocks"] or tuple(ds.shape[1:]) != (nz, ny, nx):
        raise GsError("field %s has shape %s, expected (%d, %d, %d, %d)"
                      % (ds.name, ds.shape, mesh["nblocks"], nz, ny, nx))
    ub = np.unique(b)
    if ub.size * 4 >= mesh["nblocks"]:
        data = ds[...]
        return np.asarray(data[b, k, j, i], dtype=np.float64)
    sub = ds[ub.tolist()]  # h5py: increasing index list along axis 0
    pos = np.searchsorted(ub, b)
    return np.asarray(sub[pos, k, j, i], dtype=np.float64)


def parse_point(text, opt):
    parts = text.split(",")
    if not 1 <= len(parts) <= 3:
        raise GsError("bad %s value '%s': expected X[,Y[,Z]] (1 to 3 comma-separated numbers)"
                      % (opt, text))
    vals = []
    for part in parts:
        try:
            v = float(part)
        except ValueError:
            raise GsError("bad %s value '%s': '%s' is not a number (expected X[,Y[,Z]])"
                          % (opt, text, part))
        if not math.isfinite(v):
            raise GsError("bad %s value '%s': coordinates must be finite" % (opt, text))
        vals.append(v)
    while len(vals) < 3:
        vals.append(0.0)
    return np.array(vals, dtype=np.float64)


def line_points(p0, p1, n):
    if n == 1:
        return p0[None, :].copy()
    t = np.linspace(0.0, 1.0, n)
    pts = p0[None, :] + t[:, None] * (p1 - p0)[None, :]
    pts[-1] = p1  # exact end point
    return pts




def _join_negative_values(argv, opts=("--from", "--to")):
    """Allow '--from -1,0' (argparse would take '-1,0' for an option)."""
    out = []
    skip = False
    for n, a in enumerate(argv):
        if skip:
            skip = False
            continue
        if a in opts and n + 1 < len(argv):
            out.append("%s=%s" % (a, argv[n + 1]))
            skip = True
        else:
            out.append(a)
    return out


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    ap = ToolArgumentParser(prog="lineout", description=__doc__.split("\n\n")[0],
                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("file", help="grainshock HDF5 output file")
    ap.add_argument("field", help="field name, e.g. gas.rho")
    ap.add_argument("--from", dest="start", required=True, metavar="X0[,Y0[,Z0]]",
                    help="start point")
    ap.add_argument("--to", dest="end", required=True, metavar="X1[,Y1[,Z1]]",
                    help="end point")
    ap.add_argument("--n", type=int, default=100, metavar="N",
                    help="number of sample points, start and end included (default 100)")
    args = ap.parse_args(_join_negative_values(argv))
    try:
        if args.n < 1:
            raise GsError("--n must be >= 1 (got %d)" % args.n)
        p0 = parse_point(args.start, "--from")
        p1 = parse_point(args.end, "--to")
        with open_h5(args.file) as f:
            ds = get_field(f, args.field, args.file)
            mesh = read_mesh(f)
            pts = line_points(p0, p1, args.n)
            loc = locate(mesh, pts)
            vals = sample_field(ds, mesh, loc)
    except GsError as exc:
        sys.stderr.write("lineout: error: %s\n" % exc)
        return 2
    s = np.linalg.norm(pts - p0[None, :], axis=1)
    out = ["s,x,y,z,value"]
    for row in zip(s.tolist(), pts[:, 0].tolist(), pts[:, 1].tolist(),
                   pts[:, 2].tolist(), vals.tolist()):
        out.append(",".join(repr(v) for v in row))
    try:
        sys.stdout.write("\n".join(out) + "\n")
        sys.stdout.flush()
    except BrokenPipeError:  # e.g. piped into head: not an error
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    return 0


if __name__ == "__main__":
    sys.exit(main())
