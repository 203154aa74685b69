"""Checks an XDMF index the way a reader does: well-formed XML, a time per
output, every block grid a 3DCoRectMesh placed where /blocks/lower and
/blocks/cell_size say (active axes), every HDF DataItem names a dataset that
exists with the stated dimensions and number type, every hyperslab selects
inside it, the Xdmf3 inline selection in the item's text is the same as the
selection child, and the attribute sizes match the topology (cells for
Center="Cell", one value for the Grid-centred block level)."""
import os
import sys
import xml.etree.ElementTree as ET

import h5py
import numpy as np

TYPES = {("Float", "8"): np.float64, ("Float", "4"): np.float32, ("Int", "4"): np.int32, ("Int", "8"): np.int64}


def fail(msg):
    print("check_xdmf: " + msg, file=sys.stderr)
    sys.exit(1)


def ints(text):
    return [int(v) for v in text.split()]


class Files:
    def __init__(self, base):
        self.base, self.open = base, {}

    def get(self, name):
        if name not in self.open:
            path = os.path.join(self.base, name)
            if not os.path.exists(path):
                fail(f"{name} does not exist")
            self.open[name] = h5py.File(path, "r")
        return self.open[name]


def check_slab(item, files, where):
    """Returns (file name, dataset, start, count) of one hyperslab item."""
    if item.get("Type") != "HyperSlab" or item.get("ItemType") is not None:
        fail(f"{where}: expected Type=\"HyperSlab\" without ItemType, got {item.attrib}")
    children = item.findall("DataItem")
    if len(children) != 2:
        fail(f"{where}: hyperslab needs a selection and a data item, has {len(children)}")
    sel, data = children
    fname, dset = data.text.strip().split(":")
    h5 = files.get(fname)
    if dset not in h5:
        fail(f"{fname} has no {dset}")
    shape = list(h5[dset].shape)
    stated = ints(data.get("Dimensions"))
    if shape != stated:
        fail(f"{dset}: shape {shape} but XDMF says {stated}")
    for it in (item, data):
        want = TYPES.get((it.get("NumberType"), it.get("Precision")))
        if want is None or h5[dset].dtype != want:
            fail(f"{where}: {dset} is {h5[dset].dtype}, XDMF says {it.get('NumberType')}/{it.get('Precision')}")
        if it.get("Format") != "HDF":
            fail(f"{where}: {it.get('Format')} item, expected Format=\"HDF\"")
    values = ints(sel.text)
    rank = len(shape)
    if len(values) != 3 * rank or ints(sel.get("Dimensions")) != [3, rank]:
        fail(f"{where}: selection {values} for a rank-{rank} dataset")
    start, stride, count = values[:rank], values[rank : 2 * rank], values[2 * rank :]
    for s, c, n in zip(start, count, shape):
        if s < 0 or c < 1 or s + c > n:
            fail(f"{dset}: hyperslab {start}+{count} outside {shape}")
    if stride != [1] * rank:
        fail(f"{where}: stride {stride}")
    # Xdmf3's inline form of the same selection: file:/path|start:stride:count:dims
    inline = (item.text or "").strip()
    want = f"{fname}:{dset}|" + ":".join(" ".join(map(str, v)) for v in (start, stride, count, shape))
    if " ".join(inline.split()) != want:
        fail(f"{where}: inline selection '{inline}' differs from the hyperslab children ('{want}')")
    size = int(np.prod(ints(item.get("Dimensions"))))
    if size != int(np.prod(count)):
        fail(f"{where}: item has {size} values, selection {int(np.prod(count))}")
    return fname, dset, start, count, size


def main(path):
    root = ET.parse(path).getroot()
    files = Files(os.path.dirname(path))
    temporal = root.find("Domain/Grid")
    if temporal is None or temporal.get("CollectionType") != "Temporal":
        fail("no temporal collection")
    times, grids = [], 0
    for step in temporal.findall("Grid"):
        t = step.find("Time")
        if t is None:
            fail(f"{step.get('Name')}: no Time")
        times.append(float(t.get("Value")))
        for grid in step.findall("Grid"):
            if grid.get("GridType") != "Uniform":
                fail(f"{grid.get('Name')}: not a Uniform grid")
            grids += 1
            name = f"{step.get('Name')}/{grid.get('Name')}"
            topo = grid.find("Topology")
            if topo.get("TopologyType") != "3DCoRectMesh":
                fail(f"{name}: topology {topo.get('TopologyType')}, expected 3DCoRectMesh")
            nodes = ints(topo.get("Dimensions"))
            if len(nodes) != 3 or min(nodes) < 2:
                fail(f"{name}: topology dimensions {nodes}")
            cells = int(np.prod([n - 1 for n in nodes]))
            geo = grid.find("Geometry")
            if geo.get("GeometryType") != "ORIGIN_DXDYDZ":
                fail(f"{name}: geometry {geo.get('GeometryType')}")
            origin_zyx, dx_zyx = [[float(v) for v in d.text.split()] for d in geo.findall("DataItem")]
            if len(origin_zyx) != 3 or len(dx_zyx) != 3 or min(dx_zyx) <= 0:
                fail(f"{name}: origin {origin_zyx}, spacing {dx_zyx}")
            block = None
            seen = set()
            for attr in grid.findall("Attribute"):
                aname, center = attr.get("Name"), attr.get("Center")
                if aname in seen:
                    fail(f"{name}: {aname} twice")
                seen.add(aname)
                fname, dset, start, count, size = check_slab(attr.find("DataItem"), files, f"{name}/{aname}")
                if center == "Cell":
                    if size != cells or count[1:] != [n - 1 for n in nodes]:
                        fail(f"{aname}: {size} values ({count[1:]}) for {cells} cells ({nodes})")
                elif center == "Grid":
                    if size != 1 or dset != "/blocks/level":
                        fail(f"{name}/{aname}: a Grid attribute should be one value of /blocks/level")
                else:
                    fail(f"{name}/{aname}: Center={center}")
                if block is not None and start[0] != block:
                    fail(f"{name}/{aname}: selects block {start[0]}, other attributes block {block}")
                block = start[0]
            if "level" not in seen:
                fail(f"{name}: no level attribute")
            h5 = files.get(fname)
            dim = int(np.ravel(h5.attrs["dim"])[0])
            lower, size = h5["blocks/lower"][block], h5["blocks/cell_size"][block]
            origin, dx = origin_zyx[::-1], dx_zyx[::-1]
            for d in range(dim):
                if not np.isclose(origin[d], lower[d], rtol=1e-12, atol=1e-14) or not np.isclose(dx[d], size[d]):
                    fail(f"{name}: axis {d} origin/spacing {origin[d]}/{dx[d]}, HDF5 says {lower[d]}/{size[d]}")
            # thin inactive axes: one cell in 2D, 1/40 of the length (at least a cell) in 1D
            if dim == 2 and max(dx[2:]) > min(dx[:2]) * (1 + 1e-12):
                fail(f"{name}: z thickness {dx[2]} is more than a cell {dx[:2]}")
            if dim == 1:
                length = h5["blocks/upper"][:, 0].max() - h5["blocks/lower"][:, 0].min()
                if not np.allclose(dx[1:], max(dx[0], length / 40), rtol=1e-12):
                    fail(f"{name}: y/z thickness {dx[1:]}, expected max(dx, length/40) = {max(dx[0], length / 40)}")
    if grids == 0:
        fail("no block grids")
    if any(b <= a for a, b in zip(times, times[1:])):
        fail(f"times not increasing: {times}")
    print(f"check_xdmf: {path}: {len(times)} times, {grids} block grids consistent with their HDF5 files")


if __name__ == "__main__":
    main(sys.argv[1])
