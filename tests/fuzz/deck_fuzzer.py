"""Mutation fuzzer for grainshock input decks.

Every deck in inputs/*.yaml is first shrunk to a run of a few milliseconds
(at most 16 cells per dimension, 3 steps); each shrunk deck must check and
run cleanly. Then --count variants, each with 1-3 mutations (deleted keys,
wrong types, extreme numbers, wrong list lengths, duplicate keys, junk
bytes, an extra YAML document, odd command-line overrides, regions outside
the domain, inverted boxes), are run with --check and for real. A variant
fails on a crash, a hang, an exit code other than 0/1/2, leaked internal
error text, an error without a "grainshock: " line, noisy stderr, a
successful run without a snapshot, an unreadable or non-finite snapshot, an
.xdmf that is not XML, a left-over *.tmp, or a deck --check accepted but the
run rejected as bad input.

Usage (needs h5py; tools/gs_python finds a Python that has it):
  python3 tests/fuzz/deck_fuzzer.py --binary build/bin/grainshock [--count 300] [--seed 1]
      [--jobs 2] [--keep-dir DIR] [--mem-limit-mb 4096]

300 variants take 20-30 s on 2 cores. Exit status 0 when everything
passed, 1 otherwise; one line per failing variant names a kept reproducer
(deck.yaml in its own folder under --keep-dir) and the command line.
"""
import argparse
import concurrent.futures
import copy
import dataclasses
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

import yaml

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "support"))
try:
    from run_checks import FailureKeeper, child_environment, first_line, read_snapshot, signal_name
except ImportError:
    sys.exit("deck_fuzzer: needs h5py and numpy (apt-get install python3-h5py), or run it through tools/gs_python")

REPO = Path(__file__).resolve().parents[2]
CHECK_TIMEOUT_S = 20
RUN_TIMEOUT_S = 30
MAX_CELLS = 16
SHORT_RUN_STEPS = 3
MAX_STDERR_LINES = 20
EXIT_INPUT_ERROR = 2
ALLOWED_EXIT_CODES = (0, 1, EXIT_INPUT_ERROR)
# Relative, so that each variant writes into its own working folder and a kept
# reproducer, rerun from its folder, writes beside itself. A mutation that
# deletes output.dir then writes to the default "output", in the same folder.
OUTPUT_SUBDIR = "out"
# Text that must never reach the user: crashes, uncaught exceptions, library
# error stacks. libstdc++ what() strings ("stoi", "vector::_M_range_check")
# name no std:: class, so they are matched on their own.
LEAKED_INTERNALS = re.compile(r"internal error|terminate called|Assertion|Segmentation|HDF5-DIAG|Kokkos::"
                              r"|std::\w+|\b_M_\w+|\bsto(?:i|l|ll|ul|ull|f|d|ld)\b")
# Keys whose mutation can make a run long (or endless): the variant gets
# problem.max_steps forced back to a few steps after its mutations.
RUN_LENGTH_KEYS = ("problem.max_steps", "problem.t_end", "mesh.cells")

EXTREME_NUMBERS = [
    "0", "-0", "-0.0", "-1", "1e-300", "1e300", "1.0e308", "-1e308", ".inf", "-.inf", ".nan",
    "2147483648", "9223372036854775808", "1" + "0" * 40, "1e-320", "4.9e-324", "1e400",
]
ODD_OVERRIDES = [
    "a.b=", "=x", "mesh.cells=[1,abc]", "granular.bins=[1]", "mesh.no_such_key=1", "no_such_section.key=1",
    "problem.t_end.deeper=1", "problem.t_end=1e-300", "numerics.cfl=1e-300", "output.dt=1e-300",
    "numerics.dt_max=1e-300", 'problem.name=<&"x', "problem.name=", "problem.name=" + "n" * 300,
    "--kokkos-threads=abc", "--kokkos-threads=100000",
]
# All invalid, so a variant carrying one ends quickly without the forced step limit.
ODD_MAX_STEPS_OVERRIDES = ["problem.max_steps=-1", "problem.max_steps=abc", "problem.max_steps=1.5",
                           "problem.max_steps=1e16"]
JUNK_INSERTS = [b"\x00", b"\xff\xfe", b"\xc3\x28", b"\xed\xa0\x80", b"\x80", b"[", b"{", b"]", b": :", b"\r", b"&a *b"]
OTHER_VALUES = [b"1", b"abc", b"[1, 2]", b"0.5", b"true", b"{a: 1}"]


class DeckLoader(yaml.SafeLoader):
    """YAML 1.2 reads 1.38e9 as a number; PyYAML's YAML 1.1 rules read a string."""


DeckLoader.add_implicit_resolver(
    "tag:yaml.org,2002:float", re.compile(r"^[-+]?[0-9]+(?:\.[0-9]*)?[eE][-+]?[0-9]+$"), list("-+0123456789"))


@dataclasses.dataclass
class Variant:
    name: str
    tree: object
    mutations: list  # the kinds of mutation drawn for it (none: an unmutated base deck)
    raw: dict = dataclasses.field(default_factory=dict)  # placeholder -> literal text put in the deck
    overrides: list = dataclasses.field(default_factory=list)
    descriptions: list = dataclasses.field(default_factory=list)
    touches_run_length: bool = False
    odd_max_steps: bool = False
    text: bytes = b""

    def args(self):
        """Command-line arguments after the deck, the forced step limit last so it wins."""
        forced = [f"problem.max_steps={SHORT_RUN_STEPS}"] if self.touches_run_length and not self.odd_max_steps else []
        return self.overrides + forced


# ---- paths into a parsed deck ----

def child_items(node):
    if isinstance(node, dict):
        return list(node.items())
    if isinstance(node, list):
        return list(enumerate(node))
    return []


def all_paths(node, prefix=()):
    """Every node below NODE as a tuple of keys and list indices."""
    for key, child in child_items(node):
        yield prefix + (key,)
        yield from all_paths(child, prefix + (key,))


def get_at(tree, path):
    for key in path:
        tree = tree[key]
    return tree


def key_text(path):
    text = ""
    for key in path:
        text += f"[{key}]" if isinstance(key, int) else ("." if text else "") + str(key)
    return text


def touches_run_length(key):
    """KEY (dotted, or '' for the whole deck) is or contains a key that bounds the run."""
    return key == "" or any(key.startswith(k) or k.startswith(key + ".") for k in RUN_LENGTH_KEYS)


def is_number(value):
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def as_corner(value, dim):
    """VALUE as a list of DIM floats, or None where an earlier mutation broke it."""
    if isinstance(value, list) and len(value) == dim and all(is_number(v) for v in value):
        return [float(v) for v in value]
    return None


def domain(tree):
    """(dim, lower, upper) of the mesh, or None where a mutation broke it."""
    mesh = tree.get("mesh") if isinstance(tree, dict) else None
    if not isinstance(mesh, dict) or mesh.get("dim") not in (1, 2, 3):
        return None
    dim = mesh["dim"]
    lower, upper = as_corner(mesh.get("lower"), dim), as_corner(mesh.get("upper"), dim)
    return (dim, lower, upper) if lower and upper else None


def regions(tree):
    initial = tree.get("initial") if isinstance(tree, dict) else None
    found = initial.get("regions") if isinstance(initial, dict) else None
    return [r for r in found if isinstance(r, dict)] if isinstance(found, list) else []


# ---- mutations of the parsed deck ----

def raw_literal(variant, literal):
    """A placeholder the dumper writes unquoted, replaced by LITERAL afterwards."""
    token = f"zzraw{len(variant.raw)}zz"
    variant.raw[token] = literal
    return token


def replace_at(variant, path, value):
    get_at(variant.tree, path[:-1])[path[-1]] = value
    variant.touches_run_length |= touches_run_length(key_text(path))


def delete_key(variant, rng):
    paths = list(all_paths(variant.tree))
    sections = [p for p in paths if len(p) == 1]
    # Whole sections are few among the leaves; give them a fair share.
    path = rng.choice(sections if sections and rng.random() < 0.25 else paths)
    del get_at(variant.tree, path[:-1])[path[-1]]
    variant.touches_run_length |= touches_run_length(key_text(path))
    return f"delete {key_text(path)}"


def wrong_type(variant, rng):
    path = rng.choice(list(all_paths(variant.tree)))
    node = get_at(variant.tree, path)
    if isinstance(node, dict):
        choices = [[1, 2], "abc", None, 3]
    elif isinstance(node, list):
        choices = [{"a": 1}, 7, None, "abc"]
    else:
        choices = ["abc", "'12.5'", [1, 2], {"a": 1}, True, None]
    value = rng.choice(choices)
    # A quoted number is the string that looks most like the number it replaces.
    replace_at(variant, path, raw_literal(variant, value) if value == "'12.5'" else value)
    return f"wrong type {key_text(path)}={value!r}"


def extreme_number(variant, rng):
    paths = [p for p in all_paths(variant.tree) if is_number(get_at(variant.tree, p))]
    if not paths:
        return None
    path = rng.choice(paths)
    literal = rng.choice(EXTREME_NUMBERS)
    replace_at(variant, path, raw_literal(variant, literal))
    return f"number {key_text(path)}={literal}"


def list_length(variant, rng):
    paths = [p for p in all_paths(variant.tree) if isinstance(get_at(variant.tree, p), list)]
    if not paths:
        return None
    path = rng.choice(paths)
    items = get_at(variant.tree, path)
    change = rng.choice(["empty", "one more", "one fewer"] if items else ["one more"])
    if change == "empty":
        items.clear()
    elif change == "one more":
        items.append(copy.deepcopy(items[-1]) if items else 1)
    else:
        items.pop()
    variant.touches_run_length |= touches_run_length(key_text(path))
    return f"list {key_text(path)}: {change}"


def outside_domain(variant, rng):
    """Moves a region or the shock wholly past the domain's upper (or lower) corner."""
    box = domain(variant.tree)
    if not box:
        return None
    _, lower, upper = box
    span = [max(abs(u - l), 1.0) for l, u in zip(lower, upper)]
    beyond = rng.choice([[u + 2 * s for u, s in zip(upper, span)], [l - 2 * s for l, s in zip(lower, span)]])
    targets = [r for r in regions(variant.tree) if r.get("shape") in ("halfspace", "box", "sphere")]
    initial = variant.tree.get("initial")
    shock = initial.get("shock") if isinstance(initial, dict) else None
    if isinstance(shock, dict):
        targets.append(shock)
    if not targets:
        return None
    target = rng.choice(targets)
    if target is shock or target["shape"] == "halfspace":
        target["position"] = beyond[0]
        what = "shock" if target is shock else "halfspace"
    elif target["shape"] == "box":
        target["lower"], target["upper"] = beyond, [b + s for b, s in zip(beyond, span)]
        what = "box"
    else:
        target["center"] = beyond
        what = "sphere"
    return f"{what} moved outside the domain to {beyond}"


def inverted_box(variant, rng):
    """Lower > upper: a box region's corners swapped, a region replaced by the domain
    turned inside out, or the mesh's own corners swapped."""
    box = domain(variant.tree)
    boxes = [r for r in regions(variant.tree) if r.get("shape") == "box"]
    options = ((["box"] if boxes else []) + (["mesh"] if box else [])
               + (["region"] if box and regions(variant.tree) else []))
    if not options:
        return None
    choice = rng.choice(options)
    if choice == "box":
        target = rng.choice(boxes)
        target["lower"], target["upper"] = target.get("upper"), target.get("lower")
        return "box region lower and upper swapped"
    _, lower, upper = box
    if choice == "mesh":
        variant.tree["mesh"]["lower"], variant.tree["mesh"]["upper"] = upper, lower
        return "mesh lower and upper swapped"
    target = rng.choice(regions(variant.tree))
    target.clear()
    target.update({"shape": "box", "lower": upper, "upper": lower, "state": {"T": 300.0, "p": 1.0e5}})
    return "region replaced by the domain as an inverted box"


# ---- mutations of the deck text ----

def line_at(text, offset):
    start = text.rfind(b"\n", 0, offset) + 1
    end = text.find(b"\n", offset)
    return text[start:end if end >= 0 else len(text)]


def text_touches_run_length(line):
    return any(k.encode() in line for k in ("problem", "max_steps", "t_end", "mesh", "cells"))


def duplicate_key(variant, rng):
    """Repeats a `key: value` inside its own map (block line or flow map) with another value."""
    block = list(re.finditer(rb"^( *)(- )?([A-Za-z_]\w*): *(\S.*)$", variant.text, re.M))
    flow = list(re.finditer(rb"\{[^{}\n]*\}", variant.text))
    if not block and not flow:
        return None
    if block and (not flow or rng.random() < 0.6):
        m = rng.choice(block)
        indent = m.group(1) + (b"  " if m.group(2) else b"")
        key, old = m.group(3), m.group(4)
        value = rng.choice([v for v in OTHER_VALUES if v != old])
        at = m.end()
        insert = b"\n" + indent + key + b": " + value
    else:
        m = rng.choice(flow)
        keys = re.findall(rb"([A-Za-z_]\w*):", m.group(0))
        if not keys:
            return None
        key = rng.choice(keys)
        value = rng.choice(OTHER_VALUES)
        at = m.end() - 1
        insert = b", " + key + b": " + value
    variant.touches_run_length |= text_touches_run_length(line_at(variant.text, at - 1))
    variant.text = variant.text[:at] + insert + variant.text[at:]
    return f"duplicate key {key.decode()}: {value.decode()}"


def junk_bytes(variant, rng):
    text = variant.text
    kind = rng.choice(["random", "fixed", "tab indent"])
    if kind == "tab indent":
        starts = [0] + [m.end() for m in re.finditer(rb"\n", text)]
        at, junk = rng.choice(starts), b"\t"
    elif kind == "random":
        at = rng.randrange(len(text) + 1)
        junk = bytes(rng.randrange(256) for _ in range(rng.randint(1, 8)))
    else:
        at, junk = rng.randrange(len(text) + 1), rng.choice(JUNK_INSERTS)
    variant.touches_run_length |= text_touches_run_length(line_at(text, at))
    variant.text = text[:at] + junk + text[at:]
    return f"junk {junk!r} at byte {at}"


def extra_document(variant, rng):
    junk = rng.choice([b"problem: {t_end: 1}\n", b"[unclosed\n", b"\xff\x00junk\n", b"--- \n...\n", b"- 1\n- 2\n"])
    variant.text += (b"" if variant.text.endswith(b"\n") else b"\n") + b"---\n" + junk
    return f"extra document {junk!r}"


# ---- command-line mutations ----

def odd_override(variant, rng):
    if not variant.odd_max_steps and rng.random() < 0.15:
        arg = rng.choice(ODD_MAX_STEPS_OVERRIDES)
        variant.odd_max_steps = True
    else:
        arg = rng.choice(ODD_OVERRIDES)
        variant.touches_run_length |= touches_run_length(arg.split("=", 1)[0])
    variant.overrides.append(arg)
    return f"override {arg if len(arg) < 60 else arg[:40] + '...'}"


TREE_MUTATIONS = {"delete": delete_key, "wrong_type": wrong_type, "number": extreme_number,
                  "list_length": list_length, "outside": outside_domain, "inverted": inverted_box}
TEXT_MUTATIONS = {"duplicate": duplicate_key, "junk": junk_bytes, "extra_document": extra_document}
ARG_MUTATIONS = {"override": odd_override}
ALL_MUTATIONS = {**TREE_MUTATIONS, **TEXT_MUTATIONS, **ARG_MUTATIONS}


def render(tree, raw):
    text = yaml.safe_dump(tree, sort_keys=False, default_flow_style=None, width=1000)
    for token, literal in raw.items():
        text = text.replace(token, literal)
    return text.encode()


def apply_mutations(variant, rng):
    """Tree mutations first, then the text is rendered and mutated, then the command line."""
    for stage in (TREE_MUTATIONS, TEXT_MUTATIONS, ARG_MUTATIONS):
        if stage is TEXT_MUTATIONS:
            variant.text = render(variant.tree, variant.raw)
        for kind in variant.mutations:
            if kind in stage:
                done = stage[kind](variant, rng)
                variant.descriptions.append(done or f"{kind}: nothing to mutate")


# ---- decks ----

def keep_regions_on_cells(deck):
    """On the coarse mesh a thin region may cover no cell centre, which the binary rejects:
    widen boxes and spheres to 1.5 cells and keep halfspace planes a cell inside the domain."""
    mesh = deck["mesh"]
    dx = [(u - l) / c for l, u, c in zip(mesh["lower"], mesh["upper"], mesh["cells"])]
    for region in regions(deck):
        if region["shape"] == "box":
            for d, h in enumerate(dx):
                centre = 0.5 * (region["lower"][d] + region["upper"][d])
                if region["upper"][d] - region["lower"][d] < 1.5 * h:
                    region["lower"][d], region["upper"][d] = centre - 0.75 * h, centre + 0.75 * h
        elif region["shape"] == "sphere":
            if "radius" not in region:  # a pocket sized by its energy: keep its state on a cell and a half
                region.pop("energy", None)
                region.pop("tnt_mass", None)
                region["radius"] = 0.0
            region["radius"] = max(region["radius"], 0.75 * max(dx))
        elif region["shape"] == "halfspace":
            d = "xyz".index(region.get("axis", "x"))
            low, high = mesh["lower"][d] + dx[d], mesh["upper"][d] - dx[d]
            region["position"] = min(max(region["position"], low), high)


def shrink(deck):
    """DECK made tiny: at most 16 cells a side in blocks of >= 2 cells, 3 steps, output in ./out."""
    small = copy.deepcopy(deck)
    mesh = small["mesh"]
    mesh["cells"] = [min(c, MAX_CELLS) for c in mesh["cells"]]
    mesh["block_cells"] = [c // 2 if c >= 8 and c % 2 == 0 else c for c in mesh["cells"]]
    keep_regions_on_cells(small)
    small["problem"]["max_steps"] = SHORT_RUN_STEPS
    small.setdefault("output", {})["dir"] = OUTPUT_SUBDIR
    return small


def load_bases(inputs):
    bases = {}
    for path in sorted(inputs.glob("*.yaml")):
        with open(path) as f:
            bases[path.stem] = shrink(yaml.load(f, Loader=DeckLoader))
    return bases


def make_variants(bases, count, seed):
    """The unmutated bases, then COUNT mutants; each draws from its own seeded RNG, so any one is reproducible."""
    variants = []
    for name, tree in bases.items():
        variants.append(Variant(f"base-{name}", copy.deepcopy(tree), []))
        variants[-1].text = render(tree, {})
    names = list(bases)
    for i in range(count):
        rng = random.Random(f"{seed}-{i}")
        base = names[i % len(names)]
        kinds = [rng.choice(list(ALL_MUTATIONS)) for _ in range(rng.randint(1, 3))]
        variants.append(Variant(f"{i:05d}-{base}", copy.deepcopy(bases[base]), kinds))
        apply_mutations(variants[-1], rng)
    return variants


# ---- running and judging ----

@dataclasses.dataclass
class Outcome:
    returncode: int  # None: it was killed after TIMEOUT seconds
    stdout: str
    stderr: str
    timeout: int


CHILD_ENV = child_environment()


def run_binary(cmd, cwd, timeout):
    try:
        p = subprocess.run(cmd, cwd=cwd, stdin=subprocess.DEVNULL, capture_output=True, timeout=timeout,
                           env=CHILD_ENV)
        return Outcome(p.returncode, p.stdout.decode(errors="replace"), p.stderr.decode(errors="replace"), timeout)
    except subprocess.TimeoutExpired as e:
        return Outcome(None, (e.stdout or b"").decode(errors="replace"), (e.stderr or b"").decode(errors="replace"),
                       timeout)


def process_problems(outcome):
    """What is wrong with how the process ended and what it printed."""
    rc = outcome.returncode
    if rc is None:
        return [f"hung: no exit within {outcome.timeout} s"]
    if rc < 0:
        return [f"killed by {signal_name(-rc)}"]
    problems = [] if rc in ALLOWED_EXIT_CODES else [f"exit code {rc}"]
    leaked = LEAKED_INTERNALS.search(outcome.stdout + outcome.stderr)
    if leaked:
        line = next(l for l in (outcome.stdout + outcome.stderr).splitlines() if leaked.group(0) in l)
        problems.append(f"printed {leaked.group(0)!r}: {line.strip()[:160]!r}")
    lines = outcome.stderr.splitlines()
    if rc != 0 and not any(l.startswith("grainshock: ") for l in lines):
        first = lines[0][:160] if lines else ""
        problems.append(f"exit {rc} without a 'grainshock: ' line on stderr (first line: {first!r})")
    if len(lines) > MAX_STDERR_LINES:
        problems.append(f"{len(lines)} lines on stderr (more than {MAX_STDERR_LINES})")
    return problems


def output_problems(folder, expect_snapshot):
    """Left-over temporaries, broken snapshots or XDMF, and (after a successful run) missing snapshots."""
    problems = [f"left behind {p.relative_to(folder)}" for p in sorted(folder.rglob("*.tmp"))]
    snapshots = sorted(folder.rglob("*.h5"))
    if expect_snapshot and not snapshots:
        problems.append("exit 0 but no .h5 file written")
    problems += [p for p in (read_snapshot(s)[0] for s in snapshots) if p]
    for index in sorted(folder.rglob("*.xdmf")):
        try:
            ET.parse(index)
        except ET.ParseError as e:
            problems.append(f"{index.name}: not well-formed XML ({e})")
    return problems


def run_step(cmd, folder, timeout, is_base, is_run):
    """Runs one step (--check or the run) and returns its outcome and the problems it showed."""
    outcome = run_binary(cmd, folder, timeout)
    found = process_problems(outcome)
    if is_base and not found and outcome.returncode != 0:
        found.append(f"unmutated deck: exit {outcome.returncode}: {first_line(outcome.stderr)!r}")
    return outcome, found + output_problems(folder, is_run and outcome.returncode == 0)


def evaluate(variant, binary, work_root):
    """Problems found as (step, text) pairs; an unmutated deck must also succeed."""
    folder = work_root / variant.name
    folder.mkdir()
    (folder / "deck.yaml").write_bytes(variant.text)
    cmd = [str(binary), "deck.yaml"] + variant.args()
    is_base = not variant.mutations
    check, found = run_step(cmd + ["--check"], folder, CHECK_TIMEOUT_S, is_base, False)
    problems = [("check", p) for p in found]
    if check.returncode == EXIT_INPUT_ERROR:
        return problems
    run, found = run_step(cmd, folder, RUN_TIMEOUT_S, is_base, True)
    problems += [("run", p) for p in found]
    if check.returncode == 0 and run.returncode == EXIT_INPUT_ERROR:
        problems.append(("run", f"--check accepted the deck, the run rejected it: {first_line(run.stderr)!r}"))
    return problems


def failure_line(variant, problems, kept, binary):
    step = problems[0][0]
    cmd = [str(binary), "deck.yaml"] + variant.args() + (["--check"] if step == "check" else [])
    what = "; ".join(f"{s}: {p}" for s, p in problems)
    mutations = "; ".join(variant.descriptions) or "unmutated"
    return f"FAIL {variant.name} [{mutations}]: {what} | reproduce: cd {shlex.quote(str(kept))} && {shlex.join(cmd)}"


def limit_child_memory(megabytes):
    """Children inherit this address-space limit, so a mutation asking for a huge mesh fails
    its allocation (which the binary must report) instead of swapping the machine."""
    if megabytes > 0:
        limit = megabytes * 2**20
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))


def exit_on_sigterm():
    """SIGTERM (a timeout, a cancelled CI job) ends the fuzzer through its clean-up, like Ctrl-C."""
    signal.signal(signal.SIGTERM, lambda signum, frame: sys.exit(128 + signum))


def parse_args():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--binary", required=True, type=Path, help="grainshock executable")
    # 300 variants (about 0.2 s each, two at a time) take about 30 s on 2 cores.
    p.add_argument("--count", type=int, default=300, help="number of mutated variants")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--jobs", type=int, default=2, help="variants run in parallel")
    p.add_argument("--keep-dir", help="where failing variants are kept (default: a new temporary folder)")
    p.add_argument("--inputs", type=Path, default=REPO / "inputs", help="folder of the decks to mutate")
    p.add_argument("--mem-limit-mb", type=int, default=4096,
                   help="address-space limit of every run, 0 for none (sanitizer builds need none)")
    return p.parse_args()


def main():
    args = parse_args()
    binary = args.binary.resolve()
    if not binary.is_file():
        sys.exit(f"deck_fuzzer: no binary at {binary}")
    limit_child_memory(args.mem_limit_mb)
    exit_on_sigterm()
    variants = make_variants(load_bases(args.inputs), args.count, args.seed)
    print(f"fuzz: seed {args.seed}, {len(variants)} variants ({args.count} mutated), {args.jobs} jobs", flush=True)
    keeper = FailureKeeper(args.keep_dir, "grainshock-fuzz-failures-")
    work_root = Path(tempfile.mkdtemp(prefix="grainshock-fuzz-"))
    passed = failed = 0
    start = time.monotonic()
    pool = concurrent.futures.ThreadPoolExecutor(args.jobs)
    try:
        for variant, problems in zip(variants, pool.map(lambda v: evaluate(v, binary, work_root), variants)):
            if problems:
                failed += 1
                print(failure_line(variant, problems, keeper.keep(work_root / variant.name), binary), flush=True)
            else:
                passed += 1
                shutil.rmtree(work_root / variant.name)
    finally:
        # On an interrupt, queued variants are dropped; the running ones end within their timeouts.
        pool.shutdown(cancel_futures=True)
        shutil.rmtree(work_root, ignore_errors=True)
    print(f"fuzz: wall time {time.monotonic() - start:.1f} s")
    if failed:
        print(f"fuzz: reproducers kept in {keeper.keep_dir}")
    print(f"fuzz: {passed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
