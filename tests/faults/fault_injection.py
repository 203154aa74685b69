"""Fault injection for grainshock's output files.

A small 2D run (inputs/shock_cylinder_2d.yaml on 64x32 cells in 8 blocks, a
snapshot about every step, a history row every step, a few seconds long) is
disturbed three ways; each numbered run below is one check:

  kill    an uninterrupted baseline run, then SIGKILL at --kills seeded
          random moments (once a drawn number of snapshots exists): every
          final-named *.h5 must open with finite /fields, the .xdmf must
          parse and point only at existing files and datasets, and
          history.csv must end at a line boundary with the header's column
          count on every line. Then the deck runs again into a killed run's
          output folder and must leave no *.tmp behind.
  full    the output folder on a 300 KiB tmpfs, and a file-size limit just
          above (and one below) one snapshot's size: exit 1, not a signal,
          at most 5 stderr lines with one "grainshock: error:" naming the file
          and the lack of space, no HDF5-DIAG, only valid files, no *.tmp,
          history.csv at a line boundary or absent.
  signal  SIGINT and SIGTERM mid-run (--signal-trials each): exit 130 / 143,
          one stderr line saying "interrupted", only valid files, no *.tmp.

Usage (needs h5py; tools/gs_python finds a Python that has it; mounting the
tmpfs needs root or unprivileged user namespaces, else that check is skipped):
  python3 tests/faults/fault_injection.py --binary build/bin/grainshock [--seed 1]
      [--kills 10] [--signal-trials 3] [--keep-dir DIR]

Exit status 0 when no check failed, 1 otherwise; one line per failed check
names a kept reproducer folder (deck.yaml, stdout.txt, stderr.txt, the output)
and the command line.
"""
import argparse
import dataclasses
import os
import random
import re
import resource
import shlex
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "support"))
try:
    from run_checks import FailureKeeper, child_environment, first_line, read_snapshot, signal_name
except ImportError:
    sys.exit("fault_injection: needs h5py and numpy (apt-get install python3-h5py), or run it through tools/gs_python")

REPO = Path(__file__).resolve().parents[2]
DECK = REPO / "inputs" / "shock_cylinder_2d.yaml"
OUTPUT_SUBDIR = "gs_out"
SMALL_RUN = ["mesh.cells=[64,32]", "mesh.block_cells=[16,16]", "output.dt=5e-6", "output.history_every=1"]
# About 800 steps and 400 snapshots: about 5 s on one core.
LONG_RUN = SMALL_RUN + ["problem.t_end=2.0e-3"]
RERUN_STEPS = 2
# A run that would fill far more than the tmpfs or the size limit allows; it stops at the first failed write.
DISK_FULL_RUN = SMALL_RUN + ["problem.t_end=2.0e-3", "problem.max_steps=200"]
TMPFS_SIZE = "300k"
BASELINE_TIMEOUT_S = 120
RUN_TIMEOUT_S = 60
EXIT_AFTER_SIGNAL_TIMEOUT_S = 30
# Faults strike once a drawn number of snapshots exists (not after a drawn
# time, which a loaded machine stretches), a few milliseconds later.
POLL_S = 0.002
MAX_EXTRA_DELAY_S = 0.01
# Snapshots of the long run, where the baseline run gave no count.
FALLBACK_SNAPSHOTS = 100
EXIT_RUN_ERROR = 1
EXPECTED_EXIT_ON = {signal.SIGINT: 130, signal.SIGTERM: 143}
MAX_ERROR_LINES = 5
SPACE_PROBLEM = re.compile(r"no space|space left|disk full|file too large|too large|size limit|EFBIG|ENOSPC|quota",
                           re.I)
# How many of a list of like problems (missing files, bad lines) are spelled out.
SHOWN = 3


# ---- checks on the files a run left ----

def summarised(what, items):
    shown = ", ".join(items[:SHOWN]) + (f" and {len(items) - SHOWN} more" if len(items) > SHOWN else "")
    return f"{what}: {shown}"


def xdmf_problems(path, datasets):
    """The XDMF at PATH must be XML whose HDF references name files in DATASETS (file name ->
    dataset paths, the final-named snapshots present) and datasets in them."""
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as e:
        return [f"{path.name}: not well-formed XML ({e})"]
    missing_files, missing_sets = set(), set()
    for item in root.iter("DataItem"):
        if item.get("Format") != "HDF":
            continue
        file_name, _, dataset = (item.text or "").strip().partition(":")
        dataset = dataset.split("|", 1)[0]  # Xdmf3's inline hyperslab selection
        if file_name not in datasets:
            missing_files.add(file_name)
        elif dataset not in datasets[file_name]:
            missing_sets.add(f"{file_name}:{dataset}")
    problems = []
    if missing_files:
        problems.append(summarised(f"{path.name} points at missing files", sorted(missing_files)))
    if missing_sets:
        problems.append(summarised(f"{path.name} points at missing datasets", sorted(missing_sets)))
    return problems


def history_problems(path):
    """history.csv, where present, must end at a line boundary with as many columns on each line as the header."""
    if not path.exists():
        return []
    data = path.read_bytes()
    if not data:
        return []
    problems = [] if data.endswith(b"\n") else [f"{path.name} ends inside a line: {data[-40:]!r}"]
    lines = data.split(b"\n")[:-1] if data.endswith(b"\n") else data.split(b"\n")
    columns = lines[0].count(b",")
    bad = [str(n + 1) for n, line in enumerate(lines) if line.count(b",") != columns]
    if bad:
        problems.append(summarised(f"{path.name} lines with other than the header's {columns} commas", bad))
    return problems


def output_problems(folder, allow_tmp=False):
    """Everything wrong with the output folder a run left (a killed run may leave *.tmp)."""
    temporaries = sorted(p.name for p in folder.glob("*.tmp"))
    problems = [] if allow_tmp or not temporaries else [summarised("left behind", temporaries)]
    datasets, broken = {}, []
    for path in sorted(folder.glob("*.h5")):
        problem, datasets[path.name] = read_snapshot(path)
        if problem:
            broken.append(problem)
    if broken:
        problems.append(summarised(f"{len(broken)} bad snapshots", broken))
    for index in sorted(folder.glob("*.xdmf")):
        problems += xdmf_problems(index, datasets)
    return problems + history_problems(folder / "history.csv")


# ---- running the binary ----

@dataclasses.dataclass
class Case:
    """One check's run: its folder (deck.yaml, stdout.txt, stderr.txt, the output) and how it is disturbed."""
    name: str
    folder: Path
    args: list
    prefix: list = dataclasses.field(default_factory=list)  # a command the binary runs under (unshare)
    how: str = ""  # the fault, in words, for the reproducer

    @property
    def out(self):
        return self.folder / OUTPUT_SUBDIR

    def command(self, binary):
        # Relative output.dir: a kept reproducer, run from its folder, writes beside itself.
        return self.prefix + [str(binary), "deck.yaml"] + self.args + [f"output.dir={OUTPUT_SUBDIR}"]

    def stderr(self):
        return (self.folder / "stderr.txt").read_text(errors="replace")

    def stdout(self):
        return (self.folder / "stdout.txt").read_text(errors="replace")


def new_case(work, name, args):
    folder = work / name
    folder.mkdir()
    shutil.copy(DECK, folder / "deck.yaml")
    return Case(name, folder, args)


CHILD_ENV = child_environment()


def start(case, binary, **popen_args):
    with open(case.folder / "stdout.txt", "wb") as out, open(case.folder / "stderr.txt", "wb") as err:
        return subprocess.Popen(case.command(binary), cwd=case.folder, stdin=subprocess.DEVNULL, stdout=out,
                                stderr=err, env=CHILD_ENV, **popen_args)


def wait(proc, timeout):
    """The exit status, or None after killing a process that did not end within TIMEOUT seconds."""
    try:
        return proc.wait(timeout=timeout)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait()
        return None


def exit_problems(case, rc, expected, timeout):
    if rc is None:
        return [f"hung: no exit within {timeout} s"]
    if rc < 0:
        return [f"killed by {signal_name(-rc)} instead of exiting {expected}"]
    if rc != expected:
        return [f"exit {rc}, expected {expected} (stderr: {first_line(case.stderr())!r})"]
    return []


def count_snapshots(folder):
    try:
        return sum(1 for entry in os.scandir(folder) if entry.name.endswith(".h5"))
    except FileNotFoundError:
        return 0


def disturb_at(case, binary, snapshots, extra_delay, sig):
    """Starts CASE, sends SIG EXTRA_DELAY seconds after SNAPSHOTS final-named snapshots exist,
    and returns (exit status, whether it had already ended)."""
    proc = start(case, binary)
    deadline = time.monotonic() + BASELINE_TIMEOUT_S
    while proc.poll() is None and count_snapshots(case.out) < snapshots and time.monotonic() < deadline:
        time.sleep(POLL_S)
    time.sleep(extra_delay)
    ended = proc.poll() is not None
    if not ended:
        proc.send_signal(sig)
    return wait(proc, EXIT_AFTER_SIGNAL_TIMEOUT_S), ended


class Report:
    """Counts checks and prints one line per failure; failed cases' folders are kept, passed ones removed."""

    def __init__(self, binary, keep_dir):
        self.binary = binary
        self.keeper = FailureKeeper(keep_dir, "grainshock-faults-failures-")
        self.passed = self.failed = self.skipped = 0

    def record(self, case, problems):
        if not problems:
            self.passed += 1
            print(f"ok   {case.name}{': ' + case.how if case.how else ''}", flush=True)
            shutil.rmtree(case.folder)
            return
        self.failed += 1
        kept = self.keeper.keep(case.folder)
        how = f" ({case.how})" if case.how else ""
        print(f"FAIL {case.name}: {'; '.join(problems)} | reproduce{how}: cd {shlex.quote(str(kept))} && "
              f"{shlex.join(case.command(self.binary))}", flush=True)

    def skip(self, reason):
        self.skipped += 1
        print(f"SKIP: {reason}", flush=True)


# ---- a. SIGKILL ----

def baseline(binary, work, report):
    """Runs the long deck undisturbed; returns its number of snapshots and one snapshot's size
    (None where unknown)."""
    case = new_case(work, "kill-baseline", LONG_RUN)
    began = time.monotonic()
    rc = wait(start(case, binary), BASELINE_TIMEOUT_S)
    seconds = time.monotonic() - began
    snapshots = sorted(case.out.glob("*.h5"))
    size = snapshots[0].stat().st_size if snapshots else None
    problems = exit_problems(case, rc, 0, BASELINE_TIMEOUT_S) + output_problems(case.out)
    case.how = f"undisturbed, {seconds:.1f} s"
    report.record(case, problems)
    return (len(snapshots) if rc == 0 else FALLBACK_SNAPSHOTS), size


def fault_moment(rng, first, last_fraction, snapshots):
    """A snapshot count from FIRST to LAST_FRACTION of the run's SNAPSHOTS, and a delay after it."""
    return rng.randint(first, max(first, int(last_fraction * snapshots))), rng.uniform(0, MAX_EXTRA_DELAY_S)


def moment_text(sig, count, delay):
    return f"kill -{sig.name[3:]} {delay * 1000:.1f} ms after {count} snapshots exist"


def kill_checks(binary, work, report, rng, kills, snapshots):
    killed = []
    for n in range(1, kills + 1):
        case = new_case(work, f"kill-{n:02d}", LONG_RUN)
        count, delay = fault_moment(rng, 1, 0.95, snapshots)
        _, ended = disturb_at(case, binary, count, delay, signal.SIGKILL)
        case.how = moment_text(signal.SIGKILL, count, delay) + (" (the run had already ended)" if ended else "")
        killed.append((case, output_problems(case.out, allow_tmp=True)))
    # Copied before the killed runs' folders are recorded (and the passed ones removed).
    rerun = rerun_case(work, [case for case, _ in killed])
    for case, problems in killed:
        report.record(case, problems)
    rc = wait(start(rerun, binary), RUN_TIMEOUT_S)
    report.record(rerun, exit_problems(rerun, rc, 0, RUN_TIMEOUT_S) + output_problems(rerun.out))


def rerun_case(work, killed):
    """The same deck, a few steps, into a copy of the killed run's output with the most *.tmp left.
    gs_out.before keeps that state for the reproducer."""
    source = max(killed, key=lambda c: (len(list(c.out.glob("*.tmp"))), c.out.exists()))
    # The killed run's final files are another run's output: --overwrite replaces them.
    case = new_case(work, "kill-rerun", LONG_RUN + [f"problem.max_steps={RERUN_STEPS}", "--overwrite"])
    source.out.mkdir(exist_ok=True)
    shutil.copytree(source.out, case.out)
    shutil.copytree(source.out, case.folder / "gs_out.before")
    leftovers = len(list(case.out.glob("*.tmp")))
    case.how = (f"into the output {source.name} left, with {leftovers} *.tmp; "
                f"first: rm -rf {OUTPUT_SUBDIR} && cp -a gs_out.before {OUTPUT_SUBDIR}")
    return case


# ---- b. no space, file size limit ----

def full_problems(case, rc, output_folder):
    """What is wrong with how a run that ran out of space (or file size) ended."""
    problems = exit_problems(case, rc, EXIT_RUN_ERROR, RUN_TIMEOUT_S)
    if rc is not None and rc >= 128:
        problems.append(f"exit {rc}: killed by {signal_name(rc - 128)} under the shell")
    lines = case.stderr().splitlines()
    if len(lines) > MAX_ERROR_LINES:
        problems.append(f"{len(lines)} lines on stderr (at most {MAX_ERROR_LINES})")
    errors = [l for l in lines if l.startswith("grainshock: error:")]
    if not any(OUTPUT_SUBDIR in l and SPACE_PROBLEM.search(l) for l in errors):
        problems.append(f"no 'grainshock: error:' line names the file and the lack of space "
                        f"(first: {(errors or lines or [''])[0][:200]!r})")
    if "HDF5-DIAG" in case.stdout() + case.stderr():
        problems.append("HDF5-DIAG error stack printed")
    return problems + output_problems(output_folder)


def mount_tmpfs(path):
    """Mounts a small tmpfs on PATH; returns None, or why it could not."""
    try:
        r = subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={TMPFS_SIZE}", "tmpfs", str(path)],
                           capture_output=True, text=True, timeout=30)
    except (OSError, subprocess.TimeoutExpired) as e:
        return str(e)
    return None if r.returncode == 0 else first_line(r.stderr) or f"mount exit {r.returncode}"


# In a private mount namespace: mount the tmpfs, run the binary on it, copy what
# it left to gs_out.seen (the tmpfs goes with the namespace), exit as the binary did.
UNSHARE_SCRIPT = ('mount -t tmpfs -o size="$1" tmpfs "$2" || exit 125; shift 2; "$@"; rc=$?; '
                  f'cp -a {OUTPUT_SUBDIR}/. gs_out.seen/; exit $rc')


def unshare_prefix(case):
    """The command prefix that runs CASE on a tmpfs in a user + mount namespace, or why there is none."""
    probe = ["unshare", "-rm", "mount", "-t", "tmpfs", "-o", f"size={TMPFS_SIZE}", "tmpfs", OUTPUT_SUBDIR]
    try:
        r = subprocess.run(probe, cwd=case.folder, capture_output=True, text=True, timeout=30)
    except (OSError, subprocess.TimeoutExpired) as e:
        return None, str(e)
    if r.returncode != 0:
        return None, first_line(r.stderr) or f"unshare exit {r.returncode}"
    return ["unshare", "-rm", "sh", "-c", UNSHARE_SCRIPT, "sh", TMPFS_SIZE, OUTPUT_SUBDIR], None


def tmpfs_check(binary, work, report):
    case = new_case(work, "full-tmpfs", DISK_FULL_RUN)
    case.out.mkdir()
    case.how = f"output folder on a {TMPFS_SIZE} tmpfs: mount -t tmpfs -o size={TMPFS_SIZE} tmpfs {OUTPUT_SUBDIR} first"
    reason = mount_tmpfs(case.out) if os.geteuid() == 0 else "not root"
    if reason is None:
        try:
            rc = wait(start(case, binary), RUN_TIMEOUT_S)
            problems = full_problems(case, rc, case.out)
        finally:
            unmount(case.out)
        report.record(case, problems)
        return
    case.prefix, unshare_reason = unshare_prefix(case)
    if case.prefix is None:
        report.skip(f"cannot mount tmpfs: {reason}; unshare -rm: {unshare_reason}")
        shutil.rmtree(case.folder)
        return
    (case.folder / "gs_out.seen").mkdir()
    case.how = f"output folder on a {TMPFS_SIZE} tmpfs in a private mount namespace, its files copied to gs_out.seen"
    rc = wait(start(case, binary), RUN_TIMEOUT_S)
    report.record(case, full_problems(case, rc, case.folder / "gs_out.seen"))


def unmount(path):
    r = subprocess.run(["umount", str(path)], capture_output=True, text=True, timeout=30)
    if r.returncode != 0:
        print(f"fault_injection: warning: cannot unmount {path}: {first_line(r.stderr)}", file=sys.stderr)


def fsize_check(binary, work, report, name, limit):
    case = new_case(work, name, DISK_FULL_RUN)
    case.how = f"file size limit {limit} bytes: put prlimit --fsize={limit} -- before the command"
    # The child gets SIGXFSZ back to its default (subprocess restores it), as from a shell.
    proc = start(case, binary, preexec_fn=lambda: resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit)))
    rc = wait(proc, RUN_TIMEOUT_S)
    report.record(case, full_problems(case, rc, case.out))


def disk_full_checks(binary, work, report, snapshot_size):
    tmpfs_check(binary, work, report)
    # Above one snapshot: the snapshots fit but the growing XDMF index soon does not.
    fsize_check(binary, work, report, "full-fsize-above-snapshot", snapshot_size + 4096)
    # Below one snapshot: HDF5 itself hits the limit.
    fsize_check(binary, work, report, "full-fsize-below-snapshot", snapshot_size // 2)


# ---- c. SIGINT, SIGTERM ----

def signal_checks(binary, work, report, rng, trials, snapshots):
    for sig, expected in EXPECTED_EXIT_ON.items():
        for n in range(1, trials + 1):
            case = new_case(work, f"{sig.name.lower()}-{n}", LONG_RUN)
            # Mid-run: after the first snapshots, well before the end.
            count, delay = fault_moment(rng, 2, 0.8, snapshots)
            rc, ended = disturb_at(case, binary, count, delay, sig)
            case.how = moment_text(sig, count, delay)
            problems = ["the run ended before the signal came"] if ended else []
            problems += exit_problems(case, rc, expected, EXIT_AFTER_SIGNAL_TIMEOUT_S)
            said = [l for l in case.stderr().splitlines() if "interrupted" in l]
            if len(said) != 1:
                problems.append(f"{len(said)} stderr lines say 'interrupted', expected 1 "
                                f"(stderr: {first_line(case.stderr())!r})")
            report.record(case, problems + output_problems(case.out))


def parse_args():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--binary", required=True, type=Path, help="grainshock executable")
    p.add_argument("--seed", type=int, default=1, help="seed of the kill and signal delays")
    p.add_argument("--kills", type=int, default=10, help="SIGKILL checks")
    p.add_argument("--signal-trials", type=int, default=3, help="checks per signal (SIGINT, SIGTERM)")
    p.add_argument("--keep-dir", help="where failed checks are kept (default: a new temporary folder)")
    return p.parse_args()


def main():
    args = parse_args()
    binary = args.binary.resolve()
    if not binary.is_file():
        sys.exit(f"fault_injection: no binary at {binary}")
    # SIGTERM (a timeout, a cancelled CI job) ends it through the clean-up below, like Ctrl-C.
    signal.signal(signal.SIGTERM, lambda signum, frame: sys.exit(128 + signum))
    rng = random.Random(args.seed)
    report = Report(binary, args.keep_dir)
    work = Path(tempfile.mkdtemp(prefix="grainshock-faults-"))
    began = time.monotonic()
    try:
        snapshots, snapshot_size = baseline(binary, work, report)
        kill_checks(binary, work, report, rng, args.kills, snapshots)
        # One snapshot of 64x32 cells and 6 fields is about 96 KB.
        disk_full_checks(binary, work, report, snapshot_size or 96 * 1024)
        signal_checks(binary, work, report, rng, args.signal_trials, snapshots)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    print(f"faults: wall time {time.monotonic() - began:.1f} s, seed {args.seed}"
          + (f", {report.skipped} skipped" if report.skipped else ""))
    if report.failed:
        print(f"faults: reproducers kept in {report.keeper.keep_dir}")
    print(f"faults: {report.passed} passed, {report.failed} failed")
    return 1 if report.failed else 0


if __name__ == "__main__":
    sys.exit(main())
