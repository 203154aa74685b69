"""Runs decks on 1, 2 and 4 MPI ranks and checks that every rank count
writes the same output (on several ranks every rank writes its blocks of
each snapshot and checkpoint through parallel HDF5): every snapshot's fields and block layout bit for
bit, history.csv's step, time and dt exactly and its totals to round-off
(rank-wise partial sums are added in another order). Then a run split over
ranks and restarted on another number of ranks must end bit for bit where
the one-rank run ends (also after SIGTERM to one rank, and after kill -9
of all ranks mid-run), and bad input or a failing run under mpirun must
stop every rank with the one-rank exit code instead of hanging.

usage: gs_python rank_independence.py --binary BIN --source SRC --work DIR
"""
import argparse
import csv
import os
import random
import re
import shutil
import signal
import subprocess
import sys
import time

import h5py
import numpy as np

# Passive OpenMP waits: spinning threads of oversubscribed ranks slow each other ~10x.
ENV = dict(os.environ, OMP_PROC_BIND="false", OMP_WAIT_POLICY="passive", OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
           OMPI_MCA_rmaps_base_oversubscribe="1")
TIMEOUT = 300


def mpirun(ranks, args, expect=0, threads=1):
    cmd = ["mpirun", "--oversubscribe", "--bind-to", "none", "-np", str(ranks)] + args
    env = dict(ENV, OMP_NUM_THREADS=str(threads))
    r = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=TIMEOUT)
    if r.returncode != expect:
        sys.exit(f"FAIL: {' '.join(cmd)} exited {r.returncode}, expected {expect}\n{r.stdout[-3000:]}\n{r.stderr[-3000:]}")
    return r


def datasets(group, prefix=""):
    for key in group:
        item = group[key]
        if isinstance(item, h5py.Group):
            yield from datasets(item, prefix + key + "/")
        else:
            yield prefix + key


def same_snapshot(a_path, b_path):
    with h5py.File(a_path) as a, h5py.File(b_path) as b:
        names = [n for n in datasets(a) if n.startswith(("fields/", "blocks/", "coordinates/"))]
        if not names:
            return f"{a_path}: no fields"
        for n in names:
            if n not in b:
                return f"{b_path}: no {n}"
            x, y = a[n][()], b[n][()]
            if x.shape != y.shape or x.tobytes() != y.tobytes():
                return f"{b_path}: {n} differs (max |diff| {np.max(np.abs(x - y)) if x.shape == y.shape else 'shape'})"
    return None


def read_history(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    return rows[0], np.array([[float(v) for v in r] for r in rows[1:]])


def compare_runs(ref_dir, other_dir, label):
    leftovers = [f for f in os.listdir(other_dir) if f.endswith(".tmp")]
    if leftovers:
        sys.exit(f"FAIL {label}: temporaries left behind: {leftovers}")
    snaps = sorted(f for f in os.listdir(ref_dir) if f.endswith(".h5"))
    if sorted(f for f in os.listdir(other_dir) if f.endswith(".h5")) != snaps or not snaps:
        sys.exit(f"FAIL {label}: snapshot files differ: {snaps} vs {sorted(os.listdir(other_dir))}")
    for s in snaps:
        why = same_snapshot(os.path.join(ref_dir, s), os.path.join(other_dir, s))
        if why:
            sys.exit(f"FAIL {label}: {why}")
    ha, a = read_history(os.path.join(ref_dir, "history.csv"))
    hb, b = read_history(os.path.join(other_dir, "history.csv"))
    if ha != hb or a.shape != b.shape:
        sys.exit(f"FAIL {label}: history.csv columns or rows differ")
    if not np.array_equal(a[:, :3], b[:, :3]):
        sys.exit(f"FAIL {label}: history.csv step/time/dt differ")
    # Totals are joined block by block in global order (mesh/block_reduction.hpp):
    # bit for bit. solid.clipped_mass alone is summed per rank, then over
    # ranks, at every stage: round-off.
    for c, name in enumerate(ha):
        x, y = a[:, c], b[:, c]
        same = np.array_equal(x, y, equal_nan=True)
        if name == "solid.clipped_mass":
            same = np.allclose(x, y, rtol=1e-12, atol=0)
        if not same:
            sys.exit(f"FAIL {label}: history.csv column {name} differs (max |diff| {np.nanmax(np.abs(x - y)):.3g})")
    print(f"ok {label}: {len(snaps)} snapshots and history.csv bitwise")


def check_load_line(stdout, label):
    """Several ranks report their compute per block-step: a positive mean and
    the slowest rank at or above it."""
    m = re.search(r"compute per block-step ([-+0-9.eE]+) ms \(mean of the ranks\), slowest ([0-9.]+)x the mean", stdout)
    if not m:
        sys.exit(f"FAIL {label}: no load-balance line in\n{stdout[-2000:]}")
    mean, slowest = float(m.group(1)), float(m.group(2))
    if not (mean > 0 and slowest >= 1.0):
        sys.exit(f"FAIL {label}: load-balance line with mean {mean} ms, slowest {slowest}x the mean")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--binary", required=True)
    ap.add_argument("--source", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--ranks", default="1,2,4")
    args = ap.parse_args()
    ranks = [int(r) for r in args.ranks.split(",")]
    shutil.rmtree(args.work, ignore_errors=True)
    os.makedirs(args.work)
    src = args.source
    cases = [
        ("sod_amr_1d", f"{src}/inputs/sod_amr.yaml", ["problem.t_end=0.1"]),
        ("shock_cylinder_2d_uniform", f"{src}/inputs/shock_cylinder_2d.yaml", ["problem.t_end=1.0e-4", "output.dt=5.0e-5"]),
        ("shock_cylinder_2d_amr", f"{src}/inputs/shock_cylinder_2d_amr.yaml", ["problem.t_end=2.0e-4", "output.dt=1.0e-4"]),
        ("periodic_dusty_disc_amr", f"{src}/tests/mpi/periodic_dusty_disc_amr.yaml", []),
        ("blast_box_3d", f"{src}/tests/mpi/blast_box_3d.yaml", []),
        # Curvilinear: halo blocks carry their own radial volumes and areas.
        ("granular_blast_1d_spherical", f"{src}/inputs/granular_blast_1d_spherical.yaml",
         ["mesh.block_cells=[20]", "problem.t_end=1.0e-4", "output.dt=5.0e-5"]),
        # Two gases with dust: the partial densities, alpha_g/(gamma-1) and
        # the face volume flux cross ranks like the rest.
        ("he_n2_dusty_tube", f"{src}/inputs/he_n2_dusty_tube.yaml",
         ["mesh.cells=[400]", "mesh.block_cells=[20]", "problem.t_end=1.0e-4", "output.dt=5.0e-5"]),
    ]
    for name, deck, overrides in cases:
        dirs = {}
        for n in ranks:
            d = os.path.join(args.work, f"{name}.np{n}")
            r = mpirun(n, [args.binary, deck, f"output.dir={d}"] + overrides)
            dirs[n] = d
            if n > 1:
                check_load_line(r.stdout, f"{name} np{n}")
        for n in ranks[1:]:
            compare_runs(dirs[ranks[0]], dirs[n], f"{name} np{ranks[0]} vs np{n}")
        if name == "periodic_dusty_disc_amr":  # threads do not change the bits either
            d = os.path.join(args.work, f"{name}.np1.threads2")
            mpirun(1, [args.binary, deck, f"output.dir={d}"] + overrides, threads=2)
            compare_runs(dirs[ranks[0]], d, f"{name} np{ranks[0]} one thread vs np1 two threads")

    # More ranks than blocks: two of four ranks hold nothing.
    few = {n: os.path.join(args.work, f"two_blocks.np{n}") for n in (1, 4)}
    for n, d in few.items():
        mpirun(n, [args.binary, f"{src}/inputs/sod.yaml", f"output.dir={d}", "mesh.block_cells=[200]",
                   "problem.t_end=0.05", "output.dt=0.025"])
    compare_runs(few[1], few[4], "two blocks on 4 ranks")

    # Checkpoint on 2 ranks half way, restart on 4 (and on 1): the same end.
    deck = f"{src}/inputs/shock_cylinder_2d_amr.yaml"
    whole = os.path.join(args.work, "restart.whole")
    mpirun(1, [args.binary, deck, f"output.dir={whole}", "problem.t_end=2.0e-4", "output.dt=1.0e-4"])
    for first, second in ((2, 4), (4, 1)):
        split = os.path.join(args.work, f"restart.np{first}to{second}")
        mpirun(first, [args.binary, deck, f"output.dir={split}", "problem.t_end=1.0e-4", "output.dt=1.0e-4",
                       "output.checkpoint_dt=1.0e-4"])
        mpirun(second, [args.binary, "--restart", os.path.join(split, "shock_cylinder_2d_amr.checkpoint"),
                        "problem.t_end=2.0e-4"])
        last = "shock_cylinder_2d_amr.00002.h5"
        why = same_snapshot(os.path.join(whole, last), os.path.join(split, last))
        if why:
            sys.exit(f"FAIL restart np{first} -> np{second}: {why}")
        print(f"ok restart: checkpoint on {first} ranks, restart on {second}, ends bitwise as one rank")

    # SIGTERM to one rank only (as a batch system's signal may reach one
    # first): every rank stops at the same step, a checkpoint is written,
    # mpirun exits 143; the run continued on 4 ranks ends bitwise as the
    # uninterrupted one-rank run.
    disc = f"{src}/tests/mpi/periodic_dusty_disc_amr.yaml"
    stopped = os.path.join(args.work, "sigterm")
    cmd = ["mpirun", "--oversubscribe", "--bind-to", "none", "-np", "2", args.binary, disc, f"output.dir={stopped}"]
    job = subprocess.Popen(cmd, env=ENV, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    history = os.path.join(stopped, "history.csv")
    deadline = time.time() + TIMEOUT
    while time.time() < deadline and job.poll() is None:
        if os.path.exists(history) and sum(1 for _ in open(history)) >= 4:  # header + steps 0, 10, 20
            break
        time.sleep(0.05)
    ranks_of_job = [pid for pid in subprocess.run(["pgrep", "-f", f"output.dir={stopped}"], capture_output=True,
                                                  text=True).stdout.split()
                    if open(f"/proc/{pid}/cmdline").read().split("\0")[0].endswith("grainshock")]
    if job.poll() is not None or len(ranks_of_job) != 2:
        sys.exit(f"FAIL sigterm: the run ended before the signal or has not 2 ranks ({ranks_of_job})")
    os.kill(int(ranks_of_job[-1]), signal.SIGTERM)
    out, err = job.communicate(timeout=TIMEOUT)
    if job.returncode != 143 or err.count("interrupted by SIGTERM") != 1:
        sys.exit(f"FAIL sigterm: exit {job.returncode} (expected 143), stderr:\n{err[-3000:]}")
    mpirun(4, [args.binary, "--restart", os.path.join(stopped, "periodic_dusty_disc_amr.checkpoint")])
    compare_runs(os.path.join(args.work, "periodic_dusty_disc_amr.np1"), stopped,
                 "SIGTERM to one of 2 ranks, continued on 4")

    # kill -9 of every rank at a random moment of a run that checkpoints
    # every 3 steps (so often during a parallel checkpoint write): the run
    # continued from what is on disk ends bitwise as the uninterrupted one.
    rng = random.Random(7)
    for attempt in range(3):
        killed = os.path.join(args.work, f"kill9.{attempt}")
        cmd = ["mpirun", "--oversubscribe", "--bind-to", "none", "-np", "2", args.binary, disc,
               f"output.dir={killed}", "output.checkpoint_every=3"]
        job = subprocess.Popen(cmd, env=ENV, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        checkpoint = os.path.join(killed, "periodic_dusty_disc_amr.checkpoint")
        deadline = time.time() + TIMEOUT
        while time.time() < deadline and job.poll() is None and not os.path.exists(checkpoint):
            time.sleep(0.02)
        time.sleep(rng.uniform(0.0, 1.0))
        pids = subprocess.run(["pgrep", "-f", f"output.dir={killed}"], capture_output=True, text=True).stdout.split()
        for pid in pids:
            try:
                os.kill(int(pid), signal.SIGKILL)
            except ProcessLookupError:
                pass
        job.wait(timeout=TIMEOUT)
        if not os.path.exists(checkpoint):
            sys.exit(f"FAIL kill -9: no checkpoint in {killed}")
        mpirun(2, [args.binary, "--restart", checkpoint])
        compare_runs(os.path.join(args.work, "periodic_dusty_disc_amr.np1"), killed,
                     f"kill -9 of 2 ranks (attempt {attempt + 1}), continued from the last checkpoint")

    # Failures stop every rank with the one-rank exit code.
    r = mpirun(2, [args.binary, deck, "mesh.cells=[96]"], expect=2)
    if r.stderr.count("grainshock: error") != 1:
        sys.exit(f"FAIL: a bad deck on 2 ranks should be reported once:\n{r.stderr}")
    bad = os.path.join(args.work, "nonphysical")
    # p = 1e299 on rank 0's half only: its energy flux overflows in the first step.
    r = mpirun(2, [args.binary, f"{src}/inputs/sod.yaml", f"output.dir={bad}", "mesh.block_cells=[10]",
                   "initial.regions[0].state.p=1e299"], expect=1)
    if r.stderr.count("non-physical state at step 1") != 1:
        sys.exit(f"FAIL: the non-physical cell on 2 ranks should be reported once:\n{r.stderr}")
    print("ok failures: bad input exits 2 and a non-physical run exits 1 on every rank, reported once")


if __name__ == "__main__":
    main()
