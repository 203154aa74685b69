"""Opens a grainshock XDMF index in ParaView's three XDMF readers and checks
what a user would see. Driven by tests/paraview/test_paraview.sh.

  check_in_paraview.py expect XDMF --require a,b,... --steps N   (tools/gs_python: h5py, yaml)
      prints, as JSON, what the readers must show: field names, output
      times, per-time HDF5 min/max of every field and of /blocks/level, cell
      and block counts, and the deck's mesh.lower/upper.
  check_in_paraview.py check XDMF EXPECT.json [--png-dir DIR] [--screenshot PNG --color-by NAME --kind 1d|2d]
      (pvpython) per reader: cell arrays, time steps, bounds on the right
      axes, value ranges at every time, the block level, and a rendered PNG
      that is not blank and not edge-on. Prints one line per check and
      "RESULT passed=N failed=M".
  check_in_paraview.py probe PNG   (pvpython) renders a sphere: can this pvpython render?
"""
import argparse
import json
import os
import sys
import time

READERS = ("XDMFReader", "Xdmf3ReaderS", "Xdmf3ReaderT")
# A rendered PNG counts as "not blank" when the variance of its RGB values
# (0..1) is above this and enough of it differs from the background.
MIN_PIXEL_VARIANCE = 1e-4
MIN_FOREGROUND_FRACTION = 0.003
# The data must fill this much of the default view's width (2D: and height),
# which an edge-on plane or a strip along Y does not.
MIN_WIDTH_FILL, MIN_HEIGHT_FILL_2D = 0.5, 0.15
# ...and be drawn as a coloured surface: this much of the box around the
# foreground is foreground (an Outline representation is a few lines).
MIN_BOX_FILL = 0.8
# ...and colour-mapped: the foreground colours' standard deviation (0..1).
MIN_COLOUR_SPREAD = 0.05
REL_TOL = 1e-12


# ---------------------------------------------------------------- expect
def expect(xdmf, require, steps):
    import xml.etree.ElementTree as ET

    import h5py
    import numpy as np
    import yaml

    base = os.path.dirname(os.path.abspath(xdmf))
    grids = ET.parse(xdmf).getroot().findall("Domain/Grid/Grid")
    out = {"times": [], "ranges": [], "level": [], "require": require}
    for step in grids:
        with h5py.File(os.path.join(base, step.get("Name")), "r") as h5:
            out["times"].append(float(np.ravel(h5.attrs["time"])[0]))
            fields = sorted(h5["fields"].keys())
            out["fields"] = fields
            out["ranges"].append({f: [float(h5["fields"][f][...].min()), float(h5["fields"][f][...].max())] for f in fields})
            # per block and field, sum of value x (1 + position in the block):
            # equal only where the cells are in the same order (k, j, i)
            weights = np.arange(1, np.prod(h5["fields"][fields[0]].shape[1:]) + 1, dtype=np.float64)
            out["fingerprint"] = {f: [float(np.dot(blk.ravel(), weights)) for blk in h5["fields"][f][...]] for f in fields}
            lev = h5["blocks/level"][...]
            out["level"].append([int(lev.min()), int(lev.max())])
            shape = h5["fields"][fields[0]].shape
            out["blocks"], out["cells"] = int(shape[0]), int(np.prod(shape))
            deck = yaml.safe_load(h5["deck"][()].decode())
            out["dim"] = int(deck["mesh"]["dim"])
            out["lower"] = [float(v) for v in deck["mesh"]["lower"]]
            out["upper"] = [float(v) for v in deck["mesh"]["upper"]]
            out["dx_min"] = float(h5["blocks/cell_size"][0][: out["dim"]].min())
            for d in range(out["dim"]):  # the HDF5 blocks tile the deck's box
                lo, hi = h5["blocks/lower"][:, d].min(), h5["blocks/upper"][:, d].max()
                if not (np.isclose(lo, out["lower"][d]) and np.isclose(hi, out["upper"][d])):
                    sys.exit(f"expect: blocks span [{lo}, {hi}] on axis {d}, deck [{out['lower'][d]}, {out['upper'][d]}]")
    if steps and len(out["times"]) != steps:
        sys.exit(f"expect: {len(out['times'])} outputs in {xdmf}, the deck makes {steps}")
    missing = [r for r in require if r not in out["fields"]]
    if missing:
        sys.exit(f"expect: HDF5 files lack required fields {missing}")
    json.dump(out, sys.stdout)


# ---------------------------------------------------------------- paraview helpers
def open_reader(name, xdmf):
    import paraview.simple as pvs

    if name == "XDMFReader":
        return pvs.XDMFReader(registrationName=name, FileNames=[xdmf])
    return getattr(pvs, name)(registrationName=name, FileName=[xdmf])


def png_pixels(path):
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOImage import vtkPNGReader

    r = vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    img = r.GetOutput()
    w, h, _ = img.GetDimensions()
    a = vtk_to_numpy(img.GetPointData().GetScalars()).reshape(h, w, -1)[:, :, :3]
    return a.astype(float) / 255.0


def image_stats(path):
    """variance, foreground fraction, foreground bbox width/height fractions,
    how much of that bbox is foreground (an outline leaves it empty), and the
    spread of the foreground colours (one colour: not colour-mapped)."""
    import numpy as np

    a = png_pixels(path)
    h, w, _ = a.shape
    background = a[0, 0]
    fg = np.abs(a - background).max(axis=2) > 0.02
    frac = float(fg.mean())
    if fg.any():
        rows, cols = np.where(fg.any(axis=1))[0], np.where(fg.any(axis=0))[0]
        wf, hf = (cols[-1] - cols[0] + 1) / w, (rows[-1] - rows[0] + 1) / h
        filled = float(fg[rows[0] : rows[-1] + 1, cols[0] : cols[-1] + 1].mean())
        spread = float(a[fg].std(axis=0).max())
    else:
        wf = hf = filled = spread = 0.0
    variance = float(a.reshape(-1, 3).var(axis=0).mean())  # per channel: a grey-blue background has none
    return variance, frac, float(wf), float(hf), filled, spread


def render(source, array, png, resolution, time_value=None, scalar_bar=False):
    import paraview.simple as pvs

    view = pvs.CreateView("RenderView")
    view.ViewSize = resolution
    view.OrientationAxesVisibility = 1 if scalar_bar else 0
    if time_value is not None:
        view.ViewTime = time_value
    disp = pvs.Show(source, view)
    # ParaView shows a multiblock of (one-cell-thick) structured blocks as
    # Outline by default; users pick Surface, and so does this check.
    disp.Representation = "Surface"
    pvs.ColorBy(disp, ("CELLS", array))
    disp.RescaleTransferFunctionToDataRange(True, False)
    disp.SetScalarBarVisibility(view, scalar_bar)
    view.ResetCamera()
    pvs.Render(view)
    pvs.SaveScreenshot(png, view, ImageResolution=resolution)
    pvs.Delete(view)
    return png


# ---------------------------------------------------------------- check
class Tally:
    def __init__(self, label):
        self.label, self.passed, self.failed = label, 0, 0

    def __call__(self, name, ok, detail=""):
        if ok:
            self.passed += 1
            print(f"  ok   {self.label}: {name}" + (f" ({detail})" if detail else ""))
        else:
            self.failed += 1
            print(f"  FAIL {self.label}: {name}: {detail}")
        sys.stdout.flush()


def close(a, b, scale):
    return abs(a - b) <= REL_TOL * max(abs(scale), 1e-300)


def check_reader(name, xdmf, exp, png_dir, deck_label):
    import paraview.simple as pvs

    t = Tally(f"{deck_label} {name}")
    t0 = time.time()
    try:
        r = open_reader(name, xdmf)
        r.UpdatePipelineInformation()
        times = list(r.TimestepValues) if r.TimestepValues is not None else []
        if not isinstance(times, list):
            times = [times]
        r.UpdatePipeline(times[-1] if times else 0.0)
    except Exception as e:  # a reader that cannot open the file: one failed check, the rest not run
        t("open", False, repr(e))
        return t
    # 1. cell arrays
    names = sorted(r.CellData.keys())
    missing = [n for n in exp["require"] if n not in names]
    t("cell arrays", not missing and names == exp["fields"],
      f"{len(names)} arrays" if not missing and names == exp["fields"] else
      f"missing {missing}, reader has {names}, HDF5 has {exp['fields']}")
    # 2. time steps
    ok = len(times) == len(exp["times"]) and all(close(a, b, max(exp["times"])) for a, b in zip(times, exp["times"]))
    t("time steps", ok, f"{len(times)} steps" if ok else f"reader {times}, HDF5 {exp['times']}")
    # 3. bounds on the right axes
    info = r.GetDataInformation()
    b = info.GetBounds()
    span = [b[1] - b[0], b[3] - b[2], b[5] - b[4]]
    dim, lo, hi = exp["dim"], exp["lower"], exp["upper"]
    problems = []
    for d in range(dim):
        if not (abs(b[2 * d] - lo[d]) <= 1e-9 * (hi[d] - lo[d]) and abs(b[2 * d + 1] - hi[d]) <= 1e-9 * (hi[d] - lo[d])):
            problems.append(f"axis {'xyz'[d]} [{b[2 * d]}, {b[2 * d + 1]}], deck [{lo[d]}, {hi[d]}]")
    for d in range(dim, 3):  # thin: one cell (2D), 1/40 of the length or one cell (1D)
        thin = exp["dx_min"] if dim == 2 else max(exp["dx_min"], (hi[0] - lo[0]) / 40)
        if not 0 < span[d] <= thin * (1 + 1e-9):
            problems.append(f"axis {'xyz'[d]} span {span[d]} not thin (at most {thin}; cell {exp['dx_min']})")
    t("bounds", not problems, f"spans {['%.4g' % s for s in span]}" if not problems else "; ".join(problems))
    # 4. cells, blocks and value ranges at every time
    nblocks = info.DataInformation.GetNumberOfDataSets()
    ok = info.GetNumberOfCells() == exp["cells"] and nblocks == exp["blocks"]
    bad = [] if ok else [f"{info.GetNumberOfCells()} cells in {nblocks} blocks, HDF5 {exp['cells']} in {exp['blocks']}"]
    for i, tv in enumerate(times[: len(exp["ranges"])]):
        r.UpdatePipeline(tv)
        for f, (mn, mx) in exp["ranges"][i].items():
            if f not in r.CellData.keys():
                bad.append(f"t={tv}: no {f}")
                continue
            got = r.CellData[f].GetRange()
            scale = max(abs(mn), abs(mx))
            if not (close(got[0], mn, scale) and close(got[1], mx, scale)):
                bad.append(f"t={tv} {f}: reader [{got[0]!r}, {got[1]!r}], HDF5 [{mn!r}, {mx!r}]")
    nvals = len(exp["ranges"]) * len(exp["fields"])
    t("value ranges", not bad, f"{nvals} field-times equal HDF5 min/max" if not bad else "; ".join(bad[:4]))
    # 5. every cell of every block in place (last time)
    bad = []
    try:
        import numpy as np
        from paraview import servermanager
        from vtkmodules.util.numpy_support import vtk_to_numpy

        r.UpdatePipeline(times[-1])
        data = servermanager.Fetch(r)
        it = data.NewIterator()
        it.InitTraversal()
        blk = 0  # leaves come in the XDMF's grid order, block 0 first
        while not it.IsDoneWithTraversal():
            cd = it.GetCurrentDataObject().GetCellData()
            for f, sums in exp["fingerprint"].items():
                a = cd.GetArray(f)
                v = vtk_to_numpy(a).astype(np.float64) if a is not None else None
                got = float(np.dot(v, np.arange(1, v.size + 1))) if v is not None else None
                if blk >= len(sums) or got is None or abs(got - sums[blk]) > 1e-9 * max(abs(sums[blk]), 1e-300):
                    bad.append(f"block {blk} {f}: {got} vs HDF5 {sums[blk] if blk < len(sums) else 'none'}")
            blk += 1
            it.GoToNextItem()
        if blk != exp["blocks"]:
            bad.append(f"{blk} blocks, HDF5 {exp['blocks']}")
    except Exception as e:
        bad.append(repr(e))
    t("cells in place", not bad, f"{exp['blocks']} blocks x {len(exp['fingerprint'])} fields match HDF5 cell by cell"
      if not bad else "; ".join(bad[:3]))
    # 6. block level (Grid-centred attribute -> field data)
    lev = r.FieldData["level"].GetRange() if "level" in r.FieldData.keys() else None
    want = exp["level"][-1]
    t("block level", lev is not None and list(map(int, lev)) == want,
      f"level range {want}" if lev is not None and list(map(int, lev)) == want else f"reader {lev}, HDF5 {want}")
    # 7. default scene renders, not blank, not edge-on
    png = os.path.join(png_dir, f"{deck_label}_{name}.png")
    try:
        render(r, "gas.rho", png, [320, 240], times[-1] if times else None)
        var, frac, wf, hf, filled, spread = image_stats(png)
        ok = var > MIN_PIXEL_VARIANCE and frac > MIN_FOREGROUND_FRACTION and wf >= MIN_WIDTH_FILL
        ok = ok and filled >= MIN_BOX_FILL and spread >= MIN_COLOUR_SPREAD and (dim < 2 or hf >= MIN_HEIGHT_FILL_2D)
        t("render", ok, f"pixel variance {var:.3g} (> {MIN_PIXEL_VARIANCE}), foreground {frac:.3f}, spans {wf:.2f} x"
          f" {hf:.2f} of the view, {filled:.2f} of that drawn, colour spread {spread:.2f}")
    except Exception as e:
        t("render", False, repr(e))
    pvs.Delete(r)
    print(f"  time {deck_label} {name}: {time.time() - t0:.1f} s")
    return t


def screenshot(xdmf, exp, png, color_by, kind):
    """A documentation picture of the last output, read with Xdmf3ReaderT."""
    import paraview.simple as pvs

    r = open_reader("Xdmf3ReaderT", xdmf)
    r.UpdatePipelineInformation()
    tlast = exp["times"][-1]
    r.UpdatePipeline(tlast)
    if kind == "2d":
        render(r, color_by, png, [480, 240], tlast, scalar_bar=True)
    else:
        # A 1D run is a strip one cell thick: plot the profile along x.
        b = r.GetDataInformation().GetBounds()
        ymid, zmid = 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5])
        line = pvs.PlotOverLine(registrationName="along_x", Input=r)
        line.Point1, line.Point2 = [b[0], ymid, zmid], [b[1], ymid, zmid]
        line.Resolution = 2000
        chart = pvs.CreateView("XYChartView")
        chart.ViewSize = [720, 320]
        chart.ViewTime = tlast
        chart.BottomAxisTitle = "x [m]"
        chart.ChartTitle = f"{os.path.basename(xdmf)}, t = {tlast:.3g} s"
        d = pvs.Show(line, chart)
        d.UseIndexForXAxis = 0
        d.XArrayName = "Points_X"
        alphas = [f for f in exp["fields"] if f.startswith("bin") and f.endswith(".alpha")] or [color_by]
        d.SeriesVisibility = alphas
        chart.LeftAxisTitle = "volume fraction" if len(alphas) > 1 else alphas[0]
        pvs.Render(chart)
        pvs.SaveScreenshot(png, chart, ImageResolution=[720, 320])
    var, frac = image_stats(png)[:2]
    print(f"  screenshot {png}: variance {var:.3g}, foreground {frac:.3f}")
    return var > MIN_PIXEL_VARIANCE


def check(args):
    import paraview.simple  # noqa: F401  (fails here if this is not pvpython)

    with open(args.expect) as f:
        exp = json.load(f)
    label = os.path.splitext(os.path.basename(args.xdmf))[0]
    os.makedirs(args.png_dir, exist_ok=True)
    passed = failed = 0
    for name in READERS:
        t = check_reader(name, os.path.abspath(args.xdmf), exp, args.png_dir, label)
        passed, failed = passed + t.passed, failed + t.failed
    if args.screenshot:
        ok = screenshot(os.path.abspath(args.xdmf), exp, args.screenshot, args.color_by, args.kind)
        Tally(f"{label} screenshot")("written, not blank", ok, args.screenshot)
        passed, failed = passed + ok, failed + (not ok)
    print(f"RESULT passed={passed} failed={failed}")
    return 0 if failed == 0 else 1


def probe(png):
    import paraview.simple as pvs

    s = pvs.Sphere()
    v = pvs.CreateView("RenderView")
    pvs.Show(s, v)
    v.ResetCamera()
    pvs.SaveScreenshot(png, v, ImageResolution=[64, 64])
    pvs.Delete(v)
    var = image_stats(png)[0]
    v = pvs.GetParaViewVersion()
    print(f"PROBE ok ParaView {v.major}.{v.minor} pixel variance {var:.3g}")
    return 0 if var > MIN_PIXEL_VARIANCE else 1


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="mode", required=True)
    e = sub.add_parser("expect")
    e.add_argument("xdmf")
    e.add_argument("--require", default="", help="comma-separated cell arrays that must be there")
    e.add_argument("--steps", type=int, default=0, help="number of outputs the deck makes")
    c = sub.add_parser("check")
    c.add_argument("xdmf")
    c.add_argument("expect")
    c.add_argument("--png-dir", default=".")
    c.add_argument("--screenshot")
    c.add_argument("--color-by", default="gas.rho")
    c.add_argument("--kind", choices=("1d", "2d"), default="2d")
    pr = sub.add_parser("probe")
    pr.add_argument("png")
    args = p.parse_args()
    if args.mode == "expect":
        expect(args.xdmf, [r for r in args.require.split(",") if r], args.steps)
        return 0
    if args.mode == "probe":
        return probe(args.png)
    return check(args)


if __name__ == "__main__":
    sys.exit(main())
