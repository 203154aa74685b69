"""SWEEPDIR/sweep.sbatch: a Slurm job array whose task i runs point i."""
import os
import re
import shlex
import shutil
import subprocess

from .errors import SweepError
from .runner import SWEEP_LAUNCHER, is_done, run_dir
from .yamlio import write_atomic

_TIME_RE = re.compile(r"^(\d+-)?\d+(:\d+){0,2}$|^\d+-\d+$")


def array_spec(indices):
    """[0,1,2,5,7,8] -> '0-2,5,7-8'."""
    out = []
    idx = sorted(indices)
    i = 0
    while i < len(idx):
        j = i
        while j + 1 < len(idx) and idx[j + 1] == idx[j] + 1:
            j += 1
        out.append(str(idx[i]) if i == j else "%d-%d" % (idx[i], idx[j]))
        i = j + 1
    return ",".join(out)


def write_sbatch(sweepdir, man, indices, partition=None, time_limit=None, cpus=1, max_parallel=None,
                 extra=(), job_name=None):
    sweepdir = os.path.abspath(sweepdir)
    if re.search(r"\s", sweepdir):
        raise SweepError("the sweep folder path '%s' has white space, which #SBATCH lines cannot hold" % sweepdir)
    if time_limit is not None and not _TIME_RE.match(time_limit):
        raise SweepError("--time: '%s' is not a Slurm time (MM, MM:SS, HH:MM:SS, D-HH[:MM[:SS]])" % time_limit)
    pts = man["points"]
    n = len(indices)
    j = max_parallel or n
    logs = os.path.join(sweepdir, "slurm")
    os.makedirs(logs, exist_ok=True)
    name = job_name or ("sweep-" + os.path.basename(sweepdir.rstrip("/")))
    lines = [
        "#!/bin/bash",
        "# tools/sweep job array for %s: task i runs point i of sweep.json" % sweepdir,
        "# (tools/sweep run-one SWEEPDIR i); its log goes to that point's run folder,",
        "# runs/<name>/slurm-<job>_<task>.out. Afterwards: tools/sweep summary %s" % sweepdir,
        "#SBATCH --job-name=%s" % re.sub(r"[^A-Za-z0-9._+-]", "_", name),
        "#SBATCH --array=%s%%%d" % (array_spec(indices), j),
        "#SBATCH --ntasks=1",
        "#SBATCH --cpus-per-task=%d" % cpus,
        "#SBATCH --output=%s/%%A_%%a.out" % logs,
    ]
    if partition:
        lines.append("#SBATCH --partition=%s" % partition)
    if time_limit:
        lines.append("#SBATCH --time=%s" % time_limit)
    for e in extra:
        lines.append("#SBATCH %s" % e)
    names = " ".join(shlex.quote(p["name"]) for p in pts)
    lines += [
        "set -u",
        "sweepdir=%s" % shlex.quote(sweepdir),
        "names=(%s)" % names,
        'task="${SLURM_ARRAY_TASK_ID:?not a job array task}"',
        'rundir="$sweepdir/runs/${names[$task]}"',
        'exec >>"$rundir/slurm-${SLURM_ARRAY_JOB_ID:-0}_${task}.out" 2>&1',
        'export OMP_NUM_THREADS="${SLURM_CPUS_PER_TASK:-%d}"' % cpus,
        'echo "tools/sweep: task $task (${names[$task]}) on $(hostname) at $(date -Is), OMP_NUM_THREADS=$OMP_NUM_THREADS"',
        "exec %s run-one \"$sweepdir\" \"$task\"" % shlex.quote(SWEEP_LAUNCHER),
        "",
    ]
    path = os.path.join(sweepdir, "sweep.sbatch")
    write_atomic(path, "\n".join(lines))
    os.chmod(path, 0o755)
    return path


def pending(sweepdir, man):
    return [p["index"] for p in man["points"] if not is_done(sweepdir, p)]


def submit(path, wait=False):
    sbatch = shutil.which("sbatch")
    if not sbatch:
        raise SweepError("sbatch not found on PATH (is Slurm installed here? scripts/setup_slurm.sh starts "
                         "a single-node one)", code=1)
    argv = [sbatch, "--parsable"] + (["--wait"] if wait else []) + [path]
    try:
        res = subprocess.run(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True,
                             timeout=None if wait else 120)
    except subprocess.TimeoutExpired:
        raise SweepError("sbatch did not answer in 120 s", code=1)
    job = res.stdout.strip().splitlines()[0].split(";")[0] if res.stdout.strip() else ""
    if res.returncode != 0 and not (wait and job):
        msg = (res.stderr.strip().splitlines() or ["exit %d" % res.returncode])[-1]
        raise SweepError("sbatch failed: %s" % msg, code=1)
    return job


def run_dirs(sweepdir, man):
    return [run_dir(sweepdir, p) for p in man["points"]]
