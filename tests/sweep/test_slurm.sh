#!/usr/bin/env bash
# Test of tools/sweep slurm on a real Slurm: uses a Slurm that is up, or
# starts a single-node one with scripts/setup_slurm.sh (installs slurm-wlm and
# munge where missing; needs root) and stops what it started at the end.
# Submits a 4-point Sod sweep as a job array (--submit), waits for it (180 s
# at most), checks every run's status, log and the summary.
# Where Slurm cannot be installed or started: one line with SKIP, exit 0.
# Usage: bash tests/sweep/test_slurm.sh [GRAINSHOCK_BINARY]
#   exit status 0: all passed (or skipped); prints "sweep: N passed, M failed"
set -u

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
sweep="$root/tools/sweep"
py="$root/tools/gs_python"
bin="${1:-$root/build/bin/grainshock}"
wait_s="${SWEEP_SLURM_WAIT:-180}"
export PATH="$PATH:/usr/sbin:/sbin"

npass=0
nfail=0
pass() { echo "PASS: $1"; npass=$((npass + 1)); }
fail() { echo "FAIL: $1"; nfail=$((nfail + 1)); }
skip() { cleanup >/dev/null 2>&1; trap - EXIT; echo "SKIP: tools/sweep slurm test: $1"; exit 0; }

slurm_up() {
  command -v sinfo >/dev/null 2>&1 && command -v sbatch >/dev/null 2>&1 &&
    timeout 10 scontrol ping 2>/dev/null | grep -q ' is UP' &&
    timeout 10 sinfo -h -o '%T' 2>/dev/null | grep -qE '^(idle|mixed|allocated|completing)'
}

[ -x "$bin" ] || { echo "FAIL: solver binary $bin not found"; echo "sweep: 0 passed, 1 failed"; exit 1; }

started_here=0
tmp=""
job=""
cleanup() {
  if [ -n "$job" ] && command -v scancel >/dev/null 2>&1; then scancel "$job" >/dev/null 2>&1; fi
  if [ "$started_here" -eq 1 ]; then
    bash "$root/scripts/setup_slurm.sh" stop 2>&1 | sed 's/^/  /'
  fi
  [ -n "$tmp" ] && rm -rf "$tmp"
}
trap cleanup EXIT

if slurm_up; then
  echo "== using the running Slurm: $(timeout 10 sinfo -h -o '%P %D node(s) %T' | head -1)"
else
  if [ "$(id -u)" -ne 0 ] && ! command -v slurmctld >/dev/null 2>&1; then
    skip "no running Slurm, and installing one needs root"
  fi
  echo "== starting a single-node Slurm (scripts/setup_slurm.sh)"
  # setup_slurm.sh records the daemons it starts; stop stops only those
  started_here=1
  if ! timeout 1200 bash "$root/scripts/setup_slurm.sh" >"${TMPDIR:-/tmp}/gs_setup_slurm.log" 2>&1; then
    reason="$(grep -h 'error:' "${TMPDIR:-/tmp}/gs_setup_slurm.log" | tail -1)"
    skip "Slurm could not be installed or started: ${reason:-$(tail -1 "${TMPDIR:-/tmp}/gs_setup_slurm.log")}"
  fi
  sed 's/^/  /' "${TMPDIR:-/tmp}/gs_setup_slurm.log"
  slurm_up || skip "Slurm started but the node is not usable: $(timeout 10 sinfo -h -R 2>&1 | head -1)"
fi

# The sweep folder must be on a file system the compute node sees: on this
# single node anything is; on a cluster set TMPDIR to a shared one.
tmp="$(mktemp -d "${TMPDIR:-/tmp}/gs_sweep_slurm.XXXXXX")"
chmod 755 "$tmp"
cat >"$tmp/matrix.yaml" <<'EOF'
base_overrides: {mesh.cells: [100], mesh.block_cells: [50], output.history_every: 2}
product:
  numerics.limiter: [minmod, van_albada]
zip:
  gas.gamma: [1.4, 1.67]
  problem.t_end: [0.1, 0.15]
collect:
  mass_end: {history: {column: mass, at: end}}
  mom_max: {history_max: {column: momentum_x}}
  front: {front: {field: gas.p, threshold: 0.2, at: end}}
EOF
S="$tmp/s"

echo "== tools/sweep slurm --submit (4 points)"
t0=$(date +%s)
"$sweep" slurm "$root/inputs/sod.yaml" "$tmp/matrix.yaml" --out "$S" --binary "$bin" \
  --cpus-per-task 1 --time 00:05:00 --submit >"$tmp/submit.out" 2>&1
rc=$?
cat "$tmp/submit.out"
job="$(tail -1 "$tmp/submit.out" | tr -dc '0-9')"
if [ "$rc" -eq 0 ] && [ -n "$job" ] && grep -qx '#SBATCH --array=0-3%4' "$S/sweep.sbatch"; then
  pass "submitted job array $job (--array=0-3%4)"
else
  fail "submit: exit $rc, job id '$job'"
  cleanup; trap - EXIT
  echo; echo "sweep: $npass passed, $nfail failed"; exit 1
fi

echo "== waiting for the array (at most $wait_s s)"
done_all=0
while [ $(( $(date +%s) - t0 )) -lt "$wait_s" ]; do
  queued="$(timeout 10 squeue -h -j "$job" 2>/dev/null | wc -l)"
  nfinal=0
  for st in "$S"/runs/*/status.json; do
    grep -qE '"state": "(ok|failed)"' "$st" 2>/dev/null && nfinal=$((nfinal + 1))
  done
  if [ "$queued" -eq 0 ] && [ "$nfinal" -eq 4 ]; then done_all=1; break; fi
  sleep 1
done
elapsed=$(( $(date +%s) - t0 ))
if [ "$done_all" -eq 1 ]; then
  pass "the array finished in $elapsed s"
  job_done="$job"; job=""
else
  fail "the array did not finish in $wait_s s: $(timeout 10 squeue -h -j "$job" 2>&1 | head -3 | tr '\n' ';')"
fi

states="$(timeout 10 scontrol show job "${job_done:-$job}" 2>/dev/null | grep -o 'JobState=[A-Z]*' | sort | uniq -c | tr -s ' ' | tr '\n' ';')"
if [ -z "$states" ]; then
  echo "  (the controller no longer lists job ${job_done:-$job}; its task states are not checked)"
elif [ "$states" = " 4 JobState=COMPLETED;" ]; then
  pass "scontrol: all 4 array tasks COMPLETED"
else
  fail "scontrol task states: $states"
fi

if out="$("$py" - "$S" "${job_done:-x}" <<'PY' 2>&1
import csv, glob, json, os, sys
S, job = sys.argv[1], sys.argv[2]
man = json.load(open(os.path.join(S, "sweep.json")))
assert len(man["points"]) == 4
tasks = set()
for p in man["points"]:
    d = os.path.join(S, "runs", p["name"])
    st = json.load(open(os.path.join(d, "status.json")))
    assert st["state"] == "ok" and st["exit_code"] == 0, (p["name"], st)
    assert st["slurm_job"] == "%s_%d" % (job, p["index"]), (st["slurm_job"], job, p["index"])
    assert st["omp_num_threads"] == "1", st["omp_num_threads"]
    log = os.path.join(d, "slurm-%s_%d.out" % (job, p["index"]))
    assert os.path.exists(log) and "tools/sweep: task %d" % p["index"] in open(log).read(), log
    assert glob.glob(os.path.join(d, "out", "sod.*.h5")) and os.path.exists(os.path.join(d, "out", "history.csv"))
    tasks.add(p["index"])
assert tasks == {0, 1, 2, 3}
print("4 runs ok, each with status (job %s_i), its Slurm log and output" % job)
PY
)"; then
  pass "$out"
else
  fail "run folders: $out"
fi

echo "== tools/sweep summary"
"$sweep" summary "$S" >"$tmp/sum.out" 2>&1
rc=$?
cat "$tmp/sum.out"
if [ "$rc" -eq 0 ] && out="$("$py" - "$S" <<'PY' 2>&1
import csv, json, os, sys
S = sys.argv[1]
man = json.load(open(os.path.join(S, "sweep.json")))
rows = list(csv.DictReader(open(os.path.join(S, "summary.csv"))))
assert len(rows) == 4 and all(r["status"] == "ok" and r["exit_code"] == "0" for r in rows), rows
for r in rows:
    p = man["points"][int(r["index"])]
    h = list(csv.reader(open(os.path.join(S, "runs", p["name"], "out", "history.csv"))))
    col = h[0].index("mass")
    assert float(r["mass_end"]) == float(h[-1][col]), (r["mass_end"], h[-1][col])
    mom = h[0].index("momentum_x")
    assert float(r["mom_max"]) == max(float(x[mom]) for x in h[1:]), r["mom_max"]
    assert 0.5 < float(r["front"]) < 1.0 and float(r["cell_updates_per_s"]) > 0, r
    assert r["numerics.limiter"] == p["values"]["numerics.limiter"]
print("4 rows ok; mass_end and mom_max match history.csv")
PY
)" && [ -s "$S/summary.png" ]; then
  pass "summary: $out"
else
  fail "summary: exit $rc: ${out:-}"
fi

"$sweep" slurm "$root/inputs/sod.yaml" "$tmp/matrix.yaml" --out "$S" --binary "$bin" --submit >"$tmp/again.out" 2>&1
rc=$?
if [ "$rc" -eq 0 ] && grep -q "nothing to submit" "$tmp/again.out"; then
  pass "a second --submit of the finished sweep submits nothing"
else
  fail "second --submit: exit $rc: $(cat "$tmp/again.out")"
  job="$(tail -1 "$tmp/again.out" | tr -dc '0-9')"
fi

cleanup  # stop what was started before the last line
trap - EXIT
echo
echo "sweep: $npass passed, $nfail failed"
[ "$nfail" -eq 0 ]
