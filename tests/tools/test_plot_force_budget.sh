#!/usr/bin/env bash
# Test of tools/plot_force_budget.py (thesis Fig. 5.13-5.14 style) on the
# first snapshot of a short run of inputs/dust_layer_2d_case1.yaml with
# output.force_budget (60 x 12 root cells, its 3 levels, 10 steps): the
# profile at x = 0.05 m (in the shocked gas over the layer) has gravity
# -9.81 in the layer and 0 above it, and per bin a sum of its terms; bad
# requests exit 2 with one line.
# Usage: bash tests/tools/test_plot_force_budget.sh [GRAINSHOCK_BINARY]
set -u

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
tool="$root/tools/plot_force_budget.py"
py="$root/tools/gs_python"
bin="${1:-$root/build/bin/grainshock}"
tmp="$(mktemp -d "${TMPDIR:-/tmp}/gs_force_budget_test.XXXXXX")"
trap 'rm -rf "$tmp"' EXIT

. "$root/tests/support/tally.sh"

run="$tmp/run"
if "$bin" "$root/inputs/dust_layer_2d_case1.yaml" output.dir="$run" mesh.cells=[60,12] problem.max_steps=10 output.force_budget=true >"$tmp/run.log" 2>&1; then
  pass "solver run ($(tail -1 "$tmp/run.log"))"
else
  fail "solver run failed: $(tail -3 "$tmp/run.log")"
  echo "$npass passed, $nfail failed"; exit 1
fi
first="$run/dust_layer_case1.00000.h5"
if "$py" "$tool" "$first" --x 0.05 --out "$tmp/budget.png" --print >"$tmp/budget.csv" 2>"$tmp/err"; then
  pass "plot and table written"
else
  fail "plot_force_budget failed: $(cat "$tmp/err")"
fi
expect_png "PNG written" "$tmp/budget.png"
# Finest cells 2.083 mm tall: the layer (top 12.7 mm) holds the first six.
"$py" - "$tmp/budget.csv" <<'PY' && pass "gravity, drag and the sum in the table" || fail "table check failed"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
def get(b, term):
    return [(float(r["y"]), float(r["acceleration"])) for r in rows if r["bin"] == b and r["term"] == term]
for b in ("1", "2"):
    g = get(b, "gravity")
    assert len(g) == 96, len(g)
    assert sum(1 for y, a in g if y < 0.0127) == 6
    assert all(a == -9.81 for y, a in g if y < 0.0127), g[:3]
    assert all(a == 0.0 for y, a in g if y > 0.0127), g[2:5]
    terms = [get(b, t) for t in ("drag", "lift", "archimedes", "stress", "hindrance", "gravity")]
    for k, (y, s) in enumerate(get(b, "sum")):
        assert abs(s - sum(t[k][1] for t in terms)) <= 1e-9 * (1 + abs(s)), (y, s)
PY
expect_error "outside the domain" "--x 5 is outside the domain" "$py" "$tool" "$first" --x 5 --out "$tmp/x.png"
expect_error "no such bin" "--bins: no bin 3" "$py" "$tool" "$first" --x 0.05 --bins 3 --out "$tmp/x.png"
"$bin" "$root/inputs/dust_layer_2d_case1.yaml" output.dir="$tmp/plain" mesh.cells=[60,12] problem.max_steps=1 >/dev/null 2>&1
expect_error "no budget in the file" "run with output.force_budget: true" "$py" "$tool" "$tmp/plain/dust_layer_case1.00000.h5" --x 0.05 --out "$tmp/x.png"
echo "$npass passed, $nfail failed"
[ "$nfail" -eq 0 ]
