"""The matrix file: which deck keys vary and how, what is collected, how the
runs are named; and its expansion into points (one deck each).

    product:                       # every combination of these lists
      numerics.limiter: [minmod, van_albada]
      mesh.cells: [[100], [200]]
    zip:                           # walked together (equal lengths); one group,
      granular.bins[1].diameter: [8e-5, 1e-4]      # or a list of such maps
      granular.bins[2].diameter: [2e-5, 3e-5]      # for several groups
    base_overrides:                # applied to every point first
      - problem.t_end=1e-4         #   (a list of key=value, or a map)
    collect:                       # summary columns: name -> {collector: args}
      u1: {history: {column: bin1.u_mean, at: 1.0e-4}}
    plot: {x: granular.bins[1].diameter, y: u1}   # optional; series: KEY
    name: "d{granular.bins[1].diameter}_{numerics.limiter}"   # optional

Axes (each product key, each zip group) combine by Cartesian product, in
the order the file gives them, the first axis varying slowest.
"""
import copy
import itertools
import re

from . import collectors
from .deck import PathError, check_schema, get_path, parse_path, set_path
from .errors import SweepError
from .yamlio import flow, load_file, load_text

MATRIX_KEYS = ("product", "zip", "base_overrides", "collect", "plot", "name")
RESERVED = ("output.dir",)  # set by the tool: each run writes to its run directory's out/
NAME_OK = re.compile(r"[^A-Za-z0-9._+-]+")
MAX_NAME = 120


class Point:
    def __init__(self, index, values):
        self.index = index
        self.values = values  # {key: value}, axis order
        self.name = None
        self.label = None
        self.deck = None


class Sweep:
    """A parsed and expanded matrix: axes, points (with decks and names)."""

    def __init__(self):
        self.axes = []  # [[key, ...], ...]; one list per axis
        self.axis_where = []  # "product", "zip" or "zip[N]" per axis
        self.axis_values = []  # [[tuple of values per step], ...]
        self.keys = []  # varied keys, axis order
        self.collect = {}  # name -> (kind, args)
        self.plot = {}
        self.points = []
        self.base_overrides = []  # [(key, value)]


def _err(matrix_path, msg):
    return SweepError("%s: %s" % (matrix_path, msg))


def _values_list(matrix_path, section, key, vals):
    if not isinstance(vals, list) or not vals:
        raise _err(matrix_path, "%s: key '%s': expected a non-empty list of values, got %s" % (
            section, key, flow(vals)))
    return vals


def parse_matrix(matrix, matrix_path):
    """Check the matrix's structure; return a Sweep without points."""
    if not isinstance(matrix, dict):
        raise _err(matrix_path, "expected a map with product:, zip:, collect: ..., got %s" % type(matrix).__name__)
    for k in matrix:
        if k not in MATRIX_KEYS:
            raise _err(matrix_path, "unknown entry '%s' (known: %s)" % (k, ", ".join(MATRIX_KEYS)))
    sw = Sweep()
    seen = {}

    def add_key(key, where):
        try:
            parse_path(key)
        except PathError as exc:
            raise _err(matrix_path, "%s: key '%s': %s" % (where, key, exc))
        if key in RESERVED:
            raise _err(matrix_path, "%s: key '%s' is set by tools/sweep (each run writes to runs/<name>/out)" % (where, key))
        if key in seen:
            raise _err(matrix_path, "key '%s' is varied twice (in %s and in %s)" % (key, seen[key], where))
        seen[key] = where

    # axes in the order the file gives them (product keys, zip groups)
    def parse_product():
        product = matrix.get("product") or {}
        if not isinstance(product, dict):
            raise _err(matrix_path, "product: expected a map of deck key -> list of values")
        for key, vals in product.items():
            add_key(key, "product")
            vals = _values_list(matrix_path, "product", key, vals)
            sw.axes.append([key])
            sw.axis_where.append("product")
            sw.axis_values.append([(v,) for v in vals])

    def parse_zip():
        zips = matrix.get("zip") or []
        if isinstance(zips, dict):
            zips = [zips]
        if not isinstance(zips, list):
            raise _err(matrix_path, "zip: expected a map of deck key -> list of values (or a list of such maps)")
        for g, group in enumerate(zips):
            where = "zip" if len(zips) == 1 else "zip[%d]" % g
            if not isinstance(group, dict) or not group:
                raise _err(matrix_path, "%s: expected a non-empty map of deck key -> list of values" % where)
            lists = []
            for key, vals in group.items():
                add_key(key, where)
                lists.append(_values_list(matrix_path, where, key, vals))
            lengths = {len(v) for v in lists}
            if len(lengths) != 1:
                raise _err(matrix_path, "%s: the lists must have equal lengths, got %s" % (
                    where, ", ".join("%s: %d" % (k, len(v)) for k, v in zip(group, lists))))
            sw.axes.append(list(group))
            sw.axis_where.append(where)
            sw.axis_values.append(list(zip(*lists)))

    for section in matrix:
        if section == "product":
            parse_product()
        elif section == "zip":
            parse_zip()
    sw.keys = [k for axis in sw.axes for k in axis]

    bo = matrix.get("base_overrides") or []
    items = []
    if isinstance(bo, dict):
        items = list(bo.items())
    elif isinstance(bo, list):
        for entry in bo:
            if isinstance(entry, str) and "=" in entry:
                k, v = entry.split("=", 1)
                items.append((k.strip(), load_text(v, "%s: base_overrides '%s'" % (matrix_path, entry))))
            elif isinstance(entry, dict) and len(entry) == 1:
                items.extend(entry.items())
            else:
                raise _err(matrix_path, "base_overrides: expected entries 'key=value', got %s" % flow(entry))
    else:
        raise _err(matrix_path, "base_overrides: expected a list of 'key=value' (or a map key: value)")
    for k, v in items:
        try:
            parse_path(k)
        except PathError as exc:
            raise _err(matrix_path, "base_overrides: key '%s': %s" % (k, exc))
        if k in RESERVED:
            raise _err(matrix_path, "base_overrides: key '%s' is set by tools/sweep" % k)
        if k in seen:
            raise _err(matrix_path, "base_overrides: key '%s' is also varied (in %s)" % (k, seen[k]))
    sw.base_overrides = items

    coll = matrix.get("collect") or {}
    if isinstance(coll, list):  # - name: {kind: args}
        merged = {}
        for entry in coll:
            if not isinstance(entry, dict) or len(entry) != 1:
                raise _err(matrix_path, "collect: expected a map name -> {collector: {args}}")
            merged.update(entry)
        coll = merged
    if not isinstance(coll, dict):
        raise _err(matrix_path, "collect: expected a map name -> {collector: {args}}")
    reserved_cols = {"index", "name", "status", "exit_code", "wall_s", "cell_updates_per_s", "last_error"}
    for cname, spec in coll.items():
        cname = str(cname)
        if cname in reserved_cols or cname in sw.keys:
            raise _err(matrix_path, "collect: name '%s' is taken by a summary column" % cname)
        try:
            sw.collect[cname] = collectors.parse_spec(spec)
        except collectors.CollectSpecError as exc:
            raise _err(matrix_path, "collect: %s: %s" % (cname, exc))

    plot = matrix.get("plot") or {}
    if not isinstance(plot, dict):
        raise _err(matrix_path, "plot: expected a map {x: KEY, y: COLLECT_NAME, series: KEY}")
    for k in plot:
        if k not in ("x", "y", "series"):
            raise _err(matrix_path, "plot: unknown entry '%s' (x, y, series)" % k)
    for k in ("x", "series"):
        if k in plot and plot[k] not in sw.keys:
            raise _err(matrix_path, "plot: %s: '%s' is not a varied key (varied: %s)" % (
                k, plot[k], ", ".join(sw.keys) or "none"))
    if "y" in plot and str(plot["y"]) not in sw.collect:
        raise _err(matrix_path, "plot: y: '%s' is not a collect name (collected: %s)" % (
            plot["y"], ", ".join(sw.collect) or "none"))
    sw.plot = dict(plot)

    tmpl = matrix.get("name")
    if tmpl is not None and (not isinstance(tmpl, str) or not tmpl.strip()):
        raise _err(matrix_path, "name: expected a template string such as 'd{granular.bins[1].diameter}'")
    sw.name_template = tmpl
    return sw


def short_label(key):
    """granular.bins[1].diameter -> bins1.diameter; mesh.cells -> cells."""
    rest = key.split(".", 1)[1] if "." in key else key
    return re.sub(r"\[(\d+)\]", r"\1", rest)


def name_value(value):
    """A value as it appears in a run folder name: [100, 50] -> 100x50."""
    if isinstance(value, list) and all(not isinstance(x, (list, dict)) for x in value):
        return "x".join(name_value(x) for x in value)
    return flow(value)


def sanitise(text):
    return NAME_OK.sub("_", text).strip("_") or "run"


def build(base, base_path, matrix, matrix_path, schema):
    """Parse the matrix, apply it to the base deck, and return the Sweep with
    one Point (deck, name, label) per combination. Every error is a
    SweepError naming the matrix file and the key (exit 2)."""
    sw = parse_matrix(matrix, matrix_path)
    if not isinstance(base, dict):
        raise SweepError("%s: expected a deck (a map of sections)" % base_path)

    def checked_set(deck, key, value, where):
        try:
            check_schema(key, schema)
        except PathError as exc:
            raise _err(matrix_path, "%s: key '%s': %s" % (where, key, exc))
        try:
            set_path(deck, key, value)
        except PathError as exc:
            raise _err(matrix_path, "%s: key '%s': %s (in the base deck %s)" % (where, key, exc, base_path))

    base = copy.deepcopy(base)
    for k, v in sw.base_overrides:
        checked_set(base, k, v, "base_overrides")

    combos = list(itertools.product(*sw.axis_values)) if sw.axes else [()]
    for i, combo in enumerate(combos):
        values = {}
        deck = copy.deepcopy(base)
        for a, (axis, step) in enumerate(zip(sw.axes, combo)):
            for k, v in zip(axis, step):
                values[k] = v
                checked_set(deck, k, v, sw.axis_where[a])
        p = Point(i, values)
        out = deck.setdefault("output", {})
        if not isinstance(out, dict):
            raise SweepError("%s: output: expected a section" % base_path)
        out["dir"] = "out"
        p.deck = deck
        sw.points.append(p)

    _name_points(sw, matrix_path)
    return sw


_TMPL_RE = re.compile(r"\{([^{}]+)\}")


def _name_points(sw, matrix_path):
    labels = {k: short_label(k) for k in sw.keys}
    if len(set(labels.values())) != len(labels):  # short labels collide: full keys
        labels = {k: re.sub(r"\[(\d+)\]", r"\1", k) for k in sw.keys}
    for p in sw.points:
        p.label = " ".join("%s=%s" % (labels[k], flow(v)) for k, v in p.values.items()) or "base"
    if sw.name_template:
        for p in sw.points:
            def sub(m, p=p):
                field = m.group(1).strip()
                if field == "index":
                    return str(p.index)
                if field in p.values:
                    return name_value(p.values[field])
                try:
                    return name_value(get_path(p.deck, field))
                except (KeyError, PathError):
                    raise _err(matrix_path, "name: '{%s}' is neither 'index', a varied key nor a key of the deck" % field)
            p.name = sanitise(_TMPL_RE.sub(sub, sw.name_template))[:MAX_NAME]
        names = {}
        for p in sw.points:
            if p.name in names:
                raise _err(matrix_path, "name: the template gives points %d and %d the same name '%s' "
                           "(add {index} or more keys)" % (names[p.name], p.index, p.name))
            names[p.name] = p.index
        return
    for p in sw.points:
        raw = "_".join("%s-%s" % (labels[k], name_value(v)) for k, v in p.values.items()) or "base"
        p.name = sanitise(raw)[:MAX_NAME]
    counts = {}
    for p in sw.points:
        counts[p.name] = counts.get(p.name, 0) + 1
    for p in sw.points:
        if counts[p.name] > 1:  # e.g. values equal once written, or names cut at MAX_NAME
            p.name = "%s-%d" % (p.name[:MAX_NAME - 8], p.index)


def load_and_build(base_path, matrix_path, schema):
    base = load_file(base_path, "base deck")
    matrix = load_file(matrix_path, "matrix file")
    return build(base, base_path, matrix, matrix_path, schema)
