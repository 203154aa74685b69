"""Summary collectors: each turns one finished run's output folder into one
number. A matrix names them under `collect:`:

    collect:
      u_coal:  {history: {column: bin6.u_mean, at: 1.0e-4}}   # row nearest t (or at: end)
      p_peak:  {history_max: {column: momentum_x}}            # max over all rows
      rho_max: {field: {name: gas.rho, at: end, stat: max}}   # snapshot nearest t: max|min|mean
      front:   {front: {field: bin1.alpha, threshold: 5e-5, at: 2e-4}}  # largest x above threshold

To add one, write a function f(run, **args) -> float and register it with
@collector("NAME", required=(...), optional={...: default}). `run` is a
RunOutput: run.history() -> (header, {column: numpy array}),
run.snapshot_nearest(t) -> path, run.read_field(path, name) -> (array, root attributes),
run.read_x(path) -> (block, i) cell-centre x. Raise CollectError for a value that cannot be had
(a missing column or field): the summary leaves it empty and says why. NaN
means "no value" where that is a legitimate answer (no cell above a threshold).
"""
import csv
import glob
import math
import os
import re

SNAPSHOT_RE = re.compile(r"\.\d+\.h5$")


class CollectSpecError(Exception):
    """A collect entry of the matrix that is malformed."""


class CollectError(Exception):
    """A value that cannot be collected from a run's output."""


COLLECTORS = {}


def collector(name, required=(), optional=None):
    optional = dict(optional or {})

    def register(fn):
        COLLECTORS[name] = (fn, tuple(required), optional)
        return fn
    return register


def _time_arg(v, name="at"):
    if isinstance(v, str) and v.strip().lower() in ("end", "last"):
        return "end"
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        raise CollectSpecError("%s: expected a time [s] or 'end', got %r" % (name, v))
    return float(v)


def parse_spec(spec):
    """{kind: {args}} -> (kind, args), args checked and defaulted."""
    if not isinstance(spec, dict) or len(spec) != 1:
        raise CollectSpecError("expected {COLLECTOR: {ARGS}} with one of: %s" % ", ".join(sorted(COLLECTORS)))
    (kind, args), = spec.items()
    if kind not in COLLECTORS:
        raise CollectSpecError("unknown collector '%s' (known: %s)" % (kind, ", ".join(sorted(COLLECTORS))))
    if args is None:
        args = {}
    if not isinstance(args, dict):
        raise CollectSpecError("%s: expected a map of arguments" % kind)
    _, required, optional = COLLECTORS[kind]
    for a in required:
        if a not in args:
            raise CollectSpecError("%s: missing '%s' (needs %s)" % (kind, a, ", ".join(required)))
    for a in args:
        if a not in required and a not in optional:
            raise CollectSpecError("%s: unknown argument '%s' (known: %s)" % (
                kind, a, ", ".join(list(required) + list(optional))))
    out = {a: args[a] for a in required}
    for a, default in optional.items():
        out[a] = args.get(a, default)
    if "at" in out:
        out["at"] = _time_arg(out["at"])
    if "threshold" in out:
        if isinstance(out["threshold"], bool) or not isinstance(out["threshold"], (int, float)):
            raise CollectSpecError("%s: threshold: expected a number, got %r" % (kind, out["threshold"]))
        out["threshold"] = float(out["threshold"])
    if "stat" in out and out["stat"] not in ("max", "min", "mean"):
        raise CollectSpecError("%s: stat: expected max, min or mean, got %r" % (kind, out["stat"]))
    if "edge" in out and out["edge"] not in ("leading", "trailing"):
        raise CollectSpecError("%s: edge: expected leading (largest x) or trailing (smallest x), got %r" % (
            kind, out["edge"]))
    for a in ("column", "name", "field"):
        if a in out and not isinstance(out[a], str):
            raise CollectSpecError("%s: %s: expected a name, got %r" % (kind, a, out[a]))
    return kind, out


class RunOutput:
    """Lazy, cached access to one run's output folder."""

    def __init__(self, out_dir):
        self.out_dir = out_dir
        self._history = None
        self._snapshots = None

    def history(self):
        if self._history is None:
            import numpy as np
            path = os.path.join(self.out_dir, "history.csv")
            try:
                with open(path, newline="") as fh:
                    rows = [r for r in csv.reader(fh) if r]
            except OSError as exc:
                raise CollectError("cannot read %s: %s" % (path, exc.strerror or exc))
            if len(rows) < 2:
                raise CollectError("%s has no data rows" % path)
            header = [h.strip() for h in rows[0]]
            try:
                data = np.array([[float(v) for v in r] for r in rows[1:] if len(r) == len(header)])
            except ValueError as exc:
                raise CollectError("%s: %s" % (path, exc))
            self._history = (header, {h: data[:, n] for n, h in enumerate(header)})
        return self._history

    def history_column(self, column):
        header, cols = self.history()
        if column not in cols:
            raise CollectError("history.csv has no column '%s' (columns: %s)" % (column, ", ".join(header)))
        return cols["time"], cols[column]

    def snapshots(self):
        """[(time, path)] sorted by time."""
        if self._snapshots is None:
            import h5py
            snaps = []
            for path in glob.glob(os.path.join(self.out_dir, "*.h5")):
                if not SNAPSHOT_RE.search(path):
                    continue
                try:
                    with h5py.File(path, "r") as f:
                        t = _scalar(f.attrs["time"])
                except (OSError, KeyError) as exc:
                    raise CollectError("cannot read the time of %s: %s" % (path, exc))
                snaps.append((t, path))
            snaps.sort()
            self._snapshots = snaps
        return self._snapshots

    def snapshot_nearest(self, at):
        snaps = self.snapshots()
        if not snaps:
            raise CollectError("no snapshots (*.NNNNN.h5) in %s" % self.out_dir)
        if at == "end":
            return snaps[-1][1]
        return min(snaps, key=lambda s: abs(s[0] - at))[1]

    def read_field(self, path, name):
        import h5py
        import numpy as np
        with h5py.File(path, "r") as f:
            if "fields/" + name not in f:
                raise CollectError("%s has no field '%s' (fields: %s)" % (
                    os.path.basename(path), name, ", ".join(sorted(f["fields"].keys()))))
            data = np.asarray(f["fields/" + name][...], dtype=float)
            attrs = {k: f.attrs[k] for k in f.attrs}
            if "blocks/cell_size" in f:
                attrs["cell_size"] = np.asarray(f["blocks/cell_size"][...], dtype=float)
        return data, attrs

    def read_x(self, path):
        import h5py
        import numpy as np
        with h5py.File(path, "r") as f:
            return np.asarray(f["coordinates/x"][...], dtype=float)


def _scalar(v):
    try:
        return float(v[0])
    except (TypeError, IndexError):
        return float(v)


def _nearest_row(times, at):
    import numpy as np
    if at == "end":
        return len(times) - 1
    return int(np.argmin(np.abs(times - at)))


# ---- the collectors ----------------------------------------------------------

@collector("history", required=("column",), optional={"at": "end"})
def history(run, column, at):
    """history.csv column at the row nearest to time `at` (or the last row)."""
    times, vals = run.history_column(column)
    return float(vals[_nearest_row(times, at)])


@collector("history_max", required=("column",))
def history_max(run, column):
    """Largest value of a history.csv column over the run."""
    _, vals = run.history_column(column)
    return float(vals.max())


@collector("history_min", required=("column",))
def history_min(run, column):
    """Smallest value of a history.csv column over the run."""
    _, vals = run.history_column(column)
    return float(vals.min())


@collector("field", required=("name",), optional={"at": "end", "stat": "max"})
def field(run, name, at, stat):
    """max, min or (cell-volume weighted) mean of a field in the snapshot nearest `at`."""
    import numpy as np
    data, attrs = run.read_field(run.snapshot_nearest(at), name)
    if stat == "max":
        return float(data.max())
    if stat == "min":
        return float(data.min())
    w = np.ones(data.shape[0])
    cs = attrs.get("cell_size")
    if cs is not None and cs.ndim == 2 and cs.shape[0] == data.shape[0]:
        dim = int(_scalar(attrs.get("dim", cs.shape[1])))
        w = np.prod(cs[:, :dim], axis=1)
    cells = data.reshape(data.shape[0], -1)
    return float((cells * w[:, None]).sum() / (w.sum() * cells.shape[1]))


@collector("front", required=("field", "threshold"), optional={"at": "end", "edge": "leading"})
def front(run, field, threshold, at, edge):
    """Largest x (edge: trailing: smallest x) of a cell where `field` exceeds
    `threshold`, in the snapshot nearest `at`: a 1D cloud's leading edge.
    In 2D/3D, over all cells of each x column. NaN where no cell exceeds it."""
    path = run.snapshot_nearest(at)
    data, _ = run.read_field(path, field)
    x = run.read_x(path)
    above = (data > threshold).reshape(data.shape[0], -1, data.shape[-1]).any(axis=1)
    if x.shape != above.shape:
        raise CollectError("coordinates/x has shape %s, field %s %s" % (x.shape, field, data.shape))
    if not above.any():
        return float("nan")
    return float(x[above].max() if edge == "leading" else x[above].min())


def collect(run, kind, args):
    fn = COLLECTORS[kind][0]
    return fn(run, **args)
