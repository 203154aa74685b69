"""SWEEPDIR/summary.csv (one row per point) and SWEEPDIR/summary.png."""
import csv
import io
import math
import os
import sys

from . import collectors
from .runner import load_manifest, read_status, run_dir, sha256_file
from .yamlio import flow, write_atomic

FIXED_BEFORE = ["index", "name"]
FIXED_AFTER = ["status", "exit_code", "wall_s", "cell_updates_per_s"]


def _fmt(v):
    if v is None:
        return ""
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        return repr(v)
    return str(v)


def point_state(sweepdir, point, st):
    """ok, failed, running (or a run that was killed: incomplete), stale (the
    deck changed since the run), not_run."""
    if st is None:
        return "not_run"
    state = st.get("state")
    if state == "ok":
        try:
            if st.get("deck_sha256") != sha256_file(os.path.join(run_dir(sweepdir, point), "deck.yaml")):
                return "stale"
        except OSError:
            return "stale"
        return "ok"
    if state == "failed":
        return "failed"
    return "incomplete"


def collect_rows(sweepdir, warn=sys.stderr):
    man = load_manifest(sweepdir)
    keys = man.get("keys", [])
    coll = man.get("collect", {})
    header = FIXED_BEFORE + keys + FIXED_AFTER + list(coll) + ["last_error"]
    rows = []
    for p in man["points"]:
        d = run_dir(sweepdir, p)
        st = read_status(d)
        state = point_state(sweepdir, p, st)
        st = st or {}
        row = {"index": p["index"], "name": p["name"]}
        for k in keys:
            row[k] = flow(p["values"].get(k))
        row["status"] = state
        row["exit_code"] = st.get("exit_code", "") if state != "not_run" else ""
        row["wall_s"] = st.get("wall_s", "")
        row["cell_updates_per_s"] = st.get("cell_updates_per_s")
        row["last_error"] = st.get("last_error", "") if state == "failed" else (
            "run did not finish (killed?)" if state == "incomplete" else (
                "deck changed since this run" if state == "stale" else ""))
        values = {}
        if state == "ok":
            out = collectors.RunOutput(os.path.join(d, "out"))
            for cname, spec in coll.items():
                (kind, args), = spec.items()
                try:
                    values[cname] = collectors.collect(out, kind, args)
                except collectors.CollectError as exc:
                    values[cname] = None
                    print("sweep: warning: %s: collect %s: %s" % (p["name"], cname, exc), file=warn)
                except Exception as exc:  # noqa: BLE001 - a broken file must not lose the summary
                    values[cname] = None
                    print("sweep: warning: %s: collect %s: %s: %s" % (
                        p["name"], cname, type(exc).__name__, exc), file=warn)
        for cname in coll:
            row[cname] = values.get(cname)
        rows.append(row)
    return man, header, rows


def write_summary(sweepdir, out=sys.stdout, warn=sys.stderr, plot=True):
    """Write summary.csv (and summary.png); return the number of points not ok."""
    sweepdir = os.path.abspath(sweepdir)
    man, header, rows = collect_rows(sweepdir, warn)
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(header)
    for r in rows:
        w.writerow([_fmt(r.get(h)) for h in header])
    csv_path = os.path.join(sweepdir, "summary.csv")
    write_atomic(csv_path, buf.getvalue())
    counts = {}
    for r in rows:
        counts[r["status"]] = counts.get(r["status"], 0) + 1
    png = None
    if plot:
        try:
            png = write_plot(sweepdir, man, rows)
        except Exception as exc:  # noqa: BLE001 - the CSV is the result; the plot is a view of it
            print("sweep: warning: no summary.png: %s: %s" % (type(exc).__name__, exc), file=warn)
    parts = ", ".join("%d %s" % (counts[s], s) for s in ("ok", "failed", "incomplete", "stale", "not_run")
                      if s in counts)
    print("sweep: summary of %d point%s (%s): %s%s" % (
        len(rows), "" if len(rows) == 1 else "s", parts, csv_path, (", " + png) if png else ""),
        file=out, flush=True)
    for r in rows:
        if r["status"] == "failed":
            print("sweep:   %s FAILED (exit %s: %s)" % (r["name"], r["exit_code"], r["last_error"]), file=out)
    return sum(1 for r in rows if r["status"] != "ok")


# ---- the plot ------------------------------------------------------------------

def _number(v):
    """A varied value as a number for the x axis, or None: 8e-05, [100] -> 100."""
    if isinstance(v, list) and len(v) == 1:
        v = v[0]
    if isinstance(v, bool):
        return None
    if isinstance(v, (int, float)):
        return float(v)
    return None


def choose_plot(man):
    keys = man.get("keys", [])
    coll = list(man.get("collect", {}))
    plot = man.get("plot") or {}
    if not keys or not coll:
        return None
    x = plot.get("x", keys[0])
    y = str(plot.get("y", coll[0]))
    axes = man.get("axes") or [[k] for k in keys]
    x_axis = next((a for a in axes if x in a), [x])
    if "series" in plot:
        series = [plot["series"]]
    else:  # the other independent axes (keys zipped with x follow x)
        series = [a[0] for a in axes if a is not x_axis and x not in a]
    return x, y, series


def write_plot(sweepdir, man, rows):
    choice = choose_plot(man)
    if choice is None:
        return None
    x, y, series = choice
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    pts = {p["index"]: p for p in man["points"]}
    xs_raw = [pts[r["index"]]["values"].get(x) for r in rows]
    numeric = all(_number(v) is not None for v in xs_raw)
    cats = []
    if not numeric:
        for v in xs_raw:
            if flow(v) not in cats:
                cats.append(flow(v))
    groups = {}
    for r, xv in zip(rows, xs_raw):
        label = ", ".join("%s=%s" % (k, flow(pts[r["index"]]["values"].get(k))) for k in series)
        xp = _number(xv) if numeric else cats.index(flow(xv))
        yv = r.get(y)
        yv = float("nan") if yv is None else float(yv)
        groups.setdefault(label, []).append((xp, yv))
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    for label, xy in groups.items():
        xy.sort()
        ax.plot([a for a, _ in xy], [b for _, b in xy], marker="o", label=label or None)
    if not numeric:
        ax.set_xticks(range(len(cats)))
        ax.set_xticklabels(cats)
    elif all(a > 0 for a in (_number(v) for v in xs_raw)):
        vals = sorted(set(_number(v) for v in xs_raw))
        if len(vals) > 2 and vals[-1] / vals[0] > 50:
            ax.set_xscale("log")
    ax.set_xlabel(x)
    spec = man.get("collect", {}).get(y, {})
    ax.set_ylabel(y)
    ax.set_title(_spec_text(spec), fontsize=9)
    if any(label for label in groups):
        ax.legend(fontsize=8)
    nfail = sum(1 for r in rows if r["status"] != "ok")
    if nfail:
        ax.text(0.01, 0.01, "%d point(s) not ok: not drawn" % nfail, transform=ax.transAxes, fontsize=8,
                color="0.4")
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    path = os.path.join(sweepdir, "summary.png")
    tmp = os.path.join(sweepdir, ".summary.png.tmp")
    fig.savefig(tmp, dpi=110, format="png")
    plt.close(fig)
    os.replace(tmp, path)
    return path


def _spec_text(spec):
    if not spec:
        return ""
    (kind, args), = spec.items()
    return "%s: %s" % (kind, ", ".join("%s=%s" % (k, flow(v)) for k, v in args.items()))
