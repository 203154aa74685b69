#!/usr/bin/env bash
# Test of tools/fit_power_law on a history.csv with a known power law
# R = 2 t^0.4 (plus rows outside the window and a nan row it must skip).
# Usage: bash tests/tools/test_fit_power_law.sh   (exit status 0 = all passed)
set -u
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
tmp="$(mktemp -d "${TMPDIR:-/tmp}/gs_fit_test.XXXXXX")"
trap 'rm -rf "$tmp"' EXIT
. "$root/tests/support/tally.sh"

mkdir -p "$tmp/run_a"
"$root/tools/gs_python" - "$tmp/run_a/history.csv" <<'PY'
import sys
with open(sys.argv[1], "w") as f:
    f.write("step,time,granular_shock_radius\n0,0,nan\n")
    for k in range(1, 200):
        t = 1e-4 * k
        r = 2 * t ** 0.4 if t >= 1e-3 else 5.0  # before the window: not a power law
        f.write("%d,%.17g,%.17g\n" % (k, t, r))
PY
out="$("$root/tools/fit_power_law" "$tmp/run_a/history.csv" --t-min 1e-3 --out "$tmp/fit.png" 2>&1)"
case "$out" in
  "run_a n=0.4000 A=2 points=190") pass "fit of R = 2 t^0.4 over the window: $out" ;;
  *) fail "fit of R = 2 t^0.4: got '$out'" ;;
esac
[ -s "$tmp/fit.png" ] && pass "plot written" || fail "no plot"
"$root/tools/fit_power_law" "$tmp/run_a/history.csv" --column nope >/dev/null 2>"$tmp/err"
[ $? -eq 2 ] && grep -q "no column 'nope'" "$tmp/err" && pass "unknown column refused" || fail "unknown column: $(cat "$tmp/err")"
"$root/tools/fit_power_law" "$tmp/run_a/history.csv" --t-min 1 >/dev/null 2>"$tmp/err"
[ $? -eq 2 ] && grep -q "fewer than 3 rows" "$tmp/err" && pass "empty window refused" || fail "empty window: $(cat "$tmp/err")"
echo
echo "$npass passed, $nfail failed"
[ "$nfail" -eq 0 ]
