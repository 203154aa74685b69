"""tools/sweep: run a matrix of grainshock decks and summarise them.

  tools/sweep run BASE.yaml MATRIX.yaml --out SWEEPDIR [-j N] [--binary PATH] [--summary-only]
  tools/sweep slurm BASE.yaml MATRIX.yaml --out SWEEPDIR [--partition P] [--time T]
                    [--cpus-per-task C] [-j J] [--submit | --dry-run]
  tools/sweep run-one SWEEPDIR I
  tools/sweep summary SWEEPDIR

Exit status: 0 every point ran ok; 1 a run failed (or, for summary, a point
is not ok; for slurm --submit, sbatch failed); 2 bad input (matrix, deck key,
usage: nothing was run); 130/143 stopped by SIGINT/SIGTERM.
"""
import argparse
import os
import sys

from .errors import SweepError

EPILOG = """matrix file (YAML):
  product: {KEY: [v1, v2], ...}        every combination
  zip: {KEY: [a1, a2], KEY2: [b1, b2]}  walked together (or a list of such groups)
  base_overrides: [KEY=VALUE, ...]     applied to every point
  collect: {NAME: {history: {column: C, at: T|end}}, NAME2: {history_max: {column: C}},
            NAME3: {field: {name: F, at: T, stat: max|min|mean}},
            NAME4: {front: {field: bin1.alpha, threshold: 5e-5, at: T}}}
  plot: {x: KEY, y: NAME}              summary.png (default: first key, first collect)
  name: "d{granular.bins[1].diameter}"  run folder names (default: key-value pairs)
KEY is a deck path: mesh.cells, numerics.limiter, granular.bins[1].diameter,
initial.regions[0].state.p (inside {...} quote keys with [N]: {"a.b[0].c": [1, 2]}).
Example: inputs/sweeps/six_bins_sizes.yaml; more in tools/sweep_lib/README.md."""


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        sys.stderr.write("sweep: error: %s (see tools/sweep --help)\n" % message)
        sys.exit(2)


def _positive(text):
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError("expected a positive integer, got '%s'" % text)
    if v < 1:
        raise argparse.ArgumentTypeError("expected a positive integer, got '%s'" % text)
    return v


def _nonneg(text):
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError("expected an integer >= 0, got '%s'" % text)
    if v < 0:
        raise argparse.ArgumentTypeError("expected an integer >= 0, got '%s'" % text)
    return v


def make_parser():
    p = _Parser(prog="tools/sweep", description=__doc__.split("\n\n")[0],
                formatter_class=argparse.RawDescriptionHelpFormatter, epilog=EPILOG)
    sub = p.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)

    def common(sp):
        sp.add_argument("base", metavar="BASE.yaml", help="the base deck")
        sp.add_argument("matrix", metavar="MATRIX.yaml", help="the matrix file")
        sp.add_argument("--out", required=True, metavar="SWEEPDIR", help="the sweep folder (created; reused on a rerun)")
        sp.add_argument("--binary", metavar="PATH", help="the solver (default: build/bin/grainshock of this checkout)")

    r = sub.add_parser("run", help="run every point locally, N at a time, then write the summary",
                       formatter_class=argparse.RawDescriptionHelpFormatter, epilog=EPILOG)
    common(r)
    r.add_argument("-j", "--jobs", type=_positive, default=1, metavar="N", help="runs at a time (default 1)")
    r.add_argument("--threads", type=_positive, metavar="T",
                   help="OMP_NUM_THREADS of each run (default: $OMP_NUM_THREADS, else CPUs / N)")
    r.add_argument("--summary-only", action="store_true",
                   help="run nothing: write the folders and the summary of what has run")

    s = sub.add_parser("slurm", help="write the folders and a Slurm job array script (sweep.sbatch); --submit it",
                       formatter_class=argparse.RawDescriptionHelpFormatter, epilog=EPILOG)
    common(s)
    s.add_argument("--partition", metavar="P")
    s.add_argument("--time", metavar="T", help="time limit per run (Slurm format, e.g. 00:30:00)")
    s.add_argument("--cpus-per-task", type=_positive, default=1, metavar="C",
                   help="CPUs per run, also its OMP_NUM_THREADS (default 1)")
    s.add_argument("-j", "--max-parallel", type=_nonneg, default=0, metavar="J",
                   help="array tasks at a time (%%J of --array; default: all)")
    s.add_argument("--sbatch-option", action="append", default=[], metavar="OPT",
                   help="an extra #SBATCH line, e.g. --sbatch-option=--account=abc (repeatable)")
    g = s.add_mutually_exclusive_group()
    g.add_argument("--submit", action="store_true", help="submit the array with sbatch and print the job id")
    g.add_argument("--dry-run", action="store_true", help="write everything, submit nothing (the default)")
    s.add_argument("--wait", action="store_true", help="with --submit: wait for the array (sbatch --wait), then summarise")

    o = sub.add_parser("run-one", help="run point I of SWEEPDIR (what run and the job array call)")
    o.add_argument("sweepdir", metavar="SWEEPDIR")
    o.add_argument("index", type=_nonneg, metavar="I")
    o.add_argument("--binary", metavar="PATH", help="override the solver recorded in sweep.json")

    m = sub.add_parser("summary", help="write SWEEPDIR/summary.csv and summary.png from the runs' outputs")
    m.add_argument("sweepdir", metavar="SWEEPDIR")
    m.add_argument("--no-plot", action="store_true", help="summary.csv only")
    return p


def _binary(arg):
    from .runner import DEFAULT_BINARY
    b = os.path.abspath(arg) if arg else os.environ.get("GRAINSHOCK_BINARY") or DEFAULT_BINARY
    if not os.path.exists(b):
        raise SweepError("solver binary not found: %s (build it, or pass --binary PATH)" % b)
    return os.path.abspath(b)


def _prepare(args):
    """Validate the matrix against the base deck and the solver's keys, and
    write the sweep folder. Nothing is written when anything is wrong."""
    from . import deck, matrix, runner
    binary = _binary(args.binary)
    schema = deck.load_schema(binary)
    if schema is None:
        print("sweep: warning: '%s --keys' gave no key list; deck keys are checked against the base deck only"
              % binary, file=sys.stderr)
    sw = matrix.load_and_build(args.base, args.matrix, schema)
    command = " ".join(["tools/sweep"] + sys.argv[1:])
    man = runner.write_sweep(args.out, sw, args.base, args.matrix, binary, command)
    return man


def cmd_run(args):
    from . import runner, summary
    _prepare(args)
    sweepdir = os.path.abspath(args.out)
    failed = 0
    if not args.summary_only:
        failed = runner.run_local(sweepdir, args.jobs, args.threads)
    notok = summary.write_summary(sweepdir)
    return 1 if (failed or notok) else 0


def cmd_slurm(args):
    from . import runner, slurm
    man = _prepare(args)
    sweepdir = os.path.abspath(args.out)
    todo = slurm.pending(sweepdir, man)
    n = len(man["points"])
    if not todo:
        print("sweep: all %d points of %s are complete; nothing to submit (tools/sweep summary %s)" % (
            n, sweepdir, sweepdir))
        return 0
    path = slurm.write_sbatch(sweepdir, man, todo, args.partition, args.time, args.cpus_per_task,
                              args.max_parallel or None, args.sbatch_option)
    done = n - len(todo)
    print("sweep: wrote %d run folders and %s (array of %d task%s%s)" % (
        n, path, len(todo), "" if len(todo) == 1 else "s",
        ", %d already complete" % done if done else ""))
    if not args.submit:
        if args.wait:
            raise SweepError("--wait needs --submit")
        print("sweep: dry run: submit with 'sbatch %s', then 'tools/sweep summary %s'" % (path, sweepdir))
        return 0
    job = slurm.submit(path, wait=args.wait)
    with open(os.path.join(sweepdir, "slurm", "jobs.txt"), "a") as fh:
        fh.write("%s %s\n" % (job, runner.now_iso()))
    print("sweep: submitted job array %s (%d task%s); when it has finished: tools/sweep summary %s" % (
        job, len(todo), "" if len(todo) == 1 else "s", sweepdir))
    print(job)
    if args.wait:
        from . import summary
        return 1 if summary.write_summary(sweepdir) else 0
    return 0


def cmd_run_one(args):
    from . import runner
    binary = os.path.abspath(args.binary) if args.binary else None
    return runner.run_one(args.sweepdir, args.index, binary)


def cmd_summary(args):
    from . import summary
    return 1 if summary.write_summary(args.sweepdir, plot=not args.no_plot) else 0


def main(argv=None):
    parser = make_parser()
    args = parser.parse_args(argv)
    if not args.command:
        parser.print_help()
        return 2
    try:
        from .yamlio import require_yaml
        require_yaml()
        return {"run": cmd_run, "slurm": cmd_slurm, "run-one": cmd_run_one, "summary": cmd_summary}[args.command](args)
    except SweepError as exc:
        if str(exc) != "interrupted":
            print("sweep: error: %s" % exc, file=sys.stderr)
        return exc.code
    except KeyboardInterrupt:
        print("sweep: interrupted", file=sys.stderr)
        return 130
