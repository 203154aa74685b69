#!/usr/bin/env bash
# Test of tools/plot_layer.py (thesis Fig. 5.9 style) on the first snapshot
# of a short run of inputs/dust_layer_2d_case1_short.yaml cut to 10 cm
# (1.27 mm cells, 10 steps): the layer edge it reports in every column is
# the centre of the layer's top cell (12.065 mm, the layer's top at 12.7
# mm); it draws a PNG with a lifting panel; bad requests exit 2 with one
# line.
# Usage: bash tests/tools/test_plot_layer.sh [GRAINSHOCK_BINARY]
set -u

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
tool="$root/tools/plot_layer.py"
py="$root/tools/gs_python"
bin="${1:-$root/build/bin/grainshock}"
tmp="$(mktemp -d "${TMPDIR:-/tmp}/gs_plot_layer_test.XXXXXX")"
trap 'rm -rf "$tmp"' EXIT

. "$root/tests/support/tally.sh"

run="$tmp/run"
if "$bin" "$root/inputs/dust_layer_2d_case1_short.yaml" output.dir="$run" "mesh.upper=[0.1016, 0.0508]" \
    "mesh.cells=[80, 40]" "initial.regions[0].upper=[0.1016, 0.0127]" problem.max_steps=10 >"$tmp/run.log" 2>&1; then
  pass "solver run ($(tail -1 "$tmp/run.log"))"
else
  fail "solver run failed: $(tail -3 "$tmp/run.log")"
  echo "$npass passed, $nfail failed"; exit 1
fi
first="$run/dust_layer_case1_short.00000.h5"
table="$run/dust_layer_case1_short.lifting.00000.csv"
if "$py" "$tool" "$first" --ylim 0,0.02 --lifting "$table=start" --out "$tmp/layer.png" --print >"$tmp/edge.csv" 2>"$tmp/err"; then
  pass "plot and table written"
else
  fail "plot_layer failed: $(cat "$tmp/err")"
fi
expect_png "PNG written" "$tmp/layer.png"
"$py" - "$tmp/edge.csv" <<'PY' && pass "edge at the top cell's centre in every column of both bins" || fail "edge table check failed"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert len(rows) == 2 * 80, len(rows)
for r in rows:
    assert abs(float(r["edge_height"]) - 0.012065) < 1e-9, r
PY
"$py" "$tool" "$first" --bins 2 --out "$tmp/one.png" --print >"$tmp/one.csv" 2>&1
if [ "$(cut -d, -f1 "$tmp/one.csv" | sort -u | tr '\n' ' ')" = "2 bin " ]; then pass "--bins selects"; else
  fail "--bins: $(head -3 "$tmp/one.csv")"; fi

check_error() {
  local name="$1" want="$2"; shift 2
  "$@" >"$tmp/out" 2>"$tmp/err"; local rc=$?
  if [ "$rc" -eq 2 ] && grep -qF -- "$want" "$tmp/err" && [ "$(wc -l <"$tmp/err")" -eq 1 ]; then pass "$name"
  else fail "$name: exit $rc, stderr: $(cat "$tmp/err")"; fi
}
"$py" "$root/tools/make_test_h5.py" "$tmp/gas2d.h5" >/dev/null
"$py" "$root/tools/make_test_h5.py" "$tmp/gas1d.h5" --dim 1 >/dev/null
check_error "missing file" "file not found" "$py" "$tool" "$tmp/none.h5" --out "$tmp/x.png"
check_error "1D file" "plot_layer draws 2D snapshots" "$py" "$tool" "$tmp/gas1d.h5" --out "$tmp/x.png"
check_error "no bins" "has no particle bins" "$py" "$tool" "$tmp/gas2d.h5" --out "$tmp/x.png"
check_error "bad bin" "--bins: no bin 3" "$py" "$tool" "$first" --bins 3 --out "$tmp/x.png"
check_error "bad window" "--xlim expects two numbers" "$py" "$tool" "$first" --xlim 0.1 --out "$tmp/x.png"
check_error "empty window" "the first number must be below the second" "$py" "$tool" "$first" --ylim 0.02,0.01 --out "$tmp/x.png"
check_error "outside" "the window lies outside the domain" "$py" "$tool" "$first" --xlim 2,3 --out "$tmp/x.png"
check_error "not a table" "is not a lifting table" "$py" "$tool" "$first" --lifting "$first" --out "$tmp/x.png"
echo "$npass passed, $nfail failed"
[ "$nfail" -eq 0 ]
