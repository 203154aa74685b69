"""The sweep folder, one run (`run-one`), and the local scheduler (`run -j N`).

SWEEPDIR/
  sweep.json            manifest: base, matrix, binary, varied keys, collect, points
  base.yaml matrix.yaml copies of the inputs as given
  runs/<name>/deck.yaml the base deck with the point's values (output.dir: out)
  runs/<name>/out/      the solver's output (cleared before every attempt)
  runs/<name>/stdout.txt stderr.txt
  runs/<name>/status.json  state (running|ok|failed), exit_code, wall_s,
                        last_error, cell_updates_per_s, deck_sha256, ...;
                        written atomically at start and at the end
  summary.csv summary.png
"""
import datetime
import errno
import hashlib
import json
import os
import re
import shutil
import signal
import socket
import subprocess
import sys
import time

from .errors import SweepError
from .yamlio import dump, flow, write_atomic

MANIFEST = "sweep.json"
FINAL_LINE_RE = re.compile(r"^grainshock: .*\(([-+0-9.eE]+|inf|nan) cell-updates/s\)")
TOOLS_DIR = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
REPO_DIR = os.path.dirname(TOOLS_DIR)
DEFAULT_BINARY = os.path.join(REPO_DIR, "build", "bin", "grainshock")
SWEEP_LAUNCHER = os.path.join(TOOLS_DIR, "sweep")


def now_iso():
    return datetime.datetime.now().astimezone().isoformat(timespec="seconds")


def sha256_file(path):
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        h.update(fh.read())
    return h.hexdigest()


def run_dir(sweepdir, point):
    return os.path.join(sweepdir, "runs", point["name"])


# ---- writing the sweep folder ------------------------------------------------

def write_sweep(sweepdir, sw, base_path, matrix_path, binary, command):
    """Create SWEEPDIR with the manifest and every run's deck.yaml. A deck is
    rewritten only where its text changed (so a rerun keeps completed runs)."""
    sweepdir = os.path.abspath(sweepdir)
    try:
        os.makedirs(os.path.join(sweepdir, "runs"), exist_ok=True)
    except OSError as exc:
        raise SweepError("cannot create %s: %s" % (sweepdir, exc.strerror or exc))
    points = []
    for p in sw.points:
        d = os.path.join(sweepdir, "runs", p.name)
        os.makedirs(d, exist_ok=True)
        # (the header holds nothing but the point's values: a deck whose text
        # is unchanged on a rerun with another matrix is not run again)
        header = "# tools/sweep point: %s\n# run from this folder: output.dir is out/ here\n" % p.label
        text = header + dump(p.deck)
        path = os.path.join(d, "deck.yaml")
        old = None
        if os.path.exists(path):
            with open(path) as fh:
                old = fh.read()
        if old != text:
            write_atomic(path, text)
        points.append({"index": p.index, "name": p.name, "label": p.label,
                       "values": {k: v for k, v in p.values.items()}})
    manifest = {
        "version": 1,
        "created": now_iso(),
        "command": command,
        "base": os.path.abspath(base_path),
        "matrix": os.path.abspath(matrix_path),
        "binary": os.path.abspath(binary),
        "keys": sw.keys,
        "axes": sw.axes,
        "collect": {n: {k: a} for n, (k, a) in sw.collect.items()},
        "plot": sw.plot,
        "points": points,
    }
    for src, dst in ((base_path, "base.yaml"), (matrix_path, "matrix.yaml")):
        try:
            if not os.path.exists(os.path.join(sweepdir, dst)) or not _same_file_text(src, os.path.join(sweepdir, dst)):
                with open(src) as fh:
                    write_atomic(os.path.join(sweepdir, dst), fh.read())
        except OSError:
            pass
    write_atomic(os.path.join(sweepdir, MANIFEST), json.dumps(manifest, indent=1, default=str) + "\n")
    return manifest


def _same_file_text(a, b):
    try:
        with open(a) as fa, open(b) as fb:
            return fa.read() == fb.read()
    except OSError:
        return False


def load_manifest(sweepdir):
    path = os.path.join(sweepdir, MANIFEST)
    try:
        with open(path) as fh:
            return json.load(fh)
    except FileNotFoundError:
        raise SweepError("%s is not a sweep folder (no %s; make one with tools/sweep run or tools/sweep slurm)" % (
            sweepdir, MANIFEST))
    except (OSError, ValueError) as exc:
        raise SweepError("cannot read %s: %s" % (path, exc))


def read_status(rundir):
    try:
        with open(os.path.join(rundir, "status.json")) as fh:
            return json.load(fh)
    except (OSError, ValueError):
        return None


def is_done(sweepdir, point):
    """Completed: status ok, for the deck that is there now."""
    d = run_dir(sweepdir, point)
    st = read_status(d)
    if not st or st.get("state") != "ok":
        return False
    try:
        return st.get("deck_sha256") == sha256_file(os.path.join(d, "deck.yaml"))
    except OSError:
        return False


# ---- one run -----------------------------------------------------------------

def last_error_line(stderr_text, stdout_text):
    lines = [l.strip() for l in stderr_text.splitlines() if l.strip()]
    for l in reversed(lines):
        if "error:" in l:
            return l
    if lines:
        return lines[-1]
    out = [l.strip() for l in stdout_text.splitlines() if l.strip()]
    return out[-1] if out else ""


def _tail(path, limit=65536):
    try:
        with open(path, "rb") as fh:
            fh.seek(0, 2)
            size = fh.tell()
            fh.seek(max(0, size - limit))
            return fh.read().decode("utf-8", "replace")
    except OSError:
        return ""


def run_one(sweepdir, index, binary=None):
    """Run point `index` of SWEEPDIR; write its status.json; 0 ok, 1 failed."""
    sweepdir = os.path.abspath(sweepdir)
    man = load_manifest(sweepdir)
    pts = man["points"]
    if not 0 <= index < len(pts):
        raise SweepError("point %d is not in %s (it has points 0 to %d)" % (index, sweepdir, len(pts) - 1))
    point = pts[index]
    d = run_dir(sweepdir, point)
    deck = os.path.join(d, "deck.yaml")
    if not os.path.exists(deck):
        raise SweepError("%s is missing (rewrite the sweep folder with tools/sweep run/slurm)" % deck)
    binary = binary or man.get("binary") or DEFAULT_BINARY
    status_path = os.path.join(d, "status.json")
    status = {
        "index": index, "name": point["name"], "label": point.get("label", ""),
        "values": point.get("values", {}), "state": "running",
        "host": socket.gethostname(), "pid": os.getpid(), "started": now_iso(),
        "binary": binary, "deck_sha256": sha256_file(deck),
        "slurm_job": _slurm_job_id(),
        "omp_num_threads": os.environ.get("OMP_NUM_THREADS", ""),
    }
    write_atomic(status_path, json.dumps(status, indent=1) + "\n")

    out = os.path.join(d, "out")
    if os.path.lexists(out):
        if os.path.isdir(out) and not os.path.islink(out):
            shutil.rmtree(out)
        else:
            os.unlink(out)
    argv = [binary, "deck.yaml"]
    status["command"] = " ".join(argv)
    received = []

    def on_signal(signum, frame):
        # The solver runs in a session of its own, so it hears signals only
        # from here: the first is passed on (it stops between steps, output
        # complete); a repeat within 5 s is not (a second signal would end
        # the solver at once), a later one is.
        received.append((signum, time.monotonic()))
        if len(received) > 1 and received[-1][1] - received[0][1] < 5.0:
            return
        if child is not None and child.poll() is None:
            try:
                child.send_signal(signum)
            except OSError:
                pass

    child = None
    old = {s: signal.signal(s, on_signal) for s in (signal.SIGTERM, signal.SIGINT, signal.SIGHUP)}
    t0 = time.monotonic()
    rc = None
    err = ""
    try:
        with open(os.path.join(d, "stdout.txt"), "wb") as so, open(os.path.join(d, "stderr.txt"), "wb") as se:
            deadline = time.monotonic() + 120.0
            while True:
                try:
                    child = subprocess.Popen(argv, cwd=d, stdout=so, stderr=se, stdin=subprocess.DEVNULL,
                                             start_new_session=True)
                    break
                except OSError as exc:
                    # text file busy / permission denied: the binary is being rebuilt
                    if exc.errno in (errno.ETXTBSY, errno.EACCES) and time.monotonic() < deadline and not received:
                        time.sleep(2.0)
                        continue
                    rc = 127
                    err = "cannot run %s: %s" % (binary, exc.strerror or exc)
                    break
            if child is not None:
                while True:
                    try:
                        rc = child.wait()
                        break
                    except InterruptedError:
                        continue
    finally:
        for s, h in old.items():
            signal.signal(s, h)
    wall = time.monotonic() - t0
    if rc is not None and rc < 0:
        sig = -rc
        rc = 128 + sig
        err = "killed by signal %d (%s)" % (sig, _signame(sig))
    stdout_text = _tail(os.path.join(d, "stdout.txt"))
    stderr_text = _tail(os.path.join(d, "stderr.txt"))
    final = ""
    cups = None
    for line in reversed(stdout_text.splitlines()):
        m = FINAL_LINE_RE.match(line.strip())
        if m:
            final = line.strip()
            try:
                cups = float(m.group(1))
            except ValueError:
                cups = None
            break
    if rc != 0 and not err:
        err = last_error_line(stderr_text, stdout_text)
    if received and rc != 0 and not err:
        err = "stopped by %s" % _signame(received[0][0])
    status.update({
        "state": "ok" if rc == 0 else "failed",
        "exit_code": rc,
        "wall_s": round(wall, 3),
        "finished": now_iso(),
        "last_error": err,
        "final_line": final,
        "cell_updates_per_s": cups,
    })
    write_atomic(status_path, json.dumps(status, indent=1) + "\n")
    return 0 if rc == 0 else 1


def _signame(sig):
    try:
        return signal.Signals(sig).name
    except ValueError:
        return "signal %d" % sig


def _slurm_job_id():
    a, t = os.environ.get("SLURM_ARRAY_JOB_ID"), os.environ.get("SLURM_ARRAY_TASK_ID")
    if a and t:
        return "%s_%s" % (a, t)
    return os.environ.get("SLURM_JOB_ID", "")


# ---- the local scheduler -----------------------------------------------------

def cpu_count():
    try:
        return len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        return os.cpu_count() or 1


def run_local(sweepdir, jobs, threads=None, out=sys.stdout):
    """Run every point of SWEEPDIR that is not complete, `jobs` at a time,
    each through `tools/sweep run-one` (a process of its own). Returns the
    number of runs that failed in this invocation. On SIGINT/SIGTERM the runs
    are stopped (SIGTERM each, the solver writes what it has) and a
    SweepError with code 130/143 is raised."""
    sweepdir = os.path.abspath(sweepdir)
    man = load_manifest(sweepdir)
    pts = man["points"]
    n = len(pts)
    todo = [p for p in pts if not is_done(sweepdir, p)]
    skipped = n - len(todo)
    env = dict(os.environ)
    if threads is None and "OMP_NUM_THREADS" not in env:
        threads = max(1, cpu_count() // max(1, jobs))
    if threads is not None:
        env["OMP_NUM_THREADS"] = str(threads)
    width = len(str(n))
    msg = "sweep: %d point%s" % (n, "" if n == 1 else "s")
    if skipped:
        msg += ", %d already complete (skipped)" % skipped
    msg += ", %d to run, %d at a time" % (len(todo), min(jobs, max(1, len(todo))))
    if env.get("OMP_NUM_THREADS"):
        msg += ", OMP_NUM_THREADS=%s each" % env["OMP_NUM_THREADS"]
    print(msg, file=out, flush=True)

    def tag(p):
        return "[%*d/%d] %s" % (width, p["index"] + 1, n, p["label"])

    me = [sys.executable, os.path.join(os.path.dirname(os.path.abspath(__file__)), "__main__.py")]
    running = {}
    failed = 0
    stop = []

    def on_term(signum, frame):
        stop.append(signum)

    old = signal.signal(signal.SIGTERM, on_term)
    queue = list(todo)
    try:
        while (queue or running) and not stop:
            while queue and len(running) < jobs and not stop:
                p = queue.pop(0)
                print("%s ... started" % tag(p), file=out, flush=True)
                # a session of its own: SIGINT at the terminal reaches only
                # this process, which stops the runs with one SIGTERM each
                proc = subprocess.Popen(me + ["run-one", sweepdir, str(p["index"])], env=env,
                                        stdin=subprocess.DEVNULL, start_new_session=True)
                running[proc] = p
            time.sleep(0.1)
            for proc in [q for q in running if q.poll() is not None]:
                p = running.pop(proc)
                st = read_status(run_dir(sweepdir, p)) or {}
                if st.get("state") == "ok" and proc.returncode == 0:
                    print("%s ... ok %.1f s" % (tag(p), st.get("wall_s", 0.0)), file=out, flush=True)
                else:
                    failed += 1
                    if st.get("state") in ("ok", "failed"):
                        code, err = st.get("exit_code"), st.get("last_error", "")
                    else:  # run-one itself failed before it could write a status
                        code, err = proc.returncode, "tools/sweep run-one exited %s" % proc.returncode
                    print("%s ... FAILED (exit %s: %s) %.1f s" % (tag(p), code, err, st.get("wall_s") or 0.0),
                          file=out, flush=True)
    except KeyboardInterrupt:
        stop.append(signal.SIGINT)
    finally:
        signal.signal(signal.SIGTERM, old)
        if stop:
            for proc in running:
                if proc.poll() is None:
                    try:
                        proc.send_signal(signal.SIGTERM)
                    except OSError:
                        pass
            deadline = time.monotonic() + 30.0
            for proc in running:
                try:
                    proc.wait(timeout=max(0.1, deadline - time.monotonic()))
                except subprocess.TimeoutExpired:
                    proc.kill()
                    proc.wait()
    if stop:
        print("sweep: stopped by %s; %d run%s interrupted (rerun the same command to continue)" % (
            _signame(stop[0]), len(running), "" if len(running) == 1 else "s"), file=out, flush=True)
        raise SweepError("interrupted", code=130 if stop[0] == signal.SIGINT else 143)
    return failed


def values_text(point, key):
    return flow(point.get("values", {}).get(key))
