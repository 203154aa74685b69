#!/usr/bin/env python3
"""Relative L1 difference of a field between two grainshock snapshots on
different meshes (e.g. an adaptive run and a uniform one): both are sampled
onto the finest cells either has, by piecewise-constant injection.

usage: amr_compare.py A.h5 B.h5 [--field gas.rho]
prints: rel_l1 (sum |a - b| / sum |b| over the fine cells)
"""
import argparse
import sys

import h5py
import numpy as np


def fine_image(path, field, dx_fine, shape):
    with h5py.File(path, "r") as f:
        lower = f["blocks/lower"][...].reshape(-1, 3)
        size = f["blocks/cell_size"][...].reshape(-1, 3)
        values = f["fields/" + field][...]
        dim = int(f.attrs["dim"]) if "dim" in f.attrs else 3
    img = np.zeros(shape)
    lo = lower.min(axis=0)
    for b in range(lower.shape[0]):
        r = [int(round(size[b, d] / dx_fine[d])) if d < dim else 1 for d in range(3)]
        start = [int(round((lower[b, d] - lo[d]) / dx_fine[d])) if d < dim else 0 for d in range(3)]
        block = values[b]  # (nz, ny, nx)
        block = np.repeat(np.repeat(np.repeat(block, r[2], axis=0), r[1], axis=1), r[0], axis=2)
        img[start[2]:start[2] + block.shape[0], start[1]:start[1] + block.shape[1],
            start[0]:start[0] + block.shape[2]] = block
    return img


def finest(path):
    with h5py.File(path, "r") as f:
        lower = f["blocks/lower"][...].reshape(-1, 3)
        upper = f["blocks/upper"][...].reshape(-1, 3)
        size = f["blocks/cell_size"][...].reshape(-1, 3)
        dim = int(f.attrs["dim"]) if "dim" in f.attrs else 3
    dx = size.min(axis=0)
    extent = upper.max(axis=0) - lower.min(axis=0)
    shape = [int(round(extent[d] / dx[d])) if d < dim else 1 for d in (2, 1, 0)]
    return dx, shape


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("a")
    p.add_argument("b")
    p.add_argument("--field", default="gas.rho")
    args = p.parse_args()
    dxa, sa = finest(args.a)
    dxb, sb = finest(args.b)
    dx = np.minimum(dxa, dxb)
    shape = [max(x, y) for x, y in zip(sa, sb)]
    a = fine_image(args.a, args.field, dx, shape)
    b = fine_image(args.b, args.field, dx, shape)
    print("%.6e" % (np.abs(a - b).sum() / np.abs(b).sum()))
    return 0


if __name__ == "__main__":
    sys.exit(main())
