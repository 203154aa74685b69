#!/usr/bin/env bash
# Test of tools/sweep run on a tiny Sod deck: a 2x2 product (mesh.cells x
# mesh.block_cells, one combination of which the solver refuses: exit 2) and
# a zip of two (gas.gamma with problem.t_end), -j 2: 8 points, 2 failing.
# Checks the folders and decks, the summary rows against history.csv and the
# snapshots read independently, the failing points, the resume (a second
# invocation reruns only what failed or did not finish), a bad matrix
# refused with exit 2 before anything runs, the Slurm script of a dry run
# (run here as a job array task would run it) and tools/sweep summary.
# Usage: bash tests/sweep/test_sweep.sh [GRAINSHOCK_BINARY]
#   exit status 0: all passed; prints "sweep: N passed, M failed" at the end
set -u

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
sweep="$root/tools/sweep"
py="$root/tools/gs_python"
bin="${1:-$root/build/bin/grainshock}"
tmp="$(mktemp -d "${TMPDIR:-/tmp}/gs_sweep_test.XXXXXX")"
trap 'rm -rf "$tmp"' EXIT

. "$root/tests/support/tally.sh"
finish() { echo; echo "sweep: $npass passed, $nfail failed"; [ "$nfail" -eq 0 ]; exit $?; }

if [ ! -x "$bin" ]; then
  fail "solver binary $bin not found (pass it as the first argument)"; finish
fi
if ! "$py" -c 'import yaml, h5py, numpy, matplotlib' 2>/dev/null; then
  fail "tools/gs_python has no yaml/h5py/numpy/matplotlib (apt-get install python3-yaml python3-h5py python3-matplotlib)"
  finish
fi

cat >"$tmp/matrix.yaml" <<'EOF'
base_overrides:
  - output.dt=0.05
  - output.history_every=3
product:
  mesh.cells: [[100], [150]]
  mesh.block_cells: [[50], [20]]      # 20 does not divide 150: that point fails (exit 2)
zip:
  gas.gamma: [1.4, 1.67]
  problem.t_end: [0.1, 0.15]
collect:
  mass_end: {history: {column: mass, at: end}}
  mom_t: {history: {column: momentum_x, at: 0.05}}
  mom_max: {history_max: {column: momentum_x}}
  rho_max: {field: {name: gas.rho, at: 0.05, stat: max}}
  p_mean: {field: {name: gas.p, at: end, stat: mean}}
  front: {front: {field: gas.p, threshold: 0.2, at: end}}
plot:
  x: gas.gamma
  y: mom_max
EOF
S="$tmp/s"

echo "== run (8 points, -j 2)"
start=$(date +%s%N)
"$sweep" run "$root/inputs/sod.yaml" "$tmp/matrix.yaml" --out "$S" -j 2 --binary "$bin" >"$tmp/run1.out" 2>"$tmp/run1.err"
rc=$?
t1=$(( ($(date +%s%N) - start) / 1000000 ))
cat "$tmp/run1.out"
[ -s "$tmp/run1.err" ] && sed 's/^/  stderr: /' "$tmp/run1.err"
if [ "$rc" -eq 1 ]; then pass "exit status 1 with failing points ($t1 ms)"; else fail "exit status $rc, expected 1"; fi
nstart=$(grep -c '\] .* \.\.\. started$' "$tmp/run1.out")
nok=$(grep -cE '^\[[ 0-9]+/8\] .* \.\.\. ok [0-9.]+ s$' "$tmp/run1.out")
nfl=$(grep -cE '^\[[ 0-9]+/8\] .* \.\.\. FAILED \(exit 2: .*block_cells.*\)' "$tmp/run1.out")
if [ "$nstart" -eq 8 ] && [ "$nok" -eq 6 ] && [ "$nfl" -eq 2 ]; then
  pass "progress: 8 started, 6 ok, 2 FAILED (exit 2: ...) lines"
else
  fail "progress lines: $nstart started, $nok ok, $nfl FAILED (expected 8, 6, 2)"
fi
ndirs=$(find "$S/runs" -mindepth 1 -maxdepth 1 -type d | wc -l)
if [ "$ndirs" -eq 8 ] && [ -s "$S/sweep.json" ] && [ -s "$S/summary.csv" ]; then
  pass "8 run folders, sweep.json, summary.csv"
else
  fail "expected 8 run folders, sweep.json and summary.csv in $S: $(ls "$S" "$S/runs" 2>&1 | tr '\n' ' ')"
fi
if [ "$(head -c 8 "$S/summary.png" 2>/dev/null | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ]; then
  pass "summary.png is a PNG ($(wc -c <"$S/summary.png") bytes)"
else
  fail "summary.png missing or not a PNG"
fi

# Everything about the folders and the summary, checked from the files.
if out="$("$py" - "$S" <<'PY' 2>&1
import csv, glob, json, math, os, re, sys
import h5py, numpy as np, yaml
S = sys.argv[1]
man = json.load(open(os.path.join(S, "sweep.json")))
rows = list(csv.DictReader(open(os.path.join(S, "summary.csv"))))
assert len(rows) == 8 == len(man["points"]), (len(rows), len(man["points"]))
keys = ["mesh.cells", "mesh.block_cells", "gas.gamma", "problem.t_end"]
assert man["keys"] == keys, man["keys"]
hdr = list(rows[0])
for c in keys + ["status", "exit_code", "wall_s", "cell_updates_per_s", "mass_end", "mom_t", "mom_max",
                 "rho_max", "p_mean", "front", "last_error"]:
    assert c in hdr, (c, hdr)
combos = set()
nok = 0
def close(a, b, rel=1e-12):
    return abs(a - b) <= rel * max(abs(a), abs(b), 1e-300)
for r in rows:
    p = man["points"][int(r["index"])]
    d = os.path.join(S, "runs", p["name"])
    assert re.fullmatch(r"[A-Za-z0-9._+-]+", p["name"]), p["name"]
    for f in ("deck.yaml", "status.json", "stdout.txt", "stderr.txt"):
        assert os.path.exists(os.path.join(d, f)), (d, f)
    deck = yaml.safe_load(open(os.path.join(d, "deck.yaml")))
    v = p["values"]
    assert deck["mesh"]["cells"] == v["mesh.cells"] and deck["mesh"]["block_cells"] == v["mesh.block_cells"], d
    assert deck["gas"]["gamma"] == v["gas.gamma"] and deck["problem"]["t_end"] == v["problem.t_end"], d
    assert deck["output"]["dir"] == "out" and deck["output"]["history_every"] == 3, deck["output"]
    assert deck["initial"]["regions"][0]["state"]["p"] == 1.0, "base deck values kept"
    assert r["mesh.cells"] == "[%d]" % v["mesh.cells"][0] and float(r["gas.gamma"]) == v["gas.gamma"], r
    combos.add((v["mesh.cells"][0], v["mesh.block_cells"][0], v["gas.gamma"], v["problem.t_end"]))
    st = json.load(open(os.path.join(d, "status.json")))
    bad = v["mesh.cells"] == [150] and v["mesh.block_cells"] == [20]
    if bad:
        assert r["status"] == "failed" and r["exit_code"] == "2", r
        assert "does not divide" in r["last_error"] and r["last_error"].startswith("grainshock: error:"), r
        assert st["state"] == "failed" and st["exit_code"] == 2, st
        for c in ("mass_end", "mom_t", "mom_max", "rho_max", "p_mean", "front", "cell_updates_per_s"):
            assert r[c] == "", (c, r[c])
        continue
    nok += 1
    assert r["status"] == "ok" and r["exit_code"] == "0" and r["last_error"] == "", r
    assert st["state"] == "ok" and abs(st["wall_s"] - float(r["wall_s"])) < 1e-9, st
    # cell-updates/s from the solver's final stdout line
    last = [l for l in open(os.path.join(d, "stdout.txt")).read().splitlines() if l.strip()][-1]
    m = re.search(r"\(([0-9.e+-]+) cell-updates/s\)", last)
    assert last.startswith("grainshock: ") and m and float(m.group(1)) == float(r["cell_updates_per_s"]), (last, r)
    # history.csv read here on its own
    with open(os.path.join(d, "out", "history.csv")) as fh:
        h = list(csv.reader(fh))
    col = {name: n for n, name in enumerate(h[0])}
    data = [[float(x) for x in row] for row in h[1:] if row]
    t = [row[col["time"]] for row in data]
    assert close(t[-1], v["problem.t_end"]), (t[-1], v)
    assert close(float(r["mass_end"]), data[-1][col["mass"]]), (r["mass_end"], data[-1])
    near = min(range(len(t)), key=lambda n: abs(t[n] - 0.05))
    assert close(float(r["mom_t"]), data[near][col["momentum_x"]]), (r["mom_t"], data[near])
    assert close(float(r["mom_max"]), max(row[col["momentum_x"]] for row in data)), r["mom_max"]
    # the snapshots: nearest 0.05 s and the last
    snaps = sorted((float(np.ravel(h5py.File(f, "r").attrs["time"])[0]), f)
                   for f in glob.glob(os.path.join(d, "out", "sod.*.h5")))
    ts, f05 = min(snaps, key=lambda s: abs(s[0] - 0.05))
    assert abs(ts - 0.05) < 1e-9, snaps
    with h5py.File(f05, "r") as f:
        assert close(float(r["rho_max"]), float(f["fields/gas.rho"][...].max())), r["rho_max"]
    with h5py.File(snaps[-1][1], "r") as f:
        pf = f["fields/gas.p"][...]
        x = f["coordinates/x"][...]
        assert close(float(r["p_mean"]), float(pf.mean()), 1e-9), (r["p_mean"], pf.mean())
        xs = x[pf[:, 0, 0, :] > 0.2]
        assert close(float(r["front"]), float(xs.max())), (r["front"], xs.max())
        assert 0.5 < float(r["front"]) < 1.0, r["front"]
assert nok == 6, nok
assert len(combos) == 8, combos
print("8 rows, 6 ok matching history.csv / snapshots / stdout, 2 failed with exit 2 and the error line")
PY
)"; then
  pass "folders, decks and summary values: $out"
else
  fail "folders, decks or summary values wrong: $out"
fi

echo "== resume"
# Mark one completed run as killed mid-way (status 'running' left behind):
# the rerun must redo it and the two failed ones, and touch nothing else.
victim="$(ls "$S/runs" | grep -v 'cells-150_block_cells-20' | head -1)"
"$py" - "$S/runs/$victim/status.json" <<'PY'
import json, sys
st = json.load(open(sys.argv[1])); st["state"] = "running"
for k in ("exit_code", "wall_s", "finished"): st.pop(k, None)
json.dump(st, open(sys.argv[1], "w"))
PY
snapshot_state() {  # name, status mtime, history.csv mtime per run folder
  for d in "$S"/runs/*/; do
    echo "$(basename "$d") $(stat -c %Y.%y "$d/status.json" | md5sum | cut -c1-8) $(stat -c %y "$d/out/history.csv" 2>/dev/null)"
  done
}
snapshot_state >"$tmp/state1"
sleep 1.1
"$sweep" run "$root/inputs/sod.yaml" "$tmp/matrix.yaml" --out "$S" -j 2 --binary "$bin" >"$tmp/run2.out" 2>"$tmp/run2.err"
rc=$?
cat "$tmp/run2.out"
snapshot_state >"$tmp/state2"
changed="$(diff "$tmp/state1" "$tmp/state2" | grep '^>' | awk '{print $2}' | sort)"
want="$( (ls "$S/runs" | grep 'cells-150_block_cells-20'; echo "$victim") | sort)"
if [ "$rc" -eq 1 ] && grep -q "8 points, 5 already complete (skipped), 3 to run" "$tmp/run2.out" &&
   [ "$(grep -c '\.\.\. started$' "$tmp/run2.out")" -eq 3 ] && [ "$changed" = "$want" ]; then
  pass "rerun skipped the 5 complete runs (status and output untouched), reran 2 failed + 1 incomplete"
else
  fail "rerun: exit $rc; changed run folders: $(echo $changed); expected: $(echo $want)"
fi
if grep -q "^[0-9]*,$victim,.*,ok,0," "$S/summary.csv"; then
  pass "the incomplete run completed on the rerun"
else
  fail "the incomplete run $victim is not ok in the summary: $(grep "$victim" "$S/summary.csv")"
fi
sleep 1.1
snapshot_state >"$tmp/state3"
"$sweep" run "$root/inputs/sod.yaml" "$tmp/matrix.yaml" --out "$S" -j 2 --binary "$bin" --summary-only >"$tmp/run3.out" 2>&1
rc=$?
if [ "$rc" -eq 1 ] && ! grep -q 'started' "$tmp/run3.out" && diff -q "$tmp/state2" "$tmp/state3" >/dev/null; then
  pass "--summary-only runs nothing (exit 1: 2 points still failed)"
else
  fail "--summary-only: exit $rc, output: $(cat "$tmp/run3.out")"
fi
cp "$S/summary.csv" "$tmp/summary_before.csv"
"$sweep" summary "$S" >"$tmp/sum.out" 2>&1
rc=$?
if [ "$rc" -eq 1 ] && cmp -s "$S/summary.csv" "$tmp/summary_before.csv" && grep -q '6 ok, 2 failed' "$tmp/sum.out"; then
  pass "tools/sweep summary rewrites the same summary.csv (exit 1: $(head -1 "$tmp/sum.out"))"
else
  fail "tools/sweep summary: exit $rc, $(cat "$tmp/sum.out")"
fi

echo "== all ok: exit 0"
cat >"$tmp/ok.yaml" <<'EOF'
base_overrides: {mesh.cells: [60], mesh.block_cells: [30], problem.t_end: 0.05}
product:
  numerics.limiter: [minmod, van_albada]
collect:
  u: {field: {name: gas.u, stat: max}}
EOF
"$sweep" run "$root/inputs/sod.yaml" "$tmp/ok.yaml" --out "$tmp/ok" -j 2 --binary "$bin" >"$tmp/ok.out" 2>&1
rc=$?
if [ "$rc" -eq 0 ] && [ "$(tail -n +2 "$tmp/ok/summary.csv" | grep -c ',ok,0,')" -eq 2 ]; then
  pass "a sweep whose runs all pass exits 0"
else
  fail "all-ok sweep: exit $rc: $(cat "$tmp/ok.out")"
fi

echo "== bad matrices: exit 2, nothing run"
# expect_refused NAME WANT MATRIX_TEXT: exit 2, one stderr line naming the matrix file and WANT
expect_refused() {
  local name="$1" want="$2" m="$tmp/bad_$RANDOM.yaml" rc
  printf '%s\n' "$3" >"$m"
  "$sweep" run "$root/inputs/sod.yaml" "$m" --out "$tmp/bad" --binary "$bin" >"$tmp/bad.out" 2>"$tmp/bad.err"
  rc=$?
  if [ "$rc" -eq 2 ] && grep -qF "$(basename "$m")" "$tmp/bad.err" && grep -qF -- "$want" "$tmp/bad.err" &&
     [ "$(wc -l <"$tmp/bad.err")" -eq 1 ] && [ ! -e "$tmp/bad" ]; then
    pass "$name (exit 2: $(cat "$tmp/bad.err"))"
  else
    fail "$name: exit $rc, stderr: $(cat "$tmp/bad.err"), folder made: $([ -e "$tmp/bad" ] && echo yes || echo no)"
  fi
  rm -rf "$tmp/bad"
}
expect_refused "unknown deck key" "numerics.limitr" 'product: {numerics.limitr: [minmod, none]}'
expect_refused "list index out of range" "initial.regions[2].state.p" \
  'product: {"initial.regions[2].state.p": [1.0, 2.0]}'
expect_refused "index into a section" "gas[0].gamma" 'product: {"gas[0].gamma": [1.4]}'
expect_refused "zip lists of unequal length" "equal lengths" 'zip: {gas.gamma: [1.4, 1.5], problem.t_end: [0.1]}'
expect_refused "output.dir is the tool's" "output.dir" 'product: {output.dir: [a, b]}'
expect_refused "unknown collector" "unknown collector" \
  $'product: {gas.gamma: [1.4]}\ncollect: {a: {histogram: {column: mass}}}'
expect_refused "plot of an unvaried key" "not a varied key" \
  $'product: {gas.gamma: [1.4]}\ncollect: {a: {history_max: {column: mass}}}\nplot: {x: mesh.cells, y: a}'
"$sweep" run-one "$S" 99 >"$tmp/r1.out" 2>&1
rc=$?
if [ "$rc" -eq 2 ] && grep -q "point 99 is not in" "$tmp/r1.out"; then
  pass "run-one of a point that is not there: exit 2"
else
  fail "run-one 99: exit $rc: $(cat "$tmp/r1.out")"
fi

echo "== slurm --dry-run: the job array script, run as task 0 would be"
"$sweep" slurm "$root/inputs/sod.yaml" "$tmp/matrix.yaml" --out "$tmp/sl" --binary "$bin" -j 3 \
  --partition debug --time 00:05:00 --cpus-per-task 1 --dry-run >"$tmp/sl.out" 2>&1
rc=$?
sb="$tmp/sl/sweep.sbatch"
if [ "$rc" -eq 0 ] && grep -qx '#SBATCH --array=0-7%3' "$sb" && grep -qx '#SBATCH --partition=debug' "$sb" &&
   grep -qx '#SBATCH --time=00:05:00' "$sb" && bash -n "$sb" && [ ! -e "$tmp/sl/runs/$victim/status.json" ]; then
  pass "sweep.sbatch: --array=0-7%3, partition, time; nothing run"
else
  fail "slurm --dry-run: exit $rc: $(cat "$tmp/sl.out"); $(grep SBATCH "$sb" 2>&1)"
fi
first="$("$py" -c 'import json,sys; print(json.load(open(sys.argv[1]))["points"][0]["name"])' "$tmp/sl/sweep.json")"
SLURM_ARRAY_TASK_ID=0 SLURM_ARRAY_JOB_ID=42 SLURM_CPUS_PER_TASK=1 bash "$sb" >/dev/null 2>&1
if grep -q '"state": "ok"' "$tmp/sl/runs/$first/status.json" 2>/dev/null && [ -s "$tmp/sl/runs/$first/slurm-42_0.out" ]; then
  pass "task 0 of the script ran point 0 ($first), log in its run folder"
else
  fail "task 0 of sweep.sbatch: $(cat "$tmp/sl/runs/$first/slurm-42_0.out" "$tmp/sl/runs/$first/status.json" 2>&1)"
fi
"$sweep" slurm "$root/inputs/sod.yaml" "$tmp/matrix.yaml" --out "$tmp/sl" --binary "$bin" --dry-run >/dev/null 2>&1
if grep -qx '#SBATCH --array=1-7%7' "$sb"; then
  pass "a second slurm call leaves the completed point out of the array (1-7%7)"
else
  fail "second slurm call: $(grep -- --array "$sb")"
fi

echo "== the example matrix inputs/sweeps/six_bins_sizes.yaml (6 short runs)"
"$sweep" run "$root/inputs/shock_cloud_1d_six_bins.yaml" "$root/inputs/sweeps/six_bins_sizes.yaml" --out "$tmp/six" \
  -j 2 --binary "$bin" >"$tmp/six.out" 2>&1
rc=$?
tail -1 "$tmp/six.out"
if [ "$rc" -eq 0 ] && out="$("$py" - "$tmp/six" <<'PY' 2>&1
import csv, os, sys
rows = list(csv.DictReader(open(os.path.join(sys.argv[1], "summary.csv"))))
assert len(rows) == 6 and all(r["status"] == "ok" for r in rows), [r["status"] for r in rows]
for cells in ("[150]", "[300]"):
    rs = sorted((r for r in rows if r["mesh.cells"] == cells), key=lambda r: float(r["granular.bins[3].diameter"]))
    u4 = [float(r["u4_200us"]) for r in rs]
    assert u4[0] > u4[1] > u4[2] > 0, u4          # the larger the grain, the more it lags
    for r in rs:
        # the 1.7 um rock fastest, the coal next, bin 4 slower at every size here
        assert float(r["u1_200us"]) > float(r["u6_coal_200us"]) > float(r["u4_200us"]), r
        assert float(r["front1_200us"]) > float(r["front4_200us"]) > 0.015, r
        assert abs(float(r["front4_200us"]) - float(r["x4_max_200us"])) < 1e-12, r  # same edge, alpha 1e-9
print("6 ok; bin 4 at 200 us: %s m/s for 40, 81.6, 160 um (300 cells)" % ", ".join("%.1f" % u for u in u4))
PY
)"; then
  pass "example sweep: $out"
else
  fail "example sweep: exit $rc: ${out:-$(tail -5 "$tmp/six.out")}"
fi

finish
